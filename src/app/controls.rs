//! The controls: sliders with numeric entry, units, load case, method, preset, reset, link and
//! editor; the mode list.

use egui::{RichText, Slider, Ui};

use super::{AppState, mode_label};
use crate::analysis::Analysis;
use crate::report::hertz;
use crate::solver::response::{LoadCase, Method};
use crate::units::{FrequencyUnit, RotorSpeedUnit};
use crate::{presets, ranges};

/// What the controls ask of the app beyond editing the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    None,
    SelectPreset(usize),
    Reset,
    CopyLink,
}

/// What the controls show of the app's condition.
pub struct Status<'a> {
    pub analysis: Option<&'a Analysis>,
    pub error: Option<&'a str>,
    /// Number of invalid values in the edited model.
    pub model_errors: usize,
    pub recompute_ms: f64,
}

/// Labels of the sliders (the tests find the sliders by them).
pub const ROTOR_SPEED: &str = "Rotor speed Ω";
pub const FUSELAGE_FREQUENCY: &str = "Fuselage ω_f1";
pub const SOUTHWELL: &str = "Southwell K";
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
    if response.changed() {
        *value = shown / scale;
    }
    response
}

pub fn controls_ui(
    ui: &mut Ui,
    state: &mut AppState,
    status: Status<'_>,
    notice: &mut Option<String>,
    link: Option<&str>,
) -> Action {
    let mut action = Action::None;
    ui.heading("Tandem");
    ui.label("Coupled vibrations of a tandem helicopter (NACA TN 3849)");
    if let Some(message) = notice.as_deref() {
        let mut dismiss = false;
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(message).color(ui.visuals().warn_fg_color));
            dismiss = ui.small_button("OK").clicked();
        });
        if dismiss {
            *notice = None;
        }
    }
    ui.separator();

    ui.spacing_mut().slider_width = 110.0;
    let units = state.units;
    let p = &mut state.parameters;
    let speed = units.rotor_speed;
    scaled_slider(ui, &mut p.rotor_speed, ranges::ROTOR_SPEED, (speed.scale(), speed.symbol()), ROTOR_SPEED)
        .on_hover_text("Ω: rotor speed. The paper's operating speed is 30 rad/s (286.5 rpm). Drag the cursor on the Campbell diagram too.");
    ui.label(match speed {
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
    // ω_f1 is set independently of Ω: per-rev shows it in rad/s.
    let absolute = units.frequency.absolute();
    scaled_slider(
        ui,
        &mut p.fuselage_bending_frequency,
        ranges::FUSELAGE_BENDING_FREQUENCY,
        (absolute.scale(1.0).unwrap_or(1.0), absolute.symbol()),
        FUSELAGE_FREQUENCY,
    )
    .on_hover_text("ω_f,1: first free-free bending frequency of the uncoupled fuselage (Table I: 89.2 rad/s). Fig. 4 sweeps it.");
    let mut southwell = p.southwell_front;
    if ui
        .add(
            Slider::new(&mut southwell, ranges::SOUTHWELL.0..=ranges::SOUTHWELL.1)
                .text(SOUTHWELL)
                .step_by(0.05),
        )
        .on_hover_text("K_F,1 = K_R,1: Southwell coefficient of the blades' first bending mode, both rotors (Table I: 6.2). Rotating blade frequency √(ω_1² + K Ω²). Fig. 5 sweeps it.")
        .changed()
    {
        *p = p.with_southwell(southwell);
    }
    ui.add(
        Slider::new(
            &mut p.structural_damping,
            ranges::STRUCTURAL_DAMPING.0..=ranges::STRUCTURAL_DAMPING.1,
        )
            .text(DAMPING)
            .step_by(0.005),
    )
    .on_hover_text("g_h: structural damping, multiplying the whole stiffness K(1 + i g). The paper's response curves use 0.1.");
    units_ui(ui, state);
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
        .selected_text(state.preset.as_str())
        .show_ui(ui, |ui| {
            for (i, preset) in presets::ALL.iter().enumerate() {
                if ui
                    .selectable_label(state.preset == preset.name, preset.name)
                    .on_hover_text(preset.description)
                    .clicked()
                {
                    action = Action::SelectPreset(i);
                }
            }
        })
        .response
        .on_hover_text("tn3849: Table I as printed. tn3849-authors: with l_cg/l = 0.465, k/l = 0.575, closer to the printed matrices.");
    ui.horizontal(|ui| {
        if ui
            .button("Reset")
            .on_hover_text(
                "Back to the preset's own data and values at Ω = 30 rad/s, in the paper's units",
            )
            .clicked()
        {
            action = Action::Reset;
        }
        let editor = if status.model_errors > 0 {
            format!("Component data ({} invalid)", status.model_errors)
        } else {
            "Component data".to_owned()
        };
        ui.toggle_value(&mut state.editor_open, editor)
            .on_hover_text("Edit the rotors, fuselage and engine; import or export them as TOML");
    });
    if ui
        .button("Copy link")
        .on_hover_text("A link that opens this view: sliders, load case, method, selected mode, units, preset and any edited data")
        .clicked()
    {
        action = Action::CopyLink;
    }
    if let Some(link) = link {
        let mut text = link.to_owned();
        ui.add(egui::TextEdit::singleline(&mut text).desired_width(f32::INFINITY))
            .on_hover_text("Copied to the clipboard; select it to copy by hand");
    }
    ui.separator();

    let Status {
        analysis,
        error,
        recompute_ms,
        ..
    } = status;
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
                .selectable_label(state.selected_mode == i, mode_label(mode, omega, units))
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

fn units_ui(ui: &mut Ui, state: &mut AppState) {
    let units = &mut state.units;
    unit_choice_ui(ui, FREQUENCY_UNIT, &mut units.frequency, FrequencyUnit::ALL, FrequencyUnit::symbol)
        .on_hover_text("Frequencies in rad/s (the paper's), Hz, cycles per minute, or per rotor revolution ω/Ω (rad/s at rest)");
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
