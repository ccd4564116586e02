//! The mode-shape panel's coupled modes of a synthesis: the Structure tab's chosen one (the
//! blades exact) or the mode of the synthesis the plots show (the N-mode model, or the given
//! modes with absorbers).

use egui::Ui;

use super::{ModeShapeView, UNCOUPLED_HOVER, energy_ui, slowed_ui};
use crate::analysis::{Model, Shown};
use crate::app::panels::Inputs;
use crate::app::panels::machine::Drawn;
use crate::app::shell::style::mode_color;
use crate::solver::Condition;
use crate::solver::shape::{energy_shares_of, shape_of};
use crate::solver::synthesis::{Synthesis, SynthesisMode};

/// An N-mode model's coupled modes at Ω, and how the title names them.
pub(super) struct StructuralModes<'a> {
    synthesis: &'a Synthesis,
    modes: &'a [SynthesisMode],
    /// "N = 3 per component" and, for the Structure tab's, "exact blades".
    what: String,
}

impl<'a> StructuralModes<'a> {
    /// The Structure tab's chosen mode (the blades recomputed at Ω), or else the mode of the
    /// N-mode model the plots show, if either.
    pub(super) fn chosen(inputs: Inputs<'a>) -> Option<(Self, usize)> {
        let analysis = inputs.analysis;
        let tab = inputs.state.structural_mode.and_then(|i| {
            let coupled = analysis.structure.as_ref()?.coupled.as_ref()?;
            let modes = Self {
                synthesis: &coupled.synthesis,
                modes: &coupled.modes.elastic,
                what: format!("N = {} per component, exact blades", coupled.bending_modes),
            };
            Some((modes, i))
        });
        let shown = || match analysis.model() {
            Model::Synthesis {
                synthesis, modes, ..
            } => Some((
                Self {
                    synthesis,
                    modes: &modes.elastic,
                    what: match analysis.shown {
                        Shown::Structure(n) => format!("N = {n} per component"),
                        _ => "with the absorbers".into(),
                    },
                },
                inputs.state.selected_mode,
            )),
            Model::Given(_) => None,
        };
        tab.or_else(shown)
            .filter(|(modes, i)| *i < modes.modes.len())
    }
}

pub(super) fn structural_title(
    inputs: Inputs<'_>,
    modes: &StructuralModes<'_>,
    index: usize,
) -> String {
    let omega = inputs.analysis.parameters.rotor_speed;
    let Some(mode) = modes.modes.get(index) else {
        return String::new();
    };
    format!(
        "Mode {} ({:?}) at {}, {}",
        Condition::of(omega).first_mode_number() + index,
        mode.symmetry,
        inputs
            .state
            .units
            .frequency
            .format(mode.frequency, omega, 2),
        modes.what
    )
}

impl ModeShapeView {
    /// The chosen coupled mode of the N-mode synthesis (or all of them), drawn from its
    /// deflection fields, and its energy shares.
    pub(super) fn structural_shapes_ui(
        &self,
        ui: &mut Ui,
        inputs: Inputs<'_>,
        structural: &StructuralModes<'_>,
        index: usize,
        time: f64,
    ) -> Vec<Drawn> {
        let helicopter = inputs.helicopter;
        let (synthesis, modes) = (structural.synthesis, structural.modes);
        let first = Condition::of(inputs.analysis.parameters.rotor_speed).first_mode_number();
        let drawn: Vec<(usize, &SynthesisMode)> = if self.superpose {
            modes.iter().enumerate().collect()
        } else {
            modes.get(index).map(|m| (index, m)).into_iter().collect()
        };
        if let Some(selected) = modes.get(index) {
            energy_ui(
                ui,
                energy_shares_of(helicopter, &synthesis.deflections(&selected.coefficients)),
            );
            let (name, what) = synthesis.layout().name(selected.dominant);
            ui.label(format!("mostly {name}: {what}"));
        }
        let omega = inputs.analysis.parameters.rotor_speed;
        let uncoupled = modes
            .get(index)
            .filter(|_| self.uncoupled && !self.superpose)
            .map(|selected| {
                let alone = synthesis.uncoupled(&selected.coefficients, omega);
                let unit = inputs.state.units.frequency;
                ui.label(format!(
                    "faint: {} alone, uncoupled at {} (coupled {})",
                    alone.name(),
                    unit.format(alone.frequency, omega, 2),
                    unit.format(selected.frequency, omega, 2)
                ))
                .on_hover_text(UNCOUPLED_HOVER);
                alone
            });
        let slowest = drawn
            .iter()
            .map(|(_, m)| m.frequency)
            .fold(f64::INFINITY, f64::min);
        if self.playing
            && let Some((i, m)) = drawn.first()
        {
            slowed_ui(ui, &format!("mode {}", first + i), m.frequency);
        }
        let mut shapes = Vec::new();
        for &(i, mode) in &drawn {
            let largest = mode
                .coefficients
                .iter()
                .fold(0.0_f64, |a, x| a.max(x.abs()));
            let factor = self.factor(mode.frequency, slowest, largest, time);
            let q: Vec<f64> = mode.coefficients.iter().map(|x| x * factor).collect();
            if let Some(alone) = &uncoupled {
                shapes.push(Drawn {
                    name: format!("{} alone", alone.name()),
                    color: mode_color(first + i).gamma_multiply(0.45),
                    shape: shape_of(helicopter, &synthesis.deflections(&alone.part(&q))),
                    overlay: true,
                });
            }
            shapes.push(Drawn {
                name: format!("mode {}", first + i),
                color: mode_color(first + i),
                shape: shape_of(helicopter, &synthesis.deflections(&q)),
                overlay: false,
            });
        }
        shapes
    }
}
