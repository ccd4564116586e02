//! The component data editor: every table and scalar of the model, checked by the model's own
//! validation. An invalid value is marked where it is typed; the plots keep the last valid model.

mod structure;

use egui::{DragValue, Grid, RichText, Stroke, Ui};

use self::structure::{blade_structure_ui, fuselage_structure_ui};

use crate::analysis::CONVERGENCE_MODES;
use crate::app::flow::actions::{Action, PlatformAction, StateAction};
use crate::app::flow::state::AppState;
use crate::model::{
    Absorber, BladeStation, Engine, FieldError, Fuselage, FuselageStation, MAX_ABSORBERS,
    MAX_BLADES, Rotor,
};
use crate::solver::Helicopter;

/// Title of the editor's window (the tests find it by it).
pub const TITLE: &str = "Component data";

/// The editor window, when open. `valid` is the model the plots show (its derived values seed
/// an override when one is switched on).
pub fn editor_window(
    ctx: &egui::Context,
    state: &AppState,
    errors: &[FieldError],
    valid: &Helicopter,
) -> Vec<Action> {
    if !state.editor_open {
        return Vec::new();
    }
    let mut actions = Vec::new();
    let mut open = true;
    // A copy to edit (only while the window is open): a change is asked for, not made.
    let mut edited = state.model.clone();
    let model = &mut edited;
    // The modes per component are the analysis's, not the model's: set here beside the
    // structural tables, kept in the app's state.
    let mut counts = state.bending_modes;
    egui::Window::new(TITLE)
        .open(&mut open)
        // Over the right-hand column: the controls, the Campbell diagram and the response
        // stay in view while editing.
        .default_pos([780.0, 30.0])
        .default_size([480.0, 700.0])
        .vscroll(true)
        .show(ctx, |ui| {
            ui.horizontal(|ui| file_buttons_ui(ui, errors.is_empty(), &mut actions));
            status_ui(ui, errors);
            ui.horizontal(|ui| {
                let label = ui.label("Title");
                ui.text_edit_singleline(&mut model.title)
                    .labelled_by(label.id);
            });
            let fields = Fields { errors };
            for (name, rotor, path, modes) in [
                (
                    "Front rotor (hub at s = 0)",
                    &mut model.rotor.front,
                    "rotor.front",
                    &mut counts.front,
                ),
                (
                    "Rear rotor (hub at s = l)",
                    &mut model.rotor.rear,
                    "rotor.rear",
                    &mut counts.rear,
                ),
            ] {
                egui::CollapsingHeader::new(name)
                    .default_open(false)
                    .show(ui, |ui| rotor_ui(ui, &fields, rotor, path, modes));
            }
            egui::CollapsingHeader::new("Fuselage")
                .default_open(false)
                .show(ui, |ui| {
                    fuselage_ui(
                        ui,
                        &fields,
                        &mut model.fuselage,
                        valid,
                        &mut counts.fuselage,
                    );
                });
            egui::CollapsingHeader::new("Engine")
                .default_open(false)
                .show(ui, |ui| engine_ui(ui, &fields, &mut model.engine));
            egui::CollapsingHeader::new("Absorbers")
                .default_open(false)
                .show(ui, |ui| absorbers_ui(ui, &fields, &mut model.absorbers));
        });
    if !open {
        actions.push(Action::State(StateAction::ShowEditor(false)));
    }
    if edited != state.model {
        actions.push(Action::State(StateAction::EditModel(Box::new(edited))));
    }
    if counts != state.bending_modes {
        actions.push(Action::State(StateAction::SetBendingModes(counts)));
    }
    actions
}

/// Import, export (only a valid model) and revert.
fn file_buttons_ui(ui: &mut Ui, valid: bool, actions: &mut Vec<Action>) {
    if ui
        .button("Import TOML…")
        .on_hover_text("Load a model file in the presets' format (or drop one on the window)")
        .clicked()
    {
        actions.push(Action::Platform(PlatformAction::ImportModel));
    }
    if ui
        .add_enabled(valid, egui::Button::new("Export TOML…"))
        .on_hover_text("Save this model in the presets' format")
        .on_disabled_hover_text("Correct the marked values first")
        .clicked()
    {
        actions.push(Action::Platform(PlatformAction::ExportModel));
    }
    if ui
        .button("Revert to preset")
        .on_hover_text("Discard the edits: the preset's own data")
        .clicked()
    {
        actions.push(Action::State(StateAction::RevertModel));
    }
}

/// The fuselage's frequency, optional overrides (off: the value derived from the stations of
/// the valid model) and station table.
fn fuselage_ui(
    ui: &mut Ui,
    fields: &Fields<'_>,
    f: &mut Fuselage,
    valid: &Helicopter,
    modes: &mut usize,
) {
    let derived = &valid.fuselage;
    let computed = f.structure.as_ref().is_some_and(|s| s.use_computed_mode);
    ui.add_enabled_ui(!computed, |ui| {
        fields.number(
            ui,
            "fuselage.bending_frequency",
            "ω_f1 (rad/s)",
            "First free-free bending frequency of the fuselage",
            &mut f.bending_frequency,
        );
    });
    if computed {
        ui.weak(COMPUTED_NOTE);
    }
    fields.optional(
        ui,
        "fuselage.hub_distance",
        "l (in)",
        "Hub-to-hub distance; only dimensional output uses it",
        &mut f.hub_distance,
        derived.hub_distance,
    );
    fields.optional(
        ui,
        "fuselage.mass",
        "M_f (lb-sec²/in)",
        "Fuselage mass; default the sum of the stations",
        &mut f.mass,
        derived.mass,
    );
    fields.optional(
        ui,
        "fuselage.cg_over_l",
        "l_cg/l",
        "Centre of gravity aft of the front hub; default from the stations",
        &mut f.cg_over_l,
        derived.cg_over_l,
    );
    fields.optional(
        ui,
        "fuselage.gyration_over_l",
        "k/l",
        "Radius of gyration about the front hub; default from the stations",
        &mut f.gyration_over_l,
        derived.gyration_sq.sqrt(),
    );
    fields.stations(
        ui,
        "fuselage.stations",
        "station",
        ["s_over_l", "length", "mass", "mode"],
        "s/l · Δs (in) · m_f Δs (lb-sec²/in) · y_1 (in)",
        &mut f.stations,
        |s: &mut FuselageStation| [&mut s.s_over_l, &mut s.length, &mut s.mass, &mut s.mode],
    );
    fuselage_structure_ui(ui, fields, f, derived.hub_distance, modes);
}

fn engine_ui(ui: &mut Ui, fields: &Fields<'_>, e: &mut Engine) {
    fields.number(
        ui,
        "engine.mass",
        "M_e (lb-sec²/in)",
        "Engine mass",
        &mut e.mass,
    );
    fields.number(
        ui,
        "engine.mount_frequency",
        "ω_e (rad/s)",
        "Engine on its mount, fuselage held fixed",
        &mut e.mount_frequency,
    );
    fields.number(
        ui,
        "engine.position_over_l",
        "l_e/l",
        "Mount location aft of the front hub",
        &mut e.position_over_l,
    );
}

/// The tuned absorbers (PHYSICS.md §21), one row each.
fn absorbers_ui(ui: &mut Ui, fields: &Fields<'_>, absorbers: &mut Vec<Absorber>) {
    ui.label(
        RichText::new(format!(
            "At most {MAX_ABSORBERS}: a mass on a spring and a dashpot at a fuselage station"
        ))
        .small(),
    );
    fields.stations(
        ui,
        "absorber",
        "absorber",
        ["s_over_l", "mass", "frequency", "damping_ratio"],
        "s/l, m_a (lb-sec²/in), ω_a (rad/s), ζ",
        absorbers,
        |a| {
            [
                &mut a.s_over_l,
                &mut a.mass,
                &mut a.frequency,
                &mut a.damping_ratio,
            ]
        },
    );
}

fn status_ui(ui: &mut Ui, errors: &[FieldError]) {
    if errors.is_empty() {
        ui.label("Valid: the plots show this model.");
        return;
    }
    ui.label(
        RichText::new(format!(
            "{} invalid value{}: the plots show the last valid model.",
            errors.len(),
            if errors.len() == 1 { "" } else { "s" }
        ))
        .color(ui.visuals().error_fg_color),
    );
    for error in errors {
        ui.label(
            RichText::new(error.to_string())
                .color(ui.visuals().error_fg_color)
                .small(),
        );
    }
}

fn rotor_ui(ui: &mut Ui, fields: &Fields<'_>, rotor: &mut Rotor, path: &str, modes: &mut usize) {
    ui.horizontal(|ui| {
        let label = ui.label("blades p, q");
        // The model's own bound; a value outside it (an import) is shown and marked, not
        // silently clamped.
        ui.add(
            DragValue::new(&mut rotor.blades)
                .range(1..=MAX_BLADES)
                .clamp_existing_to_range(false),
        )
        .labelled_by(label.id);
    });
    fields.mark(ui, &format!("{path}.blades"));
    fields.number(
        ui,
        &format!("{path}.radius"),
        "R (in)",
        "Blade radius",
        &mut rotor.radius,
    );
    fields.number(
        ui,
        &format!("{path}.blade_mass"),
        "M (lb-sec²/in)",
        "Mass of one blade (hub-mass terms)",
        &mut rotor.blade_mass,
    );
    let computed = rotor
        .structure
        .as_ref()
        .is_some_and(|s| s.use_computed_mode);
    ui.add_enabled_ui(!computed, |ui| {
        fields.number(
            ui,
            &format!("{path}.bending_frequency"),
            "ω_1 (rad/s)",
            "Non-rotating first flapwise bending frequency",
            &mut rotor.bending_frequency,
        );
        fields.number(
            ui,
            &format!("{path}.southwell"),
            "K_1",
            "Southwell coefficient of the first bending mode",
            &mut rotor.southwell,
        );
    });
    if computed {
        ui.weak(COMPUTED_NOTE);
    }
    fields.stations(
        ui,
        &format!("{path}.stations"),
        "station",
        ["r", "mass", "mode"],
        "r (in) · m (lb-sec²/in²) · x_1 or z_1 (in)",
        &mut rotor.stations,
        |s: &mut BladeStation| [&mut s.r, &mut s.mass, &mut s.mode],
    );
    blade_structure_ui(ui, fields, rotor, path, modes);
}

/// Under a given mode that its structure computes.
const COMPUTED_NOTE: &str = "The given mode (frequency, K, the stations' ordinates) is the \
    structure's first computed mode: edit the structural table below.";

/// The switch between the given mode as written and the structure's first computed mode.
fn use_computed_mode_ui(ui: &mut Ui, on: &mut bool, what: &str) {
    ui.checkbox(on, "given mode from this structure")
        .on_hover_text(format!(
            "On: the coupled model's given mode ({what}) is this structure's first computed \
             mode, recomputed as you edit the table. Off: the given mode as written."
        ));
}

/// The component's bending modes N in the coupled synthesis (the Structure tab's field too).
fn modes_ui(ui: &mut Ui, modes: &mut usize, component: &str) {
    ui.horizontal(|ui| {
        let label = ui.label(format!("{component} modes N"));
        ui.add(DragValue::new(modes).range(1..=CONVERGENCE_MODES))
            .labelled_by(label.id)
            .on_hover_text(format!(
                "Bending modes of the {component} from this table in the coupled modes with N \
                 per component (Structure tab) and the Campbell diagram's structural overlay"
            ));
    });
}

/// Draws fields and marks those the validation rejected.
struct Fields<'a> {
    errors: &'a [FieldError],
}

impl Fields<'_> {
    fn error(&self, path: &str) -> Option<&FieldError> {
        self.errors.iter().find(|e| e.field == path)
    }

    /// The rejection of `path`, if any, under the field.
    fn mark(&self, ui: &mut Ui, path: &str) {
        if let Some(error) = self.error(path) {
            ui.label(
                RichText::new(&error.message)
                    .color(ui.visuals().error_fg_color)
                    .small(),
            );
        }
    }

    /// One value; the model's path is its accessible name's suffix and its tooltip.
    fn value(&self, ui: &mut Ui, path: &str, value: &mut f64) -> egui::Response {
        let speed = (value.abs() * 0.005).max(1e-6);
        let response = ui
            .add(DragValue::new(value).speed(speed).max_decimals(8))
            .on_hover_text(path);
        if self.error(path).is_some() {
            ui.painter().rect_stroke(
                response.rect.expand(1.0),
                2.0,
                Stroke::new(1.5, ui.visuals().error_fg_color),
                egui::StrokeKind::Outside,
            );
        }
        response
    }

    fn number(&self, ui: &mut Ui, path: &str, label: &str, hint: &str, value: &mut f64) {
        ui.horizontal(|ui| {
            let label = ui.label(label).on_hover_text(hint);
            self.value(ui, path, value).labelled_by(label.id);
        });
        self.mark(ui, path);
    }

    /// An override: off means the value derived from the stations (`derived`, shown greyed).
    fn optional(
        &self,
        ui: &mut Ui,
        path: &str,
        label: &str,
        hint: &str,
        value: &mut Option<f64>,
        derived: f64,
    ) {
        ui.horizontal(|ui| {
            let mut on = value.is_some();
            if ui
                .checkbox(&mut on, label)
                .on_hover_text(format!("{hint}. Tick to override."))
                .changed()
            {
                *value = on.then_some(derived);
            }
            match value {
                Some(v) => {
                    self.value(ui, path, v);
                }
                None => {
                    ui.weak(format!("{derived:.5} (derived)"));
                }
            }
        });
        self.mark(ui, path);
    }

    /// A table of stations (or absorbers: `row` names a row) with a row per station, a
    /// remove button per row and an add button.
    #[expect(clippy::too_many_arguments, reason = "a table's parts")]
    fn stations<T: Copy + Default, const N: usize>(
        &self,
        ui: &mut Ui,
        path: &str,
        row: &str,
        columns: [&str; N],
        units: &str,
        stations: &mut Vec<T>,
        values: fn(&mut T) -> [&mut f64; N],
    ) {
        ui.label(RichText::new(format!("{}s: {units}", capitalized(row))).small());
        let mut remove = None;
        Grid::new(path).striped(true).show(ui, |ui| {
            ui.label("");
            for column in columns {
                ui.label(RichText::new(column).strong());
            }
            ui.end_row();
            for (i, station) in stations.iter_mut().enumerate() {
                ui.label(i.to_string());
                for (column, value) in columns.iter().zip(values(station)) {
                    self.value(ui, &format!("{path}[{i}].{column}"), value);
                }
                if ui
                    .small_button("Remove")
                    .on_hover_text(format!("Remove {row} {i}"))
                    .clicked()
                {
                    remove = Some(i);
                }
                ui.end_row();
            }
        });
        for i in 0..stations.len() {
            for column in columns {
                let field = format!("{path}[{i}].{column}");
                if let Some(error) = self.error(&field) {
                    ui.label(
                        RichText::new(error.to_string())
                            .color(ui.visuals().error_fg_color)
                            .small(),
                    );
                }
            }
        }
        if let Some(i) = remove {
            stations.remove(i);
        }
        if ui
            .button(format!("Add {row}"))
            .on_hover_text(format!(
                "Append a {row} to {path} after the last, one spacing further out"
            ))
            .clicked()
        {
            append_station(stations, values);
        }
        self.mark(ui, path);
    }
}

/// "Station" of "station".
fn capitalized(word: &str) -> String {
    let mut chars = word.chars();
    chars
        .next()
        .map(|c| c.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

/// Appends a copy of the last station, its first value (the position) one spacing further.
fn append_station<T: Copy + Default, const N: usize>(
    stations: &mut Vec<T>,
    values: fn(&mut T) -> [&mut f64; N],
) {
    let Some(mut last) = stations.last().copied() else {
        // Zeros, which the validation marks for the user to fill in.
        stations.push(T::default());
        return;
    };
    let spacing = match stations.len() {
        0 | 1 => 0.1,
        n => {
            let mut before = stations[n - 2];
            *values(&mut last)[0] - *values(&mut before)[0]
        }
    };
    if let Some(position) = values(&mut last).into_iter().next() {
        *position += spacing;
    }
    stations.push(last);
}
