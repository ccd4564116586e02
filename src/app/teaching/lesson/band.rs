//! The lesson's band, docked under the panels (beside the controls on a wide screen, above the
//! sliders in the projector view, under the tab's panel on a phone): the panels shrink, none
//! is covered. Its title line with Back, Next, the lesson menu (Restart, Share, Save), Hide and
//! Close; unless hidden, the
//! step's text and what to look at beside (or, on a narrow band, above) the question, the
//! student's answer and its verdict, then the worked answer; in the projector view the step's
//! brief, then the answer in its place. Recorded as `lesson`, its title as `lesson.step<N>` (N
//! from 1) and its Hide (or Show) button as `lesson.hide` (`lesson.show`).

use egui::{RichText, Ui};

use super::{Attempt, LessonState};
use crate::app::flow::actions::{Action, Export, LessonAction, PlatformAction};
use crate::app::shell::layout;
use crate::lessons::{Answer, Expected, Rendered};

/// The labels of the band's Hide and Show buttons, its answer field and its Check button.
pub const HIDE: &str = "Hide";
pub const SHOW: &str = "Show";
pub const YOUR_ANSWER: &str = "your answer";
pub const CHECK: &str = "Check";
/// The lesson menu's button (Restart, Share, Save).
pub const MORE: &str = "Lesson…";

/// The band is split in two columns from this width (points).
const TWO_COLUMNS: f32 = 520.0;
/// On a band narrower than this (points: a phone) the step's title gets a row of its own; the
/// buttons beside it would leave it a word a line.
const TITLE_ROW: f32 = 420.0;

/// The band, and what its buttons ask for. `attempt`: the current step's kept answer.
pub fn lesson_panel_ui(
    ui: &mut Ui,
    lesson: &mut LessonState,
    attempt: Option<&Attempt>,
    projector: bool,
) -> Vec<Action> {
    let mut actions = Vec::new();
    let panel = egui::Panel::bottom("lesson")
        .resizable(false)
        .show(ui, |ui| {
            title_line_ui(ui, lesson, attempt, &mut actions);
            if lesson.collapsed {
                return;
            }
            let shown = match &lesson.shown {
                Ok(shown) => shown.clone(),
                Err(message) => {
                    let said = format!("This step's numbers could not be evaluated: {message}");
                    ui.label(RichText::new(said).color(ui.visuals().error_fg_color));
                    return;
                }
            };
            if projector {
                // The brief and the question; once asked for, the answer in their place.
                if lesson.answer.is_none() {
                    ui.label(shown.brief.as_deref().unwrap_or(&shown.text));
                }
                question_ui(ui, lesson, &shown, &mut actions);
            } else if ui.available_width() >= TWO_COLUMNS {
                ui.columns(2, |columns| {
                    text_ui(&mut columns[0], &shown);
                    question_ui(&mut columns[1], lesson, &shown, &mut actions);
                });
            } else {
                text_ui(ui, &shown);
                question_ui(ui, lesson, &shown, &mut actions);
            }
        });
    layout::record(ui.ctx(), "lesson", panel.response.rect);
    actions
}

/// "Step 3 of 9: title" (the lesson's title on hover, and whether the step was answered
/// right), then Back, Next, the lesson menu, Hide (or Show) and Close: at the right of the
/// title, or on a band narrower than [`TITLE_ROW`] (a phone) in a row under it, the title
/// taking the band's width.
fn title_line_ui(
    ui: &mut Ui,
    lesson: &LessonState,
    attempt: Option<&Attempt>,
    actions: &mut Vec<Action>,
) {
    let count = lesson.lesson.steps.len();
    let title = lesson
        .lesson
        .steps
        .get(lesson.step)
        .map_or("", |s| s.title.as_str());
    let mut line = format!("Step {} of {count}: {title}", lesson.step + 1);
    match attempt {
        Some(Attempt { right: true, .. }) => line.push_str(" (answered right)"),
        Some(_) => line.push_str(" (not yet right)"),
        None => {}
    }
    let title_ui = |ui: &mut Ui| {
        let title = ui
            .label(RichText::new(line).strong())
            .on_hover_text(&lesson.lesson.title);
        layout::record(
            ui.ctx(),
            &format!("lesson.step{}", lesson.step + 1),
            title.rect,
        );
    };
    if ui.available_width() < TITLE_ROW {
        title_ui(ui);
        ui.horizontal_wrapped(|ui| {
            for button in Button::IN_ORDER {
                button_ui(ui, button, lesson, actions);
            }
        });
        return;
    }
    egui::containers::Sides::new()
        .shrink_left()
        .wrap()
        .show(ui, title_ui, |ui| {
            // Laid out from the right.
            for button in Button::IN_ORDER.into_iter().rev() {
                button_ui(ui, button, lesson, actions);
            }
        });
}

/// The buttons of the band's title line.
#[derive(Debug, Clone, Copy)]
enum Button {
    Back,
    Next,
    More,
    Hide,
    Close,
}

impl Button {
    /// From left to right.
    const IN_ORDER: [Self; 5] = [Self::Back, Self::Next, Self::More, Self::Hide, Self::Close];
}

fn button_ui(ui: &mut Ui, button: Button, lesson: &LessonState, actions: &mut Vec<Action>) {
    let count = lesson.lesson.steps.len();
    match button {
        Button::Back => {
            let back = egui::Button::new("Back (B)").small();
            if ui.add_enabled(lesson.step > 0, back).clicked() {
                actions.push(Action::Lesson(LessonAction::LessonStep(lesson.step - 1)));
            }
        }
        Button::Next => {
            let next = egui::Button::new("Next (N)").small();
            if ui.add_enabled(lesson.step + 1 < count, next).clicked() {
                actions.push(Action::Lesson(LessonAction::LessonStep(lesson.step + 1)));
            }
        }
        Button::More => {
            egui::containers::menu::MenuButton::new(MORE).ui(ui, |ui| {
                more_ui(ui, lesson, actions);
            });
        }
        Button::Hide => {
            let (label, hover) = if lesson.collapsed {
                (SHOW, "Show the step's text and question")
            } else {
                (
                    HIDE,
                    "The lesson's title line alone: the plots take the space",
                )
            };
            let shown = ui.small_button(label).on_hover_text(hover);
            let name = if lesson.collapsed { "show" } else { "hide" };
            layout::record(ui.ctx(), &format!("lesson.{name}"), shown.rect);
            if shown.clicked() {
                actions.push(Action::Lesson(LessonAction::CollapseLesson(
                    !lesson.collapsed,
                )));
            }
        }
        Button::Close => {
            if ui.small_button("Close").clicked() {
                actions.push(Action::Lesson(LessonAction::CloseLesson));
            }
        }
    }
}

/// The lesson menu: restart, share, save.
fn more_ui(ui: &mut Ui, lesson: &LessonState, actions: &mut Vec<Action>) {
    let restart = ui
        .button("Restart")
        .on_hover_text("Forget this lesson's answers and go back to its first step");
    if restart.clicked() {
        actions.push(Action::Lesson(LessonAction::RestartLesson));
    }
    let share = ui.button("Share").on_hover_text(
        "Copy a link that opens this lesson at this step (an imported lesson's link carries \
         the lesson itself)",
    );
    if share.clicked() {
        actions.push(Action::Platform(PlatformAction::ShareLesson));
    }
    if let Some(text) = lesson.toml()
        && ui
            .button("Save")
            .on_hover_text("Save the lesson as a TOML file (docs/LESSONS.md)")
            .clicked()
    {
        actions.push(Action::Platform(PlatformAction::Export(Export::Text {
            name: format!("{}.lesson.toml", lesson.lesson.name),
            mime: "application/toml",
            text: text.to_owned(),
        })));
    }
}

/// What is happening, and what to look at.
fn text_ui(ui: &mut Ui, shown: &Rendered) {
    ui.label(&shown.text);
    // A lesson written in the app may leave it out.
    if !shown.look.trim().is_empty() {
        ui.label(RichText::new(format!("Look at: {}", shown.look)).italics());
    }
}

/// The question and the student's answer: a number typed and checked, or an option clicked;
/// the verdict; then the worked answer on demand, with the model's check of the claims.
fn question_ui(ui: &mut Ui, lesson: &mut LessonState, shown: &Rendered, actions: &mut Vec<Action>) {
    ui.label(RichText::new(&shown.question).strong());
    match &shown.expected {
        Some(Expected::Number { unit, .. }) => {
            ui.horizontal_wrapped(|ui| {
                let typed = &mut lesson.typed;
                let field = ui.add(
                    egui::TextEdit::singleline(typed)
                        .hint_text(format!("a number, {unit}"))
                        .desired_width(110.0),
                );
                let text = typed.clone();
                field.widget_info(|| egui::WidgetInfo {
                    label: Some(YOUR_ANSWER.to_owned()),
                    ..egui::WidgetInfo::text_edit(true, &text, &text, "")
                });
                ui.label(unit);
                let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                if ui.button(CHECK).clicked() || entered {
                    actions.push(Action::Lesson(LessonAction::AnswerLesson(Answer::Number(
                        text,
                    ))));
                }
            });
        }
        Some(Expected::Choice { options, .. }) => {
            ui.horizontal_wrapped(|ui| {
                for (k, option) in options.iter().enumerate() {
                    if ui.button(option).clicked() {
                        actions.push(Action::Lesson(LessonAction::AnswerLesson(Answer::Choice(
                            k,
                        ))));
                    }
                }
            });
        }
        None => {}
    }
    if let Some(verdict) = &lesson.verdict {
        let text = RichText::new(&verdict.says);
        ui.label(if verdict.right {
            text.strong()
        } else {
            text.color(ui.visuals().warn_fg_color)
        });
    }
    match &lesson.answer {
        None if lesson.may_show_answer() => {
            if ui.button("Show the answer (A)").clicked() {
                actions.push(Action::Lesson(LessonAction::ShowAnswer));
            }
        }
        None => {
            ui.label(RichText::new("Answer first: then the worked answer.").weak());
        }
        Some(checks) => {
            ui.label(&shown.answer);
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
