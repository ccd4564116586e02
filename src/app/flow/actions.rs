//! What a panel or a control asks of the app: an [`Action`], carried out once the frame's
//! panels are drawn (`flow::apply`).

use egui::Rect;
use serde::{Deserialize, Serialize};

use crate::app::flow::map::{DetuneQuery, MapQuery};
use crate::app::flow::state::Theme;
use crate::model::ModelFile;
use crate::solver::Parameters;
use crate::solver::response::{HubForces, LoadCase, Method};
use crate::units::Units;

/// A change a panel or a control asks for, by what carries it out.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    /// The state alone (`flow::apply`).
    State(StateAction),
    /// The lesson being followed (`teaching::apply`).
    Lesson(LessonAction),
    /// The platform: files, the clipboard, full screen (`TandemApp::apply`).
    Platform(PlatformAction),
}

/// A change of the state: the sliders, the model, what is shown, the pins.
#[derive(Debug, Clone, PartialEq)]
pub enum StateAction {
    /// New slider values Ω, ω_f1, K, g_h.
    SetParameters(Parameters),
    /// Rotor speed Ω alone (the Campbell cursor), rad/s.
    SetRotorSpeed(f64),
    /// Select the elastic mode with this index (ascending frequency).
    SelectMode(usize),
    /// Draw the N-mode synthesis's elastic mode with this index instead.
    SelectStructuralMode(usize),
    SetCase(LoadCase),
    /// Case V's forces at the hubs.
    SetHubForces(HubForces),
    /// The forced motion's frequency, rad/s (none: the blade passage).
    SetForcingFrequency(Option<f64>),
    /// Bending modes per component of the structural overlay.
    SetBendingModes(crate::solver::synthesis::BendingModes),
    /// Case V's rear phase from the rotors' index angle ψ_i, degrees.
    SetIndexAngle(f64),
    /// Show the paper's model or the N-mode model in every plot.
    SetBasis(crate::analysis::Basis),
    /// The mode shape shows a mode or the forced motion.
    ShowMotion(Motion),
    SetMethod(Method),
    SetUnits(Units),
    SelectPreset(usize),
    /// The preset's defaults and the paper's units.
    Reset,
    /// The user's "OK" on the message with this id.
    DismissNotice(u64),
    /// Open or close the component data editor.
    ShowEditor(bool),
    /// The editor's changed model (perhaps invalid).
    EditModel(Box<ModelFile>),
    /// Back to the preset's own model.
    RevertModel,
    /// Play or pause the mode shape.
    TogglePlay,
    /// Show or hide the list of keys.
    ToggleKeys,
    /// Into the projector view or out of it.
    TogglePresentation,
    /// Select the elastic mode numbered so (1–6 as in the paper), if there is one.
    SelectModeNumber(usize),
    /// Open or close the lesson writer.
    ToggleWriter,
    /// Keep the current design to compare with ([`crate::app::flow::pins`]).
    PinDesign,
    /// Drop the pin of this number.
    Unpin(usize),
    /// Compute the design map of this query ([`crate::app::flow::map`]).
    AskMap(Box<MapQuery>),
    /// Find the nearest design with the margin target ([`crate::app::flow::map`]).
    Detune(Box<DetuneQuery>),
    SetTheme(Theme),
}

impl From<StateAction> for Action {
    fn from(action: StateAction) -> Self {
        Self::State(action)
    }
}

/// A step in the lesson being followed.
#[derive(Debug, Clone, PartialEq)]
pub enum LessonAction {
    /// Open a shipped lesson by name at its first step.
    OpenLesson(&'static str),
    /// Go to the lesson's step (index).
    LessonStep(usize),
    /// Reveal the current step's answer.
    ShowAnswer,
    CloseLesson,
    /// Show the lesson's band as its title line alone (true) or whole.
    CollapseLesson(bool),
    /// The student's answer to the lesson step's question.
    AnswerLesson(crate::lessons::Answer),
    /// Forget the lesson's answers and go back to its first step.
    RestartLesson,
    /// Open a lesson's TOML (the writer's draft) as a dropped file would be, its answers
    /// forgotten.
    PreviewLesson(String),
}

impl From<LessonAction> for Action {
    fn from(action: LessonAction) -> Self {
        Self::Lesson(action)
    }
}

/// What needs the platform: files, the clipboard, full screen.
#[derive(Debug, Clone, PartialEq)]
pub enum PlatformAction {
    CopyLink,
    /// Ask for a model file to import.
    ImportModel,
    /// Import the example model with structural tables.
    ImportStructureExample,
    /// Save the edited model as TOML.
    ExportModel,
    /// Write a file.
    Export(Export),
    /// Full screen on or off (the browser's Fullscreen API on the web).
    ToggleFullscreen,
    /// Copy a link that opens the lesson (carrying its file, if imported) at its step.
    ShareLesson,
    /// Copy a link that carries this lesson's TOML.
    ShareLessonFile(String),
}

impl From<PlatformAction> for Action {
    fn from(action: PlatformAction) -> Self {
        Self::Platform(action)
    }
}

/// What the mode-shape panel moves.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Motion {
    /// The selected natural mode (or all of them).
    #[default]
    Mode,
    /// The forced response to the load case at the forcing frequency: every mode with its
    /// complex amplitude.
    Forced,
}

/// A file a panel asked for.
#[derive(Debug, Clone, PartialEq)]
pub enum Export {
    /// A text file (CSV, TOML).
    Text {
        name: String,
        mime: &'static str,
        text: String,
    },
    /// A picture of the screen region `rect` (a plot with its axes), as PNG.
    Png { name: String, rect: Rect },
}
