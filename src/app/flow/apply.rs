//! Carrying out a [`StateAction`]: the sliders, the model, what is shown, the pins. The match
//! lists every variant, so a new action cannot be silently ignored; those that change only a
//! panel's view state are the panel's (`Views::follow`).

use crate::analysis::{AnalysisSettings, Parts, analyse_from};
use crate::app::flow::actions::StateAction;
use crate::app::flow::compute::Compute;
use crate::app::flow::document::Document;
use crate::app::flow::pins::{MAX_PINS, Pin};
use crate::app::flow::state::AppState;
use crate::app::shell::Shell;
use crate::presets;
use crate::units::Units;

/// What a state action may change.
pub struct Desk<'a> {
    pub state: &'a mut AppState,
    pub document: &'a mut Document,
    pub compute: &'a mut Compute,
    pub shell: &'a mut Shell,
}

impl Desk<'_> {
    /// Carries out `action`. The analysis follows once the frame's actions are all carried out
    /// (`TandemApp::apply`).
    pub fn apply(&mut self, action: StateAction) {
        let state = &mut *self.state;
        match action {
            StateAction::SetParameters(parameters) => state.parameters = parameters,
            StateAction::SetRotorSpeed(speed) => state.parameters.rotor_speed = speed,
            StateAction::SelectMode(index) => {
                state.selected_mode = index;
                state.structural_mode = None;
            }
            StateAction::SelectStructuralMode(index) => state.structural_mode = Some(index),
            StateAction::SelectModeNumber(number) => self.compute.select_mode_number(number),
            StateAction::SetCase(case) => state.case = case,
            StateAction::SetHubForces(forces) => state.hub_forces = forces,
            StateAction::SetIndexAngle(index) => {
                let blades = self.document.helicopter.model.rotor.front.blades;
                state.index_angle = index;
                state.hub_forces = state.hub_forces.with_index_angle(index, blades);
            }
            // A panel's or the screen's alone (`Views::follow`).
            StateAction::ShowMotion(_)
            | StateAction::TogglePlay
            | StateAction::TogglePresentation
            | StateAction::SetTheme(_)
            | StateAction::ToggleWriter => {}
            StateAction::SetBendingModes(n) => state.bending_modes = n,
            StateAction::SetBasis(basis) => state.basis = basis,
            StateAction::SetForcingFrequency(frequency) => state.forcing_frequency = frequency,
            StateAction::SetMethod(method) => state.method = method,
            StateAction::SetUnits(units) => state.units = units,
            StateAction::SelectPreset(index) => self.select_preset(index),
            StateAction::Reset => self.reset(),
            StateAction::DismissNotice(id) => self.shell.notices.dismiss(id),
            StateAction::ShowEditor(open) => state.editor_open = open,
            StateAction::EditModel(model) => state.model = *model,
            StateAction::RevertModel => self.revert_model(),
            StateAction::ToggleKeys => self.shell.keys_open = !self.shell.keys_open,
            StateAction::PinDesign => self.pin_design(),
            StateAction::Unpin(number) => self.document.pins.retain(|p| p.number != number),
            StateAction::AskMap(query) => self.compute.ask_map(*query, &self.document.helicopter),
            StateAction::Detune(query) => self.compute.detune(*query, &self.document.helicopter),
        }
    }

    fn select_preset(&mut self, index: usize) {
        if let Err(message) = self.document.select_preset(self.state, index) {
            self.shell.notices.push(message);
        }
    }

    /// The preset's defaults and the paper's units.
    fn reset(&mut self) {
        let index = presets::ALL
            .iter()
            .position(|p| p.name == self.state.preset)
            .unwrap_or(0);
        self.select_preset(index);
        self.state.units = Units::default();
    }

    /// Back to the preset's own model.
    fn revert_model(&mut self) {
        match presets::named(&self.state.preset).and_then(|p| p.model()) {
            Ok(model) => self.state.model = model,
            Err(message) => self.shell.notices.push(format!("Not reverted: {message}")),
        }
    }

    /// Keeps the current design to compare with, numbered after the last pin.
    fn pin_design(&mut self) {
        let Some(analysis) = self.compute.analysis() else {
            return;
        };
        let pins = &mut self.document.pins;
        if pins.len() >= MAX_PINS {
            self.shell.notices.push(format!(
                "Not pinned: at most {MAX_PINS} pins, unpin one first."
            ));
            return;
        }
        let number = pins.iter().map(|p| p.number).max().unwrap_or(0) + 1;
        let helicopter = &self.document.helicopter;
        // A pin keeps every curve, also those the panels shown did not need (figs. 4–5).
        let whole = AnalysisSettings {
            parts: Parts::ALL,
            ..analysis.settings
        };
        let full = (analysis.settings.parts != Parts::ALL)
            .then(|| analyse_from(helicopter, &analysis.parameters, &whole, Some(analysis)));
        match full {
            None => pins.push(Pin::of(analysis, &helicopter.model, number)),
            Some(Ok(full)) => pins.push(Pin::of(&full, &helicopter.model, number)),
            Some(Err(e)) => self.shell.notices.push(format!("Not pinned: {e}")),
        }
    }
}
