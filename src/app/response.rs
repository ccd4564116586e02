//! Figs. 7–12: the cockpit response to a unit oscillating force.

use egui::{Color32, Stroke, Ui};
use egui_plot::{Corner, Line, LineStyle, Plot, PlotPoints, VLine};

use super::{AppState, Export, ExportButtons, compact_legend, mode_color, region};
use crate::analysis::Analysis;
use crate::report::{Format, response_report};

pub fn response_ui(
    ui: &mut Ui,
    analysis: &Analysis,
    state: &mut AppState,
    height: f32,
    exports: &mut Vec<Export>,
) {
    let Some(curve) = analysis
        .responses
        .iter()
        .find(|c| c.settings.case == state.case)
    else {
        return;
    };
    let buttons = ui.horizontal(|ui| {
        ui.label(format!(
            "Cockpit response, case {} ({}), g = {}",
            state.case.name(),
            state.case.description(),
            curve.damping
        ))
        .on_hover_text("Response at the front-hub station (s/l = 0) per unit force, in/lb: in-phase X, out-of-phase Y and amplitude |φ|; φ(t) = Re[(X − iY) e^{iωt}]");
        ui.checkbox(&mut state.log_amplitude, "log")
            .on_hover_text("Amplitude on a logarithmic scale");
        ExportButtons::ui(ui, "the response curves", true)
    }).inner;
    let log = state.log_amplitude;
    let y = |v: f64| {
        if log {
            v.abs().max(1e-12).log10()
        } else {
            v * 1e3
        }
    };
    let omega = analysis.parameters.rotor_speed;
    // Forcing frequency in the chosen unit (per-rev: of the current Ω).
    let unit = state.units.frequency.at(omega);
    let x_scale = unit.scale(omega).unwrap_or(1.0);
    let blades = f64::from(
        analysis
            .campbell
            .per_rev
            .iter()
            .filter(|l| l.blade_passage)
            .map(|l| l.harmonic)
            .min()
            .unwrap_or(3),
    );
    let selected = state.selected_mode;
    let (_, plot_area) = region(ui, |ui| {
        Plot::new("response")
            .height(height - 30.0)
            .legend(compact_legend(Corner::RightTop))
            .x_axis_label(format!("forcing frequency ω ({})", unit.symbol()))
            .y_axis_label(if log {
                "log10 amplitude (in/lb)"
            } else {
                "response (1e-3 in/lb)"
            })
            .allow_drag(false)
            .allow_scroll(false)
            .show(ui, |plot| {
                for mode in &analysis.modes.elastic {
                    plot.vline(
                        VLine::new("natural frequencies", mode.frequency * x_scale)
                            .style(LineStyle::Dashed { length: 5.0 })
                            .stroke(Stroke::new(1.0, Color32::GRAY)),
                    );
                }
                for n in [2.0, blades] {
                    plot.vline(
                        VLine::new("2P and blade passage", n * omega * x_scale)
                            .stroke(Stroke::new(2.0, Color32::from_rgb(230, 140, 0))),
                    );
                }
                let series = |f: &dyn Fn(usize) -> f64| -> PlotPoints<'static> {
                    curve
                        .points
                        .iter()
                        .enumerate()
                        .map(|(i, p)| [p.frequency * x_scale, y(f(i))])
                        .collect()
                };
                plot.line(
                    Line::new("amplitude |φ|", series(&|i| curve.points[i].amplitude))
                        .width(2.0)
                        .color(Color32::BLACK),
                );
                if !log {
                    plot.line(
                        Line::new("in-phase X", series(&|i| curve.points[i].in_phase))
                            .color(Color32::from_rgb(31, 119, 180)),
                    );
                    plot.line(
                        Line::new("out-of-phase Y", series(&|i| curve.points[i].out_of_phase))
                            .color(Color32::from_rgb(214, 39, 40)),
                    );
                }
                if let Some(number) = analysis.modes.elastic.get(selected).map(|m| m.number) {
                    plot.line(
                        Line::new(
                            format!("mode {number} alone"),
                            series(&|i| {
                                curve
                                    .terms_at(i)
                                    .get(selected)
                                    .map_or(0.0, |t| t.amplitude())
                            }),
                        )
                        .color(mode_color(selected))
                        .style(LineStyle::Dotted { spacing: 4.0 }),
                    );
                }
            })
    });
    buttons.queue(
        &format!("tandem-response-case-{}", state.case.name()),
        plot_area,
        || response_report(omega, curve, Format::Csv),
        exports,
    );
}
