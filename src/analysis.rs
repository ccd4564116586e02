//! Everything the app shows, computed in one call from a helicopter and the slider values.
//!
//! This is the per-frame bundle: when a slider moves, the app calls [`analyse_from`] with the
//! previous result and draws the new one; nothing else is solved. Its cost is benchmarked
//! (`cargo bench --bench solve`): `frame_bundle` for everything, `frame_rotor_speed_drag` for
//! what changes while Ω is dragged.

use serde::{Deserialize, Serialize};

use crate::ranges;
use crate::solver::campbell::{Campbell, Margins, campbell, margins};
use crate::solver::response::{
    Method, ResponseCurve, ResponsePoint, ResponseSettings, response_curve,
};
use crate::solver::structure::{BladeModes, FuselageBendingMode, PreparedBlade, fuselage_modes};
use crate::solver::sweep::{Swept, TrackedSweep, sweep};
use crate::solver::synthesis::{
    BendingModes, BladeModeSource, ComponentModes, StructureCampbell, Synthesis, SynthesisModes,
    structure_campbell,
};
use crate::solver::trends::{RotorSpeedTrends, rotor_speed_trends};
use crate::solver::{
    Condition, Helicopter, Modes, Parameters, ReducedMatrix, SolveError, linspace, reduced_matrix,
    solve,
};

/// Ranges and resolutions of the plots.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AnalysisSettings {
    /// Rotor speeds of the Campbell diagram and the rotor-speed trends, rad/s.
    pub rotor_speed_range: (f64, f64),
    /// Points of the Campbell diagram.
    pub campbell_points: usize,
    /// Forcing frequencies of the response curves, rad/s.
    pub forcing_range: (f64, f64),
    /// Points of each response curve.
    pub response_points: usize,
    /// Points of each trend (figs. 4–6, blade-passage response).
    pub trend_points: usize,
    /// Fuselage bending frequencies of fig. 4, rad/s.
    pub fuselage_range: (f64, f64),
    /// Southwell coefficients of fig. 5.
    pub southwell_range: (f64, f64),
    /// Response station and method; the trend uses `response.case`.
    pub response: ResponseSettings,
    /// Half-width of the operating band for the margins, as a fraction of Ω.
    pub band: f64,
    /// Bending modes of each component on the structural Campbell overlay (1 …
    /// [`CONVERGENCE_MODES`] each).
    #[serde(default = "one_each")]
    pub structure_modes: BendingModes,
}

const fn one_each() -> BendingModes {
    BendingModes::all(1)
}

impl AnalysisSettings {
    /// The response curves' forcing frequencies (without 0 in the full method: a free body has
    /// no steady response to a static force).
    pub fn forcing_frequencies(&self) -> Vec<f64> {
        let (from, to) = self.forcing_range;
        let mut forcing = linspace(from, to, self.response_points);
        if self.response.method == Method::Full {
            forcing.retain(|w| *w > 0.0);
        }
        forcing
    }

    /// The same ranges and resolutions (everything but the response settings and the
    /// structural overlay's modes).
    pub fn same_grids(&self, other: &Self) -> bool {
        Self {
            response: other.response,
            structure_modes: other.structure_modes,
            ..*self
        } == *other
    }
}

impl Default for AnalysisSettings {
    fn default() -> Self {
        Self {
            rotor_speed_range: ranges::ROTOR_SPEED,
            campbell_points: ranges::CAMPBELL_POINTS,
            forcing_range: ranges::FORCING_FREQUENCY,
            response_points: ranges::RESPONSE_POINTS,
            trend_points: ranges::TREND_POINTS,
            fuselage_range: ranges::FUSELAGE_BENDING_FREQUENCY,
            southwell_range: ranges::SOUTHWELL,
            response: ResponseSettings::PAPER,
            band: ranges::MARGIN_BAND,
            structure_modes: BendingModes::all(1),
        }
    }
}

/// The whole numerical content of the app at one set of parameters.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Analysis {
    /// The parameters solved for.
    pub parameters: Parameters,
    /// The ranges and resolutions used.
    pub settings: AnalysisSettings,
    /// Natural modes at the current parameters.
    pub modes: Modes,
    /// The reduced matrix A13.
    pub reduced: ReducedMatrix,
    /// Fig. 2.
    pub campbell: Campbell,
    /// The response curve of `settings.response` (its load case, station and method).
    pub response: ResponseCurve,
    /// Fig. 4: frequencies against ω_f1.
    pub fuselage_trend: TrackedSweep,
    /// Fig. 5: frequencies against K.
    pub southwell_trend: TrackedSweep,
    /// Fig. 6 (three-mode against eight-mode) and the cockpit response at the front rotor's
    /// blade-passage frequency against rotor speed.
    pub rotor_speed_trends: RotorSpeedTrends,
    /// Resonance margins around the operating speed (none at Ω = 0).
    pub margins: Option<Margins>,
    /// What the structural tables give, if the model has them (PHYSICS.md §18–§19).
    pub structure: Option<StructureAnalysis>,
}

/// Bending modes shown per component, and the most used in the convergence.
pub const STRUCTURE_MODES: usize = 3;
pub const CONVERGENCE_MODES: usize = 4;
/// Rotor speeds of the Campbell diagram's structural overlay.
pub const STRUCTURE_CAMPBELL_POINTS: usize = 21;

/// The component modes computed from the model's structural tables, and what the coupled
/// model makes of them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StructureAnalysis {
    /// Each rotor's blade modes at Ω, if it has a structure.
    pub front: Option<BladeModes>,
    pub rear: Option<BladeModes>,
    /// The blades at rest, kept for the next Ω.
    #[serde(skip)]
    prepared: [Option<PreparedBlade>; 2],
    /// The fuselage's free-free modes, if it has a structure.
    pub fuselage: Option<Vec<FuselageBendingMode>>,
    /// With every component's structure: its [`CONVERGENCE_MODES`] modes at rest, with their
    /// ordinates at the model's stations and the blades' Rayleigh Southwell coefficients.
    pub component_modes: Option<ComponentModes>,
    /// The syntheses of [`Self::convergence`], kept for the next Ω.
    #[serde(skip)]
    syntheses: Vec<Synthesis>,
    /// With every component's structure: the coupled frequencies at Ω for 1 …
    /// [`CONVERGENCE_MODES`] modes per component (Southwell form), `convergence[n - 1]`.
    pub convergence: Option<Vec<Vec<f64>>>,
    /// With every component's structure: Southwell form against exact blades over Ω.
    pub campbell: Option<StructureCampbell>,
    /// The Southwell-form synthesis of `campbell`'s modes per component, kept for the next Ω.
    #[serde(skip)]
    southwell: Option<Synthesis>,
    /// With every component's structure: the coupled modes at Ω with
    /// [`AnalysisSettings::structure_modes`] per component.
    pub coupled: Option<CoupledModes>,
}

/// The coupled modes at Ω with N modes per component from the structure, the blades'
/// recomputed at Ω (exact), and what they give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CoupledModes {
    /// The modes per component.
    pub bending_modes: BendingModes,
    /// The modes at Ω.
    pub modes: SynthesisModes,
    /// The same elastic frequencies with the blades by the Southwell form, ascending.
    pub southwell: Vec<f64>,
    /// The response of [`AnalysisSettings::response`] at the analysis's forcing frequencies.
    pub response: Vec<ResponsePoint>,
    /// The synthesis solved, to draw its modes.
    #[serde(skip)]
    pub synthesis: Synthesis,
}

/// A rotor's blade prepared at rest, if it has a structure.
fn prepare(rotor: &crate::model::Rotor) -> Result<Option<PreparedBlade>, SolveError> {
    rotor
        .structure
        .as_ref()
        .map(|_| PreparedBlade::new(rotor, CONVERGENCE_MODES))
        .transpose()
}

impl StructureAnalysis {
    /// Its Campbell overlay and Southwell-form synthesis, if made for these counts.
    fn campbell_of(&self, counts: BendingModes) -> Option<(StructureCampbell, Synthesis)> {
        let campbell = self
            .campbell
            .as_ref()
            .filter(|c| c.bending_modes == counts)?;
        Some((campbell.clone(), self.southwell.clone()?))
    }

    /// `None` if no component has a structure; parts of `previous` that do not depend on Ω
    /// are reused.
    fn new(
        helicopter: &Helicopter,
        parameters: &Parameters,
        settings: &AnalysisSettings,
        forcing: &[f64],
        previous: Option<&Self>,
    ) -> Result<Option<Self>, SolveError> {
        let omega = parameters.rotor_speed;
        settings
            .structure_modes
            .validate(CONVERGENCE_MODES)
            .map_err(SolveError::Parameter)?;
        let model = &helicopter.model;
        let rotors = [&model.rotor.front, &model.rotor.rear];
        let any =
            rotors.iter().any(|r| r.structure.is_some()) || model.fuselage.structure.is_some();
        if !any {
            return Ok(None);
        }
        let prepared = match previous {
            Some(p) => p.prepared.clone(),
            None => [prepare(&model.rotor.front)?, prepare(&model.rotor.rear)?],
        };
        let at_omega =
            |blade: &Option<PreparedBlade>| blade.as_ref().map(|b| b.at(omega)).transpose();
        let fuselage = match previous {
            Some(p) => p.fuselage.clone(),
            None => structural_fuselage_modes(helicopter)?,
        };
        let (front, rear) = (at_omega(&prepared[0])?, at_omega(&prepared[1])?);
        let complete = rotors.iter().all(|r| r.structure.is_some()) && fuselage.is_some();
        let parts = if complete {
            Some(Synthesized::new(
                helicopter,
                parameters,
                settings,
                forcing,
                previous,
                front.as_ref().zip(rear.as_ref()),
            )?)
        } else {
            None
        };
        let (component_modes, syntheses, convergence, campbell, southwell, coupled) = match parts {
            Some(p) => (
                Some(p.modes),
                p.syntheses,
                Some(p.convergence),
                Some(p.campbell),
                Some(p.southwell),
                Some(p.coupled),
            ),
            None => (None, Vec::new(), None, None, None, None),
        };
        Ok(Some(Self {
            front,
            rear,
            prepared,
            fuselage,
            component_modes,
            syntheses,
            convergence,
            campbell,
            southwell,
            coupled,
        }))
    }
}

/// The fuselage's free-free modes from its structure, if it has one.
fn structural_fuselage_modes(
    helicopter: &Helicopter,
) -> Result<Option<Vec<FuselageBendingMode>>, SolveError> {
    let fuselage = &helicopter.model.fuselage;
    fuselage
        .structure
        .as_ref()
        .map(|_| fuselage_modes(fuselage, helicopter.fuselage.hub_distance, STRUCTURE_MODES))
        .transpose()
}

/// What a model with every component's structure adds: the parts of [`StructureAnalysis`]
/// that need all three.
struct Synthesized {
    modes: ComponentModes,
    syntheses: Vec<Synthesis>,
    convergence: Vec<Vec<f64>>,
    campbell: StructureCampbell,
    southwell: Synthesis,
    coupled: CoupledModes,
}

impl Synthesized {
    /// At the parameters' Ω, what does not depend on it taken from `previous`; `blades`: the
    /// blades' modes already solved at Ω, if any.
    fn new(
        helicopter: &Helicopter,
        parameters: &Parameters,
        settings: &AnalysisSettings,
        forcing: &[f64],
        previous: Option<&StructureAnalysis>,
        blades: Option<(&BladeModes, &BladeModes)>,
    ) -> Result<Self, SolveError> {
        let omega = parameters.rotor_speed;
        let (rotor_speed_range, bending_modes) =
            (settings.rotor_speed_range, settings.structure_modes);
        let modes = match previous.and_then(|p| p.component_modes.clone()) {
            Some(m) => m,
            None => ComponentModes::from_structure(
                helicopter,
                CONVERGENCE_MODES,
                BladeModeSource::Southwell,
                0.0,
            )?,
        };
        // The syntheses for N = 1 … do not depend on Ω: prepared once per model.
        let syntheses = match previous.filter(|p| !p.syntheses.is_empty()) {
            Some(p) => p.syntheses.clone(),
            None => (1..=CONVERGENCE_MODES)
                .map(|n| Synthesis::new(helicopter, &modes.truncated(n)))
                .collect::<Result<Vec<_>, _>>()?,
        };
        let convergence = syntheses
            .iter()
            .map(|s| s.frequencies(omega))
            .collect::<Result<Vec<_>, _>>()?;
        let (campbell, southwell) =
            if let Some(kept) = previous.and_then(|p| p.campbell_of(bending_modes)) {
                kept
            } else {
                let (low, high) = rotor_speed_range;
                let speeds = linspace(low, high, STRUCTURE_CAMPBELL_POINTS);
                (
                    structure_campbell(helicopter, bending_modes, &speeds)?,
                    Synthesis::new(helicopter, &modes.truncated_each(bending_modes))?,
                )
            };
        // The blades at Ω are the Structure tab's, solved once for both.
        let solved =
            blades.and_then(|(front, rear)| modes.turning_from(front, rear, bending_modes, omega));
        let turning = match solved {
            Some(turning) => turning,
            None => modes.turning(helicopter, bending_modes, omega)?,
        };
        // With the same N for all three, the convergence has the Southwell form's frequencies.
        let same = bending_modes.largest();
        let southwell_frequencies = match same.checked_sub(1).and_then(|i| convergence.get(i)) {
            Some(f) if bending_modes == BendingModes::all(same) => f.clone(),
            _ => southwell.frequencies(omega)?,
        };
        let coupled = CoupledModes::new(
            helicopter,
            &turning,
            bending_modes,
            southwell_frequencies,
            parameters,
            &settings.response,
            forcing,
        )?;
        Ok(Self {
            modes,
            syntheses,
            convergence,
            campbell,
            southwell,
            coupled,
        })
    }
}

impl CoupledModes {
    /// The modes at the parameters' Ω from the component modes there (`turning`: the blades'
    /// recomputed at Ω); `southwell`: the Southwell form's frequencies there.
    fn new(
        helicopter: &Helicopter,
        turning: &ComponentModes,
        bending_modes: BendingModes,
        southwell: Vec<f64>,
        parameters: &Parameters,
        response: &ResponseSettings,
        forcing: &[f64],
    ) -> Result<Self, SolveError> {
        let omega = parameters.rotor_speed;
        let synthesis = Synthesis::new(helicopter, turning)?;
        let modes = synthesis.modes(omega)?;
        let response =
            synthesis.response_curve(&modes, response, parameters.structural_damping, forcing)?;
        Ok(Self {
            bending_modes,
            modes,
            southwell,
            response,
            synthesis,
        })
    }
}

/// An input of the analysis besides the helicopter and the grids: what each output kept from
/// one analysis to the next declares it depends on, once, in the constants below.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Input {
    RotorSpeed,
    FuselageFrequency,
    /// Both rotors' K.
    Southwell,
    StructuralDamping,
    /// Load case, hub forces, station and method.
    Response,
}

impl Input {
    /// The Campbell diagram: everything but Ω (it sweeps Ω), g_h and the response.
    const CAMPBELL: &[Self] = &[Self::FuselageFrequency, Self::Southwell];
    /// Fig. 4 sweeps ω_f1.
    const FUSELAGE_TREND: &[Self] = &[Self::RotorSpeed, Self::Southwell];
    /// Fig. 5 sweeps K.
    const SOUTHWELL_TREND: &[Self] = &[Self::RotorSpeed, Self::FuselageFrequency];
    /// The blade-passage response against Ω.
    const ROTOR_SPEED_TRENDS: &[Self] = &[
        Self::FuselageFrequency,
        Self::Southwell,
        Self::StructuralDamping,
        Self::Response,
    ];
    /// The band around Ω.
    const MARGINS: &[Self] = &[Self::RotorSpeed, Self::FuselageFrequency, Self::Southwell];

    /// Whether this input is the same now as for `before`.
    fn same(self, before: &Analysis, parameters: &Parameters, settings: &AnalysisSettings) -> bool {
        let (p, q) = (&before.parameters, parameters);
        match self {
            Self::RotorSpeed => p.rotor_speed == q.rotor_speed,
            Self::FuselageFrequency => p.fuselage_bending_frequency == q.fuselage_bending_frequency,
            Self::Southwell => {
                [p.southwell_front, p.southwell_rear] == [q.southwell_front, q.southwell_rear]
            }
            Self::StructuralDamping => p.structural_damping == q.structural_damping,
            Self::Response => before.settings.response == settings.response,
        }
    }
}

/// The margins over the band ±`band` Ω around Ω (none at rest: there is no band).
fn margins_around(
    helicopter: &Helicopter,
    parameters: &Parameters,
    band: f64,
) -> Result<Option<Margins>, SolveError> {
    let omega = parameters.rotor_speed;
    if Condition::of(omega) != Condition::Rotating {
        return Ok(None);
    }
    let band = (omega * (1.0 - band), omega * (1.0 + band));
    margins(helicopter, parameters, band, ranges::MARGIN_POINTS).map(Some)
}

/// Computes everything the app shows.
pub fn analyse(
    helicopter: &Helicopter,
    parameters: &Parameters,
    settings: &AnalysisSettings,
) -> Result<Analysis, SolveError> {
    analyse_from(helicopter, parameters, settings, None)
}

/// The same as [`analyse`], reusing the parts of `previous` (an analysis of the same helicopter)
/// whose inputs did not change: dragging Ω leaves the Campbell diagram and the rotor-speed
/// trends as they were, dragging ω_f1 leaves fig. 4. The result equals a full [`analyse`].
pub fn analyse_from(
    helicopter: &Helicopter,
    parameters: &Parameters,
    settings: &AnalysisSettings,
    previous: Option<&Analysis>,
) -> Result<Analysis, SolveError> {
    // A changed load case or method only recomputes what depends on them.
    let previous = previous.filter(|a| a.settings.same_grids(settings));
    let reuse = |depends: &[Input]| {
        previous.filter(|a| depends.iter().all(|i| i.same(a, parameters, settings)))
    };
    let modes = solve(helicopter, parameters)?;
    let (lo, hi) = settings.rotor_speed_range;
    let campbell = match reuse(Input::CAMPBELL) {
        Some(a) => a.campbell.clone(),
        None => campbell(
            helicopter,
            parameters,
            &linspace(lo, hi, settings.campbell_points),
        )?,
    };
    let forcing = settings.forcing_frequencies();
    let response = response_curve(helicopter, &modes, &settings.response, &forcing)?;
    let n = settings.trend_points;
    let trend = |swept, (from, to)| sweep(helicopter, parameters, swept, &linspace(from, to, n));
    let fuselage_trend = match reuse(Input::FUSELAGE_TREND) {
        Some(a) => a.fuselage_trend.clone(),
        None => trend(Swept::FuselageFrequency, settings.fuselage_range)?,
    };
    let southwell_trend = match reuse(Input::SOUTHWELL_TREND) {
        Some(a) => a.southwell_trend.clone(),
        None => trend(Swept::Southwell, settings.southwell_range)?,
    };
    let rotor_speed_trends = match reuse(Input::ROTOR_SPEED_TRENDS) {
        Some(a) => a.rotor_speed_trends.clone(),
        None => rotor_speed_trends(
            helicopter,
            parameters,
            &settings.response,
            helicopter.model.rotor.front.blades,
            &linspace(lo, hi, n),
        )?,
    };
    let margins = match reuse(Input::MARGINS) {
        Some(a) => a.margins.clone(),
        None => margins_around(helicopter, parameters, settings.band)?,
    };
    let structure = StructureAnalysis::new(
        helicopter,
        parameters,
        settings,
        &forcing,
        previous.and_then(|a| a.structure.as_ref()),
    )?;
    Ok(Analysis {
        parameters: *parameters,
        settings: *settings,
        reduced: reduced_matrix(helicopter, parameters)?,
        modes,
        campbell,
        response,
        fuselage_trend,
        southwell_trend,
        rotor_speed_trends,
        margins,
        structure,
    })
}
