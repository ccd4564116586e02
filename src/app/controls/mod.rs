//! The controls: sliders with numeric entry, units, load case, method, preset, reset, link and
//! editor; the mode list.

pub mod absorbers;
mod buttons;
pub(crate) mod editor;
pub mod keys;
pub(crate) mod mode_list;

use egui::{RichText, Slider, Ui};

use self::buttons::teaching_buttons_ui;
use crate::analysis::{Analysis, Basis, Shown};
use crate::app::controls::absorbers::absorbers_ui;
use crate::app::controls::mode_list::{mode_list_ui, pins_ui};
use crate::app::flow::actions::{Action, PlatformAction, StateAction};
use crate::app::flow::compute::AtForcing;
use crate::app::flow::map::MapWork;
use crate::app::flow::pins::Pin;
use crate::app::flow::state::{AppState, Theme};
use crate::app::panels::Inputs;
use crate::app::shell::layout;
use crate::app::shell::notices::Notice;
use crate::report::hertz;
use crate::solver::response::{LoadCase, Method};
use crate::solver::{Helicopter, Parameters};
use crate::units::{FrequencyUnit, RotorSpeedUnit, Units};
use crate::{presets, ranges};

/// What the controls show of the app's condition.
pub struct Status<'a> {
    pub analysis: Option<&'a Analysis>,
    /// The model solved (the last valid one).
    pub helicopter: &'a Helicopter,
    pub error: Option<&'a str>,
    /// Number of invalid values in the edited model.
    pub model_errors: usize,
    pub recompute_ms: f64,
    /// The messages for the user, oldest first.
    pub notices: &'a [Notice],
    /// The last link made with "Copy link".
    pub link: Option<&'a str>,
    /// A narrow screen: sliders as wide as it allows, and taller, for a thumb.
    pub narrow: bool,
    /// The theme shown.
    pub theme: Theme,
    /// The designs pinned to compare with.
    pub pins: &'a [Pin],
    /// The queries at the forcing frequency.
    pub at_forcing: &'a AtForcing,
    /// The design map's job.
    pub map: &'a MapWork,
}

/// Labels of the sliders (the tests find the sliders by them).
pub const ROTOR_SPEED: &str = "Rotor speed Ω";
pub const FUSELAGE_FREQUENCY: &str = "Fuselage ω_f1";
pub const SOUTHWELL: &str = "Southwell K";
pub const SOUTHWELL_FRONT: &str = "Southwell K_F";
pub const SOUTHWELL_REAR: &str = "Southwell K_R";
pub const DAMPING: &str = "Damping g_h";
pub const FREQUENCY_UNIT: &str = "Frequency unit";
pub const ROTOR_SPEED_UNIT: &str = "Rotor speed unit";

/// A slider over `value` (rad/s) shown in a unit `scale` per rad/s; the value changes only when
/// the slider does, so a unit switch never moves it.
fn scaled_slider(
    ui: &mut Ui,
    value: &mut f64,
    range: (f64, f64),
    (scale, symbol): (f64, &str),
    label: &str,
) -> egui::Response {
    let mut shown = *value * scale;
    // Steps of 0.1 rad/s, or the nearest round step in the shown unit.
    let step = if scale > 2.0 {
        1.0
    } else if scale < 0.5 {
        0.01
    } else {
        0.1
    };
    let response = ui.add(
        Slider::new(&mut shown, range.0 * scale..=range.1 * scale)
            .text(label)
            .suffix(format!(" {symbol}"))
            .clamping(egui::SliderClamping::Never)
            .step_by(step),
    );
    record_slider(ui, label, &response);
    if response.changed() {
        *value = shown / scale;
    }
    response
}

/// Records a slider's rail and number field (`{label}.rail`, `{label}.field`) for the page.
/// The field follows the rail after the item spacing and is at least the interaction width
/// wide: that much of it is recorded, all inside the field.
fn record_slider(ui: &Ui, label: &str, response: &egui::Response) {
    let spacing = ui.spacing();
    let rect = response.rect;
    let rail = egui::Rect::from_min_size(rect.min, egui::vec2(spacing.slider_width, rect.height()));
    let field = egui::Rect::from_min_size(
        egui::pos2(rail.max.x + spacing.item_spacing.x, rect.min.y),
        egui::vec2(spacing.interact_size.x, rect.height()),
    );
    layout::record(ui.ctx(), &format!("{label}.rail"), rail);
    layout::record(ui.ctx(), &format!("{label}.field"), field);
}

const ROTOR_SPEED_HOVER: &str = "Ω: rotor speed. The paper's operating speed is 30 rad/s \
    (286.5 rpm). Drag the cursor on the Campbell diagram too.";
const FUSELAGE_HOVER: &str = "ω_f,1: first free-free bending frequency of the uncoupled \
    fuselage (Table I: 89.2 rad/s). Fig. 4 sweeps it.";
const SOUTHWELL_HOVER: &str = "K_F,1 = K_R,1: Southwell coefficient of the blades' first \
    bending mode, both rotors (Table I: 6.2). Rotating blade frequency √(ω_1² + K Ω²). Fig. 5 \
    sweeps it.";
const SOUTHWELL_EACH_HOVER: &str = "K_F,1 and K_R,1: the rotors' blades have their own \
    Southwell coefficients here (e.g. each from its structure). Rotating blade frequency \
    √(ω_1² + K Ω²). Fig. 5 sweeps one K for both.";
const DAMPING_HOVER: &str = "g_h: structural damping, multiplying the whole stiffness \
    K(1 + i g). The paper's response curves use 0.1.";
const PRESET_HOVER: &str = "tn3849: Table I as printed. tn3849-authors: with l_cg/l = 0.465, \
    k/l = 0.575, closer to the printed matrices.";
const LINK_HOVER: &str = "A link that opens this view: sliders, load case, method, selected \
    mode, units, preset and any edited data";
const CASE_HOVER: &str = "Where the oscillating force acts; the response is read at the \
    cockpit (front-hub station, s/l = 0).";
const FREQUENCY_UNIT_HOVER: &str = "Frequencies in rad/s (the paper's), Hz, cycles per minute, \
    or per rotor revolution ω/Ω (rad/s at rest)";

/// The left panel. It edits copies of the state's values and asks for each change.
pub fn controls_ui(ui: &mut Ui, state: &AppState, status: &Status<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.heading("Tandem");
    ui.label("Coupled vibrations of a tandem helicopter (NACA TN 3849)");
    for notice in status.notices {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(&notice.text).color(ui.visuals().warn_fg_color));
            if ui.small_button("OK").clicked() {
                actions.push(Action::State(StateAction::DismissNotice(notice.id)));
            }
        });
    }
    ui.separator();
    let mut parameters = state.parameters;
    if status.narrow {
        let width = (ui.available_width() - 200.0).max(110.0);
        let spacing = ui.spacing_mut();
        spacing.interact_size.y = 32.0;
        spacing.slider_width = width;
    } else {
        ui.spacing_mut().slider_width = 110.0;
    }
    let structural = status.analysis.is_some_and(from_structure);
    sliders_ui(ui, state.units, &mut parameters, structural);
    if parameters != state.parameters {
        actions.push(Action::State(StateAction::SetParameters(parameters)));
    }
    if let Some(analysis) = status.analysis {
        basis_ui(ui, state, analysis, &mut actions);
    }
    let mut units = state.units;
    units_ui(ui, &mut units);
    if units != state.units {
        actions.push(Action::State(StateAction::SetUnits(units)));
    }
    ui.separator();
    case_and_method_ui(ui, state, &mut actions);
    if let Some(analysis) = status.analysis {
        let helicopter = status.helicopter;
        let inputs = Inputs {
            state,
            analysis,
            helicopter,
            pins: status.pins,
            at_forcing: status.at_forcing,
            map: status.map,
            projector: false,
        };
        absorbers_ui(ui, inputs, &mut actions);
    }
    ui.separator();
    model_buttons_ui(ui, state, status, &mut actions);
    ui.separator();
    if let Some(message) = status.error {
        ui.label(
            RichText::new(format!("Not updated: {message}")).color(ui.visuals().error_fg_color),
        );
    }
    if let Some(analysis) = status.analysis {
        mode_list_ui(ui, state, (analysis, status.pins), &mut actions);
        pins_ui(ui, status.pins, state, &mut actions);
    }
    ui.label(RichText::new(format!("recompute {:.2} ms", status.recompute_ms)).weak());
    ui.horizontal_wrapped(|ui| teaching_buttons_ui(ui, status.theme, &mut actions));
    actions
}

/// Whether the plots show the N-mode model (which takes ω_f1 and K from the structure).
fn from_structure(analysis: &Analysis) -> bool {
    matches!(analysis.shown, Shown::Structure(_))
}

const FROM_STRUCTURE_HOVER: &str = "The N-mode model takes ω_f1 and each blade mode's K from \
    the structural tables (stiffen the fuselage in the data editor; fig. 4 scales its EI, fig. 5 \
    the blades' first-mode K). Choose \"given modes\" to use the slider";
const BASIS_HOVER: &str = "Given modes: the paper's eight coordinates, one assumed mode per \
    component, ω_f1 and K from the sliders. From structure: N bending modes per component \
    computed from the structural tables (finite elements; blades by the Southwell form with \
    each mode's Rayleigh K; N on the Structure tab), every plot from it and the paper's model \
    drawn faint to compare";

/// The coupled model every plot shows, where the model has every component's structure.
fn basis_ui(ui: &mut Ui, state: &AppState, analysis: &Analysis, actions: &mut Vec<Action>) {
    let available = analysis
        .structure
        .as_ref()
        .and_then(|s| s.model())
        .is_some();
    if !available {
        return;
    }
    let mut basis = state.basis;
    ui.horizontal_wrapped(|ui| {
        ui.label("Model:").on_hover_text(BASIS_HOVER);
        ui.radio_value(&mut basis, Basis::Given, "given modes")
            .on_hover_text(BASIS_HOVER);
        let structure = ui.radio_value(
            &mut basis,
            Basis::Structure,
            format!("from structure, N = {}", state.bending_modes),
        );
        layout::record(ui.ctx(), "controls.basis_structure", structure.rect);
        structure.on_hover_text(BASIS_HOVER);
    });
    if basis != state.basis {
        actions.push(Action::State(StateAction::SetBasis(basis)));
    }
}

/// The projector view's bar: the four sliders in two columns.
pub fn compact_sliders_ui(
    ui: &mut Ui,
    state: &AppState,
    analysis: Option<&Analysis>,
) -> Vec<Action> {
    let structural = analysis.is_some_and(from_structure);
    let mut parameters = state.parameters;
    let units = state.units;
    // Two columns of two sliders, one column of four on a narrow screen.
    let count = if ui.available_width() >= 500.0 { 2 } else { 1 };
    let column = |k: usize| k * count / 4;
    ui.columns(count, |columns| {
        for column in columns.iter_mut() {
            // Room for the number field and the label beside the rail.
            column.spacing_mut().slider_width = (column.available_width() - 190.0).max(60.0);
        }
        rotor_speed_ui(&mut columns[column(0)], units, &mut parameters);
        given_only_ui(&mut columns[column(1)], structural, |ui| {
            fuselage_ui(ui, units, &mut parameters);
        });
        given_only_ui(&mut columns[column(2)], structural, |ui| {
            southwell_ui(ui, &mut parameters);
        });
        damping_ui(&mut columns[column(3)], &mut parameters);
    });
    if parameters == state.parameters {
        Vec::new()
    } else {
        vec![Action::State(StateAction::SetParameters(parameters))]
    }
}

fn sliders_ui(ui: &mut Ui, units: Units, p: &mut Parameters, structural: bool) {
    rotor_speed_ui(ui, units, p);
    rotor_speed_readout_ui(ui, units, p);
    given_only_ui(ui, structural, |ui| {
        fuselage_ui(ui, units, p);
        southwell_ui(ui, p);
    });
    damping_ui(ui, p);
}

/// The sliders of the given modes' ω_f1 and K: greyed out, saying why, while the N-mode model
/// is shown.
fn given_only_ui(ui: &mut Ui, structural: bool, add: impl FnOnce(&mut Ui)) {
    ui.add_enabled_ui(!structural, add)
        .response
        .on_disabled_hover_text(FROM_STRUCTURE_HOVER);
}

fn rotor_speed_ui(ui: &mut Ui, units: Units, p: &mut Parameters) {
    let speed = units.rotor_speed;
    scaled_slider(
        ui,
        &mut p.rotor_speed,
        ranges::ROTOR_SPEED,
        (speed.scale(), speed.symbol()),
        ROTOR_SPEED,
    )
    .on_hover_text(ROTOR_SPEED_HOVER);
}

/// Ω in the other units.
fn rotor_speed_readout_ui(ui: &mut Ui, units: Units, p: &Parameters) {
    ui.label(match units.rotor_speed {
        RotorSpeedUnit::RadPerSec => format!(
            "   = {:.1} rpm = {:.3} Hz",
            p.rotor_speed * RotorSpeedUnit::Rpm.scale(),
            hertz(p.rotor_speed)
        ),
        RotorSpeedUnit::Rpm => format!(
            "   = {:.3} rad/s = {:.3} Hz",
            p.rotor_speed,
            hertz(p.rotor_speed)
        ),
    });
}

fn fuselage_ui(ui: &mut Ui, units: Units, p: &mut Parameters) {
    // ω_f1 is set independently of Ω: per-rev shows it in rad/s.
    let absolute = units.frequency.absolute();
    scaled_slider(
        ui,
        &mut p.fuselage_bending_frequency,
        ranges::FUSELAGE_BENDING_FREQUENCY,
        (absolute.scale(1.0).unwrap_or(1.0), absolute.symbol()),
        FUSELAGE_FREQUENCY,
    )
    .on_hover_text(FUSELAGE_HOVER);
}

/// One K slider for both rotors, as in the paper; two where the rotors' K differ (a model
/// whose blades' K come from their structures), so that neither is moved to the other's.
fn southwell_ui(ui: &mut Ui, p: &mut Parameters) {
    if p.southwell_front == p.southwell_rear {
        let mut southwell = p.southwell_front;
        if southwell_slider_ui(ui, &mut southwell, SOUTHWELL, SOUTHWELL_HOVER) {
            *p = p.with_southwell(southwell);
        }
    } else {
        southwell_slider_ui(
            ui,
            &mut p.southwell_front,
            SOUTHWELL_FRONT,
            SOUTHWELL_EACH_HOVER,
        );
        southwell_slider_ui(
            ui,
            &mut p.southwell_rear,
            SOUTHWELL_REAR,
            SOUTHWELL_EACH_HOVER,
        );
    }
}

/// Whether the slider `label` changed `southwell`.
fn southwell_slider_ui(ui: &mut Ui, southwell: &mut f64, label: &str, hover: &str) -> bool {
    let (low, high) = ranges::SOUTHWELL;
    let response = ui.add(
        Slider::new(southwell, low..=high)
            .text(label)
            // Never clamped: a clamping slider also rounds the shown value to its step,
            // which would move a K (and the rear rotor's with it) that nobody touched.
            .clamping(egui::SliderClamping::Never)
            .step_by(0.05),
    );
    record_slider(ui, label, &response);
    response.on_hover_text(hover).changed()
}

fn damping_ui(ui: &mut Ui, p: &mut Parameters) {
    let (low, high) = ranges::STRUCTURAL_DAMPING;
    let response = ui.add(
        Slider::new(&mut p.structural_damping, low..=high)
            .text(DAMPING)
            .clamping(egui::SliderClamping::Never)
            .step_by(0.005),
    );
    record_slider(ui, DAMPING, &response);
    response.on_hover_text(DAMPING_HOVER);
}

fn case_and_method_ui(ui: &mut Ui, state: &AppState, actions: &mut Vec<Action>) {
    ui.label("Load case").on_hover_text(CASE_HOVER);
    ui.horizontal_wrapped(|ui| {
        for case in LoadCase::ALL {
            let radio = ui
                .radio(state.case == case, case.name())
                .on_hover_text(case.description());
            layout::record(ui.ctx(), &format!("case {}", case.name()), radio.rect);
            if radio.clicked() {
                actions.push(Action::State(StateAction::SetCase(case)));
            }
        }
    });
    if state.case == LoadCase::V {
        hub_forces_ui(ui, state, actions);
    }
    ui.label("Response method");
    for (method, name, hover) in [
        (
            Method::Paper,
            "paper: elastic modes",
            "The paper's modal sum over the six elastic modes (eqs. 22–28)",
        ),
        (
            Method::Full,
            "full: with rigid-body motion",
            "All eight modes: the free helicopter's rigid translation and pitch included",
        ),
    ] {
        if ui
            .radio(state.method == method, name)
            .on_hover_text(hover)
            .clicked()
        {
            actions.push(Action::State(StateAction::SetMethod(method)));
        }
    }
}

/// Case V: amplitude and phase of the force at each hub.
const INDEX_HOVER: &str = "The rotors' index angle ψ_i: at the instant a front blade points \
    aft, a rear blade is ψ_i from pointing forward. Turning opposite ways, the rear hub's nP force \
    then leads the front's by n(ψ_i − 180°): 60° with three blades puts the 3P forces in phase \
    (the paper's case III), 0° opposite (case IV). Sets the rear phase";

fn hub_forces_ui(ui: &mut Ui, state: &AppState, actions: &mut Vec<Action>) {
    let forces = state.hub_forces;
    let mut edited = forces;
    egui::Grid::new("hub_forces").num_columns(3).show(ui, |ui| {
        for (hub, force) in [("front", &mut edited.front), ("rear", &mut edited.rear)] {
            ui.label(format!("{hub} hub"));
            named_field_ui(
                ui,
                &format!("{hub} amplitude"),
                &mut force.amplitude,
                |field| field.range(0.0..=HUB_FORCE_MAX).speed(0.01).prefix("a "),
                "Amplitude, in units of the unit force",
            );
            named_field_ui(
                ui,
                &format!("{hub} phase"),
                &mut force.phase,
                |field| field.range(-180.0..=180.0).speed(1.0).suffix("°"),
                "Phase θ in degrees (positive leads): the force is a e^{iθ}",
            );
            ui.end_row();
        }
    });
    if edited != forces {
        actions.push(Action::State(StateAction::SetHubForces(edited)));
    }
    let mut index = state.index_angle;
    ui.horizontal(|ui| {
        ui.label("from index angle");
        named_field_ui(
            ui,
            "index angle",
            &mut index,
            |field| field.range(-180.0..=180.0).speed(1.0).suffix("°"),
            INDEX_HOVER,
        );
    });
    if index != state.index_angle {
        actions.push(Action::State(StateAction::SetIndexAngle(index)));
    }
}

/// A numeric field whose accessible name (and `#layout` entry) is `name`.
pub(crate) fn named_field_ui(
    ui: &mut Ui,
    name: &str,
    value: &mut f64,
    configure: impl FnOnce(egui::DragValue<'_>) -> egui::DragValue<'_>,
    hover: &str,
) {
    let shown = *value;
    let response = ui
        .add(configure(egui::DragValue::new(value)))
        .on_hover_text(hover);
    response.widget_info(|| egui::WidgetInfo {
        label: Some(name.to_owned()),
        ..egui::WidgetInfo::drag_value(true, shown)
    });
    layout::record(ui.ctx(), name, response.rect);
}

/// The largest hub-force amplitude offered by the controls (the model accepts more).
const HUB_FORCE_MAX: f64 = 10.0;

fn model_buttons_ui(ui: &mut Ui, state: &AppState, status: &Status<'_>, actions: &mut Vec<Action>) {
    egui::ComboBox::from_label("Preset")
        .selected_text(state.preset.as_str())
        .show_ui(ui, |ui| {
            for (i, preset) in presets::ALL.iter().enumerate() {
                if ui
                    .selectable_label(state.preset == preset.name, preset.name)
                    .on_hover_text(preset.description)
                    .clicked()
                {
                    actions.push(Action::State(StateAction::SelectPreset(i)));
                }
            }
        })
        .response
        .on_hover_text(PRESET_HOVER);
    ui.horizontal(|ui| {
        if ui
            .button("Reset")
            .on_hover_text(
                "Back to the preset's own data and values at Ω = 30 rad/s, in the paper's units",
            )
            .clicked()
        {
            actions.push(Action::State(StateAction::Reset));
        }
        let editor = if status.model_errors > 0 {
            format!("Component data ({} invalid)", status.model_errors)
        } else {
            "Component data".to_owned()
        };
        let mut open = state.editor_open;
        if ui
            .toggle_value(&mut open, editor)
            .on_hover_text("Edit the rotors, fuselage and engine; import or export them as TOML")
            .changed()
        {
            actions.push(Action::State(StateAction::ShowEditor(open)));
        }
    });
    let copy = ui.button("Copy link").on_hover_text(LINK_HOVER);
    layout::record(ui.ctx(), "copy_link", copy.rect);
    if copy.clicked() {
        actions.push(Action::Platform(PlatformAction::CopyLink));
    }
    if let Some(link) = status.link {
        let mut text = link.to_owned();
        ui.add(egui::TextEdit::singleline(&mut text).desired_width(f32::INFINITY))
            .on_hover_text("Copied to the clipboard; select it to copy by hand");
    }
}

fn units_ui(ui: &mut Ui, units: &mut Units) {
    unit_choice_ui(
        ui,
        FREQUENCY_UNIT,
        &mut units.frequency,
        FrequencyUnit::ALL,
        FrequencyUnit::symbol,
    )
    .on_hover_text(FREQUENCY_UNIT_HOVER);
    unit_choice_ui(
        ui,
        ROTOR_SPEED_UNIT,
        &mut units.rotor_speed,
        RotorSpeedUnit::ALL,
        RotorSpeedUnit::symbol,
    )
    .on_hover_text("Rotor speed in rad/s (the paper's) or revolutions per minute");
}

/// A combo box choosing one of `all`, each shown by its symbol.
fn unit_choice_ui<U: Copy + PartialEq, const N: usize>(
    ui: &mut Ui,
    label: &str,
    value: &mut U,
    all: [U; N],
    symbol: fn(U) -> &'static str,
) -> egui::Response {
    egui::ComboBox::from_label(label)
        .selected_text(symbol(*value))
        .show_ui(ui, |ui| {
            for unit in all {
                ui.selectable_value(value, unit, symbol(unit));
            }
        })
        .response
}
