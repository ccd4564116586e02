//! The modal table (the CLI's `modes`) and the reduced matrix A13.

use egui::{Grid, RichText, Ui};

use crate::analysis::{Analysis, Model};
use crate::app::flow::actions::Action;
use crate::app::io::export::ExportButtons;
use crate::app::panels::{Inputs, View};
use crate::report::synthesis::coupled_modes_csv;
use crate::report::{Format, hertz, modes_report, per_rev, significant};
use crate::solver::synthesis::SynthesisModes;
use crate::solver::{Condition, Coordinate, Layout};
use crate::units::FrequencyUnit;

/// The modal table (the CLI's `modes`).
pub struct ModalTable;

impl View for ModalTable {
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        modes_table_ui(ui, inputs)
    }
}

/// The reduced matrix A13.
pub struct MatrixTable;

impl View for MatrixTable {
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        matrix_ui(ui, inputs.analysis);
        Vec::new()
    }
}

fn modes_table_ui(ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
    let Inputs {
        state, analysis, ..
    } = inputs;
    let units = state.units;
    let omega = analysis.parameters.rotor_speed;
    let buttons = ui
        .horizontal(|ui| {
            ui.label("Elastic modes at the current Ω");
            ExportButtons::ui(ui, "modes", "the modal table", true)
        })
        .inner;
    let structural = match analysis.model() {
        Model::Synthesis {
            synthesis, modes, ..
        } => Some((synthesis.layout(), modes)),
        Model::Given(_) => None,
    };
    let csv = || match structural {
        Some((layout, modes)) => coupled_modes_csv(layout, modes),
        None => modes_report("Tandem", &analysis.modes, Format::Csv),
    };
    let actions = buttons.actions("tandem-modes", ui.max_rect(), Some(&csv));
    if let Some((layout, modes)) = structural {
        coupled_table_ui(ui, layout, modes, omega);
        return actions;
    }
    // The chosen unit's column, unless it is one of the fixed ones.
    let extra = (units.frequency == FrequencyUnit::CyclesPerMinute).then_some(units.frequency);
    egui::ScrollArea::both()
        .id_salt("modes_table")
        .show(ui, |ui| {
            Grid::new("modes_grid").striped(true).show(ui, |ui| {
                ui.label(RichText::new("mode").strong());
                for unit in [
                    FrequencyUnit::RadPerSec,
                    FrequencyUnit::Hertz,
                    FrequencyUnit::PerRev,
                ]
                .into_iter()
                .chain(extra)
                {
                    ui.label(RichText::new(unit.symbol()).strong());
                }
                for header in ["S/A", "gen. mass"] {
                    ui.label(RichText::new(header).strong());
                }
                for c in Coordinate::ALL {
                    ui.label(RichText::new(c.name()).strong());
                }
                ui.end_row();
                for mode in &analysis.modes.elastic {
                    ui.label(mode.number.to_string());
                    ui.label(format!("{:.3}", mode.frequency));
                    ui.label(format!("{:.3}", hertz(mode.frequency)));
                    ui.label(
                        per_rev(mode.frequency, omega)
                            .map_or("-".to_owned(), |p| format!("{p:.3}")),
                    );
                    if let Some(scale) = extra.and_then(|u| u.scale(omega)) {
                        ui.label(format!("{:.1}", mode.frequency * scale));
                    }
                    ui.label(format!("{:?}", mode.symmetry));
                    ui.label(significant(mode.generalized_mass, 4));
                    for x in mode.coefficients.0 {
                        ui.label(significant(x, 4));
                    }
                    ui.end_row();
                }
            });
            ui.label(
                "Normalized b1 = 1 as in Table II (or the largest coefficient where b1 vanishes).",
            );
        });
    actions
}

/// The N-mode model's modes, when the plots show it: its coordinates' coefficients.
fn coupled_table_ui(ui: &mut Ui, layout: Layout, modes: &SynthesisModes, omega: f64) {
    let first = Condition::of(omega).first_mode_number();
    egui::ScrollArea::both()
        .id_salt("coupled_modes_table")
        .show(ui, |ui| {
            Grid::new("coupled_modes_grid")
                .striped(true)
                .show(ui, |ui| {
                    for header in ["mode", "rad/s", "Hz", "per rev", "S/A"] {
                        ui.label(RichText::new(header).strong());
                    }
                    for i in 0..layout.count() {
                        ui.label(RichText::new(layout.name(i).0).strong());
                    }
                    ui.end_row();
                    for (i, mode) in modes.elastic.iter().enumerate() {
                        ui.label((first + i).to_string());
                        ui.label(format!("{:.3}", mode.frequency));
                        ui.label(format!("{:.3}", hertz(mode.frequency)));
                        ui.label(
                            per_rev(mode.frequency, omega)
                                .map_or("-".to_owned(), |p| format!("{p:.3}")),
                        );
                        ui.label(format!("{:?}", mode.symmetry));
                        for x in &mode.coefficients {
                            ui.label(significant(*x, 4));
                        }
                        ui.end_row();
                    }
                });
            ui.label(
                "The N-mode model (blades by the Southwell form): each mode M-orthonormal, its \
                 largest coefficient positive.",
            );
        });
}

fn matrix_ui(ui: &mut Ui, analysis: &Analysis) {
    let matrix = &analysis.reduced;
    ui.label(format!(
        "S = ε^-½ (δ − β'α^-1β) ε^-½ at Ω = {} rad/s; the paper prints S − I/ω² ({}). \
         Its eigenvalues are 1/ω².",
        analysis.parameters.rotor_speed,
        if matrix.order.len() == 6 {
            "A16"
        } else {
            "A17"
        }
    ));
    egui::ScrollArea::both().id_salt("matrix").show(ui, |ui| {
        Grid::new("matrix_grid").striped(true).show(ui, |ui| {
            ui.label("");
            for c in &matrix.order {
                ui.label(RichText::new(c.name()).strong());
            }
            ui.end_row();
            for (c, row) in matrix.order.iter().zip(&matrix.rows) {
                ui.label(RichText::new(c.name()).strong());
                for x in row {
                    ui.label(format!("{x:.4e}"));
                }
                ui.end_row();
            }
        });
    });
}
