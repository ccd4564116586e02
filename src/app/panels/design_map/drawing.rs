//! What the design map draws from its job: the detuning's text, the cell under the pointer,
//! the target's contour and the detuning's path on the axes.

use crate::solver::design::{Axis, Cell, DesignParameter, MapJob};
use crate::solver::detune::{Bound, Detuned};

/// "Found: fuselage-frequency to 106.5, engine-frequency to 122.2: margin 10.00 % (distance
/// 0.34, 335 designs evaluated)".
pub(super) fn detuned_text(bounds: &[Bound], found: &Detuned, target: f64) -> String {
    let changes: Vec<String> = bounds
        .iter()
        .zip(&found.values)
        .map(|(b, v)| format!("{} to {v:.4}", b.parameter.name()))
        .collect();
    if found.found {
        format!(
            "Found: {}: margin {:.2} % (distance {:.3}, {} designs evaluated)",
            changes.join(", "),
            found.margin,
            found.distance,
            found.evaluations
        )
    } else {
        format!(
            "No design within the bounds reaches {target} %: the largest margin is {:.2} % ({})",
            found.margin,
            changes.join(", ")
        )
    }
}

/// The cell under plot point (px, py): its parameter values and its cell.
pub(super) fn cell_at(job: &MapJob, px: f64, py: f64) -> Option<((f64, f64), &Cell)> {
    let (x, y) = (job.grid.x, job.grid.y);
    let index = |v: f64, a: &Axis| -> Option<usize> {
        let t = (v - a.from) / (a.to - a.from);
        (0.0..=1.0)
            .contains(&t)
            .then(|| (t * (a.count - 1) as f64).round() as usize)
    };
    let (i, j) = (index(px, &x)?, index(py, &y)?);
    let cell = job.shown(i, j)?;
    let (vx, vy) = job.grid.point(j * x.count + i);
    Some(((vx, vy), cell))
}

/// Dots where the margin crosses `target` between neighbouring cells.
pub(super) fn contour_points(job: &MapJob, target: f64) -> Vec<[f64; 2]> {
    let (x, y) = (job.grid.x, job.grid.y);
    let (dx, dy) = (
        (x.to - x.from) / (x.count - 1) as f64,
        (y.to - y.from) / (y.count - 1) as f64,
    );
    let mut points = Vec::new();
    for j in 0..y.count {
        for i in 0..x.count {
            let Some(a) = job.shown(i, j) else { continue };
            let here = [x.from + dx * i as f64, y.from + dy * j as f64];
            for (di, dj) in [(1, 0), (0, 1)] {
                if i + di < x.count
                    && j + dj < y.count
                    && let Some(b) = job.shown(i + di, j + dj)
                    && (a.margin - target) * (b.margin - target) < 0.0
                {
                    let t = (target - a.margin) / (b.margin - a.margin);
                    points.push([here[0] + dx * di as f64 * t, here[1] + dy * dj as f64 * t]);
                }
            }
        }
    }
    points
}

/// The detuning's path projected onto the map's axes (a parameter off the map held at today's
/// value), from today's design.
pub(super) fn path_on(
    bounds: &[Bound],
    found: &Detuned,
    x: DesignParameter,
    y: DesignParameter,
    today: (f64, f64),
) -> Vec<[f64; 2]> {
    let pick = |values: &[f64], p: DesignParameter, default: f64| {
        bounds
            .iter()
            .position(|b| b.parameter == p)
            .and_then(|k| values.get(k).copied())
            .unwrap_or(default)
    };
    std::iter::once([today.0, today.1])
        .chain(
            found
                .path
                .iter()
                .map(|v| [pick(v, x, today.0), pick(v, y, today.1)]),
        )
        .collect()
}
