//! The panels: each draws its plot from the analysis and returns actions. The Campbell
//! diagram, the mode shape (with the helicopter drawn as a [`machine`]), the response, and the
//! lower panel's tabs: trends, tables, structure, the design map.

pub(crate) mod campbell;
pub mod design_map;
pub(crate) mod lower;
pub(crate) mod machine;
pub(crate) mod mode_shape;
pub(crate) mod response;
pub(crate) mod structure;
pub(crate) mod tables;
pub(crate) mod trends;

use egui::Ui;

use crate::analysis::Analysis;
use crate::app::flow::actions::Action;
use crate::app::flow::compute::AtForcing;
use crate::app::flow::map::MapWork;
use crate::app::flow::pins::Pin;
use crate::app::flow::state::AppState;
use crate::solver::Helicopter;

/// What every panel reads.
#[derive(Clone, Copy)]
pub struct Inputs<'a> {
    pub state: &'a AppState,
    pub analysis: &'a Analysis,
    /// The model solved (the last valid one).
    pub helicopter: &'a Helicopter,
    /// The designs pinned to compare with, drawn faint.
    pub pins: &'a [Pin],
    /// The queries at the forcing frequency, made with the analysis.
    pub at_forcing: &'a AtForcing,
    /// The design map's job and the detuning.
    pub map: &'a MapWork,
    /// The projector view: the panels' chrome compact ([`crate::app::shell::layout::Chrome`]).
    pub projector: bool,
}

impl Inputs<'_> {
    /// The forced motion's frequency, rad/s: the one picked on the response plot, else the
    /// front rotor's blade passage (p Ω; 0 at rest).
    pub fn forcing_frequency(&self) -> f64 {
        self.at_forcing.frequency
    }
}

/// A panel of the app.
pub trait View {
    /// Draws the panel in `ui` (its cell) and returns what it asks of the app.
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action>;
}
