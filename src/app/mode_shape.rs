//! Fig. 3: the selected mode as an animated side view of the helicopter.

use egui::{Color32, Ui};
use egui_plot::{Line, MarkerShape, Plot, Points};

use super::{AppState, Export, ExportButtons, mode_color, region};
use crate::analysis::Analysis;
use crate::solver::Coefficients;
use crate::solver::Helicopter;
use crate::solver::shape::{EnergyShares, energy_shares, mode_shape};

pub fn mode_shape_ui(
    ui: &mut Ui,
    helicopter: &Helicopter,
    analysis: &Analysis,
    state: &mut AppState,
    height: f32,
    exports: &mut Vec<Export>,
) {
    let modes = &analysis.modes.elastic;
    let Some(selected) = modes.get(state.selected_mode) else {
        ui.label("No elastic mode");
        return;
    };
    let omega = analysis.parameters.rotor_speed;
    let buttons = ui
        .horizontal(|ui| {
            ui.label(format!(
                "Mode {} ({:?}) at {}",
                selected.number,
                selected.symmetry,
                state.units.frequency.format(selected.frequency, omega, 2)
            ));
            let buttons = ExportButtons::ui(ui, "the mode shape", false);
            ui.spacing_mut().slider_width = 70.0;
            let play = if state.playing { "Pause" } else { "Play" };
            if ui
                .button(play)
                .on_hover_text("Animate the mode in time")
                .clicked()
            {
                state.playing = !state.playing;
            }
            ui.checkbox(&mut state.superpose, "all modes")
                .on_hover_text("Superpose every mode, each moving at its true relative frequency");
            ui.add(egui::Slider::new(&mut state.amplitude, 5.0..=120.0).text("scale (in)"))
                .on_hover_text("Largest deflection drawn, inches");
            buttons
        })
        .inner;
    let EnergyShares {
        fuselage,
        rotors,
        engine,
    } = energy_shares(helicopter, &selected.coefficients);
    ui.label(format!(
        "kinetic energy: fuselage {:.0} %, rotors {:.0} %, engine {:.0} %",
        100.0 * fuselage,
        100.0 * rotors,
        100.0 * engine
    ))
    .on_hover_text(
        "Share of the mode's kinetic energy in each component (displacement fields of eqs. 3–6)",
    );

    let time = ui.input(|i| i.time);
    if state.playing {
        ui.ctx().request_repaint();
    }
    let drawn: Vec<usize> = if state.superpose {
        (0..modes.len()).collect()
    } else {
        vec![state.selected_mode]
    };
    // One period of the slowest drawn mode takes 2 s; the others keep their true ratios.
    let slowest = drawn
        .iter()
        .filter_map(|&i| modes.get(i))
        .map(|m| m.frequency)
        .fold(f64::INFINITY, f64::min);
    let (_, plot_area) = region(ui, |ui| {
        Plot::new("mode_shape")
            .height(height - 54.0)
            .include_y(-1.3 * state.amplitude)
            .include_y(1.3 * state.amplitude)
            .x_axis_label("σ, rearward from the front rotor disk (in)")
            .y_axis_label("deflection (in)")
            .allow_drag(false)
            .allow_scroll(false)
            .show(ui, |plot| {
                let neutral = mode_shape(helicopter, &Coefficients([0.0; crate::solver::DOF]));
                draw(plot, &neutral, Color32::LIGHT_GRAY, "at rest");
                for &i in &drawn {
                    let Some(mode) = modes.get(i) else { continue };
                    let phase = if state.playing && slowest.is_finite() && slowest > 0.0 {
                        (std::f64::consts::PI * time * mode.frequency / slowest).cos()
                    } else {
                        1.0
                    };
                    let largest = mode
                        .coefficients
                        .0
                        .iter()
                        .fold(0.0_f64, |a, x| a.max(x.abs()));
                    let scale = if largest > 0.0 {
                        state.amplitude * phase / largest
                    } else {
                        0.0
                    };
                    let scaled = Coefficients(mode.coefficients.0.map(|x| x * scale));
                    let shape = mode_shape(helicopter, &scaled);
                    draw(
                        plot,
                        &shape,
                        mode_color(i),
                        &format!("mode {}", mode.number),
                    );
                }
            })
    });
    buttons.queue("tandem-mode-shape", plot_area, String::new, exports);
}

fn draw(
    plot: &mut egui_plot::PlotUi<'_>,
    shape: &crate::solver::shape::ModeShape,
    color: Color32,
    name: &str,
) {
    for part in [&shape.front_blade, &shape.fuselage, &shape.rear_blade] {
        plot.line(
            Line::new(name.to_owned(), part.clone())
                .color(color)
                .width(2.5),
        );
    }
    plot.line(
        Line::new(name.to_owned(), vec![shape.engine_mount, shape.engine])
            .color(color)
            .width(1.0),
    );
    plot.points(
        Points::new(name.to_owned(), vec![shape.engine])
            .shape(MarkerShape::Square)
            .radius(6.0)
            .color(color),
    );
}
