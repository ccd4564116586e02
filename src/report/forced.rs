//! Reports of the forced motion at one frequency and of the response at nΩ against rotor
//! speed, of either coupled model.

use std::fmt::Write as _;

use serde::Serialize;

use super::table::{Cell, Table};
use super::{Format, to_json};
use crate::analysis::ForcedMotion;
use crate::solver::trends::HarmonicResponse;

#[derive(Serialize)]
struct CoordinateJson {
    coordinate: String,
    amplitude: f64,
    phase_degrees: f64,
}

#[derive(Serialize)]
struct ForcedJson<'a> {
    frequency: f64,
    omega: f64,
    station: &'a crate::solver::response::ResponsePoint,
    coordinates: Vec<CoordinateJson>,
    shares: Vec<(usize, f64)>,
}

/// The forced motion at `frequency` (rad/s) at rotor speed `omega`: each coordinate's
/// amplitude and phase, the response at the station and each mode's share.
pub fn forced_report(motion: &ForcedMotion, frequency: f64, omega: f64, format: Format) -> String {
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
        return to_json(&ForcedJson {
            frequency,
            omega,
            station: &motion.station,
            coordinates,
            shares: motion.shares.clone(),
        });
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
pub fn harmonic_report(response: &HarmonicResponse, format: Format) -> String {
    if format == Format::Json {
        return to_json(response);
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
