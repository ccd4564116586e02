//! The "Absorbers" control (PHYSICS.md §21): each absorber's station, mass (as a share of the
//! helicopter's), frequency and damping ratio, tuned to the blade passage or to Den Hartog's
//! equal peaks against the mode nearest it, and its stroke at the forcing frequency. It edits
//! the model's `[[absorber]]` list, as the data editor does.

use egui::{RichText, Ui};

use crate::app::controls::named_field_ui;
use crate::app::flow::actions::{Action, StateAction};
use crate::app::panels::Inputs;
use crate::app::shell::layout;
use crate::model::{Absorber, MAX_ABSORBERS};

/// The fields' names (the tests and `#layout` find them by these, with the absorber's number).
pub const STATION: &str = "station s/l";
pub const MASS: &str = "mass % of the helicopter";
pub const FREQUENCY: &str = "frequency ω_a";
pub const DAMPING_RATIO: &str = "damping ratio ζ";
pub const ADD: &str = "Add an absorber";
pub const OPTIMAL: &str = "Optimal (equal peaks)";

const ABSORBER_HOVER: &str = "A tuned absorber: a mass on a spring and a dashpot at a \
    fuselage station, adding its stroke z as a coordinate to every plot (the helicopter \
    without it drawn faint). Its spring is free of g_h; its dashpot has the damping ratio ζ.";
const MASS_HOVER: &str = "The absorber's mass as a percentage of the whole helicopter's \
    (fuselage, engine and both rotors)";
const TUNE_HOVER: &str = "Put the absorber's frequency at the blade passage p Ω of the \
    current rotor speed (undamped, it then holds its own station still there)";
const OPTIMAL_HOVER: &str = "Den Hartog's equal-peak tuning against the paper model's mode \
    nearest the blade passage (without absorbers): ω_a = ω_r / (1 + μ), ζ = √(3μ / (8(1 + \
    μ)³)), μ = m_a over the mode's modal mass at the station, M_r / φ_r(s)²";
const STROKE_HOVER: &str = "The absorber's stroke, its motion relative to the fuselage, per \
    unit hub force at the forcing frequency: a real absorber needs this rattle space";

/// The list of absorbers and their controls, in a collapsible section.
pub fn absorbers_ui(ui: &mut Ui, inputs: Inputs<'_>, actions: &mut Vec<Action>) {
    let absorbers = &inputs.state.model.absorbers;
    let title = match absorbers.len() {
        0 => "Absorbers (none)".to_owned(),
        n => format!("Absorbers ({n})"),
    };
    let mut model = inputs.state.model.clone();
    egui::CollapsingHeader::new(title)
        .id_salt("absorbers")
        .show(ui, |ui| {
            ui.label(RichText::new("A mass on a spring at a fuselage station").weak())
                .on_hover_text(ABSORBER_HOVER);
            let mut removed = None;
            for (k, absorber) in model.absorbers.iter_mut().enumerate() {
                if absorber_ui(ui, inputs, k, absorber) {
                    removed = Some(k);
                }
            }
            if let Some(k) = removed {
                model.absorbers.remove(k);
            }
            if model.absorbers.len() < MAX_ABSORBERS {
                let add = ui.button(ADD).on_hover_text(ABSORBER_HOVER);
                layout::record(ui.ctx(), ADD, add.rect);
                if add.clicked() {
                    model.absorbers.push(new_absorber(inputs));
                }
            }
        });
    if model != inputs.state.model {
        actions.push(Action::State(StateAction::EditModel(Box::new(model))));
    }
}

/// The whole helicopter's mass (M's rigid-translation entry), lb-sec²/in.
fn helicopter_mass(inputs: Inputs<'_>) -> f64 {
    inputs.helicopter.mass[(0, 0)]
}

/// The blade passage p Ω of the front rotor, rad/s.
fn blade_passage(inputs: Inputs<'_>) -> f64 {
    f64::from(inputs.helicopter.model.rotor.front.blades) * inputs.analysis.parameters.rotor_speed
}

/// A new absorber: at the cockpit, 1 % of the helicopter's mass, tuned to the blade passage
/// (or 90 rad/s at rest), undamped.
fn new_absorber(inputs: Inputs<'_>) -> Absorber {
    let passage = blade_passage(inputs);
    Absorber {
        s_over_l: 0.0,
        mass: 0.01 * helicopter_mass(inputs),
        frequency: if passage > 0.0 { passage } else { 90.0 },
        damping_ratio: 0.0,
    }
}

/// One absorber's fields and buttons; true if "Remove" was clicked.
fn absorber_ui(ui: &mut Ui, inputs: Inputs<'_>, k: usize, absorber: &mut Absorber) -> bool {
    let number = k + 1;
    let total = helicopter_mass(inputs);
    ui.separator();
    ui.label(RichText::new(format!("Absorber {number}")).strong());
    fields_ui(ui, k, absorber, total);
    let blades = inputs.helicopter.model.rotor.front.blades;
    let passage = blade_passage(inputs);
    let tuning = inputs.at_forcing.tunings.get(k).copied().flatten();
    let mut removed = false;
    ui.horizontal_wrapped(|ui| {
        let tune = ui.add_enabled(
            passage > 0.0,
            egui::Button::new(format!("Tune to {blades}P")),
        );
        layout::record(ui.ctx(), &format!("Absorber {number} tune"), tune.rect);
        if tune.on_hover_text(TUNE_HOVER).clicked() {
            absorber.frequency = passage;
        }
        let optimal = ui.add_enabled(tuning.is_some(), egui::Button::new(OPTIMAL));
        layout::record(
            ui.ctx(),
            &format!("Absorber {number} optimal"),
            optimal.rect,
        );
        if optimal.on_hover_text(OPTIMAL_HOVER).clicked()
            && let Some(t) = tuning
        {
            absorber.frequency = t.frequency;
            absorber.damping_ratio = t.damping_ratio;
        }
        if ui.button("Remove").clicked() {
            removed = true;
        }
    });
    if let Some(t) = tuning {
        ui.label(
            RichText::new(format!(
                "against mode {} ({:.1} rad/s): modal mass {:.3} lb-sec²/in here, μ = {:.3}",
                t.mode, t.natural, t.modal_mass, t.mass_ratio
            ))
            .weak(),
        )
        .on_hover_text(OPTIMAL_HOVER);
    }
    stroke_ui(ui, inputs, k);
    removed
}

/// An absorber's four fields, named "Absorber k station s/l" and so on; its mass typed as a
/// percentage of the helicopter's `total`.
fn fields_ui(ui: &mut Ui, k: usize, absorber: &mut Absorber, total: f64) {
    let number = k + 1;
    let name = |field: &str| format!("Absorber {number} {field}");
    egui::Grid::new(("absorber", k))
        .num_columns(2)
        .show(ui, |ui| {
            ui.label(STATION);
            named_field_ui(
                ui,
                &name(STATION),
                &mut absorber.s_over_l,
                |d| d.range(0.0..=1.0).speed(0.01),
                ABSORBER_HOVER,
            );
            ui.end_row();
            ui.label(MASS);
            let mut percent = 100.0 * absorber.mass / total;
            let before = percent;
            named_field_ui(
                ui,
                &name(MASS),
                &mut percent,
                |d| d.range(0.001..=100.0).speed(0.02).suffix(" %"),
                MASS_HOVER,
            );
            if percent != before {
                absorber.mass = percent / 100.0 * total;
            }
            ui.end_row();
            ui.label(FREQUENCY);
            named_field_ui(
                ui,
                &name(FREQUENCY),
                &mut absorber.frequency,
                |d| d.range(0.1..=10_000.0).speed(0.2).suffix(" rad/s"),
                ABSORBER_HOVER,
            );
            ui.end_row();
            ui.label(DAMPING_RATIO);
            named_field_ui(
                ui,
                &name(DAMPING_RATIO),
                &mut absorber.damping_ratio,
                |d| d.range(0.0..=10.0).speed(0.005),
                ABSORBER_HOVER,
            );
            ui.end_row();
        });
}

/// The absorber's stroke per unit force at the forcing frequency, from the shown model's
/// forced motion (once the edited absorbers are the solved ones).
fn stroke_ui(ui: &mut Ui, inputs: Inputs<'_>, k: usize) {
    let w = inputs.forcing_frequency();
    let solved = &inputs.helicopter.model.absorbers;
    if w <= 0.0 || solved.get(k) != inputs.state.model.absorbers.get(k) {
        return;
    }
    let motion = match &inputs.at_forcing.motion {
        None => return,
        Some(Ok(motion)) => motion,
        Some(Err(e)) => {
            ui.label(RichText::new(format!("stroke not computed: {e}")).weak());
            return;
        }
    };
    let Some(stroke) = motion.coordinates.get(motion.layout.absorber(k)) else {
        return;
    };
    if motion.layout.absorbers <= k {
        return;
    }
    ui.label(format!(
        "stroke at ω = {w:.1} rad/s: {:.3e} in per lb (cockpit {:.3e})",
        stroke.norm(),
        motion.station.amplitude
    ))
    .on_hover_text(STROKE_HOVER);
}
