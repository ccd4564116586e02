//! The screen's arrangement: on a wide screen the controls at the left and the four panels in
//! a grid; on a narrow one (under [`NARROW_WIDTH`]) tabs and one panel at a time; in the
//! projector view a bar, two large plots and the sliders along the bottom. Each part is drawn
//! from what it is given and returns the actions its widgets ask for.

use egui::Ui;

use crate::analysis::Analysis;
use crate::app::controls::{self, Status, keys};
use crate::app::flow::actions::{Action, StateAction};
use crate::app::flow::state::{AppState, Panel, Theme};
use crate::app::panels::campbell::CampbellView;
use crate::app::panels::{Inputs, View};
use crate::app::shell::{Shell, layout, style};
use crate::app::teaching::lesson::{self, LessonState};
use crate::app::views::{Views, ZOOM_RANGE};

/// Below this width (points) the panels are shown one at a time: a phone, a tablet upright.
pub const NARROW_WIDTH: f32 = 900.0;
/// Width of the controls at the left of a wide screen, points.
pub const CONTROLS_WIDTH: f32 = 300.0;

/// How the screen is arranged this frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arrangement {
    /// The controls at the left, the four panels in a grid.
    Wide,
    /// Tabs, one panel at a time (a phone, a tablet upright).
    Narrow,
    /// The projector view: a bar, two large plots, the sliders along the bottom.
    Projector,
}

impl Arrangement {
    pub fn of(ctx: &egui::Context, views: &Views) -> Self {
        if views.presentation {
            Self::Projector
        } else if ctx.content_rect().width() < NARROW_WIDTH {
            Self::Narrow
        } else {
            Self::Wide
        }
    }

    /// The plots it shows (none: the narrow screen's controls tab, or its writer).
    pub fn shown(self, views: &Views) -> Vec<Panel> {
        match self {
            Self::Wide => Panel::ALL[1..].to_vec(),
            Self::Narrow if views.narrow == Panel::Controls || views.writer_open => Vec::new(),
            Self::Narrow => vec![views.narrow],
            Self::Projector => {
                let [first, second] = views.presented;
                if first == second {
                    vec![first]
                } else {
                    vec![first, second]
                }
            }
        }
    }
}

/// The theme, and the zoom: the user's (kept when they zoom with Ctrl + / −), times the
/// projector view's.
pub fn apply_look(ctx: &egui::Context, views: &mut Views, shell: &mut Shell) {
    let theme = match views.theme {
        Theme::Light => egui::Theme::Light,
        Theme::Dark => egui::Theme::Dark,
    };
    if ctx.theme() != theme {
        ctx.set_theme(theme);
    }
    let factor = if views.presentation {
        style::presentation_zoom(ctx)
    } else {
        style::screen_zoom(ctx)
    };
    // Lines thicker again than the zoom makes them: read from the back of a hall.
    style::set_line_thickness(ctx, if views.presentation { 1.5 } else { 1.0 });
    match shell.applied_zoom {
        // The user zoomed since: that is their zoom now.
        Some(applied) if ctx.zoom_factor() != applied => {
            let (low, high) = ZOOM_RANGE;
            views.zoom = (ctx.zoom_factor() / factor).clamp(low, high);
            shell.applied_zoom = Some(ctx.zoom_factor());
        }
        Some(applied) if applied == views.zoom * factor => {}
        _ => {
            let zoom = views.zoom * factor;
            ctx.set_zoom_factor(zoom);
            shell.applied_zoom = Some(zoom);
        }
    }
}

/// The narrow screen's tabs, one per panel.
pub fn tabs_ui(ui: &mut Ui, narrow: &mut Panel) {
    let tabs = egui::Panel::top("tabs").show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            for panel in Panel::ALL {
                ui.selectable_value(narrow, panel, panel.title());
            }
        });
    });
    layout::record(ui.ctx(), "tabs", tabs.response.rect);
}

/// The controls, scrolling; on a narrow screen the sliders take the width, for a thumb.
pub fn controls_panel_ui(ui: &mut Ui, state: &AppState, status: &Status<'_>) -> Vec<Action> {
    layout::record(ui.ctx(), "controls", ui.max_rect());
    egui::ScrollArea::vertical()
        .show(ui, |ui| controls::controls_ui(ui, state, status))
        .inner
}

/// The projector view's chrome: a bar to choose the two plots (or leave) and the sliders
/// along the bottom; the plots are drawn between them.
pub fn presentation_chrome_ui(
    ui: &mut Ui,
    presented: &mut [Panel; 2],
    state: &AppState,
    analysis: Option<&Analysis>,
) -> Vec<Action> {
    let ctx = ui.ctx().clone();
    let mut actions = Vec::new();
    let bar = egui::Panel::top("presentation_bar").show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.strong("Tandem");
            for (label, chosen) in ["first plot", "second plot"]
                .into_iter()
                .zip(presented.iter_mut())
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
                actions.push(StateAction::TogglePresentation.into());
            }
        });
    });
    layout::record(&ctx, "tabs", bar.response.rect);
    let bottom = egui::Panel::bottom("presentation_sliders")
        .show(ui, |ui| controls::compact_sliders_ui(ui, state, analysis));
    layout::record(&ctx, "controls", bottom.response.rect);
    actions.extend(bottom.inner);
    actions
}

/// The keys pressed, the list of keys and the lesson's band (docked under the space the
/// panels share).
pub fn keys_and_lesson_ui(
    ui: &mut Ui,
    analysis: Option<&Analysis>,
    state: &AppState,
    views: &Views,
    keys_open: &mut bool,
    lesson: Option<&mut LessonState>,
) -> Vec<Action> {
    let ctx = ui.ctx().clone();
    let steps = lesson.as_ref().map(|l| (l.step, l.lesson.steps.len()));
    let mut actions = keys::key_actions(&ctx, analysis, state.selected_mode, steps);
    keys::keys_window(&ctx, keys_open);
    if let Some(lesson) = lesson {
        let attempt = views
            .lessons
            .get(&lesson.lesson.name)
            .and_then(|steps| steps.get(&lesson.step));
        actions.extend(lesson::lesson_panel_ui(
            ui,
            lesson,
            attempt,
            views.presentation,
        ));
    }
    actions
}

/// The panels `shown` in a grid of cells: four in 2×2 (Campbell and mode shape above,
/// response and the lower tabs below), two side by side (stacked on an upright screen),
/// one filling the space.
pub fn panels_ui(
    ui: &mut Ui,
    shown: &[Panel],
    inputs: Inputs<'_>,
    views: &mut Views,
    campbell: &mut CampbellView,
) -> Vec<Action> {
    let area = ui.available_rect_before_wrap();
    let (columns, rows) = match shown.len() {
        4 => (2, 2),
        2 => two_panels(area, layout::min_panel(ui.ctx())),
        _ => (1, 1),
    };
    let cells = layout::grid(area, columns, rows, layout::GAP);
    let mut actions = Vec::new();
    for (cell, panel) in cells.into_iter().zip(shown) {
        let view: &mut dyn View = match panel {
            Panel::Campbell => campbell,
            Panel::ModeShape => &mut views.mode_shape,
            Panel::Response => &mut views.response,
            Panel::Lower => &mut views.lower,
            Panel::Controls => continue,
        };
        let name = panel.layout_name();
        actions.extend(layout::panel(ui, cell, name, |ui| view.ui(ui, inputs)));
    }
    actions
}

/// Two panels in `area`: side by side on a wide area, stacked on a tall one, whichever gives
/// each at least `least` (the other way if only it does); the first alone if neither does.
fn two_panels(area: egui::Rect, least: egui::Vec2) -> (usize, usize) {
    let fits = |(columns, rows): (usize, usize)| {
        layout::grid(area, columns, rows, layout::GAP)
            .first()
            .is_some_and(|cell| cell.width() >= least.x && cell.height() >= least.y)
    };
    let (beside, stacked) = ((2, 1), (1, 2));
    let (first, second) = if area.width() >= area.height() {
        (beside, stacked)
    } else {
        (stacked, beside)
    };
    [first, second]
        .into_iter()
        .find(|&way| fits(way))
        .unwrap_or((1, 1))
}
