//! Laying panels out by constraints: the screen is cut into cells, each panel draws inside its
//! own cell (clipped to it), and a panel's plot takes what its header leaves — measured, never
//! guessed. The rectangles of the panels and of a few named widgets are recorded each frame;
//! the page publishes them (`#layout`) so that the browser test finds widgets by name, and the
//! kittest tests point at them.

use std::collections::BTreeMap;

use egui::{Id, Rect, Ui, UiBuilder, Vec2};

/// Space between cells, points.
pub const GAP: f32 = 8.0;

/// `rect` cut into `columns` × `rows` equal cells with `gap` between them, row by row.
pub fn grid(rect: Rect, columns: usize, rows: usize, gap: f32) -> Vec<Rect> {
    let (columns, rows) = (columns.max(1), rows.max(1));
    let cell = Vec2::new(
        ((rect.width() - gap * (columns - 1) as f32) / columns as f32).max(0.0),
        ((rect.height() - gap * (rows - 1) as f32) / rows as f32).max(0.0),
    );
    (0..rows)
        .flat_map(|row| {
            (0..columns).map(move |column| {
                let min = rect.min
                    + Vec2::new(column as f32 * (cell.x + gap), row as f32 * (cell.y + gap));
                Rect::from_min_size(min, cell)
            })
        })
        .collect()
}

/// Draws `add` in a child of `ui` confined to `rect`: it may not paint outside it, and what it
/// lays out starts at the cell's top left. `name` records the cell's rectangle.
pub fn cell<R>(ui: &mut Ui, rect: Rect, name: &str, add: impl FnOnce(&mut Ui) -> R) -> R {
    record(ui.ctx(), name, rect);
    confined(ui, rect, rect, name, add)
}

/// Room kept inside a panel's cell, points: clear of the frame a lesson's step draws around
/// the panels it points at (its stroke covers 2–6 pt from the edge).
const PANEL_INSET: f32 = 6.0;

/// A panel's cell: as [`cell`], its content [`PANEL_INSET`] inside it.
pub fn panel<R>(ui: &mut Ui, rect: Rect, name: &str, add: impl FnOnce(&mut Ui) -> R) -> R {
    record(ui.ctx(), name, rect);
    confined(ui, rect.shrink(PANEL_INSET), rect, name, add)
}

/// `add` laid out in `rect` from its top left, painting only in `clip`.
fn confined<R>(
    ui: &mut Ui,
    rect: Rect,
    clip: Rect,
    name: &str,
    add: impl FnOnce(&mut Ui) -> R,
) -> R {
    let inner = ui.scope_builder(
        UiBuilder::new()
            .max_rect(rect)
            .id_salt(name)
            .layout(egui::Layout::top_down(egui::Align::Min)),
        |ui| {
            ui.set_clip_rect(clip.intersect(ui.clip_rect()));
            add(ui)
        },
    );
    inner.inner
}

/// The rectangles recorded this frame, by name.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Rects(pub BTreeMap<String, Rect>);

fn key() -> Id {
    Id::unique("tandem.layout")
}

/// Forgets the last frame's rectangles; call at the start of a frame.
pub fn begin(ctx: &egui::Context) {
    ctx.data_mut(|d| d.insert_temp(key(), Rects::default()));
}

/// Records the rectangle of the widget or panel `name`.
pub fn record(ctx: &egui::Context, name: &str, rect: Rect) {
    ctx.data_mut(|d| {
        d.get_temp_mut_or_default::<Rects>(key())
            .0
            .insert(name.to_owned(), rect);
    });
}

/// Records a point (an empty rectangle at `x`, `y`), e.g. where a plot puts a value.
pub fn record_point(ctx: &egui::Context, name: &str, x: f32, y: f32) {
    record(
        ctx,
        name,
        Rect::from_min_size(egui::pos2(x, y), egui::Vec2::ZERO),
    );
}

/// The rectangles recorded so far this frame.
pub fn rects(ctx: &egui::Context) -> Rects {
    ctx.data(|d| d.get_temp::<Rects>(key()).unwrap_or_default())
}

impl Rects {
    /// The rectangle of `name`.
    pub fn get(&self, name: &str) -> Option<Rect> {
        self.0.get(name).copied()
    }

    /// As JSON for the page: `{"name": [left, top, width, height], …}` in CSS pixels (points
    /// times `zoom`, the page's pixels per point divided by the device's).
    pub fn to_json(&self, zoom: f32) -> String {
        // Written by hand: the names are the app's own identifiers (nothing to escape), and the
        // web bundle carries no JSON writer for it.
        let number = |x: f32| {
            let x = (x * zoom * 10.0).round() / 10.0;
            if x.is_finite() {
                x.to_string()
            } else {
                "null".to_owned()
            }
        };
        let entries: Vec<String> = self
            .0
            .iter()
            .map(|(name, r)| {
                format!(
                    "{name:?}:[{},{},{},{}]",
                    number(r.min.x),
                    number(r.min.y),
                    number(r.width()),
                    number(r.height())
                )
            })
            .collect();
        format!("{{{}}}", entries.join(","))
    }
}

/// What `add` drew and the screen region it took (a plot with its axes, for a PNG).
pub fn region<R>(ui: &mut Ui, add: impl FnOnce(&mut Ui) -> R) -> (R, Rect) {
    let scope = ui.scope(add);
    (scope.inner, scope.response.rect)
}

/// The smallest plot a panel leaves: its frame inside the axes, CSS px (width, height).
pub const MIN_PLOT_PX: Vec2 = Vec2::new(200.0, 120.0);

/// What a panel needs beyond its plot's frame, points: the axes' labels and the compact chrome
/// (a title line and a line of key), as measured at egui's 13-point type.
const AROUND_PLOT: Vec2 = Vec2::new(40.0, 75.0);

/// The smallest panel, points, whose plot can be [`MIN_PLOT_PX`] with its axes and compact
/// chrome: a screen that cannot give two panels this much shows one.
pub fn min_panel(ctx: &egui::Context) -> Vec2 {
    MIN_PLOT_PX / ctx.zoom_factor() + AROUND_PLOT
}

/// How a panel draws its chrome — title, buttons, key — this frame. In full: every button
/// beside the title and the whole key, wrapped over as many lines as they need. Compact: the
/// title on one line with the buttons folded into a menu at its right, and one line of key.
/// Compact in the projector view (read from the back of a hall, the plot is what counts), and
/// wherever the full chrome, as measured when last drawn at this width, would leave the plot
/// less than [`MIN_PLOT_PX`].
#[derive(Debug, Clone, Copy)]
pub struct Chrome {
    id: Id,
    compact: bool,
    /// The panel's room under its chrome's top, when the chrome began.
    room: Rect,
    /// Plots stacked in the full layout (a grid of two rows shares the height).
    rows: f32,
}

/// A panel's full chrome as last measured: at this width it took `overhead` of the height (all
/// but what its plots' frames got), and a plot's frame was `frame_width` wide.
#[derive(Debug, Clone, Copy)]
struct Measured {
    width: f32,
    overhead: f32,
    frame_width: f32,
}

impl Chrome {
    /// The chrome of the panel `name` about to be drawn in `ui`, with `rows` plots stacked
    /// under it in the full layout.
    pub fn of(ui: &Ui, name: &str, projector: bool, rows: usize) -> Self {
        let id = Id::unique(("tandem.chrome", name));
        let room = ui.available_rect_before_wrap();
        let rows = rows.max(1) as f32;
        let least = MIN_PLOT_PX / ui.ctx().zoom_factor();
        let measured: Option<Measured> = ui.data(|d| d.get_temp(id));
        let cramped = measured.is_some_and(|m| {
            (m.width - room.width()).abs() < 0.5
                && (m.frame_width < least.x || (room.height() - m.overhead) / rows < least.y)
        });
        Self {
            id,
            compact: projector || cramped,
            room,
            rows,
        }
    }

    /// Whether the chrome is compact this frame.
    pub fn compact(self) -> bool {
        self.compact
    }

    /// After the plot: `frame`, its frame inside the axes (a grid's smallest). A full chrome is
    /// measured; if it left the plot too small the frame is laid out again, compact.
    pub fn measured(self, ui: &Ui, frame: Rect) {
        if self.compact {
            return;
        }
        let measured = Measured {
            width: self.room.width(),
            overhead: self.room.height() - self.rows * frame.height(),
            frame_width: frame.width(),
        };
        ui.data_mut(|d| d.insert_temp(self.id, measured));
        let least = MIN_PLOT_PX / ui.ctx().zoom_factor();
        if frame.width() < least.x || frame.height() < least.y {
            let ctx = ui.ctx();
            ctx.request_discard("a panel's full chrome left its plot too short");
            if !ctx.will_discard() {
                // Past egui's passes this frame: the next one is compact.
                ctx.request_repaint();
            }
        }
    }

    /// The title line. In full: `title` with `buttons` after it, wrapped (a button may end the
    /// row for the next ones). Compact: `title` on one line (cut, whole on hover) and `buttons`
    /// in the menu "…" at the right, recorded as `{panel}.menu`; their result is the default
    /// while the menu is closed.
    pub fn title_ui<R: Default>(
        self,
        ui: &mut Ui,
        heading: (&str, &str, Option<&str>),
        buttons: impl FnOnce(&mut Ui) -> R,
    ) -> R {
        // One body for every panel (the web bundle's size): the buttons behind a `dyn`.
        let mut buttons = Some(buttons);
        let mut chosen = R::default();
        self.title_row(ui, heading, &mut |ui| {
            if let Some(buttons) = buttons.take() {
                chosen = buttons(ui);
            }
        });
        chosen
    }

    fn title_row(
        self,
        ui: &mut Ui,
        (panel, title, hover): (&str, &str, Option<&str>),
        buttons: &mut dyn FnMut(&mut Ui),
    ) {
        let label = |ui: &mut Ui, label: egui::Label| {
            let shown = ui.add(label);
            if let Some(hover) = hover {
                shown.on_hover_text(hover);
            }
        };
        if !self.compact {
            ui.horizontal_wrapped(|ui| {
                label(ui, egui::Label::new(title));
                buttons(ui);
            });
            return;
        }
        egui::containers::Sides::new()
            .shrink_left()
            .truncate()
            .show(
                ui,
                |ui| label(ui, egui::Label::new(title).truncate()),
                |ui| {
                    let config = egui::containers::menu::MenuConfig::new()
                        .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside);
                    let (button, _) = egui::containers::menu::MenuButton::new("…")
                        .config(config)
                        .ui(ui, buttons);
                    let button = button.on_hover_text("This plot's buttons and settings");
                    record(ui.ctx(), &format!("{panel}.menu"), button.rect);
                },
            );
    }

    /// Lines of text about the plot (`add`'s labels): wrapped in full, each on one line (cut,
    /// whole on hover) compact.
    pub fn notes_ui<R>(self, ui: &mut Ui, add: impl FnOnce(&mut Ui) -> R) -> R {
        ui.scope(|ui| {
            if self.compact {
                ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Truncate);
            }
            add(ui)
        })
        .inner
    }
}
