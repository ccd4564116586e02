//! The Tandem app: one screen of panels over the solver library.
//!
//! How a slider reaches the plots: [`controls::controls_ui`] edits [`AppState`] (plain data);
//! [`TandemApp::ui`] sees that the parameters differ from those of the last
//! [`analysis::Analysis`], calls [`analysis::analyse`] once, and every panel then draws from that
//! one result — `campbell::campbell_ui`, `mode_shape::mode_shape_ui`,
//! `response::response_ui`, `trends::trends_ui`, `tables::tables_ui`. No panel solves
//! anything. Nothing changes and nothing animates: no repaint is requested, the app idles.

mod campbell;
mod controls;
mod mode_shape;
mod response;
mod tables;
mod trends;

use egui::{Color32, Ui};

use crate::analysis::{self, Analysis, AnalysisSettings};
use crate::model::Helicopter;
use crate::presets;
use crate::solver::response::{LoadCase, Method, ResponseSettings};
use crate::solver::{ElasticMode, Parameters};

/// Which view the lower right panel shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LowerTab {
    /// Figs. 4–6 and the blade-passage response against rotor speed.
    Trends,
    /// Natural frequencies and modal coefficients.
    Modes,
    /// The reduced matrix A13.
    Matrix,
}

/// Everything the user has set: plain data, no solver results.
#[derive(Debug, Clone, PartialEq)]
pub struct AppState {
    /// Index into [`presets::ALL`].
    pub preset: usize,
    /// Ω, ω_f1, K, g_h.
    pub parameters: Parameters,
    /// Load case of the response panel.
    pub case: LoadCase,
    /// Modal sum over the elastic modes or all modes.
    pub method: Method,
    /// Index of the selected elastic mode at the current Ω.
    pub selected_mode: usize,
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
}

impl AppState {
    /// The defaults for a preset: its own parameters at Ω = 30 rad/s.
    pub fn for_preset(preset: usize, helicopter: &Helicopter) -> Self {
        Self {
            preset,
            parameters: Parameters::of(helicopter),
            case: LoadCase::I,
            method: Method::Paper,
            selected_mode: 0,
            playing: false,
            amplitude: 40.0,
            superpose: false,
            log_amplitude: false,
            lower_tab: LowerTab::Trends,
        }
    }
}

/// What the last analysis was computed for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Inputs {
    preset: usize,
    parameters: Parameters,
    case: LoadCase,
    method: Method,
}

/// The app: state, the current model and the analysis of the current state.
pub struct TandemApp {
    /// What the user has set.
    pub state: AppState,
    helicopter: Helicopter,
    analysis: Option<Analysis>,
    computed: Option<Inputs>,
    /// Last solver error, shown instead of updating the plots.
    error: Option<String>,
    /// Wall time of the last recompute, ms.
    recompute_ms: f64,
}

fn load_preset(index: usize) -> Result<Helicopter, String> {
    let preset = presets::ALL.get(index).ok_or("no such preset")?;
    Helicopter::from_toml(preset.toml).map_err(|e| format!("preset {}: {e}", preset.name))
}

impl TandemApp {
    /// The app on the literal Table I preset.
    pub fn new() -> Result<Self, String> {
        let helicopter = load_preset(0)?;
        let mut app = Self {
            state: AppState::for_preset(0, &helicopter),
            helicopter,
            analysis: None,
            computed: None,
            error: None,
            recompute_ms: 0.0,
        };
        app.recompute_if_needed();
        Ok(app)
    }

    /// The analysis currently drawn.
    pub fn analysis(&self) -> Option<&Analysis> {
        self.analysis.as_ref()
    }

    /// The model currently loaded.
    pub fn helicopter(&self) -> &Helicopter {
        &self.helicopter
    }

    /// The message of the last failed recompute, if the plots show an older state.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Switches to another preset and resets the parameters to its values.
    fn select_preset(&mut self, index: usize) {
        match load_preset(index) {
            Ok(h) => {
                self.state = AppState::for_preset(index, &h);
                self.helicopter = h;
                self.computed = None;
                self.analysis = None;
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// Recomputes the analysis when the inputs changed since the last one; on failure keeps
    /// the last good analysis and records the message.
    fn recompute_if_needed(&mut self) {
        let inputs = Inputs {
            preset: self.state.preset,
            parameters: self.state.parameters,
            case: self.state.case,
            method: self.state.method,
        };
        if self.computed == Some(inputs) {
            return;
        }
        let settings = AnalysisSettings {
            response: ResponseSettings {
                case: inputs.case,
                station: 0.0,
                method: inputs.method,
            },
            ..AnalysisSettings::default()
        };
        let start = web_time::Instant::now();
        // Parts that do not depend on what changed are kept (same helicopter: a preset switch
        // clears the analysis first).
        let result = analysis::analyse_from(
            &self.helicopter,
            &inputs.parameters,
            &settings,
            self.analysis.as_ref(),
        );
        self.recompute_ms = start.elapsed().as_secs_f64() * 1e3;
        self.computed = Some(inputs);
        match result {
            Ok(analysis) => {
                let modes = analysis.modes.elastic.len();
                self.state.selected_mode = self.state.selected_mode.min(modes.saturating_sub(1));
                self.analysis = Some(analysis);
                self.error = None;
            }
            Err(e) => self.error = Some(e.to_string()),
        }
        report_recompute(inputs.parameters.rotor_speed, self.recompute_ms);
    }

    /// The whole screen.
    pub fn ui(&mut self, ui: &mut Ui) {
        let action = egui::Panel::left("controls")
            .exact_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .show(ui, |ui| {
                        controls::controls_ui(
                            ui,
                            &mut self.state,
                            self.analysis.as_ref(),
                            self.error.as_deref(),
                            self.recompute_ms,
                        )
                    })
                    .inner
            })
            .inner;
        match action {
            controls::Action::None => {}
            controls::Action::SelectPreset(index) => self.select_preset(index),
            controls::Action::Reset => self.select_preset(self.state.preset),
        }
        self.recompute_if_needed();
        let Some(analysis) = self.analysis.as_ref() else {
            egui::CentralPanel::default().show(ui, |ui| {
                ui.label(self.error.as_deref().unwrap_or("No analysis yet"));
            });
            return;
        };
        let state = &mut self.state;
        let helicopter = &self.helicopter;
        egui::CentralPanel::default().show(ui, |ui| {
            let height = (ui.available_height() - 8.0) / 2.0;
            ui.columns(2, |columns| {
                let (left, right) = columns.split_at_mut(1);
                let (left, right) = (&mut left[0], &mut right[0]);
                left.set_height(height);
                campbell::campbell_ui(left, analysis, state, height);
                response::response_ui(left, analysis, state, height);
                mode_shape::mode_shape_ui(right, helicopter, analysis, state, height);
                lower_ui(right, analysis, state, height);
            });
        });
    }
}

fn lower_ui(ui: &mut Ui, analysis: &Analysis, state: &mut AppState, height: f32) {
    ui.horizontal(|ui| {
        ui.selectable_value(&mut state.lower_tab, LowerTab::Trends, "Trends")
            .on_hover_text("Figs. 4–6: frequencies against ω_f1 and K, three-mode against eight-mode, and the blade-passage vibration against rotor speed");
        ui.selectable_value(&mut state.lower_tab, LowerTab::Modes, "Modal table")
            .on_hover_text("Natural frequencies and modal coefficients (Table II's form, b1 = 1)");
        ui.selectable_value(&mut state.lower_tab, LowerTab::Matrix, "Matrix A13")
            .on_hover_text("The paper's reduced matrix, printed as A16 at Ω > 0 and A17 at Ω = 0");
    });
    let height = height - 30.0;
    match state.lower_tab {
        LowerTab::Trends => trends::trends_ui(ui, analysis, state, height),
        LowerTab::Modes => tables::modes_table_ui(ui, analysis),
        LowerTab::Matrix => tables::matrix_ui(ui, analysis),
    }
}

/// The text of a mode in the mode list: number, S/A, rad/s, Hz and per-rev.
pub fn mode_label(mode: &ElasticMode, rotor_speed: f64) -> String {
    let per_rev = crate::report::per_rev(mode.frequency, rotor_speed)
        .map_or_else(String::new, |p| format!("  {p:.2}P"));
    format!(
        "Mode {}  {:?}  {:.3} rad/s  {:.2} Hz{per_rev}",
        mode.number,
        mode.symmetry,
        mode.frequency,
        crate::report::hertz(mode.frequency)
    )
}

/// A small, translucent legend in one corner of a plot.
pub fn compact_legend(corner: egui_plot::Corner) -> egui_plot::Legend {
    egui_plot::Legend::default()
        .position(corner)
        .text_style(egui::TextStyle::Small)
        .background_alpha(0.6)
}

/// One colour per tracked curve / mode.
pub fn mode_color(index: usize) -> Color32 {
    const PALETTE: [Color32; 6] = [
        Color32::from_rgb(31, 119, 180),
        Color32::from_rgb(214, 39, 40),
        Color32::from_rgb(44, 160, 44),
        Color32::from_rgb(148, 103, 189),
        Color32::from_rgb(255, 127, 14),
        Color32::from_rgb(23, 190, 207),
    ];
    PALETTE[index % PALETTE.len()]
}

/// Tells the page how long the last recompute took (the browser test reads it).
#[cfg(target_arch = "wasm32")]
fn report_recompute(rotor_speed: f64, ms: f64) {
    web_sys::console::log_1(&format!("tandem recompute: omega={rotor_speed} ms={ms:.3}").into());
}

#[cfg(not(target_arch = "wasm32"))]
fn report_recompute(_rotor_speed: f64, _ms: f64) {}

impl eframe::App for TandemApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        TandemApp::ui(self, ui);
    }
}
