//! Following a lesson: its link, entering a step (its preset, its settings, the panels it
//! points at brought into view), the frames around what it points at, and the controls'
//! teaching buttons.

use egui::Ui;

use super::state::{Panel, Theme};
use super::view::Action;
use super::{TandemApp, lesson};
use crate::presets;

impl TandemApp {
    /// Opens a lesson's link, `lesson=NAME&step=N` (N from 1; the first step without it).
    pub(super) fn open_lesson_link(&mut self, fragment: &str) {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct LessonLink {
            lesson: String,
            step: Option<usize>,
        }
        let opened = serde_urlencoded::from_str::<LessonLink>(fragment)
            .map_err(|e| e.to_string())
            .and_then(|link| lesson::LessonState::open(&link.lesson, link.step.unwrap_or(1)));
        match opened {
            Ok(lesson) => self.enter_lesson(lesson),
            Err(message) => {
                self.shell
                    .notices
                    .push(format!("The lesson link was not used ({message})."));
            }
        }
    }

    /// Follows `lesson` from its current step: its preset's model, then the step's settings.
    pub(super) fn enter_lesson(&mut self, lesson: lesson::LessonState) {
        if let Some(index) = presets::ALL
            .iter()
            .position(|p| p.name == lesson.lesson.preset)
            && (self.state.preset != lesson.lesson.preset
                || self.state.model != self.document.helicopter.model)
        {
            self.select_preset(index);
        }
        let actions = lesson.enter(&self.document.helicopter);
        self.show_panels(&lesson.highlighted());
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

    /// The frames around what the lesson's step points at.
    pub(super) fn lesson_highlight_ui(&self, ui: &Ui) {
        if let Some(lesson) = &self.shell.lesson {
            lesson::highlight_ui(ui, &lesson.highlighted());
        }
    }
}

/// Keys, the lessons, the projector view and the theme.
pub(super) fn teaching_buttons_ui(ui: &mut Ui, theme: Theme, actions: &mut Vec<Action>) {
    if ui
        .small_button("Keys (?)")
        .on_hover_text("The keyboard: Ω, modes, play, full screen, projector view")
        .clicked()
    {
        actions.push(Action::ToggleKeys);
    }
    for name in crate::lessons::NAMES {
        let (label, hover) = match name {
            "tn3849" => (
                "Lesson: what the paper found",
                "A guided walk through NACA TN 3849's findings, step by step",
            ),
            "fixing-a-resonance" => (
                "Lesson: fixing a resonance",
                "Mode 5 on the 3P blade passage: stiffen the fuselage, or hang a tuned \
                 absorber at the cockpit (and what it costs)",
            ),
            other => (other, "A lesson"),
        };
        if ui.small_button(label).on_hover_text(hover).clicked() {
            actions.push(Action::OpenLesson(name));
        }
    }
    if ui
        .small_button("Projector view (P)")
        .on_hover_text("Large type and two big plots, for a lecture hall")
        .clicked()
    {
        actions.push(Action::TogglePresentation);
    }
    let (other, name) = match theme {
        Theme::Light => (Theme::Dark, "Dark"),
        Theme::Dark => (Theme::Light, "Light"),
    };
    if ui
        .small_button(name)
        .on_hover_text("Switch the colour theme")
        .clicked()
    {
        actions.push(Action::SetTheme(other));
    }
}
