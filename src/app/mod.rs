//! The Tandem app: one screen of panels over the solver library (docs/ARCHITECTURE.md).
//!
//! Its rooms: `flow` (the state, the actions, carrying them out, the document, the compute
//! layer), `panels` (each a [`View`]), `controls`, `teaching` (lessons and the writer),
//! `screen` (the arrangement), `shell` (layout, look, messages), `io` (files, storage, the
//! page, the map's workers), `session` (the saved state and the link) and `views` (the panels'
//! own state). [`TandemApp`] holds them and runs the frame ([`TandemApp::ui`]).
//!
//! How a slider reaches the plots: `controls::controls_ui` draws the sliders from
//! [`AppState`] (read only) and returns `StateAction::SetParameters` when one moves;
//! [`TandemApp::apply`] carries it out (`flow::apply`); `TandemApp::settle` has
//! `flow::compute::Compute::update` make the one analysis ([`crate::analysis::analyse_from`])
//! and the queries at the forcing frequency; the panels draw from them and return their own
//! actions. No panel solves; nothing animates or changes, so the app idles.

pub mod controls;
pub mod flow;
pub mod io;
pub mod panels;
pub mod screen;
pub mod session;
pub mod shell;
pub mod teaching;
pub mod views;

use std::collections::VecDeque;

use egui::Ui;

pub use self::flow::actions::{Action, Export, LessonAction, Motion, PlatformAction, StateAction};
use self::flow::apply::Desk;
use self::flow::compute::Compute;
use self::flow::document::{self, Document};
use self::flow::map::MapWork;
pub use self::flow::state::{AppState, Panel, Theme};
use self::io::{export, persistence, platform};
use self::panels::campbell::CampbellView;
pub use self::panels::lower::{LowerTab, LowerView};
pub use self::panels::mode_shape::{ModeShapeView, ShapeView};
pub use self::panels::response::ResponseView;
pub use self::panels::{Inputs, View};
use self::screen::Arrangement;
pub use self::screen::NARROW_WIDTH;
pub use self::shell::notices::{Notice, Notices, SHOWN_SECONDS as NOTICE_SECONDS};
pub use self::shell::readout::{mode_label, readout};
pub use self::shell::style::{PRESENTATION_ZOOM, line_thickness};
pub use self::shell::style::{curve_mode_number, install_fonts, mode_color};
use self::shell::{Shell, layout};
use self::teaching::lesson::{self, LessonState};
use self::teaching::{Classroom, writer};
pub use self::views::{Views, ZOOM_RANGE};
use crate::analysis::{Analysis, Parts};
use crate::model::FieldError;
use crate::presets;
use crate::solver::Helicopter;

/// The app: state, the current model and the analysis of the current state.
pub struct TandemApp {
    /// What the user has set.
    pub state: AppState,
    /// The panels' own view state.
    pub views: Views,
    campbell: CampbellView,
    /// The model solved, beside the edited one in `state`, and the designs pinned.
    document: Document,
    /// The analysis drawn and what it was made from.
    compute: Compute,
    /// The lesson being followed.
    lesson: Option<LessonState>,
    /// What surrounds the panels: messages, the keys' list, the zoom.
    shell: Shell,
    /// What comes in and goes out: files, downloads, the saved state, the page's elements.
    io: Io,
    /// How the screen was last arranged (wide until the first frame): what it shows decides
    /// which optional parts the analysis computes.
    arrangement: Arrangement,
}

/// The platform's side: files in, files out, the saved state, the page.
#[derive(Default)]
struct Io {
    /// Files picked in the browser, arriving after the frame that asked.
    inbox: platform::Inbox,
    exporter: export::Exporter,
    /// The state last saved.
    saved: session::LastSave,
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
            campbell: CampbellView,
            document: Document::new(helicopter),
            compute: Compute::default(),
            lesson: None,
            shell: Shell::default(),
            io: Io::default(),
            arrangement: Arrangement::Wide,
        };
        app.settle();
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
            let actions = app.classroom().open_link(fragment);
            app.apply_states(actions);
            app.settle();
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
                app.document
                    .replace(&mut app.state, restored.state, restored.helicopter);
                app.settle();
            }
            Err(message) => app.shell.notices.push(message),
        }
        Ok(app)
    }

    /// The lesson being followed: its name and current step (1-based).
    pub fn lesson_step(&self) -> Option<(&str, usize)> {
        self.lesson
            .as_ref()
            .map(|l| (l.lesson.name.as_str(), l.step + 1))
    }

    /// The analysis currently drawn.
    pub fn analysis(&self) -> Option<&Analysis> {
        self.compute.analysis()
    }

    /// The designs pinned to compare with.
    pub fn pins(&self) -> &[flow::pins::Pin] {
        &self.document.pins
    }

    /// How much has been solved since the app started (see [`flow::compute::Made`]).
    pub fn made(&self) -> flow::compute::Made {
        self.compute.made()
    }

    /// The design map's job and the detuning.
    pub fn design_map(&self) -> &MapWork {
        self.compute.map()
    }

    /// The model currently solved (the last valid one).
    pub fn helicopter(&self) -> &Helicopter {
        &self.document.helicopter
    }

    /// The message of the last failed recompute, if the plots show an older state.
    pub fn error(&self) -> Option<&str> {
        self.compute.error()
    }

    /// Why the edited model is not solved: empty when it is.
    pub fn model_errors(&self) -> &[FieldError] {
        &self.document.model_errors
    }

    /// The newest message shown to the user, if any.
    pub fn notice(&self) -> Option<&str> {
        self.shell.notices.latest()
    }

    /// The last link made ("Copy link" or a lesson's "Share").
    pub fn link(&self) -> Option<&str> {
        self.shell.link.as_deref()
    }

    /// Every message shown to the user, oldest first.
    pub fn notices(&self) -> &[Notice] {
        self.shell.notices.all()
    }

    /// Carries out what the controls and panels asked for, in order, each by its kind; then
    /// the edited model and the one analysis follow.
    pub fn apply(&mut self, actions: Vec<Action>, ctx: &egui::Context) {
        let mut queue = VecDeque::from(actions);
        while let Some(action) = queue.pop_front() {
            match action {
                Action::State(action) => self.apply_states([action]),
                Action::Lesson(action) => {
                    let actions = self.classroom().apply(action);
                    self.apply_states(actions);
                }
                Action::Platform(action) => self.apply_platform(action, ctx),
            }
        }
        self.arrangement = Arrangement::of(ctx, &self.views);
        self.settle();
        // The writer's draft, read and checked when it changed, is shown in the next frame.
        if self.views.writer_open && self.compute.read_draft(self.views.writer.to_toml()) {
            ctx.request_repaint();
        }
    }

    /// Carries out state actions: the screen's and panels' view state follows each.
    fn apply_states(&mut self, actions: impl IntoIterator<Item = StateAction>) {
        for action in actions {
            self.views.follow(&action);
            Desk {
                state: &mut self.state,
                document: &mut self.document,
                compute: &mut self.compute,
                shell: &mut self.shell,
            }
            .apply(action);
        }
    }

    /// The one place the analysis is made: the edited model taken if valid, then the analysis
    /// of the state (when it changed since the last).
    fn settle(&mut self) {
        self.compute.want(self.wanted_parts());
        self.document.apply_edit(&mut self.state);
        if self.compute.update(&mut self.state, &self.document) {
            // The browser test reads it.
            platform::log(&format!(
                "tandem recompute: omega={} ms={:.3}",
                self.state.parameters.rotor_speed,
                self.compute.recompute_ms()
            ));
        }
    }

    /// The analysis's optional parts that the panels shown draw: figs. 4–5 on the Trends tab,
    /// the blades re-solved at Ω (and the coupled modes with them) on the Structure tab or
    /// while one of those modes is drawn.
    fn wanted_parts(&self) -> Parts {
        let shown = self.arrangement.shown(&self.views);
        let lower = |tab| shown.contains(&Panel::Lower) && self.views.lower.tab == tab;
        Parts {
            trends: lower(LowerTab::Trends),
            structure_at_speed: lower(LowerTab::Structure) || self.state.structural_mode.is_some(),
        }
    }

    /// Following a lesson, over the parts of the app it reads and changes.
    fn classroom(&mut self) -> Classroom<'_> {
        Classroom {
            lesson: &mut self.lesson,
            progress: &mut self.views.lessons,
            lower: &mut self.views.lower,
            narrow: &mut self.views.narrow,
            presented: &mut self.views.presented,
            state: &self.state,
            helicopter: &self.document.helicopter,
            notices: &mut self.shell.notices,
        }
    }

    /// Carries out an action that needs the platform: files, the clipboard, full screen.
    fn apply_platform(&mut self, action: PlatformAction, ctx: &egui::Context) {
        let notices = &mut self.shell.notices;
        match action {
            PlatformAction::CopyLink => match session::to_fragment(&self.state) {
                Ok(fragment) => self.share(&fragment, ctx),
                Err(message) => notices.push(format!("No link: {message}")),
            },
            PlatformAction::ShareLesson => {
                if let Some(fragment) = self.lesson.as_ref().map(LessonState::fragment) {
                    self.share(&fragment, ctx);
                }
            }
            PlatformAction::ShareLessonFile(text) => match LessonState::from_file(&text, 1) {
                Ok(lesson) => self.share(&lesson.fragment(), ctx),
                Err(message) => notices.push(format!("No link: {message}")),
            },
            PlatformAction::ImportStructureExample => self.import_model(
                "tn3849-structure.toml",
                presets::STRUCTURE_EXAMPLE.as_bytes(),
            ),
            PlatformAction::ImportModel => {
                if let Err(message) = platform::pick_model_file(&self.io.inbox, ctx) {
                    notices.push(format!("Not imported: {message}"));
                }
            }
            PlatformAction::ExportModel => match self.state.model.to_toml() {
                Ok(text) => self.export(
                    Export::Text {
                        name: "tandem-model.toml".into(),
                        mime: "application/toml",
                        text,
                    },
                    ctx,
                ),
                Err(e) => notices.push(format!("Not exported: {e}")),
            },
            PlatformAction::Export(export) => self.export(export, ctx),
            PlatformAction::ToggleFullscreen => {
                if let Err(message) = platform::toggle_fullscreen(ctx) {
                    notices.push(format!("No full screen: {message}"));
                }
            }
        }
    }

    fn export(&mut self, export: Export, ctx: &egui::Context) {
        if let Some(message) = self.io.exporter.export(export, ctx) {
            self.shell.notices.push(message);
        }
    }

    /// Copies the page's address with `fragment`, and shows it for copying by hand.
    fn share(&mut self, fragment: &str, ctx: &egui::Context) {
        if fragment.len() > session::MAX_FRAGMENT_LEN {
            self.shell.notices.push(format!(
                "No link: it would be {} characters long, more than a link may be ({})",
                fragment.len(),
                session::MAX_FRAGMENT_LEN
            ));
            return;
        }
        let link = platform::share(fragment).unwrap_or_else(|| format!("#{fragment}"));
        ctx.copy_text(link.clone());
        self.shell.link = Some(link);
    }

    /// Reads a model file (picked or dropped) into the editor (see [`Document::import`]).
    pub fn import_model(&mut self, name: &str, bytes: &[u8]) {
        let message = self.document.import(&mut self.state, name, bytes);
        self.shell.notices.push(message);
        self.settle();
    }

    /// The whole screen, one frame:
    /// 1. what arrived: files dropped or picked, downloads done, messages expired;
    /// 2. the look (theme, zoom) and the arrangement (see [`screen`]);
    /// 3. the chrome — controls, tabs or the projector's bar, the keys, the lesson's band, the
    ///    writer, the editor — and its actions carried out, the analysis made ([`Self::apply`]);
    /// 4. the design map computed a little further, if it is shown;
    /// 5. the panels, from that analysis, and their actions carried out;
    /// 6. what goes out: the lesson's frames, the page's readout, the saved state.
    pub fn ui(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        layout::begin(&ctx);
        self.compute.start_frame();
        self.receive_files(&ctx);
        for message in self.io.exporter.receive() {
            self.shell.notices.push(message);
        }
        if let Some(seconds) = self.shell.notices.expire(ctx.input(|i| i.time)) {
            ctx.request_repaint_after_secs(seconds as f32);
        }
        screen::apply_look(&ctx, &mut self.views, &mut self.shell);
        let arrangement = Arrangement::of(&ctx, &self.views);
        self.arrangement = arrangement;
        let actions = self.chrome_ui(ui, arrangement);
        self.apply(actions, &ctx);
        let shown = arrangement.shown(&self.views);
        if shown.contains(&Panel::Lower) && self.views.lower.tab == LowerTab::DesignMap {
            io::workers::advance_map(&mut self.compute, &ctx);
        }
        let actions = self.panels_ui(ui, &shown);
        if !actions.is_empty() {
            // What the panels asked for shows in the next frame.
            ctx.request_repaint();
            self.apply(actions, &ctx);
        }
        if self.views.writer_open && self.views.writer.picking && arrangement == Arrangement::Wide {
            writer::picking_ui(&ctx, &mut self.views.writer);
        }
        if let Some(lesson) = &self.lesson {
            lesson::highlight_ui(ui, &lesson.highlighted());
        }
        self.publish(&ctx);
        if self.solved()
            && let Some(message) = self.io.saved.save(&self.state, &self.views)
        {
            self.shell.notices.push(message);
        }
    }

    /// The arrangement's chrome, then the lesson's band docked in what is left, before the
    /// panels; and the editor's window.
    fn chrome_ui(&mut self, ui: &mut Ui, arrangement: Arrangement) -> Vec<Action> {
        let mut actions = match arrangement {
            Arrangement::Projector => screen::presentation_chrome_ui(
                ui,
                &mut self.views.presented,
                &self.state,
                self.compute.analysis(),
            ),
            Arrangement::Narrow => {
                screen::tabs_ui(ui, &mut self.views.narrow);
                Vec::new()
            }
            Arrangement::Wide => {
                egui::Panel::left("controls")
                    .exact_size(screen::CONTROLS_WIDTH)
                    .show(ui, |ui| self.controls_panel_ui(ui, false))
                    .inner
            }
        };
        if arrangement == Arrangement::Wide && self.views.writer_open {
            actions.extend(self.writer_ui(ui, false));
        }
        actions.extend(screen::keys_and_lesson_ui(
            ui,
            self.compute.analysis(),
            &self.state,
            &self.views,
            &mut self.shell.keys_open,
            self.lesson.as_mut(),
        ));
        if arrangement == Arrangement::Narrow {
            if self.views.writer_open {
                actions.extend(self.writer_ui(ui, true));
            } else if self.views.narrow == Panel::Controls {
                let panel = egui::CentralPanel::default();
                actions.extend(panel.show(ui, |ui| self.controls_panel_ui(ui, true)).inner);
            }
        }
        if arrangement != Arrangement::Projector {
            actions.extend(controls::editor::editor_window(
                ui.ctx(),
                &self.state,
                &self.document.model_errors,
                &self.document.helicopter,
            ));
        }
        actions
    }

    /// The plots `shown`, each a [`View`] drawing from the one analysis (or the reason there
    /// is none).
    fn panels_ui(&mut self, ui: &mut Ui, shown: &[Panel]) -> Vec<Action> {
        if shown.is_empty() {
            return Vec::new();
        }
        let Some(analysis) = self.compute.analysis() else {
            let error = self.compute.error().unwrap_or("No analysis yet");
            egui::CentralPanel::default().show(ui, |ui| ui.label(error));
            return Vec::new();
        };
        let inputs = Inputs {
            state: &self.state,
            analysis,
            helicopter: &self.document.helicopter,
            pins: &self.document.pins,
            at_forcing: self.compute.at_forcing(),
            map: self.compute.map(),
            projector: self.views.presentation,
        };
        let (views, campbell) = (&mut self.views, &mut self.campbell);
        egui::CentralPanel::default()
            .show(ui, |ui| {
                screen::panels_ui(ui, shown, inputs, views, campbell)
            })
            .inner
    }

    /// The controls, from the state and what the app knows of it.
    fn controls_panel_ui(&self, ui: &mut Ui, narrow: bool) -> Vec<Action> {
        let status = controls::Status {
            analysis: self.compute.analysis(),
            error: self.compute.error(),
            model_errors: self.document.model_errors.len(),
            recompute_ms: self.compute.recompute_ms(),
            notices: self.shell.notices.all(),
            helicopter: &self.document.helicopter,
            link: self.shell.link.as_deref(),
            narrow,
            theme: self.views.theme,
            pins: &self.document.pins,
            at_forcing: self.compute.at_forcing(),
            map: self.compute.map(),
        };
        screen::controls_panel_ui(ui, &self.state, &status)
    }

    /// The lesson writer: beside the plots, or the whole of a narrow screen.
    fn writer_ui(&mut self, ui: &mut Ui, narrow: bool) -> Vec<Action> {
        let now = (&self.state, self.compute.analysis(), self.compute.reading());
        writer::writer_panel_ui(ui, &mut self.views.writer, now, narrow)
    }

    /// Files dropped on the window or picked become imports: a lesson opens as one, anything
    /// else is a model.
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
            match std::str::from_utf8(&bytes) {
                Ok(text) if lesson::is_lesson(text) => {
                    let actions = self.classroom().import(&file.name, text);
                    self.apply_states(actions);
                    self.settle();
                }
                _ => self.import_model(&file.name, &bytes),
            }
        }
    }

    /// The page's text readout of the current result, the message shown and the panels'
    /// rectangles (for screen readers and the browser test).
    fn publish(&mut self, ctx: &egui::Context) {
        let texts = [
            self.compute
                .analysis()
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

    /// The state to save (JSON with its schema version).
    pub fn saved_state(&self) -> Result<String, String> {
        session::to_saved(&self.state, &self.views)
    }

    /// Whether the state was solved: an invalid model or value is not worth returning to after
    /// a reload (it would be refused), so the last good save stays.
    fn solved(&self) -> bool {
        self.document.model_errors.is_empty() && self.compute.error().is_none()
    }
}

impl eframe::App for TandemApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        TandemApp::ui(self, ui);
    }

    /// The desktop's saved state (the web saves on change, see `session::LastSave`), if it was
    /// solved.
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if self.solved() {
            match self.saved_state() {
                Ok(json) => storage.set_string(persistence::STORAGE_KEY, json),
                // The window is closing: the log is the only place left to say it.
                Err(message) => eprintln!("tandem: the state was not saved: {message}"),
            }
        }
    }
}
