//! The Tandem app: one screen of panels over the solver library.
//!
//! How a slider reaches the plots, in one frame of [`TandemApp::ui`]:
//! 1. `controls::controls_ui` draws the sliders from [`AppState`] (read only) and returns an
//!    [`Action::SetParameters`] when one moves; the editor window returns its edits the same way.
//! 2. [`TandemApp::apply`] carries the actions out on the state; an edited model is validated.
//! 3. `TandemApp::recompute_if_needed` sees that the parameters differ from those of the last
//!    [`analysis::Analysis`] and calls [`analysis::analyse_from`] once.
//! 4. The four panels — `campbell::CampbellView`, [`ModeShapeView`],
//!    [`ResponseView`], [`LowerView`] (trends and tables) — each draw in their
//!    own cell of [`layout::grid`] from that one result and return actions (the Campbell
//!    cursor's [`Action::SetRotorSpeed`], a clicked mode), applied after them.
//!
//! A model with structural tables takes the same path: the analysis's
//! [`analysis::StructureAnalysis`] then also holds the coupled modes at Ω with N modes per
//! component ([`analysis::CoupledModes`]), which the Structure tab lists, the mode-shape panel
//! draws when one is chosen there (`AppState::structural_mode`) and the response panel adds.
//!
//! No panel solves anything or writes the state; each keeps its own view state ([`Views`]).
//! Nothing changes and nothing animates: no repaint is requested, the app idles. `session`
//! turns the state into a saved state or a link and back; `platform` holds what differs between
//! desktop and web; `export` writes files; `style` is the look.

pub mod controls;
pub mod flow;
pub mod io;
pub mod panels;
pub mod session;
pub mod shell;
pub mod teaching;
pub mod views;

use egui::Ui;

use self::controls::editor;
use self::flow::document::{self, Document};
use self::io::{export, platform};
use self::panels::campbell;
use self::shell::{layout, style};
use self::teaching::{lesson, writer};

pub use self::flow::actions::{Action, Export, Motion};
pub use self::flow::state::{AppState, Panel, Theme};
pub use self::panels::lower::{LowerTab, LowerView};
pub use self::panels::mode_shape::{ModeShapeView, ShapeView};
pub use self::panels::response::ResponseView;
pub use self::panels::{Inputs, View};
pub use self::shell::notices::{Notice, Notices, SHOWN_SECONDS as NOTICE_SECONDS};
pub use self::shell::readout::{mode_label, readout};
pub use self::shell::style::{PRESENTATION_ZOOM, line_thickness};
pub use self::shell::style::{curve_mode_number, install_fonts, mode_color};
pub use self::views::{Views, ZOOM_RANGE};
use crate::analysis::{self, Analysis, AnalysisSettings};
use crate::model::FieldError;
use crate::solver::response::{HubForces, LoadCase, Method, ResponseSettings};
use crate::solver::{Helicopter, Parameters};

/// Below this width (points) the panels are shown one at a time: a phone, a tablet upright.
pub const NARROW_WIDTH: f32 = 900.0;
/// Width of the controls at the left of a wide screen, points.
const CONTROLS_WIDTH: f32 = 300.0;

/// How the screen is arranged this frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Arrangement {
    /// The controls at the left, the four panels in a grid.
    Wide,
    /// Tabs, one panel at a time (a phone, a tablet upright).
    Narrow,
    /// The projector view: a bar, two large plots, the sliders along the bottom.
    Projector,
}

/// What the last analysis was computed for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Solved {
    model_revision: u64,
    parameters: Parameters,
    case: LoadCase,
    hub_forces: HubForces,
    method: Method,
    bending_modes: crate::solver::synthesis::BendingModes,
    basis: analysis::Basis,
}

/// The app: state, the current model and the analysis of the current state.
pub struct TandemApp {
    /// What the user has set.
    pub state: AppState,
    /// The panels' own view state.
    pub views: Views,
    campbell: campbell::CampbellView,
    /// The model solved, beside the edited one in `state`.
    document: Document,
    /// The analysis drawn and what it was made from.
    compute: Compute,
    /// What surrounds the panels: messages, the keys' list, the lesson, the zoom.
    shell: Shell,
    /// What comes in and goes out: files, downloads, the saved state, the page's elements.
    io: Io,
}

/// The analysis and what it was computed for.
#[derive(Default)]
struct Compute {
    analysis: Option<Analysis>,
    computed: Option<Solved>,
    /// Last solver error, shown instead of updating the plots.
    error: Option<String>,
    /// Wall time of the last recompute, ms.
    recompute_ms: f64,
}

/// The app's chrome.
#[derive(Default)]
struct Shell {
    /// The messages for the user (a refused link, an import, a saved file).
    notices: Notices,
    /// The last link made with "Copy link", shown for copying by hand.
    link: Option<String>,
    /// The list of keys is shown.
    keys_open: bool,
    /// The zoom factor last set on the context (None before the first frame).
    applied_zoom: Option<f32>,
    /// The lesson being followed.
    lesson: Option<lesson::LessonState>,
    /// The designs pinned to compare with (not saved: they are results).
    pins: Vec<flow::pins::Pin>,
}

/// The platform's side: files in, files out, the saved state, the page.
#[derive(Default)]
struct Io {
    /// Files picked in the browser, arriving after the frame that asked.
    inbox: platform::Inbox,
    exporter: export::Exporter,
    /// The state and views as last saved (the web saves on change).
    saved: Option<(AppState, Views)>,
    /// Why the last save failed, said once until it changes.
    save_failed: Option<String>,
    /// What was last published to the page: readout, notice, layout.
    published: [String; 3],
}

impl TandemApp {
    /// The app on the literal Table I preset, the paper's units and operating point.
    pub fn new() -> Result<Self, String> {
        let (preset, helicopter) = document::load_preset(0)?;
        let mut app = Self {
            state: AppState::for_preset(&preset, &helicopter),
            views: Views::default(),
            campbell: campbell::CampbellView,
            document: Document {
                helicopter,
                model_revision: 0,
                model_errors: Vec::new(),
            },
            compute: Compute::default(),
            shell: Shell::default(),
            io: Io::default(),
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
        if let Some(fragment) =
            fragment.filter(|f| f.starts_with("lesson=") || f.starts_with("lesson-file="))
        {
            app.open_lesson_link(fragment);
            return Ok(app);
        }
        let restored = match (fragment, saved) {
            (Some(fragment), _) => session::from_fragment(fragment),
            (None, Some(saved)) => session::from_saved(saved),
            (None, None) => return Ok(app),
        };
        match restored {
            Ok(restored) => {
                app.views = restored.views;
                app.replace(restored.state, restored.helicopter);
            }
            Err(message) => app.shell.notices.push(message),
        }
        Ok(app)
    }

    /// The lesson being followed: its name and current step (1-based).
    pub fn lesson_step(&self) -> Option<(&str, usize)> {
        self.shell
            .lesson
            .as_ref()
            .map(|l| (l.lesson.name.as_str(), l.step + 1))
    }

    /// The analysis currently drawn.
    pub fn analysis(&self) -> Option<&Analysis> {
        self.compute.analysis.as_ref()
    }

    /// The model currently solved (the last valid one).
    pub fn helicopter(&self) -> &Helicopter {
        &self.document.helicopter
    }

    /// The message of the last failed recompute, if the plots show an older state.
    pub fn error(&self) -> Option<&str> {
        self.compute.error.as_deref()
    }

    /// Why the edited model is not solved: empty when it is.
    pub fn model_errors(&self) -> &[FieldError] {
        &self.document.model_errors
    }

    /// The newest message shown to the user, if any.
    pub fn notice(&self) -> Option<&str> {
        self.shell.notices.latest()
    }

    /// Every message shown to the user, oldest first.
    /// The last link made ("Copy link" or a lesson's "Share").
    pub fn link(&self) -> Option<&str> {
        self.shell.link.as_deref()
    }

    pub fn notices(&self) -> &[Notice] {
        self.shell.notices.all()
    }

    /// Recomputes the analysis when the inputs changed since the last one; on failure keeps
    /// the last good analysis and records the message.
    fn recompute_if_needed(&mut self) {
        let inputs = Solved {
            model_revision: self.document.model_revision,
            parameters: self.state.parameters,
            case: self.state.case,
            hub_forces: self.state.hub_forces,
            bending_modes: self.state.bending_modes,
            basis: self.state.basis,
            method: self.state.method,
        };
        if self.compute.computed == Some(inputs) {
            return;
        }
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
        let previous = self.compute.analysis.as_ref().filter(|_| {
            self.compute.computed.map(|c| c.model_revision) == Some(self.document.model_revision)
        });
        let result = analysis::analyse_from(
            &self.document.helicopter,
            &inputs.parameters,
            &settings,
            previous,
        );
        self.compute.recompute_ms = start.elapsed().as_secs_f64() * 1e3;
        self.compute.computed = Some(inputs);
        match result {
            Ok(analysis) => {
                let modes = analysis.shown_modes().len();
                self.state.selected_mode = self.state.selected_mode.min(modes.saturating_sub(1));
                // A structural mode stays drawn while the synthesis has one at that index.
                let structural = analysis
                    .structure
                    .as_ref()
                    .and_then(|s| s.coupled.as_ref())
                    .map_or(0, |c| c.modes.elastic.len());
                self.state.structural_mode = self.state.structural_mode.filter(|i| *i < structural);
                self.compute.analysis = Some(analysis);
                self.compute.error = None;
            }
            Err(e) => self.compute.error = Some(e.to_string()),
        }
        report_recompute(inputs.parameters.rotor_speed, self.compute.recompute_ms);
    }

    /// The whole screen, one frame: the chrome of the arrangement (on a wide screen the
    /// controls at the left; on a narrow one, under [`NARROW_WIDTH`], tabs and one panel at a
    /// time; in the projector view a bar, the sliders along the bottom and two plots), its
    /// actions carried out, one analysis, then the panels and theirs.
    pub fn ui(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        layout::begin(&ctx);
        self.receive_files(&ctx);
        for message in self.io.exporter.receive() {
            self.shell.notices.push(message);
        }
        if let Some(seconds) = self.shell.notices.expire(ctx.input(|i| i.time)) {
            ctx.request_repaint_after_secs(seconds as f32);
        }
        self.apply_look(&ctx);
        let arrangement = if self.views.presentation {
            Arrangement::Projector
        } else if ctx.content_rect().width() < NARROW_WIDTH {
            Arrangement::Narrow
        } else {
            Arrangement::Wide
        };
        // The chrome, then the lesson's band docked in what is left, before the panels.
        let mut actions = match arrangement {
            Arrangement::Projector => {
                let mut actions = self.presentation_chrome_ui(ui);
                actions.extend(self.keys_and_lesson_ui(ui));
                actions
            }
            Arrangement::Narrow => {
                self.tabs_ui(ui);
                let mut actions = self.keys_and_lesson_ui(ui);
                if self.views.writer_open {
                    actions.extend(self.writer_ui(ui, true));
                } else if self.views.narrow == Panel::Controls {
                    actions.extend(
                        egui::CentralPanel::default()
                            .show(ui, |ui| self.controls_panel_ui(ui, true))
                            .inner,
                    );
                }
                actions
            }
            Arrangement::Wide => {
                let mut actions = egui::Panel::left("controls")
                    .exact_size(CONTROLS_WIDTH)
                    .show(ui, |ui| self.controls_panel_ui(ui, false))
                    .inner;
                if self.views.writer_open {
                    actions.extend(self.writer_ui(ui, false));
                }
                actions.extend(self.keys_and_lesson_ui(ui));
                actions
            }
        };
        if arrangement != Arrangement::Projector {
            actions.extend(editor::editor_window(
                &ctx,
                &self.state,
                &self.document.model_errors,
                &self.document.helicopter,
            ));
        }
        self.apply(actions, &ctx);
        self.recompute_if_needed();
        let shown = self.shown_panels(arrangement);
        let actions = if shown.is_empty() {
            Vec::new()
        } else {
            egui::CentralPanel::default()
                .show(ui, |ui| self.panels_ui(ui, &shown))
                .inner
        };
        if !actions.is_empty() {
            // What the panels asked for shows in the next frame.
            ctx.request_repaint();
            self.apply(actions, &ctx);
        }
        if self.views.writer_open && self.views.writer.picking && arrangement == Arrangement::Wide {
            writer::picking_ui(&ctx, &mut self.views.writer);
        }
        self.lesson_highlight_ui(ui);
        self.publish(&ctx);
        self.persist();
    }

    /// The plots an arrangement shows (none: the narrow screen's controls tab).
    fn shown_panels(&self, arrangement: Arrangement) -> Vec<Panel> {
        match arrangement {
            Arrangement::Wide => Panel::ALL[1..].to_vec(),
            Arrangement::Narrow
                if self.views.narrow == Panel::Controls || self.views.writer_open =>
            {
                Vec::new()
            }
            Arrangement::Narrow => vec![self.views.narrow],
            Arrangement::Projector => {
                let [first, second] = self.views.presented;
                if first == second {
                    vec![first]
                } else {
                    vec![first, second]
                }
            }
        }
    }

    /// The theme, and the zoom: the user's (kept when they zoom with Ctrl + / −), times the
    /// projector view's.
    fn apply_look(&mut self, ctx: &egui::Context) {
        let theme = match self.views.theme {
            Theme::Light => egui::Theme::Light,
            Theme::Dark => egui::Theme::Dark,
        };
        if ctx.theme() != theme {
            ctx.set_theme(theme);
        }
        let factor = if self.views.presentation {
            style::presentation_zoom(ctx)
        } else {
            style::screen_zoom(ctx)
        };
        // Lines thicker again than the zoom makes them: read from the back of a hall.
        style::set_line_thickness(ctx, if self.views.presentation { 1.5 } else { 1.0 });
        match self.shell.applied_zoom {
            // The user zoomed since: that is their zoom now.
            Some(applied) if ctx.zoom_factor() != applied => {
                let (low, high) = ZOOM_RANGE;
                self.views.zoom = (ctx.zoom_factor() / factor).clamp(low, high);
                self.shell.applied_zoom = Some(ctx.zoom_factor());
            }
            Some(applied) if applied == self.views.zoom * factor => {}
            _ => {
                let zoom = self.views.zoom * factor;
                ctx.set_zoom_factor(zoom);
                self.shell.applied_zoom = Some(zoom);
            }
        }
    }

    /// The narrow screen's tabs, one per panel.
    fn tabs_ui(&mut self, ui: &mut Ui) {
        let tabs = egui::Panel::top("tabs").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                for panel in Panel::ALL {
                    ui.selectable_value(&mut self.views.narrow, panel, panel.title());
                }
            });
        });
        layout::record(ui.ctx(), "tabs", tabs.response.rect);
    }

    /// The controls, scrolling; on a narrow screen the sliders take the width, for a thumb.
    fn controls_panel_ui(&mut self, ui: &mut Ui, narrow: bool) -> Vec<Action> {
        layout::record(ui.ctx(), "controls", ui.max_rect());
        let status = controls::Status {
            analysis: self.compute.analysis.as_ref(),
            error: self.compute.error.as_deref(),
            model_errors: self.document.model_errors.len(),
            recompute_ms: self.compute.recompute_ms,
            notices: self.shell.notices.all(),
            helicopter: &self.document.helicopter,
            link: self.shell.link.as_deref(),
            narrow,
            theme: self.views.theme,
            pins: &self.shell.pins,
        };
        egui::ScrollArea::vertical()
            .show(ui, |ui| controls::controls_ui(ui, &self.state, &status))
            .inner
    }

    /// The panels `shown` in a grid of cells: four in 2×2 (Campbell and mode shape above,
    /// response and the lower tabs below), two side by side (stacked on an upright screen),
    /// one filling the space.
    fn panels_ui(&mut self, ui: &mut Ui, shown: &[Panel]) -> Vec<Action> {
        let Some(analysis) = self.compute.analysis.as_ref() else {
            ui.label(self.compute.error.as_deref().unwrap_or("No analysis yet"));
            return Vec::new();
        };
        let inputs = Inputs {
            state: &self.state,
            analysis,
            helicopter: &self.document.helicopter,
            pins: &self.shell.pins,
            projector: self.views.presentation,
        };
        let area = ui.available_rect_before_wrap();
        let (columns, rows) = match shown.len() {
            4 => (2, 2),
            2 => two_panels(area, layout::min_panel(ui.ctx())),
            _ => (1, 1),
        };
        let cells = layout::grid(area, columns, rows, layout::GAP);
        let mut actions = Vec::new();
        for (cell, panel) in cells.into_iter().zip(shown) {
            let view: &mut dyn View = match panel {
                Panel::Campbell => &mut self.campbell,
                Panel::ModeShape => &mut self.views.mode_shape,
                Panel::Response => &mut self.views.response,
                Panel::Lower => &mut self.views.lower,
                Panel::Controls => continue,
            };
            let name = panel.layout_name();
            actions.extend(layout::panel(ui, cell, name, |ui| view.ui(ui, inputs)));
        }
        actions
    }

    /// Files dropped on the window or picked become imports.
    fn receive_files(&mut self, ctx: &egui::Context) {
        for file in ctx.input(|i| i.raw.dropped_files.clone()) {
            if let Err(message) = platform::read_dropped(file, &self.io.inbox, ctx) {
                self.shell.notices.push(format!("Not imported: {message}"));
            }
        }
        let files: Vec<platform::Picked> = self.io.inbox.borrow_mut().drain(..).collect();
        for file in files {
            let bytes = match file.bytes {
                Ok(bytes) => bytes,
                Err(why) => {
                    let name = crate::lessons::quote(&file.name);
                    self.shell
                        .notices
                        .push(format!("Not imported: {name} could not be read ({why})"));
                    continue;
                }
            };
            // A lesson (its steps) opens as one; anything else is a model.
            match std::str::from_utf8(&bytes) {
                Ok(text) if lesson::is_lesson(text) => self.import_lesson(&file.name, text),
                _ => self.import_model(&file.name, &bytes),
            }
        }
    }

    /// The page's text readout of the current result, the message shown and the panels'
    /// rectangles (for screen readers and the browser test).
    fn publish(&mut self, ctx: &egui::Context) {
        let texts = [
            self.compute
                .analysis
                .as_ref()
                .map(|a| readout(a, self.state.units))
                .unwrap_or_default(),
            self.shell.notices.text(),
            layout::rects(ctx).to_json(ctx.zoom_factor()),
        ];
        for ((id, text), published) in platform::PAGE_ELEMENTS
            .iter()
            .zip(texts)
            .zip(&mut self.io.published)
        {
            if text != *published {
                platform::publish(id, &text);
                *published = text;
            }
        }
    }
}

/// Two panels in `area`: side by side on a wide area, stacked on a tall one, whichever gives
/// each at least `least` (the other way if only it does); the first alone if neither does.
fn two_panels(area: egui::Rect, least: egui::Vec2) -> (usize, usize) {
    let fits = |(columns, rows): (usize, usize)| {
        layout::grid(area, columns, rows, layout::GAP)
            .first()
            .is_some_and(|cell| cell.width() >= least.x && cell.height() >= least.y)
    };
    let (beside, stacked) = ((2, 1), (1, 2));
    let (first, second) = if area.width() >= area.height() {
        (beside, stacked)
    } else {
        (stacked, beside)
    };
    [first, second]
        .into_iter()
        .find(|&way| fits(way))
        .unwrap_or((1, 1))
}

/// Tells the page how long the last recompute took (the browser test reads it).
fn report_recompute(rotor_speed: f64, ms: f64) {
    platform::log(&format!("tandem recompute: omega={rotor_speed} ms={ms:.3}"));
}

impl eframe::App for TandemApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        TandemApp::ui(self, ui);
    }

    /// The desktop's saved state (the web saves on change, see `persist`).
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.save_to(storage);
    }
}
