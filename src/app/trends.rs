//! Figs. 4–6 and the vibration at the blade-passage frequency against rotor speed.

use egui::{Color32, Stroke, Ui};
use egui_plot::{Line, LineStyle, Plot, PlotPoints, VLine};

use super::{AppState, mode_color};
use crate::analysis::Analysis;
use crate::solver::sweep::TrackedSweep;

pub fn trends_ui(ui: &mut Ui, analysis: &Analysis, state: &AppState, height: f32) {
    let p = &state.parameters;
    let half = (height - 40.0) / 2.0;
    ui.columns(2, |columns| {
        columns[0].label("Fig. 4: against fuselage frequency ω_f1");
        sweep_plot(&mut columns[0], "fig4", &analysis.fuselage_trend, p.fuselage_bending_frequency, half);
        columns[1].label("Fig. 5: against Southwell coefficient K");
        sweep_plot(&mut columns[1], "fig5", &analysis.southwell_trend, p.southwell_front, half);
        let trends = &analysis.rotor_speed_trends;
        columns[0].label("Fig. 6: three-mode (dashed) against eight-mode");
        Plot::new("fig6")
            .height(half)
            .x_axis_label("Ω (rad/s)")
            .allow_drag(false)
            .allow_scroll(false)
            .show(&mut columns[0], |plot| {
                let c = &trends.three_mode;
                for i in 0..3 {
                    let eight: PlotPoints = c.rotor_speeds.iter().zip(&c.eight_mode).map(|(w, f)| [*w, f[i]]).collect();
                    let three: PlotPoints = c.rotor_speeds.iter().zip(&c.three_mode).map(|(w, f)| [*w, f[i]]).collect();
                    plot.line(Line::new(format!("8-mode {}", i + 3), eight).color(mode_color(i + 2)));
                    plot.line(Line::new(format!("3-mode {}", i + 3), three).color(mode_color(i + 2)).style(LineStyle::Dashed { length: 5.0 }));
                }
                plot.vline(VLine::new("Ω", p.rotor_speed).stroke(Stroke::new(1.5, Color32::from_rgb(200, 0, 0))));
            });
        let h = &trends.harmonic;
        columns[1].label(format!("Cockpit amplitude at {}P against Ω (case {})", h.harmonic, state.case.name()))
            .on_hover_text("The vibration a designer sees across the rpm range: the response at the blade-passage frequency nΩ");
        Plot::new("blade_passage")
            .height(half)
            .x_axis_label("Ω (rad/s)")
            .y_axis_label("log10 amplitude (in/lb)")
            .allow_drag(false)
            .allow_scroll(false)
            .show(&mut columns[1], |plot| {
                // Log scale: near rest the soft flapping modes make the response huge.
                let points: PlotPoints = h
                    .rotor_speeds
                    .iter()
                    .zip(&h.points)
                    .map(|(w, r)| [*w, r.amplitude.max(1e-12).log10()])
                    .collect();
                plot.line(Line::new("amplitude", points).color(Color32::BLACK).width(2.0));
                plot.vline(VLine::new("Ω", p.rotor_speed).stroke(Stroke::new(1.5, Color32::from_rgb(200, 0, 0))));
            });
    });
}

fn sweep_plot(ui: &mut Ui, id: &str, sweep: &TrackedSweep, current: f64, height: f32) {
    Plot::new(id)
        .height(height)
        .y_axis_label("rad/s")
        .allow_drag(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            for (c, curve) in sweep.curves.iter().enumerate() {
                let points: PlotPoints = sweep
                    .values
                    .iter()
                    .zip(&curve.frequencies)
                    .map(|(x, f)| [*x, *f])
                    .collect();
                plot.line(Line::new(format!("curve {}", c + 1), points).color(mode_color(c)));
            }
            plot.vline(
                VLine::new("current", current)
                    .stroke(Stroke::new(1.5, Color32::from_rgb(200, 0, 0))),
            );
        });
}
