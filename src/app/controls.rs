//! The controls: sliders with numeric entry, load case, method, preset, reset; the mode list.

use egui::{RichText, Slider, Ui};

use super::{AppState, mode_label};
use crate::analysis::Analysis;
use crate::presets;
use crate::report::{hertz, rpm};
use crate::solver::response::{LoadCase, Method};

/// What the controls ask of the app beyond editing the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    None,
    SelectPreset(usize),
    Reset,
}

/// Labels of the sliders (the tests find the sliders by them).
pub const ROTOR_SPEED: &str = "Rotor speed Ω";
pub const FUSELAGE_FREQUENCY: &str = "Fuselage ω_f1";
pub const SOUTHWELL: &str = "Southwell K";
pub const DAMPING: &str = "Damping g_h";

pub fn controls_ui(
    ui: &mut Ui,
    state: &mut AppState,
    analysis: Option<&Analysis>,
    error: Option<&str>,
    recompute_ms: f64,
) -> Action {
    let mut action = Action::None;
    ui.heading("Tandem");
    ui.label("Coupled vibrations of a tandem helicopter (NACA TN 3849)");
    ui.separator();

    ui.spacing_mut().slider_width = 130.0;
    let p = &mut state.parameters;
    ui.add(
        Slider::new(&mut p.rotor_speed, 0.0..=40.0)
            .text(ROTOR_SPEED)
            .step_by(0.1),
    )
    .on_hover_text("Ω: rotor speed, rad/s. The paper's operating speed is 30 rad/s. Drag the cursor on the Campbell diagram too.");
    ui.label(format!(
        "   = {:.1} rpm = {:.3} Hz",
        rpm(p.rotor_speed),
        hertz(p.rotor_speed)
    ));
    ui.add(
        Slider::new(&mut p.fuselage_bending_frequency, 40.0..=160.0)
            .text(FUSELAGE_FREQUENCY)
            .step_by(0.1),
    )
    .on_hover_text("ω_f,1: first free-free bending frequency of the uncoupled fuselage, rad/s (Table I: 89.2). Fig. 4 sweeps it.");
    let mut southwell = p.southwell_front;
    if ui
        .add(
            Slider::new(&mut southwell, 0.0..=12.0)
                .text(SOUTHWELL)
                .step_by(0.05),
        )
        .on_hover_text("K_F,1 = K_R,1: Southwell coefficient of the blades' first bending mode, both rotors (Table I: 6.2). Rotating blade frequency √(ω_1² + K Ω²). Fig. 5 sweeps it.")
        .changed()
    {
        *p = p.with_southwell(southwell);
    }
    ui.add(
        Slider::new(&mut p.structural_damping, 0.0..=0.5)
            .text(DAMPING)
            .step_by(0.005),
    )
    .on_hover_text("g_h: structural damping, multiplying the whole stiffness K(1 + i g). The paper's response curves use 0.1.");
    ui.separator();

    ui.label("Load case (unit force)")
        .on_hover_text("Where the oscillating force acts; the response is read at the cockpit (front-hub station, s/l = 0).");
    ui.horizontal_wrapped(|ui| {
        for case in LoadCase::ALL {
            ui.radio_value(&mut state.case, case, case.name())
                .on_hover_text(case.description());
        }
    });
    ui.label("Response method");
    ui.radio_value(&mut state.method, Method::Paper, "paper: elastic modes")
        .on_hover_text("The paper's modal sum over the six elastic modes (eqs. 22–28)");
    ui.radio_value(
        &mut state.method,
        Method::Full,
        "full: with rigid-body motion",
    )
    .on_hover_text("All eight modes: the free helicopter's rigid translation and pitch included");
    ui.separator();

    egui::ComboBox::from_label("Preset")
        .selected_text(presets::ALL.get(state.preset).map_or("", |p| p.name))
        .show_ui(ui, |ui| {
            for (i, preset) in presets::ALL.iter().enumerate() {
                if ui
                    .selectable_label(state.preset == i, preset.name)
                    .on_hover_text(preset.description)
                    .clicked()
                {
                    action = Action::SelectPreset(i);
                }
            }
        })
        .response
        .on_hover_text("tn3849: Table I as printed. tn3849-authors: with l_cg/l = 0.465, k/l = 0.575, closer to the printed matrices.");
    if ui
        .button("Reset")
        .on_hover_text("Back to the preset's own values at Ω = 30 rad/s")
        .clicked()
    {
        action = Action::Reset;
    }
    ui.separator();

    if let Some(message) = error {
        ui.label(
            RichText::new(format!("Not updated: {message}")).color(ui.visuals().error_fg_color),
        );
    }
    if let Some(analysis) = analysis {
        ui.label(RichText::new("Natural modes").strong())
            .on_hover_text("Coupled elastic modes at the current Ω; click one to show its shape");
        let omega = analysis.parameters.rotor_speed;
        for (i, mode) in analysis.modes.elastic.iter().enumerate() {
            if ui
                .selectable_label(state.selected_mode == i, mode_label(mode, omega))
                .clicked()
            {
                state.selected_mode = i;
            }
        }
        ui.label(format!(
            "{} zero-frequency modes (rigid body{})",
            analysis.modes.rigid_body_count(),
            if analysis.modes.rigid_body_count() > 2 {
                ", flapping at rest"
            } else {
                ""
            }
        ));
        if let Some(margins) = &analysis.margins
            && let Some(worst) = margins
                .modes
                .iter()
                .min_by(|a, b| a.smallest_margin.total_cmp(&b.smallest_margin))
        {
            ui.label(format!(
                "Smallest resonance margin within ±5 % of Ω: mode {} to {}P, {:.1} %",
                worst.number, worst.closest_harmonic, worst.smallest_margin
            ))
            .on_hover_text("The paper's design rule: natural frequencies away from integral multiples of the rotor speed");
        }
    }
    ui.label(RichText::new(format!("recompute {recompute_ms:.2} ms")).weak());
    action
}
