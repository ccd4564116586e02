//! Sweeps of the N-mode synthesis: its Campbell diagram against the Southwell form, and
//! figs. 4–5 with N modes per component.

use serde::Serialize;

use super::{BendingModes, BladeModeSource, ComponentModes, Synthesis, frequencies};
use crate::model::FieldError;
use crate::solver::campbell::{BandSpeeds, Margins, per_rev_lines};
use crate::solver::sweep::Swept;
use crate::solver::{Helicopter, Parameters, SolveError};

/// The coupled frequencies at `rotor_speed` with `counts` modes of each component from the
/// structure, blades by the Southwell form and exact (recomputed at Ω): both, ascending.
pub fn southwell_and_exact(
    helicopter: &Helicopter,
    counts: BendingModes,
    rotor_speed: f64,
) -> Result<[Vec<f64>; 2], SolveError> {
    let solve = |blades| {
        let modes = ComponentModes::from_structure_each(helicopter, counts, blades, rotor_speed)?;
        frequencies(helicopter, &modes, rotor_speed)
    };
    Ok([
        solve(BladeModeSource::Southwell)?,
        solve(BladeModeSource::Exact)?,
    ])
}

/// The coupled frequencies against rotor speed from the structural tables, N modes per
/// component, the blades by the Southwell form and exact: the Southwell form's error seen on
/// the Campbell diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StructureCampbell {
    /// The bending modes of each component.
    pub bending_modes: BendingModes,
    pub rotor_speeds: Vec<f64>,
    /// `southwell[k]`: the elastic frequencies at `rotor_speeds[k]`, ascending.
    pub southwell: Vec<Vec<f64>>,
    pub exact: Vec<Vec<f64>>,
}

/// [`StructureCampbell`] with `bending_modes` modes of each component at `rotor_speeds`.
pub fn structure_campbell(
    helicopter: &Helicopter,
    bending_modes: BendingModes,
    rotor_speeds: &[f64],
) -> Result<StructureCampbell, SolveError> {
    let modes = ComponentModes::from_structure_each(
        helicopter,
        bending_modes,
        BladeModeSource::Southwell,
        0.0,
    )?;
    let at_rest = Synthesis::new(helicopter, &modes)?;
    let mut southwell = Vec::with_capacity(rotor_speeds.len());
    let mut exact = Vec::with_capacity(rotor_speeds.len());
    for &omega in rotor_speeds {
        southwell.push(at_rest.frequencies(omega)?);
        let turning = modes.turning(helicopter, bending_modes, omega)?;
        exact.push(frequencies(helicopter, &turning, omega)?);
    }
    Ok(StructureCampbell {
        bending_modes,
        rotor_speeds: rotor_speeds.to_vec(),
        southwell,
        exact,
    })
}

/// Figs. 4 and 5 with N modes per component: at each of `values`, the first fuselage mode's
/// frequency ([`Swept::FuselageFrequency`]) or both blades' first-mode K ([`Swept::Southwell`])
/// set to it, the coupled frequencies at `rotor_speed` (ascending, untracked).
pub fn sweep_first_modes(
    helicopter: &Helicopter,
    base: &ComponentModes,
    swept: Swept,
    values: &[f64],
    rotor_speed: f64,
) -> Result<Vec<Vec<f64>>, SolveError> {
    values
        .iter()
        .map(|&value| {
            if !(value.is_finite() && value >= 0.0) {
                return Err(SolveError::Parameter(FieldError {
                    field: swept.name().into(),
                    message: format!("must be >= 0, got {value}"),
                }));
            }
            let mut modes = base.clone();
            match swept {
                Swept::FuselageFrequency => {
                    if let Some(first) = modes.fuselage.first_mut() {
                        first.frequency = value;
                    }
                }
                Swept::Southwell => {
                    for blade in [&mut modes.front, &mut modes.rear] {
                        if let Some(first) = blade.first_mut() {
                            first.southwell = value;
                        }
                    }
                }
                Swept::RotorSpeed => {
                    return Synthesis::new(helicopter, &modes)?.frequencies(value);
                }
            }
            frequencies(helicopter, &modes, rotor_speed)
        })
        .collect()
}

/// The resonance margins of the N-mode model over `band` around the parameters' Ω, the blades
/// recomputed at each speed (exact), each mode taken by its place in ascending frequency at
/// each speed (not tracked: in a band of a few percent the smallest margin, and where a mode
/// crosses an nP line, are the same either way; which of two crossing modes a margin is
/// credited to may differ).
pub fn synthesis_margins(
    helicopter: &Helicopter,
    counts: BendingModes,
    parameters: &Parameters,
    band: (f64, f64),
    points: usize,
) -> Result<Margins, SolveError> {
    let speeds = BandSpeeds::new(parameters.rotor_speed, band, points)?;
    let base =
        ComponentModes::from_structure_each(helicopter, counts, BladeModeSource::Southwell, 0.0)?;
    let at_speeds = speeds
        .speeds
        .iter()
        .map(|&omega| frequencies(helicopter, &base.turning(helicopter, counts, omega)?, omega))
        .collect::<Result<Vec<_>, SolveError>>()?;
    let count = at_speeds.iter().map(Vec::len).min().unwrap_or(0);
    let curves = (0..count)
        .map(|i| (i + 1, at_speeds.iter().map(|f| f[i]).collect()))
        .collect();
    Ok(speeds.margins(per_rev_lines(helicopter), curves))
}
