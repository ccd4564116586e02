//! Reports of the response curves, the Campbell diagram, the trends and the margins.

use std::fmt::Write as _;

use super::json::{self, ModelJson};
use super::table::{Cell, Table};
use super::{Format, significant};
use crate::solver::campbell::{Campbell, Margins};
use crate::solver::response::{ResponseCurve, peaks};
use crate::solver::sweep::{Crossing, TrackedCurve, TrackedSweep, Veering};

/// The response's rows: ω, X, Y, amplitude, and with `csv` each mode's X and Y.
fn response_table(curve: &ResponseCurve, csv: bool) -> Table {
    let mut header = vec![
        "frequency".to_owned(),
        "in_phase".to_owned(),
        "out_of_phase".to_owned(),
        "amplitude".to_owned(),
    ];
    if csv {
        for n in &curve.mode_numbers {
            header.push(format!("mode{n}_in_phase"));
            header.push(format!("mode{n}_out_of_phase"));
        }
    }
    let mut table = Table::new(header);
    for (i, p) in curve.points.iter().enumerate() {
        let mut row: Vec<Cell> = vec![
            p.frequency.into(),
            p.in_phase.into(),
            p.out_of_phase.into(),
            p.amplitude.into(),
        ];
        if csv {
            for t in curve.terms_at(i) {
                row.push(t.in_phase.into());
                row.push(t.out_of_phase.into());
            }
        }
        table.row(row);
    }
    table
}

/// A response curve as CSV: ω, X, Y, amplitude and each mode's X and Y (the app's export,
/// which has no `model` to write, unlike [`response_report`]'s JSON).
pub fn response_csv(curve: &ResponseCurve) -> String {
    response_table(curve, true).render(Format::Csv)
}

/// A response curve of `model`; `omega` is the rotor speed it was solved at, `unit` its values'
/// (in/lb for the displacement per unit force).
pub fn response_report(
    model: ModelJson,
    omega: f64,
    curve: &ResponseCurve,
    unit: &str,
    format: Format,
) -> String {
    let found = peaks(curve);
    let s = &curve.settings;
    match format {
        Format::Json => json::document(model, json::ResponseJson::new(omega, curve, found)),
        Format::Csv | Format::Table => {
            if format == Format::Csv {
                return response_csv(curve);
            }
            let table = response_table(curve, false);
            let mut out = format!(
                "Response at s/l = {} to {}; Omega = {omega} rad/s, \
                 g = {}, {} modes\n{unit}; phi(t) = Re[(X - iY) e^(i w t)]\n\n",
                s.station,
                s.case_label(),
                curve.damping,
                match s.method {
                    crate::solver::response::Method::Paper => "elastic (paper)",
                    crate::solver::response::Method::Full => "all (with rigid-body motion)",
                }
            );
            out.push_str(&table.render(format));
            let _ = writeln!(out, "\npeaks:");
            for peak in found {
                let _ = writeln!(
                    out,
                    "  {:.2} rad/s  amplitude {}  (mode {} resonant)",
                    peak.frequency,
                    significant(peak.amplitude, 4),
                    peak.dominant_mode
                );
            }
            out
        }
    }
}

fn curves_table(
    axis: &str,
    values: &[f64],
    curves: &[TrackedCurve],
    extra: &[(&str, &[f64])],
) -> Table {
    let mut header = vec![axis.to_owned()];
    for (c, curve) in curves.iter().enumerate() {
        let label = curve
            .symmetry
            .first()
            .map_or(String::new(), |s| format!("{s:?}"));
        header.push(format!("curve{}{label}", c + 1));
    }
    header.extend(extra.iter().map(|(name, _)| (*name).to_owned()));
    let mut table = Table::new(header);
    for (k, value) in values.iter().enumerate() {
        let mut row: Vec<Cell> = vec![(*value).into()];
        row.extend(curves.iter().map(|c| Cell::from(c.frequencies[k])));
        row.extend(extra.iter().map(|(_, column)| Cell::from(column[k])));
        table.row(row);
    }
    table
}

/// The crossings and veerings, one a line.
pub(super) fn events_text(crossings: &[Crossing], veerings: &[Veering], axis: &str) -> String {
    let mut out = String::new();
    for c in crossings {
        let _ = writeln!(
            out,
            "crossing: curves {} and {} at {axis} = {:.3}, {:.2} rad/s",
            c.curves.0 + 1,
            c.curves.1 + 1,
            c.at,
            c.frequency
        );
    }
    for v in veerings {
        let _ = writeln!(
            out,
            "veering: curves {} and {} at {axis} = {:.3}, {:.2} rad/s, gap {:.1} %, \
             shapes exchanged {:.0} %",
            v.curves.0 + 1,
            v.curves.1 + 1,
            v.at,
            v.frequency,
            100.0 * v.gap,
            100.0 * v.exchange
        );
    }
    out
}

/// The Campbell diagram's rows: the tracked and the uncoupled curves per rotor speed.
fn campbell_table(campbell: &Campbell) -> Table {
    let u = &campbell.uncoupled;
    curves_table(
        "omega",
        campbell.rotor_speeds(),
        &campbell.tracked.curves,
        &[
            ("flapping", &u.flapping),
            ("front_bending", &u.front_bending),
            ("rear_bending", &u.rear_bending),
        ],
    )
}

/// The Campbell diagram as CSV (the app's export, which has no `model` to write, unlike
/// [`campbell_report`]'s JSON).
pub fn campbell_csv(campbell: &Campbell) -> String {
    campbell_table(campbell).render(Format::Csv)
}

/// The Campbell diagram of `model`: tracked curves per rotor speed, uncoupled curves, events.
pub fn campbell_report(model: ModelJson, campbell: &Campbell, format: Format) -> String {
    match format {
        Format::Json => return json::document(model, json::CampbellJson::from(campbell)),
        Format::Csv => return campbell_csv(campbell),
        Format::Table => {}
    }
    let u = &campbell.uncoupled;
    let table = campbell_table(campbell);
    let mut out = format!(
        "Campbell diagram: tracked coupled frequencies (rad/s) against rotor speed Omega; \
         uncoupled fuselage {} and engine {} rad/s\n\n",
        u.fuselage_bending, u.engine
    );
    out.push_str(&table.render(format));
    out.push('\n');
    out.push_str(&events_text(
        &campbell.tracked.crossings,
        &campbell.tracked.veerings,
        "Omega",
    ));
    for x in &campbell.intersections {
        let _ = writeln!(
            out,
            "resonance: curve {} meets {}P at Omega = {:.3} rad/s ({:.2} rad/s)",
            x.curve + 1,
            x.harmonic,
            x.rotor_speed,
            x.frequency
        );
    }
    out
}

/// A trend: tracked curves against the swept `parameter` at rotor speed `omega`.
pub fn sweep_report(
    model: ModelJson,
    parameter: &str,
    omega: f64,
    sweep: &TrackedSweep,
    format: Format,
) -> String {
    if format == Format::Json {
        return json::document(model, json::SweepJson::new(parameter, omega, sweep));
    }
    let table = curves_table(parameter, &sweep.values, &sweep.curves, &[]);
    if format == Format::Csv {
        return table.render(format);
    }
    let mut out =
        format!("Natural frequencies (rad/s) against {parameter} at Omega = {omega} rad/s\n\n");
    out.push_str(&table.render(format));
    out.push('\n');
    out.push_str(&events_text(&sweep.crossings, &sweep.veerings, parameter));
    out
}

/// Resonance margins per mode and harmonic.
pub fn margins_report(model: ModelJson, margins: &Margins, format: Format) -> String {
    if format == Format::Json {
        return json::document(model, margins);
    }
    let mut header = vec!["mode".to_owned(), "frequency".to_owned()];
    header.extend(margins.per_rev.iter().map(|l| format!("{}P_%", l.harmonic)));
    header.push("closest".to_owned());
    let mut table = Table::new(header);
    for m in &margins.modes {
        let mut row: Vec<Cell> = vec![m.number.into(), m.frequency.into()];
        row.extend(m.margins.iter().map(|x| Cell::from(*x)));
        row.push(format!("{}P {:.2} %", m.closest_harmonic, m.smallest_margin).into());
        table.row(row);
    }
    if format == Format::Csv {
        return table.render(format);
    }
    let (lo, hi) = margins.band;
    let mut out = format!(
        "Resonance margins: smallest |omega - n Omega| / (n Omega) over Omega = {lo}..{hi} rad/s \
         (operating {} rad/s); 0 = the mode crosses nP in the band\n\n",
        margins.rotor_speed
    );
    out.push_str(&table.render(format));
    out
}
