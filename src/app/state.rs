//! What the user has set: plain data, no solver results. It is what the app saves, and most of
//! what a shared link carries (see `session`).

use serde::{Deserialize, Serialize};

use crate::model::ModelFile;
use crate::presets::Preset;
use crate::solver::Helicopter;
use crate::solver::Parameters;
use crate::solver::response::{LoadCase, Method};
use crate::units::Units;

/// Which view the lower right panel shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LowerTab {
    /// Figs. 4–6 and the blade-passage response against rotor speed.
    Trends,
    /// Natural frequencies and modal coefficients.
    Modes,
    /// The reduced matrix A13.
    Matrix,
}

/// Everything the user has set.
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
    /// Modal sum over the elastic modes or all modes.
    pub method: Method,
    /// Index of the selected elastic mode at the current Ω.
    pub selected_mode: usize,
    /// Display units.
    pub units: Units,
    /// Mode-shape animation running.
    pub playing: bool,
    /// Mode-shape amplitude scale (largest deflection drawn, in).
    pub amplitude: f64,
    /// Superpose all modes, each at its own frequency.
    pub superpose: bool,
    /// Response amplitude on a log scale.
    pub log_amplitude: bool,
    /// Lower right view.
    pub lower_tab: LowerTab,
    /// The component data editor is open.
    pub editor_open: bool,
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
            method: Method::Paper,
            selected_mode: 0,
            units: Units::default(),
            playing: false,
            amplitude: 40.0,
            superpose: false,
            log_amplitude: false,
            lower_tab: LowerTab::Trends,
            editor_open: false,
        }
    }
}
