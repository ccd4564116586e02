//! Trends at fixed parameters (figs. 4–6) and the vibration-against-rotor-speed curve.

use serde::Serialize;

use super::response::{ResponsePoint, ResponseSettings, response_at};
use super::{Parameters, SolveError, solve, solve_three_mode};
use crate::model::{FieldError, Helicopter};

/// Three-mode against eight-mode frequencies across rotor speeds (fig. 6).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThreeModeComparison {
    /// Rotor speeds Ω, rad/s.
    pub rotor_speeds: Vec<f64>,
    /// The three-mode (b1, a1, c1) frequencies at each speed, rad/s.
    pub three_mode: Vec<[f64; 3]>,
    /// The eight-mode modes numbered 3, 4, 5 (at rest: the first three elastic ones), rad/s.
    pub eight_mode: Vec<[f64; 3]>,
    /// 100 (three/eight − 1), %.
    pub difference_percent: Vec<[f64; 3]>,
}

/// The paper's numbers of the eight-mode modes the three-mode analysis approximates.
const COMPARED_MODES: [usize; 3] = [3, 4, 5];

/// Fig. 6: the three-mode analysis against the eight-mode one.
pub fn three_mode_comparison(
    helicopter: &Helicopter,
    parameters: &Parameters,
    rotor_speeds: &[f64],
) -> Result<ThreeModeComparison, SolveError> {
    let mut comparison = ThreeModeComparison {
        rotor_speeds: rotor_speeds.to_vec(),
        three_mode: Vec::with_capacity(rotor_speeds.len()),
        eight_mode: Vec::with_capacity(rotor_speeds.len()),
        difference_percent: Vec::with_capacity(rotor_speeds.len()),
    };
    for &w in rotor_speeds {
        let p = parameters.with_rotor_speed(w);
        let three = solve_three_mode(helicopter, &p)?.frequencies;
        let modes = solve(helicopter, &p)?;
        let eight = COMPARED_MODES.map(|number| {
            modes
                .elastic
                .iter()
                .find(|m| m.number == number)
                .map_or(f64::NAN, |m| m.frequency)
        });
        comparison.three_mode.push(three);
        comparison.eight_mode.push(eight);
        comparison
            .difference_percent
            .push(std::array::from_fn(|i| 100.0 * (three[i] / eight[i] - 1.0)));
    }
    Ok(comparison)
}

/// The response at the n-per-rev forcing frequency ω = nΩ at each rotor speed — the cockpit
/// vibration against rotor speed a designer wants (n = blade count: blade passage).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HarmonicResponse {
    /// The harmonic n.
    pub harmonic: u32,
    /// Rotor speeds Ω, rad/s.
    pub rotor_speeds: Vec<f64>,
    /// The response at ω = nΩ for each speed.
    pub points: Vec<ResponsePoint>,
}

/// The n-per-rev response across rotor speeds.
pub fn harmonic_response(
    helicopter: &Helicopter,
    parameters: &Parameters,
    settings: &ResponseSettings,
    harmonic: u32,
    rotor_speeds: &[f64],
) -> Result<HarmonicResponse, SolveError> {
    if harmonic == 0 {
        return Err(SolveError::Parameter(FieldError {
            field: "harmonic".into(),
            message: "must be >= 1, got 0".into(),
        }));
    }
    let n = f64::from(harmonic);
    let points = rotor_speeds
        .iter()
        .map(|&w| {
            let p = parameters.with_rotor_speed(w);
            response_at(helicopter, &solve(helicopter, &p)?, settings, n * w)
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(HarmonicResponse {
        harmonic,
        rotor_speeds: rotor_speeds.to_vec(),
        points,
    })
}
