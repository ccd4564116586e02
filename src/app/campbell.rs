//! Fig. 2: the Campbell diagram, with the rotor-speed cursor that can be dragged.

use egui::{Color32, Stroke, Ui};
use egui_plot::{
    Corner, Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points, Span, Text, VLine,
};

use super::{AppState, compact_legend, mode_color};
use crate::analysis::Analysis;

pub fn campbell_ui(ui: &mut Ui, analysis: &Analysis, state: &mut AppState, height: f32) {
    let fan = &analysis.campbell;
    let omega = state.parameters.rotor_speed;
    let speeds = &fan.rotor_speeds;
    let top = speeds.last().copied().unwrap_or(40.0);
    ui.label("Campbell diagram (fig. 2): coupled frequencies against rotor speed")
        .on_hover_text("Solid: coupled modes, tracked by shape (one colour per mode). Dashed: uncoupled components. Grey rays: n per rev, blade passage bold. Drag or click to set Ω.");
    let response = Plot::new("campbell")
        .height(height - 24.0)
        .legend(compact_legend(Corner::LeftTop))
        .x_axis_label("rotor speed Ω (rad/s)")
        .y_axis_label("frequency (rad/s)")
        .include_y(0.0)
        .include_y(215.0)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            if let Some(margins) = &analysis.margins {
                let (lo, hi) = margins.band;
                plot.span(
                    Span::new("", lo..=hi).fill(Color32::from_rgba_unmultiplied(120, 120, 120, 30)),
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
                    Line::new("n per rev", vec![[0.0, 0.0], [top, n * top]])
                        .color(color)
                        .width(width),
                );
                // Label each ray where it leaves the plot (200 rad/s or the last Ω).
                let end = top.min(190.0 / n);
                plot.text(Text::new(
                    "",
                    PlotPoint::new(end, n * end + 5.0),
                    format!("{}P", line.harmonic),
                ));
            }
            let u = &fan.uncoupled;
            let dashed = LineStyle::Dashed { length: 6.0 };
            for values in [&u.flapping, &u.front_bending, &u.rear_bending] {
                let points: PlotPoints = speeds.iter().zip(values).map(|(w, f)| [*w, *f]).collect();
                plot.line(
                    Line::new("uncoupled (dashed)", points)
                        .style(dashed)
                        .color(Color32::DARK_GRAY),
                );
            }
            for (name, value) in [("ω_f1", u.fuselage_bending), ("ω_e", u.engine)] {
                plot.line(
                    Line::new("uncoupled (dashed)", vec![[0.0, value], [top, value]])
                        .style(dashed)
                        .color(Color32::DARK_GRAY),
                );
                plot.text(Text::new("", PlotPoint::new(0.04 * top, value + 4.0), name));
            }
            for (c, curve) in fan.curves.iter().enumerate() {
                let points: PlotPoints = speeds
                    .iter()
                    .zip(&curve.frequencies)
                    .filter(|(_, f)| **f > 0.0)
                    .map(|(w, f)| [*w, *f])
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
                fan.crossings.iter().map(|c| [c.at, c.frequency]).collect(),
                MarkerShape::Cross,
            ));
            plot.points(marks(
                "veering",
                fan.veerings.iter().map(|v| [v.at, v.frequency]).collect(),
                MarkerShape::Diamond,
            ));
            plot.points(
                Points::new(
                    "nP resonance",
                    fan.intersections
                        .iter()
                        .map(|x| [x.rotor_speed, x.frequency])
                        .collect::<Vec<_>>(),
                )
                .radius(3.0)
                .color(Color32::from_rgb(200, 0, 0)),
            );
            plot.vline(
                VLine::new("", omega).stroke(Stroke::new(2.0, Color32::from_rgb(200, 0, 0))),
            );
            plot.pointer_coordinate()
        });
    let plot_response = response.response.clone();
    let Some(pointer) = response.inner else {
        return;
    };
    if plot_response.dragged() || plot_response.clicked() {
        state.parameters.rotor_speed = (pointer.x * 10.0).round().clamp(0.0, top * 10.0) / 10.0;
        if plot_response.clicked()
            && let Some((curve, k)) = nearest_curve(analysis, pointer.x, pointer.y)
        {
            // The curve's rank among the elastic modes (the flapping pair has none at rest).
            let missing = crate::solver::sweep::CURVES - analysis.modes.elastic.len();
            if let Some(index) = fan.curves[curve].sorted_index[k].checked_sub(missing) {
                state.selected_mode = index;
            }
        }
    } else if plot_response.hovered()
        && let Some((c, k)) = nearest_curve(analysis, pointer.x, pointer.y)
    {
        let curve = &fan.curves[c];
        let f = curve.frequencies[k];
        if (f - pointer.y).abs() < 8.0 {
            let per_rev = crate::report::per_rev(f, speeds[k])
                .map_or_else(String::new, |p| format!(" ({p:.2} per rev)"));
            let _ = plot_response.on_hover_text_at_pointer(format!(
                "curve {} — mode {} at Ω = {:.1} rad/s: {:.2} rad/s{per_rev}, {:?}, mostly {}",
                c + 1,
                curve.sorted_index[k] + 1,
                speeds[k],
                f,
                curve.symmetry[k],
                curve.dominant[k].name()
            ));
        }
    }
}

/// The tracked curve passing nearest (x, y) at the sweep point nearest x, and that point.
fn nearest_curve(analysis: &Analysis, x: f64, y: f64) -> Option<(usize, usize)> {
    let fan = &analysis.campbell;
    let k = (0..fan.rotor_speeds.len()).min_by(|&a, &b| {
        (fan.rotor_speeds[a] - x)
            .abs()
            .total_cmp(&(fan.rotor_speeds[b] - x).abs())
    })?;
    let c = (0..fan.curves.len()).min_by(|&a, &b| {
        (fan.curves[a].frequencies[k] - y)
            .abs()
            .total_cmp(&(fan.curves[b].frequencies[k] - y).abs())
    })?;
    Some((c, k))
}
