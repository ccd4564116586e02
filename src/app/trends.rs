//! Figs. 4–6 and the vibration at the blade-passage frequency against rotor speed.

use egui::{Color32, Stroke, Ui};
use egui_plot::{Line, LineStyle, Plot, PlotPoints, VLine};

use super::{AppState, Export, ExportButtons, frequency_ceiling, mode_color};
use crate::analysis::Analysis;
use crate::solver::sweep::TrackedSweep;

pub fn trends_ui(
    ui: &mut Ui,
    analysis: &Analysis,
    state: &AppState,
    height: f32,
    exports: &mut Vec<Export>,
) {
    let p = &analysis.parameters;
    let units = state.units;
    let omega = p.rotor_speed;
    let speed_unit = units.rotor_speed;
    // Figs. 4 and 5 are at the current Ω; fig. 6 divides by each point's own Ω in per-rev.
    let unit = units.frequency.at(omega);
    let scale = unit.scale(omega).unwrap_or(1.0);
    let buttons = ExportButtons::ui(ui, "the trend plots", false);
    let half = (height - 60.0) / 2.0;
    let area = ui.scope(|ui| ui.columns(2, |columns| {
        columns[0].label("Fig. 4: against fuselage frequency ω_f1");
        let absolute = units.frequency.absolute();
        let x_scale = absolute.scale(omega).unwrap_or(1.0);
        sweep_plot(&mut columns[0], "fig4", &analysis.fuselage_trend, (x_scale, scale), p.fuselage_bending_frequency, half, unit.symbol());
        columns[1].label("Fig. 5: against Southwell coefficient K");
        sweep_plot(&mut columns[1], "fig5", &analysis.southwell_trend, (1.0, scale), p.southwell_front, half, unit.symbol());
        let trends = &analysis.rotor_speed_trends;
        columns[0].label("Fig. 6: three-mode (dashed) against eight-mode");
        let x_label = format!("Ω ({})", speed_unit.symbol());
        Plot::new("fig6")
            .height(half)
            .x_axis_label(x_label.clone())
            .y_axis_label(units.frequency.symbol())
            .allow_drag(false)
            .allow_scroll(false)
            .show(&mut columns[0], |plot| {
                let c = &trends.three_mode;
                let ceiling = frequency_ceiling(units.frequency);
                let point = |w: f64, f: f64| {
                    let y = f * units.frequency.scale(w)?;
                    (y <= ceiling).then_some([w * speed_unit.scale(), y])
                };
                for i in 0..3 {
                    let eight: PlotPoints = c.rotor_speeds.iter().zip(&c.eight_mode).filter_map(|(w, f)| point(*w, f[i])).collect();
                    let three: PlotPoints = c.rotor_speeds.iter().zip(&c.three_mode).filter_map(|(w, f)| point(*w, f[i])).collect();
                    plot.line(Line::new(format!("8-mode {}", i + 3), eight).color(mode_color(i + 2)));
                    plot.line(Line::new(format!("3-mode {}", i + 3), three).color(mode_color(i + 2)).style(LineStyle::Dashed { length: 5.0 }));
                }
                plot.vline(VLine::new("Ω", omega * speed_unit.scale()).stroke(Stroke::new(1.5, Color32::from_rgb(200, 0, 0))));
            });
        let h = &trends.harmonic;
        columns[1].label(format!("Cockpit amplitude at {}P against Ω (case {})", h.harmonic, state.case.name()))
            .on_hover_text("The vibration a designer sees across the rpm range: the response at the blade-passage frequency nΩ");
        Plot::new("blade_passage")
            .height(half)
            .x_axis_label(x_label)
            .y_axis_label("log10 amplitude (in/lb)")
            .allow_drag(false)
            .allow_scroll(false)
            .show(&mut columns[1], |plot| {
                // Log scale: near rest the soft flapping modes make the response huge.
                let points: PlotPoints = h
                    .rotor_speeds
                    .iter()
                    .zip(&h.points)
                    .map(|(w, r)| [w * speed_unit.scale(), r.amplitude.max(1e-12).log10()])
                    .collect();
                plot.line(Line::new("amplitude", points).color(Color32::BLACK).width(2.0));
                plot.vline(VLine::new("Ω", omega * speed_unit.scale()).stroke(Stroke::new(1.5, Color32::from_rgb(200, 0, 0))));
            });
    }))
    .response
    .rect;
    buttons.queue("tandem-trends", area, String::new, exports);
}

/// Natural frequencies against a swept parameter; `(x_scale, y_scale)` convert to the shown
/// units.
fn sweep_plot(
    ui: &mut Ui,
    id: &str,
    sweep: &TrackedSweep,
    (x_scale, y_scale): (f64, f64),
    current: f64,
    height: f32,
    y_unit: &str,
) {
    Plot::new(id)
        .height(height)
        .y_axis_label(y_unit)
        .allow_drag(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            for (c, curve) in sweep.curves.iter().enumerate() {
                let points: PlotPoints = sweep
                    .values
                    .iter()
                    .zip(&curve.frequencies)
                    .map(|(x, f)| [x * x_scale, f * y_scale])
                    .collect();
                plot.line(Line::new(format!("curve {}", c + 1), points).color(mode_color(c)));
            }
            plot.vline(
                VLine::new("current", current * x_scale)
                    .stroke(Stroke::new(1.5, Color32::from_rgb(200, 0, 0))),
            );
        });
}
