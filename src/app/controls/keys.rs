//! The keyboard (named in words: the typeface has no arrow glyphs): Ω fine and coarse, the selected
//! mode, play/pause, full screen and the list of keys. Keys act only while no widget has keyboard
//! focus (a number field being typed into keeps its arrows and digits).

use egui::{Key, Ui};

use crate::analysis::Analysis;
use crate::app::flow::actions::{Action, LessonAction, PlatformAction, StateAction};
use crate::ranges;

/// Steps of Ω, rad/s: ← / → and PgDn / PgUp.
pub const FINE_STEP: f64 = 0.1;
pub const COARSE_STEP: f64 = 1.0;

/// The keys and what they do, as the list shows them.
pub const KEYS: [(&str, &str); 11] = [
    ("Left / Right arrow", "rotor speed Ω down / up by 0.1 rad/s"),
    ("Page Down / Page Up", "rotor speed Ω down / up by 1 rad/s"),
    ("Up / Down arrow", "the previous / next mode"),
    ("1 … 6", "mode 1 … 6"),
    ("Space", "play or pause the mode shape"),
    ("F", "full screen"),
    (
        "P",
        "the projector view: large type, two plots, sliders below",
    ),
    ("L", "the lesson of the paper's findings"),
    ("N / B", "a lesson's next / previous step"),
    ("A", "a lesson step's answer"),
    ("?", "this list of keys"),
];

/// Title of the list of keys (the tests find it by it).
pub const KEYS_TITLE: &str = "Keys";

/// What this frame's key presses ask for. `lesson`: the current step's index and the number
/// of steps of a lesson being followed.
pub fn key_actions(
    ctx: &egui::Context,
    analysis: Option<&Analysis>,
    selected: usize,
    lesson: Option<(usize, usize)>,
) -> Vec<Action> {
    if ctx.memory(egui::Memory::focused).is_some() || ctx.egui_wants_keyboard_input() {
        return Vec::new();
    }
    let mut actions = Vec::new();
    let pressed = |key: Key| ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, key));
    if let Some(analysis) = analysis {
        actions.extend(rotor_speed_and_mode_keys(&pressed, analysis, selected));
    }
    if pressed(Key::Space) {
        actions.push(Action::State(StateAction::TogglePlay));
    }
    if pressed(Key::F) {
        actions.push(Action::Platform(PlatformAction::ToggleFullscreen));
    }
    if pressed(Key::P) {
        actions.push(Action::State(StateAction::TogglePresentation));
    }
    if lesson.is_none() && pressed(Key::L) {
        actions.push(Action::Lesson(LessonAction::OpenLesson(
            crate::lessons::NAMES[0],
        )));
    }
    if let Some((step, count)) = lesson {
        if pressed(Key::N) && step + 1 < count {
            actions.push(Action::Lesson(LessonAction::LessonStep(step + 1)));
        }
        if pressed(Key::B) && step > 0 {
            actions.push(Action::Lesson(LessonAction::LessonStep(step - 1)));
        }
        if pressed(Key::A) {
            actions.push(Action::Lesson(LessonAction::ShowAnswer));
        }
    }
    let question = ctx.input_mut(|i| {
        i.consume_key(egui::Modifiers::NONE, Key::Questionmark)
            || i.consume_key(egui::Modifiers::SHIFT, Key::Questionmark)
            || i.consume_key(egui::Modifiers::SHIFT, Key::Slash)
    });
    if question {
        actions.push(Action::State(StateAction::ToggleKeys));
    }
    actions
}

/// The list of keys, in a window while `open`.
pub fn keys_window(ctx: &egui::Context, open: &mut bool) {
    egui::Window::new(KEYS_TITLE)
        .open(open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui: &mut Ui| {
            egui::Grid::new("keys").striped(true).show(ui, |ui| {
                for (key, what) in KEYS {
                    ui.strong(key);
                    ui.label(what);
                    ui.end_row();
                }
            });
            ui.label("Keys act when no field is being typed into (press Esc or click elsewhere).");
        });
}

/// The arrows and Page Up/Down move Ω; Up/Down and 1–6 choose the mode.
fn rotor_speed_and_mode_keys(
    pressed: &impl Fn(Key) -> bool,
    analysis: &Analysis,
    selected: usize,
) -> Vec<Action> {
    let mut actions = Vec::new();
    let omega = analysis.parameters.rotor_speed;
    let (low, high) = ranges::ROTOR_SPEED;
    for (key, step) in [
        (Key::ArrowLeft, -FINE_STEP),
        (Key::ArrowRight, FINE_STEP),
        (Key::PageDown, -COARSE_STEP),
        (Key::PageUp, COARSE_STEP),
    ] {
        if pressed(key) {
            // Rounded to the step, so that repeated presses land on round values.
            let speed = ((omega + step) / FINE_STEP).round() * FINE_STEP;
            actions.push(Action::State(StateAction::SetRotorSpeed(
                speed.clamp(low, high),
            )));
        }
    }
    let modes = &analysis.modes.elastic;
    if pressed(Key::ArrowUp) && selected > 0 {
        actions.push(Action::State(StateAction::SelectMode(selected - 1)));
    }
    if pressed(Key::ArrowDown) && selected + 1 < modes.len() {
        actions.push(Action::State(StateAction::SelectMode(selected + 1)));
    }
    let digits = [
        Key::Num1,
        Key::Num2,
        Key::Num3,
        Key::Num4,
        Key::Num5,
        Key::Num6,
    ];
    for (number, key) in (1..).zip(digits) {
        if pressed(key)
            && let Some(index) = modes.iter().position(|m| m.number == number)
        {
            actions.push(Action::State(StateAction::SelectMode(index)));
        }
    }
    actions
}
