//! Reports of the rotor-speed trends and the forced motion: the forced motion at one
//! frequency and the response at nΩ against rotor speed (of either coupled model), and fig. 6's
//! three-mode approximation against the eight coordinates.

use std::fmt::Write as _;

use super::Format;
use super::json::{self, CoordinateJson, ForcedJson, ModelJson, ShareJson};
use super::table::{Cell, Table};
use crate::analysis::ForcedMotion;
use crate::solver::quantity::above_criterion;
use crate::solver::response::ResponseCurve;
use crate::solver::trends::{HarmonicResponse, ThreeModeComparison};

/// The forced motion at `frequency` (rad/s) at rotor speed `omega`: each coordinate's
/// amplitude and phase, the response at the station and each mode's share.
pub fn forced_report(
    model: ModelJson,
    motion: &ForcedMotion,
    frequency: f64,
    omega: f64,
    format: Format,
) -> String {
    let coordinates: Vec<CoordinateJson> = motion
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, z)| CoordinateJson {
            coordinate: motion.layout.name(i).0,
            amplitude: z.norm(),
            phase_degrees: z.arg().to_degrees(),
        })
        .collect();
    if format == Format::Json {
        let shares = motion
            .shares
            .iter()
            .map(|&(mode, share)| ShareJson { mode, share })
            .collect();
        return json::document(
            model,
            ForcedJson {
                frequency,
                omega,
                station: &motion.station,
                coordinates,
                shares,
            },
        );
    }
    let mut table = Table::new(["coordinate", "amplitude", "phase_deg"]);
    for c in &coordinates {
        table.row([
            Cell::from(c.coordinate.as_str()),
            c.amplitude.into(),
            c.phase_degrees.into(),
        ]);
    }
    if format == Format::Csv {
        return table.render(format);
    }
    let mut out = format!(
        "Forced motion at w = {frequency} rad/s, Omega = {omega} rad/s (per unit force; the \
         motion is Re[q e^(i w t)]); response at the station {:.5e} in/lb\n\n",
        motion.station.amplitude
    );
    out.push_str(&table.render(format));
    out.push_str("\nmodal energy:");
    for (number, share) in motion.shares.iter().take(4) {
        let _ = write!(out, " mode {number} {:.1} %,", 100.0 * share);
    }
    out.pop();
    out.push('\n');
    out
}

/// The response at nΩ against rotor speed.
pub fn harmonic_report(model: ModelJson, response: &HarmonicResponse, format: Format) -> String {
    if format == Format::Json {
        return json::document(model, response);
    }
    let mut table = Table::new(["omega", "in_phase", "out_of_phase", "amplitude"]);
    for (w, p) in response.rotor_speeds.iter().zip(&response.points) {
        table.row([
            Cell::from(*w),
            p.in_phase.into(),
            p.out_of_phase.into(),
            p.amplitude.into(),
        ]);
    }
    if format == Format::Csv {
        return table.render(format);
    }
    format!(
        "Response at {}P (w = {} Omega) against rotor speed Omega, in/lb\n\n{}",
        response.harmonic,
        response.harmonic,
        table.render(format)
    )
}

/// Fig. 6: the three-mode (b1, a1, c1) frequencies against the eight-coordinate modes they
/// approximate, and the difference, at each rotor speed.
pub fn three_mode_report(comparison: &ThreeModeComparison, format: Format) -> String {
    if format == Format::Json {
        return json::document(json::ModelJson::paper(), comparison);
    }
    let mut header = vec!["omega".to_owned()];
    for i in 1..=3 {
        header.push(format!("three_mode{i}"));
    }
    for number in [3, 4, 5] {
        header.push(format!("mode{number}"));
    }
    for i in 1..=3 {
        header.push(format!("difference{i}_percent"));
    }
    let mut table = Table::new(header);
    for (k, w) in comparison.rotor_speeds.iter().enumerate() {
        let three = comparison
            .three_mode
            .get(k)
            .copied()
            .unwrap_or([f64::NAN; 3]);
        let eight = comparison
            .eight_mode
            .get(k)
            .copied()
            .unwrap_or([f64::NAN; 3]);
        let difference = comparison
            .difference_percent
            .get(k)
            .copied()
            .unwrap_or([f64::NAN; 3]);
        let row = std::iter::once(*w)
            .chain(three)
            .chain(eight)
            .chain(difference)
            .map(Cell::from);
        table.row(row);
    }
    if format == Format::Csv {
        return table.render(format);
    }
    format!(
        "Fig. 6: the three-mode approximation (b1, a1, c1 alone, rad/s) against the eight \
         coordinates' modes 3, 4 and 5, and the difference 100 (three/eight - 1) %\n\n{}",
        table.render(format)
    )
}

/// Where a response is above a vibration criterion, a line for the table.
pub fn criterion_text(curve: &ResponseCurve, criterion: f64, unit: &str) -> String {
    let stretches = above_criterion(&curve.points, criterion);
    if stretches.is_empty() {
        return format!("\ncriterion {criterion} {unit}: below it at every forcing frequency\n");
    }
    let shown: Vec<String> = stretches
        .iter()
        .map(|(a, b)| format!("{a:.2}-{b:.2} rad/s"))
        .collect();
    format!(
        "\ncriterion {criterion} {unit}: above it at {}\n",
        shown.join(", ")
    )
}
