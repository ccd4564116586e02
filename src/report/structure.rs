//! Reports of the component modes computed from structural data (`tandem blade`,
//! `tandem fuselage`).

use std::fmt::Write as _;

use super::table::{Cell, Table};
use super::{Format, to_json};
use crate::solver::structure::{BladeModes, FuselageBendingMode};

/// A blade's bending modes at one rotor speed: frequencies, both Southwell coefficients and
/// the ordinates at the model's stations `stations` (r, in).
pub fn blade_report(rotor: &str, modes: &BladeModes, stations: &[f64], format: Format) -> String {
    if format == Format::Json {
        return to_json(modes);
    }
    let mut table = Table::new(
        [
            "mode",
            "omega0_rad_s",
            "omega_rad_s",
            "K_frequencies",
            "K_rayleigh",
        ]
        .into_iter()
        .map(str::to_owned)
        .chain(stations.iter().map(|r| format!("x(r={r})"))),
    );
    for m in &modes.modes {
        let k = m
            .southwell_from_frequencies
            .map_or(Cell::from("-"), Cell::from);
        let cells = [
            Cell::from(m.number),
            m.frequency_at_rest.into(),
            m.frequency.into(),
            k,
            m.southwell_rayleigh.into(),
        ];
        table.row(
            cells
                .into_iter()
                .chain(m.ordinates.iter().map(|&x| x.into())),
        );
    }
    if format == Format::Csv {
        return table.render(format);
    }
    let mut out = format!(
        "{rotor} blade from its structure (finite elements) at Omega = {} rad/s\n",
        modes.rotor_speed
    );
    if let Some(flapping) = modes.flapping {
        let _ = writeln!(out, "rigid flapping: {flapping:.6} rad/s");
    }
    out.push_str(
        "K_frequencies = (omega^2 - omega0^2)/Omega^2; K_rayleigh = int T x'^2 / int m x^2 \
         of the mode at rest; x: the rotating mode at the model's stations, tip = 1\n\n",
    );
    out.push_str(&table.render(format));
    out
}

/// The fuselage's free-free bending modes and their ordinates at the model's stations.
pub fn fuselage_report(modes: &[FuselageBendingMode], stations: &[f64], format: Format) -> String {
    if format == Format::Json {
        return to_json(&modes);
    }
    let mut table = Table::new(
        ["mode", "omega_rad_s"]
            .into_iter()
            .map(str::to_owned)
            .chain(stations.iter().map(|s| format!("y(s/l={s})"))),
    );
    for m in modes {
        let cells = [Cell::from(m.number), m.frequency.into()];
        table.row(
            cells
                .into_iter()
                .chain(m.ordinates.iter().map(|&y| y.into())),
        );
    }
    if format == Format::Csv {
        return table.render(format);
    }
    let mut out = String::from(
        "fuselage from its structure (finite elements, free-free); y: at the model's stations, \
         largest 1\n\n",
    );
    out.push_str(&table.render(format));
    out
}

/// Rows of frequencies (rad/s) under named columns, after a title, as text or CSV (their JSON is
/// the caller's, `report::json`): the N-mode synthesis's tables (`tandem modes --bending-modes
/// N --exact-blades`, `campbell --exact-blades`, `convergence`).
pub fn frequency_table(
    title: &str,
    header: &[String],
    rows: &[(f64, Vec<f64>)],
    format: Format,
) -> String {
    let mut table = Table::new(header.iter().cloned());
    for (first, values) in rows {
        // A count or a whole rotor speed prints as such.
        let first = if first.fract() == 0.0 && first.abs() < 1e9 {
            Cell::from(format!("{first}"))
        } else {
            Cell::from(*first)
        };
        table.row(std::iter::once(first).chain(values.iter().map(|&v| v.into())));
    }
    if format == Format::Csv {
        return table.render(format);
    }
    format!("{title}\n\n{}", table.render(format))
}
