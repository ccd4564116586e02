//! Pinned designs: "Pin this design" keeps the current design's curves, drawn faint behind
//! today's on the Campbell diagram, the response and the trends, and its frequencies beside
//! today's in the mode list with the change in %, so a class sees what a change did. Each pin
//! is labelled with what differs from the current design. At most [`MAX_PINS`].

use egui::Color32;

use crate::analysis::{Analysis, ModeSummary, Outputs};
use crate::app::shell::style::{Ink, ghost_name};
use crate::model::ModelFile;
use crate::solver::Parameters;
use crate::units::Units;

/// The most pins at once.
pub const MAX_PINS: usize = 3;

/// A design kept to compare with: its sliders, its model and what the analysis made of them.
#[derive(Debug, Clone)]
pub struct Pin {
    /// Its number, from 1 (kept when an earlier pin goes).
    pub number: usize,
    pub parameters: Parameters,
    pub model: ModelFile,
    pub outputs: Box<Outputs>,
    pub modes: Vec<ModeSummary>,
}

impl Pin {
    /// The design `analysis` was made of, on `model`, as pin `number`.
    pub fn of(analysis: &Analysis, model: &ModelFile, number: usize) -> Self {
        Self {
            number,
            parameters: analysis.parameters,
            model: model.clone(),
            outputs: Box::new(analysis.outputs.clone()),
            modes: analysis.shown_modes(),
        }
    }

    /// "pin 1: ω_f1 89.2 (now 110), 0 absorbers (now 1)": what differs from the design
    /// `(parameters, model)`, or "as now".
    pub fn label(&self, parameters: &Parameters, model: &ModelFile, units: Units) -> String {
        let (then, now) = (&self.parameters, parameters);
        let speed = units.rotor_speed;
        let mut differs = Vec::new();
        let mut compare = |name: &str, a: f64, b: f64, digits: usize| {
            if (a - b).abs() > 1e-9 * a.abs().max(b.abs()).max(1.0) {
                differs.push(format!("{name} {a:.digits$} (now {b:.digits$})"));
            }
        };
        compare(
            &format!("Ω [{}]", speed.symbol()),
            then.rotor_speed * speed.scale(),
            now.rotor_speed * speed.scale(),
            1,
        );
        compare(
            "ω_f1",
            then.fuselage_bending_frequency,
            now.fuselage_bending_frequency,
            1,
        );
        compare("K", then.southwell_front, now.southwell_front, 2);
        compare("g_h", then.structural_damping, now.structural_damping, 3);
        if self.model.absorbers.len() != model.absorbers.len() {
            differs.push(format!(
                "{} absorbers (now {})",
                self.model.absorbers.len(),
                model.absorbers.len()
            ));
        } else if self.model != *model {
            differs.push("another model".into());
        }
        if differs.is_empty() {
            format!("pin {}: as now", self.number)
        } else {
            format!("pin {}: {}", self.number, differs.join(", "))
        }
    }

    /// The pin's frequency of mode `number`, if it has that mode.
    pub fn frequency(&self, number: usize) -> Option<f64> {
        self.modes
            .iter()
            .find(|m| m.number == number)
            .map(|m| m.frequency)
    }
}

/// The colour of the `k`-th pin (from 0): faint, none a mode's.
pub fn pin_colour(k: usize) -> Color32 {
    const COLOURS: [Color32; MAX_PINS] = [
        Color32::from_rgb(150, 100, 40),
        Color32::from_rgb(130, 80, 160),
        Color32::from_rgb(60, 130, 130),
    ];
    COLOURS[k % MAX_PINS].gamma_multiply(0.75)
}

/// Outputs drawn faint behind the shown ones.
pub struct Faint<'a> {
    pub name: String,
    pub colour: Color32,
    /// Pins are dashed, the paper model's ghost solid.
    pub dashed: bool,
    pub outputs: &'a Outputs,
}

/// The paper model's ghost (with a synthesis shown) and each pin, in that order.
pub fn faint_layers<'a>(analysis: &'a Analysis, pins: &'a [Pin], ink: Ink) -> Vec<Faint<'a>> {
    let ghost = analysis.ghost.as_deref().map(|outputs| Faint {
        name: ghost_name(analysis).to_owned(),
        colour: ink.ghost(),
        dashed: false,
        outputs,
    });
    let pinned = pins.iter().enumerate().map(|(k, pin)| Faint {
        name: format!("pin {}", pin.number),
        colour: pin_colour(k),
        dashed: true,
        outputs: &pin.outputs,
    });
    ghost.into_iter().chain(pinned).collect()
}

/// The layer's entry in a plot's key.
pub fn faint_sample(faint: &Faint<'_>) -> (crate::app::shell::style::Sample, String) {
    let sample = crate::app::shell::style::Sample::Line {
        color: faint.colour,
        width: 1.5,
        dashed: faint.dashed,
    };
    (sample, faint.name.clone())
}

/// The faint line style of a layer.
pub fn faint_style(faint: &Faint<'_>) -> egui_plot::LineStyle {
    if faint.dashed {
        egui_plot::LineStyle::dashed_loose()
    } else {
        egui_plot::LineStyle::Solid
    }
}

/// Beside a mode of the mode list: each pin's frequency of it and the change to now, in %.
pub fn mode_changes(pins: &[Pin], mode: &ModeSummary) -> Option<String> {
    let changes: Vec<String> = pins
        .iter()
        .filter_map(|pin| {
            let then = pin.frequency(mode.number)?;
            let change = 100.0 * (mode.frequency / then - 1.0);
            Some(format!("pin {}: {then:.2}, {change:+.1} %", pin.number))
        })
        .collect();
    (!changes.is_empty()).then(|| changes.join("; "))
}
