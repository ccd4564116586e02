//! Fig. 3: the selected mode as an animated side view of the helicopter.

use egui::{Color32, Ui};
use egui_plot::{Line, MarkerShape, Plot, PlotUi, Points};
use serde::{Deserialize, Serialize};

use super::export::ExportButtons;
use super::layout;
use super::style::mode_color;
use super::view::{Action, Inputs, View};
use crate::solver::shape::{EnergyShares, ModeShape, energy_shares, mode_shape};
use crate::solver::{Coefficients, DOF, ElasticMode};

/// The mode-shape panel's own state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModeShapeView {
    /// The animation runs.
    pub playing: bool,
    /// Largest deflection drawn, in.
    pub amplitude: f64,
    /// Every mode at once, each at its own frequency.
    pub superpose: bool,
}

impl Default for ModeShapeView {
    fn default() -> Self {
        Self {
            playing: false,
            amplitude: 40.0,
            superpose: false,
        }
    }
}

const ENERGY_HOVER: &str =
    "Share of the mode's kinetic energy in each component (displacement fields of eqs. 3–6)";

/// Range of the scale slider, in.
pub const AMPLITUDE_RANGE: (f64, f64) = (5.0, 120.0);

impl View for ModeShapeView {
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        let Inputs {
            state,
            analysis,
            helicopter,
        } = inputs;
        let modes = &analysis.modes.elastic;
        let Some(selected) = modes.get(state.selected_mode) else {
            ui.label("No elastic mode");
            return Vec::new();
        };
        let omega = analysis.parameters.rotor_speed;
        let buttons = ui
            .horizontal_wrapped(|ui| {
                ui.label(format!(
                    "Mode {} ({:?}) at {}",
                    selected.number,
                    selected.symmetry,
                    state.units.frequency.format(selected.frequency, omega, 2)
                ));
                ExportButtons::ui(ui, "mode_shape", "the mode shape", false)
            })
            .inner;
        ui.horizontal_wrapped(|ui| self.controls_ui(ui));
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
        .on_hover_text(ENERGY_HOVER);
        if self.playing {
            ui.ctx().request_repaint();
        }
        let drawn: Vec<&ElasticMode> = if self.superpose {
            modes.iter().collect()
        } else {
            vec![selected]
        };
        let time = ui.input(|i| i.time);
        let neutral = mode_shape(helicopter, &Coefficients([0.0; DOF]));
        let shapes: Vec<(String, Color32, ModeShape)> = drawn
            .iter()
            .map(|mode| {
                let scaled = self.scaled(mode, &drawn, time);
                (
                    format!("mode {}", mode.number),
                    mode_color(mode.number),
                    mode_shape(helicopter, &scaled),
                )
            })
            .collect();
        let amplitude = self.amplitude;
        let rest = ui.visuals().weak_text_color().gamma_multiply(0.5);
        let (_, area) = layout::region(ui, |ui| {
            Plot::new("mode_shape")
                .include_y(-1.3 * amplitude)
                .include_y(1.3 * amplitude)
                .x_axis_label("σ, rearward from the front rotor disk (in)")
                .y_axis_label("deflection (in)")
                .allow_drag(false)
                .allow_scroll(false)
                .show(ui, |plot| {
                    shape_items(plot, &neutral, rest, "at rest");
                    for (name, color, shape) in &shapes {
                        shape_items(plot, shape, *color, name);
                    }
                })
        });
        layout::record(ui.ctx(), "mode_shape.plot", area);
        buttons.actions("tandem-mode-shape", area, None)
    }
}

impl ModeShapeView {
    fn controls_ui(&mut self, ui: &mut Ui) {
        ui.spacing_mut().slider_width = 70.0;
        let play = if self.playing { "Pause" } else { "Play" };
        if ui
            .button(play)
            .on_hover_text("Animate the mode in time")
            .clicked()
        {
            self.playing = !self.playing;
        }
        ui.checkbox(&mut self.superpose, "all modes")
            .on_hover_text("Superpose every mode, each moving at its true relative frequency");
        let (low, high) = AMPLITUDE_RANGE;
        ui.add(egui::Slider::new(&mut self.amplitude, low..=high).text("scale (in)"))
            .on_hover_text("Largest deflection drawn, inches");
    }

    /// The mode's coefficients scaled so that its largest is the drawn amplitude, times the
    /// animation's phase. One period of the slowest drawn mode takes 2 s; the others keep
    /// their true ratios.
    fn scaled(&self, mode: &ElasticMode, drawn: &[&ElasticMode], time: f64) -> Coefficients {
        let slowest = drawn
            .iter()
            .map(|m| m.frequency)
            .fold(f64::INFINITY, f64::min);
        let phase = if self.playing && slowest.is_finite() && slowest > 0.0 {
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
            self.amplitude * phase / largest
        } else {
            0.0
        };
        Coefficients(mode.coefficients.0.map(|x| x * scale))
    }
}

/// The lines of one deflected shape: blades and fuselage, the engine on its mount.
fn shape_items(plot: &mut PlotUi<'_>, shape: &ModeShape, color: Color32, name: &str) {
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
