//! The structural tab (PHYSICS.md §18–§19): the blades' and the fuselage's modes computed from
//! their mass and stiffness, the two Southwell coefficients, each component's own modes drawn,
//! and the coupled frequencies against the number of modes per component.

use egui::{Grid, RichText, Ui};
use egui_plot::{Line, Plot, Points};

use crate::analysis::{Basis, CONVERGENCE_MODES, CoupledModes, StructureAnalysis};
use crate::app::flow::actions::{Action, PlatformAction, StateAction};
use crate::app::panels::{Inputs, View};
use crate::app::shell::layout;
use crate::app::shell::style::{Ink, mode_color, mode_style};
use crate::report::significant;
use crate::solver::Condition;
use crate::solver::structure::BladeModes;
use crate::solver::synthesis::{BendingModes, ComponentMode};

const NO_STRUCTURE: &str = "This model gives each component's mode, not its structure. A \
    model with structural tables (mass and bending stiffness EI along each blade and the \
    fuselage, docs/MODEL_FORMAT.md) has its component modes computed here by finite elements, \
    with more than one mode per component.";

/// The narrowest tab with the modes' title and fields on one row, pt.
const ONE_ROW_WIDTH: f32 = 560.0;

/// The narrowest tab with the two plots side by side, pt.
const SIDE_BY_SIDE_WIDTH: f32 = 560.0;

/// The Structure tab.
pub struct StructureView;

impl View for StructureView {
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        structure_ui(ui, inputs)
    }
}

fn structure_ui(ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
    let Some(structure) = &inputs.analysis.structure else {
        ui.label(NO_STRUCTURE);
        let open = ui
            .button("Open the example with structural tables")
            .on_hover_text(
                "Table I's model with assumed EI (assets/examples/tn3849-structure.toml)",
            );
        layout::record(ui.ctx(), "structure.open_example", open.rect);
        return if open.clicked() {
            vec![Action::Platform(PlatformAction::ImportStructureExample)]
        } else {
            Vec::new()
        };
    };
    let mut actions = Vec::new();
    let mut n = inputs.state.bending_modes;
    bending_modes_ui(ui, &mut n);
    if n != inputs.state.bending_modes {
        actions.push(Action::State(StateAction::SetBendingModes(n)));
    }
    if structure.model().is_some() {
        let mut everywhere = inputs.state.basis == Basis::Structure;
        let hover = "Every plot (Campbell diagram, response, mode shape, trends, margins) from \
            this N-mode model, blades by the Southwell form, the paper's model faint behind it";
        if ui
            .checkbox(&mut everywhere, "use this model in every plot")
            .on_hover_text(hover)
            .changed()
        {
            let basis = if everywhere {
                Basis::Structure
            } else {
                Basis::Given
            };
            actions.push(Action::State(StateAction::SetBasis(basis)));
        }
    }
    // Both ways: the table may be wider than a narrow panel; the plots never are.
    egui::ScrollArea::both()
        .id_salt("structure")
        .show(ui, |ui| {
            // The coupled modes of the chosen N first, one line when closed (open where the
            // tab is tall and wide); then the plots (what the tab answers), side by side where
            // there is room, within the panel however wide the table made the content; the
            // numbers below them.
            let width = ui.available_width();
            if let Some(coupled) = &structure.coupled {
                actions.extend(coupled_modes_ui(ui, inputs, coupled));
            }
            let height = (0.55 * ui.available_height() - 30.0).clamp(100.0, 260.0);
            ui.allocate_ui(egui::vec2(width, 2.0 * height + 60.0), |ui| {
                if width >= SIDE_BY_SIDE_WIDTH {
                    ui.columns(2, |columns| {
                        convergence_plot_ui(&mut columns[0], structure, height);
                        component_modes_plot_ui(&mut columns[1], inputs, structure, height);
                    });
                } else {
                    convergence_plot_ui(ui, structure, height);
                    component_modes_plot_ui(ui, inputs, structure, height);
                }
            });
            tables_ui(ui, structure);
        });
    actions
}

/// The bending modes per component: number fields, not sliders, under their title where the
/// panel is narrow, so that the row fits the narrowest panel (about 340 pt).
fn bending_modes_ui(ui: &mut Ui, n: &mut BendingModes) {
    let title = "bending modes per component:";
    let one_row = ui.available_width() >= ONE_ROW_WIDTH;
    if !one_row {
        ui.label(title);
    }
    ui.horizontal(|ui| {
        if one_row {
            ui.label(title);
        }
        for (count, label, name, what) in [
            (
                &mut n.fuselage,
                "fuselage",
                "structure.fuselage_modes",
                "of the fuselage",
            ),
            (
                &mut n.front,
                "front",
                "structure.front_modes",
                "of each front blade",
            ),
            (
                &mut n.rear,
                "rear",
                "structure.rear_modes",
                "of each rear blade",
            ),
        ] {
            let label = ui.label(label);
            let field = ui
                .add(egui::DragValue::new(count).range(1..=CONVERGENCE_MODES))
                .labelled_by(label.id)
                .on_hover_text(format!(
                    "The coupled modes below and the Campbell diagram's structural overlay: \
                     this many bending modes {what} (1 to {CONVERGENCE_MODES}); 5 + N_f + N_F \
                     + N_R coordinates in all"
                ));
            layout::record(ui.ctx(), &format!("{name}.field"), field.rect);
        }
    });
}

const COUPLED_HOVER: &str = "The coupled system with N bending modes of each component from \
    its structure, the blades' recomputed at Ω (exact); beside it the same with the blades by \
    the Southwell form ω² = ω₀² + KΩ². Click a mode to draw it";

/// The N-mode synthesis's coupled modes at Ω: frequency exact and by the Southwell form, S/A,
/// and the coordinate that carries most of the mode; a click draws one.
fn coupled_modes_ui(ui: &mut Ui, inputs: Inputs<'_>, coupled: &CoupledModes) -> Vec<Action> {
    let omega = inputs.analysis.parameters.rotor_speed;
    let units = inputs.state.units;
    let title = format!(
        "coupled modes with N = {} per component ({} coordinates) at Ω = {:.1} {}",
        coupled.bending_modes,
        coupled.synthesis.layout().count(),
        omega * units.rotor_speed.scale(),
        units.rotor_speed.symbol()
    );
    let mut actions = Vec::new();
    let header = egui::CollapsingHeader::new(title)
        .id_salt("structure.coupled")
        .default_open(ui.available_height() >= OPEN_HEIGHT && ui.available_width() >= OPEN_WIDTH)
        .show(ui, |ui| coupled_table_ui(ui, inputs, coupled, &mut actions));
    layout::record(ui.ctx(), "structure.coupled", header.header_response.rect);
    header.header_response.on_hover_text(COUPLED_HOVER);
    actions
}

/// The smallest tab that opens with the coupled modes shown, pt: in a smaller one the plots
/// come first (the table is as wide as a phone).
const OPEN_HEIGHT: f32 = 480.0;
const OPEN_WIDTH: f32 = 440.0;

fn coupled_table_ui(
    ui: &mut Ui,
    inputs: Inputs<'_>,
    coupled: &CoupledModes,
    actions: &mut Vec<Action>,
) {
    let omega = inputs.analysis.parameters.rotor_speed;
    let unit = inputs.state.units.frequency;
    let first = Condition::of(omega).first_mode_number();
    Grid::new("structure_coupled").striped(true).show(ui, |ui| {
        for header in ["mode", "", "exact", "Southwell", "mostly"] {
            ui.label(RichText::new(header).strong());
        }
        ui.end_row();
        for (i, mode) in coupled.modes.elastic.iter().enumerate() {
            let number = first + i;
            let chosen = inputs.state.structural_mode == Some(i);
            let label = RichText::new(format!("mode {number}")).color(mode_color(number));
            let cell = ui.selectable_label(chosen, label);
            layout::record(
                ui.ctx(),
                &format!("structure.coupled_mode_{number}"),
                cell.rect,
            );
            if cell.clicked() {
                actions.push(Action::State(StateAction::SelectStructuralMode(i)));
            }
            ui.label(format!("{:?}", mode.symmetry));
            ui.label(unit.format(mode.frequency, omega, 2));
            ui.label(
                coupled
                    .southwell
                    .get(i)
                    .map_or_else(|| "–".to_owned(), |w| unit.format(*w, omega, 2)),
            );
            let (name, what) = coupled.synthesis.layout().name(mode.dominant);
            ui.label(format!("{name}: {what}"));
            ui.end_row();
        }
    });
}

fn tables_ui(ui: &mut Ui, structure: &StructureAnalysis) {
    let blades = [
        ("front blade", &structure.front),
        ("rear blade", &structure.rear),
    ];
    Grid::new("structure_blades").striped(true).show(ui, |ui| {
        for header in [
            "",
            "mode",
            "ω at rest (rad/s)",
            "ω at Ω",
            "K from ω",
            "K Rayleigh",
        ] {
            ui.label(RichText::new(header).strong());
        }
        ui.end_row();
        for (name, modes) in blades {
            let Some(modes) = modes else { continue };
            blade_rows_ui(ui, name, modes);
        }
        if let Some(fuselage) = &structure.fuselage {
            for mode in fuselage {
                ui.label("fuselage");
                ui.label(mode.number.to_string());
                ui.label(significant(mode.frequency, 5));
                ui.end_row();
            }
        }
    });
}

fn blade_rows_ui(ui: &mut Ui, name: &str, modes: &BladeModes) {
    if let Some(flapping) = modes.flapping {
        ui.label(name);
        ui.label("flapping");
        ui.label("0");
        ui.label(significant(flapping, 5));
        ui.end_row();
    }
    for mode in &modes.modes {
        ui.label(name);
        ui.label(mode.number.to_string());
        ui.label(significant(mode.frequency_at_rest, 5));
        ui.label(significant(mode.frequency, 5));
        ui.label(
            mode.southwell_from_frequencies
                .map_or_else(|| "–".to_owned(), |k| significant(k, 4)),
        );
        ui.label(significant(mode.southwell_rayleigh, 4));
        ui.end_row();
    }
}

/// The coupled frequencies against the modes per component: flat lines mean one is enough.
fn convergence_plot_ui(ui: &mut Ui, structure: &StructureAnalysis, height: f32) {
    ui.label("coupled frequencies against modes per component")
        .on_hover_text(
            "Each component's N lowest modes from its structure (Southwell form), N = 1 to 4; \
             the frequencies can only fall as N grows",
        );
    let Some(convergence) = &structure.convergence else {
        ui.label("(needs the structure of both blades and the fuselage)");
        return;
    };
    let ink = Ink::of(ui);
    let response = Plot::new("convergence")
        .height(height)
        .x_axis_label("modes per component N")
        .y_axis_label("rad/s")
        .allow_drag(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            for mode in 0..6 {
                let points: Vec<[f64; 2]> = convergence
                    .iter()
                    .enumerate()
                    .filter_map(|(n, f)| f.get(mode).map(|w| [(n + 1) as f64, *w]))
                    .collect();
                let number = mode + 1;
                plot.line(
                    Line::new(format!("mode {number}"), points.clone())
                        .color(mode_color(number))
                        .style(mode_style(number))
                        .width(ink.width(1.5)),
                );
                plot.points(
                    Points::new(format!("mode {number}"), points)
                        .color(mode_color(number))
                        .radius(3.0),
                );
            }
        })
        .response;
    layout::record(ui.ctx(), "structure.convergence", response.rect);
}

/// Each component's own modes at rest, at the model's stations: front blade against r/R,
/// fuselage against s/l.
fn component_modes_plot_ui(
    ui: &mut Ui,
    inputs: Inputs<'_>,
    structure: &StructureAnalysis,
    height: f32,
) {
    ui.label("component modes (blade: r/R, fuselage: s/l)")
        .on_hover_text("The modes the coupled model is built from, at the model's stations");
    let Some(modes) = &structure.component_modes else {
        ui.label("(needs the structure of both blades and the fuselage)");
        return;
    };
    let model = &inputs.helicopter.model;
    let radius = model.rotor.front.radius;
    let blade_at: Vec<f64> = model
        .rotor
        .front
        .stations
        .iter()
        .map(|s| s.r / radius)
        .collect();
    let fuselage_at: Vec<f64> = model.fuselage.stations.iter().map(|s| s.s_over_l).collect();
    let ink = Ink::of(ui);
    let response = Plot::new("component_modes")
        .height(height)
        .allow_drag(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            let mut draw = |name: &str, at: &[f64], mode: &ComponentMode, k: usize, dashed| {
                let points: Vec<[f64; 2]> = at
                    .iter()
                    .zip(&mode.ordinates)
                    .map(|(x, y)| [*x, *y])
                    .collect();
                let line = Line::new(format!("{name} {}", k + 1), points)
                    .color(mode_color(k + 1))
                    .width(ink.width(1.5));
                plot.line(if dashed {
                    line.style(egui_plot::LineStyle::Dashed { length: 6.0 })
                } else {
                    line
                });
            };
            for (k, mode) in modes.front.iter().enumerate() {
                draw("blade", &blade_at, mode, k, false);
            }
            for (k, mode) in modes.fuselage.iter().enumerate() {
                draw("fuselage", &fuselage_at, mode, k, true);
            }
        })
        .response;
    layout::record(ui.ctx(), "structure.component_modes", response.rect);
}
