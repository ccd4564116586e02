//! Teaching: following a lesson — its link, a lesson file, entering a step (its preset, its
//! settings, the panels it points at brought into view), answering, the answer — as a
//! [`Classroom`] that returns the state actions a step sets; the lesson's band ([`lesson`])
//! and the writer ([`writer`]).

pub mod lesson;
pub mod writer;

use crate::app::flow::actions::{LessonAction, StateAction};
use crate::app::flow::state::{AppState, Panel};
use crate::app::panels::lower::{LowerTab, LowerView};
use crate::app::panels::trends::Trend;
use crate::app::shell::notices::Notices;
use crate::presets;
use crate::solver::Helicopter;

use self::lesson::{LessonState, Progress};

/// What following a lesson reads and changes: the lesson, the answers given, the panels it
/// brings into view; the state and model it starts from.
pub struct Classroom<'a> {
    pub lesson: &'a mut Option<LessonState>,
    pub progress: &'a mut Progress,
    pub lower: &'a mut LowerView,
    /// The narrow screen's panel.
    pub narrow: &'a mut Panel,
    /// The projector view's two plots.
    pub presented: &'a mut [Panel; 2],
    pub state: &'a AppState,
    /// The model solved.
    pub helicopter: &'a Helicopter,
    pub notices: &'a mut Notices,
}

impl Classroom<'_> {
    /// Carries out `action`; returns what the step entered sets.
    pub fn apply(&mut self, action: LessonAction) -> Vec<StateAction> {
        match action {
            LessonAction::OpenLesson(name) => match LessonState::open(name, 1) {
                Ok(lesson) => return self.enter(lesson),
                Err(message) => self.notices.push(message),
            },
            LessonAction::LessonStep(step) => return self.go_to_step(step),
            LessonAction::ShowAnswer => self.show_answer(),
            LessonAction::CloseLesson => *self.lesson = None,
            LessonAction::AnswerLesson(answer) => self.answer(&answer),
            LessonAction::PreviewLesson(text) => return self.preview(&text),
            LessonAction::RestartLesson => {
                if let Some(lesson) = self.lesson.as_ref() {
                    self.progress.remove(&lesson.lesson.name);
                }
                return self.go_to_step(0);
            }
            LessonAction::CollapseLesson(collapsed) => {
                if let Some(lesson) = self.lesson.as_mut() {
                    lesson.collapsed = collapsed;
                }
            }
        }
        Vec::new()
    }

    /// Opens a lesson's link: `lesson=NAME&step=N` (a shipped lesson) or
    /// `lesson-file=DATA&step=N` (a lesson's own file, compressed); N from 1, the first step
    /// without it.
    pub fn open_link(&mut self, fragment: &str) -> Vec<StateAction> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct LessonLink {
            lesson: Option<String>,
            #[serde(rename = "lesson-file")]
            file: Option<String>,
            step: Option<usize>,
        }
        let max = crate::app::io::codec::MAX_FRAGMENT_LEN;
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
                    (Some(name), None) => LessonState::open(&name, step),
                    (None, Some(file)) => {
                        let bytes =
                            crate::app::io::codec::unpack(&file, crate::lessons::MAX_LESSON_BYTES)
                                .map_err(|e| format!("lesson-file: {e}"))?;
                        let text = String::from_utf8(bytes)
                            .map_err(|_| "lesson-file: not UTF-8 text".to_owned())?;
                        LessonState::from_file(&text, step)
                    }
                    _ => Err("one of lesson and lesson-file".to_owned()),
                }
            });
        match opened {
            Ok(lesson) => self.open_checked(lesson),
            Err(message) => {
                self.notices
                    .push(format!("The lesson link was not used ({message})."));
                Vec::new()
            }
        }
    }

    /// Opens a lesson file dropped on the page (or picked).
    pub fn import(&mut self, name: &str, text: &str) -> Vec<StateAction> {
        match LessonState::from_file(text, 1) {
            Ok(lesson) => self.open_checked(lesson),
            Err(message) => {
                self.notices.push(format!(
                    "The lesson {} was not used: {message}",
                    crate::lessons::quote(name)
                ));
                Vec::new()
            }
        }
    }

    /// Opens the writer's draft (its TOML) as a dropped file, its earlier answers forgotten,
    /// so its author sees what a student will.
    fn preview(&mut self, text: &str) -> Vec<StateAction> {
        match LessonState::from_file(text, 1) {
            Ok(lesson) => {
                self.progress.remove(&lesson.lesson.name);
                self.open_checked(lesson)
            }
            Err(message) => {
                self.notices
                    .push(format!("The lesson was not previewed: {message}"));
                Vec::new()
            }
        }
    }

    /// Enters `lesson` after checking every step against its preset: what the model does not
    /// bear out is said (an imported lesson is never silently accepted).
    fn open_checked(&mut self, lesson: LessonState) -> Vec<StateAction> {
        let title = crate::lessons::quote(&lesson.lesson.title);
        // A lesson whose model does not load is not said to hold: its preset's error is said.
        let problems = match lesson_helicopter(&lesson) {
            Ok(h) => crate::lessons::problems(&lesson.lesson, &h, 3),
            Err(e) => vec![e.to_string()],
        };
        if lesson.source.is_some() || !problems.is_empty() {
            self.notices.push(if problems.is_empty() {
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
        self.enter(lesson)
    }

    /// Follows `lesson` from its current step: its preset's model (when another is shown),
    /// then the step's settings; the step rendered on the preset (its own absorber, if any,
    /// comes from its settings) with the verdict on an answer given before.
    fn enter(&mut self, mut lesson: LessonState) -> Vec<StateAction> {
        // A preset that does not load was said when the lesson opened (`open_checked`).
        let preset = lesson_helicopter(&lesson).ok();
        let attempt = self
            .progress
            .get(&lesson.lesson.name)
            .and_then(|steps| steps.get(&lesson.step));
        lesson.render(preset.as_ref().unwrap_or(self.helicopter), attempt);
        let switch = presets::ALL
            .iter()
            .position(|p| p.name == lesson.lesson.preset)
            .filter(|_| {
                self.state.preset != lesson.lesson.preset
                    || self.state.model != self.helicopter.model
            });
        let mut actions = Vec::new();
        // The step's settings are on the model it is shown on.
        let base = match (switch, &preset) {
            (Some(index), Some(preset)) => {
                actions.push(StateAction::SelectPreset(index));
                preset
            }
            _ => self.helicopter,
        };
        actions.extend(lesson.enter(base, preset.as_ref()));
        self.show_panels(&lesson.highlighted());
        if lesson.highlighted().contains(&Panel::Lower) {
            self.lower.tab = LowerTab::Trends;
            let step = lesson.lesson.steps.get(lesson.step);
            if let Some(trend) =
                step.and_then(|s| trend_named(&s.look).or_else(|| trend_named(&s.text)))
            {
                self.lower.trend = trend;
            }
        }
        *self.lesson = Some(lesson);
        actions
    }

    /// To the lesson's step `step` (clamped to its last), the answer hidden.
    fn go_to_step(&mut self, step: usize) -> Vec<StateAction> {
        let Some(mut lesson) = self.lesson.take() else {
            return Vec::new();
        };
        lesson.step = step.min(lesson.lesson.steps.len().saturating_sub(1));
        lesson.answer = None;
        self.enter(lesson)
    }

    /// Judges the student's answer, keeps it in the lesson's progress, shows the verdict.
    fn answer(&mut self, answer: &crate::lessons::Answer) {
        let Some(lesson) = self.lesson.as_mut() else {
            return;
        };
        let Some(verdict) = lesson.judge(answer) else {
            return;
        };
        let attempt = lesson.attempt(answer, &verdict);
        self.progress
            .entry(lesson.lesson.name.clone())
            .or_default()
            .insert(lesson.step, attempt);
        lesson.verdict = Some(verdict);
    }

    /// Reveals the step's answer with the model's check of its claims (on the lesson's
    /// preset), once the question is answered.
    fn show_answer(&mut self) {
        if let Some(lesson) = self.lesson.as_mut()
            && lesson.may_show_answer()
        {
            let preset = lesson_helicopter(lesson).ok();
            let helicopter = preset.as_ref().unwrap_or(self.helicopter);
            lesson.answer = Some(lesson::check_step(lesson, helicopter));
        }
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
        *self.narrow = first;
        let second = plots.get(1).copied().unwrap_or_else(|| {
            let [a, b] = *self.presented;
            if a == first { b } else { a }
        });
        *self.presented = [first, second];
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
