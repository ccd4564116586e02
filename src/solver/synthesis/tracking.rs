//! The N-mode model's Campbell diagram with its modes tracked by shape through crossings, as
//! the paper model's is (PHYSICS.md §13): neighbouring speeds' modes matched by the
//! mass-weighted MAC with a small frequency penalty, as one assignment.
//!
//! The blades follow the Southwell form (their modes at rest, stiffened by K Ω²), so the
//! coordinates mean the same at every speed and the MAC compares like with like; the exact
//! blades' frequencies are the Structure overlay's.

use serde::Serialize;

use super::{BendingModes, BladeModeSource, ComponentModes, Synthesis, SynthesisMode};
use crate::solver::modes::Symmetry;
use crate::solver::sweep::{Crossing, assign_modes, crossings_of};
use crate::solver::{Condition, Helicopter, Layout, SolveError};

/// One tracked mode of the N-mode model across rotor speed.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct SynthesisCurve {
    /// ω at each speed, rad/s.
    pub frequencies: Vec<f64>,
    /// S/A at each speed.
    pub symmetry: Vec<Symmetry>,
    /// The coordinate carrying most of it at each speed ([`Layout::name`]).
    pub dominant: Vec<String>,
    /// MAC of the match into each speed (1 at the first).
    pub confidence: Vec<f64>,
}

/// The N-mode model's Campbell diagram, tracked.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SynthesisCampbell {
    pub bending_modes: BendingModes,
    /// Ω, rad/s.
    pub rotor_speeds: Vec<f64>,
    /// One curve per physical mode, numbered by ascending frequency at the first speed.
    pub curves: Vec<SynthesisCurve>,
    /// Curves passing through each other.
    pub crossings: Vec<Crossing>,
}

/// The coupled modes with `counts` modes per component, tracked over `rotor_speeds`
/// (ascending). At rest the flapping pair has zero frequency; its shapes, and so its curves,
/// are those it tends to as Ω → 0, as the paper model's flapping limit.
pub fn tracked_campbell(
    helicopter: &Helicopter,
    counts: BendingModes,
    rotor_speeds: &[f64],
) -> Result<SynthesisCampbell, SolveError> {
    let modes =
        ComponentModes::from_structure_each(helicopter, counts, BladeModeSource::Southwell, 0.0)?;
    tracked_campbell_of(helicopter, &modes, rotor_speeds)
}

/// [`tracked_campbell`] on any component modes (with the model's given ones: the paper's
/// system).
pub fn tracked_campbell_of(
    helicopter: &Helicopter,
    modes: &ComponentModes,
    rotor_speeds: &[f64],
) -> Result<SynthesisCampbell, SolveError> {
    let synthesis = Synthesis::new(helicopter, modes)?;
    let layout = synthesis.layout();
    let mut curves: Vec<SynthesisCurve> = Vec::new();
    // The shapes of each curve at the previous speed, in curve order.
    let mut previous: Vec<Vec<f64>> = Vec::new();
    for (k, &omega) in rotor_speeds.iter().enumerate() {
        let next = &modes_at(&synthesis, omega)?;
        // Row c: curve c; column j: the j-th mode at this speed.
        let order: Vec<usize> = if k == 0 {
            curves = (0..next.len()).map(|_| SynthesisCurve::default()).collect();
            (0..next.len()).collect()
        } else {
            let mac: Vec<Vec<f64>> = previous
                .iter()
                .map(|q| {
                    next.iter()
                        .map(|m| synthesis.mac(q, &m.coefficients))
                        .collect()
                })
                .collect();
            let before: Vec<f64> = curves.iter().map(SynthesisCurve::last_frequency).collect();
            let after: Vec<f64> = next.iter().map(|m| m.frequency).collect();
            assign_modes(&mac, &before, &after)
                .map_err(|why| SolveError::Tracking(format!("at {omega}: {why}")))?
        };
        for (c, (curve, &j)) in curves.iter_mut().zip(&order).enumerate() {
            let mode = next
                .get(j)
                .ok_or_else(|| SolveError::Tracking(format!("at {omega}: a mode went missing")))?;
            let confidence = previous
                .get(c)
                .map_or(1.0, |q| synthesis.mac(q, &mode.coefficients));
            curve.push(
                mode.frequency,
                mode.symmetry,
                layout,
                mode.dominant,
                confidence,
            );
        }
        previous = order
            .iter()
            .filter_map(|&j| next.get(j).map(|m| m.coefficients.clone()))
            .collect();
    }
    let frequencies: Vec<&[f64]> = curves.iter().map(|c| c.frequencies.as_slice()).collect();
    let crossings = crossings_of(&frequencies, rotor_speeds);
    Ok(SynthesisCampbell {
        bending_modes: BendingModes {
            fuselage: layout.fuselage,
            front: layout.front,
            rear: layout.rear,
        },
        rotor_speeds: rotor_speeds.to_vec(),
        curves,
        crossings,
    })
}

impl SynthesisCurve {
    fn last_frequency(&self) -> f64 {
        self.frequencies.last().copied().unwrap_or(0.0)
    }

    fn push(
        &mut self,
        frequency: f64,
        symmetry: Symmetry,
        layout: Layout,
        dominant: usize,
        confidence: f64,
    ) {
        self.frequencies.push(frequency);
        self.symmetry.push(symmetry);
        self.dominant.push(layout.name(dominant).0);
        self.confidence.push(confidence);
    }
}

/// The elastic modes at Ω, ascending, one per curve at every speed: at rest (below
/// [`Condition::MIN_ROTOR_SPEED`]) the shapes of the slowest turning speed, the flapping pair's
/// frequency 0 and the others' the frequencies at rest.
fn modes_at(synthesis: &Synthesis, omega: f64) -> Result<Vec<SynthesisMode>, SolveError> {
    if Condition::of(omega) == Condition::Rotating {
        return Ok(synthesis.modes(omega)?.elastic);
    }
    let mut modes = synthesis.modes(Condition::MIN_ROTOR_SPEED)?.elastic;
    let flapping = Condition::AtRest.rigid_body_count() - Condition::Rotating.rigid_body_count();
    let at_rest = synthesis.frequencies(omega)?;
    for (i, mode) in modes.iter_mut().enumerate() {
        mode.frequency = match i.checked_sub(flapping) {
            None => 0.0,
            Some(j) => at_rest.get(j).copied().unwrap_or(mode.frequency),
        };
    }
    Ok(modes)
}
