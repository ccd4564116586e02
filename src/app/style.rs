//! The app's look: its typeface, the mode colours, legends.

use egui::Color32;
use egui_plot::LineStyle;

use crate::solver::sweep::TrackedCurve;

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

/// The colour of the physical mode numbered `number` (1–6, ascending frequency at the current
/// parameters) everywhere it is drawn: Okabe and Ito's palette, told apart by readers with any
/// common colour vision deficiency (their yellow and black left out: too faint on white, and
/// black is the response amplitude).
pub fn mode_color(number: usize) -> Color32 {
    const OKABE_ITO: [Color32; 6] = [
        Color32::from_rgb(0, 114, 178),   // blue
        Color32::from_rgb(213, 94, 0),    // vermillion
        Color32::from_rgb(0, 158, 115),   // bluish green
        Color32::from_rgb(204, 121, 167), // reddish purple
        Color32::from_rgb(230, 159, 0),   // orange
        Color32::from_rgb(86, 180, 233),  // sky blue
    ];
    OKABE_ITO[number.saturating_sub(1) % OKABE_ITO.len()]
}

/// The line style of mode `number`: odd solid, even dashed, so that neighbours differ by more
/// than colour.
pub fn mode_style(number: usize) -> LineStyle {
    if number % 2 == 1 {
        LineStyle::Solid
    } else {
        LineStyle::Dashed { length: 10.0 }
    }
}

/// The mode number a tracked curve has at the sweep point nearest `current`: its colour and
/// style follow the physical mode it is at the current parameters.
pub fn curve_mode_number(curve: &TrackedCurve, values: &[f64], current: f64) -> usize {
    let nearest = (0..values.len()).min_by(|&a, &b| {
        (values[a] - current)
            .abs()
            .total_cmp(&(values[b] - current).abs())
    });
    nearest
        .and_then(|k| curve.sorted_index.get(k))
        .map_or(0, |index| index + 1)
}

/// The colours that are not a mode's, from the theme: dark on light, light on dark.
#[derive(Debug, Clone, Copy)]
pub struct Ink {
    /// The cursor at the current value (Ω, ω_f1 or K), the response amplitude, markers.
    pub strong: Color32,
    /// Uncoupled curves, the in-phase response.
    pub text: Color32,
    /// Thin n-per-rev rays, the out-of-phase response, the machine at rest.
    pub weak: Color32,
}

impl Ink {
    pub fn of(visuals: &egui::Visuals) -> Self {
        Self {
            strong: visuals.strong_text_color(),
            text: visuals.text_color(),
            weak: visuals.weak_text_color(),
        }
    }
}

/// The n-per-rev harmonics marked on the plots (2P, blade passage): mid grey in either theme.
pub const HARMONIC: Color32 = Color32::from_rgb(128, 128, 128);
