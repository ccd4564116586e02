//! The design map and the detuning as text (PHYSICS.md §22).

use std::fmt::Write as _;

use schemars::JsonSchema;
use serde::Serialize;

use super::Format;
use super::json::{self, ModelJson};
use super::table::{Cell as TableCell, Table};
use crate::solver::design::{Axis, Cell, DesignParameter};
use crate::solver::detune::{Bound, Detuned};

/// A whole map: its axes' values and every cell, row by row (y outer).
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MapJson<'a> {
    x: AxisJson,
    y: AxisJson,
    harmonics: &'a [u32],
    band_percent: f64,
    /// margin[j][i]: the cell at y j, x i, %.
    margin: Vec<Vec<f64>>,
    /// The mode and the harmonic that set each margin, and the cockpit amplitude at pP.
    mode: Vec<Vec<usize>>,
    harmonic: Vec<Vec<u32>>,
    amplitude: Vec<Vec<f64>>,
}

#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct AxisJson {
    parameter: DesignParameter,
    label: &'static str,
    values: Vec<f64>,
}

impl From<&Axis> for AxisJson {
    fn from(axis: &Axis) -> Self {
        Self {
            parameter: axis.parameter,
            label: axis.parameter.label(),
            values: axis.values(),
        }
    }
}

/// The map of `cells` (row-major, y outer) over `x` and `y`: a table of margins (rows y, columns
/// x), JSON of the axes and grids, or CSV with a row per cell.
pub fn map_report(
    x: &Axis,
    y: &Axis,
    harmonics: &[u32],
    band: f64,
    cells: &[Cell],
    format: Format,
) -> String {
    let (xs, ys) = (x.values(), y.values());
    let rows = |f: &dyn Fn(&Cell) -> f64| -> Vec<Vec<f64>> {
        cells
            .chunks(xs.len().max(1))
            .map(|row| row.iter().map(f).collect())
            .collect()
    };
    match format {
        Format::Json => json::document(
            ModelJson::paper(),
            MapJson {
                x: x.into(),
                y: y.into(),
                harmonics,
                band_percent: 100.0 * band,
                margin: rows(&|c| c.margin),
                mode: cells
                    .chunks(xs.len().max(1))
                    .map(|r| r.iter().map(|c| c.mode).collect())
                    .collect(),
                harmonic: cells
                    .chunks(xs.len().max(1))
                    .map(|r| r.iter().map(|c| c.harmonic).collect())
                    .collect(),
                amplitude: rows(&|c| c.amplitude),
            },
        ),
        Format::Csv => {
            let mut table = Table::new([
                x.parameter.name(),
                y.parameter.name(),
                "margin_percent",
                "mode",
                "harmonic",
                "amplitude_in_per_lb",
            ]);
            for (index, cell) in cells.iter().enumerate() {
                let (i, j) = (index % xs.len().max(1), index / xs.len().max(1));
                table.row([
                    TableCell::from(xs.get(i).copied().unwrap_or(f64::NAN)),
                    ys.get(j).copied().unwrap_or(f64::NAN).into(),
                    cell.margin.into(),
                    cell.mode.into(),
                    cell.harmonic.into(),
                    cell.amplitude.into(),
                ]);
            }
            table.render(format)
        }
        Format::Table => {
            let names: Vec<String> = harmonics.iter().map(|n| format!("{n}P")).collect();
            let mut out = format!(
                "Design map: the smallest margin (%) of any elastic mode from {} over ±{} % of Ω; \
                 rows {}, columns {}\n\n",
                names.join(", "),
                100.0 * band,
                y.parameter.label(),
                x.parameter.label()
            );
            let mut header = vec![format!("{} \\ {}", y.parameter.name(), x.parameter.name())];
            header.extend(xs.iter().map(|v| format!("{v:.4}")));
            let mut table = Table::new(header);
            for (j, row) in cells.chunks(xs.len().max(1)).enumerate() {
                let mut cells: Vec<TableCell> = vec![ys.get(j).copied().unwrap_or(f64::NAN).into()];
                cells.extend(row.iter().map(|c| format!("{:.2}", c.margin).into()));
                table.row(cells);
            }
            out.push_str(&table.render(format));
            out
        }
    }
}

/// The detuning's outcome.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DetuneJson<'a> {
    found: bool,
    target_percent: f64,
    margin_percent: f64,
    /// Each varied parameter: today's value, the one found and its bounds.
    parameters: Vec<VariedJson>,
    distance: f64,
    evaluations: usize,
    solves: usize,
    path: &'a [Vec<f64>],
}

#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct VariedJson {
    parameter: DesignParameter,
    from: f64,
    to: f64,
    low: f64,
    high: f64,
}

/// `detuned` from `start` (the varied parameters today) within `bounds`; `solves` eigen solves
/// in all.
pub fn detune_report(
    bounds: &[Bound],
    start: &[f64],
    target: f64,
    detuned: &Detuned,
    solves: usize,
    format: Format,
) -> String {
    let parameters: Vec<VariedJson> = bounds
        .iter()
        .zip(start)
        .zip(&detuned.values)
        .map(|((b, from), to)| VariedJson {
            parameter: b.parameter,
            from: *from,
            to: *to,
            low: b.low,
            high: b.high,
        })
        .collect();
    if format == Format::Json {
        return json::document(
            ModelJson::paper(),
            DetuneJson {
                found: detuned.found,
                target_percent: target,
                margin_percent: detuned.margin,
                parameters,
                distance: detuned.distance,
                evaluations: detuned.evaluations,
                solves,
                path: &detuned.path,
            },
        );
    }
    let mut table = Table::new(["parameter", "today", "found", "low", "high"]);
    for p in &parameters {
        table.row([
            TableCell::from(p.parameter.name()),
            p.from.into(),
            p.to.into(),
            p.low.into(),
            p.high.into(),
        ]);
    }
    if format == Format::Csv {
        return table.render(format);
    }
    let mut out = if detuned.found {
        format!(
            "The nearest design with a margin of at least {target} %: {:.2} %, at a distance of \
             {:.4} (each parameter scaled by its range)\n\n",
            detuned.margin, detuned.distance
        )
    } else {
        format!(
            "No design within the bounds reaches a margin of {target} %; the largest found is \
             {:.2} %, shown below\n\n",
            detuned.margin
        )
    };
    out.push_str(&table.render(format));
    let _ = writeln!(
        out,
        "\n{} designs evaluated, {solves} eigen solves",
        detuned.evaluations
    );
    out
}
