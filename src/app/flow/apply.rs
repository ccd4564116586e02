//! Carrying out the actions the panels return: first those that change only the state, then
//! those that need the platform (files, the clipboard, full screen). Both matches list every
//! variant, so a new action cannot be silently ignored.

use crate::app::flow::actions::{Action, Export};
use crate::app::{TandemApp, io::platform, session, teaching::lesson};
use crate::presets;
use crate::units::Units;

/// The actions that need the platform (files, the clipboard, full screen), handed on by
/// `TandemApp::apply_state`.
pub(crate) enum PlatformAction {
    CopyLink,
    ShareLesson,
    ShareLessonFile(String),
    ImportModel,
    ImportStructureExample,
    ExportModel,
    Export(Export),
    ToggleFullscreen,
}

impl TandemApp {
    /// Carries out what the controls and panels asked for.
    pub fn apply(&mut self, actions: Vec<Action>, ctx: &egui::Context) {
        for action in actions {
            if let Some(action) = self.apply_state(action) {
                self.apply_with_context(action, ctx);
            }
        }
        self.apply_model_edit();
    }

    /// Carries out an action that changes only the app's state; hands on those the platform
    /// carries out. Both matches list every variant: a new action cannot be ignored.
    pub(crate) fn apply_state(&mut self, action: Action) -> Option<PlatformAction> {
        // A panel's view state has one writer, the panel: it follows the actions that concern
        // it here, as its own controls change it while it draws.
        self.views.mode_shape.follow(&action);
        match action {
            Action::SetParameters(parameters) => self.state.parameters = parameters,
            Action::SetRotorSpeed(speed) => self.state.parameters.rotor_speed = speed,
            Action::SelectMode(index) => {
                self.state.selected_mode = index;
                self.state.structural_mode = None;
            }
            Action::SelectStructuralMode(index) => self.state.structural_mode = Some(index),
            Action::SelectModeNumber(number) => self.select_mode_number(number),
            Action::SetCase(case) => self.state.case = case,
            Action::SetHubForces(forces) => self.state.hub_forces = forces,
            Action::SetIndexAngle(index) => {
                let blades = self.document.helicopter.model.rotor.front.blades;
                self.state.index_angle = index;
                self.state.hub_forces = self.state.hub_forces.with_index_angle(index, blades);
            }
            // The mode-shape panel's alone (`ModeShapeView::follow`).
            Action::ShowMotion(_) | Action::TogglePlay => {}
            Action::SetBendingModes(n) => self.state.bending_modes = n,
            Action::SetBasis(basis) => self.state.basis = basis,
            Action::SetForcingFrequency(frequency) => self.state.forcing_frequency = frequency,
            Action::SetMethod(method) => self.state.method = method,
            Action::SetUnits(units) => self.state.units = units,
            Action::SelectPreset(index) => self.select_preset(index),
            Action::Reset => self.reset(),
            Action::DismissNotice(id) => self.shell.notices.dismiss(id),
            Action::ShowEditor(open) => self.state.editor_open = open,
            Action::EditModel(model) => self.state.model = *model,
            Action::RevertModel => self.revert_model(),
            Action::ToggleKeys => self.shell.keys_open = !self.shell.keys_open,
            Action::TogglePresentation => self.views.presentation = !self.views.presentation,
            Action::SetTheme(theme) => self.views.theme = theme,
            Action::OpenLesson(name) => match lesson::LessonState::open(name, 1) {
                Ok(lesson) => self.enter_lesson(lesson),
                Err(message) => self.shell.notices.push(message),
            },
            Action::LessonStep(step) => self.go_to_lesson_step(step),
            Action::ShowAnswer => self.show_answer(),
            Action::CloseLesson => self.shell.lesson = None,
            Action::AnswerLesson(answer) => self.answer_lesson(&answer),
            Action::ToggleWriter => {
                self.views.writer_open = !self.views.writer_open;
                self.views.writer.picking = false;
            }
            Action::PreviewLesson(text) => self.preview_lesson(&text),
            Action::PinDesign => self.pin_design(),
            Action::Unpin(number) => self.shell.pins.retain(|p| p.number != number),
            Action::RestartLesson => {
                if let Some(lesson) = &self.shell.lesson {
                    self.views.lessons.remove(&lesson.lesson.name);
                }
                self.go_to_lesson_step(0);
            }
            Action::CollapseLesson(collapsed) => {
                if let Some(lesson) = &mut self.shell.lesson {
                    lesson.collapsed = collapsed;
                }
            }
            Action::CopyLink => return Some(PlatformAction::CopyLink),
            Action::ShareLesson => return Some(PlatformAction::ShareLesson),
            Action::ShareLessonFile(text) => return Some(PlatformAction::ShareLessonFile(text)),
            Action::ImportModel => return Some(PlatformAction::ImportModel),
            Action::ImportStructureExample => return Some(PlatformAction::ImportStructureExample),
            Action::ExportModel => return Some(PlatformAction::ExportModel),
            Action::Export(export) => return Some(PlatformAction::Export(export)),
            Action::ToggleFullscreen => return Some(PlatformAction::ToggleFullscreen),
        }
        None
    }

    /// Selects the elastic mode numbered `number` (as in the paper), if there is one.
    fn select_mode_number(&mut self, number: usize) {
        // The mode numbers of the analysis about to be made for these parameters.
        self.recompute_if_needed();
        if let Some(index) = self
            .compute
            .analysis
            .as_ref()
            .and_then(|a| a.shown_modes().iter().position(|m| m.number == number))
        {
            self.state.selected_mode = index;
            self.state.structural_mode = None;
        }
    }

    /// The preset's defaults and the paper's units.
    fn reset(&mut self) {
        let index = presets::ALL
            .iter()
            .position(|p| p.name == self.state.preset)
            .unwrap_or(0);
        self.select_preset(index);
        self.state.units = Units::default();
    }

    /// Back to the preset's own model.
    fn revert_model(&mut self) {
        match presets::named(&self.state.preset).and_then(|p| p.model()) {
            Ok(model) => self.state.model = model,
            Err(message) => self.shell.notices.push(format!("Not reverted: {message}")),
        }
    }

    /// To the lesson's step `step` (clamped to its last), the answer hidden.
    fn go_to_lesson_step(&mut self, step: usize) {
        if let Some(mut lesson) = self.shell.lesson.take() {
            lesson.step = step.min(lesson.lesson.steps.len().saturating_sub(1));
            lesson.answer = None;
            self.enter_lesson(lesson);
        }
    }

    /// Keeps the current design to compare with, numbered after the last pin.
    fn pin_design(&mut self) {
        let Some(analysis) = &self.compute.analysis else {
            return;
        };
        if self.shell.pins.len() >= crate::app::flow::pins::MAX_PINS {
            self.shell.notices.push(format!(
                "Not pinned: at most {} pins, unpin one first.",
                crate::app::flow::pins::MAX_PINS
            ));
            return;
        }
        let number = self.shell.pins.iter().map(|p| p.number).max().unwrap_or(0) + 1;
        let model = &self.document.helicopter.model;
        self.shell
            .pins
            .push(crate::app::flow::pins::Pin::of(analysis, model, number));
    }

    /// Judges the student's answer, keeps it in the lesson's progress, shows the verdict.
    fn answer_lesson(&mut self, answer: &crate::lessons::Answer) {
        let Some(lesson) = &mut self.shell.lesson else {
            return;
        };
        let Some(verdict) = lesson.judge(answer) else {
            return;
        };
        let attempt = lesson.attempt(answer, &verdict);
        self.views
            .lessons
            .entry(lesson.lesson.name.clone())
            .or_default()
            .insert(lesson.step, attempt);
        lesson.verdict = Some(verdict);
    }

    /// Reveals the step's answer with the model's check of its claims (on the lesson's
    /// preset), once the question is answered.
    fn show_answer(&mut self) {
        if let Some(lesson) = &self.shell.lesson
            && lesson.may_show_answer()
        {
            let preset = crate::app::teaching::lesson_helicopter(lesson).ok();
            let helicopter = preset.as_ref().unwrap_or(&self.document.helicopter);
            let checks = lesson::check_step(lesson, helicopter);
            if let Some(lesson) = &mut self.shell.lesson {
                lesson.answer = Some(checks);
            }
        }
    }

    /// Carries out an action that needs the context: files, the clipboard, full screen.
    fn apply_with_context(&mut self, action: PlatformAction, ctx: &egui::Context) {
        match action {
            PlatformAction::CopyLink => self.copy_link(ctx),
            PlatformAction::ShareLesson => {
                if let Some(fragment) = self
                    .shell
                    .lesson
                    .as_ref()
                    .map(lesson::LessonState::fragment)
                {
                    self.share(&fragment, ctx);
                }
            }
            PlatformAction::ShareLessonFile(text) => match lesson::LessonState::from_file(&text, 1)
            {
                Ok(lesson) => self.share(&lesson.fragment(), ctx),
                Err(message) => self.shell.notices.push(format!("No link: {message}")),
            },
            PlatformAction::ImportStructureExample => self.import_model(
                "tn3849-structure.toml",
                presets::STRUCTURE_EXAMPLE.as_bytes(),
            ),
            PlatformAction::ImportModel => {
                if let Err(message) = platform::pick_model_file(&self.io.inbox, ctx) {
                    self.shell.notices.push(format!("Not imported: {message}"));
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
                Err(e) => self.shell.notices.push(format!("Not exported: {e}")),
            },
            PlatformAction::Export(export) => self.export(export, ctx),
            PlatformAction::ToggleFullscreen => {
                if let Err(message) = platform::toggle_fullscreen(ctx) {
                    self.shell
                        .notices
                        .push(format!("No full screen: {message}"));
                }
            }
        }
    }

    fn export(&mut self, export: Export, ctx: &egui::Context) {
        if let Some(message) = self.io.exporter.export(export, ctx) {
            self.shell.notices.push(message);
        }
    }

    fn copy_link(&mut self, ctx: &egui::Context) {
        match session::to_fragment(&self.state) {
            Ok(fragment) => self.share(&fragment, ctx),
            Err(message) => self.shell.notices.push(format!("No link: {message}")),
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
}
