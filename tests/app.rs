//! The app's behaviour with egui_kittest: sliders found by label, frames run, readouts checked
//! against the solver.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

mod common;

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use tandem::app::{TandemApp, mode_label};
use tandem::solver::response::LoadCase;
use tandem::solver::{self, Parameters};
use tandem::units::Units;
use tandem::{Helicopter, presets};

const FUSELAGE: &str = "Fuselage ω_f1";
const ROTOR_SPEED: &str = "Rotor speed Ω";
const SOUTHWELL: &str = "Southwell K";
const DAMPING: &str = "Damping g_h";

fn harness() -> Harness<'static, TandemApp> {
    harness_of_size([1280.0, 800.0])
}

/// The app on the shipped preset in a screen of `size` points, after its first frames.
fn harness_of_size(size: [f32; 2]) -> Harness<'static, TandemApp> {
    let app = TandemApp::new().expect("the app starts on the shipped preset");
    let mut harness = Harness::builder()
        .with_size(size)
        .with_context_setup(tandem::app::install_fonts)
        .build_ui_state(|ui, app: &mut TandemApp| app.ui(ui), app);
    harness.run();
    harness
}

fn preset() -> Helicopter {
    Helicopter::from_toml(presets::TN3849.toml).expect("preset")
}

/// Every mode's readout in the list equals the solver's at `parameters`.
fn assert_readouts(harness: &Harness<'_, TandemApp>, parameters: &Parameters) {
    let modes = solver::solve(&preset(), parameters).expect("solve");
    for mode in &modes.elastic {
        let label = mode_label(mode, parameters.rotor_speed, Units::default());
        let _ = harness.get_by_label(&label);
    }
}

#[test]
fn sliders_re_solve_and_the_readout_follows() {
    let mut harness = harness();
    let base = Parameters::of(&preset());
    assert_readouts(&harness, &base);

    harness
        .get_by_role_and_label(Role::Slider, ROTOR_SPEED)
        .set_value_accesskit(20.0);
    harness.run();
    let p = base.with_rotor_speed(20.0);
    assert_eq!(harness.state().state.parameters, p);
    assert_readouts(&harness, &p);

    harness
        .get_by_role_and_label(Role::Slider, FUSELAGE)
        .set_value_accesskit(120.0);
    harness.run();
    let p = p.with_fuselage_bending_frequency(120.0);
    assert_readouts(&harness, &p);

    harness
        .get_by_role_and_label(Role::Slider, SOUTHWELL)
        .set_value_accesskit(8.0);
    harness.run();
    let p = p.with_southwell(8.0);
    assert_eq!(harness.state().state.parameters, p, "K moves both rotors");
    assert_readouts(&harness, &p);

    harness
        .get_by_role_and_label(Role::Slider, DAMPING)
        .set_value_accesskit(0.25);
    harness.run();
    let analysis = harness.state().analysis().expect("analysis");
    assert_eq!(analysis.outputs.response.damping, 0.25);
    assert_eq!(harness.state().error(), None);
}

#[test]
fn rotor_speed_zero_shows_four_modes() {
    let mut harness = harness();
    harness
        .get_by_role_and_label(Role::Slider, ROTOR_SPEED)
        .set_value_accesskit(0.0);
    harness.run();
    let analysis = harness.state().analysis().expect("analysis");
    assert_eq!(analysis.modes.elastic.len(), 4);
    let _ = harness.get_by_label("4 zero-frequency modes (rigid body, flapping at rest)");
    assert_readouts(&harness, &Parameters::of(&preset()).with_rotor_speed(0.0));
}

#[test]
fn a_mode_is_selected_by_clicking_it() {
    let mut harness = harness();
    let modes = solver::solve(&preset(), &Parameters::of(&preset())).expect("solve");
    harness
        .get_by_label(&mode_label(&modes.elastic[4], 30.0, Units::default()))
        .click();
    harness.run();
    assert_eq!(harness.state().state.selected_mode, 4);
    let _ = harness.get_by_label(&format!(
        "Mode 5 (S) at {:.2} rad/s",
        modes.elastic[4].frequency
    ));
}

#[test]
fn the_load_case_switches_the_response_and_reset_restores_the_preset() {
    let mut harness = harness();
    harness.get_by_label("III").click();
    harness.run();
    assert_eq!(harness.state().state.case, LoadCase::III);
    let _ =
        harness.get_by_label("Cockpit response, case III (half at each hub, in phase), g = 0.1");
    let trend = &harness
        .state()
        .analysis()
        .expect("analysis")
        .outputs
        .rotor_speed_trends;
    let h = preset();
    let settings = solver::response::ResponseSettings {
        case: LoadCase::III,
        ..solver::response::ResponseSettings::PAPER
    };
    let expected = solver::trends::rotor_speed_trends(
        &h,
        &Parameters::of(&h),
        &settings,
        3,
        &solver::linspace(
            tandem::ranges::ROTOR_SPEED.0,
            tandem::ranges::ROTOR_SPEED.1,
            tandem::ranges::TREND_POINTS,
        ),
    )
    .expect("trends");
    assert_eq!(trend.harmonic, expected.harmonic);

    harness
        .get_by_role_and_label(Role::Slider, FUSELAGE)
        .set_value_accesskit(60.0);
    harness.run();
    assert_ne!(harness.state().state.parameters, Parameters::of(&h));
    harness.get_by_label("Reset").click();
    harness.run();
    assert_eq!(harness.state().state.parameters, Parameters::of(&h));
    assert_readouts(&harness, &Parameters::of(&h));
}

#[test]
fn case_five_takes_each_hubs_amplitude_and_phase() {
    let mut harness = harness();
    harness.get_by_label("V").click();
    harness.run();
    let _ = harness.get_by_label("rear hub");
    harness.get_by_label("rear phase").set_value_accesskit(60.0);
    harness.run();
    let state = &harness.state().state;
    assert_eq!(state.case, LoadCase::V);
    assert_eq!(state.hub_forces.rear.phase, 60.0);
    let settings = solver::response::ResponseSettings {
        case: LoadCase::V,
        hub_forces: state.hub_forces,
        ..solver::response::ResponseSettings::PAPER
    };
    let h = preset();
    let modes = solver::solve(&h, &Parameters::of(&h)).expect("modes");
    let analysis = harness.state().analysis().expect("analysis");
    let frequencies: Vec<f64> = analysis
        .outputs
        .response
        .points
        .iter()
        .map(|p| p.frequency)
        .collect();
    let expected =
        solver::response::response_curve(&h, &modes, &settings, &frequencies).expect("curve");
    assert_eq!(analysis.outputs.response, expected);
    let _ = harness
        .get_by_label("Cockpit response, case V (front 0.5 at 0 deg, rear 0.5 at 60 deg), g = 0.1");
    // Another case and back: the forces are kept.
    harness.get_by_label("I").click();
    harness.run();
    harness.get_by_label("V").click();
    harness.run();
    assert_eq!(harness.state().state.hub_forces.rear.phase, 60.0);
}

/// Picks `item` in the combo box labelled `combo`.
fn choose(harness: &mut Harness<'_, TandemApp>, combo: &str, item: &str) {
    harness.get_by_label(combo).click();
    harness.run();
    harness.get_by_label(item).click();
    harness.run();
}

#[test]
fn units_switch_the_readouts_not_the_values() {
    use std::f64::consts::TAU;
    let mut harness = harness();
    let base = Parameters::of(&preset());
    let modes = solver::solve(&preset(), &base).expect("solve");
    let second = modes.elastic[1].frequency;
    let s = format!("{:?}", modes.elastic[1].symmetry);
    // Hand values: ω/2π, 60 ω/2π, ω/Ω.
    for (item, text) in [
        (
            "Hz",
            format!("Mode 2  {s}  {:.3} Hz  {:.2}P", second / TAU, second / 30.0),
        ),
        (
            "cpm",
            format!(
                "Mode 2  {s}  {:.3} cpm  {:.2}P",
                second * 60.0 / TAU,
                second / 30.0
            ),
        ),
        (
            "per rev",
            format!("Mode 2  {s}  {:.3} per rev", second / 30.0),
        ),
    ] {
        choose(&mut harness, "Frequency unit", item);
        let _ = harness.get_by_label(&text);
        assert_eq!(
            harness.state().state.parameters,
            base,
            "a unit never moves a value"
        );
    }
    // Per-rev at rest falls back to rad/s.
    harness
        .get_by_role_and_label(Role::Slider, ROTOR_SPEED)
        .set_value_accesskit(0.0);
    harness.run();
    let at_rest = solver::solve(&preset(), &base.with_rotor_speed(0.0)).expect("solve");
    let first = &at_rest.elastic[0];
    let _ = harness.get_by_label(&format!(
        "Mode {}  {:?}  {:.3} rad/s",
        first.number, first.symmetry, first.frequency
    ));

    // Rotor speed in rpm: the slider reads and sets rpm, the solver gets rad/s.
    choose(&mut harness, "Rotor speed unit", "rpm");
    harness
        .get_by_role_and_label(Role::Slider, ROTOR_SPEED)
        .set_value_accesskit(191.0);
    harness.run();
    let omega = harness.state().state.parameters.rotor_speed;
    assert!((omega - 191.0 * TAU / 60.0).abs() < 1e-12, "{omega}");
    let _ = harness.get_by_label(&format!("   = {omega:.3} rad/s = {:.3} Hz", omega / TAU));
}

/// Opens the editor and the section `header`.
fn open_editor(harness: &mut Harness<'_, TandemApp>, header: &str) {
    harness.get_by_label("Component data").click();
    harness.run();
    harness.get_by_label(header).click();
    harness.run();
}

#[test]
fn an_invalid_edit_is_marked_and_the_plots_keep_the_last_valid_model() {
    let mut harness = harness();
    open_editor(&mut harness, "Engine");
    let before = harness.state().analysis().expect("analysis").modes.clone();

    harness
        .get_by_label("M_e (lb-sec²/in)")
        .set_value_accesskit(-1.0);
    harness.run();
    let app = harness.state();
    assert_eq!(
        app.state.model.engine.mass, -1.0,
        "the edit is kept for correcting"
    );
    assert_eq!(
        app.helicopter().model.engine.mass,
        2.861,
        "the solved model is the last valid"
    );
    assert_eq!(app.model_errors().len(), 1);
    assert_eq!(app.model_errors()[0].field, "engine.mass");
    assert_eq!(app.analysis().expect("analysis").modes, before);
    let _ = harness.get_by_label("must be > 0, got -1");
    let _ = harness.get_by_label("Component data (1 invalid)");

    harness
        .get_by_label("M_e (lb-sec²/in)")
        .set_value_accesskit(3.5);
    harness.run();
    let app = harness.state();
    assert!(app.model_errors().is_empty());
    assert_eq!(app.helicopter().model.engine.mass, 3.5);
    let mut edited = app.state.model.clone();
    edited.engine.mass = 3.5;
    let expected = solver::solve(
        &Helicopter::new(&edited).expect("valid"),
        &app.state.parameters,
    )
    .expect("solve");
    assert_eq!(app.analysis().expect("analysis").modes, expected);
    assert_readouts_of(&harness, &expected);
}

/// Every mode's label in the list.
fn assert_readouts_of(harness: &Harness<'_, TandemApp>, modes: &tandem::Modes) {
    for mode in &modes.elastic {
        let _ = harness.get_by_label(&mode_label(
            mode,
            modes.parameters.rotor_speed,
            Units::default(),
        ));
    }
}

#[test]
fn a_blade_s_given_mode_can_come_from_its_structure() {
    use tandem::solver::structure::rotor_with_computed_mode;
    let mut harness = harness();
    let text = include_str!("../assets/examples/tn3849-structure.toml");
    harness
        .state_mut()
        .import_model("tn3849-structure.toml", text.as_bytes());
    harness.run();
    open_editor(&mut harness, "Front rotor (hub at s = 0)");
    let written = harness.state().state.model.rotor.front.clone();
    harness
        .get_by_label("given mode from this structure")
        .click();
    harness.run_steps(2);
    let app = harness.state();
    let mut switched = written.clone();
    if let Some(structure) = switched.structure.as_mut() {
        structure.use_computed_mode = true;
    }
    let computed = rotor_with_computed_mode(&switched).expect("computed");
    // The editor, the solved model and the K slider take the computed mode.
    assert_eq!(app.state.model.rotor.front, computed);
    assert_eq!(app.helicopter().model.rotor.front, computed);
    assert_eq!(app.state.parameters.southwell_front, computed.southwell);
    assert_ne!(computed.bending_frequency, written.bending_frequency);
    assert!(app.model_errors().is_empty());
    let _ = harness.get_by_label(
        "The given mode (frequency, K, the stations' ordinates) is the structure's first \
         computed mode: edit the structural table below.",
    );
    // The blade's N beside its table: the synthesis's coupled modes follow.
    harness
        .get_by_role_and_label(Role::SpinButton, "front blade modes N")
        .set_value_accesskit(3.0);
    // The coupled modes at Ω are computed where they are shown: the Structure tab.
    harness.state_mut().views.lower.tab = tandem::app::LowerTab::Structure;
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(app.state.bending_modes.front, 3);
    assert_eq!(
        (
            app.state.bending_modes.fuselage,
            app.state.bending_modes.rear
        ),
        (1, 1)
    );
    let coupled = app
        .analysis()
        .and_then(|a| a.structure.as_ref())
        .and_then(|s| s.coupled.as_ref())
        .expect("coupled modes");
    assert_eq!(coupled.synthesis.layout().count(), 10);
}

#[test]
fn stations_are_added_and_removed() {
    let mut harness = harness();
    open_editor(&mut harness, "Front rotor (hub at s = 0)");
    let count = || preset().model.rotor.front.stations.len();
    harness.get_by_label("Add station").click();
    harness.run();
    let app = harness.state();
    assert_eq!(app.state.model.rotor.front.stations.len(), count() + 1);
    // One spacing beyond the last station: past the tip, so marked.
    let field = format!("rotor.front.stations[{}].r", count());
    assert!(
        app.model_errors().iter().any(|e| e.field == field),
        "{:?}",
        app.model_errors()
    );

    let removes = harness.get_all_by_label("Remove").collect::<Vec<_>>();
    assert_eq!(removes.len(), count() + 1);
    removes[count()].click();
    harness.run();
    let app = harness.state();
    assert_eq!(app.state.model, preset().model);
    assert!(app.model_errors().is_empty());
}

#[test]
fn imports_are_checked_before_they_replace_anything() {
    let mut harness = harness();
    let mut model = preset().model;
    model.fuselage.bending_frequency = 120.0;
    let text = model.to_toml().expect("export");
    harness
        .state_mut()
        .import_model("mine.toml", text.as_bytes());
    harness.run();
    let app = harness.state();
    assert_eq!(app.helicopter().model, model);
    assert_eq!(
        app.state.parameters.fuselage_bending_frequency, 120.0,
        "the slider follows"
    );
    assert_eq!(app.notice(), Some("Imported mine.toml."));

    let before = harness.state().state.clone();
    for (bytes, says) in [
        (b"[rotor]\nfront = 3\n".to_vec(), "line 2"),
        (vec![0xff, 0xfe], "not UTF-8"),
        (vec![b'#'; (1 << 20) + 1], "more than the 1048576"),
    ] {
        harness.state_mut().import_model("bad.toml", &bytes);
        harness.run();
        let app = harness.state();
        assert_eq!(app.state, before);
        let notice = app.notice().expect("a message");
        assert!(
            notice.starts_with("Not imported bad.toml") && notice.contains(says),
            "{notice}"
        );
    }
}

#[test]
fn a_rejected_value_in_a_field_is_named_and_the_last_solution_stays() {
    let mut harness = harness();
    let before = harness.state().analysis().expect("analysis").modes.clone();
    for (value, message) in [
        (f64::NAN, "rotor_speed: must be a finite number, got NaN"),
        (-5.0, "rotor_speed: must be >= 0, got -5"),
    ] {
        harness
            .get_by_role_and_label(Role::Slider, ROTOR_SPEED)
            .set_value_accesskit(value);
        harness.run();
        let app = harness.state();
        assert_eq!(app.error(), Some(message));
        assert_eq!(app.analysis().expect("kept").modes, before);
        let _ = harness.get_by_label(&format!("Not updated: {message}"));
    }
    // Back to a valid value: solved again.
    harness
        .get_by_role_and_label(Role::Slider, ROTOR_SPEED)
        .set_value_accesskit(20.0);
    harness.run();
    assert_eq!(harness.state().error(), None);
    assert_readouts(&harness, &Parameters::of(&preset()).with_rotor_speed(20.0));
}

#[test]
fn absurd_models_imported_or_dropped_are_refused_and_the_app_keeps_drawing() {
    for (what, model, field) in common::absurd_models() {
        let mut harness = harness();
        let text = model.to_toml().expect("export");
        harness
            .state_mut()
            .import_model("absurd.toml", text.as_bytes());
        // Frames with the editor open on the refused values, and a frame with it closed.
        harness.run_steps(3);
        harness.state_mut().state.editor_open = false;
        harness.run_steps(2);
        let app = harness.state();
        assert!(app.analysis().is_some(), "{what}: the plots are drawn");
        #[allow(clippy::single_match_else)] // both arms are a case of the table
        match field {
            Some(field) => {
                assert!(
                    app.model_errors().iter().any(|e| e.field == field),
                    "{what}: {:?}",
                    app.model_errors()
                );
                assert_eq!(app.helicopter().model, preset().model, "{what}");
                let notice = app.notice().expect("a message");
                assert!(notice.contains("invalid"), "{what}: {notice}");
                // The editor shows the refused value as it is, not clamped to the bound.
                assert_eq!(app.state.model, model, "{what}");
            }
            None => {
                assert!(app.model_errors().is_empty(), "{what}");
                assert_eq!(app.helicopter().model, model, "{what}");
            }
        }
    }
}

/// A point the app recorded in its layout this frame.
fn recorded(harness: &Harness<'_, TandemApp>, name: &str) -> egui::Pos2 {
    tandem::app::shell::layout::rects(&harness.ctx)
        .get(name)
        .unwrap_or_else(|| panic!("{name} is recorded"))
        .center()
}

#[test]
fn dragging_on_the_campbell_diagram_sets_the_rotor_speed() {
    let mut harness = harness();
    let (low, high) = (
        recorded(&harness, "campbell.rotor_speed_min"),
        recorded(&harness, "campbell.rotor_speed_max"),
    );
    let at = |speed: f64| egui::pos2(low.x + (high.x - low.x) * (speed / 40.0) as f32, low.y);
    // From the cursor at 30 rad/s to 20, in steps, as a hand would.
    harness.drag_at(at(30.0));
    harness.run();
    for speed in [28.0, 25.0, 22.0, 20.0] {
        harness.hover_at(at(speed));
        harness.run();
    }
    harness.drop_at(at(20.0));
    harness.run();
    let p = harness.state().state.parameters;
    assert!(
        (p.rotor_speed - 20.0).abs() <= 0.1 + 1e-9,
        "Ω = {}",
        p.rotor_speed
    );
    assert_readouts(
        &harness,
        &Parameters::of(&preset()).with_rotor_speed(p.rotor_speed),
    );
    // A click sets Ω to 0.1 rad/s; past the end it stops at the end.
    harness.drag_at(at(35.0));
    harness.drop_at(at(35.0));
    harness.run();
    let speed = harness.state().state.parameters.rotor_speed;
    assert!((speed - 35.0).abs() <= 0.1 + 1e-9, "Ω = {speed}");
    assert_eq!((speed * 10.0).round(), speed * 10.0, "a multiple of 0.1");
}

#[test]
fn clicking_a_curve_on_the_campbell_diagram_selects_its_mode() {
    let mut harness = harness();
    let modes = solver::solve(&preset(), &Parameters::of(&preset())).expect("solve");
    for index in [2, 4, 0] {
        let point = recorded(
            &harness,
            &format!("campbell.mode{}", modes.elastic[index].number),
        );
        harness.drag_at(point);
        harness.drop_at(point);
        harness.run();
        let state = &harness.state().state;
        assert_eq!(state.selected_mode, index);
        assert!((state.parameters.rotor_speed - 30.0).abs() < 0.1 + 1e-9);
    }
}

#[test]
fn each_physical_mode_has_one_colour_in_every_plot() {
    let harness = harness();
    let analysis = harness.state().analysis().expect("analysis");
    let omega = analysis.parameters.rotor_speed;
    let frequency_of = |number: usize| analysis.modes.elastic[number - 1].frequency;
    // The Campbell curves and the curves of figs. 4 and 5 take the number (and so the colour)
    // of the mode they are at the current parameters: the same frequency as that mode.
    let p = analysis.parameters;
    for (values, curves, current, on_grid) in [
        (
            &analysis.outputs.campbell.tracked.values,
            &analysis.outputs.campbell.tracked.curves,
            omega,
            true,
        ),
        (
            &analysis.outputs.fuselage_trend.values,
            &analysis.outputs.fuselage_trend.curves,
            p.fuselage_bending_frequency,
            false,
        ),
        (
            &analysis.outputs.southwell_trend.values,
            &analysis.outputs.southwell_trend.curves,
            p.southwell_front,
            true,
        ),
    ] {
        // Where the current value is a sweep point (Ω = 30, K = 6.2; ω_f1 = 89.2 lies between
        // two) the curve there is the mode itself.
        let k = values.iter().position(|v| (v - current).abs() < 1e-9);
        assert_eq!(k.is_some(), on_grid, "{current} on the sweep's grid");
        let mut numbers: Vec<usize> = curves
            .iter()
            .map(|curve| {
                let number = tandem::app::curve_mode_number(curve, values, current);
                if let Some(k) = k {
                    let f = curve.frequencies[k];
                    assert!(
                        (f - frequency_of(number)).abs() < 1e-9,
                        "{f} vs mode {number}"
                    );
                }
                number
            })
            .collect();
        numbers.sort_unstable();
        assert_eq!(numbers, [1, 2, 3, 4, 5, 6]);
    }
    let colours: std::collections::HashSet<_> = (1..=6).map(tandem::app::mode_color).collect();
    assert_eq!(colours.len(), 6, "six distinct colours");
}

#[test]
fn the_keyboard_moves_the_rotor_speed_and_the_mode_and_plays() {
    use egui::Key;
    let mut harness = harness();
    let press = |harness: &mut Harness<'_, TandemApp>, key: Key| {
        harness.key_press(key);
        harness.run();
    };
    let speed = |harness: &Harness<'_, TandemApp>| harness.state().state.parameters.rotor_speed;
    press(&mut harness, Key::ArrowRight);
    assert!((speed(&harness) - 30.1).abs() < 1e-9, "{}", speed(&harness));
    press(&mut harness, Key::PageDown);
    press(&mut harness, Key::PageDown);
    assert!((speed(&harness) - 28.1).abs() < 1e-9, "{}", speed(&harness));
    press(&mut harness, Key::ArrowLeft);
    assert!((speed(&harness) - 28.0).abs() < 1e-9, "{}", speed(&harness));
    assert_readouts(&harness, &Parameters::of(&preset()).with_rotor_speed(28.0));
    // At the top of the range Ω stops.
    for _ in 0..15 {
        harness.key_press(Key::PageUp);
    }
    harness.run();
    assert_eq!(speed(&harness), tandem::ranges::ROTOR_SPEED.1);

    press(&mut harness, Key::ArrowDown);
    press(&mut harness, Key::ArrowDown);
    assert_eq!(harness.state().state.selected_mode, 2);
    press(&mut harness, Key::ArrowUp);
    assert_eq!(harness.state().state.selected_mode, 1);
    press(&mut harness, Key::Num5);
    assert_eq!(harness.state().state.selected_mode, 4);
    let _ = harness.get_by_label(&format!(
        "Mode 5 (S) at {:.2} rad/s",
        harness.state().analysis().expect("analysis").modes.elastic[4].frequency
    ));

    harness.key_press(Key::Space);
    harness.run_steps(3);
    assert!(harness.state().views.mode_shape.playing);
    harness.key_press(Key::Space);
    harness.run();
    assert!(!harness.state().views.mode_shape.playing);

    press(&mut harness, Key::Questionmark);
    for (key, _) in tandem::app::controls::keys::KEYS {
        let _ = harness.get_by_label(key);
    }
}

#[test]
fn keys_leave_a_field_being_typed_into_alone() {
    use egui::Key;
    let mut harness = harness();
    // Click into the rotor speed's number field: the arrows are the field's now.
    let field = tandem::app::shell::layout::rects(&harness.ctx)
        .get("Rotor speed Ω.field")
        .expect("recorded")
        .center();
    harness.drag_at(field);
    harness.drop_at(field);
    harness.run();
    harness.key_press(Key::Num5);
    harness.run();
    assert_eq!(
        harness.state().state.selected_mode,
        0,
        "5 was typed, not a mode key"
    );
}

#[test]
fn a_narrow_screen_shows_one_panel_at_a_time_under_tabs() {
    let mut harness = harness_of_size([390.0, 844.0]);
    let rects = tandem::app::shell::layout::rects(&harness.ctx);
    assert!(rects.get("campbell").is_some() && rects.get("response").is_none());
    harness.get_by_label("Response").click();
    harness.run();
    let _ = harness.get_by_label("Cockpit response, case I (unit force at the front hub), g = 0.1");
    harness.get_by_label("Controls").click();
    harness.run();
    harness
        .get_by_role_and_label(Role::Slider, ROTOR_SPEED)
        .set_value_accesskit(20.0);
    harness.run();
    assert_eq!(harness.state().state.parameters.rotor_speed, 20.0);
    let rects = tandem::app::shell::layout::rects(&harness.ctx);
    let controls = rects.get("controls").expect("the controls fill the screen");
    assert!(controls.width() > 350.0 && controls.max.x <= 390.5);
}

#[test]
fn the_projector_view_shows_two_large_plots_and_the_sliders() {
    use egui::Key;
    let mut harness = harness();
    harness.key_press(Key::P);
    harness.run();
    assert!(harness.state().views.presentation);
    assert_eq!(harness.ctx.zoom_factor(), tandem::app::PRESENTATION_ZOOM);
    let rects = tandem::app::shell::layout::rects(&harness.ctx);
    let (campbell, shape) = (
        rects.get("campbell").expect("Campbell shown"),
        rects.get("mode_shape").expect("mode shape shown"),
    );
    assert!(rects.get("response").is_none() && rects.get("lower").is_none());
    assert!(campbell.max.x <= shape.min.x, "side by side");
    // The sliders' bar fits the (zoomed) screen.
    let screen = harness.ctx.content_rect();
    let bar = rects.get("controls").expect("the sliders' bar");
    assert!(screen.contains_rect(bar), "{bar:?} in {screen:?}");
    // Text at least 24 px: the body size times the zoom.
    let body = harness
        .ctx
        .style_of(harness.ctx.theme())
        .text_styles
        .get(&egui::TextStyle::Body)
        .expect("body text")
        .size;
    assert!(body * harness.ctx.zoom_factor() >= 24.0, "{body} pt");
    // Lines thicker than the zoom alone makes them.
    assert_eq!(tandem::app::line_thickness(&harness.ctx), 1.5);
    // The sliders along the bottom still move Ω.
    harness
        .get_by_role_and_label(Role::Slider, ROTOR_SPEED)
        .set_value_accesskit(25.0);
    harness.run();
    let expected = Parameters::of(&preset()).with_rotor_speed(25.0);
    assert_eq!(
        harness.state().analysis().expect("analysis").modes,
        solver::solve(&preset(), &expected).expect("solve")
    );
    harness.key_press(Key::P);
    harness.run();
    assert!(!harness.state().views.presentation);
    assert_eq!(harness.ctx.zoom_factor(), 1.0);
    assert_eq!(tandem::app::line_thickness(&harness.ctx), 1.0);
}

#[test]
fn the_theme_and_the_zoom_are_kept_in_the_saved_state() {
    let mut harness = harness();
    harness.get_by_label("Dark").scroll_to_me();
    harness.run();
    harness.get_by_label("Dark").click();
    harness.run();
    assert_eq!(harness.ctx.theme(), egui::Theme::Dark);
    // The user zooms (Ctrl +): the app keeps it as the user's zoom.
    harness.ctx.set_zoom_factor(1.5);
    harness.run();
    let views = harness.state().views.clone();
    assert_eq!(views.zoom, 1.5);
    assert_eq!(views.theme, tandem::app::Theme::Dark);
    let saved = harness.state().saved_state().expect("saved");
    let app = TandemApp::restore(None, Some(&saved)).expect("restores");
    assert_eq!(app.views, views);
}

#[test]
fn a_large_screen_gets_larger_type_and_keeps_the_users_zoom_apart() {
    let body = |harness: &Harness<'_, TandemApp>| {
        let style = harness.ctx.style_of(harness.ctx.theme());
        style.text_styles[&egui::TextStyle::Body].size * harness.ctx.zoom_factor()
    };
    let mut small = harness_of_size([1366.0, 768.0]);
    small.run();
    assert_eq!(small.ctx.zoom_factor(), 1.0);
    let mut large = harness_of_size([1920.0, 1080.0]);
    large.run_steps(2);
    assert_eq!(large.ctx.zoom_factor(), 1.3);
    assert!(body(&large) >= 16.9, "{} px", body(&large));
    assert_eq!(
        large.state().views.zoom,
        1.0,
        "the screen's factor is not the user's zoom"
    );
    for harness in [small, large] {
        assert_panels_and_plots_fit(&harness);
    }
    for size in [[1024.0, 768.0], [1280.0, 800.0], [2560.0, 1440.0]] {
        let mut harness = harness_of_size(size);
        harness.run_steps(2);
        assert_panels_and_plots_fit(&harness);
    }
}

#[test]
fn the_structure_tab_fits_its_panel_at_every_size_and_on_a_phone() {
    for size in [
        [390.0, 844.0],
        [1024.0, 768.0],
        [1280.0, 800.0],
        [1366.0, 768.0],
        [1920.0, 1080.0],
    ] {
        let mut harness = harness_of_size(size);
        let text = include_str!("../assets/examples/tn3849-structure.toml");
        harness
            .state_mut()
            .import_model("tn3849-structure.toml", text.as_bytes());
        harness.run();
        if size[0] < 500.0 {
            // A phone: one panel at a time, under tabs.
            harness.get_by_label("Trends & tables").click();
            harness.run();
        }
        harness.get_by_label("Structure").click();
        harness.run_steps(3);
        let rects = tandem::app::shell::layout::rects(&harness.ctx);
        let lower = rects.get("lower").expect("lower panel");
        for name in [
            "structure.convergence",
            "structure.component_modes",
            "structure.fuselage_modes.field",
            "structure.front_modes.field",
            "structure.rear_modes.field",
        ] {
            let rect = rects.get(name).unwrap_or_else(|| panic!("{name} drawn"));
            assert!(
                lower.expand(0.5).contains_rect(rect),
                "{size:?}: {name}: {rect:?} in {lower:?}"
            );
        }
        // With the coupled modes' table open (wider than a phone), the plots still fit the
        // panel's width.
        let header = "coupled modes with N = 1 per component (8 coordinates)";
        if harness.query_by_label("mode 1").is_none() {
            harness.get_by_label_contains(header).click();
            harness.run_steps(2);
        }
        let _ = harness.get_by_label("mode 1");
        let rects = tandem::app::shell::layout::rects(&harness.ctx);
        for name in ["structure.convergence", "structure.component_modes"] {
            let rect = rects.get(name).unwrap_or_else(|| panic!("{name} drawn"));
            assert!(
                rect.min.x >= lower.min.x - 0.5 && rect.max.x <= lower.max.x + 0.5,
                "{size:?}, table open: {name}: {rect:?} in {lower:?}"
            );
        }
    }
}

/// Every panel inside the screen, and each plot inside its panel: a header row that overflows
/// would push the plot out.
fn assert_panels_and_plots_fit(harness: &Harness<'_, TandemApp>) {
    let rects = tandem::app::shell::layout::rects(&harness.ctx);
    let screen = harness.ctx.content_rect();
    for name in ["controls", "campbell", "mode_shape", "response", "lower"] {
        let rect = rects.get(name).unwrap_or_else(|| panic!("{name} shown"));
        assert!(
            screen.expand(1.0).contains_rect(rect),
            "{name}: {rect:?} in {screen:?}"
        );
        if let Some(plot) = rects.get(&format!("{name}.plot")) {
            assert!(
                rect.expand(0.5).contains_rect(plot),
                "{screen:?}: {name}.plot: {plot:?} in {rect:?}"
            );
        }
    }
}

#[test]
fn the_mode_shape_is_the_machine_or_the_papers_line_and_says_how_slow_it_plays() {
    use tandem::app::ShapeView;
    let mut harness = harness();
    assert_eq!(harness.state().views.mode_shape.view, ShapeView::Machine);
    harness.get_by_label("as in fig. 3").click();
    harness.run();
    assert_eq!(harness.state().views.mode_shape.view, ShapeView::Sigma);
    harness.get_by_label("machine").click();
    harness.run();
    harness.get_by_label("Play").click();
    harness.run_steps(3);
    // Mode 1 at 30.326 rad/s is 4.83 Hz: one cycle in 2 s is 9.65 times slower.
    let mode = &harness.state().analysis().expect("analysis").modes.elastic[0];
    let hertz = mode.frequency / std::f64::consts::TAU;
    let _ = harness.get_by_label(&format!(
        "slowed {:.0}×: mode 1 ({hertz:.2} Hz) takes 2 s a cycle",
        hertz * 2.0
    ));
}

/// The analysis computes the optional parts the panels shown draw, and no more: figs. 4–5
/// with the Trends tab, the blades re-solved at Ω with the Structure tab; a design pinned on
/// another tab still keeps its figs. 4–5.
#[test]
fn the_analysis_computes_what_is_shown() {
    use tandem::app::LowerTab;
    let mut harness = harness();
    let parts = |harness: &Harness<'_, TandemApp>| {
        let analysis = harness.state().analysis().expect("analysis");
        (
            analysis.settings.parts,
            analysis.outputs.fuselage_trend.values.len(),
        )
    };
    let (shown, points) = parts(&harness);
    assert!(shown.trends && !shown.structure_at_speed, "{shown:?}");
    assert!(points > 0);
    harness.state_mut().views.lower.tab = LowerTab::Modes;
    harness.run_steps(2);
    let (shown, points) = parts(&harness);
    assert!(!shown.trends && !shown.structure_at_speed, "{shown:?}");
    assert_eq!(points, 0, "no fig. 4 off the Trends tab");
    harness.get_by_label("Pin this design").click();
    harness.run_steps(2);
    let pins = harness.state().pins();
    assert_eq!(pins.len(), 1);
    assert!(
        !pins[0].outputs.fuselage_trend.values.is_empty(),
        "the pin keeps fig. 4"
    );
}

/// Playing the forced motion with an absorber draws every frame and solves nothing: the
/// analysis, the forced motion and the absorber's tuning and stroke are the compute layer's,
/// made again only when what they depend on changes (a slider moved).
#[test]
fn playing_the_forced_motion_solves_nothing() {
    use tandem::app::Motion;
    let mut harness = harness();
    harness.get_by_label("Absorbers (none)").click();
    harness.run();
    harness
        .get_by_label(tandem::app::controls::absorbers::ADD)
        .click();
    harness.run_steps(3);
    assert_eq!(harness.state().helicopter().model.absorbers.len(), 1);
    harness.state_mut().views.mode_shape.motion = Motion::Forced;
    harness.state_mut().views.mode_shape.playing = true;
    harness.run_steps(3);
    let before = harness.state().made();
    harness.run_steps(30);
    assert_eq!(
        harness.state().made(),
        before,
        "nothing solved while playing"
    );
    let _ = harness.get_by_label_contains("stroke at ω = ");
    // A slider moved is one analysis and one set of queries.
    let mut parameters = harness.state().state.parameters;
    parameters.rotor_speed += 1.0;
    harness.state_mut().state.parameters = parameters;
    harness.run_steps(3);
    let after = harness.state().made();
    assert_eq!(after.analyses, before.analyses + 1);
    assert_eq!(after.queries, before.queries + 1);
}

#[test]
fn clicking_the_response_shows_the_forced_motion_there() {
    use tandem::app::Motion;
    let mut harness = harness();
    let (low, high) = (
        recorded(&harness, "response.forcing_min"),
        recorded(&harness, "response.forcing_max"),
    );
    let at = |w: f64| egui::pos2(low.x + (high.x - low.x) * (w / 200.0) as f32, low.y);
    harness.drag_at(at(72.0));
    harness.drop_at(at(72.0));
    harness.run();
    let app = harness.state();
    let picked = app.state.forcing_frequency.expect("ω picked");
    assert!((picked - 72.0).abs() <= 0.5, "{picked}");
    assert_eq!(app.views.mode_shape.motion, Motion::Forced);
    // Near mode 3 (72.4 rad/s) the forced motion is mostly mode 3.
    let _ = harness.get_by_label(&format!(
        "Forced at ω = {picked:.2} rad/s, case I (unit force at the front hub)"
    ));
    let shares = harness.query_by_label_contains("modal energy: mode 3");
    assert!(shares.is_some(), "mode 3 leads at {picked}");
    // Back to the blade passage: 3P = 90 rad/s at Ω = 30.
    harness.get_by_label("at blade passage").click();
    harness.run();
    assert_eq!(harness.state().state.forcing_frequency, None);
    let _ = harness
        .get_by_label("Forced at ω = 90.00 rad/s (3P), case I (unit force at the front hub)");
    harness.get_by_label("mode").click();
    harness.run();
    harness.get_by_label("show uncoupled").click();
    harness.run();
    // Mode 1 is the flapping of the blades, uncoupled at Ω.
    assert!(
        harness
            .query_by_label_contains("faint: blade flapping alone, uncoupled at 30.00 rad/s")
            .is_some()
    );
}

/// The app with the example with structural tables opened from the Structure tab.
fn structure_example() -> Harness<'static, TandemApp> {
    let mut harness = harness();
    harness.get_by_label("Structure").click();
    harness.run();
    harness
        .get_by_label("Open the example with structural tables")
        .click();
    harness.run_steps(2);
    harness
}

#[test]
fn the_structure_tab_opens_the_example_and_shows_its_modes() {
    let mut harness = structure_example();
    let app = harness.state();
    assert!(app.state.model.rotor.front.structure.is_some(), "imported");
    let structure = app
        .analysis()
        .and_then(|a| a.structure.as_ref())
        .expect("analysed");
    assert!(structure.convergence.is_some());
    let rects = tandem::app::shell::layout::rects(&harness.ctx);
    for name in ["structure.convergence", "structure.component_modes"] {
        assert!(rects.get(name).is_some(), "{name} drawn");
    }
    // The Campbell diagram overlays the Southwell form against the exact blades.
    let _ = harness.get_by_label("exact blades");
    let _ = harness.get_by_label("from structure, Southwell");
    // The flapping row: 1P exactly.
    let _ = harness
        .get_all_by_label("flapping")
        .next()
        .expect("flapping rows");
    // Two fuselage modes and three of each blade on the Campbell overlay: 5 + 2 + 3 + 3
    // coordinates, 11 elastic frequencies at Ω = 30.
    for (label, n) in [("fuselage", 2.0), ("front", 3.0), ("rear", 3.0)] {
        harness
            .get_by_role_and_label(Role::SpinButton, label)
            .set_value_accesskit(n);
        harness.run_steps(2);
    }
    let counts = tandem::solver::synthesis::BendingModes {
        fuselage: 2,
        front: 3,
        rear: 3,
    };
    let overlay = harness
        .state()
        .analysis()
        .and_then(|a| a.structure.as_ref())
        .and_then(|s| s.campbell.as_ref())
        .expect("overlay")
        .clone();
    assert_eq!(overlay.bending_modes, counts);
    assert_eq!(harness.state().state.bending_modes, counts);
    let k = overlay
        .rotor_speeds
        .iter()
        .position(|w| *w == 30.0)
        .expect("Ω = 30 sampled");
    assert_eq!(overlay.southwell[k].len(), 11);
    // The coupled modes at Ω with those counts: click one and it is drawn, with the response
    // of the synthesis beside the paper's; a mode of the paper's list takes over again.
    let coupled = harness
        .state()
        .analysis()
        .and_then(|a| a.structure.as_ref())
        .and_then(|s| s.coupled.as_ref())
        .expect("coupled modes")
        .clone();
    assert_eq!(coupled.modes.elastic.len(), 11);
    assert_eq!(coupled.southwell, overlay.southwell[k]);
    // Under a one-line header, closed in a panel this short.
    harness
        .get_by_label_contains("coupled modes with N = 2/3/3 per component (13 coordinates)")
        .click();
    harness.run();
    harness.get_by_label("mode 9").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.structural_mode, Some(8));
    let mode = &coupled.modes.elastic[8];
    let _ = harness.get_by_label(&format!(
        "Mode 9 ({:?}) at {:.2} rad/s, N = 2/3/3 per component, exact blades",
        mode.symmetry, mode.frequency
    ));
    let (name, what) = coupled.synthesis.layout().name(mode.dominant);
    let _ = harness.get_by_label(&format!("mostly {name}: {what}"));
    // Beside it, faint, the component mode it is mostly made of, moving alone.
    harness.get_by_label("show uncoupled").click();
    harness.run();
    let alone = coupled.synthesis.uncoupled(&mode.coefficients, 30.0);
    let _ = harness.get_by_label(&format!(
        "faint: {} alone, uncoupled at {:.2} rad/s (coupled {:.2} rad/s)",
        alone.name(),
        alone.frequency,
        mode.frequency
    ));
    let _ = harness.get_by_label("|φ| from structure, N = 2/3/3, exact blades");
    harness.get_by_label_contains("Mode 2  A").click();
    harness.run();
    assert_eq!(harness.state().state.structural_mode, None);
    assert_eq!(harness.state().state.selected_mode, 1);
}

/// Choosing the N-mode model puts it in every plot: the Campbell diagram is its tracked one,
/// the response, trends and margins its own (the solver's, computed here independently), the
/// paper's model a ghost behind; the mode list is its modes, a click draws one; the forced
/// motion is its; ω_f1 and K are greyed out. Back to the given modes, all is the paper's.
#[test]
fn the_n_mode_model_can_be_shown_in_every_plot() {
    use egui_kittest::kittest::NodeT as _;
    use tandem::analysis::{Shown, analyse};
    use tandem::solver::synthesis::{BendingModes, structural_model, synthesis_campbell};
    let mut harness = structure_example();
    harness
        .get_by_role_and_label(Role::SpinButton, "fuselage")
        .set_value_accesskit(3.0);
    for label in ["front", "rear"] {
        harness
            .get_by_role_and_label(Role::SpinButton, label)
            .set_value_accesskit(3.0);
    }
    harness.run_steps(2);
    let given = harness.state().analysis().expect("analysis").clone();
    assert_eq!(given.shown, Shown::Given);
    harness.get_by_label("from structure, N = 3").click();
    harness.run_steps(2);
    let counts = BendingModes::all(3);
    let app = harness.state();
    let analysis = app.analysis().expect("analysis");
    assert_eq!(analysis.shown, Shown::Structure(counts));
    let model = structural_model(app.helicopter(), counts).expect("model");
    let (lo, hi) = analysis.settings.rotor_speed_range;
    let speeds = solver::linspace(lo, hi, analysis.settings.campbell_points);
    let expected = synthesis_campbell(app.helicopter(), &model, &speeds).expect("campbell");
    assert_eq!(analysis.outputs.campbell, expected);
    assert_eq!(
        analysis.outputs.campbell.tracked.curves.len(),
        5 + 3 * 3 - 2
    );
    // The ghost is the paper model's own analysis.
    let paper = analyse(
        app.helicopter(),
        &analysis.parameters,
        &tandem::analysis::AnalysisSettings {
            basis: tandem::analysis::Basis::Given,
            ..analysis.settings
        },
    )
    .expect("paper");
    assert_eq!(analysis.ghost.as_deref(), Some(&paper.outputs));
    assert_eq!(given.outputs, paper.outputs);
    let modes = model.modes(30.0).expect("modes");
    let response = model
        .response_curve(
            &modes,
            &analysis.settings.response,
            analysis.parameters.structural_damping,
            &analysis.settings.forcing_frequencies(),
        )
        .expect("response");
    assert_eq!(analysis.outputs.response, response);
    // The margins and the 3P response against Ω are the N-mode model's too.
    let band = (
        30.0 * (1.0 - analysis.settings.band),
        30.0 * (1.0 + analysis.settings.band),
    );
    let points = tandem::ranges::MARGIN_POINTS;
    let margins =
        tandem::solver::synthesis::synthesis_margins(app.helicopter(), &model, 30.0, band, points)
            .expect("margins");
    assert_eq!(analysis.outputs.margins.as_ref(), Some(&margins));
    let harmonic = tandem::solver::synthesis::harmonic_response(
        &model,
        &analysis.settings.response,
        analysis.parameters.structural_damping,
        3,
        &solver::linspace(lo, hi, analysis.settings.trend_points),
    )
    .expect("3P");
    assert_eq!(analysis.outputs.rotor_speed_trends.harmonic, harmonic);
    let (analysis_parameters, response_settings) =
        (analysis.parameters, analysis.settings.response);
    let ghost_key = harness
        .get_all_by_label("paper's model (given modes)")
        .count();
    assert!(ghost_key > 0, "the ghost in the keys");
    // The mode list is the N-mode model's: 12 elastic modes; the 9th drawn on a click.
    let ninth = &modes.elastic[8];
    let label = format!("Mode 9  {:?}  {:.3} rad/s", ninth.symmetry, ninth.frequency);
    harness.get_by_label_contains(&label).click();
    harness.run();
    assert_eq!(harness.state().state.selected_mode, 8);
    let _ = harness.get_by_label(&format!(
        "Mode 9 ({:?}) at {:.2} rad/s, N = 3 per component",
        ninth.symmetry, ninth.frequency
    ));
    // The forced motion at blade passage (90 rad/s) is the N-mode model's.
    harness.get_by_label("forced").click();
    harness.run();
    let at_30 = model.modes(30.0).expect("modes");
    let solved = tandem::analysis::Model::Synthesis {
        synthesis: &model,
        modes: &at_30,
        damping: analysis_parameters.structural_damping,
    };
    let forced = tandem::analysis::forced_motion(
        harness.state().helicopter(),
        solved,
        &response_settings,
        90.0,
    )
    .expect("forced");
    let _ =
        harness.get_by_label_contains(&format!("cockpit {:.3e} in/lb", forced.station.amplitude));
    // The modal table lists the N-mode model's coordinates (c3: the rear blade's third mode).
    harness.get_by_label("Modal table").click();
    harness.run();
    assert!(
        harness.get_all_by_label("c3").count() > 0,
        "the N-mode modal table"
    );
    // The sliders of the given modes are greyed out.
    let disabled = |harness: &Harness<'_, TandemApp>| {
        let mut nodes = harness.get_all_by_label("Fuselage ω_f1").peekable();
        assert!(nodes.peek().is_some(), "the ω_f1 slider");
        nodes.all(|n| n.accesskit_node().is_disabled())
    };
    assert!(disabled(&harness));
    harness.get_by_label("given modes").click();
    harness.run_steps(2);
    let back = harness.state().analysis().expect("analysis");
    assert_eq!(back.shown, Shown::Given);
    assert!(back.ghost.is_none());
    assert_eq!(back.outputs, paper.outputs);
    assert!(!disabled(&harness));
}

/// A lesson followed to its end: each step sets its sliders and frames what it points at; the
/// worked answer waits for an answer (A does nothing before); the model's answer, typed or
/// picked, is judged right; then A shows the worked answer, its numbers the solver's. N and B
/// step.
#[test]
fn the_lesson_can_be_followed_to_the_end_answering_each_question() {
    use egui::Key;
    use tandem::app::teaching::lesson::{CHECK, YOUR_ANSWER};
    use tandem::lessons::{Expected, Lesson, render_step};
    let lesson = Lesson::from_toml(tandem::lessons::SHIPPED[0]).expect("the lesson");
    let mut harness = harness();
    harness.key_press(Key::L);
    harness.run();
    for (index, step) in lesson.steps.iter().enumerate() {
        assert_eq!(harness.state().lesson_step(), Some(("tn3849", index + 1)));
        let _ = harness.get_by_label(&format!(
            "Step {} of {}: {}",
            index + 1,
            lesson.steps.len(),
            step.title
        ));
        // The step set its sliders.
        let p = harness.state().state.parameters;
        assert_eq!(
            p,
            step.set.parameters(Parameters::of(&preset())),
            "{}",
            step.title
        );
        // What the step points at is framed, and only that.
        let rects = tandem::app::shell::layout::rects(&harness.ctx);
        let framed: Vec<&str> = ["controls", "campbell", "mode_shape", "response", "lower"]
            .into_iter()
            .filter(|name| rects.get(&format!("highlight.{name}")).is_some())
            .collect();
        assert!(!framed.is_empty(), "{}: nothing highlighted", step.title);
        assert_eq!(framed.len(), step.highlight.len(), "{}", step.title);
        // A forcing frequency in the step shows the forced motion there.
        let app = harness.state();
        assert_eq!(app.state.forcing_frequency, step.set.forcing_frequency);
        let motion = if step.set.forcing_frequency.is_some() {
            tandem::app::Motion::Forced
        } else {
            tandem::app::Motion::Mode
        };
        assert_eq!(app.views.mode_shape.motion, motion, "{}", step.title);
        let shown = render_step(&preset(), step).expect("renders");
        // Not before an answer.
        harness.key_press(Key::A);
        harness.run();
        assert!(
            harness.query_by_label(&shown.answer).is_none(),
            "{}",
            step.title
        );
        match shown.expected.as_ref().expect("a question") {
            Expected::Number { value, .. } => {
                harness.get_by_label(YOUR_ANSWER).click();
                harness.run();
                harness
                    .get_by_label(YOUR_ANSWER)
                    .type_text(&format!("{value:.4}"));
                harness.run();
                harness.get_by_label(CHECK).click();
            }
            Expected::Choice { options, right, .. } => {
                harness.get_by_label(&options[*right]).click();
            }
        }
        harness.run();
        let _ = harness.get_by_label_contains("Right: ");
        harness.key_press(Key::A);
        harness.run();
        let _ = harness.get_by_label(&shown.answer);
        let checked = format!(
            "Checked against the model now: {0} of {0} claims hold.",
            step.claims.len()
        );
        let _ = harness.get_by_label(&checked);
        harness.key_press(Key::N);
        harness.run();
    }
    assert_eq!(
        harness.state().lesson_step(),
        Some(("tn3849", lesson.steps.len()))
    );
    let progress = &harness.state().views.lessons["tn3849"];
    assert_eq!(progress.len(), lesson.steps.len());
    assert!(progress.values().all(|a| a.right));
    harness.key_press(Key::B);
    harness.run();
    assert_eq!(
        harness.state().lesson_step(),
        Some(("tn3849", lesson.steps.len() - 1))
    );
}

/// A wrong answer is said wrong with the model's value, the step stays "not yet right" after
/// leaving it and coming back (kept in the saved state), and Restart forgets the lesson's
/// answers.
#[test]
fn a_wrong_answer_is_judged_kept_and_restart_clears_it() {
    use egui::Key;
    use tandem::app::teaching::lesson::{CHECK, YOUR_ANSWER};
    let mut harness = harness_from("#lesson=tn3849&step=3", [1280.0, 800.0]);
    harness.get_by_label(YOUR_ANSWER).click();
    harness.run();
    harness.get_by_label(YOUR_ANSWER).type_text("35 rad/s");
    harness.run();
    harness.get_by_label(CHECK).click();
    harness.run();
    let _ = harness.get_by_label_contains("Not quite: mode 5 reaches 3P at Ω = ");
    let _ = harness.get_by_label_contains("rad/s; you said 35, ");
    let attempt = harness.state().views.lessons["tn3849"][&2].clone();
    assert_eq!(
        (attempt.answer.as_str(), attempt.right),
        ("35 rad/s", false)
    );
    let saved = harness.state().saved_state().expect("saves");
    assert!(
        saved.contains("35 rad/s"),
        "the saved state keeps the answer"
    );
    harness.key_press(Key::N);
    harness.run();
    harness.key_press(Key::B);
    harness.run();
    let _ = harness.get_by_label_contains("(not yet right)");
    let _ = harness.get_by_label_contains("Not quite: ");
    harness
        .get_by_label(tandem::app::teaching::lesson::MORE)
        .click();
    harness.run();
    harness.get_by_label("Restart").click();
    harness.run();
    assert_eq!(harness.state().lesson_step(), Some(("tn3849", 1)));
    assert!(!harness.state().views.lessons.contains_key("tn3849"));
}

#[test]
fn a_lesson_link_opens_the_app_at_its_step() {
    let app = TandemApp::restore(Some("#lesson=tn3849&step=5"), None).expect("starts");
    assert_eq!(app.lesson_step(), Some(("tn3849", 5)));
    // Step 5 shows mode 4, the antisymmetric mode fig. 4 leaves where it is.
    assert_eq!(app.state.selected_mode, 3);
    let app = TandemApp::restore(Some("lesson=nope"), None).expect("starts");
    assert_eq!(app.lesson_step(), None);
    assert!(app.notice().is_some_and(|n| n.contains("nope")));
}

/// A slider shows the value it is given without moving it: a computed K of 5.198, a rear K
/// unlike the front's, an ω_f1 and a damping between steps stay as they are.
#[test]
fn sliders_do_not_move_values_nobody_touched() {
    let mut harness = harness();
    {
        let p = &mut harness.state_mut().state.parameters;
        p.southwell_front = 5.198;
        p.southwell_rear = 5.31;
        p.fuselage_bending_frequency = 89.07;
        p.structural_damping = 0.1234;
    }
    let before = harness.state().state.parameters;
    harness.run_steps(3);
    assert_eq!(harness.state().state.parameters, before);
    // The rotors' K differ: each has its slider, and setting one leaves the other.
    harness
        .get_by_role_and_label(Role::Slider, "Southwell K_R")
        .set_value_accesskit(7.0);
    harness.run_steps(2);
    let p = harness.state().state.parameters;
    assert_eq!((p.southwell_front, p.southwell_rear), (5.198, 7.0));
    assert!(harness.query_by_label("Southwell K").is_none());
}

/// Messages are kept, each with its own "OK", in the order they came: a second import's message
/// does not replace the first's; "OK" on one removes only it; a message goes once it has been
/// shown for its time.
#[test]
fn every_message_stays_until_dismissed_or_timed_out() {
    let mut harness = harness();
    let text = preset().model.to_toml().expect("export");
    harness
        .state_mut()
        .import_model("first.toml", text.as_bytes());
    harness.state_mut().import_model("second.toml", b"\xff");
    harness.run();
    let texts = |harness: &Harness<'_, TandemApp>| -> Vec<String> {
        let notices = harness.state().notices();
        notices.iter().map(|n| n.text.clone()).collect()
    };
    let shown = texts(&harness);
    assert_eq!(shown.len(), 2, "{shown:?}");
    assert!(shown[0].contains("first.toml") && shown[1].contains("second.toml"));
    // Each has its "OK"; the first one's dismisses the first message alone.
    harness
        .get_all_by_label("OK")
        .next()
        .expect("an OK")
        .click();
    harness.run();
    let left = texts(&harness);
    assert_eq!(left.len(), 1, "{left:?}");
    assert!(left[0].contains("second.toml"));

    let mut notices = tandem::app::Notices::default();
    notices.push("one");
    notices.push("two");
    notices.push("two");
    assert_eq!(notices.all().len(), 2, "a repeat is not added twice");
    let left = notices.expire(100.0).expect("both wait");
    assert!((left - tandem::app::NOTICE_SECONDS).abs() < 1e-9);
    assert_eq!(
        notices.expire(100.0 + left - 1.0).map(|s| s.round()),
        Some(1.0)
    );
    assert_eq!(notices.expire(100.0 + left + 0.1), None);
    assert!(notices.all().is_empty());
}

/// The response panel shows acceleration in g under the force typed, with a criterion line
/// and where the response is above it — the solver's, computed here independently.
#[test]
fn the_response_in_g_against_a_criterion() {
    use tandem::solver::quantity::{Quantity, above_criterion};
    let mut harness = harness();
    harness.get_by_label("acceleration (g)").click();
    harness.run();
    harness.get_by_label("criterion").click();
    harness.run_steps(2);
    let app = harness.state();
    let view = &app.views.response;
    assert_eq!(
        (view.quantity, view.criterion),
        (Quantity::Acceleration, Some(0.1))
    );
    let curve = app.analysis().expect("analysis").outputs.response.clone();
    let shown = Quantity::Acceleration.curve(&curve, 1.0);
    let stretches = above_criterion(&shown.points, 0.1);
    let expected = if stretches.is_empty() {
        "below 0.100 g at every forcing frequency shown".to_owned()
    } else {
        let parts: Vec<String> = stretches
            .iter()
            .map(|(a, b)| format!("{a:.1} rad/s–{b:.1} rad/s"))
            .collect();
        format!("above 0.100 g at {}", parts.join(", "))
    };
    let _ = harness.get_by_label(&expected);
}

/// Case V's "index angle" sets the rear hub's phase: 0° with three blades, opposite (180°).
#[test]
fn the_index_angle_sets_the_rear_phase() {
    let mut harness = harness();
    harness.get_by_label("V").click();
    harness.run();
    harness.get_by_label("index angle").set_value_accesskit(0.0);
    harness.run_steps(2);
    let state = &harness.state().state;
    assert_eq!(state.index_angle, 0.0);
    let forces = state.hub_forces;
    assert!(
        (forces.rear.phase - forces.front.phase - 180.0).abs() < 1e-12,
        "{forces:?}"
    );
}

/// The Absorbers control adds one at the cockpit tuned to 3P: every plot then comes from the
/// given modes with it (one mode more), the helicopter without it faint, equal to the solver's
/// own analysis of that model; "Optimal" puts Den Hartog's tuning against the mode nearest 3P;
/// the stroke is shown; "Remove" gives the paper's model back.
#[test]
fn an_absorber_is_added_tuned_and_removed() {
    use tandem::analysis::{Shown, analyse};
    use tandem::solver::absorber::tune_to_mode;
    let mut harness = harness();
    harness.get_by_label("Absorbers (none)").click();
    harness.run();
    harness.get_by_label("Add an absorber").click();
    harness.run_steps(3);
    let app = harness.state();
    let model = app.state.model.clone();
    assert_eq!(model.absorbers.len(), 1);
    let absorber = model.absorbers[0];
    assert_eq!((absorber.s_over_l, absorber.frequency), (0.0, 90.0));
    let analysis = app.analysis().expect("analysis");
    assert_eq!(analysis.shown, Shown::GivenWithAbsorbers);
    let with = Helicopter::new(&model).expect("valid");
    let expected = analyse(&with, &app.state.parameters, &analysis.settings).expect("analysis");
    assert_eq!(analysis.outputs, expected.outputs);
    let bare = analyse(&preset(), &app.state.parameters, &analysis.settings).expect("bare");
    assert_eq!(analysis.ghost.as_deref(), Some(&bare.outputs));
    assert_eq!(analysis.shown_modes().len(), 7);
    let _ = harness.get_by_label_contains("stroke at ω = 90.0 rad/s");
    harness.get_by_label("Optimal (equal peaks)").click();
    harness.run_steps(3);
    let tuned = harness.state().state.model.absorbers[0];
    let paper = solver::solve(&preset(), &harness.state().state.parameters).expect("modes");
    let t = tune_to_mode(&preset(), &paper, 5, 0.0, absorber.mass).expect("tuning");
    assert_eq!(
        (tuned.frequency, tuned.damping_ratio),
        (t.frequency, t.damping_ratio)
    );
    assert!(t.frequency < 91.85 && t.damping_ratio > 0.0, "{t:?}");
    harness.get_by_label("Remove").click();
    harness.run_steps(3);
    let app = harness.state();
    assert!(app.state.model.absorbers.is_empty());
    let analysis = app.analysis().expect("analysis");
    assert_eq!(analysis.shown, Shown::Given);
    assert!(analysis.ghost.is_none());
}

/// The design map: chosen at 50 × 50 it is computed over frames; a cell is the solver's
/// margin at its design; a click moves the design there (the slider's ω_f1 and the model's ω_e);
/// "Find the nearest design" finds one with the target margin, "Apply" makes it today's and
/// "Undo" gives the one before back.
#[test]
fn the_design_map_is_computed_clicked_and_detuned() {
    use tandem::solver::design::{MapSettings, evaluate};
    let mut harness = harness();
    // 50 × 50 cells from the start (a debug build computes 200 × 200 for seconds).
    harness.state_mut().views.lower.design_map.resolution = 50;
    harness.get_by_label("Design map").click();
    for _ in 0..400 {
        harness.run_steps(1);
        if harness.state().design_map().progress() == Some(1.0) {
            break;
        }
    }
    let map = harness.state().design_map();
    assert_eq!(map.progress(), Some(1.0));
    let (design, cell) = map.cell(10, 30).expect("a cell");
    let h = Helicopter::new(&design.model).expect("valid");
    let settings = MapSettings::blade_passages(&h, 0.05, 5);
    let expected = evaluate(&h, &design.parameters, &settings).expect("margin");
    assert!((cell.margin - expected.margin).abs() <= 1e-9 * expected.margin.max(1.0));
    // A click at three quarters of the plot's width and height.
    let rect = tandem::app::shell::layout::rects(&harness.ctx)
        .get("map.plot")
        .expect("the plot is recorded");
    let at = egui::pos2(
        rect.left() + 0.75 * rect.width(),
        rect.top() + 0.25 * rect.height(),
    );
    harness.hover_at(at);
    harness.run_steps(1);
    harness.drag_at(at);
    harness.drop_at(at);
    harness.run_steps(3);
    let state = &harness.state().state;
    assert!(
        state.parameters.fuselage_bending_frequency > 95.0,
        "{:?}",
        state.parameters
    );
    assert!(
        state.model.engine.mount_frequency > 135.0,
        "{}",
        state.model.engine.mount_frequency
    );
    let before = (state.parameters, state.model.engine.mount_frequency);
    let found = find_nearest_design(&mut harness);
    assert!(found.found && found.margin >= 10.0, "{found:?}");
    harness.get_by_label("Apply").click();
    harness.run_steps(3);
    let state = &harness.state().state;
    assert_eq!(state.parameters.fuselage_bending_frequency, found.values[0]);
    assert_eq!(state.model.engine.mount_frequency, found.values[1]);
    harness.get_by_label("Undo").click();
    harness.run_steps(3);
    let state = &harness.state().state;
    assert_eq!(
        (state.parameters, state.model.engine.mount_frequency),
        before
    );
}

/// The design map's controls: the y axis chosen from its list (the map is then over K), the
/// harmonics typed (the cells are the solver's margins from 3P alone, a bad entry is named and
/// the map kept), the hover readout (both values and the margin of the cell under the pointer),
/// and a varied parameter's bounds edited and then reset.
#[test]
fn the_design_map_takes_its_axes_harmonics_and_bounds() {
    use tandem::solver::design::{DesignParameter, MapSettings, evaluate};
    let mut harness = harness();
    harness.state_mut().views.lower.design_map.resolution = 50;
    harness.get_by_label("Design map").click();
    harness.run_steps(2);
    harness.get_by_label("y axis").click();
    harness.run_steps(2);
    harness
        .get_by_label(DesignParameter::Southwell.label())
        .click();
    harness.run_steps(2);
    let type_harmonics = |harness: &mut Harness<'_, TandemApp>, text: &str| {
        harness
            .get_by_label(tandem::app::panels::design_map::HARMONICS)
            .click();
        harness.run_steps(2);
        harness
            .get_by_label(tandem::app::panels::design_map::HARMONICS)
            .type_text(text);
    };
    type_harmonics(&mut harness, "3P");
    let computed = |harness: &mut Harness<'_, TandemApp>| {
        for _ in 0..400 {
            harness.run_steps(1);
            if harness.state().design_map().progress() == Some(1.0) {
                return;
            }
        }
        panic!("the map was not computed");
    };
    computed(&mut harness);
    assert_eq!(
        harness.state().views.lower.design_map.y,
        DesignParameter::Southwell
    );
    let map = harness.state().design_map();
    let (low, _) = map.cell(0, 0).expect("a cell");
    let (design, cell) = map.cell(20, 40).expect("a cell");
    assert!(design.value(DesignParameter::Southwell) > low.value(DesignParameter::Southwell));
    let h = Helicopter::new(&design.model).expect("valid");
    let mut settings = MapSettings::blade_passages(&h, 0.05, 5);
    settings.harmonics = vec![3];
    let expected = evaluate(&h, &design.parameters, &settings).expect("margin");
    assert_eq!(cell.harmonic, 3);
    assert!((cell.margin - expected.margin).abs() <= 1e-9 * expected.margin.max(1.0));
    // A bad entry is named; the map (from 3P) stays.
    type_harmonics(&mut harness, ", x");
    harness.run_steps(3);
    let _ = harness.get_by_label_contains("harmonics: must be integers within [1, 64]");
    let map = harness.state().design_map();
    assert_eq!(map.progress(), Some(1.0));
    assert_eq!(map.cell(20, 40).expect("kept").1, cell);
    // The hover readout names the cell under the pointer.
    let rect = tandem::app::shell::layout::rects(&harness.ctx)
        .get("map.plot")
        .expect("the plot is recorded");
    harness.hover_at(rect.center());
    harness.run_steps(30);
    let readout = harness
        .get_all_by_label_contains("southwell = ")
        .next()
        .and_then(|node| node.accesskit_node().label())
        .unwrap_or_default();
    assert!(
        readout.contains("fuselage-frequency = ") && readout.contains("margin "),
        "{readout}"
    );
    // A varied parameter's bounds: edited, used, reset.
    harness
        .state_mut()
        .views
        .lower
        .design_map
        .bounds
        .push(tandem::solver::detune::Bound {
            parameter: DesignParameter::FuselageFrequency,
            low: 90.0,
            high: 95.0,
        });
    harness.run_steps(2);
    let found = find_nearest_design(&mut harness);
    assert!((90.0..=95.0).contains(&found.values[0]), "{found:?}");
    harness
        .get_by_label(tandem::app::panels::design_map::VARY)
        .click();
    harness.run_steps(2);
    let from = harness.get_by_label("fuselage-frequency bounds from");
    assert_eq!(from.value().as_deref(), Some("from 90.00"));
    harness.get_by_label("reset").click();
    harness.run_steps(2);
    assert!(harness.state().views.lower.design_map.bounds.is_empty());
}

/// The app restored from `fragment` in a screen of `size` points, after its first frames.
fn harness_from(fragment: &str, size: [f32; 2]) -> Harness<'static, TandemApp> {
    let app = TandemApp::restore(Some(fragment), None).expect("starts");
    let mut harness = Harness::builder()
        .with_size(size)
        .with_context_setup(tandem::app::install_fonts)
        .build_ui_state(|ui, app: &mut TandemApp| app.ui(ui), app);
    harness.run();
    harness
}

/// The lesson's band and the panels it points at, this frame: the band and each highlighted
/// panel inside the screen, and no highlighted panel under the band.
fn assert_lesson_covers_nothing(harness: &Harness<'_, TandemApp>, what: &str) {
    let rects = tandem::app::shell::layout::rects(&harness.ctx);
    let screen = harness.ctx.content_rect().expand(0.5);
    let lesson = rects.get("lesson").expect("the lesson's band");
    assert!(
        screen.contains_rect(lesson),
        "{what}: band {lesson:?} in {screen:?}"
    );
    let highlights: Vec<(&str, egui::Rect)> =
        ["controls", "campbell", "mode_shape", "response", "lower"]
            .into_iter()
            .filter_map(|p| Some((p, rects.get(&format!("highlight.{p}"))?)))
            .collect();
    for (panel, rect) in highlights {
        assert!(
            screen.contains_rect(rect),
            "{what}: {panel} {rect:?} in {screen:?}"
        );
        let overlap = rect.intersect(lesson);
        assert!(
            overlap.width() <= 0.5 || overlap.height() <= 0.5,
            "{what}: the band {lesson:?} covers {panel} {rect:?}"
        );
        // A plot keeps room to be read (the sliders' bar is its own height).
        assert!(
            panel == "controls" || rect.height() >= 150.0,
            "{what}: {panel} squeezed to {rect:?}"
        );
        if panel != "controls" {
            assert_plot_shown(harness, panel, lesson, what);
        }
    }
}

/// The plot of `panel`, a panel a lesson's step points at: inside its panel and on the screen,
/// not under the band (`lesson`), at least 200 × 120 px; in the projector view the panel's
/// chrome above the plot (title, buttons, key) at most a third of its height.
fn assert_plot_shown(
    harness: &Harness<'_, TandemApp>,
    panel: &str,
    lesson: egui::Rect,
    what: &str,
) {
    let rects = tandem::app::shell::layout::rects(&harness.ctx);
    let screen = harness.ctx.content_rect().expand(0.5);
    let around = rects
        .get(panel)
        .unwrap_or_else(|| panic!("{what}: {panel} shown"));
    let plot = rects
        .get(&format!("{panel}.plot"))
        .unwrap_or_else(|| panic!("{what}: {panel}.plot drawn"));
    assert!(
        around.expand(0.5).contains_rect(plot) && screen.contains_rect(plot),
        "{what}: {panel}.plot {plot:?} in {around:?} and {screen:?}"
    );
    let overlap = plot.intersect(lesson);
    assert!(
        overlap.width() <= 0.5 || overlap.height() <= 0.5,
        "{what}: the band {lesson:?} covers {panel}.plot {plot:?}"
    );
    let px = harness.ctx.zoom_factor();
    assert!(
        plot.width() * px >= 199.5 && plot.height() * px >= 119.5,
        "{what}: {panel}.plot {:.0} × {:.0} px",
        plot.width() * px,
        plot.height() * px
    );
    if harness.state().views.presentation {
        let chrome = plot.min.y - around.min.y;
        assert!(
            chrome <= around.height() / 3.0 + 0.5,
            "{what}: {panel}'s chrome {:.0} px of {:.0}",
            chrome * px,
            around.height() * px
        );
    }
}

/// At every size, in the normal and the projector view, at every step of every shipped
/// lesson, with the band shown (the question, then the answer) and hidden, the docked band
/// covers no panel the step points at, and each lies on the screen with its plot readable.
/// One test a view, so that the test threads share the work (the longest of the app's tests).
#[test]
fn the_lesson_never_covers_what_it_points_at() {
    lesson_covers_nothing_at_every_size(false);
}

/// [`the_lesson_never_covers_what_it_points_at`] in the projector view.
#[test]
fn the_lesson_never_covers_what_it_points_at_in_the_projector_view() {
    lesson_covers_nothing_at_every_size(true);
}

fn lesson_covers_nothing_at_every_size(projector: bool) {
    use egui::Key;
    let sizes = [
        [1024.0, 768.0],
        [1366.0, 768.0],
        [1920.0, 1080.0],
        [2560.0, 1440.0],
        [390.0, 844.0],
        [768.0, 1024.0],
    ];
    for name in tandem::lessons::NAMES {
        let steps = tandem::lessons::find(name).expect("shipped").steps.len();
        for size in sizes {
            let mut harness = harness_from(&format!("#lesson={name}"), size);
            if projector {
                harness.key_press(Key::P);
                harness.run();
            }
            for step in 1..=steps {
                let what = format!("{name} step {step} at {size:?}, projector {projector}");
                assert_eq!(harness.state().lesson_step(), Some((name, step)), "{what}");
                assert_lesson_covers_nothing(&harness, &what);
                // The answer, shown, takes the brief's place or its column.
                harness.key_press(Key::A);
                harness.run();
                assert_lesson_covers_nothing(&harness, &format!("{what}, answered"));
                harness.key_press(Key::N);
                harness.run();
            }
            // Hidden to its title line, back through the steps.
            harness
                .get_by_label(tandem::app::teaching::lesson::HIDE)
                .click();
            harness.run();
            for step in (1..=steps).rev() {
                let what = format!("{name} step {step} at {size:?}, projector {projector}, hidden");
                assert_eq!(harness.state().lesson_step(), Some((name, step)), "{what}");
                assert_lesson_covers_nothing(&harness, &what);
                harness.key_press(Key::B);
                harness.run();
            }
        }
    }
}

/// The projector view at 1024 × 768 with a lesson: the header one row; with the band hidden
/// to its title line the two plots take at least 60 % of the screen, and "Show" brings the
/// band back.
#[test]
fn the_projector_view_gives_the_plots_the_screen_when_the_lesson_is_hidden() {
    use egui::Key;
    let mut harness = harness_from("#lesson=tn3849&step=3", [1024.0, 768.0]);
    harness.key_press(Key::P);
    harness.run();
    let height = |harness: &Harness<'_, TandemApp>, name: &str| {
        tandem::app::shell::layout::rects(&harness.ctx)
            .get(name)
            .unwrap_or_else(|| panic!("{name} recorded"))
            .height()
    };
    let spacing = harness.ctx.style_of(harness.ctx.theme()).spacing.clone();
    let row = spacing.interact_size.y + spacing.item_spacing.y;
    assert!(
        height(&harness, "tabs") < 1.5 * row,
        "the header is one row"
    );
    let open = height(&harness, "lesson");
    harness
        .get_by_label(tandem::app::teaching::lesson::HIDE)
        .click();
    harness.run();
    let hidden = height(&harness, "lesson");
    assert!(hidden < 1.5 * row && hidden < open, "{hidden} < {open}");
    let rects = tandem::app::shell::layout::rects(&harness.ctx);
    let screen = harness.ctx.content_rect().area();
    let plots: f32 = ["campbell", "mode_shape"]
        .iter()
        .map(|p| rects.get(p).expect("shown").area())
        .sum();
    assert!(
        plots >= 0.6 * screen,
        "plots {:.0} % of the screen",
        100.0 * plots / screen
    );
    harness
        .get_by_label(tandem::app::teaching::lesson::SHOW)
        .click();
    harness.run();
    assert_eq!(height(&harness, "lesson"), open);
}

/// A file dropped on the window, as the integration hands it over.
#[derive(Debug)]
struct Dropped {
    path: std::path::PathBuf,
    bytes: Vec<u8>,
}

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.path
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.bytes.clone())
    }
}

fn drop_file(harness: &mut Harness<'_, TandemApp>, name: &str, text: &str) {
    let file = Dropped {
        path: name.into(),
        bytes: text.as_bytes().to_vec(),
    };
    harness
        .input_mut()
        .dropped_files
        .push(std::sync::Arc::new(file));
    harness.run();
}

/// A lecturer's own lesson: dropped on the page it opens, its claims checked against the model
/// (one that the model does not bear out is said, naming the step and claim); "Share" makes a
/// link that carries the lesson itself, and the link opens it at its step; a malformed file is
/// refused with the step and field named, and the app keeps going.
#[test]
fn a_lesson_file_is_dropped_checked_and_shared_by_link() {
    let own = tandem::lessons::SHIPPED[0]
        .replacen("name = \"tn3849\"", "name = \"my-lesson\"", 1)
        .replacen(
            "title = \"What NACA TN 3849 found\"",
            "title = \"My own lesson\"",
            1,
        );
    let mut harness = harness();
    drop_file(&mut harness, "my.lesson.toml", &own);
    assert_eq!(harness.state().lesson_step(), Some(("my-lesson", 1)));
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(notice.contains("its 8 steps' claims hold"), "{notice}");
    // A link carrying it, at step 3.
    harness.key_press(egui::Key::N);
    harness.key_press(egui::Key::N);
    harness.run();
    harness
        .get_by_label(tandem::app::teaching::lesson::MORE)
        .click();
    harness.run();
    harness.get_by_label("Share").click();
    harness.run();
    let link = harness.state().link().expect("a link").to_owned();
    let fragment = link.split_once('#').map_or(link.as_str(), |(_, f)| f);
    assert!(
        fragment.starts_with("lesson-file=") && fragment.ends_with("&step=3"),
        "{fragment}"
    );
    let opened = TandemApp::restore(Some(fragment), None).expect("starts");
    assert_eq!(opened.lesson_step(), Some(("my-lesson", 3)));
    // A claim the model does not bear out is shown, not accepted silently.
    let false_claim = own.replacen(
        r#"{ claim = "mode_symmetry", mode = 5, symmetry = "S" }"#,
        r#"{ claim = "mode_symmetry", mode = 5, symmetry = "A" }"#,
        1,
    );
    drop_file(&mut harness, "false.lesson.toml", &false_claim);
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.contains("step 3, claim 4: does not hold"),
        "{notice}"
    );
    // A malformed one: refused by step and field, the lesson open before stays.
    let bad = own.replacen("question = \"Raise", "questoin = \"Raise", 1);
    drop_file(&mut harness, "bad.lesson.toml", &bad);
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.contains("was not used: step 3: unknown field `questoin`"),
        "{notice}"
    );
    assert_eq!(
        harness.state().lesson_step().map(|(n, _)| n),
        Some("my-lesson")
    );
}

/// "Pin this design" keeps today's design: after ω_f1 is raised the pin says what differs, the
/// mode list gives each mode's pinned frequency and the change (the solver's), the Campbell
/// diagram, the response and the trends key it; at most three pins; "Unpin" drops one.
#[test]
fn a_pinned_design_is_compared_with_todays() {
    let mut harness = harness();
    harness.get_by_label("Pin this design").click();
    harness.run();
    harness
        .get_by_role_and_label(Role::Slider, FUSELAGE)
        .set_value_accesskit(110.0);
    harness.run();
    let _ = harness.get_by_label("pin 1: ω_f1 89.2 (now 110.0)");
    let before = solver::solve(&preset(), &Parameters::of(&preset())).expect("solves");
    let after = solver::solve(
        &preset(),
        &Parameters::of(&preset()).with_fuselage_bending_frequency(110.0),
    )
    .expect("solves");
    let f = |modes: &tandem::Modes, n: usize| {
        modes
            .elastic
            .iter()
            .find(|m| m.number == n)
            .expect("mode")
            .frequency
    };
    let change = 100.0 * (f(&after, 5) / f(&before, 5) - 1.0);
    let _ = harness.get_by_label(&format!("pin 1: {:.2}, {change:+.1} %", f(&before, 5)));
    // In the keys of the Campbell diagram, the response and the trends' plots.
    assert!(harness.get_all_by_label("pin 1").count() >= 2);
    harness.get_by_label("Pin this design").click();
    harness.run();
    harness.get_by_label("Pin this design").click();
    harness.run();
    let _ = harness.get_by_label("pin 3: as now");
    assert!(
        harness
            .get_by_label("Pin this design")
            .accesskit_node()
            .is_disabled()
    );
    harness.get_by_label("Unpin 1").click();
    harness.run();
    assert!(
        harness
            .query_by_label("pin 1: ω_f1 89.2 (now 110.0)")
            .is_none()
    );
    let _ = harness.get_by_label("pin 2: as now");
}

/// A step that sets the blade count changes both rotors' blades in the model (the plots follow:
/// the mode list is the solver's with those blades), and a step of the preset's count puts them
/// back.
#[test]
fn a_lessons_blade_count_is_the_models() {
    use egui::Key;
    let mut harness = harness_from("#lesson=blade-count&step=2", [1280.0, 800.0]);
    let blades = |h: &Harness<'_, TandemApp>| {
        let rotor = &h.state().helicopter().model.rotor;
        (rotor.front.blades, rotor.rear.blades)
    };
    assert_eq!(blades(&harness), (4, 4));
    let mut model = preset().model.clone();
    model.rotor.front.blades = 4;
    model.rotor.rear.blades = 4;
    let four = Helicopter::new(&model).expect("valid");
    let p = Parameters::of(&four).with_rotor_speed(30.0);
    assert_readouts_of(&harness, &solver::solve(&four, &p).expect("solves"));
    harness.key_press(Key::N);
    harness.run();
    assert_eq!(blades(&harness), (2, 2));
    harness.key_press(Key::N);
    harness.run();
    assert_eq!(blades(&harness), (3, 3));
}

/// The rotor speed in [15, 45] rad/s at which mode `number` meets 3Ω, by bisection on the
/// solver (independent of the lessons' own search).
fn crossing_of_3p(number: usize) -> f64 {
    let h = preset();
    let gap = |omega: f64| {
        let modes = solver::solve(&h, &Parameters::of(&h).with_rotor_speed(omega)).unwrap();
        let mode = modes.elastic.iter().find(|m| m.number == number).unwrap();
        mode.frequency - 3.0 * omega
    };
    let (mut low, mut high) = (15.0, 45.0);
    assert!(gap(low) > 0.0 && gap(high) < 0.0);
    for _ in 0..60 {
        let mid = 0.5 * (low + high);
        if gap(mid) > 0.0 {
            low = mid
        } else {
            high = mid
        }
    }
    0.5 * (low + high)
}

/// A lecturer writes a lesson in the app: records steps from what the app shows, points one at
/// the Campbell diagram by clicking the diagram, asks for the Ω at which mode 5 meets 3P,
/// reorders and deletes steps, previews (the value from the solver, a student's answer judged
/// by it) and shares it as a link that reopens the lesson; the draft is kept in the saved state.
#[test]
fn a_lesson_is_written_in_the_app_previewed_and_shared() {
    use tandem::app::teaching::lesson::{CHECK, YOUR_ANSWER};
    use tandem::app::teaching::writer;
    let mut harness = harness_of_size([1366.0, 768.0]);
    // Below the mode list: scrolled to, as a user would.
    harness.get_by_label("Write a lesson").scroll_to_me();
    harness.run();
    harness.get_by_label("Write a lesson").click();
    harness.run();
    let _ = harness.get_by_label_contains("Not yet a lesson: step: 1 to 40 steps, got 0");
    harness.get_by_label(writer::RECORD).click();
    harness.run();
    for (field, text) in [
        ("step title", "Mode 5 and 3P"),
        ("question", "At which Ω does mode 5 meet 3P?"),
        (
            "worked answer ({expected} prints the answer's value)",
            "At {expected:.1} rad/s.",
        ),
    ] {
        harness
            .get_by_role_and_label(Role::TextInput, field)
            .click();
        harness.run();
        harness
            .get_by_role_and_label(Role::TextInput, field)
            .type_text(text);
        harness.run();
    }
    harness.run();
    choose(
        &mut harness,
        "answer judged by",
        "the Ω where a mode meets nP",
    );
    // Pointed at the Campbell diagram by clicking it.
    harness.get_by_label(writer::PICK).click();
    harness.run();
    harness
        .get_by_label("Campbell: click to point here")
        .click();
    harness.run();
    let _ = harness.get_by_label("Campbell: pointed at (click: no longer)");
    harness.get_by_label(writer::PICK).click();
    harness.run();
    // A second step at another Ω; moved up, then deleted.
    harness.state_mut().state.parameters.rotor_speed = 25.0;
    harness.run();
    harness.get_by_label(writer::RECORD).click();
    harness.run();
    let _ = harness.get_by_label_contains("sets: Ω 25.0, ω_f1 ");
    harness.get_all_by_label("Up").last().unwrap().click();
    harness.run();
    let draft = &harness.state().views.writer;
    assert_eq!((draft.steps[0].recorded.omega, draft.selected), (25.0, 0));
    harness.get_by_label("Delete step 1").click();
    harness.run();
    let draft = harness.state().views.writer.clone();
    assert_eq!(draft.steps.len(), 1);
    let step = &draft.steps[0];
    assert!(step.title.ends_with("Mode 5 and 3P"), "{}", step.title);
    assert_eq!(step.highlight, [tandem::app::flow::state::Panel::Campbell]);
    assert_eq!(step.recorded.omega, 30.0);
    assert!(
        harness
            .state()
            .saved_state()
            .unwrap()
            .contains("Mode 5 and 3P")
    );
    // Previewed: the lesson opens, its value is the solver's, an answer is judged by it.
    harness.get_by_label(writer::PREVIEW).click();
    harness.run();
    assert_eq!(harness.state().lesson_step(), Some(("my-lesson", 1)));
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(notice.contains("its 1 steps' claims hold"), "{notice}");
    harness.get_by_label(YOUR_ANSWER).click();
    harness.run();
    harness.get_by_label(YOUR_ANSWER).type_text("35");
    harness.run();
    harness.get_by_label(CHECK).click();
    harness.run();
    let crossing = crossing_of_3p(5);
    let said = format!("Not quite: mode 5 reaches 3P at Ω = {crossing:.2} rad/s; you said 35");
    let _ = harness.get_by_label_contains(&said);
    harness.get_by_label("Show the answer (A)").click();
    harness.run();
    let _ = harness.get_by_label_contains(&format!("At {crossing:.1} rad/s."));
    // Shared: the link carries the lesson and reopens it.
    harness.get_by_label("Share link").click();
    harness.run();
    let link = harness.state().link().expect("a link").to_owned();
    let fragment = link.split_once('#').map_or(link.as_str(), |(_, f)| f);
    let opened = TandemApp::restore(Some(fragment), None).expect("starts");
    assert_eq!(opened.lesson_step(), Some(("my-lesson", 1)));
}

/// Everything a step records reads back from the draft's TOML as the lesson's settings, and
/// each answer rule as the quantity the students are judged by (the writer's file and the
/// lessons' reader agree field by field); a draft beyond a limit is refused by step and field.
#[test]
fn a_drafts_toml_reads_back_as_the_lesson_it_records() {
    use tandem::app::teaching::writer::{
        Draft, DraftClaim, DraftOption, DraftQuantity, DraftStep, Recorded, Rule,
    };
    use tandem::lessons::{Claim, Expect, Hub, Lesson, Quantity, Slider};
    use tandem::model::Absorber;
    use tandem::solver::response::{HubForces, Method};
    use tandem::solver::{Coordinate, Symmetry};
    let recorded = Recorded {
        omega: 28.5,
        fuselage_frequency: 95.25,
        southwell: 7.125,
        case: LoadCase::V,
        hub_forces: Some(HubForces::DEFAULT),
        mode: Some(4),
        forcing_frequency: Some(85.5),
        method: Method::Full,
        absorber: Some(Absorber {
            s_over_l: 0.1,
            mass: 0.02,
            frequency: 90.0,
            damping_ratio: 0.05,
        }),
        blades: Some(4),
    };
    let rules = [
        Rule::OnDemand,
        Rule::Frequency {
            mode: 3,
            tolerance: 1.5,
        },
        Rule::Crossing {
            mode: 5,
            n: 3,
            tolerance: 2.0,
        },
        Rule::Response {
            frequency: 80.0,
            tolerance: 10.0,
        },
        Rule::Choice {
            what: "the engine moves most in".into(),
            options: [5, 6]
                .map(|mode| DraftOption {
                    label: format!("mode {mode}"),
                    claim: DraftClaim::Dominant {
                        mode,
                        coordinate: Coordinate::Wf,
                    },
                })
                .to_vec(),
        },
    ];
    // A claim of each kind the writer states, as it writes them and as a lesson reads them.
    let frequency5 = DraftQuantity::Frequency { mode: 5 };
    let drafted = vec![
        DraftClaim::Within {
            a: frequency5,
            b: DraftQuantity::Response { frequency: 90.0 },
            percent: 5.0,
        },
        DraftClaim::Less {
            a: DraftQuantity::Participation {
                mode: 4,
                hub: Hub::Rear,
            },
            b: DraftQuantity::Share {
                mode: 6,
                coordinate: Coordinate::B1,
            },
        },
        DraftClaim::Rises {
            quantity: DraftQuantity::UncoupledBlade,
            vary: Slider::Omega,
            from: 20.0,
            to: 30.0,
        },
        DraftClaim::ModeSymmetry {
            mode: 5,
            symmetry: Symmetry::S,
        },
        DraftClaim::Peak {
            from: 85.0,
            to: 95.0,
            present: true,
        },
    ];
    let settings = tandem::lessons::Settings::default;
    let claims = vec![
        Claim::Within {
            a: Quantity::Frequency {
                mode: 5,
                at: settings(),
            },
            b: Quantity::Response {
                case: LoadCase::V,
                hub_forces: HubForces::DEFAULT,
                frequency: 90.0,
                at: settings(),
            },
            percent: 5.0,
        },
        Claim::Less {
            a: Quantity::Participation {
                mode: 4,
                hub: Hub::Rear,
                at: settings(),
            },
            b: Quantity::Share {
                mode: 6,
                coordinate: Coordinate::B1,
                at: settings(),
            },
        },
        Claim::Rises {
            quantity: Quantity::UncoupledBlade { at: settings() },
            from: tandem::lessons::Settings {
                omega: Some(20.0),
                ..settings()
            },
            to: tandem::lessons::Settings {
                omega: Some(30.0),
                ..settings()
            },
        },
        Claim::ModeSymmetry {
            mode: 5,
            symmetry: Symmetry::S,
            at: settings(),
        },
        Claim::Peak {
            case: LoadCase::V,
            from: 85.0,
            to: 95.0,
            present: true,
            at: settings(),
        },
    ];
    let draft = Draft {
        steps: rules
            .iter()
            .map(|rule| DraftStep {
                title: "A step".into(),
                brief: "Short.".into(),
                answer: "It is {expected:.2}.".into(),
                highlight: vec![tandem::app::flow::state::Panel::Lower],
                recorded,
                rule: rule.clone(),
                claims: drafted.clone(),
                ..DraftStep::default()
            })
            .collect(),
        ..Draft::default()
    };
    let text = draft.to_toml().unwrap();
    let lesson = Lesson::from_toml(&text);
    // "{expected}" names nothing in a step judged on demand: refused by step and field.
    assert_eq!(
        lesson.as_ref().err().map(String::as_str),
        Some("step 1, answer: no value named “expected”"),
        "{text}"
    );
    let mut draft = draft;
    draft.steps[0].answer = "Shown on demand.".into();
    draft.steps[4].answer = "Mode 6.".into();
    let lesson = Lesson::from_toml(&draft.to_toml().unwrap()).unwrap();
    for (step, rule) in lesson.steps.iter().zip(rules) {
        let set = step.set;
        assert_eq!(
            (set.omega, set.fuselage_frequency, set.southwell, set.case),
            (Some(28.5), Some(95.25), Some(7.125), Some(LoadCase::V))
        );
        assert_eq!(
            (set.hub_forces, set.mode, set.forcing_frequency, set.method),
            (
                Some(HubForces::DEFAULT),
                Some(4),
                Some(85.5),
                Some(Method::Full)
            )
        );
        assert_eq!((set.absorber, set.blades), (recorded.absorber, Some(4)));
        assert_eq!(step.brief.as_deref(), Some("Short."));
        assert_eq!(step.highlight, [tandem::lessons::Look::Trends]);
        assert_eq!(step.claims, claims);
        let value = match &step.expect {
            None => None,
            Some(Expect::Number {
                value, tolerance, ..
            }) => Some((value.as_ref().clone(), *tolerance)),
            Some(Expect::Choice { options, what }) => {
                assert_eq!(what, "the engine moves most in");
                let labels: Vec<&str> = options.iter().map(|o| o.label.as_str()).collect();
                assert_eq!(labels, ["mode 5", "mode 6"]);
                assert_eq!(
                    options[1].claim,
                    Claim::Dominant {
                        mode: 6,
                        coordinate: Coordinate::Wf,
                        at: settings(),
                    }
                );
                None
            }
        };
        let frequency = |mode| Quantity::Frequency {
            mode,
            at: tandem::lessons::Settings::default(),
        };
        match rule {
            Rule::OnDemand | Rule::Choice { .. } => assert_eq!(value, None),
            Rule::Frequency { .. } => assert_eq!(value, Some((frequency(3), 1.5))),
            Rule::Crossing { .. } => {
                let Some((
                    Quantity::Crossing {
                        mode, n, from, to, ..
                    },
                    2.0,
                )) = value
                else {
                    panic!("{value:?}")
                };
                assert_eq!((mode, n, from, to), (5, 3.0, 14.25, 42.75));
            }
            Rule::Response { .. } => {
                let Some((
                    Quantity::Response {
                        case,
                        frequency,
                        hub_forces,
                        ..
                    },
                    10.0,
                )) = value
                else {
                    panic!("{value:?}")
                };
                assert_eq!(
                    (case, frequency, hub_forces),
                    (LoadCase::V, 80.0, HubForces::DEFAULT)
                );
            }
        }
    }
    // Beyond a limit: named by step and field.
    draft.steps[2].brief = "x".repeat(171);
    let refused = Lesson::from_toml(&draft.to_toml().unwrap()).unwrap_err();
    assert_eq!(refused, "step 3, brief: at most 170 characters, got 171");
}

/// The writer is docked beside the plots, never over them (they shrink), from 1024 × 768 up;
/// on a phone it takes the screen in place of the plot, and Close gives it back.
#[test]
fn the_writer_sits_beside_the_plots_and_takes_a_phones_screen() {
    use tandem::app::shell::layout;
    for size in [[1024.0, 768.0], [1920.0, 1080.0], [390.0, 844.0]] {
        let mut harness = harness_of_size(size);
        harness.state_mut().views.writer_open = true;
        harness.run();
        harness
            .get_by_label(tandem::app::teaching::writer::RECORD)
            .click();
        harness.run();
        let rects = layout::rects(&harness.ctx);
        let writer = rects.get("writer").expect("the writer's rectangle");
        let screen = harness.ctx.content_rect();
        assert!(screen.contains_rect(writer), "{size:?}: {writer:?}");
        let plots = ["campbell", "mode_shape", "response", "lower"];
        let shown: Vec<_> = plots.iter().filter_map(|p| rects.get(p)).collect();
        if size[0] < 500.0 {
            assert!(shown.is_empty(), "{size:?}: a phone shows the writer alone");
            // No panel to click there: they are ticked.
            assert!(
                harness
                    .query_by_label(tandem::app::teaching::writer::PICK)
                    .is_none()
            );
            let _ = harness.get_by_label("campbell");
        } else {
            assert_eq!(shown.len(), 4, "{size:?}");
            for plot in shown {
                assert!(!plot.intersects(writer.shrink(1.0)), "{size:?}: {plot:?}");
                assert!(
                    plot.width() >= 200.0,
                    "{size:?}: {plot:?} beside {writer:?}"
                );
            }
        }
        harness.get_by_label("Close").click();
        harness.run();
        assert!(!harness.state().views.writer_open);
        assert_eq!(
            harness.state().views.writer.steps.len(),
            1,
            "the draft is kept"
        );
    }
}

/// Clicks "Find the nearest design" and returns what the detuning found.
fn find_nearest_design(harness: &mut Harness<'_, TandemApp>) -> tandem::solver::detune::Detuned {
    harness.get_by_label("Find the nearest design").click();
    harness.run_steps(2);
    let map = harness.state().design_map();
    map.detuned().cloned().unwrap_or_else(|| panic!("{map:?}"))
}

/// A claim written in the app is checked by the solver as it is written: a true one holds, a
/// false one says why and keeps the draft from Preview and Save, naming its step and claim; a
/// choice's options are written with the claims that make each right, exactly one holding.
#[test]
fn the_writer_writes_claims_and_options_the_solver_checks() {
    use tandem::app::teaching::writer;
    let mut harness = harness_of_size([1366.0, 768.0]);
    harness.get_by_label("Write a lesson").scroll_to_me();
    harness.run();
    harness.get_by_label("Write a lesson").click();
    harness.run();
    harness.get_by_label(writer::RECORD).click();
    harness.run();
    harness.get_by_label("Add a claim").click();
    harness.run();
    // The new claim: mode 5's frequency above 3P, which holds at Ω = 30.
    let _ = harness.get_by_label("holds in the model");
    let _ = harness.get_by_label(writer::PREVIEW);
    choose(&mut harness, "claim", "is below");
    let _ = harness.get_by_label_contains("does not hold: 9.1846e1 against 9.0000e1");
    let _ = harness.get_by_label_contains("Not yet a lesson: step 1, claim 1: does not hold");
    assert!(harness.query_by_label(writer::PREVIEW).is_none());
    harness.get_by_label("Remove claim 1").click();
    harness.run();
    choose(&mut harness, "answer judged by", "one of a few options");
    // Its options: the engine's motion the largest coordinate of mode 5 (no) or mode 6 (yes).
    assert_eq!(harness.get_all_by_label("holds in the model").count(), 1);
    let _ = harness.get_by_label_contains("does not hold: mode 5's largest coordinate is c1");
    harness.get_by_label("Add an option").scroll_to_me();
    harness.run();
    harness.get_by_label("Add an option").click();
    harness.run();
    // Three options, two of them right: refused until one is changed.
    let _ = harness.get_by_label_contains("exactly one option's claim must hold, 2 do");
    harness.get_by_label("Remove option 3").click();
    harness.run();
    harness.get_by_label(writer::PREVIEW).scroll_to_me();
    harness.run();
    harness.get_by_label(writer::PREVIEW).click();
    harness.run();
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(notice.contains("its 1 steps' claims hold"), "{notice}");
}
