//! The app's look: its typeface, the mode colours, legends.

use egui::Color32;

use crate::units::FrequencyUnit;

/// egui's Ubuntu-Light cut to the characters Tandem prints and a user may type
/// (`scripts/subset-font.sh`): 68 kB instead of 362 kB in the bundle.
const TYPEFACE: &[u8] = include_bytes!("../../assets/fonts/Ubuntu-Light-subset.ttf");

/// The app's typeface for all text, proportional and monospace. Call it once on the context
/// before the first frame.
pub fn install_fonts(ctx: &egui::Context) {
    const NAME: &str = "Ubuntu-Light";
    let mut fonts = egui::FontDefinitions::empty();
    fonts.font_data.insert(
        NAME.to_owned(),
        std::sync::Arc::new(egui::FontData::from_static(TYPEFACE)),
    );
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        fonts.families.insert(family, vec![NAME.to_owned()]);
    }
    ctx.set_fonts(fonts);
}

/// Highest frequency a plot draws in `unit`: per-rev stops at 8P (a fixed frequency goes to
/// infinity per rev at rest), the absolute units do not stop.
pub fn frequency_ceiling(unit: FrequencyUnit) -> f64 {
    if unit == FrequencyUnit::PerRev {
        8.0
    } else {
        f64::INFINITY
    }
}

/// A small, translucent legend in one corner of a plot.
pub fn compact_legend(corner: egui_plot::Corner) -> egui_plot::Legend {
    egui_plot::Legend::default()
        .position(corner)
        .text_style(egui::TextStyle::Small)
        .background_alpha(0.6)
}

/// One colour per tracked curve / mode.
pub fn mode_color(index: usize) -> Color32 {
    const PALETTE: [Color32; 6] = [
        Color32::from_rgb(31, 119, 180),
        Color32::from_rgb(214, 39, 40),
        Color32::from_rgb(44, 160, 44),
        Color32::from_rgb(148, 103, 189),
        Color32::from_rgb(255, 127, 14),
        Color32::from_rgb(23, 190, 207),
    ];
    PALETTE[index % PALETTE.len()]
}

/// The cursor at the current value: Ω, ω_f1 or K.
pub const CURSOR: Color32 = Color32::from_rgb(200, 0, 0);
/// The n-per-rev harmonics marked on the plots (2P, blade passage).
pub const HARMONIC: Color32 = Color32::from_rgb(230, 140, 0);
