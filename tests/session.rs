//! What leaves the app and comes back: TOML export and import, the link's fragment, the saved
//! state, and the hostile inputs each must refuse without harm.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

mod common;

use base64::Engine as _;
use tandem::app::session::{self, MAX_FRAGMENT_LEN};
use tandem::app::{AppState, LowerTab, TandemApp, Views};
use tandem::model::{BladeStation, ModelFile};
use tandem::solver::response::{HubForce, HubForces, LoadCase, Method};
use tandem::solver::synthesis::BendingModes;
use tandem::units::{FrequencyUnit, RotorSpeedUnit, Units};
use tandem::{Helicopter, presets};

fn defaults() -> AppState {
    let helicopter = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    AppState::for_preset(&presets::TN3849, &helicopter)
}

/// A model no preset has: values without short decimal forms, a station added.
fn edited_model() -> ModelFile {
    let mut model = defaults().model;
    model.title = "edited = \"quoted\" & #hashed".into();
    model.engine.mass = 0.1 + 0.2;
    model.rotor.front.stations.push(BladeStation {
        r: 209.999_999_999_9,
        mass: 1.0 / 3.0 * 1e-3,
        mode: std::f64::consts::PI / 4.0,
    });
    model.fuselage.gyration_over_l = Some(0.575_000_000_000_01);
    model.fuselage.hub_distance = None;
    model
}

/// A state away from every default.
fn edited_state() -> AppState {
    let mut state = defaults();
    state.model = edited_model();
    state.parameters = state
        .parameters
        .with_rotor_speed(27.3)
        .with_fuselage_bending_frequency(101.7);
    state.parameters.southwell_rear = 5.05;
    state.parameters.structural_damping = 0.07;
    state.case = LoadCase::V;
    state.hub_forces = HubForces {
        front: HubForce::new(0.8, 30.0),
        rear: HubForce::new(0.25, -120.5),
    };
    state.method = Method::Full;
    state.forcing_frequency = Some(88.5);
    state.selected_mode = 3;
    state.units = Units {
        frequency: FrequencyUnit::CyclesPerMinute,
        rotor_speed: RotorSpeedUnit::Rpm,
    };
    state
}

/// The presets' round trip is in `validation.rs`; this one has values without short forms.
#[test]
fn toml_export_then_import_gives_the_identical_edited_model() {
    let model = edited_model();
    let text = model.to_toml().expect("export");
    assert_eq!(ModelFile::from_toml(&text).expect("import"), model);
    tandem::Helicopter::new(&model).expect("the edited model is valid");
}

#[test]
fn a_link_reopens_the_same_view() {
    let state = edited_state();
    let fragment = session::to_fragment(&state).expect("a link");
    assert!(
        fragment.contains("model="),
        "an edited model travels in the link"
    );
    let restored = session::from_fragment(&fragment).expect("the link opens");
    assert_eq!(restored.state, state);
    // A link carries the view's inputs, not the panels' own state: those are the defaults.
    assert_eq!(restored.views, Views::default());
    // With and without '#'.
    let again = session::from_fragment(&format!("#{fragment}")).expect("opens");
    assert_eq!(again.state, restored.state);
}

/// A link of the N-mode model in every plot reopens it with its modes per component; a bad
/// count is refused naming the field.
#[test]
fn a_link_carries_the_n_mode_model() {
    let example = include_str!("../assets/examples/tn3849-structure.toml");
    let mut state = defaults();
    state.model = ModelFile::from_toml(example).expect("the example");
    state.basis = tandem::analysis::Basis::Structure;
    state.bending_modes = BendingModes {
        fuselage: 2,
        front: 3,
        rear: 3,
    };
    let fragment = session::to_fragment(&state).expect("a link");
    assert!(fragment.contains("nm=2%2F3%2F3"), "{fragment}");
    let restored = session::from_fragment(&fragment).expect("the link opens");
    assert_eq!(restored.state, state);
    for (count, said) in [
        ("abc", "nm"),
        ("9", "bending_modes.fuselage"),
        ("1,2", "nm"),
    ] {
        let bad = fragment.replace("nm=2%2F3%2F3", &format!("nm={count}"));
        let message = session::from_fragment(&bad)
            .map(|_| ())
            .expect_err("refused");
        assert!(message.contains(said), "{count}: {message}");
    }
}

/// Absorbers on a preset travel as `ab=` (not the whole model); a bad one is refused, named.
#[test]
fn a_link_carries_the_absorbers() {
    use tandem::model::Absorber;
    let mut state = defaults();
    state.model.absorbers = vec![
        Absorber {
            s_over_l: 0.0,
            mass: 0.28,
            frequency: 90.0,
            damping_ratio: 0.05,
        },
        Absorber {
            s_over_l: 0.65,
            mass: 0.1,
            frequency: 130.5,
            damping_ratio: 0.0,
        },
    ];
    let fragment = session::to_fragment(&state).expect("a link");
    assert!(!fragment.contains("model="), "{fragment}");
    assert!(
        fragment.contains("ab=0%3A0.28%3A90%3A0.05%3B0.65%3A0.1%3A130.5%3A0"),
        "{fragment}"
    );
    let restored = session::from_fragment(&fragment).expect("opens");
    assert_eq!(restored.state, state);
    assert_eq!(restored.helicopter.model.absorbers, state.model.absorbers);
    for (bad, said) in [
        ("0%3A0.28", "ab: expected S:MASS:FREQUENCY"),
        ("0%3Aheavy%3A90", "ab: the mass `heavy` is not a number"),
        ("0%3A-1%3A90", "absorber[0].mass: must be > 0"),
        ("2%3A0.1%3A90", "absorber[0].s_over_l"),
    ] {
        let link = fragment.replace("0%3A0.28%3A90%3A0.05%3B0.65%3A0.1%3A130.5%3A0", bad);
        let message = session::from_fragment(&link)
            .map(|_| ())
            .expect_err("refused");
        assert!(message.contains(said), "{bad}: {message}");
    }
}

#[test]
fn an_unedited_model_is_named_not_copied() {
    let mut state = defaults();
    state.parameters = state.parameters.with_rotor_speed(12.5);
    let fragment = session::to_fragment(&state).expect("a link");
    assert!(!fragment.contains("model="), "{fragment}");
    assert!(fragment.len() < 200, "{} characters", fragment.len());
    let restored = session::from_fragment(&fragment).expect("opens");
    assert_eq!(restored.state, state);
    assert_eq!(restored.helicopter.model, state.model);
}

/// A valid link with one field replaced.
fn with_field(key: &str, value: &str) -> String {
    let fragment = session::to_fragment(&edited_state()).expect("a link");
    fragment
        .split('&')
        .map(|pair| match pair.split_once('=') {
            Some((k, _)) if k == key => format!("{k}={value}"),
            _ => pair.to_owned(),
        })
        .collect::<Vec<_>>()
        .join("&")
}

fn deflated_base64(bytes: &[u8]) -> String {
    base64::engine::general_purpose::URL_SAFE_NO_PAD
        .encode(miniz_oxide::deflate::compress_to_vec(bytes, 9))
}

#[test]
fn hostile_links_open_the_defaults_with_a_message() {
    let bomb = deflated_base64(&vec![b' '; 4 << 20]);
    let mut negative = edited_model();
    negative.engine.mass = -2.0;
    let negative = deflated_base64(&serde_json::to_vec(&negative).expect("json"));
    let cases: Vec<(String, &str)> = vec![
        ("%%%&&&==garbage\u{0}".into(), "version"),
        ("v=1".into(), "missing field"),
        (with_field("v", "2"), "version 2"),
        (with_field("v", "NaN"), "version NaN"),
        ("x".repeat(MAX_FRAGMENT_LEN + 1), "characters long"),
        (with_field("omega", "NaN"), "rotor_speed"),
        (with_field("omega", "inf"), "rotor_speed"),
        (with_field("omega", "-1"), "rotor_speed"),
        (with_field("omega", "1e400"), "rotor_speed"),
        (with_field("wf", "0"), "fuselage_bending_frequency"),
        (with_field("g", "abc"), "invalid float"),
        (with_field("case", "VI"), "unknown variant"),
        (with_field("fa", "-1"), "hub_forces.front.amplitude"),
        (with_field("fw", "-3"), "forcing_frequency"),
        (with_field("rp", "NaN"), "hub_forces.rear.phase"),
        (with_field("preset", "nope"), "preset"),
        (with_field("model", "!!!"), "base64"),
        (with_field("model", "AAAA"), "model"),
        (
            with_field("model", &deflated_base64(b"{\"title\": 1}")),
            "model",
        ),
        (with_field("model", &bomb), "model"),
        (with_field("model", &negative), "engine.mass"),
        (
            format!(
                "{}&extra=1",
                session::to_fragment(&defaults()).expect("a link")
            ),
            "extra",
        ),
    ];
    for (fragment, names) in cases {
        let Err(message) = session::from_fragment(&fragment) else {
            panic!("accepted {fragment:.80}")
        };
        assert!(message.contains(names), "{message:?} should name {names:?}");
        let app = TandemApp::restore(Some(&fragment), None).expect("the app still starts");
        assert_eq!(app.state, defaults(), "{message}");
        assert_eq!(app.notice(), Some(message.as_str()));
        assert!(app.analysis().is_some(), "the defaults are solved");
    }
}

#[test]
fn the_saved_state_returns_whole() {
    let mut state = edited_state();
    state.editor_open = true;
    let mut views = Views::default();
    views.mode_shape.playing = true;
    views.mode_shape.superpose = true;
    views.mode_shape.amplitude = 17.5;
    views.response.log_amplitude = true;
    views.lower.tab = LowerTab::Matrix;
    state.bending_modes = BendingModes {
        fuselage: 2,
        front: 3,
        rear: 1,
    };
    let saved = session::to_saved(&state, &views).expect("saved");
    let loaded = session::from_saved(&saved).expect("loads");
    assert_eq!((&loaded.state, &loaded.views), (&state, &views));
    // A state saved when N was one number for all components reads as that number each.
    let each = r#""bending_modes":{"fuselage":2,"front":3,"rear":1}"#;
    assert!(saved.contains(each), "{saved:.300}");
    let older = session::from_saved(&saved.replace(each, r#""bending_modes":2"#)).expect("loads");
    assert_eq!(older.state.bending_modes, BendingModes::all(2));
    let Err(message) = session::from_saved(&saved.replace(each, r#""bending_modes":9"#)) else {
        panic!("9 modes accepted");
    };
    assert!(message.contains("bending_modes.fuselage"), "{message}");
    let app = TandemApp::restore(None, Some(&saved)).expect("starts");
    assert_eq!((&app.state, &app.views), (&state, &views));
    assert_eq!(app.notice(), None);
    // A link wins over the saved state.
    let link = session::to_fragment(&defaults()).expect("a link");
    let app = TandemApp::restore(Some(&link), Some(&saved)).expect("starts");
    assert_eq!(app.state, defaults());
}

#[test]
fn a_saved_state_of_another_version_or_broken_falls_back_with_a_message() {
    let views = Views::default();
    let saved = session::to_saved(&edited_state(), &views).expect("saved");
    let schema = format!("\"schema\":{}", session::SCHEMA_VERSION);
    let mut invalid = edited_state();
    invalid.model.rotor.rear.radius = -5.0;
    let cases = [
        (saved.replace(&schema, "\"schema\":0"), "schema 0"),
        (saved.replace(&schema, "\"schema\":99"), "schema 99"),
        (saved.replace("\"units\"", "\"unitz\""), "unitz"),
        ("{not json".to_owned(), "unreadable"),
        (
            saved.replace("\"amplitude\":40.0", "\"amplitude\":1e9"),
            "mode_shape.amplitude",
        ),
        (saved.replace("27.3", "-27.3"), "rotor_speed"),
        (
            session::to_saved(&invalid, &views).expect("saved"),
            "rotor.rear.radius",
        ),
    ];
    for (text, names) in cases {
        let Err(message) = session::from_saved(&text) else {
            panic!("accepted {text:.80}")
        };
        assert!(message.contains(names), "{message:?} should name {names:?}");
        let app = TandemApp::restore(None, Some(&text)).expect("starts");
        assert_eq!(app.state, defaults());
        assert_eq!(app.notice(), Some(message.as_str()));
    }
}

#[test]
fn absurd_models_in_links_are_refused_naming_the_field() {
    for (what, model, field) in common::absurd_models() {
        let state = AppState {
            model: model.clone(),
            ..defaults()
        };
        let fragment = session::to_fragment(&state).expect("a link");
        let app = TandemApp::restore(Some(&fragment), None).expect("the app still starts");
        assert!(app.analysis().is_some(), "{what}");
        if let Some(field) = field {
            let notice = app.notice().expect("a message");
            assert!(notice.contains(field), "{what}: {notice}");
            assert!(notice.len() < 400, "{what}: {notice}");
            assert_eq!(app.state, defaults(), "{what}");
        } else {
            assert_eq!(app.notice(), None, "{what}");
            assert_eq!(app.state.model, model, "{what}");
        }
    }
}

/// A design map's job as the page's workers are sent it (the model as the link's JSON, the
/// rest as numbers) gives each worker's share exactly the cells the frames compute: every
/// field of the request comes back, and the shares cover the map once.
#[test]
fn a_map_sent_to_the_workers_gives_the_same_cells() {
    use tandem::app::io::workers::{encode_request, worker_job};
    use tandem::model::Absorber;
    use tandem::solver::design::{Design, Grid, MapJob, MapRequest, MapSettings};
    use tandem::solver::response::ResponseSettings;
    let mut model = edited_model();
    model.absorbers.push(Absorber {
        s_over_l: 0.28,
        mass: 0.05,
        frequency: 88.0,
        damping_ratio: 0.02,
    });
    let helicopter = Helicopter::new(&model).expect("valid");
    let design = Design {
        model,
        parameters: tandem::Parameters::of(&helicopter).with_rotor_speed(31.0 + 1.0 / 3.0),
    };
    let settings = MapSettings {
        harmonics: vec![2, 3, 6],
        amplitude: true,
        response: ResponseSettings {
            case: LoadCase::V,
            hub_forces: HubForces {
                front: HubForce::new(0.7, 10.0),
                rear: HubForce::new(0.3, -45.0),
            },
            station: 0.3,
            method: Method::Full,
        },
        ..MapSettings::blade_passages(&helicopter, 0.07, 7)
    };
    let x = "fuselage-frequency:70:130:9".parse().unwrap();
    let y = "southwell:4:9:7".parse().unwrap();
    let grid = Grid::new(design, x, y, 1000).expect("grid");
    let mut here = MapJob::new(grid, settings, helicopter);
    while !here.done() {
        here.advance(50);
    }
    let request = here.request();
    let (json, numbers) = encode_request(&request).expect("encoded");
    let back = MapRequest::from_numbers(serde_json::from_slice(&json).unwrap(), &numbers).unwrap();
    assert_eq!(back, request, "every field of the request comes back");
    let mut sent = MapJob::new(
        here.grid.clone(),
        here.settings.clone(),
        Helicopter::new(&request.model).unwrap(),
    );
    for share in 0..3 {
        let mut worker = worker_job(&json, &numbers, share, 3).expect("the worker's job");
        while !worker.exhausted() {
            for (index, cell) in worker.advance(16) {
                let record = tandem::solver::design::encode_cell(index, &cell);
                let (index, cell) = tandem::solver::design::decode_cell(&record).unwrap();
                sent.accept(index, cell);
            }
        }
    }
    assert!(sent.done(), "the shares cover the map");
    assert_eq!(sent.cells, here.cells, "the workers' cells are the frames'");
    assert!(MapRequest::from_numbers(request.model.clone(), &numbers[..10]).is_err());
    let mut bad = numbers.clone();
    bad[5] = 99.0;
    assert!(
        worker_job(&json, &bad, 0, 1).is_err(),
        "an unknown parameter is refused"
    );
}
