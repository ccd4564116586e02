//! The compute layer: the one analysis the panels draw, made again only when what it depends
//! on changed ([`Compute::update`]), keeping the parts of the last one that still hold.

use crate::analysis::{self, Analysis, AnalysisSettings, Basis};
use crate::app::flow::document::Document;
use crate::app::flow::state::AppState;
use crate::solver::Parameters;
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
}

impl Solved {
    fn of(state: &AppState, document: &Document) -> Self {
        Self {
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

/// The analysis and what it was computed for.
#[derive(Default)]
pub struct Compute {
    analysis: Option<Analysis>,
    computed: Option<Solved>,
    /// Last solver error, shown instead of updating the plots.
    error: Option<String>,
    /// Wall time of the last recompute, ms.
    recompute_ms: f64,
    /// The elastic mode to select by its number (as in the paper) once the analysis has it.
    wanted_mode: Option<usize>,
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

    /// Wall time of the last recompute, ms.
    pub fn recompute_ms(&self) -> f64 {
        self.recompute_ms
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
        let inputs = Solved::of(state, document);
        let changed = self.computed != Some(inputs);
        if changed {
            self.solve(inputs, document);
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
                // A structural mode stays drawn while the synthesis has one at that index.
                let structural = analysis
                    .structure
                    .as_ref()
                    .and_then(|s| s.coupled.as_ref())
                    .map_or(0, |c| c.modes.elastic.len());
                state.structural_mode = state.structural_mode.filter(|i| *i < structural);
            }
        }
        changed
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
            ..AnalysisSettings::default()
        };
        let start = web_time::Instant::now();
        // Parts that do not depend on what changed are kept, never across models.
        let same_model = self.computed.map(|c| c.model_revision) == Some(inputs.model_revision);
        let previous = self.analysis.as_ref().filter(|_| same_model);
        let result = analysis::analyse_from(
            &document.helicopter,
            &inputs.parameters,
            &settings,
            previous,
        );
        self.recompute_ms = start.elapsed().as_secs_f64() * 1e3;
        self.computed = Some(inputs);
        match result {
            Ok(analysis) => {
                self.analysis = Some(analysis);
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
