//! Files the panels ask for: the "CSV" and "PNG" buttons, and carrying the requests out once
//! the frame is drawn. A PNG is a region of the next frame's screenshot, asked for with egui's
//! `ViewportCommand::Screenshot`; the request's own data (the file name and region) travels with
//! the callback and comes back through a channel.

use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};

use egui::{ColorImage, Rect, Ui};

use crate::app::flow::actions::{Action, Export, PlatformAction};
use crate::app::{io::platform, shell::layout};

/// The "CSV" and "PNG" buttons of a panel, and what was clicked.
#[derive(Debug, Default, Clone, Copy)]
#[must_use]
pub struct ExportButtons {
    csv: bool,
    png: bool,
}

impl ExportButtons {
    /// The buttons for `what` (a CSV button only if `with_csv`), recorded in the layout as
    /// `{panel}.csv` and `{panel}.png`.
    pub fn ui(ui: &mut Ui, panel: &str, what: &str, with_csv: bool) -> Self {
        let mut clicked = Self::default();
        if with_csv {
            let csv = ui
                .small_button("CSV")
                .on_hover_text(format!("Save {what} as CSV (rad/s, full precision)"));
            layout::record(ui.ctx(), &format!("{panel}.csv"), csv.rect);
            clicked.csv = csv.clicked();
        }
        let png = ui
            .small_button("PNG")
            .on_hover_text(format!("Save a picture of {what}"));
        layout::record(ui.ctx(), &format!("{panel}.png"), png.rect);
        clicked.png = png.clicked();
        clicked
    }

    /// The files asked for: `name`.csv from `csv`, `name`.png of the screen's `rect`.
    pub fn actions(self, name: &str, rect: Rect, csv: Option<&dyn Fn() -> String>) -> Vec<Action> {
        let mut actions = Vec::new();
        if let Some(csv) = csv.filter(|_| self.csv) {
            actions.push(Action::Platform(PlatformAction::Export(Export::Text {
                name: format!("{name}.csv"),
                mime: "text/csv",
                text: csv(),
            })));
        }
        if self.png {
            actions.push(Action::Platform(PlatformAction::Export(Export::Png {
                name: format!("{name}.png"),
                rect,
            })));
        }
        actions
    }
}

/// A screenshot asked for, with what to cut from it.
struct Shot {
    name: String,
    rect: Rect,
    pixels_per_point: f32,
    image: Arc<ColorImage>,
}

/// Carries out exports: text files at once, PNGs when their screenshot arrives.
pub struct Exporter {
    sender: Sender<Shot>,
    receiver: Receiver<Shot>,
}

impl Default for Exporter {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self { sender, receiver }
    }
}

impl Exporter {
    /// Writes a text file, or asks for the screenshot a PNG is cut from. Returns a message
    /// for the user, if any.
    pub fn export(&self, export: Export, ctx: &egui::Context) -> Option<String> {
        match export {
            Export::Text { name, mime, text } => save(&name, mime, text.as_bytes()),
            Export::Png { name, rect } => {
                let sender = self.sender.clone();
                let repaint = ctx.clone();
                let pixels_per_point = ctx.pixels_per_point();
                ctx.request_screenshot(move |image| {
                    // The app is gone if the channel is closed: nothing left to save to.
                    let _ = sender.send(Shot {
                        name,
                        rect,
                        pixels_per_point,
                        image,
                    });
                    repaint.request_repaint();
                });
                None
            }
        }
    }

    /// Saves the PNGs whose screenshots have arrived; messages for the user.
    pub fn receive(&self) -> Vec<String> {
        self.receiver
            .try_iter()
            .filter_map(|shot| {
                let region = shot.image.region(&shot.rect, Some(shot.pixels_per_point));
                match platform::encode_png(&region) {
                    Ok(bytes) => save(&shot.name, "image/png", &bytes),
                    Err(message) => Some(format!("Not saved {}: {message}", shot.name)),
                }
            })
            .collect()
    }
}

fn save(name: &str, mime: &str, bytes: &[u8]) -> Option<String> {
    match platform::save_file(name, mime, bytes) {
        Ok(Some(place)) => Some(format!("Saved {place}.")),
        Ok(None) => None,
        Err(message) => Some(format!("Not saved {name}: {message}")),
    }
}
