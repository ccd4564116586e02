//! The N-mode synthesis's tables (PHYSICS.md §19): its coupled frequencies with the blades by
//! the Southwell form and exact, its matrices, response, figs. 4–5 and Campbell diagram, and
//! the convergence in N. Each solves what it prints; the CLI only chooses one.

use super::table::{Cell, Table};
use super::{Format, frequency_table, hertz, to_json};
use crate::solver::synthesis::{
    self, BendingModes, BladeModeSource, ComponentModes, SynthesisModes, matrices,
};
use crate::solver::{Condition, Helicopter, Layout, SolveError};

/// The lowest frequencies a table shows.
const SHOWN: usize = 6;

/// The first [`SHOWN`] of `frequencies`, NaN where there are fewer.
fn lowest(frequencies: &[f64]) -> impl Iterator<Item = f64> + '_ {
    (0..SHOWN).map(|i| frequencies.get(i).copied().unwrap_or(f64::NAN))
}

/// `first`, then one column per shown mode named by `name(i)`.
fn columns(first: &str, name: impl Fn(usize) -> String) -> Vec<String> {
    std::iter::once(first.to_owned())
        .chain((1..=SHOWN).map(name))
        .collect()
}

/// Each coupled frequency at Ω = `rotor_speed` by the Southwell form and exact, and the
/// Southwell form's error.
pub fn modes_table(
    helicopter: &Helicopter,
    counts: BendingModes,
    rotor_speed: f64,
    format: Format,
) -> Result<String, SolveError> {
    let [southwell, exact] = synthesis::southwell_and_exact(helicopter, counts, rotor_speed)?;
    let rows: Vec<(f64, Vec<f64>)> = southwell
        .iter()
        .zip(&exact)
        .enumerate()
        .map(|(i, (s, x))| ((i + 1) as f64, vec![*s, *x, 100.0 * (s / x - 1.0)]))
        .collect();
    let header = [
        "mode",
        "southwell_rad_s",
        "exact_rad_s",
        "southwell_error_percent",
    ]
    .map(str::to_owned);
    let title = format!(
        "{counts} bending mode(s) per component from the structural tables, {} coordinates, \
         Omega = {rotor_speed} rad/s; blades by the Southwell form and recomputed at Omega \
         (exact)",
        Layout::from(counts).count()
    );
    Ok(frequency_table(&title, &header, &rows, format))
}

/// M, K₀ and K₂ (K(Ω) = K₀ + Ω² K₂) with the blades by the Southwell form, as JSON rows.
pub fn matrices_json(helicopter: &Helicopter, counts: BendingModes) -> Result<String, SolveError> {
    let modes =
        ComponentModes::from_structure_each(helicopter, counts, BladeModeSource::Southwell, 0.0)?;
    let (mass, at_rest) = matrices(helicopter, &modes, 0.0);
    let (_, at_one) = matrices(helicopter, &modes, 1.0);
    let rows = |m: &nalgebra::DMatrix<f64>| -> Vec<Vec<f64>> {
        m.row_iter().map(|r| r.iter().copied().collect()).collect()
    };
    Ok(to_json(&serde_json::json!({
        "bending_modes": counts,
        "coordinates": modes.layout().count(),
        "mass": rows(&mass),
        "stiffness_at_rest": rows(&at_rest),
        "stiffness_per_omega_squared": rows(&(at_one - &at_rest)),
    })))
}

/// The lowest coupled frequencies against rotor speed, the blades by the Southwell form and
/// exact.
pub fn campbell_table(
    helicopter: &Helicopter,
    counts: BendingModes,
    rotor_speeds: &[f64],
    format: Format,
) -> Result<String, SolveError> {
    let rows = rotor_speeds
        .iter()
        .map(|&omega| {
            let [southwell, exact] = synthesis::southwell_and_exact(helicopter, counts, omega)?;
            Ok((omega, lowest(&southwell).chain(lowest(&exact)).collect()))
        })
        .collect::<Result<Vec<_>, SolveError>>()?;
    let mut header = columns("omega", |i| format!("southwell{i}"));
    header.extend((1..=SHOWN).map(|i| format!("exact{i}")));
    let title = format!(
        "Coupled frequencies (rad/s, ascending; the lowest {SHOWN}) against rotor speed, \
         {counts} bending mode(s) per component: blades by the Southwell form and exact"
    );
    Ok(frequency_table(&title, &header, &rows, format))
}

/// The lowest coupled frequencies (Southwell form) with 1 to `most` modes per component.
pub fn convergence_table(
    helicopter: &Helicopter,
    most: usize,
    rotor_speed: f64,
    format: Format,
) -> Result<String, SolveError> {
    let rows = (1..=most)
        .map(|n| {
            let modes = ComponentModes::from_structure(
                helicopter,
                n,
                BladeModeSource::Southwell,
                rotor_speed,
            )?;
            let f = synthesis::frequencies(helicopter, &modes, rotor_speed)?;
            Ok((n as f64, lowest(&f).collect()))
        })
        .collect::<Result<Vec<_>, SolveError>>()?;
    let header = columns("modes_per_component", |i| format!("mode{i}_rad_s"));
    let title = format!(
        "Coupled frequencies against the bending modes per component (from the structural \
         tables, Southwell form), Omega = {rotor_speed} rad/s"
    );
    Ok(frequency_table(&title, &header, &rows, format))
}

/// The N-mode model's elastic modes at its rotor speed: number, frequency (rad/s, Hz), S/A and
/// each coordinate's coefficient (M-orthonormal, the largest positive), as text or CSV; JSON:
/// the modes as solved.
pub fn coupled_modes_report(layout: Layout, modes: &SynthesisModes, format: Format) -> String {
    if format == Format::Json {
        return to_json(modes);
    }
    let mut header = vec![
        "mode".to_owned(),
        "rad_s".to_owned(),
        "hz".to_owned(),
        "symmetry".to_owned(),
    ];
    header.extend((0..layout.count()).map(|i| layout.name(i).0));
    let mut table = Table::new(header);
    let first = Condition::of(modes.rotor_speed).first_mode_number();
    for (i, mode) in modes.elastic.iter().enumerate() {
        let cells = [
            Cell::from(first + i),
            mode.frequency.into(),
            hertz(mode.frequency).into(),
            format!("{:?}", mode.symmetry).into(),
        ];
        table.row(
            cells
                .into_iter()
                .chain(mode.coefficients.iter().map(|&x| x.into())),
        );
    }
    table.render(format)
}
