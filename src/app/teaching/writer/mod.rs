//! Writing a lesson in the app: a lecturer records a step from the current state (its sliders,
//! load case, method, selected mode, forcing frequency, absorber and blades), picks the panels
//! it points at by clicking them, types its title, text, question and worked answer, chooses
//! the rule the students' answers are judged by, reorders and deletes steps, then previews the
//! lesson (opened like a dropped file: every claim and answer checked by the solver first),
//! saves its TOML (docs/LESSONS.md) or copies a link that carries it. The draft is kept in the
//! saved state. Its TOML is built here ([`Draft::to_toml`]) and read back by the lessons' own
//! reader, so a draft is refused exactly as a file would be.

mod claims;
mod rule;
mod toml_out;

pub use self::claims::{DraftClaim, DraftQuantity};
pub use self::rule::{DraftOption, Rule};
use crate::app::flow::reading::Reading;

use egui::{RichText, Ui};
use serde::{Deserialize, Serialize};

use crate::analysis::Analysis;
use crate::app::flow::actions::{Action, Export, LessonAction, PlatformAction, StateAction};
use crate::app::flow::state::{AppState, Panel};
use crate::app::shell::layout;
use crate::model::Absorber;
use crate::solver::response::{HubForces, LoadCase, Method};

/// The labels the tests find.
pub const RECORD: &str = "Record a step from the current state";
pub const PICK: &str = "Pick the panels by clicking them";
pub const PREVIEW: &str = "Preview";

/// A lesson being written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Draft {
    /// As in a link, e.g. `my-lesson`.
    pub name: String,
    pub title: String,
    /// The preset it is about (the one shown when its first step was recorded).
    pub preset: String,
    pub steps: Vec<DraftStep>,
    /// The step being edited.
    pub selected: usize,
    /// Clicking a panel points the selected step at it (or no longer).
    #[serde(skip)]
    pub picking: bool,
}

impl Default for Draft {
    fn default() -> Self {
        Self {
            name: "my-lesson".into(),
            title: "My lesson".into(),
            preset: "tn3849".into(),
            steps: Vec::new(),
            selected: 0,
            picking: false,
        }
    }
}

/// One step being written.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DraftStep {
    pub title: String,
    pub text: String,
    pub brief: String,
    pub look: String,
    pub question: String,
    pub answer: String,
    pub highlight: Vec<Panel>,
    pub recorded: Recorded,
    pub rule: Rule,
    /// What must hold in the model for the words to be true.
    pub claims: Vec<DraftClaim>,
}

/// What entering the step sets, as recorded from the app.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Recorded {
    pub omega: f64,
    pub fuselage_frequency: f64,
    pub southwell: f64,
    pub case: LoadCase,
    /// Case V's forces.
    pub hub_forces: Option<HubForces>,
    /// The mode shown, by number.
    pub mode: Option<usize>,
    pub forcing_frequency: Option<f64>,
    pub method: Method,
    pub absorber: Option<Absorber>,
    /// Blades on each rotor, if not the preset's.
    pub blades: Option<u32>,
}

impl Default for Recorded {
    fn default() -> Self {
        Self {
            omega: 30.0,
            fuselage_frequency: 89.2,
            southwell: 6.2,
            case: LoadCase::I,
            hub_forces: None,
            mode: None,
            forcing_frequency: None,
            method: Method::Paper,
            absorber: None,
            blades: None,
        }
    }
}

impl Recorded {
    /// The app's state now (its blades recorded only where they are not the preset's).
    pub fn of(state: &AppState, analysis: &Analysis) -> Self {
        let p = &state.parameters;
        let rotor = &state.model.rotor;
        // Only to tell the preset's blades from the user's: a preset that does not read has none.
        let preset_blades = crate::presets::named(&state.preset)
            .and_then(|preset| preset.model())
            .ok()
            .map(|model| model.rotor.front.blades);
        let blades = (rotor.front.blades == rotor.rear.blades
            && Some(rotor.front.blades) != preset_blades)
            .then_some(rotor.front.blades);
        Self {
            omega: p.rotor_speed,
            fuselage_frequency: p.fuselage_bending_frequency,
            southwell: p.southwell_front,
            case: state.case,
            hub_forces: (state.case == LoadCase::V).then_some(state.hub_forces),
            mode: analysis
                .shown_modes()
                .get(state.selected_mode)
                .map(|m| m.number),
            forcing_frequency: state.forcing_frequency,
            method: state.method,
            absorber: state.model.absorbers.first().copied(),
            blades,
        }
    }

    /// "Ω 30, ω_f1 89.2, K 6.2, case III, mode 5".
    fn summary(&self) -> String {
        let mut parts = vec![
            format!("Ω {:.1}", self.omega),
            format!("ω_f1 {:.1}", self.fuselage_frequency),
            format!("K {:.2}", self.southwell),
            format!("case {}", self.case.name()),
        ];
        parts.extend(self.mode.map(|m| format!("mode {m}")));
        parts.extend(self.forcing_frequency.map(|w| format!("forced at {w:.1}")));
        if self.method == Method::Full {
            parts.push("full method".into());
        }
        parts.extend(self.absorber.map(|_| "an absorber".to_owned()));
        parts.extend(self.blades.map(|b| format!("{b} blades")));
        parts.join(", ")
    }
}

/// At most this many characters in a draft's text field (a lesson's longest, its text's).
const MOST_CHARS: usize = 1500;

impl DraftStep {
    fn texts(&self) -> impl Iterator<Item = &String> {
        let options = match &self.rule {
            Rule::Choice { what, options } => std::iter::once(what)
                .chain(options.iter().map(|o| &o.label))
                .collect(),
            _ => Vec::new(),
        };
        [
            &self.title,
            &self.text,
            &self.brief,
            &self.look,
            &self.question,
            &self.answer,
        ]
        .into_iter()
        .chain(options)
    }
}

impl Draft {
    /// `Err` naming what a saved draft holds beyond the lessons' limits.
    pub fn validate(&self) -> Result<(), String> {
        if self.steps.len() > crate::lessons::MAX_STEPS {
            return Err(format!(
                "writer.steps: at most {}, got {}",
                crate::lessons::MAX_STEPS,
                self.steps.len()
            ));
        }
        let long = |s: &String| s.chars().count() > MOST_CHARS;
        let mut texts = self.steps.iter().flat_map(DraftStep::texts);
        if long(&self.name) || long(&self.title) || texts.any(long) {
            return Err(format!("writer: a text over {MOST_CHARS} characters"));
        }
        Ok(())
    }

    fn step_mut(&mut self) -> Option<&mut DraftStep> {
        self.steps.get_mut(self.selected)
    }
}

/// The writer's panel: docked at the right (the plots shrink, none is covered), or the whole
/// of a narrow screen.
pub fn writer_panel_ui(
    ui: &mut Ui,
    draft: &mut Draft,
    (state, analysis, reading): (&AppState, Option<&Analysis>, Option<&Reading>),
    narrow: bool,
) -> Vec<Action> {
    let mut actions = Vec::new();
    let contents = |ui: &mut Ui| {
        egui::ScrollArea::vertical().show(ui, |ui| {
            header_ui(ui, draft, &mut actions);
            let room = draft.steps.len() < crate::lessons::MAX_STEPS;
            let record = ui.add_enabled(room, egui::Button::new(RECORD));
            layout::record(ui.ctx(), "writer.record", record.rect);
            if let Some(analysis) = analysis
                && record.clicked()
            {
                if draft.steps.is_empty() {
                    draft.preset.clone_from(&state.preset);
                }
                let step = DraftStep {
                    recorded: Recorded::of(state, analysis),
                    ..DraftStep::default()
                };
                draft.steps.push(step);
                draft.selected = draft.steps.len() - 1;
            }
            steps_ui(ui, draft);
            ui.separator();
            // The compute layer's reading of this very draft; while it is read (the next
            // frame) the last one's verdicts stay and nothing is offered.
            let text = draft.to_toml();
            let current = reading.filter(|r| r.text == text);
            if current.is_none() {
                ui.ctx().request_repaint();
            }
            if let (Some(analysis), Some(shown)) = (analysis, current.or(reading)) {
                step_ui(ui, draft, (state, analysis), narrow, shown);
            }
            ui.separator();
            let toml =
                current.map_or_else(|| Err("checking the draft…".to_owned()), |r| r.toml.clone());
            finish_ui(ui, draft, toml, &mut actions);
        });
    };
    let rect = if narrow {
        egui::CentralPanel::default()
            .show(ui, contents)
            .response
            .rect
    } else {
        // About a quarter of the screen: at 1024 × 768 the plots keep two columns.
        let width = (ui.ctx().content_rect().width() * 0.26).clamp(260.0, 380.0);
        egui::Panel::right("writer")
            .default_size(width)
            .size_range(240.0..=2.0 * width)
            .resizable(true)
            .show(ui, contents)
            .response
            .rect
    };
    layout::record(ui.ctx(), "writer", rect);
    actions
}

/// The lesson's name and title, and Close.
fn header_ui(ui: &mut Ui, draft: &mut Draft, actions: &mut Vec<Action>) {
    ui.horizontal(|ui| {
        ui.strong("Write a lesson");
        if ui.small_button("Close").clicked() {
            draft.picking = false;
            actions.push(Action::State(StateAction::ToggleWriter));
        }
    });
    field(ui, "name", &mut draft.name, false);
    field(ui, "lesson title", &mut draft.title, false);
    ui.label(RichText::new(format!("about the preset {}", draft.preset)).weak());
}

/// A labelled text field (the tests find it by `label`).
fn field(ui: &mut Ui, label: &str, text: &mut String, multiline: bool) {
    ui.label(label);
    let edit = if multiline {
        egui::TextEdit::multiline(text).desired_rows(3)
    } else {
        egui::TextEdit::singleline(text)
    };
    let response = ui.add(edit.desired_width(f32::INFINITY).char_limit(MOST_CHARS));
    let value = text.clone();
    response.widget_info(|| egui::WidgetInfo {
        label: Some(label.to_owned()),
        ..egui::WidgetInfo::text_edit(true, &value, &value, "")
    });
}

/// The steps, one a row: select, Up, Down, Delete.
fn steps_ui(ui: &mut Ui, draft: &mut Draft) {
    let mut moved = None;
    for k in 0..draft.steps.len() {
        ui.horizontal_wrapped(|ui| {
            let title = draft.steps.get(k).map_or("", |s| s.title.as_str());
            let label = format!("step {}: {title}", k + 1);
            if ui.selectable_label(draft.selected == k, label).clicked() {
                draft.selected = k;
            }
            if ui
                .add_enabled(k > 0, egui::Button::new("Up").small())
                .clicked()
            {
                moved = Some((k, k - 1));
            }
            let last = k + 1 == draft.steps.len();
            if ui
                .add_enabled(!last, egui::Button::new("Down").small())
                .clicked()
            {
                moved = Some((k, k + 1));
            }
            if ui.small_button(format!("Delete step {}", k + 1)).clicked() {
                moved = Some((k, usize::MAX));
            }
        });
    }
    match moved {
        Some((k, usize::MAX)) => {
            draft.steps.remove(k);
            draft.selected = draft.selected.min(draft.steps.len().saturating_sub(1));
        }
        Some((a, b)) => {
            draft.steps.swap(a, b);
            draft.selected = b;
        }
        None => {}
    }
}

/// The selected step: its words, the panels it points at, what it sets, its answer rule.
/// On a narrow screen the writer hides the panels: they are ticked, not clicked.
fn step_ui(
    ui: &mut Ui,
    draft: &mut Draft,
    (state, analysis): (&AppState, &Analysis),
    narrow: bool,
    reading: &Reading,
) {
    let picking = &mut draft.picking;
    let at = |verdicts: &[Vec<Option<String>>]| {
        verdicts.get(draft.selected).cloned().unwrap_or_default()
    };
    let (claims, options) = (at(&reading.claims), at(&reading.options));
    let Some(step) = draft.steps.get_mut(draft.selected) else {
        ui.label(
            RichText::new("Set the sliders, the load case and the mode, then record a step.")
                .weak(),
        );
        return;
    };
    for (label, text, multiline) in [
        ("step title", &mut step.title, false),
        ("text", &mut step.text, true),
        (
            "brief (the projector view's two lines)",
            &mut step.brief,
            false,
        ),
        ("look at", &mut step.look, false),
        ("question", &mut step.question, false),
        (
            "worked answer ({expected} prints the answer's value)",
            &mut step.answer,
            true,
        ),
    ] {
        field(ui, label, text, multiline);
    }
    ui.horizontal_wrapped(|ui| {
        ui.label("points at:");
        for panel in Panel::ALL {
            let mut on = step.highlight.contains(&panel);
            if ui.checkbox(&mut on, highlight_name(panel)).changed() {
                toggle(&mut step.highlight, panel);
            }
        }
        if !narrow {
            let pick = ui.toggle_value(picking, PICK);
            layout::record(ui.ctx(), "writer.pick", pick.rect);
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(format!("sets: {}", step.recorded.summary())).small());
        if ui.small_button("Record the current state again").clicked() {
            step.recorded = Recorded::of(state, analysis);
        }
    });
    rule::rule_ui(ui, &mut step.rule, &options);
    claims::claims_ui(ui, &mut step.claims, &claims);
}

/// Preview, Save and Share, offered only once the draft reads as a lesson and the model bears
/// out every claim and answer; else why not.
fn finish_ui(ui: &mut Ui, draft: &Draft, toml: Result<String, String>, actions: &mut Vec<Action>) {
    match toml {
        Ok(text) => {
            ui.horizontal_wrapped(|ui| {
                if ui
                    .button(PREVIEW)
                    .on_hover_text("Open the lesson, every step checked against the model")
                    .clicked()
                {
                    actions.push(Action::Lesson(LessonAction::PreviewLesson(text.clone())));
                }
                if ui.button("Save TOML").clicked() {
                    actions.push(Action::Platform(PlatformAction::Export(Export::Text {
                        name: format!("{}.lesson.toml", draft.name),
                        mime: "application/toml",
                        text: text.clone(),
                    })));
                }
                if ui.button("Share link").clicked() {
                    actions.push(Action::Platform(PlatformAction::ShareLessonFile(text)));
                }
            });
        }
        Err(message) => {
            ui.label(
                RichText::new(format!("Not yet a lesson: {message}"))
                    .color(ui.visuals().warn_fg_color),
            );
        }
    }
}

fn toggle(panels: &mut Vec<Panel>, panel: Panel) {
    if let Some(k) = panels.iter().position(|p| *p == panel) {
        panels.remove(k);
    } else {
        panels.push(panel);
    }
}

/// A panel's name in a lesson's `highlight`.
pub fn highlight_name(panel: Panel) -> &'static str {
    match panel {
        Panel::Lower => "trends",
        other => other.layout_name(),
    }
}

/// While picking: over each panel shown, a button that points the selected step at it (or no
/// longer), those it points at filled deeper. Drawn above the panels, after them.
pub fn picking_ui(ctx: &egui::Context, draft: &mut Draft) {
    let rects = layout::rects(ctx);
    let Some(step) = draft.step_mut() else {
        return;
    };
    for panel in Panel::ALL {
        let Some(rect) = rects.get(panel.layout_name()) else {
            continue;
        };
        let on = step.highlight.contains(&panel);
        let label = if on {
            format!("{}: pointed at (click: no longer)", panel.title())
        } else {
            format!("{}: click to point here", panel.title())
        };
        egui::Area::new(egui::Id::unique(("writer.pick", panel.layout_name())))
            .order(egui::Order::Foreground)
            .fixed_pos(rect.min)
            .show(ctx, |ui| {
                let (rect, response) = ui.allocate_exact_size(rect.size(), egui::Sense::click());
                let visuals = ui.visuals();
                let fill = visuals
                    .selection
                    .bg_fill
                    .gamma_multiply(if on { 0.45 } else { 0.15 });
                let painter = ui.painter();
                painter.rect_filled(rect.shrink(2.0), 6.0, fill);
                // On a card of its own: legible over the curves.
                let galley = painter.layout(
                    label.clone(),
                    egui::FontId::proportional(16.0),
                    visuals.strong_text_color(),
                    (rect.width() - 24.0).max(40.0),
                );
                let card = egui::Rect::from_center_size(rect.center(), galley.size()).expand(6.0);
                painter.rect_filled(card, 4.0, visuals.window_fill);
                painter.galley(
                    card.min + egui::vec2(6.0, 6.0),
                    galley,
                    egui::Color32::PLACEHOLDER,
                );
                response
                    .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Button, true, &label));
                if response.clicked() {
                    toggle(&mut step.highlight, panel);
                }
            });
    }
}
