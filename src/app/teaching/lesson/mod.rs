//! Following a lesson: a shipped lesson's steps one at a time, in a band docked under the
//! panels ([`band`]). Entering a step sets its sliders, load case and mode and renders its
//! numbers from the solver; the student answers, the solver's value judges, and only then is
//! the worked answer offered, with the model's check of the step's claims. The answers are
//! kept ([`Progress`], in the saved state).

mod band;

use std::collections::BTreeMap;

use egui::Ui;
use serde::{Deserialize, Serialize};

pub use self::band::{CHECK, HIDE, MORE, SHOW, YOUR_ANSWER, lesson_panel_ui};
use crate::app::flow::actions::{Motion, StateAction};
use crate::app::flow::state::Panel;
use crate::app::shell::layout;
use crate::lessons::{self, Answer, Checked, Expected, Lesson, Look, Rendered, Verdict};
use crate::model::ModelFile;
use crate::solver::{Helicopter, Parameters};

/// A student's answer to a step (as typed, or the option's label) and whether it was right.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Attempt {
    pub answer: String,
    pub right: bool,
}

/// Each lesson's answers, by its name and the step's index (from 0).
pub type Progress = BTreeMap<String, BTreeMap<usize, Attempt>>;

/// `Err` naming what a saved state's progress holds beyond its limits.
pub fn validate_progress(progress: &Progress) -> Result<(), String> {
    if progress.len() > 32 {
        return Err(format!(
            "lessons: at most 32 lessons, got {}",
            progress.len()
        ));
    }
    for (name, steps) in progress {
        let name = lessons::quote(name);
        if let Some(step) = steps.keys().find(|k| **k >= lessons::MAX_STEPS) {
            return Err(format!("lessons.{name}: no step {step}"));
        }
        if steps
            .values()
            .any(|a| a.answer.chars().count() > lessons::QUOTED_CHARS)
        {
            return Err(format!(
                "lessons.{name}: an answer over {} characters",
                lessons::QUOTED_CHARS
            ));
        }
    }
    Ok(())
}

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
    /// The current step as shown: its numbers from the solver and its question's expectation,
    /// or why they could not be evaluated.
    pub shown: Result<Rendered, String>,
    /// The number typed as the answer.
    pub typed: String,
    /// The verdict on the step's answer.
    pub verdict: Option<Verdict>,
    /// An imported lesson's own file (a shipped one is found by its name).
    pub source: Option<String>,
}

impl LessonState {
    /// The shipped lesson `name` at step `step` (1-based, clamped to the lesson's steps).
    pub fn open(name: &str, step: usize) -> Result<Self, String> {
        Ok(Self::at(lessons::find(name)?, step, None))
    }

    /// A lesson file (dropped on the page, or carried by a link) at step `step`: read, checked
    /// against the limits, its preset known.
    pub fn from_file(text: &str, step: usize) -> Result<Self, String> {
        let lesson = Lesson::from_toml(text)?;
        if crate::presets::find(&lesson.preset).is_none() {
            return Err(format!(
                "preset: no preset named {}",
                lessons::quote(&lesson.preset)
            ));
        }
        Ok(Self::at(lesson, step, Some(text.to_owned())))
    }

    fn at(lesson: Lesson, step: usize, source: Option<String>) -> Self {
        let step = step.clamp(1, lesson.steps.len().max(1)) - 1;
        Self {
            lesson,
            step,
            answer: None,
            collapsed: false,
            shown: Err("not yet evaluated".into()),
            typed: String::new(),
            verdict: None,
            source,
        }
    }

    /// The lesson's TOML: its own file, or the shipped text.
    pub fn toml(&self) -> Option<&str> {
        self.source.as_deref().or_else(|| {
            lessons::NAMES
                .iter()
                .zip(lessons::SHIPPED)
                .find_map(|(n, text)| (*n == self.lesson.name).then_some(text))
        })
    }

    /// The link's fragment that opens the lesson at its current step: a shipped lesson by its
    /// name, an imported one carrying its file (compressed).
    pub fn fragment(&self) -> String {
        let step = self.step + 1;
        match &self.source {
            None => serde_urlencoded::to_string([("lesson", self.lesson.name.as_str())])
                .map_or_else(|_| format!("step={step}"), |l| format!("{l}&step={step}")),
            Some(text) => format!(
                "lesson-file={}&step={step}",
                crate::app::io::codec::pack(text.as_bytes())
            ),
        }
    }

    /// What entering the current step sets: the sliders (the others at the preset's values at
    /// Ω = 30), the load case and the mode.
    pub fn enter(&self, helicopter: &Helicopter, preset: Option<&Helicopter>) -> Vec<StateAction> {
        let Some(step) = self.lesson.steps.get(self.step) else {
            return Vec::new();
        };
        let mut actions = vec![StateAction::SetParameters(
            step.set.parameters(Parameters::of(helicopter)),
        )];
        if let Some(case) = step.set.case {
            actions.push(StateAction::SetCase(case));
        }
        if let Some(forces) = step.set.hub_forces {
            actions.push(StateAction::SetHubForces(forces));
        }
        if let Some(number) = step.set.mode {
            actions.push(StateAction::SelectModeNumber(number));
        }
        // A step without a forcing frequency shows the mode, not a motion left from another.
        actions.push(StateAction::SetForcingFrequency(step.set.forcing_frequency));
        if step.set.forcing_frequency.is_none() {
            actions.push(StateAction::ShowMotion(Motion::Mode));
        }
        if let Some(method) = step.set.method {
            actions.push(StateAction::SetMethod(method));
        }
        // The step's absorber (or none) and blades (or the preset's).
        let mut model = ModelFile {
            absorbers: step.set.absorber.into_iter().collect(),
            ..helicopter.model.clone()
        };
        let preset_blades = preset.map(|p| (p.model.rotor.front.blades, p.model.rotor.rear.blades));
        if let Some((front, rear)) = step.set.blades.map(|b| (b, b)).or(preset_blades) {
            model.rotor.front.blades = front;
            model.rotor.rear.blades = rear;
        }
        if model != helicopter.model {
            actions.push(StateAction::EditModel(Box::new(model)));
        }
        actions
    }

    /// Renders the current step on `helicopter` (its preset's model), the answer hidden; a
    /// step answered before (`attempt`) gets its verdict again, judged anew.
    pub fn render(&mut self, helicopter: &Helicopter, attempt: Option<&Attempt>) {
        self.shown = self
            .lesson
            .steps
            .get(self.step)
            .ok_or_else(|| "no such step".to_owned())
            .and_then(|step| lessons::render_step(helicopter, step));
        self.answer = None;
        self.verdict = None;
        self.typed.clear();
        if let Some(attempt) = attempt {
            let answer = match self.expected() {
                Some(Expected::Choice { options, .. }) => options
                    .iter()
                    .position(|o| *o == attempt.answer)
                    .map(Answer::Choice),
                Some(Expected::Number { .. }) => {
                    self.typed.clone_from(&attempt.answer);
                    Some(Answer::Number(attempt.answer.clone()))
                }
                None => None,
            };
            self.verdict = answer.and_then(|a| self.judge(&a));
        }
    }

    /// The current step's expectation, if it has one that evaluated.
    pub fn expected(&self) -> Option<&Expected> {
        self.shown.as_ref().ok()?.expected.as_ref()
    }

    /// The verdict on `answer`, and what to keep of it.
    pub fn judge(&self, answer: &Answer) -> Option<Verdict> {
        self.expected().map(|e| lessons::judge(e, answer))
    }

    /// The answer as it is kept: the number as typed (cut to 60 characters) or the option.
    pub fn attempt(&self, answer: &Answer, verdict: &Verdict) -> Attempt {
        let said = match (answer, self.expected()) {
            (Answer::Number(typed), _) => {
                typed.trim().chars().take(lessons::QUOTED_CHARS).collect()
            }
            (Answer::Choice(k), Some(Expected::Choice { options, .. })) => {
                options.get(*k).cloned().unwrap_or_default()
            }
            (Answer::Choice(k), _) => k.to_string(),
        };
        Attempt {
            answer: said,
            right: verdict.right,
        }
    }

    /// Whether the worked answer may be shown: once answered (or with no question to judge).
    pub fn may_show_answer(&self) -> bool {
        self.verdict.is_some() || self.expected().is_none()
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

/// Whether a dropped text is a lesson (it has steps) rather than a model.
pub fn is_lesson(text: &str) -> bool {
    text.lines().any(|l| l.trim() == "[[step]]")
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
