//! Fig. 3: the selected mode as an animated side view of the helicopter.

use egui::{Color32, Ui};
use egui_plot::Plot;
use serde::{Deserialize, Serialize};

mod structural;

use self::structural::{StructuralModes, structural_title};
use crate::analysis::ForcedMotion;
use crate::app::flow::actions::{Action, Motion, StateAction};
use crate::app::io::export::ExportButtons;
use crate::app::panels::machine::{Drawn, REAR_MAST, machine_items, marks_items, shape_items};
use crate::app::panels::{Inputs, View};
use crate::app::shell::layout;
use crate::app::shell::style::{Ink, mode_color};
use crate::solver::shape::{
    Component, EnergyShares, ModeShape, energy_shares, mode_shape, shape_of,
};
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
    /// A natural mode, or the forced motion at the forcing frequency.
    #[serde(default)]
    pub motion: Motion,
    /// Overlay the mode's dominant uncoupled component mode.
    #[serde(default)]
    pub uncoupled: bool,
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

/// Seconds one period of the slowest drawn mode takes when playing.
const PERIOD_SECONDS: f64 = 2.0;

impl Default for ModeShapeView {
    fn default() -> Self {
        Self {
            playing: false,
            amplitude: 40.0,
            superpose: false,
            view: ShapeView::default(),
            motion: Motion::default(),
            uncoupled: false,
        }
    }
}

const UNCOUPLED_HOVER: &str = "Faint: the component the mode is mostly made of, moving alone \
    as it would uncoupled (its coordinates only); the difference from the coupled shape is the \
    coupling";
const FORCED_HOVER: &str = "The cockpit's amplitude per unit force, and the modes carrying most \
    of the motion (|η_r|² M_r): near a natural frequency that mode dominates the shape";
const ENERGY_HOVER: &str =
    "Share of the mode's kinetic energy in each component (displacement fields of eqs. 3–6)";

/// Range of the scale slider, in.
pub const AMPLITUDE_RANGE: (f64, f64) = (5.0, 120.0);

impl ModeShapeView {
    /// Follows an action that concerns this panel (its only other writer is its own `ui`).
    pub fn follow(&mut self, action: &StateAction) {
        match action {
            StateAction::ShowMotion(motion) => self.motion = *motion,
            StateAction::TogglePlay => self.playing = !self.playing,
            // A structural mode picked is to be seen.
            StateAction::SelectStructuralMode(_) => self.motion = Motion::Mode,
            // Picking ω is asking to see the motion there.
            StateAction::SetForcingFrequency(Some(_)) => self.motion = Motion::Forced,
            _ => {}
        }
    }
}

impl View for ModeShapeView {
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        let structural = StructuralModes::chosen(inputs);
        let selected = inputs
            .analysis
            .modes
            .elastic
            .get(inputs.state.selected_mode);
        let title = match (self.motion, &structural, selected) {
            (Motion::Mode, Some((modes, i)), _) => structural_title(inputs, modes, *i),
            (Motion::Mode, None, Some(mode)) => mode_title(inputs, mode),
            (Motion::Mode, None, None) => {
                ui.label("No elastic mode");
                return Vec::new();
            }
            (Motion::Forced, _, _) => forced_title(inputs),
        };
        let chrome = layout::Chrome::of(ui, "mode_shape", inputs.projector, 1);
        let (buttons, again) = chrome.title_ui(ui, ("mode_shape", &title, None), |ui| {
            let buttons = ExportButtons::ui(ui, "mode_shape", "the mode shape", false);
            ui.end_row();
            self.controls_ui(ui);
            let again = self.motion == Motion::Forced
                && inputs.state.forcing_frequency.is_some()
                && ui
                    .button("at blade passage")
                    .on_hover_text("Force at the front rotor's blade-passage frequency again")
                    .clicked();
            (buttons, again)
        });
        let mut actions = Vec::new();
        if again {
            actions.push(Action::State(StateAction::SetForcingFrequency(None)));
        }
        let time = ui.input(|i| i.time);
        let shapes = chrome.notes_ui(ui, |ui| match (self.motion, &structural, selected) {
            (Motion::Mode, Some((modes, i)), _) => {
                self.structural_shapes_ui(ui, inputs, modes, *i, time)
            }
            (Motion::Mode, None, Some(mode)) => self.mode_shapes_ui(ui, inputs, mode, time),
            (Motion::Mode, None, None) => Vec::new(),
            (Motion::Forced, _, _) => self.forced_shapes_ui(ui, inputs, time),
        });
        if self.playing {
            ui.ctx().request_repaint();
        }
        let neutral = mode_shape(inputs.helicopter, &Coefficients([0.0; DOF]));
        let rest = ui.visuals().weak_text_color().gamma_multiply(0.5);
        let (frame, area) = self.plot_ui(ui, &shapes, &neutral, rest);
        layout::record(ui.ctx(), "mode_shape.plot", frame);
        chrome.measured(ui, frame);
        actions.extend(buttons.actions("tandem-mode-shape", area, None));
        actions
    }
}

fn mode_title(inputs: Inputs<'_>, mode: &ElasticMode) -> String {
    let omega = inputs.analysis.parameters.rotor_speed;
    format!(
        "Mode {} ({:?}) at {}",
        mode.number,
        mode.symmetry,
        inputs
            .state
            .units
            .frequency
            .format(mode.frequency, omega, 2)
    )
}

/// "kinetic energy: fuselage 2 %, rotors 96 %, engine 1 %".
fn energy_ui(ui: &mut Ui, shares: EnergyShares) {
    let EnergyShares {
        fuselage,
        rotors,
        engine,
        absorbers,
    } = shares;
    let absorbers = if absorbers > 0.0 {
        format!(", absorbers {:.0} %", 100.0 * absorbers)
    } else {
        String::new()
    };
    let text = format!(
        "kinetic energy: fuselage {:.0} %, rotors {:.0} %, engine {:.0} %{absorbers}",
        100.0 * fuselage,
        100.0 * rotors,
        100.0 * engine
    );
    ui.label(text).on_hover_text(ENERGY_HOVER);
}

fn forced_title(inputs: Inputs<'_>) -> String {
    let omega = inputs.analysis.parameters.rotor_speed;
    let w = inputs.forcing_frequency();
    let per_rev = if omega > 0.0 && inputs.state.forcing_frequency.is_none() {
        format!(" ({}P)", inputs.helicopter.model.rotor.front.blades)
    } else {
        String::new()
    };
    format!(
        "Forced at ω = {}{per_rev}, {}",
        inputs.state.units.frequency.format(w, omega, 2),
        inputs.analysis.settings.response.case_label()
    )
}

impl ModeShapeView {
    /// The selected mode (or all), its energy shares, and the uncoupled overlay.
    fn mode_shapes_ui(
        &self,
        ui: &mut Ui,
        inputs: Inputs<'_>,
        selected: &ElasticMode,
        time: f64,
    ) -> Vec<Drawn> {
        let Inputs {
            analysis,
            helicopter,
            ..
        } = inputs;
        let modes = &analysis.modes.elastic;
        energy_ui(ui, energy_shares(helicopter, &selected.coefficients));
        let component = Component::dominant(helicopter, &selected.coefficients);
        if self.uncoupled && !self.superpose {
            let omega = analysis.parameters.rotor_speed;
            let w = component.frequency(helicopter, &analysis.parameters);
            ui.label(format!(
                "faint: {} alone, uncoupled at {} (coupled {})",
                component.name(),
                inputs.state.units.frequency.format(w, omega, 2),
                inputs
                    .state
                    .units
                    .frequency
                    .format(selected.frequency, omega, 2)
            ))
            .on_hover_text(UNCOUPLED_HOVER);
        }
        if self.playing
            && let Some(slowest) = modes_drawn_slowest(self.superpose, modes, selected)
        {
            slowed_ui(ui, &format!("mode {}", slowest.number), slowest.frequency);
        }
        let drawn: Vec<&ElasticMode> = if self.superpose {
            modes.iter().collect()
        } else {
            vec![selected]
        };
        let mut shapes: Vec<Drawn> = drawn
            .iter()
            .map(|mode| Drawn {
                name: format!("mode {}", mode.number),
                color: mode_color(mode.number),
                shape: mode_shape(helicopter, &self.scaled(mode, &drawn, time)),
                overlay: false,
            })
            .collect();
        if self.uncoupled && !self.superpose {
            let scaled = self.scaled(selected, &drawn, time);
            shapes.push(Drawn {
                name: format!("{} alone", component.name()),
                color: mode_color(selected.number).gamma_multiply(0.45),
                shape: mode_shape(helicopter, &component.part(&scaled)),
                overlay: true,
            });
        }
        shapes
    }

    /// The forced motion Re[q e^{iωt}] of every coordinate, with the modes' shares.
    fn forced_shapes_ui(&self, ui: &mut Ui, inputs: Inputs<'_>, time: f64) -> Vec<Drawn> {
        let helicopter = inputs.helicopter;
        let w = inputs.forcing_frequency();
        if w <= 0.0 {
            ui.label("At rest there is no blade passage: click the response plot to pick ω.");
            return Vec::new();
        }
        let ForcedMotion {
            coordinates: q,
            deflections: [real, imaginary],
            station: cockpit,
            shares,
            ..
        } = match &inputs.at_forcing.motion {
            Some(Ok(motion)) => motion,
            Some(Err(e)) => {
                ui.label(format!("No forced motion: {e}"));
                return Vec::new();
            }
            None => return Vec::new(),
        };
        let leading: Vec<String> = shares
            .iter()
            .take(2)
            .filter(|(_, share)| *share >= 0.05)
            .map(|(number, share)| format!("mode {number} {:.0} %", 100.0 * share))
            .collect();
        ui.label(format!(
            "cockpit {:.3e} in/lb; modal energy: {}",
            cockpit.amplitude,
            leading.join(", ")
        ))
        .on_hover_text(FORCED_HOVER);
        if self.playing {
            slowed_ui(ui, "the forcing", w);
        }
        let phase = if self.playing {
            std::f64::consts::TAU * time / PERIOD_SECONDS
        } else {
            0.0
        };
        let largest = q.iter().fold(0.0_f64, |a, x| a.max(x.norm()));
        let scale = if largest > 0.0 {
            self.amplitude / largest
        } else {
            0.0
        };
        // Re[q e^{iφ}] scaled: Re q cos φ − Im q sin φ.
        let (cos, sin) = (scale * phase.cos(), scale * phase.sin());
        let color = shares
            .first()
            .map_or(Ink::of(ui).strong, |(number, _)| mode_color(*number));
        vec![Drawn {
            name: "forced motion".into(),
            color,
            shape: shape_of(helicopter, &real.combined(cos, imaginary, -sin)),
            overlay: false,
        }]
    }

    /// The plot of the drawn shapes over the machine at rest: its frame inside the axes, and
    /// its region (for a PNG).
    fn plot_ui(
        &self,
        ui: &mut Ui,
        shapes: &[Drawn],
        neutral: &ModeShape,
        rest: Color32,
    ) -> (egui::Rect, egui::Rect) {
        let amplitude = self.amplitude;
        let view = self.view;
        let ink = Ink::of(ui);
        let (plot, area) = layout::region(ui, |ui| {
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
                        for d in shapes {
                            shape_items(plot, &d.shape, d.color, &d.name);
                        }
                    }),
                ShapeView::Machine => plot
                    .data_aspect(1.0)
                    .include_y(-1.2 * amplitude)
                    .include_y(REAR_MAST + 1.2 * amplitude)
                    .x_axis_label("σ, rearward (in)")
                    .show(ui, |plot| {
                        machine_items(plot, neutral, rest, "at rest", ink.width(1.0));
                        for d in shapes {
                            let width = if d.overlay { 0.5 } else { 1.0 };
                            machine_items(plot, &d.shape, d.color, &d.name, ink.width(width));
                        }
                        marks_items(plot, shapes, neutral, ink);
                    }),
            }
        });
        (plot.response.rect, area)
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
        ui.selectable_value(&mut self.motion, Motion::Mode, "mode")
            .on_hover_text("The selected natural mode");
        ui.selectable_value(&mut self.motion, Motion::Forced, "forced")
            .on_hover_text(
                "The forced motion at the forcing frequency (click the response plot to pick \
                 it; the blade passage by default)",
            );
        if self.motion == Motion::Mode {
            ui.checkbox(&mut self.superpose, "all modes")
                .on_hover_text("Superpose every mode, each moving at its true relative frequency");
            let uncoupled = ui
                .checkbox(&mut self.uncoupled, "show uncoupled")
                .on_hover_text(UNCOUPLED_HOVER);
            layout::record(ui.ctx(), "mode_shape.uncoupled", uncoupled.rect);
        }
        let (low, high) = AMPLITUDE_RANGE;
        // A slider is laid out as a row of its own, which does not wrap: make room first.
        if ui.available_size_before_wrap().x < 200.0 {
            ui.end_row();
        }
        ui.add(egui::Slider::new(&mut self.amplitude, low..=high).text("scale (in)"))
            .on_hover_text(
                "Largest deflection drawn, inches: the motion is exaggerated to be seen",
            );
    }

    /// The mode's coefficients scaled so that its largest is the drawn amplitude, times the
    /// animation's phase. One period of the slowest drawn mode takes 2 s; the others keep
    /// their true ratios.
    fn scaled(&self, mode: &ElasticMode, drawn: &[&ElasticMode], time: f64) -> Coefficients {
        let slowest = drawn
            .iter()
            .map(|m| m.frequency)
            .fold(f64::INFINITY, f64::min);
        let largest = mode
            .coefficients
            .0
            .iter()
            .fold(0.0_f64, |a, x| a.max(x.abs()));
        let factor = self.factor(mode.frequency, slowest, largest, time);
        Coefficients(mode.coefficients.0.map(|x| x * factor))
    }

    /// What a mode's coefficients are multiplied by to draw it: its largest (`largest`) at
    /// the drawn amplitude, times the animation's phase at `frequency` (the slowest drawn
    /// taking 2 s a cycle).
    fn factor(&self, frequency: f64, slowest: f64, largest: f64, time: f64) -> f64 {
        let phase = if self.playing && slowest.is_finite() && slowest > 0.0 {
            (std::f64::consts::TAU * time / PERIOD_SECONDS * frequency / slowest).cos()
        } else {
            1.0
        };
        if largest > 0.0 {
            self.amplitude * phase / largest
        } else {
            0.0
        }
    }
}

/// "slowed 31×: mode 5 (14.7 Hz) takes 2 s a cycle".
fn slowed_ui(ui: &mut Ui, what: &str, frequency: f64) {
    let hertz = crate::report::hertz(frequency);
    ui.label(format!(
        "slowed {:.0}×: {what} ({hertz:.2} Hz) takes {PERIOD_SECONDS:.0} s a cycle",
        hertz * PERIOD_SECONDS
    ));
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
