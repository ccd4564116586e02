//! What each coupled model gives the plots, and the queries that solve a model again: the
//! paper's model with its given modes, or the N-mode model from the structure (PHYSICS.md
//! §19), which the plots then show with the paper's as a ghost.

use std::sync::Arc;

use nalgebra::Complex;
use serde::Serialize;

use super::{AnalysisSettings, Dependencies, Input, Kept};
use crate::ranges;
use crate::solver::campbell::{Campbell, Margins, campbell, margins};
use crate::solver::layout::Layout;
use crate::solver::response::{ResponseCurve, ResponsePoint, ResponseSettings, response_curve};
use crate::solver::shape::Deflections;
use crate::solver::sweep::{Swept, TrackedSweep, sweep};
use crate::solver::synthesis::{
    Synthesis, SynthesisModes, harmonic_response_of, synthesis_campbell, synthesis_margins,
    synthesis_trend, turning_modes,
};
use crate::solver::trends::{RotorSpeedTrends, rotor_speed_trends};
use crate::solver::{Coefficients, Condition, Helicopter, Modes, Parameters, SolveError, linspace};

/// The plots' content from one coupled model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Outputs {
    /// Fig. 2.
    pub campbell: Campbell,
    /// The response curve of `settings.response` (its load case, station and method).
    pub response: ResponseCurve,
    /// Fig. 4: frequencies against ω_f1 (the N-mode model: the fuselage's EI scaled).
    pub fuselage_trend: TrackedSweep,
    /// Fig. 5: frequencies against K (the N-mode model: both blades' first-mode K).
    pub southwell_trend: TrackedSweep,
    /// Fig. 6 (three-mode against eight-mode, the paper model's in both) and the cockpit
    /// response at the front rotor's blade-passage frequency against rotor speed.
    pub rotor_speed_trends: RotorSpeedTrends,
    /// Resonance margins around the operating speed (none at Ω = 0).
    pub margins: Option<Margins>,
    /// The N-mode model's modes at the trends' turning speeds, kept for the blade-passage
    /// response of the next load case or g_h (none for the paper's model).
    #[serde(skip)]
    pub turning: Option<Arc<Vec<SynthesisModes>>>,
}

/// The band ±`band` Ω around Ω (none at rest: there is no band).
fn band_around(parameters: &Parameters, band: f64) -> Option<(f64, f64)> {
    let omega = parameters.rotor_speed;
    (Condition::of(omega) == Condition::Rotating)
        .then_some((omega * (1.0 - band), omega * (1.0 + band)))
}

impl Outputs {
    /// The paper model's, at `modes`' parameters; the parts of `kept` whose inputs did not
    /// change are reused.
    pub(super) fn given(
        helicopter: &Helicopter,
        modes: &Modes,
        settings: &AnalysisSettings,
        forcing: &[f64],
        kept: Option<Kept<'_>>,
    ) -> Result<Self, SolveError> {
        let parameters = &modes.parameters;
        let Dependencies {
            campbell: on_campbell,
            fuselage_trend: on_fuselage,
            southwell_trend: on_southwell,
            rotor_speed_trends: on_rotor_speed,
            margins: on_margins,
        } = Input::GIVEN;
        let reuse = |depends| kept.and_then(|k| k.unless_changed(depends));
        let (lo, hi) = settings.rotor_speed_range;
        let campbell = match reuse(on_campbell) {
            Some(a) => a.campbell.clone(),
            None => campbell(
                helicopter,
                parameters,
                &linspace(lo, hi, settings.campbell_points),
            )?,
        };
        let n = settings.trend_points;
        let trend =
            |swept, (from, to)| sweep(helicopter, parameters, swept, &linspace(from, to, n));
        let fuselage_trend = match reuse(on_fuselage) {
            Some(a) => a.fuselage_trend.clone(),
            None => trend(Swept::FuselageFrequency, settings.fuselage_range)?,
        };
        let southwell_trend = match reuse(on_southwell) {
            Some(a) => a.southwell_trend.clone(),
            None => trend(Swept::Southwell, settings.southwell_range)?,
        };
        let rotor_speed_trends = match reuse(on_rotor_speed) {
            Some(a) => a.rotor_speed_trends.clone(),
            None => rotor_speed_trends(
                helicopter,
                parameters,
                &settings.response,
                helicopter.model.rotor.front.blades,
                &linspace(lo, hi, n),
            )?,
        };
        let margins = match reuse(on_margins) {
            Some(a) => a.margins.clone(),
            None => band_around(parameters, settings.band)
                .map(|band| margins(helicopter, parameters, band, ranges::MARGIN_POINTS))
                .transpose()?,
        };
        Ok(Self {
            campbell,
            response: response_curve(helicopter, modes, &settings.response, forcing)?,
            fuselage_trend,
            southwell_trend,
            rotor_speed_trends,
            margins,
            turning: None,
        })
    }

    /// The N-mode model `synthesis`'s (fig. 6 the paper model's, from `paper`), and its modes
    /// at Ω; the parts of `kept` whose inputs did not change are reused.
    pub(super) fn structural(
        helicopter: &Helicopter,
        synthesis: &Synthesis,
        parameters: &Parameters,
        settings: &AnalysisSettings,
        forcing: &[f64],
        paper: &Self,
        kept: Option<Kept<'_>>,
    ) -> Result<(Self, SynthesisModes), SolveError> {
        let omega = parameters.rotor_speed;
        let Dependencies {
            campbell: on_campbell,
            fuselage_trend: on_fuselage,
            southwell_trend: on_southwell,
            rotor_speed_trends: on_rotor_speed,
            margins: on_margins,
        } = Input::STRUCTURE;
        let reuse = |depends| kept.and_then(|k| k.unless_changed(depends));
        let (lo, hi) = settings.rotor_speed_range;
        let campbell = match reuse(on_campbell) {
            Some(a) => a.campbell.clone(),
            None => synthesis_campbell(
                helicopter,
                synthesis,
                &linspace(lo, hi, settings.campbell_points),
            )?,
        };
        let n = settings.trend_points;
        // Each point of figs. 4–5 is an eigenproblem with vectors of 5 + 3N coordinates, redone
        // whenever Ω moves: half the paper model's points (31 of 61: every 4 rad/s in ω_f1,
        // 0.4 in K) keep a drag within a frame (docs/PERFORMANCE.md).
        let swept_points = n.div_ceil(2);
        let trend = |swept, (from, to)| {
            let values = linspace(from, to, swept_points);
            synthesis_trend(helicopter, synthesis, swept, &values, omega)
        };
        let fuselage_trend = match reuse(on_fuselage) {
            Some(a) => a.fuselage_trend.clone(),
            None => trend(Swept::FuselageFrequency, settings.fuselage_range)?,
        };
        let southwell_trend = match reuse(on_southwell) {
            Some(a) => a.southwell_trend.clone(),
            None => trend(Swept::Southwell, settings.southwell_range)?,
        };
        let turning = match reuse(&[Input::StructureModes]).and_then(|a| a.turning.clone()) {
            Some(modes) => modes,
            None => Arc::new(turning_modes(synthesis, &linspace(lo, hi, n))?),
        };
        let rotor_speed_trends = match reuse(on_rotor_speed) {
            Some(a) => a.rotor_speed_trends.clone(),
            None => RotorSpeedTrends {
                three_mode: paper.rotor_speed_trends.three_mode.clone(),
                harmonic: harmonic_response_of(
                    synthesis,
                    &turning,
                    &settings.response,
                    parameters.structural_damping,
                    helicopter.model.rotor.front.blades,
                )?,
            },
        };
        let margins = match reuse(on_margins) {
            Some(a) => a.margins.clone(),
            None => band_around(parameters, settings.band)
                .map(|band| {
                    synthesis_margins(helicopter, synthesis, omega, band, ranges::MARGIN_POINTS)
                })
                .transpose()?,
        };
        let modes = synthesis.modes(omega)?;
        let response = synthesis.response_curve(
            &modes,
            &settings.response,
            parameters.structural_damping,
            forcing,
        )?;
        let outputs = Self {
            campbell,
            response,
            fuselage_trend,
            southwell_trend,
            rotor_speed_trends,
            margins,
            turning: Some(turning),
        };
        Ok((outputs, modes))
    }
}

/// The coupled model a query solves.
#[derive(Debug, Clone, Copy)]
pub enum Model<'a> {
    /// The paper's eight coordinates with the given modes.
    Given,
    /// The N-mode model.
    Structure(&'a Synthesis),
}

/// The forced motion at one frequency, of either model.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcedMotion {
    /// The coordinates of `coordinates`.
    pub layout: Layout,
    /// Every coordinate's complex amplitude q: the motion is Re[q e^{iωt}].
    pub coordinates: Vec<Complex<f64>>,
    /// The deflection fields of Re q and Im q: the motion at phase φ is
    /// `real` cos φ − `imaginary` sin φ.
    pub deflections: [Deflections; 2],
    /// The response at the settings' station.
    pub station: ResponsePoint,
    /// (mode number, share of the modal energy |η_r|² M_r), the largest first.
    pub shares: Vec<(usize, f64)>,
}

/// The forced motion of `model` at `frequency` under `settings`' hub forces, at the
/// parameters' Ω and g_h: the query the mode-shape panel and `tandem forced` share.
pub fn forced_motion(
    helicopter: &Helicopter,
    model: Model<'_>,
    parameters: &Parameters,
    settings: &ResponseSettings,
    frequency: f64,
) -> Result<ForcedMotion, SolveError> {
    match model {
        Model::Given => {
            let modes = crate::solver::solve(helicopter, parameters)?;
            let motion =
                crate::solver::response::forced_motion(helicopter, &modes, settings, frequency)?;
            let part = |f: fn(&Complex<f64>) -> f64| {
                Deflections::of(
                    helicopter,
                    &Coefficients(std::array::from_fn(|i| f(&motion.coordinates[i]))),
                )
            };
            Ok(ForcedMotion {
                layout: Layout::PAPER,
                deflections: [part(|z| z.re), part(|z| z.im)],
                coordinates: motion.coordinates.iter().copied().collect(),
                station: motion.station,
                shares: motion.shares,
            })
        }
        Model::Structure(synthesis) => {
            let modes = synthesis.modes(parameters.rotor_speed)?;
            let damping = parameters.structural_damping;
            let motion = synthesis.forced_motion(&modes, settings, damping, frequency)?;
            let part = |f: fn(&Complex<f64>) -> f64| {
                synthesis.deflections(&motion.coordinates.iter().map(f).collect::<Vec<_>>())
            };
            Ok(ForcedMotion {
                layout: synthesis.layout(),
                deflections: [part(|z| z.re), part(|z| z.im)],
                coordinates: motion.coordinates,
                station: motion.station,
                shares: motion.shares,
            })
        }
    }
}
