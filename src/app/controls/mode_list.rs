//! The controls' list of the shown model's natural modes (click one to draw it), each pin's
//! frequency of it with the change, the smallest resonance margin, and the pins.

use egui::{RichText, Ui};

use crate::analysis::Analysis;
use crate::app::flow::actions::{Action, StateAction};
use crate::app::flow::pins::{MAX_PINS, Pin, mode_changes, pin_colour};
use crate::app::flow::state::AppState;
use crate::app::shell::readout::mode_label;
use crate::app::shell::style::mode_color;

/// The label of the button that pins (the tests find it by it).
pub const PIN: &str = "Pin this design";

const MARGIN_HOVER: &str =
    "The paper's design rule: natural frequencies away from integral multiples of the rotor speed";

/// The mode list (click one to select it) and the smallest resonance margin.
pub fn mode_list_ui(
    ui: &mut Ui,
    state: &AppState,
    (analysis, pins): (&Analysis, &[Pin]),
    actions: &mut Vec<Action>,
) {
    ui.label(RichText::new("Natural modes").strong())
        .on_hover_text("Coupled elastic modes at the current Ω; click one to show its shape");
    let omega = analysis.parameters.rotor_speed;
    for (i, mode) in analysis.shown_modes().into_iter().enumerate() {
        ui.horizontal(|ui| {
            // The mode's colour in every plot.
            let (swatch, _) = ui.allocate_exact_size(egui::vec2(12.0, 12.0), egui::Sense::hover());
            ui.painter()
                .rect_filled(swatch, 2.0, mode_color(mode.number));
            if ui
                .selectable_label(
                    state.structural_mode.is_none() && state.selected_mode == i,
                    mode_label(mode, omega, state.units),
                )
                .clicked()
            {
                actions.push(Action::State(StateAction::SelectMode(i)));
            }
        });
        if let Some(changes) = mode_changes(pins, &mode) {
            ui.label(RichText::new(changes).small().weak());
        }
    }
    let rigid = analysis.modes.rigid_body_count();
    ui.label(format!(
        "{rigid} zero-frequency modes (rigid body{})",
        if rigid > 2 { ", flapping at rest" } else { "" }
    ));
    if let Some(margins) = &analysis.outputs.margins
        && let Some(worst) = margins
            .modes
            .iter()
            .min_by(|a, b| a.smallest_margin.total_cmp(&b.smallest_margin))
    {
        ui.label(format!(
            "Smallest resonance margin within ±{:.0} % of Ω: mode {} to {}P, {:.1} %",
            100.0 * analysis.settings.band,
            worst.number,
            worst.closest_harmonic,
            worst.smallest_margin
        ))
        .on_hover_text(MARGIN_HOVER);
    }
}

/// "Pin this design" and each pin with what differs from now and its "Unpin".
pub fn pins_ui(ui: &mut Ui, pins: &[Pin], state: &AppState, actions: &mut Vec<Action>) {
    ui.horizontal_wrapped(|ui| {
        let full = pins.len() >= MAX_PINS;
        let hover = if full {
            "At most three pins: unpin one first"
        } else {
            "Keep this design's curves, faint, on the Campbell diagram, the response and the \
             trends, and its frequencies in the mode list, to compare with what you change next"
        };
        if ui
            .add_enabled(!full, egui::Button::new(PIN).small())
            .on_hover_text(hover)
            .on_disabled_hover_text(hover)
            .clicked()
        {
            actions.push(Action::State(StateAction::PinDesign));
        }
    });
    for (k, pin) in pins.iter().enumerate() {
        ui.horizontal_wrapped(|ui| {
            let (swatch, _) = ui.allocate_exact_size(egui::vec2(12.0, 4.0), egui::Sense::hover());
            ui.painter().rect_filled(swatch, 0.0, pin_colour(k));
            ui.label(
                RichText::new(pin.label(&state.parameters, &state.model, state.units)).small(),
            );
            if ui.small_button(format!("Unpin {}", pin.number)).clicked() {
                actions.push(Action::State(StateAction::Unpin(pin.number)));
            }
        });
    }
}
