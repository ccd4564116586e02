//! The app's look: its typeface, the mode colours, legends.

use egui::Color32;
use egui_plot::LineStyle;

use crate::solver::sweep::TrackedCurve;

use crate::units::FrequencyUnit;

/// egui's Ubuntu-Light cut to the characters Tandem prints and a user may type
/// (`scripts/subset-font.sh`): 68 kB instead of 362 kB in the bundle.
const TYPEFACE: &[u8] = include_bytes!("../../../assets/fonts/Ubuntu-Light-subset.ttf");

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

/// The vibration criterion's line.
pub const CRITERION: Color32 = Color32::from_rgb(200, 40, 40);

/// The name of the paper model's ghost curves.
pub const GHOST: &str = "paper's model (given modes)";
/// The ghost's name when the shown model has absorbers (the ghost has none).
pub const GHOST_WITHOUT_ABSORBERS: &str = "without the absorbers (given modes)";

/// What the faint curves of `analysis` are.
pub fn ghost_name(analysis: &crate::analysis::Analysis) -> &'static str {
    match analysis.model() {
        crate::analysis::Model::Synthesis { synthesis, .. } if synthesis.layout().absorbers > 0 => {
            GHOST_WITHOUT_ABSORBERS
        }
        _ => GHOST,
    }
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
    /// Factor on every plotted line's width: thicker in the projector view.
    pub thickness: f32,
}

impl Ink {
    /// The paper model's curves behind the N-mode model's: faint, thin.
    pub fn ghost(self) -> Color32 {
        self.weak.gamma_multiply(0.55)
    }

    /// The theme's colours and the view's line thickness ([`set_line_thickness`]).
    pub fn of(ui: &egui::Ui) -> Self {
        let visuals = ui.visuals();
        Self {
            strong: visuals.strong_text_color(),
            text: visuals.text_color(),
            weak: visuals.weak_text_color(),
            thickness: line_thickness(ui.ctx()),
        }
    }

    /// A line width of `points` at this view's thickness.
    pub fn width(self, points: f32) -> f32 {
        points * self.thickness
    }
}

fn thickness_id() -> egui::Id {
    egui::Id::unique("tandem.line_thickness")
}

/// The factor on every plotted line's width (1 unless set).
pub fn line_thickness(ctx: &egui::Context) -> f32 {
    ctx.data(|d| d.get_temp::<f32>(thickness_id()))
        .unwrap_or(1.0)
}

/// Makes every plotted line `factor` times as wide (from the next [`Ink::of`]).
pub fn set_line_thickness(ctx: &egui::Context, factor: f32) {
    ctx.data_mut(|d| d.insert_temp(thickness_id(), factor));
}

/// The n-per-rev harmonics marked on the plots (2P, blade passage): mid grey in either theme.
pub const HARMONIC: Color32 = Color32::from_rgb(128, 128, 128);

/// What a key entry shows: a short line as the plot draws it, or a marker.
#[derive(Debug, Clone, Copy)]
pub enum Sample {
    Line {
        color: Color32,
        width: f32,
        dashed: bool,
    },
    Marker {
        color: Color32,
        shape: egui_plot::MarkerShape,
    },
}

/// A plot's key as a wrapped row above it (a legend inside the plot covers curves): each
/// entry a small sample and its name. On `one_line` the entries that do not fit the line are
/// counted at its end ("+3"), named on hover.
pub fn key_ui<S: AsRef<str>>(ui: &mut egui::Ui, entries: &[(Sample, S)], one_line: bool) {
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        let spacing = ui.spacing().item_spacing.x;
        let small = |ui: &egui::Ui, text: &str| {
            egui::WidgetText::from(egui::RichText::new(text).small()).into_galley(
                ui,
                Some(egui::TextWrapMode::Extend),
                f32::INFINITY,
                egui::TextStyle::Small,
            )
        };
        for (k, (sample, name)) in entries.iter().enumerate() {
            let height = ui.text_style_height(&egui::TextStyle::Small);
            let label = small(ui, name.as_ref());
            // A sample and its name stay on one line, 6 pt apart from the previous entry.
            let gap = if k == 0 { 0.0 } else { 6.0 + spacing };
            let needed = gap + 20.0 + spacing + label.size().x;
            let rest = entries.len() - k - 1;
            let more = if one_line && rest > 0 {
                6.0 + spacing + small(ui, &format!("+{rest}")).size().x
            } else {
                0.0
            };
            if k > 0 && ui.available_size_before_wrap().x < needed + more {
                if one_line {
                    let names: Vec<&str> = entries[k..].iter().map(|(_, n)| n.as_ref()).collect();
                    ui.add_space(6.0);
                    ui.label(small(ui, &format!("+{}", entries.len() - k)))
                        .on_hover_text(names.join(", "));
                    break;
                }
                ui.end_row();
            } else if k > 0 {
                ui.add_space(6.0);
            }
            let (rect, _) = ui.allocate_exact_size(egui::vec2(20.0, height), egui::Sense::hover());
            paint_sample(ui.painter(), rect, *sample);
            ui.label(label);
        }
    });
}

/// A key entry's sample drawn in `rect`: a short line as the plot draws it, or a marker.
fn paint_sample(painter: &egui::Painter, rect: egui::Rect, sample: Sample) {
    use egui_plot::MarkerShape;
    let (c, r) = (rect.center(), 0.3 * rect.height());
    match sample {
        Sample::Line {
            color,
            width,
            dashed,
        } => {
            let ends = [rect.left_center(), rect.right_center()];
            let stroke = egui::Stroke::new(width, color);
            if dashed {
                painter.extend(egui::Shape::dashed_line(&ends, stroke, 5.0, 3.0));
            } else {
                painter.line_segment(ends, stroke);
            }
        }
        Sample::Marker { color, shape } => {
            let stroke = egui::Stroke::new(1.5, color);
            let v = egui::vec2;
            match shape {
                MarkerShape::Cross => {
                    painter.line_segment([c - v(r, r), c + v(r, r)], stroke);
                    painter.line_segment([c + v(-r, r), c + v(r, -r)], stroke);
                }
                MarkerShape::Plus => {
                    painter.line_segment([c - v(r, 0.0), c + v(r, 0.0)], stroke);
                    painter.line_segment([c - v(0.0, r), c + v(0.0, r)], stroke);
                }
                MarkerShape::Square => {
                    let square = egui::Rect::from_center_size(c, v(1.4 * r, 1.4 * r));
                    painter.rect_stroke(square, 0.0, stroke, egui::StrokeKind::Middle);
                }
                MarkerShape::Diamond => {
                    let points = vec![c - v(0.0, r), c + v(r, 0.0), c + v(0.0, r), c - v(r, 0.0)];
                    painter.add(egui::Shape::convex_polygon(points, color, stroke));
                }
                _ => {
                    painter.circle_filled(c, 0.6 * r, color);
                }
            }
        }
    }
}

/// Screens wider than 1440 pt (at zoom 1) get larger type, up to 1.5× at 2160 pt: 17 px text
/// on a 1920 px screen, 19.5 px on 2560, so that a large screen is readable from further away.
/// In steps of 1/20 so that resizing the window does not re-lay every frame.
pub fn screen_zoom(ctx: &egui::Context) -> f32 {
    let unzoomed = ctx.content_rect().width() * ctx.zoom_factor();
    ((unzoomed / SCREEN_ZOOM_FROM).clamp(1.0, 1.5) * 20.0).floor() / 20.0
}

/// How much larger the projector view draws everything: egui's 13-point text becomes 24.7 px.
pub const PRESENTATION_ZOOM: f32 = 1.9;

/// The projector view's zoom: [`PRESENTATION_ZOOM`] on a screen of 1024 × 768 or more; a smaller
/// screen (a phone, a tablet upright) gets as much as fits the view laid out for 1024 × 768, at
/// least 1 (in steps of 1/20).
pub fn presentation_zoom(ctx: &egui::Context) -> f32 {
    let unzoomed = ctx.content_rect().size() * ctx.zoom_factor();
    let fits = (unzoomed.x / 1024.0).min(unzoomed.y / 768.0) * PRESENTATION_ZOOM;
    ((fits.clamp(1.0, PRESENTATION_ZOOM) * 20.0 + 1e-3).floor() / 20.0).min(PRESENTATION_ZOOM)
}

/// The width (pt at zoom 1) above which the type grows with the screen.
const SCREEN_ZOOM_FROM: f32 = 1440.0;
