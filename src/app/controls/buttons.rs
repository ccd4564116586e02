//! The controls' teaching buttons: the keys' list, the shipped lessons, the lesson writer, the
//! projector view and the colour theme.

use egui::Ui;

use crate::app::flow::actions::{Action, LessonAction, StateAction};
use crate::app::flow::state::Theme;
use crate::app::shell::layout;

/// Keys, the lessons, the projector view and the theme.
pub fn teaching_buttons_ui(ui: &mut Ui, theme: Theme, actions: &mut Vec<Action>) {
    if ui
        .small_button("Keys (?)")
        .on_hover_text("The keyboard: Ω, modes, play, full screen, projector view")
        .clicked()
    {
        actions.push(Action::State(StateAction::ToggleKeys));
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
            "one-shaker" => (
                "Lesson: why one shaker is not enough",
                "A shake test at one point misses modes: close modes merge, forces in phase \
                 miss the antisymmetric ones, and a mode whose hubs hardly move shows no peak",
            ),
            "blade-count" => (
                "Lesson: blade count and the harmonics",
                "Two, three and four blades: only the multiples of pP reach the hub, and where \
                 they fall among the modes",
            ),
            other => (other, "A lesson"),
        };
        if ui.small_button(label).on_hover_text(hover).clicked() {
            actions.push(Action::Lesson(LessonAction::OpenLesson(name)));
        }
    }
    let write = ui.small_button("Write a lesson").on_hover_text(
        "Record steps from what the app shows, point them at panels, ask a question the \
         solver checks; preview, save or share the lesson as a link",
    );
    layout::record(ui.ctx(), "write_lesson", write.rect);
    if write.clicked() {
        actions.push(Action::State(StateAction::ToggleWriter));
    }
    if ui
        .small_button("Projector view (P)")
        .on_hover_text("Large type and two big plots, for a lecture hall")
        .clicked()
    {
        actions.push(Action::State(StateAction::TogglePresentation));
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
        actions.push(Action::State(StateAction::SetTheme(other)));
    }
}
