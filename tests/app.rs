//! The app's behaviour with egui_kittest: sliders found by label, frames run, readouts checked
//! against the solver.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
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
    let app = TandemApp::new().expect("the app starts on the shipped preset");
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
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
    assert!(analysis.responses.iter().all(|r| r.damping == 0.25));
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
        &solver::linspace(0.0, 40.0, 60),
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
