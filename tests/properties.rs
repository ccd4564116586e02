//! Property tests of everything that reads what a user (or a stranger's link) hands the app:
//! the TOML model reader, the link, the saved state and the lesson reader never panic and
//! either give a usable result or a message naming a field; every valid model comes back from
//! TOML, the link and the saved state unchanged; the solver given any valid model returns
//! finite frequencies or a `SolveError` within a time cap. A fixed seed and case count keep
//! the run short and repeatable (`PROPERTY_SEED` / `PROPERTY_CASES` override them); a case
//! the search ever found stands below as a plain test.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use std::sync::mpsc;
use std::time::Duration;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use tandem::analysis::{AnalysisSettings, analyse};
use tandem::app::session;
use tandem::app::{AppState, Views};
use tandem::lessons::Lesson;
use tandem::model::{BladeStation, FuselageStation, ModelError, ModelFile};
use tandem::solver::{self, Parameters};
use tandem::{Helicopter, presets};

/// The seed and case count CI runs with.
fn config(cases: u32) -> Config {
    let seed = std::env::var("PROPERTY_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_261_215);
    let cases = std::env::var("PROPERTY_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

/// The longest any one solve may take before it counts as a hang (debug build).
const TIME_CAP: Duration = Duration::from_secs(20);

fn example_structure() -> ModelFile {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/examples/tn3849-structure.toml"
    ))
    .expect("the example");
    ModelFile::from_toml(&text).expect("parses")
}

/// The models the structured inputs start from: the paper's and the structural example.
fn base_model(which: bool) -> ModelFile {
    if which {
        example_structure()
    } else {
        ModelFile::from_toml(presets::TN3849.toml).expect("preset")
    }
}

/// A value for a field: near the original (the usual edit), or one of the values that break
/// readers (zero, negative, tiny, huge, not finite).
fn value(original: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => (0.25..4.0_f64).prop_map(move |scale| original * scale),
        1 => prop::sample::select(vec![
            0.0,
            -1.0,
            -original,
            1e-300,
            1e300,
            f64::MAX,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ]),
    ]
}

/// Number of kinds of edit [`edit`] knows.
const EDITS: usize = 22;

/// Applies edit `kind` (at station `index`, with value `x` and count `n`) to `model`.
fn edit(model: &mut ModelFile, kind: usize, index: usize, x: f64, n: u32) {
    let rotor = if index.is_multiple_of(2) {
        &mut model.rotor.front
    } else {
        &mut model.rotor.rear
    };
    let blade_stations = rotor.stations.len().max(1);
    let b = index % blade_stations;
    let fuselage_stations = model.fuselage.stations.len().max(1);
    let f = index % fuselage_stations;
    match kind {
        0 => rotor.blades = n,
        1 => rotor.radius = x,
        2 => rotor.blade_mass = x,
        3 => rotor.bending_frequency = x,
        4 => rotor.southwell = x,
        5 => {
            if let Some(s) = rotor.stations.get_mut(b) {
                s.r = x;
            }
        }
        6 => {
            if let Some(s) = rotor.stations.get_mut(b) {
                s.mass = x;
            }
        }
        7 => {
            if let Some(s) = rotor.stations.get_mut(b) {
                s.mode = x;
            }
        }
        8 => {
            if !rotor.stations.is_empty() {
                rotor.stations.remove(b);
            }
        }
        9 => rotor.stations.push(BladeStation {
            r: x,
            mass: 1e-3,
            mode: 1.0,
        }),
        10 => model.fuselage.bending_frequency = x,
        11 => model.fuselage.hub_distance = Some(x),
        12 => model.fuselage.mass = Some(x),
        13 => model.fuselage.cg_over_l = Some(x),
        14 => model.fuselage.gyration_over_l = Some(x),
        15 => {
            if let Some(s) = model.fuselage.stations.get_mut(f) {
                s.s_over_l = x;
            }
        }
        16 => {
            if let Some(s) = model.fuselage.stations.get_mut(f) {
                s.mass = x;
            }
        }
        17 => {
            if let Some(s) = model.fuselage.stations.get_mut(f) {
                s.mode = x;
            }
        }
        18 => model.fuselage.stations.push(FuselageStation {
            s_over_l: x,
            length: 10.0,
            mass: 0.1,
            mode: 0.5,
        }),
        19 => model.engine.mass = x,
        20 => model.engine.mount_frequency = x,
        _ => model.engine.position_over_l = x,
    }
}

/// The original value of the field edit `kind` sets, to scale the new one by.
fn original(model: &ModelFile, kind: usize) -> f64 {
    let rotor = &model.rotor.front;
    match kind {
        1 | 5 | 9 => rotor.radius,
        2 | 6 => rotor.blade_mass,
        3 => rotor.bending_frequency,
        4 => rotor.southwell,
        10 => model.fuselage.bending_frequency,
        11 => 300.0,
        12 | 16 | 19 => model.engine.mass * 10.0,
        20 => model.engine.mount_frequency,
        _ => 0.5,
    }
}

/// An edited model: a preset with a few fields changed.
fn edited_model() -> impl Strategy<Value = ModelFile> {
    (
        any::<bool>(),
        prop::collection::vec((0..EDITS, 0..64_usize, value(1.0), 0..70_u32), 1..4),
    )
        .prop_map(|(which, edits)| {
            let mut model = base_model(which);
            for (kind, index, x, n) in edits {
                let scaled = if x.is_finite() && x.abs() < 10.0 {
                    x * original(&model, kind)
                } else {
                    x
                };
                edit(&mut model, kind, index, scaled, n);
            }
            model
        })
}

/// A refusal names a field: each listed error has a path, and a parse error says where.
fn assert_names_a_field(error: &ModelError) {
    match error {
        ModelError::Invalid(errors) => {
            assert!(!errors.is_empty(), "an invalid model lists its errors");
            for e in errors {
                assert!(!e.field.is_empty(), "an error without a field: {e}");
                assert!(!e.message.is_empty(), "an error without a message: {e}");
            }
        }
        ModelError::Parse(message) => assert!(!message.is_empty()),
    }
}

/// Runs `work` on its own thread; a hang past [`TIME_CAP`] fails the case.
fn within_cap<T: Send + 'static>(work: impl FnOnce() -> T + Send + 'static) -> T {
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = send.send(work());
    });
    receive
        .recv_timeout(TIME_CAP)
        .expect("the solver returned within the time cap")
}

/// Everything the app computes for a valid model at rotor speed Ω (the modes, the Campbell
/// diagram, the trends, the response and, with structural tables, the synthesis): finite
/// frequencies, or an error.
fn analysis_is_finite_or_an_error(helicopter: Helicopter, rotor_speed: f64) {
    let result = within_cap(move || {
        let parameters = Parameters::of(&helicopter).with_rotor_speed(rotor_speed);
        let settings = AnalysisSettings {
            campbell_points: 40,
            response_points: 40,
            trend_points: 12,
            ..AnalysisSettings::default()
        };
        analyse(&helicopter, &parameters, &settings).map(|a| {
            let mut frequencies: Vec<f64> = a.modes.elastic.iter().map(|m| m.frequency).collect();
            frequencies.extend(a.outputs.campbell.tracked.sorted.iter().flatten());
            frequencies
        })
    });
    if let Ok(frequencies) = result {
        assert!(
            frequencies.iter().all(|w| w.is_finite() && *w >= 0.0),
            "frequencies {frequencies:?}"
        );
    }
}

/// A state on `model`, the rest the preset's defaults.
fn state_with(model: ModelFile, helicopter: &Helicopter) -> AppState {
    let mut state = AppState::for_preset(&presets::TN3849, helicopter);
    state.model = model;
    state
}

proptest! {
    #![proptest_config(config(48))]

    /// Bytes of any kind, read as a model file, a link, a saved state and a lesson: no panic,
    /// and a model refused says why.
    #[test]
    fn any_text_is_read_or_refused(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        match Helicopter::from_toml(&text) {
            Ok(h) => prop_assert!(h.model.validate().is_ok()),
            Err(e) => assert_names_a_field(&e),
        }
        let _ = session::from_fragment(&text);
        let _ = session::from_saved(&text);
        let _ = Lesson::from_toml(&text);
    }

    /// Text shaped like the readers' own input (TOML keys, a link's pairs, JSON), its values
    /// arbitrary: no panic; a model refused names the field.
    #[test]
    fn near_valid_text_is_read_or_refused(
        cut in 0..6000_usize,
        insert in "[-0-9.eE+a-z=\\[\\]\" \n#&]{0,12}",
    ) {
        for original in [presets::TN3849.toml.to_owned(), example_structure().to_toml().unwrap()] {
            let at = original.char_indices().map(|(i, _)| i).nth(cut % original.len()).unwrap_or(0);
            let text = format!("{}{insert}{}", &original[..at], &original[at..]);
            if let Err(e) = Helicopter::from_toml(&text) {
                assert_names_a_field(&e);
            }
        }
        let link = format!("v=1&preset=tn3849&omega={insert}&mode=1");
        let _ = session::from_fragment(&link);
        let saved = format!("{{\"schema\":2,\"state\":{insert},\"views\":{{}}}}");
        let _ = session::from_saved(&saved);
        let lesson = format!("name = \"x\"\n[[steps]]\ntitle = \"{insert}\"\n");
        let _ = Lesson::from_toml(&lesson);
    }

    /// An edited model is accepted or refused by field; accepted, it round-trips through TOML,
    /// the link and the saved state unchanged, and it solves to finite frequencies or an
    /// error, never a panic or a hang.
    #[test]
    fn edited_models_are_refused_by_field_or_solve_and_round_trip(
        model in edited_model(),
        rotor_speed in prop_oneof![Just(0.0), 0.0..120.0_f64],
    ) {
        let helicopter = match Helicopter::new(&model) {
            Ok(h) => h,
            Err(e) => {
                assert_names_a_field(&e);
                return Ok(());
            }
        };
        let text = model.to_toml().expect("a valid model writes as TOML");
        prop_assert_eq!(&ModelFile::from_toml(&text).expect("reads back"), &model);
        analysis_is_finite_or_an_error(helicopter.clone(), rotor_speed);
        let state = state_with(model.clone(), &helicopter);
        // A model the app can use (it solves at the state's Ω) comes back from a link and a
        // saved state; one it cannot use is refused by both with a message.
        let usable = solver::solve(&helicopter, &state.parameters).is_ok();
        let fragment = session::to_fragment(&state).expect("the link is written");
        match session::from_fragment(&fragment) {
            Ok(restored) => prop_assert_eq!(&restored.state.model, &model),
            Err(message) => prop_assert!(!usable, "a usable model's link was refused: {message}"),
        }
        let saved = session::to_saved(&state, &Views::default()).expect("the state is written");
        match session::from_saved(&saved) {
            Ok(restored) => prop_assert_eq!(&restored.state.model, &model),
            Err(message) => prop_assert!(!usable, "a usable model's state was refused: {message}"),
        }
    }
}
