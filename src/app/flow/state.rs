//! What the user has set: plain data, no solver results. [`AppState`] is what the analysis
//! depends on and what a shared link carries (see `session`); [`Views`] is each panel's own
//! view state. Both are saved.

use serde::{Deserialize, Serialize};

use crate::analysis::Basis;
use crate::model::ModelFile;
use crate::presets::Preset;
use crate::solver::response::{HubForces, LoadCase, Method};
use crate::solver::synthesis::BendingModes;
use crate::solver::{Helicopter, Parameters};
use crate::units::Units;

/// Everything the user has set that the analysis or a link depends on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AppState {
    /// Name of the preset the model started from ([`crate::presets::find`]).
    pub preset: String,
    /// The component data as edited: the preset's model until the user changes it. It may be
    /// invalid while being edited; the app then keeps solving the last valid one.
    pub model: ModelFile,
    /// Ω, ω_f1, K, g_h.
    pub parameters: Parameters,
    /// Load case of the response panel.
    pub case: LoadCase,
    /// Case V's forces at the hubs, kept while another case is chosen.
    #[serde(default)]
    pub hub_forces: HubForces,
    /// The rotors' index angle ψ_i, degrees, that case V's rear phase was last set from.
    #[serde(default = "paper_index_angle")]
    pub index_angle: f64,
    /// Modal sum over the elastic modes or all modes.
    pub method: Method,
    /// Forcing frequency of the forced motion, rad/s; none: the front rotor's blade passage.
    #[serde(default)]
    pub forcing_frequency: Option<f64>,
    /// Bending modes of each component on the structural overlay (a model with structural
    /// tables).
    #[serde(default = "one_mode")]
    pub bending_modes: BendingModes,
    /// The coupled model the plots show: the paper's (given modes) or the N-mode model of
    /// [`Self::bending_modes`] (a model with every component's structure).
    #[serde(default)]
    pub basis: Basis,
    /// Index of the selected elastic mode of the shown model at the current Ω.
    pub selected_mode: usize,
    /// Index of the coupled mode of the N-mode synthesis drawn instead (a model with
    /// structural tables), chosen on the Structure tab; none: the paper's model's.
    #[serde(default)]
    pub structural_mode: Option<usize>,
    /// Display units.
    pub units: Units,
    /// The component data editor is open.
    pub editor_open: bool,
}

/// The paper's "phase difference of blade position on the two rotors of approximately 60°".
pub const PAPER_INDEX_ANGLE: f64 = 60.0;

const fn paper_index_angle() -> f64 {
    PAPER_INDEX_ANGLE
}

const fn one_mode() -> BendingModes {
    BendingModes::all(1)
}

impl AppState {
    /// The defaults for a preset: its own model and parameters at Ω = 30 rad/s, the paper's
    /// units.
    pub fn for_preset(preset: &Preset, helicopter: &Helicopter) -> Self {
        Self {
            preset: preset.name.to_owned(),
            model: helicopter.model.clone(),
            parameters: Parameters::of(helicopter),
            case: LoadCase::I,
            hub_forces: HubForces::DEFAULT,
            index_angle: PAPER_INDEX_ANGLE,
            method: Method::Paper,
            forcing_frequency: None,
            bending_modes: BendingModes::all(1),
            basis: Basis::Given,
            selected_mode: 0,
            structural_mode: None,
            units: Units::default(),
            editor_open: false,
        }
    }
}

/// The colour theme.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Theme {
    #[default]
    Light,
    Dark,
}

/// The app's panels, as the narrow screen's tabs name them.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Panel {
    Controls,
    #[default]
    Campbell,
    ModeShape,
    Response,
    Lower,
}

impl Panel {
    pub const ALL: [Self; 5] = [
        Self::Controls,
        Self::Campbell,
        Self::ModeShape,
        Self::Response,
        Self::Lower,
    ];

    /// The tab's text.
    pub const fn title(self) -> &'static str {
        match self {
            Self::Controls => "Controls",
            Self::Campbell => "Campbell",
            Self::ModeShape => "Mode shape",
            Self::Response => "Response",
            Self::Lower => "Trends & tables",
        }
    }

    /// The name of its rectangle in the published layout.
    pub const fn layout_name(self) -> &'static str {
        match self {
            Self::Controls => "controls",
            Self::Campbell => "campbell",
            Self::ModeShape => "mode_shape",
            Self::Response => "response",
            Self::Lower => "lower",
        }
    }
}
