//! The compute layer: the one analysis the panels draw, made again only when what it depends
//! on changed ([`Compute::update`]), keeping the parts of the last one that still hold; and
//! the queries at the forcing frequency ([`AtForcing`]), made again only when the analysis,
//! the frequency or the absorbers tuned change. No panel solves: they read these.

use crate::analysis::{
    self, Analysis, AnalysisSettings, Basis, ForcedMotion, Parts, forced_motion,
};
use crate::app::flow::document::Document;
use crate::app::flow::map::{Advanced, CellWorkers, DetuneQuery, MapQuery, MapWork};
use crate::app::flow::reading::Reading;
use crate::app::flow::state::AppState;
use crate::model::Absorber;
use crate::solver::Parameters;
use crate::solver::absorber::{ModeTuning, tune_to_mode};
use crate::solver::response::{HubForces, LoadCase, Method, ResponseSettings};
use crate::solver::synthesis::BendingModes;

/// What the last analysis was computed for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Solved {
    model_revision: u64,
    parameters: Parameters,
    case: LoadCase,
    hub_forces: HubForces,
    method: Method,
    bending_modes: BendingModes,
    basis: Basis,
    /// The optional parts the shown panels need.
    parts: Parts,
}

impl Solved {
    fn of(state: &AppState, document: &Document, parts: Parts) -> Self {
        Self {
            parts,
            model_revision: document.model_revision,
            parameters: state.parameters,
            case: state.case,
            hub_forces: state.hub_forces,
            bending_modes: state.bending_modes,
            basis: state.basis,
            method: state.method,
        }
    }
}

/// What the queries were made for: the analysis (its count), ω, each absorber's station and
/// mass.
type MadeFor = (u64, f64, Vec<(f64, f64)>);

/// What the panels and the controls show at the forcing frequency, from the analysis.
#[derive(Debug, Default)]
pub struct AtForcing {
    /// The forcing frequency ω, rad/s: the one picked on the response plot, else the front
    /// rotor's blade passage p Ω (0 at rest).
    pub frequency: f64,
    /// The shown model's forced motion at ω (none at rest), or why it was not computed.
    pub motion: Option<Result<ForcedMotion, String>>,
    /// Each edited absorber's equal-peaks tuning against the paper model's elastic mode
    /// nearest the blade passage, at its station and with its mass (none: no such mode, or a
    /// node there).
    pub tunings: Vec<Option<ModeTuning>>,
    /// What they were computed for.
    made_for: Option<MadeFor>,
    /// How many times they were computed.
    made: u64,
}

impl AtForcing {
    /// Makes the queries again if what they depend on changed (true then).
    fn update(
        &mut self,
        state: &AppState,
        document: &Document,
        analysis: (u64, &Analysis),
    ) -> bool {
        let (count, analysis) = analysis;
        let helicopter = &document.helicopter;
        let passage =
            f64::from(helicopter.model.rotor.front.blades) * analysis.parameters.rotor_speed;
        let frequency = state.forcing_frequency.unwrap_or(passage);
        let tuned: Vec<(f64, f64)> = state
            .model
            .absorbers
            .iter()
            .map(|a| (a.s_over_l, a.mass))
            .collect();
        let made_for = Some((count, frequency, tuned));
        if self.made_for == made_for {
            return false;
        }
        self.frequency = frequency;
        self.motion = (frequency > 0.0).then(|| {
            forced_motion(
                helicopter,
                analysis.model(),
                &analysis.settings.response,
                frequency,
            )
            .map_err(|e| e.to_string())
        });
        self.tunings = state
            .model
            .absorbers
            .iter()
            .map(|absorber| optimal_tuning(document, analysis, passage, absorber))
            .collect();
        self.made_for = made_for;
        self.made += 1;
        true
    }
}

/// The paper model's elastic mode nearest the blade passage `passage`, tuned against at
/// `absorber`'s station.
fn optimal_tuning(
    document: &Document,
    analysis: &Analysis,
    passage: f64,
    absorber: &Absorber,
) -> Option<ModeTuning> {
    let modes = &analysis.modes;
    let nearest = modes.elastic.iter().min_by(|a, b| {
        (a.frequency - passage)
            .abs()
            .total_cmp(&(b.frequency - passage).abs())
    })?;
    tune_to_mode(
        &document.helicopter,
        modes,
        nearest.number,
        absorber.s_over_l,
        absorber.mass,
    )
}

/// How much the compute layer has solved since the app started.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Made {
    /// Analyses made (each an eigen solve of the shown model, at least).
    pub analyses: u64,
    /// Times the queries at the forcing frequency were made.
    pub queries: u64,
}

/// The analysis and what it was computed for.
#[derive(Default)]
pub struct Compute {
    analysis: Option<Analysis>,
    /// Counts the analyses made, so that a query knows when its analysis changed.
    analyses: u64,
    computed: Option<Solved>,
    /// The queries at the forcing frequency, of the analysis drawn.
    at_forcing: AtForcing,
    /// The design map's job and the detuning.
    map: MapWork,
    /// The lesson writer's draft, read and checked.
    reading: Option<Reading>,
    /// Counts the frames ([`Self::start_frame`]), and the last that did any work.
    frame: u64,
    worked_in: u64,
    /// Last solver error, shown instead of updating the plots.
    error: Option<String>,
    /// Wall time of the compute layer's work in the last frame that had any, ms.
    recompute_ms: f64,
    /// The elastic mode to select by its number (as in the paper) once the analysis has it.
    wanted_mode: Option<usize>,
    /// The optional parts of the analysis the panels shown need (every part until told).
    parts: Parts,
}

impl Compute {
    /// The analysis drawn.
    pub fn analysis(&self) -> Option<&Analysis> {
        self.analysis.as_ref()
    }

    /// The message of the last failed recompute, if the plots show an older state.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// How much the compute layer has solved: analyses, and the queries at the forcing
    /// frequency.
    pub fn made(&self) -> Made {
        Made {
            analyses: self.analyses,
            queries: self.at_forcing.made,
        }
    }

    /// The queries at the forcing frequency.
    pub fn at_forcing(&self) -> &AtForcing {
        &self.at_forcing
    }

    /// The design map's job and the detuning.
    pub fn map(&self) -> &MapWork {
        &self.map
    }

    /// The lesson writer's draft as last read and checked.
    pub fn reading(&self) -> Option<&Reading> {
        self.reading.as_ref()
    }

    /// Reads and checks the writer's draft (its TOML `text`) if it changed (true then).
    pub fn read_draft(&mut self, text: Result<String, String>) -> bool {
        let start = web_time::Instant::now();
        let read = Reading::update(&mut self.reading, text);
        if read {
            self.worked(start.elapsed().as_secs_f64() * 1e3);
        }
        read
    }

    /// A frame begins: [`Self::recompute_ms`] then counts its work.
    pub fn start_frame(&mut self) {
        self.frame += 1;
    }

    /// Adds `ms` of work to this frame's.
    fn worked(&mut self, ms: f64) {
        if self.worked_in == self.frame {
            self.recompute_ms += ms;
        } else {
            self.recompute_ms = ms;
            self.worked_in = self.frame;
        }
    }

    /// Asks for the design map of `query` (see [`MapWork::ask`]).
    pub fn ask_map(&mut self, query: MapQuery, helicopter: &crate::solver::Helicopter) {
        let start = web_time::Instant::now();
        self.map.ask(query, helicopter);
        self.worked(start.elapsed().as_secs_f64() * 1e3);
    }

    /// Runs the detuning of `query` (see [`MapWork::detune`]).
    pub fn detune(&mut self, query: DetuneQuery, helicopter: &crate::solver::Helicopter) {
        let start = web_time::Instant::now();
        self.map.detune(query, helicopter);
        self.worked(start.elapsed().as_secs_f64() * 1e3);
    }

    /// Computes more of the design map, or takes in the workers' cells (see
    /// [`MapWork::advance`]); the frame shows the map.
    pub fn advance_map(&mut self, workers: Option<&dyn CellWorkers>) -> Advanced {
        let start = web_time::Instant::now();
        let advanced = self.map.advance(workers);
        if !matches!(advanced, Advanced::Idle) {
            self.worked(start.elapsed().as_secs_f64() * 1e3);
        }
        advanced
    }

    /// Wall time of the compute layer's work (the analysis, the queries at the forcing
    /// frequency, the design map) in the last frame that had any, ms.
    pub fn recompute_ms(&self) -> f64 {
        self.recompute_ms
    }

    /// The optional parts the panels shown need, for the next [`Self::update`]: what no panel
    /// shows is not computed (figs. 4–5 off the Trends tab, the blades re-solved at Ω off the
    /// Structure tab).
    pub fn want(&mut self, parts: Parts) {
        self.parts = parts;
    }

    /// Selects the elastic mode numbered `number` at the next [`Self::update`], if the
    /// analysis then has one.
    pub fn select_mode_number(&mut self, number: usize) {
        self.wanted_mode = Some(number);
    }

    /// Recomputes the analysis when the inputs changed since the last one (true then); on
    /// failure keeps the last good analysis and records the message. The state's selected
    /// modes are kept within the analysis's.
    pub fn update(&mut self, state: &mut AppState, document: &Document) -> bool {
        let start = web_time::Instant::now();
        let inputs = Solved::of(state, document, self.parts);
        let changed = self.computed != Some(inputs);
        if changed {
            self.solve(inputs, document);
        }
        let queried = self
            .analysis
            .as_ref()
            .is_some_and(|a| self.at_forcing.update(state, document, (self.analyses, a)));
        if changed || queried {
            self.worked(start.elapsed().as_secs_f64() * 1e3);
        }
        if let Some(analysis) = &self.analysis {
            let shown = analysis.shown_modes();
            if let Some(number) = self.wanted_mode.take()
                && let Some(index) = shown.iter().position(|m| m.number == number)
            {
                state.selected_mode = index;
                state.structural_mode = None;
            }
            if changed {
                state.selected_mode = state.selected_mode.min(shown.len().saturating_sub(1));
                // A structural mode stays drawn while the synthesis has one at that index
                // (known only where the coupled modes at Ω were asked for).
                if analysis.settings.parts.structure_at_speed {
                    let structural = analysis
                        .structure
                        .as_ref()
                        .and_then(|s| s.coupled.as_ref())
                        .map_or(0, |c| c.modes.elastic.len());
                    state.structural_mode = state.structural_mode.filter(|i| *i < structural);
                }
            }
        }
        changed || queried
    }

    fn solve(&mut self, inputs: Solved, document: &Document) {
        let settings = AnalysisSettings {
            response: ResponseSettings {
                case: inputs.case,
                hub_forces: inputs.hub_forces,
                station: 0.0,
                method: inputs.method,
            },
            structure_modes: inputs.bending_modes,
            basis: inputs.basis,
            parts: inputs.parts,
            ..AnalysisSettings::default()
        };
        // Parts that do not depend on what changed are kept, never across models.
        let same_model = self.computed.map(|c| c.model_revision) == Some(inputs.model_revision);
        let previous = self.analysis.as_ref().filter(|_| same_model);
        let result = analysis::analyse_from(
            &document.helicopter,
            &inputs.parameters,
            &settings,
            previous,
        );
        self.computed = Some(inputs);
        match result {
            Ok(analysis) => {
                self.analysis = Some(analysis);
                self.analyses += 1;
                self.error = None;
            }
            Err(e) => {
                // Another model's analysis is not drawn as this one's.
                if !same_model {
                    self.analysis = None;
                }
                self.error = Some(e.to_string());
            }
        }
    }
}
