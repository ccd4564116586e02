//! The Tandem app: one screen of panels over the solver library.
//!
//! How a slider reaches the plots: [`controls::controls_ui`] edits [`AppState`] (plain data);
//! [`TandemApp::ui`] sees that the parameters differ from those of the last
//! [`analysis::Analysis`], calls [`analysis::analyse`] once, and every panel then draws from that
//! one result — `campbell::campbell_ui`, `mode_shape::mode_shape_ui`,
//! `response::response_ui`, `trends::trends_ui`, `tables::tables_ui`. No panel solves
//! anything. Nothing changes and nothing animates: no repaint is requested, the app idles.
//!
//! The component data editor (`editor`) edits `AppState::model`; each valid edit replaces the
//! solved [`Helicopter`], an invalid one leaves it and is marked. `session` turns the state into
//! a saved state or a link and back; `platform` holds what differs between desktop and web.

mod campbell;
mod controls;
mod editor;
mod mode_shape;
pub mod platform;
mod response;
pub mod session;
pub mod state;
mod tables;
mod trends;

use std::sync::{Arc, Mutex};

use egui::{Color32, Rect, Ui};

pub use self::state::{AppState, LowerTab};
use crate::analysis::{self, Analysis, AnalysisSettings};
use crate::model::{FieldError, ModelError, ModelFile};
use crate::presets;
use crate::solver::Helicopter;
use crate::solver::response::{LoadCase, Method, ResponseSettings};
use crate::solver::{ElasticMode, Parameters};
use crate::units::{FrequencyUnit, Units};

/// A file a panel asked for; the app writes it after the frame is drawn.
#[derive(Debug, Clone)]
pub enum Export {
    /// A text file (CSV, TOML).
    Text {
        name: String,
        mime: &'static str,
        text: String,
    },
    /// A picture of the screen region `rect` (a plot), as PNG.
    Png { name: String, rect: Rect },
}

/// What the last analysis was computed for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Inputs {
    model_revision: u64,
    parameters: Parameters,
    case: LoadCase,
    method: Method,
}

/// The app: state, the current model and the analysis of the current state.
pub struct TandemApp {
    /// What the user has set.
    pub state: AppState,
    /// The last valid model: what the plots show while the edited one is invalid.
    helicopter: Helicopter,
    /// Counts the models solved, so that an analysis is never reused across models.
    model_revision: u64,
    /// Why the edited model is not the one solved (empty when it is).
    model_errors: Vec<FieldError>,
    analysis: Option<Analysis>,
    computed: Option<Inputs>,
    /// Last solver error, shown instead of updating the plots.
    error: Option<String>,
    /// Wall time of the last recompute, ms.
    recompute_ms: f64,
    /// A message for the user (a refused link, an import, a saved file), until dismissed.
    notice: Option<String>,
    /// The last link made with "Copy link", shown for copying by hand.
    link: Option<String>,
    /// Files picked in the browser, arriving after the frame that asked.
    inbox: platform::Inbox,
    /// A PNG waiting for the screenshot of its frame.
    pending_png: Option<(String, Rect)>,
    /// Where the screenshot arrives (the integration calls back from its own context).
    screenshot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
    /// The state as last saved (the web saves on change).
    saved: Option<AppState>,
    /// Why the last save failed, said once until it changes.
    save_failed: Option<String>,
    /// The readout as last published to the page.
    published: String,
}

fn load_preset(index: usize) -> Result<(presets::Preset, Helicopter), String> {
    let preset = presets::ALL.get(index).copied().ok_or("no such preset")?;
    let helicopter =
        Helicopter::from_toml(preset.toml).map_err(|e| format!("preset {}: {e}", preset.name))?;
    Ok((preset, helicopter))
}

impl TandemApp {
    /// The app on the literal Table I preset, the paper's units and operating point.
    pub fn new() -> Result<Self, String> {
        let (preset, helicopter) = load_preset(0)?;
        let mut app = Self {
            state: AppState::for_preset(&preset, &helicopter),
            helicopter,
            model_revision: 0,
            model_errors: Vec::new(),
            analysis: None,
            computed: None,
            error: None,
            recompute_ms: 0.0,
            notice: None,
            link: None,
            inbox: platform::Inbox::default(),
            pending_png: None,
            screenshot: Arc::default(),
            saved: None,
            save_failed: None,
            published: String::new(),
        };
        app.recompute_if_needed();
        Ok(app)
    }

    /// The app as a link (`fragment`, the part after `#`) or else a saved state (`saved`, see
    /// [`session::to_saved`]) describe it. A link or saved state that cannot be used leaves the
    /// defaults and a message saying why.
    pub fn restore(fragment: Option<&str>, saved: Option<&str>) -> Result<Self, String> {
        let mut app = Self::new()?;
        let fragment = fragment
            .map(|f| f.strip_prefix('#').unwrap_or(f))
            .filter(|f| !f.is_empty());
        let restored = match (fragment, saved) {
            (Some(fragment), _) => session::from_fragment(fragment),
            (None, Some(saved)) => session::from_saved(saved),
            (None, None) => return Ok(app),
        };
        match restored {
            Ok(restored) => app.replace(restored.state, restored.helicopter),
            Err(message) => app.notice = Some(message),
        }
        Ok(app)
    }

    /// The analysis currently drawn.
    pub fn analysis(&self) -> Option<&Analysis> {
        self.analysis.as_ref()
    }

    /// The model currently solved (the last valid one).
    pub fn helicopter(&self) -> &Helicopter {
        &self.helicopter
    }

    /// The message of the last failed recompute, if the plots show an older state.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Why the edited model is not solved: empty when it is.
    pub fn model_errors(&self) -> &[FieldError] {
        &self.model_errors
    }

    /// The message shown to the user, if any.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// The state to save (JSON with its schema version).
    pub fn saved_state(&self) -> Result<String, String> {
        session::to_saved(&self.state)
    }

    /// Replaces the state and the model, dropping the analysis of the old model.
    fn replace(&mut self, state: AppState, helicopter: Helicopter) {
        self.state = state;
        self.helicopter = helicopter;
        self.model_errors.clear();
        self.model_revision += 1;
        self.analysis = None;
        self.recompute_if_needed();
    }

    /// Switches to a preset's defaults (model, parameters, view), keeping the units.
    fn select_preset(&mut self, index: usize) {
        match load_preset(index) {
            Ok((preset, helicopter)) => {
                let units = self.state.units;
                let state = AppState {
                    units,
                    ..AppState::for_preset(&preset, &helicopter)
                };
                self.replace(state, helicopter);
            }
            Err(e) => self.notice = Some(e),
        }
    }

    /// Takes an edited model once it validates; keeps the last valid one otherwise and lists
    /// why. A changed ω_f1 or K in the data moves its slider too.
    fn apply_model_edit(&mut self) {
        if self.state.model == self.helicopter.model {
            self.model_errors.clear();
            return;
        }
        match Helicopter::new(&self.state.model) {
            Ok(helicopter) => {
                let (old, new) = (&self.helicopter.model, &self.state.model);
                let p = &mut self.state.parameters;
                if new.fuselage.bending_frequency != old.fuselage.bending_frequency {
                    p.fuselage_bending_frequency = new.fuselage.bending_frequency;
                }
                if new.rotor.front.southwell != old.rotor.front.southwell {
                    p.southwell_front = new.rotor.front.southwell;
                }
                if new.rotor.rear.southwell != old.rotor.rear.southwell {
                    p.southwell_rear = new.rotor.rear.southwell;
                }
                self.helicopter = helicopter;
                self.model_revision += 1;
                self.model_errors.clear();
            }
            Err(ModelError::Invalid(errors)) => self.model_errors = errors,
            Err(ModelError::Parse(message)) => {
                self.model_errors = vec![FieldError {
                    field: "model".into(),
                    message,
                }];
            }
        }
    }

    /// Reads a model file (picked or dropped) into the editor. A file that does not parse
    /// changes nothing; one that parses but has invalid values opens in the editor, marked.
    pub fn import_model(&mut self, name: &str, bytes: &[u8]) {
        let max = platform::MAX_IMPORT_BYTES;
        let parsed = if bytes.len() > max {
            Err(format!(
                "{} bytes, more than the {max} an import may have",
                bytes.len()
            ))
        } else {
            std::str::from_utf8(bytes)
                .map_err(|e| format!("not UTF-8 text ({e})"))
                .and_then(|text| ModelFile::from_toml(text).map_err(|e| e.to_string()))
        };
        match parsed {
            Ok(model) => {
                self.state.model = model;
                self.apply_model_edit();
                self.notice = Some(if self.model_errors.is_empty() {
                    format!("Imported {name}.")
                } else {
                    self.state.editor_open = true;
                    format!(
                        "Imported {name}: {} invalid value(s), marked in the editor; the plots keep the last valid model.",
                        self.model_errors.len()
                    )
                });
            }
            Err(message) => self.notice = Some(format!("Not imported {name}: {message}")),
        }
    }

    /// Recomputes the analysis when the inputs changed since the last one; on failure keeps
    /// the last good analysis and records the message.
    fn recompute_if_needed(&mut self) {
        let inputs = Inputs {
            model_revision: self.model_revision,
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
        // Parts that do not depend on what changed are kept, never across models.
        let previous = self
            .analysis
            .as_ref()
            .filter(|_| self.computed.map(|c| c.model_revision) == Some(self.model_revision));
        let result =
            analysis::analyse_from(&self.helicopter, &inputs.parameters, &settings, previous);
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
        self.receive_files(ui.ctx());
        let action = egui::Panel::left("controls")
            .exact_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .show(ui, |ui| {
                        controls::controls_ui(
                            ui,
                            &mut self.state,
                            controls::Status {
                                analysis: self.analysis.as_ref(),
                                error: self.error.as_deref(),
                                model_errors: self.model_errors.len(),
                                recompute_ms: self.recompute_ms,
                            },
                            &mut self.notice,
                            self.link.as_deref(),
                        )
                    })
                    .inner
            })
            .inner;
        match action {
            controls::Action::None => {}
            controls::Action::SelectPreset(index) => self.select_preset(index),
            controls::Action::Reset => {
                let index = presets::ALL
                    .iter()
                    .position(|p| p.name == self.state.preset)
                    .unwrap_or(0);
                self.select_preset(index);
                self.state.units = Units::default();
            }
            controls::Action::CopyLink => match session::to_fragment(&self.state) {
                Ok(fragment) => {
                    let link = platform::share(&fragment).unwrap_or_else(|| format!("#{fragment}"));
                    ui.ctx().copy_text(link.clone());
                    self.link = Some(link);
                }
                Err(message) => self.notice = Some(format!("No link: {message}")),
            },
        }
        let mut exports = Vec::new();
        let edit = editor::editor_window(
            ui.ctx(),
            &mut self.state,
            &self.model_errors,
            &self.helicopter,
        );
        self.editor_action(edit, ui.ctx(), &mut exports);
        self.apply_model_edit();
        self.recompute_if_needed();
        self.publish();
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
                campbell::campbell_ui(left, analysis, state, height, &mut exports);
                response::response_ui(left, analysis, state, height, &mut exports);
                mode_shape::mode_shape_ui(right, helicopter, analysis, state, height, &mut exports);
                lower_ui(right, analysis, state, height, &mut exports);
            });
        });
        self.carry_out(exports, ui.ctx());
        self.take_screenshot(ui.ctx());
        self.persist();
    }

    fn editor_action(
        &mut self,
        action: editor::Action,
        ctx: &egui::Context,
        exports: &mut Vec<Export>,
    ) {
        match action {
            editor::Action::None => {}
            editor::Action::Import => {
                if let Err(message) = platform::pick_model_file(&self.inbox, ctx) {
                    self.notice = Some(format!("Not imported: {message}"));
                }
            }
            editor::Action::Export => match self.state.model.to_toml() {
                Ok(text) => exports.push(Export::Text {
                    name: "tandem-model.toml".into(),
                    mime: "application/toml",
                    text,
                }),
                Err(e) => self.notice = Some(format!("Not exported: {e}")),
            },
            editor::Action::Revert => {
                if let Some(preset) = presets::find(&self.state.preset)
                    && let Ok(model) = ModelFile::from_toml(preset.toml)
                {
                    self.state.model = model;
                }
            }
        }
    }

    /// Files dropped on the window or picked become imports.
    fn receive_files(&mut self, ctx: &egui::Context) {
        for file in ctx.input(|i| i.raw.dropped_files.clone()) {
            if let Err(message) = platform::read_dropped(file, &self.inbox, ctx) {
                self.notice = Some(format!("Not imported: {message}"));
            }
        }
        let files: Vec<platform::Picked> = self.inbox.borrow_mut().drain(..).collect();
        for file in files {
            self.import_model(&file.name, &file.bytes);
        }
    }

    /// Writes the files the panels asked for; a PNG waits for the screenshot of this frame.
    fn carry_out(&mut self, exports: Vec<Export>, ctx: &egui::Context) {
        for export in exports {
            match export {
                Export::Text { name, mime, text } => self.save(&name, mime, text.as_bytes()),
                Export::Png { name, rect } => {
                    let slot = Arc::clone(&self.screenshot);
                    let repaint = ctx.clone();
                    ctx.request_screenshot(move |image| {
                        if let Ok(mut slot) = slot.lock() {
                            *slot = Some(image);
                        }
                        repaint.request_repaint();
                    });
                    self.pending_png = Some((name, rect));
                }
            }
        }
    }

    fn take_screenshot(&mut self, ctx: &egui::Context) {
        if self.pending_png.is_none() {
            return;
        }
        // Keep frames coming until the picture arrives: a repaint asked for from the
        // integration's callback, during painting, can be missed.
        ctx.request_repaint();
        let Some(image) = self.screenshot.lock().ok().and_then(|mut slot| slot.take()) else {
            return;
        };
        if let Some((name, rect)) = self.pending_png.take() {
            let region = image.region(&rect, Some(ctx.pixels_per_point()));
            match platform::encode_png(&region) {
                Ok(bytes) => self.save(&name, "image/png", &bytes),
                Err(message) => self.notice = Some(format!("Not saved {name}: {message}")),
            }
        }
    }

    fn save(&mut self, name: &str, mime: &str, bytes: &[u8]) {
        match platform::save_file(name, mime, bytes) {
            Ok(Some(place)) => self.notice = Some(format!("Saved {place}.")),
            Ok(None) => {}
            Err(message) => self.notice = Some(format!("Not saved {name}: {message}")),
        }
    }

    /// Saves the state when it changed and was solved (an invalid model or value is not worth
    /// returning to after a reload: it would be refused, so the last good save stays).
    fn persist(&mut self) {
        let solved = self.model_errors.is_empty() && self.error.is_none();
        if solved && self.saved.as_ref() != Some(&self.state) {
            match session::to_saved(&self.state).and_then(|json| platform::store(&json)) {
                Ok(()) => self.saved = Some(self.state.clone()),
                // Said once: the state stays unsaved, and is tried again when it changes.
                Err(message) => {
                    if self.save_failed.as_deref() != Some(message.as_str()) {
                        self.notice = Some(format!("Not saved in the browser: {message}"));
                        self.save_failed = Some(message);
                    }
                }
            }
        }
    }

    /// The page's text readout of the current result, in the current units.
    fn publish(&mut self) {
        let Some(analysis) = &self.analysis else {
            return;
        };
        let readout = readout(analysis, self.state.units);
        if readout != self.published {
            platform::publish_readout(&readout);
            self.published = readout;
        }
    }
}

/// The current result as text: the parameters and each mode's label.
pub fn readout(analysis: &Analysis, units: Units) -> String {
    let p = &analysis.parameters;
    let s = &analysis.settings.response;
    let mut text = format!(
        "Ω = {} rad/s, ω_f1 = {} rad/s, K = {} / {}, g_h = {}, case {}, {:?}",
        p.rotor_speed,
        p.fuselage_bending_frequency,
        p.southwell_front,
        p.southwell_rear,
        p.structural_damping,
        s.case.name(),
        s.method
    );
    for mode in &analysis.modes.elastic {
        text.push('\n');
        text.push_str(&mode_label(mode, p.rotor_speed, units));
    }
    text
}

fn lower_ui(
    ui: &mut Ui,
    analysis: &Analysis,
    state: &mut AppState,
    height: f32,
    exports: &mut Vec<Export>,
) {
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
        LowerTab::Trends => trends::trends_ui(ui, analysis, state, height, exports),
        LowerTab::Modes => tables::modes_table_ui(ui, analysis, state.units, exports),
        LowerTab::Matrix => tables::matrix_ui(ui, analysis),
    }
}

/// The text of a mode in the mode list: number, S/A, frequency in the chosen unit and, unless
/// that is per-rev already, per-rev.
pub fn mode_label(mode: &ElasticMode, rotor_speed: f64, units: Units) -> String {
    let unit = units.frequency.at(rotor_speed);
    let per_rev = crate::report::per_rev(mode.frequency, rotor_speed)
        .filter(|_| unit != FrequencyUnit::PerRev)
        .map_or_else(String::new, |p| format!("  {p:.2}P"));
    format!(
        "Mode {}  {:?}  {}{per_rev}",
        mode.number,
        mode.symmetry,
        unit.format(mode.frequency, rotor_speed, 3)
    )
}

/// The "CSV" and "PNG" buttons of a panel, and what was clicked.
#[derive(Debug, Default, Clone, Copy)]
pub struct ExportButtons {
    csv: bool,
    png: bool,
}

impl ExportButtons {
    /// The buttons for `what` (a CSV button only if `with_csv`).
    pub fn ui(ui: &mut Ui, what: &str, with_csv: bool) -> Self {
        let mut clicked = Self::default();
        if with_csv {
            clicked.csv = ui
                .small_button("CSV")
                .on_hover_text(format!("Save {what} as CSV (rad/s, full precision)"))
                .clicked();
        }
        clicked.png = ui
            .small_button("PNG")
            .on_hover_text(format!("Save a picture of {what}"))
            .clicked();
        clicked
    }

    /// Queues the files asked for: `name`.csv from `csv`, `name`.png of the screen's `rect`.
    pub fn queue(
        self,
        name: &str,
        rect: Rect,
        csv: impl FnOnce() -> String,
        exports: &mut Vec<Export>,
    ) {
        if self.csv {
            exports.push(Export::Text {
                name: format!("{name}.csv"),
                mime: "text/csv",
                text: csv(),
            });
        }
        if self.png {
            exports.push(Export::Png {
                name: format!("{name}.png"),
                rect,
            });
        }
    }
}

/// The app's typeface for all text, proportional and monospace: egui's Ubuntu-Light. Call it
/// once on the context before the first frame.
pub fn install_fonts(ctx: &egui::Context) {
    const NAME: &str = "Ubuntu-Light";
    let mut fonts = egui::FontDefinitions::empty();
    fonts.font_data.insert(
        NAME.to_owned(),
        std::sync::Arc::new(egui::FontData::from_static(
            epaint_default_fonts::UBUNTU_LIGHT,
        )),
    );
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        fonts.families.insert(family, vec![NAME.to_owned()]);
    }
    ctx.set_fonts(fonts);
}

/// Highest frequency a plot draws in `unit`: per-rev stops at 8P (a fixed frequency goes to
/// infinity per rev at rest), the absolute units do not stop.
pub fn frequency_ceiling(unit: FrequencyUnit) -> f64 {
    if unit == FrequencyUnit::PerRev {
        8.0
    } else {
        f64::INFINITY
    }
}

/// What `add` drew and the screen region it took (a plot with its axes, for a PNG).
pub fn region<R>(ui: &mut Ui, add: impl FnOnce(&mut Ui) -> R) -> (R, Rect) {
    let scope = ui.scope(add);
    (scope.inner, scope.response.rect)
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

    /// The desktop's saved state (the web saves on change, see `persist`).
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if self.model_errors.is_empty() && self.error.is_none() {
            match self.saved_state() {
                Ok(json) => storage.set_string(session::STORAGE_KEY, json),
                // The window is closing: the log is the only place left to say it.
                Err(message) => eprintln!("tandem: the state was not saved: {message}"),
            }
        }
    }
}
