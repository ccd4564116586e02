//! The lower right panel: trends, the modal table or the matrix A13, by tab.

use egui::Ui;
use serde::{Deserialize, Serialize};

use crate::app::flow::actions::Action;
use crate::app::panels::design_map::DesignMapView;
use crate::app::panels::{Inputs, View};
use crate::app::{panels::structure, panels::tables, panels::trends, shell::layout};

/// Which view the lower right panel shows.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LowerTab {
    /// Figs. 4–6 and the blade-passage response against rotor speed.
    #[default]
    Trends,
    /// Natural frequencies and modal coefficients.
    Modes,
    /// The reduced matrix A13.
    Matrix,
    /// The component modes from the structural tables, and the convergence in N.
    Structure,
    /// Margins against two design parameters, and the detuning.
    #[serde(rename = "design_map")]
    DesignMap,
}

/// The lower right panel's own state.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LowerView {
    pub tab: LowerTab,
    #[serde(default)]
    pub design_map: DesignMapView,
    /// The trend plot shown alone where the four do not fit.
    #[serde(default)]
    pub trend: trends::Trend,
}

const TABS: [(LowerTab, &str, &str); 5] = [
    (
        LowerTab::Trends,
        "Trends",
        "Figs. 4–6: frequencies against ω_f1 and K, three-mode against eight-mode, and the \
         blade-passage vibration against rotor speed",
    ),
    (
        LowerTab::Modes,
        "Modal table",
        "Natural frequencies and modal coefficients (Table II's form, b1 = 1)",
    ),
    (
        LowerTab::Matrix,
        "Matrix A13",
        "The paper's reduced matrix, printed as A16 at Ω > 0 and A17 at Ω = 0",
    ),
    (
        LowerTab::Structure,
        "Structure",
        "Component modes computed from the blades' and the fuselage's mass and stiffness, \
         and whether one mode per component is enough",
    ),
    (
        LowerTab::DesignMap,
        "Design map",
        "The smallest resonance margin against two design parameters at once, and the \
         nearest design with a given margin",
    ),
];

impl View for LowerView {
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        if inputs.projector {
            // One line: the plot takes the room.
            let shown = TABS
                .iter()
                .find(|(t, ..)| *t == self.tab)
                .map_or("", |t| t.1);
            egui::containers::menu::MenuButton::new(format!("{shown}…")).ui(ui, |ui| {
                for (tab, name, hover) in TABS {
                    ui.selectable_value(&mut self.tab, tab, name)
                        .on_hover_text(hover);
                }
            });
        } else {
            // Wrapped: on a phone the five tabs take two rows rather than widen the panel.
            ui.horizontal_wrapped(|ui| {
                for (tab, name, hover) in TABS {
                    let button = ui
                        .selectable_value(&mut self.tab, tab, name)
                        .on_hover_text(hover);
                    layout::record(ui.ctx(), &format!("lower.{name}"), button.rect);
                }
            });
        }
        let view: &mut dyn View = match self.tab {
            LowerTab::Trends => &mut self.trend,
            LowerTab::Modes => &mut tables::ModalTable,
            LowerTab::Matrix => &mut tables::MatrixTable,
            LowerTab::Structure => &mut structure::StructureView,
            LowerTab::DesignMap => &mut self.design_map,
        };
        view.ui(ui, inputs)
    }
}
