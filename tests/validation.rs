//! Every validation error path, from the library and through the CLI: each names its field
//! and value, and nothing panics.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

mod common;

use std::path::PathBuf;
use std::process::{Command, Output};

use tandem::model::{FieldError, ModelError, ModelFile};
use tandem::presets;

fn preset() -> ModelFile {
    ModelFile::from_toml(presets::TN3849.toml).expect("preset parses")
}

fn errors_of(model: &ModelFile) -> Vec<FieldError> {
    match tandem::Helicopter::new(model) {
        Err(ModelError::Invalid(errors)) => errors,
        Err(other) => panic!("expected field errors, got {other}"),
        Ok(_) => panic!("expected the model to be refused"),
    }
}

/// One broken model per rule: (what to break, the field named, a piece of the message).
// A table of every rule, one row each.
#[allow(clippy::type_complexity, clippy::too_many_lines)]
fn cases() -> Vec<(fn(&mut ModelFile), &'static str, &'static str)> {
    vec![
        (
            |m| m.rotor.front.blades = 0,
            "rotor.front.blades",
            "must be within [1, 64], got 0",
        ),
        (
            |m| m.rotor.rear.blades = 1_000_000,
            "rotor.rear.blades",
            "must be within [1, 64], got 1000000",
        ),
        (
            |m| m.rotor.rear.radius = -1.0,
            "rotor.rear.radius",
            "must be > 0, got -1",
        ),
        (
            |m| m.rotor.front.blade_mass = 0.0,
            "rotor.front.blade_mass",
            "must be > 0, got 0",
        ),
        (
            |m| m.rotor.front.bending_frequency = f64::NAN,
            "rotor.front.bending_frequency",
            "must be a finite number, got NaN",
        ),
        (
            |m| m.rotor.rear.southwell = -1.0,
            "rotor.rear.southwell",
            "must be >= 0, got -1",
        ),
        (
            |m| m.rotor.front.stations.clear(),
            "rotor.front.stations",
            "at least 1 station",
        ),
        (
            |m| m.rotor.front.stations[3].mass = -0.5,
            "rotor.front.stations[3].mass",
            "must be > 0, got -0.5",
        ),
        (
            |m| m.rotor.front.stations[2].r = 31.5,
            "rotor.front.stations[2].r",
            "strictly increase",
        ),
        (
            |m| m.rotor.rear.stations[9].r = 300.0,
            "rotor.rear.stations[9].r",
            "within [0, 210], got 300",
        ),
        (
            |m| m.rotor.front.stations[0].r = f64::INFINITY,
            "rotor.front.stations[0].r",
            "finite",
        ),
        (
            |m| m.rotor.front.stations[5].mode = f64::NAN,
            "rotor.front.stations[5].mode",
            "finite",
        ),
        (
            |m| m.rotor.rear.stations.iter_mut().for_each(|s| s.mode = 0.0),
            "rotor.rear.stations[].mode",
            "zero at every station",
        ),
        (
            |m| m.fuselage.bending_frequency = 0.0,
            "fuselage.bending_frequency",
            "must be > 0",
        ),
        (
            |m| m.fuselage.hub_distance = Some(-3.0),
            "fuselage.hub_distance",
            "> 0, got -3",
        ),
        (|m| m.fuselage.mass = Some(0.0), "fuselage.mass", "> 0"),
        (
            |m| m.fuselage.cg_over_l = Some(f64::NAN),
            "fuselage.cg_over_l",
            "finite",
        ),
        (
            |m| m.fuselage.gyration_over_l = Some(-0.5),
            "fuselage.gyration_over_l",
            "> 0",
        ),
        (
            |m| m.fuselage.stations.truncate(1),
            "fuselage.stations",
            "at least 2 stations",
        ),
        (
            |m| m.fuselage.stations[4].s_over_l = 1.5,
            "fuselage.stations[4].s_over_l",
            "within [0, 1], got 1.5",
        ),
        (
            |m| m.fuselage.stations[6].s_over_l = 0.5,
            "fuselage.stations[6].s_over_l",
            "strictly increase",
        ),
        (
            |m| m.fuselage.stations[1].length = 0.0,
            "fuselage.stations[1].length",
            "> 0",
        ),
        (
            |m| m.fuselage.stations[2].mass = -1.0,
            "fuselage.stations[2].mass",
            "> 0, got -1",
        ),
        (
            |m| m.fuselage.stations.iter_mut().for_each(|s| s.mode = 0.0),
            "fuselage.stations[].mode",
            "zero at every station",
        ),
        (|m| m.engine.mass = 0.0, "engine.mass", "> 0"),
        (
            |m| m.engine.mount_frequency = -5.0,
            "engine.mount_frequency",
            "> 0, got -5",
        ),
        (
            |m| m.engine.position_over_l = 1.2,
            "engine.position_over_l",
            "within [0, 1]",
        ),
        (
            // Radius of gyration about the front hub smaller than the c.g. distance: negative
            // pitch inertia about the c.g.
            |m| {
                m.fuselage.cg_over_l = Some(0.9);
                m.fuselage.gyration_over_l = Some(0.2);
            },
            "model",
            "not positive definite",
        ),
        (
            |m| {
                let station = m.rotor.front.stations[0];
                m.rotor.front.stations = (0..=tandem::model::MAX_STATIONS)
                    .map(|i| tandem::model::BladeStation {
                        r: 0.1 + 0.2 * i as f64,
                        ..station
                    })
                    .collect();
            },
            "rotor.front.stations",
            "at most 1000 stations, got 1001",
        ),
    ]
}

#[test]
fn each_rule_names_its_field_and_value() {
    for (break_it, field, message) in cases() {
        let mut model = preset();
        break_it(&mut model);
        let errors = errors_of(&model);
        assert!(
            errors
                .iter()
                .any(|e| e.field == field && e.message.contains(message)),
            "{field}: expected …{message}…, got {errors:?}"
        );
    }
}

#[test]
fn the_issue_example_reads_exactly() {
    let mut model = preset();
    model.rotor.front.stations[3].mass = -0.5;
    let text = ModelError::Invalid(errors_of(&model)).to_string();
    assert_eq!(text, "rotor.front.stations[3].mass: must be > 0, got -0.5");
}

#[test]
fn all_errors_are_listed_at_once() {
    let mut model = preset();
    model.engine.mass = -1.0;
    model.rotor.rear.blades = 0;
    let fields: Vec<String> = errors_of(&model).into_iter().map(|e| e.field).collect();
    assert_eq!(fields, ["rotor.rear.blades", "engine.mass"]);
}

#[test]
fn malformed_files_are_parse_errors_that_point_at_the_key() {
    let cases = [
        (
            presets::TN3849
                .toml
                .replace("radius = 210.0", "radius = nan"),
            "finite",
        ),
        (
            presets::TN3849.toml.replace("blades = 3", "blades = -3"),
            "blades",
        ),
        (
            presets::TN3849.toml.replace("blades = 3", "blade = 3"),
            "blade",
        ),
        (
            presets::TN3849.toml.replace("mount_frequency = 130.0", ""),
            "mount_frequency",
        ),
        (
            presets::TN3849
                .toml
                .replace("southwell = 6.2", "southwell = \"6.2\""),
            "southwell",
        ),
        ("this is not [toml".to_owned(), "TOML"),
    ];
    for (text, needle) in cases {
        let error = match tandem::Helicopter::from_toml(&text) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("accepted a bad file ({needle})"),
        };
        assert!(
            error.contains(needle) || error.to_lowercase().contains(&needle.to_lowercase()),
            "{needle}: {error}"
        );
    }
}

#[test]
fn toml_export_then_import_gives_the_identical_model() {
    for preset in presets::ALL {
        let model = ModelFile::from_toml(preset.toml).expect("parses");
        let text = model.to_toml().expect("serializes");
        assert_eq!(ModelFile::from_toml(&text).expect("re-parses"), model);
    }
}

fn tandem(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tandem"))
        .args(args)
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("the binary runs")
}

fn temp_file(name: &str, text: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("tandem-test-{}-{name}.toml", std::process::id()));
    std::fs::write(&path, text).expect("temp file");
    path
}

fn assert_refused(output: &Output, needle: &str) {
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "stderr: {stderr}");
    assert!(stderr.contains(needle), "expected {needle:?} in {stderr}");
    assert!(
        !stderr.contains("panicked") && !stderr.contains("backtrace"),
        "{stderr}"
    );
    assert!(output.stdout.is_empty());
}

#[test]
fn cli_reports_every_file_error_with_exit_code_2() {
    for (i, (break_it, field, message)) in cases().into_iter().enumerate() {
        let mut model = preset();
        break_it(&mut model);
        let path = temp_file(&format!("case{i}"), &model.to_toml().expect("serializes"));
        let path = path.to_string_lossy();
        let output = tandem(&["modes", "--config", &path]);
        assert_refused(&output, &format!("{field}: "));
        assert_refused(&output, message);
        let _ = std::fs::remove_file(&*path);
    }
}

#[test]
fn cli_refuses_bad_flags_and_files() {
    assert_refused(
        &tandem(&["modes", "--omega", "-1"]),
        "--omega: must be >= 0, got -1",
    );
    assert_refused(
        &tandem(&["modes", "--omega", "nan"]),
        "--omega: must be a finite number",
    );
    assert_refused(
        &tandem(&["matrix", "--southwell", "-2"]),
        "--southwell: must be >= 0",
    );
    assert_refused(
        &tandem(&["modes", "--fuselage-frequency", "0"]),
        "--fuselage-frequency: must be > 0",
    );
    assert_refused(
        &tandem(&["modes", "--southwell", "abc"]),
        "invalid value 'abc'",
    );
    assert_refused(
        &tandem(&["modes", "--format", "xml"]),
        "invalid value 'xml'",
    );
    assert_refused(
        &tandem(&["modes", "--config", "/nonexistent/model.toml"]),
        "cannot read /nonexistent/model.toml",
    );
    assert_refused(
        &tandem(&["response", "--case", "I"]),
        "needs --from, --to and --points",
    );
    assert_refused(
        &tandem(&["blade", "--rotor", "rear"]),
        "rotor.rear: the rotor has no [structure] table",
    );
    assert_refused(
        &tandem(&["fuselage", "--modes", "0"]),
        "--modes: must be within [1, 20]",
    );
    assert_refused(
        &tandem(&[
            "response", "--case", "VI", "--from", "0", "--to", "1", "--points", "2",
        ]),
        "invalid value 'VI'",
    );
    assert_refused(
        &tandem(&[
            "response",
            "--case",
            "I",
            "--front-force",
            "1",
            "--from",
            "1",
            "--to",
            "2",
            "--points",
            "2",
        ]),
        "need --case V",
    );
    assert_refused(
        &tandem(&[
            "response",
            "--case",
            "V",
            "--rear-force=-1@5",
            "--from",
            "1",
            "--to",
            "2",
            "--points",
            "2",
        ]),
        "--rear-force: must be within [0",
    );
    assert_refused(
        &tandem(&[
            "response",
            "--case",
            "V",
            "--front-force",
            "1@east",
            "--from",
            "1",
            "--to",
            "2",
            "--points",
            "2",
        ]),
        "invalid phase 'east'",
    );
    assert_refused(
        &tandem(&[
            "response", "--case", "I", "--from", "5", "--to", "1", "--points", "2",
        ]),
        "--from <= --to",
    );
    assert_refused(
        &tandem(&["campbell", "--points", "0"]),
        "--points: must be within",
    );
    assert_refused(
        &tandem(&[
            "response",
            "--case",
            "I",
            "--from",
            "0",
            "--to",
            "1",
            "--points",
            "2",
            "--damping",
            "-1",
        ]),
        "--damping: must be >= 0",
    );
    assert_refused(
        &tandem(&[
            "response", "--case", "I", "--method", "full", "--from", "0", "--to", "1", "--points",
            "2",
        ]),
        "forcing_frequency: must be > 0",
    );
    assert_refused(
        &tandem(&["margins", "--omega", "0"]),
        "margins need --omega > 0",
    );
    assert_refused(
        &tandem(&["margins", "--band", "150"]),
        "--band: must be within",
    );
    assert_refused(&tandem(&["sweep", "southwell", "--to", "nan"]), "finite");
    let garbage = temp_file("garbage", "rotor = 3\n");
    assert_refused(
        &tandem(&["modes", "--config", &garbage.to_string_lossy()]),
        "invalid type",
    );
    let _ = std::fs::remove_file(garbage);
}

/// Longest message a refusal may print: a field, its rule and a short excerpt.
const SHORT: usize = 300;

#[test]
fn absurd_models_are_refused_naming_the_field_or_solve_at_the_bounds() {
    for (what, model, field) in common::absurd_models() {
        let path = temp_file(
            &what.replace(' ', "-"),
            &model.to_toml().expect("serializes"),
        );
        let config = path.to_string_lossy();
        let output = tandem(&["campbell", "--config", &config, "--format", "json"]);
        match (tandem::Helicopter::new(&model), field) {
            (Err(error), Some(field)) => {
                let message = error.to_string();
                assert!(message.contains(field), "{what}: {message}");
                assert!(message.len() < SHORT, "{what}: {} chars", message.len());
                assert_refused(&output, field);
                assert!(output.stderr.len() < SHORT, "{what}");
            }
            (Ok(helicopter), None) => {
                let parameters = tandem::Parameters::of(&helicopter);
                let fan = tandem::solver::campbell::campbell(
                    &helicopter,
                    &parameters,
                    &tandem::solver::linspace(0.0, 40.0, 41),
                )
                .unwrap_or_else(|e| panic!("{what}: {e}"));
                let most = 2 * tandem::model::MAX_BLADES;
                assert_eq!(fan.per_rev.len(), most as usize, "{what}");
                assert_eq!(output.status.code(), Some(0), "{what}");
                // 401 rotor speeds: the output stays a few megabytes.
                assert!(
                    output.stdout.len() < 5 << 20,
                    "{what}: {} bytes",
                    output.stdout.len()
                );
            }
            (result, field) => panic!("{what}: expected {field:?}, got {:?}", result.err()),
        }
        let _ = std::fs::remove_file(&path);
    }
}

#[test]
fn parse_errors_quote_a_short_excerpt_of_the_line() {
    let nested = format!("title = {}", "[".repeat(20_000));
    let long_line = format!("title = \"{}\" x", "a".repeat(40_000));
    let bad_value = presets::TN3849.toml.replace("mass = 2.12", "mass = 2.12.5");
    for (what, text, needle) in [
        ("20 000 nested brackets", nested, "line 1"),
        ("a 40 000-character line", long_line, "line 1"),
        ("a bad number", bad_value, "mass = 2.12.5"),
    ] {
        let message = ModelFile::from_toml(&text)
            .err()
            .unwrap_or_else(|| panic!("{what}: accepted"))
            .to_string();
        assert!(
            message.len() < SHORT,
            "{what}: {} chars: {message:.400}",
            message.len()
        );
        assert!(message.contains(needle), "{what}: {message}");
    }
}

/// The one preset loader: every shipped preset loads, and an unknown name is said, not
/// swallowed.
#[test]
fn every_preset_loads_and_an_unknown_one_is_named() {
    for preset in presets::ALL {
        let helicopter = preset.helicopter().expect(preset.name);
        assert_eq!(helicopter.model, preset.model().expect(preset.name));
    }
    let error = presets::named("tn3850").unwrap_err();
    assert_eq!(error.to_string(), "preset: no preset named \"tn3850\"");
}
