//! "Find the nearest design": the parameters the detuning varies, each one's bounds (edited, or
//! the map's range, or its default span), the margin target, Find, Apply and Undo.

use egui::Ui;

use super::drawing::detuned_text;
use super::{APPLY, DesignMapView, FIND, MapDrawing, TARGET, UNDO, design_actions};
use crate::app::flow::actions::{Action, StateAction};
use crate::app::flow::map::DetuneQuery;
use crate::app::panels::Inputs;
use crate::app::shell::layout;
use crate::solver::design::{Design, DesignParameter};
use crate::solver::detune::Bound;

/// The menu of the parameters varied and their bounds.
pub const VARY: &str = "vary…";

const FIND_HOVER: &str = "The nearest design (each ticked parameter scaled by its bounds) \
    whose margin reaches the target: a coarse grid over the bounds, then a local search \
    (Nelder–Mead)";

impl DesignMapView {
    /// The bounds of `parameter`: as edited, else the map's range on its axis, else its default
    /// span around today's value.
    fn bound(&self, parameter: DesignParameter, design: &Design) -> Bound {
        if let Some(edited) = self.bounds.iter().find(|b| b.parameter == parameter) {
            return *edited;
        }
        let range = if parameter == self.x {
            self.x_range
        } else if parameter == self.y {
            self.y_range
        } else {
            None
        };
        let (low, high) = range.unwrap_or_else(|| parameter.default_span(design.value(parameter)));
        Bound {
            parameter,
            low,
            high,
        }
    }

    /// The detuning's controls: the parameters varied and their bounds, the target, Find,
    /// Apply and Undo.
    pub(super) fn detune_ui(
        &mut self,
        ui: &mut Ui,
        inputs: Inputs<'_>,
        design: &Design,
        drawing: &mut MapDrawing,
    ) -> Vec<Action> {
        let mut actions = Vec::new();
        ui.horizontal_wrapped(|ui| {
            let config = egui::containers::menu::MenuConfig::new()
                .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside);
            egui::containers::menu::MenuButton::new(VARY)
                .config(config)
                .ui(ui, |ui| self.vary_ui(ui, design));
            let varied: Vec<&str> = self.vary.iter().map(|p| p.name()).collect();
            ui.label(varied.join(", "));
            ui.label(TARGET);
            let target = ui.add(
                egui::DragValue::new(&mut self.target)
                    .range(0.1..=50.0)
                    .speed(0.1)
                    .suffix(" %"),
            );
            target.widget_info(|| egui::WidgetInfo {
                label: Some(TARGET.to_owned()),
                ..egui::WidgetInfo::drag_value(true, self.target)
            });
            let find = ui.button(FIND).on_hover_text(FIND_HOVER);
            layout::record(ui.ctx(), "map.find", find.rect);
            if find.clicked() {
                let bounds = self.vary.iter().map(|&p| self.bound(p, design)).collect();
                actions.push(Action::State(StateAction::Detune(Box::new(DetuneQuery {
                    design: design.clone(),
                    bounds,
                    target: self.target,
                }))));
            }
            if let Some((bounds, found, _)) = inputs.map.detuning()
                && found.found
                && ui.button(APPLY).clicked()
            {
                let applied = bounds
                    .iter()
                    .zip(&found.values)
                    .fold(design.clone(), |d, (b, v)| d.with(b.parameter, *v));
                drawing.undo = Some(design.clone());
                actions.extend(design_actions(inputs, &applied));
            }
            if let Some(before) = &drawing.undo
                && ui.button(UNDO).clicked()
            {
                actions.extend(design_actions(inputs, before));
                drawing.undo = None;
            }
        });
        if let Some((bounds, found, _)) = inputs.map.detuning() {
            ui.label(detuned_text(bounds, found, self.target));
        }
        actions
    }

    /// One row per design parameter: ticked if the detuning varies it, then its bounds
    /// ("from … to …"); an edit keeps that parameter's bounds until "reset".
    fn vary_ui(&mut self, ui: &mut Ui, design: &Design) {
        egui::Grid::new("detune_bounds").show(ui, |ui| {
            for parameter in DesignParameter::ALL {
                let mut on = self.vary.contains(&parameter);
                if ui.checkbox(&mut on, parameter.name()).changed() {
                    self.vary.retain(|q| *q != parameter);
                    if on {
                        self.vary.push(parameter);
                    }
                }
                if on {
                    self.bound_ui(ui, parameter, design);
                }
                ui.end_row();
            }
        });
    }

    /// `parameter`'s bounds, editable, in three grid cells.
    fn bound_ui(&mut self, ui: &mut Ui, parameter: DesignParameter, design: &Design) {
        let Bound {
            mut low, mut high, ..
        } = self.bound(parameter, design);
        let name = format!("{} bounds", parameter.name());
        let speed = (high - low).abs().max(1e-6) / 200.0;
        let a = ui.add(egui::DragValue::new(&mut low).speed(speed).prefix("from "));
        a.widget_info(|| egui::WidgetInfo {
            label: Some(format!("{name} from")),
            ..egui::WidgetInfo::drag_value(true, low)
        });
        let b = ui.add(egui::DragValue::new(&mut high).speed(speed).prefix("to "));
        b.widget_info(|| egui::WidgetInfo {
            label: Some(format!("{name} to")),
            ..egui::WidgetInfo::drag_value(true, high)
        });
        let edited = self.bounds.iter().any(|b| b.parameter == parameter);
        if a.changed() || b.changed() {
            self.bounds.retain(|b| b.parameter != parameter);
            self.bounds.push(Bound {
                parameter,
                low,
                high,
            });
        } else if edited && ui.small_button("reset").clicked() {
            self.bounds.retain(|b| b.parameter != parameter);
        }
    }
}
