//! Fig. 3: the selected mode as an animated side view of the helicopter.

use egui::{Color32, Ui};
use egui_plot::{Line, MarkerShape, Plot, PlotPoint, PlotUi, Points, Text};
use serde::{Deserialize, Serialize};

use super::export::ExportButtons;
use super::layout;
use super::style::{Ink, mode_color};
use super::view::{Action, Inputs, View};
use crate::solver::shape::{EnergyShares, ModeShape, energy_shares, fuselage_nodes, mode_shape};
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
    /// The machine seen from the side, or the paper's unfolded σ-line.
    pub view: ShapeView,
}

/// How the mode is drawn.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ShapeView {
    /// The helicopter: the fuselage beam between the hubs, each rotor's two blades on its mast,
    /// the engine on its spring, the cockpit.
    #[default]
    Machine,
    /// As in fig. 3: front blade, fuselage, rear blade unfolded along σ.
    Sigma,
}

/// Heights at rest of the machine view, in: the masts (the rear rotor higher, as on tandem
/// helicopters, so that the overlapping discs clear) and the engine above its mount.
const FRONT_MAST: f64 = 40.0;
const REAR_MAST: f64 = 80.0;
const ENGINE_HEIGHT: f64 = 30.0;

/// Seconds one period of the slowest drawn mode takes when playing.
const PERIOD_SECONDS: f64 = 2.0;

impl Default for ModeShapeView {
    fn default() -> Self {
        Self {
            playing: false,
            amplitude: 40.0,
            superpose: false,
            view: ShapeView::default(),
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
            if let Some(slowest) = modes_drawn_slowest(self.superpose, modes, selected) {
                let hertz = crate::report::hertz(slowest.frequency);
                ui.label(format!(
                    "slowed {:.0}×: mode {} ({hertz:.2} Hz) takes {PERIOD_SECONDS:.0} s a cycle",
                    hertz * PERIOD_SECONDS,
                    slowest.number
                ));
            }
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
        let rest = ui.visuals().weak_text_color().gamma_multiply(0.5);
        let area = self.plot_ui(ui, &shapes, &neutral, rest);
        layout::record(ui.ctx(), "mode_shape.plot", area);
        buttons.actions("tandem-mode-shape", area, None)
    }
}

impl ModeShapeView {
    /// The plot of the drawn shapes over the machine at rest; its region (for a PNG).
    fn plot_ui(
        &self,
        ui: &mut Ui,
        shapes: &[(String, Color32, ModeShape)],
        neutral: &ModeShape,
        rest: Color32,
    ) -> egui::Rect {
        let amplitude = self.amplitude;
        let view = self.view;
        let ink = Ink::of(ui.visuals());
        let (_, area) = layout::region(ui, |ui| {
            let plot = Plot::new("mode_shape")
                .y_axis_label("deflection (in)")
                .allow_drag(false)
                .allow_scroll(false);
            match view {
                ShapeView::Sigma => plot
                    .include_y(-1.3 * amplitude)
                    .include_y(1.3 * amplitude)
                    .x_axis_label("σ, rearward from the front rotor disk (in)")
                    .show(ui, |plot| {
                        shape_items(plot, neutral, rest, "at rest");
                        for (name, color, shape) in shapes {
                            shape_items(plot, shape, *color, name);
                        }
                    }),
                ShapeView::Machine => plot
                    .data_aspect(1.0)
                    .include_y(-1.2 * amplitude)
                    .include_y(REAR_MAST + 1.2 * amplitude)
                    .x_axis_label("σ (in), rearward; deflections exaggerated")
                    .show(ui, |plot| {
                        machine_items(plot, neutral, rest, "at rest");
                        for (name, color, shape) in shapes {
                            machine_items(plot, shape, *color, name);
                        }
                        marks_items(plot, shapes, neutral, ink);
                    }),
            }
        });
        area
    }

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
        ui.selectable_value(&mut self.view, ShapeView::Machine, "machine")
            .on_hover_text("The helicopter seen from the side");
        ui.selectable_value(&mut self.view, ShapeView::Sigma, "as in fig. 3")
            .on_hover_text("The paper's unfolded line: front blade, fuselage, rear blade along σ");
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
            (std::f64::consts::TAU * time / PERIOD_SECONDS * mode.frequency / slowest).cos()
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

/// The slowest mode drawn: the selected one, or with every mode superposed the lowest.
fn modes_drawn_slowest<'a>(
    superpose: bool,
    modes: &'a [ElasticMode],
    selected: &'a ElasticMode,
) -> Option<&'a ElasticMode> {
    if superpose {
        modes.first()
    } else {
        Some(selected)
    }
}

/// The machine from the side, deflected by `shape` (σ-line data, see
/// [`crate::solver::shape`]): the fuselage beam; each rotor's mast on its hub and its two
/// blades seen edge-on, both halves of the disc deflecting alike (all blades move together);
/// the engine as a block on a spring above its mount.
fn machine_items(plot: &mut PlotUi<'_>, shape: &ModeShape, color: Color32, name: &str) {
    let line = |plot: &mut PlotUi<'_>, points: Vec<[f64; 2]>, width: f32| {
        plot.line(Line::new(name.to_owned(), points).color(color).width(width));
    };
    line(plot, shape.fuselage.clone(), 5.0);
    // The front blade runs tip to hinge, the rear one hinge to tip.
    let rotors = [
        (
            shape.front_blade.last().copied(),
            &shape.front_blade,
            FRONT_MAST,
        ),
        (
            shape.rear_blade.first().copied(),
            &shape.rear_blade,
            REAR_MAST,
        ),
    ];
    for (hub, blade, mast) in rotors {
        let Some([hub_sigma, hub_deflection]) = hub else {
            continue;
        };
        line(
            plot,
            vec![
                [hub_sigma, hub_deflection],
                [hub_sigma, hub_deflection + mast],
            ],
            3.0,
        );
        let half: Vec<[f64; 2]> = blade.iter().map(|&[s, w]| [s, w + mast]).collect();
        let other: Vec<[f64; 2]> = half
            .iter()
            .map(|&[s, w]| [2.0 * hub_sigma - s, w])
            .collect();
        line(plot, half, 2.0);
        line(plot, other, 2.0);
    }
    let [sigma, mount] = shape.engine_mount;
    let top = shape.engine[1] + ENGINE_HEIGHT;
    let spring: Vec<[f64; 2]> = (0..=8)
        .map(|i| {
            let t = f64::from(i) / 8.0;
            let wiggle = match i % 4 {
                1 => 6.0,
                3 => -6.0,
                _ => 0.0,
            };
            [sigma + wiggle, mount + t * (top - mount)]
        })
        .collect();
    line(plot, spring, 1.0);
    plot.points(
        Points::new(name.to_owned(), vec![[sigma, top]])
            .shape(MarkerShape::Square)
            .radius(8.0)
            .color(color),
    );
}

/// The cockpit (at the front hub, where the response is read) and the nodes of each drawn
/// fuselage line.
fn marks_items(
    plot: &mut PlotUi<'_>,
    shapes: &[(String, Color32, ModeShape)],
    rest: &ModeShape,
    ink: Ink,
) {
    if let Some(&[sigma, _]) = rest.fuselage.first() {
        plot.points(
            Points::new("cockpit", vec![[sigma, -12.0]])
                .shape(MarkerShape::Up)
                .radius(6.0)
                .color(ink.strong),
        );
        plot.text(Text::new("", PlotPoint::new(sigma, -24.0), "cockpit"));
    }
    let nodes: Vec<[f64; 2]> = shapes
        .iter()
        .flat_map(|(_, _, shape)| fuselage_nodes(shape))
        .map(|sigma| [sigma, 0.0])
        .collect();
    plot.points(
        Points::new("fuselage nodes", nodes)
            .shape(MarkerShape::Circle)
            .radius(4.0)
            .filled(false)
            .color(ink.strong),
    );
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
