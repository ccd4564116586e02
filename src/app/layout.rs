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
    let inner = ui.scope_builder(
        UiBuilder::new()
            .max_rect(rect)
            .id_salt(name)
            .layout(egui::Layout::top_down(egui::Align::Min)),
        |ui| {
            ui.set_clip_rect(rect.intersect(ui.clip_rect()));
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
