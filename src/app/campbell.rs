//! Fig. 2: the Campbell diagram, with the rotor-speed cursor that can be dragged.

use egui::{Color32, Stroke, Ui};
use egui_plot::{
    Corner, Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points, Span, Text, VLine,
};

use super::{
    AppState, Export, ExportButtons, compact_legend, frequency_ceiling, mode_color, region,
};
use crate::analysis::Analysis;
use crate::report::{Format, campbell_report};
use crate::units::{FrequencyUnit, Units};

/// Plot coordinates of (Ω, ω) in the chosen units; per-rev divides by each point's own Ω.
#[derive(Clone, Copy)]
struct Axes {
    units: Units,
    /// Highest plotted value (per-rev only: the hyperbolas of fixed frequencies go to infinity
    /// at rest).
    ceiling: f64,
}

impl Axes {
    fn new(units: Units) -> Self {
        Self {
            units,
            ceiling: frequency_ceiling(units.frequency),
        }
    }

    fn x(self, rotor_speed: f64) -> f64 {
        rotor_speed * self.units.rotor_speed.scale()
    }

    fn y(self, rotor_speed: f64, frequency: f64) -> Option<f64> {
        let y = frequency * self.units.frequency.scale(rotor_speed)?;
        (y <= self.ceiling).then_some(y)
    }

    fn point(self, rotor_speed: f64, frequency: f64) -> Option<[f64; 2]> {
        Some([self.x(rotor_speed), self.y(rotor_speed, frequency)?])
    }

    /// A polyline over the sweep's rotor speeds.
    fn curve(self, speeds: &[f64], frequency: impl Fn(usize, f64) -> f64) -> PlotPoints<'static> {
        speeds
            .iter()
            .enumerate()
            .filter_map(|(k, &w)| self.point(w, frequency(k, w)))
            .collect()
    }
}

pub fn campbell_ui(
    ui: &mut Ui,
    analysis: &Analysis,
    state: &mut AppState,
    height: f32,
    exports: &mut Vec<Export>,
) {
    let fan = &analysis.campbell;
    // The cursor marks the Ω solved (a rejected value typed in a field is not drawn).
    let omega = analysis.parameters.rotor_speed;
    let speeds = &fan.rotor_speeds;
    let top = speeds.last().copied().unwrap_or(40.0);
    let axes = Axes::new(state.units);
    let (x_unit, y_unit) = (
        state.units.rotor_speed.symbol(),
        state.units.frequency.symbol(),
    );
    let buttons = ui
        .horizontal(|ui| {
            ui.label("Campbell diagram (fig. 2): coupled frequencies against rotor speed")
                .on_hover_text("Solid: coupled modes, tracked by shape (one colour per mode). Dashed: uncoupled components. Grey rays: n per rev, blade passage bold. Drag or click to set Ω.");
            ExportButtons::ui(ui, "the Campbell diagram", true)
        })
        .inner;
    let per_rev = state.units.frequency == FrequencyUnit::PerRev;
    let (response, plot_area) = region(ui, |ui| {
        Plot::new("campbell")
            .height(height - 30.0)
            .legend(compact_legend(Corner::LeftTop))
            .x_axis_label(format!("rotor speed Ω ({x_unit})"))
            .y_axis_label(format!("frequency ({y_unit})"))
            .include_y(0.0)
            .include_y(if per_rev {
                axes.ceiling
            } else {
                215.0 * state.units.frequency.scale(1.0).unwrap_or(1.0)
            })
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .show(ui, |plot| {
                if let Some(margins) = &analysis.margins {
                    let (lo, hi) = margins.band;
                    plot.span(
                        Span::new("", axes.x(lo)..=axes.x(hi))
                            .fill(Color32::from_rgba_unmultiplied(120, 120, 120, 30)),
                    );
                }
                for line in &fan.per_rev {
                    let n = f64::from(line.harmonic);
                    let (width, color) = if line.blade_passage {
                        (2.0, Color32::from_rgb(230, 140, 0))
                    } else {
                        (0.8, Color32::GRAY)
                    };
                    plot.line(
                        Line::new("n per rev", axes.curve(speeds, |_, w| n * w))
                            .color(color)
                            .width(width),
                    );
                    // Label each ray where it leaves the plot (200 rad/s or the last Ω).
                    let end = if per_rev {
                        0.9 * top
                    } else {
                        top.min(190.0 / n)
                    };
                    if let Some([x, y]) = axes.point(end, n * end) {
                        let lift = if per_rev {
                            0.15
                        } else {
                            5.0 * axes.units.frequency.scale(1.0).unwrap_or(1.0)
                        };
                        plot.text(Text::new(
                            "",
                            PlotPoint::new(x, y + lift),
                            format!("{}P", line.harmonic),
                        ));
                    }
                }
                let u = &fan.uncoupled;
                let dashed = LineStyle::Dashed { length: 6.0 };
                for values in [&u.flapping, &u.front_bending, &u.rear_bending] {
                    plot.line(
                        Line::new("uncoupled (dashed)", axes.curve(speeds, |k, _| values[k]))
                            .style(dashed)
                            .color(Color32::DARK_GRAY),
                    );
                }
                for (name, value) in [("ω_f1", u.fuselage_bending), ("ω_e", u.engine)] {
                    plot.line(
                        Line::new("uncoupled (dashed)", axes.curve(speeds, |_, _| value))
                            .style(dashed)
                            .color(Color32::DARK_GRAY),
                    );
                    let at = if per_rev { 0.9 * top } else { 0.04 * top };
                    if let Some([x, y]) = axes.point(at, value) {
                        plot.text(Text::new("", PlotPoint::new(x, y * 1.04), name));
                    }
                }
                for (c, curve) in fan.curves.iter().enumerate() {
                    let points: PlotPoints = speeds
                        .iter()
                        .zip(&curve.frequencies)
                        .filter(|(_, f)| **f > 0.0)
                        .filter_map(|(w, f)| axes.point(*w, *f))
                        .collect();
                    let label = format!(
                        "curve {} ({:?}, {})",
                        c + 1,
                        curve
                            .symmetry
                            .first()
                            .copied()
                            .unwrap_or(crate::solver::Symmetry::S),
                        curve.dominant.first().map_or("", |d| d.name())
                    );
                    plot.line(Line::new(label, points).color(mode_color(c)).width(2.0));
                }
                let marks = |name: &str, points: Vec<[f64; 2]>, shape: MarkerShape| {
                    Points::new(name.to_owned(), points)
                        .shape(shape)
                        .radius(5.0)
                        .color(Color32::BLACK)
                };
                plot.points(marks(
                    "crossing",
                    fan.crossings
                        .iter()
                        .filter_map(|c| axes.point(c.at, c.frequency))
                        .collect(),
                    MarkerShape::Cross,
                ));
                plot.points(marks(
                    "veering",
                    fan.veerings
                        .iter()
                        .filter_map(|v| axes.point(v.at, v.frequency))
                        .collect(),
                    MarkerShape::Diamond,
                ));
                plot.points(
                    Points::new(
                        "nP resonance",
                        fan.intersections
                            .iter()
                            .filter_map(|x| axes.point(x.rotor_speed, x.frequency))
                            .collect::<Vec<_>>(),
                    )
                    .radius(3.0)
                    .color(Color32::from_rgb(200, 0, 0)),
                );
                plot.vline(
                    VLine::new("", axes.x(omega))
                        .stroke(Stroke::new(2.0, Color32::from_rgb(200, 0, 0))),
                );
                plot.pointer_coordinate()
            })
    });
    let plot_response = response.response.clone();
    buttons.queue(
        "tandem-campbell",
        plot_area,
        || campbell_report(fan, Format::Csv),
        exports,
    );
    let Some(pointer) = response.inner else {
        return;
    };
    // The pointer back in rad/s.
    let pointer_speed = pointer.x / state.units.rotor_speed.scale();
    if plot_response.dragged() || plot_response.clicked() {
        state.parameters.rotor_speed = (pointer_speed * 10.0).round().clamp(0.0, top * 10.0) / 10.0;
        if plot_response.clicked()
            && let Some((curve, k)) = nearest_curve(analysis, axes, pointer_speed, pointer.y)
        {
            // The curve's rank among the elastic modes (the flapping pair has none at rest).
            let missing = crate::solver::sweep::CURVES - analysis.modes.elastic.len();
            if let Some(index) = fan.curves[curve].sorted_index[k].checked_sub(missing) {
                state.selected_mode = index;
            }
        }
    } else if plot_response.hovered()
        && let Some((c, k)) = nearest_curve(analysis, axes, pointer_speed, pointer.y)
    {
        let curve = &fan.curves[c];
        let f = curve.frequencies[k];
        let w = speeds[k];
        // Near the curve: 8 rad/s, or its equivalent in the plot's unit.
        let near = 8.0 * state.units.frequency.scale(w).unwrap_or(1.0);
        if axes.y(w, f).is_some_and(|y| (y - pointer.y).abs() < near) {
            let unit = state.units.frequency.absolute();
            let per_rev = crate::report::per_rev(f, w)
                .map_or_else(String::new, |p| format!(" ({p:.2} per rev)"));
            let _ = plot_response.on_hover_text_at_pointer(format!(
                "curve {} — mode {} at Ω = {:.1} {x_unit}: {}{per_rev}, {:?}, mostly {}",
                c + 1,
                curve.sorted_index[k] + 1,
                axes.x(w),
                unit.format(f, w, 2),
                curve.symmetry[k],
                curve.dominant[k].name()
            ));
        }
    }
}

/// The tracked curve passing nearest (Ω, y) at the sweep point nearest Ω (rad/s), and that
/// point; `y` is in the plot's unit.
fn nearest_curve(analysis: &Analysis, axes: Axes, speed: f64, y: f64) -> Option<(usize, usize)> {
    let fan = &analysis.campbell;
    let k = (0..fan.rotor_speeds.len()).min_by(|&a, &b| {
        (fan.rotor_speeds[a] - speed)
            .abs()
            .total_cmp(&(fan.rotor_speeds[b] - speed).abs())
    })?;
    let w = fan.rotor_speeds[k];
    let distance = |c: usize| {
        axes.y(w, fan.curves[c].frequencies[k])
            .map_or(f64::INFINITY, |f| (f - y).abs())
    };
    let c = (0..fan.curves.len()).min_by(|&a, &b| distance(a).total_cmp(&distance(b)))?;
    Some((c, k))
}
