//! Teaching: following a lesson (its link, entering a step — its preset, its settings, the
//! panels it points at brought into view — its band and the frames around what it points at),
//! the keys, the projector view's chrome and the controls' teaching buttons.

pub mod lesson;
pub mod writer;

use egui::Ui;

use crate::app::flow::actions::Action;
use crate::app::flow::state::Panel;
use crate::app::panels::trends::Trend;
use crate::app::{TandemApp, controls, controls::keys, shell::layout};
use crate::presets;
use crate::solver::Helicopter;

impl TandemApp {
    /// Opens a lesson's link: `lesson=NAME&step=N` (a shipped lesson) or
    /// `lesson-file=DATA&step=N` (a lesson's own file, compressed); N from 1, the first step
    /// without it.
    pub(crate) fn open_lesson_link(&mut self, fragment: &str) {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct LessonLink {
            lesson: Option<String>,
            #[serde(rename = "lesson-file")]
            file: Option<String>,
            step: Option<usize>,
        }
        let max = crate::app::session::MAX_FRAGMENT_LEN;
        let opened = (fragment.len() <= max)
            .then_some(fragment)
            .ok_or_else(|| format!("it is {} characters long, more than {max}", fragment.len()))
            .and_then(|f| {
                serde_urlencoded::from_str::<LessonLink>(f)
                    .map_err(|e| crate::lessons::quote(&e.to_string()))
            })
            .and_then(|link| {
                let step = link.step.unwrap_or(1);
                match (link.lesson, link.file) {
                    (Some(name), None) => lesson::LessonState::open(&name, step),
                    (None, Some(file)) => {
                        let bytes =
                            crate::app::io::codec::unpack(&file, crate::lessons::MAX_LESSON_BYTES)
                                .map_err(|e| format!("lesson-file: {e}"))?;
                        let text = String::from_utf8(bytes)
                            .map_err(|_| "lesson-file: not UTF-8 text".to_owned())?;
                        lesson::LessonState::from_file(&text, step)
                    }
                    _ => Err("one of lesson and lesson-file".to_owned()),
                }
            });
        match opened {
            Ok(lesson) => self.open_checked(lesson),
            Err(message) => {
                self.shell
                    .notices
                    .push(format!("The lesson link was not used ({message})."));
            }
        }
    }

    /// Opens a lesson file dropped on the page (or picked).
    pub(crate) fn import_lesson(&mut self, name: &str, text: &str) {
        match lesson::LessonState::from_file(text, 1) {
            Ok(lesson) => self.open_checked(lesson),
            Err(message) => self.shell.notices.push(format!(
                "The lesson {} was not used: {message}",
                crate::lessons::quote(name)
            )),
        }
    }

    /// Opens the writer's draft (its TOML) as a dropped file, its earlier answers forgotten,
    /// so its author sees what a student will.
    pub(crate) fn preview_lesson(&mut self, text: &str) {
        match lesson::LessonState::from_file(text, 1) {
            Ok(lesson) => {
                self.views.lessons.remove(&lesson.lesson.name);
                self.open_checked(lesson);
            }
            Err(message) => self
                .shell
                .notices
                .push(format!("The lesson was not previewed: {message}")),
        }
    }

    /// Enters `lesson` after checking every step against its preset: what the model does not
    /// bear out is said (an imported lesson is never silently accepted).
    fn open_checked(&mut self, lesson: lesson::LessonState) {
        let title = crate::lessons::quote(&lesson.lesson.title);
        // A lesson whose model does not load is not said to hold: its preset's error is said.
        let problems = match lesson_helicopter(&lesson) {
            Ok(h) => crate::lessons::problems(&lesson.lesson, &h, 3),
            Err(e) => vec![e.to_string()],
        };
        if lesson.source.is_some() || !problems.is_empty() {
            self.shell.notices.push(if problems.is_empty() {
                format!(
                    "Opened the lesson {title}: its {} steps' claims hold in the model.",
                    lesson.lesson.steps.len()
                )
            } else {
                format!(
                    "The lesson {title} says what the model does not show: {}",
                    problems.join("; ")
                )
            });
        }
        self.enter_lesson(lesson);
    }

    /// Follows `lesson` from its current step: its preset's model, then the step's settings;
    /// the step rendered on the preset (its own absorber, if any, comes from its settings) with
    /// the verdict on an answer given before.
    pub(crate) fn enter_lesson(&mut self, mut lesson: lesson::LessonState) {
        // A preset that does not load was said when the lesson opened (`open_checked`).
        let preset = lesson_helicopter(&lesson).ok();
        let attempt = self
            .views
            .lessons
            .get(&lesson.lesson.name)
            .and_then(|steps| steps.get(&lesson.step));
        lesson.render(
            preset.as_ref().unwrap_or(&self.document.helicopter),
            attempt,
        );
        if let Some(index) = presets::ALL
            .iter()
            .position(|p| p.name == lesson.lesson.preset)
            && (self.state.preset != lesson.lesson.preset
                || self.state.model != self.document.helicopter.model)
        {
            self.select_preset(index);
        }
        let actions = lesson.enter(&self.document.helicopter, preset.as_ref());
        self.show_panels(&lesson.highlighted());
        if lesson.highlighted().contains(&Panel::Lower) {
            self.views.lower.tab = crate::app::LowerTab::Trends;
            let step = lesson.lesson.steps.get(lesson.step);
            if let Some(trend) =
                step.and_then(|s| trend_named(&s.look).or_else(|| trend_named(&s.text)))
            {
                self.views.lower.trend = trend;
            }
        }
        self.shell.lesson = Some(lesson);
        for action in actions {
            // A step sets only the state: nothing is left over for the context.
            let _ = self.apply_state(action);
        }
        // A step's absorber is a model edit.
        self.apply_model_edit();
        self.recompute_if_needed();
    }

    /// Brings the plots among `panels` into view on a narrow screen (the first) and in the
    /// projector view (the first two, or the first beside one already shown).
    fn show_panels(&mut self, panels: &[Panel]) {
        let plots: Vec<Panel> = panels
            .iter()
            .copied()
            .filter(|p| *p != Panel::Controls)
            .collect();
        let Some(&first) = plots.first() else {
            return;
        };
        self.views.narrow = first;
        let second = plots.get(1).copied().unwrap_or_else(|| {
            let [a, b] = self.views.presented;
            if a == first { b } else { a }
        });
        self.views.presented = [first, second];
    }

    /// The projector view's chrome: a bar to choose the two plots (or leave) and the sliders
    /// along the bottom; `ui` draws the plots between them, side by side (stacked on an upright
    /// screen).
    pub(crate) fn presentation_chrome_ui(&mut self, ui: &mut Ui) -> Vec<Action> {
        let ctx = ui.ctx().clone();
        let mut actions = Vec::new();
        let bar = egui::Panel::top("presentation_bar").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.strong("Tandem");
                for (label, chosen) in ["first plot", "second plot"]
                    .into_iter()
                    .zip(self.views.presented.iter_mut())
                {
                    egui::ComboBox::from_label(label)
                        .selected_text(chosen.title())
                        .show_ui(ui, |ui| {
                            for panel in &Panel::ALL[1..] {
                                ui.selectable_value(chosen, *panel, panel.title());
                            }
                        });
                }
                if ui
                    .button("Leave (P)")
                    .on_hover_text("Leave the projector view")
                    .clicked()
                {
                    actions.push(Action::TogglePresentation);
                }
            });
        });
        layout::record(&ctx, "tabs", bar.response.rect);
        let analysis = self.compute.analysis.as_ref();
        let bottom = egui::Panel::bottom("presentation_sliders").show(ui, |ui| {
            controls::compact_sliders_ui(ui, &self.state, analysis)
        });
        layout::record(&ctx, "controls", bottom.response.rect);
        actions.extend(bottom.inner);
        actions
    }

    /// The keys pressed, the list of keys and the lesson's band (docked under the space the
    /// panels share).
    pub(crate) fn keys_and_lesson_ui(&mut self, ui: &mut Ui) -> Vec<Action> {
        let ctx = ui.ctx().clone();
        let steps = self
            .shell
            .lesson
            .as_ref()
            .map(|l| (l.step, l.lesson.steps.len()));
        let mut actions = keys::key_actions(
            &ctx,
            self.compute.analysis.as_ref(),
            self.state.selected_mode,
            steps,
        );
        keys::keys_window(&ctx, &mut self.shell.keys_open);
        if let Some(lesson) = &mut self.shell.lesson {
            let projector = self.views.presentation;
            let attempt = self
                .views
                .lessons
                .get(&lesson.lesson.name)
                .and_then(|steps| steps.get(&lesson.step));
            actions.extend(lesson::lesson_panel_ui(ui, lesson, attempt, projector));
        }
        actions
    }

    /// The lesson writer: beside the plots, or the whole of a narrow screen.
    pub(crate) fn writer_ui(&mut self, ui: &mut Ui, narrow: bool) -> Vec<Action> {
        let now = (&self.state, self.compute.analysis.as_ref());
        crate::app::teaching::writer::writer_panel_ui(ui, &mut self.views.writer, now, narrow)
    }

    /// The frames around what the lesson's step points at.
    pub(crate) fn lesson_highlight_ui(&self, ui: &Ui) {
        if let Some(lesson) = &self.shell.lesson {
            lesson::highlight_ui(ui, &lesson.highlighted());
        }
    }
}

/// The trend plot a step's words name ("Fig. 5 in the trends", "the 3P response"), shown
/// where the four do not fit.
fn trend_named(words: &str) -> Option<Trend> {
    let words = words.to_ascii_lowercase();
    let named = |names: &[&str]| names.iter().any(|n| words.contains(n));
    [
        (Trend::Fuselage, &["fig. 4"][..]),
        (Trend::Southwell, &["fig. 5"]),
        (Trend::ThreeMode, &["fig. 6"]),
        (
            Trend::BladePassage,
            &["blade passage", "blade-passage", "p response"],
        ),
    ]
    .into_iter()
    .find_map(|(trend, names)| named(names).then_some(trend))
}

/// The model a lesson is about: its preset's, or why it does not load.
pub(crate) fn lesson_helicopter(
    lesson: &lesson::LessonState,
) -> Result<Helicopter, presets::PresetError> {
    presets::named(&lesson.lesson.preset).and_then(|p| p.helicopter())
}
