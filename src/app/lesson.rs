//! The lesson's band, docked beside the panels: a shipped lesson's steps one at a time. Entering a step sets its sliders,
//! load case and mode; the answer is revealed on demand with the model's check of the step's
//! claims.

use egui::{RichText, Ui};

use super::layout;
use super::state::Panel;
use super::view::{Action, Motion};
use crate::lessons::{self, Checked, Lesson, Look};
use crate::model::ModelFile;
use crate::solver::{Helicopter, Parameters};


/// A lesson being followed.
#[derive(Debug, Clone)]
pub struct LessonState {
    pub lesson: Lesson,
    /// Index of the current step.
    pub step: usize,
    /// The answer of the current step is shown, with the claims' checks.
    pub answer: Option<Vec<Checked>>,
    /// The band shows its title line alone.
    pub collapsed: bool,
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
            collapsed: false,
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

/// The lesson's band, docked under the panels (beside the controls on a wide screen, above
/// the sliders in the projector view): the panels shrink, none is covered. Its title line with
/// Back, Next, Hide and Close; unless hidden, the step's text and what to look at beside (or,
/// on a narrow band, above) the question and its answer; in the projector view the step's
/// brief, then the answer in its place. Recorded as `lesson`.
pub fn lesson_panel_ui(ui: &mut Ui, lesson: &LessonState, projector: bool) -> Vec<Action> {
    let mut actions = Vec::new();
    let Some(step) = lesson.lesson.steps.get(lesson.step) else {
        return vec![Action::CloseLesson];
    };
    let panel = egui::Panel::bottom("lesson")
        .resizable(false)
        .show(ui, |ui| {
            title_line_ui(ui, lesson, &step.title, &mut actions);
            if lesson.collapsed {
                return;
            }
            if projector {
                // The brief and the question; once asked for, the answer in their place.
                if lesson.answer.is_none() {
                    ui.label(step.brief.as_deref().unwrap_or(&step.text));
                }
                question_ui(ui, lesson, step, &mut actions);
            } else if ui.available_width() >= TWO_COLUMNS {
                ui.columns(2, |columns| {
                    text_ui(&mut columns[0], step);
                    question_ui(&mut columns[1], lesson, step, &mut actions);
                });
            } else {
                text_ui(ui, step);
                question_ui(ui, lesson, step, &mut actions);
            }
        });
    layout::record(ui.ctx(), "lesson", panel.response.rect);
    actions
}

/// The band is split in two columns from this width (points).
const TWO_COLUMNS: f32 = 520.0;

/// "Step 3 of 9: title" (the lesson's title on hover), then Back, Next, Hide (or Show) and Close at the right.
fn title_line_ui(ui: &mut Ui, lesson: &LessonState, title: &str, actions: &mut Vec<Action>) {
    let count = lesson.lesson.steps.len();
    egui::containers::Sides::new().shrink_left().wrap().show(
        ui,
        |ui| {
            let title = format!("Step {} of {count}: {title}", lesson.step + 1);
            ui.label(RichText::new(title).strong())
                .on_hover_text(&lesson.lesson.title);
        },
        |ui| {
            if ui.small_button("Close").clicked() {
                actions.push(Action::CloseLesson);
            }
            let (label, hover) = if lesson.collapsed {
                (SHOW, "Show the step's text and question")
            } else {
                (
                    HIDE,
                    "The lesson's title line alone: the plots take the space",
                )
            };
            if ui.small_button(label).on_hover_text(hover).clicked() {
                actions.push(Action::CollapseLesson(!lesson.collapsed));
            }
            let next = egui::Button::new("Next (N)").small();
            if ui.add_enabled(lesson.step + 1 < count, next).clicked() {
                actions.push(Action::LessonStep(lesson.step + 1));
            }
            let back = egui::Button::new("Back (B)").small();
            if ui.add_enabled(lesson.step > 0, back).clicked() {
                actions.push(Action::LessonStep(lesson.step - 1));
            }
        },
    );
}

/// The labels of the band's Hide and Show buttons.
pub const HIDE: &str = "Hide";
pub const SHOW: &str = "Show";

/// What is happening, and what to look at.
fn text_ui(ui: &mut Ui, step: &lessons::Step) {
    ui.label(&step.text);
    ui.label(RichText::new(format!("Look at: {}", step.look)).italics());
}

/// The question; the answer on demand, with the model's check of the step's claims.
fn question_ui(ui: &mut Ui, lesson: &LessonState, step: &lessons::Step, actions: &mut Vec<Action>) {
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
