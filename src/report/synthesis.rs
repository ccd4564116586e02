//! The N-mode synthesis's tables (PHYSICS.md §19): its coupled frequencies with the blades by
//! the Southwell form and exact, its matrices, response, figs. 4–5 and Campbell diagram, and
//! the convergence in N. Each solves what it prints; the CLI only chooses one.

use super::json::{
    self, ConvergenceJson, ConvergenceRow, ExactCampbellJson, ExactModesJson, MatrixJson,
    ModelJson, ModesJson,
};
use super::table::{Cell, Table};
use super::{Format, frequency_table, hertz, to_json};
use crate::solver::synthesis::{
    self, BendingModes, BladeModeSource, ComponentModes, SynthesisModes, matrices,
};
use crate::solver::{Condition, Helicopter, Layout, Parameters, SolveError};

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
/// Southwell form's error (`tandem modes --bending-modes N --exact-blades`).
pub fn exact_modes_report(
    helicopter: &Helicopter,
    model: ModelJson,
    counts: BendingModes,
    rotor_speed: f64,
    format: Format,
) -> Result<String, SolveError> {
    let [southwell, exact] = synthesis::southwell_and_exact(helicopter, counts, rotor_speed)?;
    let title = format!(
        "{counts} bending mode(s) per component from the structural tables, {} coordinates, \
         Omega = {rotor_speed} rad/s; blades by the Southwell form and recomputed at Omega \
         (exact)",
        model.coordinates.len()
    );
    let doc = ExactModesJson::new(title, rotor_speed, &southwell, &exact);
    if format == Format::Json {
        return Ok(json::document(model, doc));
    }
    let rows: Vec<(f64, Vec<f64>)> = doc
        .modes
        .iter()
        .map(|m| {
            let row = vec![m.southwell_rad_s, m.exact_rad_s, m.southwell_error_percent];
            (m.number as f64, row)
        })
        .collect();
    let header = [
        "mode",
        "southwell_rad_s",
        "exact_rad_s",
        "southwell_error_percent",
    ]
    .map(str::to_owned);
    Ok(frequency_table(&doc.title, &header, &rows, format))
}

/// M, K₀ and K₂ (K(Ω) = K₀ + Ω² K₂) of the synthesis of `modes`, for another tool to solve:
/// JSON, or each matrix as rows under its name.
pub fn matrices_report(
    helicopter: &Helicopter,
    model: ModelJson,
    modes: &ComponentModes,
    rotor_speed: f64,
    format: Format,
) -> String {
    let (mass, at_rest) = matrices(helicopter, modes, 0.0);
    let (_, at_one) = matrices(helicopter, modes, 1.0);
    let rows = |m: &nalgebra::DMatrix<f64>| -> Vec<Vec<f64>> {
        m.row_iter().map(|r| r.iter().copied().collect()).collect()
    };
    let doc = MatrixJson {
        omega: rotor_speed,
        mass: Some(rows(&mass)),
        stiffness_at_rest: Some(rows(&at_rest)),
        stiffness_per_omega_squared: Some(rows(&(at_one - &at_rest))),
        ..MatrixJson::default()
    };
    if format == Format::Json {
        return json::document(model, doc);
    }
    let named = [
        ("mass", &doc.mass),
        ("stiffness_at_rest", &doc.stiffness_at_rest),
        (
            "stiffness_per_omega_squared",
            &doc.stiffness_per_omega_squared,
        ),
    ];
    let mut out = String::new();
    for (name, matrix) in named {
        let mut table =
            Table::new(std::iter::once("row".to_owned()).chain(model.coordinates.iter().cloned()));
        for (coordinate, row) in model.coordinates.iter().zip(matrix.iter().flatten()) {
            let cells = row.iter().map(|&x| Cell::from(x));
            table.row(std::iter::once(Cell::from(coordinate.as_str())).chain(cells));
        }
        if format == Format::Table {
            out.push_str(name);
            out.push('\n');
        }
        out.push_str(&table.render(format));
        out.push('\n');
    }
    out
}

/// The lowest coupled frequencies against rotor speed, the blades by the Southwell form and
/// exact.
pub fn exact_campbell_report(
    helicopter: &Helicopter,
    model: ModelJson,
    counts: BendingModes,
    rotor_speeds: &[f64],
    format: Format,
) -> Result<String, SolveError> {
    let pairs = rotor_speeds
        .iter()
        .map(|&omega| synthesis::southwell_and_exact(helicopter, counts, omega))
        .collect::<Result<Vec<_>, SolveError>>()?;
    if format == Format::Json {
        let title = format!(
            "Coupled frequencies (rad/s, ascending) against rotor speed, {counts} bending \
             mode(s) per component: blades by the Southwell form and exact"
        );
        let (southwell, exact) = pairs.into_iter().map(|[s, x]| (s, x)).unzip();
        let doc = ExactCampbellJson {
            title,
            rotor_speeds: rotor_speeds.to_vec(),
            southwell,
            exact,
        };
        return Ok(json::document(model, doc));
    }
    let rows: Vec<(f64, Vec<f64>)> = rotor_speeds
        .iter()
        .zip(&pairs)
        .map(|(&omega, [s, x])| (omega, lowest(s).chain(lowest(x)).collect()))
        .collect();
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
            Ok(ConvergenceRow {
                modes_per_component: n,
                frequencies: f.into_iter().take(SHOWN).collect(),
            })
        })
        .collect::<Result<Vec<_>, SolveError>>()?;
    let title = format!(
        "Coupled frequencies against the bending modes per component (from the structural \
         tables, Southwell form), Omega = {rotor_speed} rad/s"
    );
    if format == Format::Json {
        return Ok(to_json(&ConvergenceJson {
            title,
            omega: rotor_speed,
            rows,
        }));
    }
    let rows: Vec<(f64, Vec<f64>)> = rows
        .iter()
        .map(|r| {
            (
                r.modes_per_component as f64,
                lowest(&r.frequencies).collect(),
            )
        })
        .collect();
    let header = columns("modes_per_component", |i| format!("mode{i}_rad_s"));
    Ok(frequency_table(&title, &header, &rows, format))
}

/// The synthesis's elastic modes at its rotor speed: number, frequency (rad/s, Hz), S/A and
/// each coordinate's coefficient (M-orthonormal, the largest positive), one row a mode.
fn coupled_modes_table(layout: Layout, modes: &SynthesisModes) -> Table {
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
    table
}

/// The synthesis's modes in `layout`'s coordinates as CSV (the app's export, which has no
/// `model` to write, unlike [`coupled_modes_report`]'s JSON).
pub fn coupled_modes_csv(layout: Layout, modes: &SynthesisModes) -> String {
    coupled_modes_table(layout, modes).render(Format::Csv)
}

/// The modes of `model`'s synthesis, named `title`; `given` the parameters of the given modes
/// (none for the N-mode model's, from the structure).
pub fn coupled_modes_report(
    model: ModelJson,
    title: &str,
    modes: &SynthesisModes,
    given: Option<&Parameters>,
    format: Format,
) -> String {
    let layout = model.layout;
    if format == Format::Json {
        return json::document(model, ModesJson::synthesis(title, layout, modes, given));
    }
    coupled_modes_table(layout, modes).render(format)
}
