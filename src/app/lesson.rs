//! The lesson window: a shipped lesson's steps one at a time. Entering a step sets its sliders,
//! load case and mode; the answer is revealed on demand with the model's check of the step's
//! claims.

use egui::{RichText, Ui};

use super::layout;
use super::state::Panel;
use super::view::{Action, Motion};
use crate::lessons::{self, Checked, Lesson, Look};
use crate::model::ModelFile;
use crate::solver::{Helicopter, Parameters};

/// Title prefix of the window (the tests find it by it).
pub const TITLE: &str = "Lesson";

/// A lesson being followed.
#[derive(Debug, Clone)]
pub struct LessonState {
    pub lesson: Lesson,
    /// Index of the current step.
    pub step: usize,
    /// The answer of the current step is shown, with the claims' checks.
    pub answer: Option<Vec<Checked>>,
}

impl LessonState {
    /// The shipped lesson `name` at step `step` (1-based, clamped to the lesson's steps).
    pub fn open(name: &str, step: usize) -> Result<Self, String> {
        let lesson = lessons::find(name)?;
        let step = step.clamp(1, lesson.steps.len()) - 1;
        Ok(Self {
            lesson,
            step,
            answer: None,
        })
    }

    /// What entering the current step sets: the sliders (the others at the preset's values at
    /// Ω = 30), the load case and the mode.
    pub fn enter(&self, helicopter: &Helicopter) -> Vec<Action> {
        let Some(step) = self.lesson.steps.get(self.step) else {
            return Vec::new();
        };
        let mut actions = vec![Action::SetParameters(
            step.set.parameters(Parameters::of(helicopter)),
        )];
        if let Some(case) = step.set.case {
            actions.push(Action::SetCase(case));
        }
        if let Some(forces) = step.set.hub_forces {
            actions.push(Action::SetHubForces(forces));
        }
        if let Some(number) = step.set.mode {
            actions.push(Action::SelectModeNumber(number));
        }
        // A step without a forcing frequency shows the mode, not a motion left from another.
        actions.push(Action::SetForcingFrequency(step.set.forcing_frequency));
        if step.set.forcing_frequency.is_none() {
            actions.push(Action::ShowMotion(Motion::Mode));
        }
        if let Some(method) = step.set.method {
            actions.push(Action::SetMethod(method));
        }
        // The step's absorber, or none.
        let absorbers: Vec<_> = step.set.absorber.into_iter().collect();
        if absorbers != helicopter.model.absorbers {
            let model = ModelFile {
                absorbers,
                ..helicopter.model.clone()
            };
            actions.push(Action::EditModel(Box::new(model)));
        }
        actions
    }

    /// The panels the current step points at.
    pub fn highlighted(&self) -> Vec<Panel> {
        self.lesson
            .steps
            .get(self.step)
            .map(|step| {
                step.highlight
                    .iter()
                    .map(|look| match look {
                        Look::Controls => Panel::Controls,
                        Look::Campbell => Panel::Campbell,
                        Look::ModeShape => Panel::ModeShape,
                        Look::Response => Panel::Response,
                        Look::Trends => Panel::Lower,
                    })
                    .collect()
            })
            .unwrap_or_default()
    }
}

/// A frame around each panel the step points at, drawn over the panels (their rectangles from
/// this frame's layout), recorded as `highlight.<panel>`.
pub fn highlight_ui(ui: &Ui, panels: &[Panel]) {
    let rects = layout::rects(ui.ctx());
    let stroke = egui::Stroke::new(4.0, ui.visuals().selection.bg_fill);
    for panel in panels {
        if let Some(rect) = rects.get(panel.layout_name()) {
            let rect = rect.shrink(2.0);
            ui.painter()
                .rect_stroke(rect, 6.0, stroke, egui::StrokeKind::Inside);
            layout::record(
                ui.ctx(),
                &format!("highlight.{}", panel.layout_name()),
                rect,
            );
        }
    }
}

/// The window, and what its buttons ask for.
pub fn lesson_window(ctx: &egui::Context, lesson: &LessonState) -> Vec<Action> {
    let mut actions = Vec::new();
    let mut open = true;
    let count = lesson.lesson.steps.len();
    let Some(step) = lesson.lesson.steps.get(lesson.step).cloned() else {
        return vec![Action::CloseLesson];
    };
    egui::Window::new(format!("{TITLE}: {}", lesson.lesson.title))
        .id(egui::Id::unique("lesson"))
        .open(&mut open)
        .default_width(420.0)
        .default_pos([320.0, 420.0])
        .show(ctx, |ui: &mut Ui| {
            ui.label(
                RichText::new(format!(
                    "Step {} of {count}: {}",
                    lesson.step + 1,
                    step.title
                ))
                .strong(),
            );
            ui.label(&step.text);
            ui.label(RichText::new(format!("Look at: {}", step.look)).italics());
            ui.separator();
            ui.label(RichText::new(&step.question).strong());
            match &lesson.answer {
                None => {
                    if ui.button("Show the answer").clicked() {
                        actions.push(Action::ShowAnswer);
                    }
                }
                Some(checks) => {
                    ui.label(&step.answer);
                    let holding = checks.iter().filter(|c| c.holds).count();
                    let details: Vec<&str> = checks.iter().map(|c| c.detail.as_str()).collect();
                    ui.label(
                        RichText::new(format!(
                            "Checked against the model now: {holding} of {} claims hold.",
                            checks.len()
                        ))
                        .weak(),
                    )
                    .on_hover_text(details.join("\n"));
                }
            }
            ui.separator();
            ui.horizontal(|ui| {
                if ui
                    .add_enabled(lesson.step > 0, egui::Button::new("Back (B)"))
                    .clicked()
                {
                    actions.push(Action::LessonStep(lesson.step - 1));
                }
                if ui
                    .add_enabled(lesson.step + 1 < count, egui::Button::new("Next (N)"))
                    .clicked()
                {
                    actions.push(Action::LessonStep(lesson.step + 1));
                }
            });
        });
    if !open {
        actions.push(Action::CloseLesson);
    }
    actions
}

/// The claims of the current step, checked on `helicopter`.
pub fn check_step(lesson: &LessonState, helicopter: &Helicopter) -> Vec<Checked> {
    let Some(step) = lesson.lesson.steps.get(lesson.step) else {
        return Vec::new();
    };
    step.claims
        .iter()
        .map(|claim| {
            lessons::check(helicopter, &step.set, claim).unwrap_or_else(|message| Checked {
                holds: false,
                detail: message,
            })
        })
        .collect()
}
