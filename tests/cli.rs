//! The CLI's output: the frequencies, the JSON shape, CSV and the reduced matrix.

use std::process::Command;

use serde_json::Value;

fn tandem(args: &[&str]) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_tandem"))
        .args(args)
        .output()
        .expect("the binary runs");
    assert!(
        output.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).expect("utf-8")
}

fn json(args: &[&str]) -> Value {
    serde_json::from_str(&tandem(args)).expect("valid JSON")
}

fn frequencies(doc: &Value) -> Vec<f64> {
    doc["modes"]
        .as_array()
        .expect("modes array")
        .iter()
        .map(|m| m["frequency"].as_f64().expect("frequency"))
        .collect()
}

fn assert_rounded(got: &[f64], printed: &[f64]) {
    assert_eq!(got.len(), printed.len(), "{got:?}");
    for (g, p) in got.iter().zip(printed) {
        // Printed to 2 decimals (25.815 is given as 25.82): allow a rounding step.
        assert!((g - p).abs() <= 0.006, "{got:?} vs {printed:?}");
    }
}

#[test]
fn modes_json_at_the_operating_rotor_speed() {
    let doc = json(&["modes", "--omega", "30", "--format", "json"]);
    assert_eq!(doc["omega"], 30.0);
    assert_eq!(doc["rigid_body_modes"], 2);
    assert_rounded(
        &frequencies(&doc),
        &[30.33, 31.49, 72.39, 80.45, 91.85, 162.03],
    );
    let first = &doc["modes"][0];
    assert_eq!(first["symmetry"], "S");
    assert_eq!(doc["modes"][1]["symmetry"], "A");
    assert_eq!(first["coefficients"]["b1"], 1.0);
    let keys: Vec<&str> = first["coefficients"]
        .as_object()
        .expect("coefficients object")
        .keys()
        .map(String::as_str)
        .collect();
    let mut expected = ["b0", "b0bar", "a0", "c0", "b1", "a1", "c1", "wf"];
    expected.sort_unstable();
    let mut keys_sorted = keys.clone();
    keys_sorted.sort_unstable();
    assert_eq!(keys_sorted, expected);
    assert!(first["generalized_mass"].as_f64().expect("number") > 0.0);
    let hz = first["frequency_hz"].as_f64().expect("hz");
    let w = first["frequency"].as_f64().expect("w");
    assert!((hz * std::f64::consts::TAU - w).abs() < 1e-12);
    assert!((first["per_rev"].as_f64().expect("per rev") - w / 30.0).abs() < 1e-12);
}

#[test]
fn modes_at_rest_have_four_elastic_and_four_zero_frequency_modes() {
    let doc = json(&["modes", "--omega", "0", "--format", "json"]);
    assert_eq!(doc["rigid_body_modes"], 4);
    assert_rounded(&frequencies(&doc), &[25.44, 25.82, 82.89, 161.92]);
    assert_eq!(doc["modes"][0]["number"], 3);
    assert!(doc["modes"][0]["per_rev"].is_null());
}

#[test]
fn overrides_and_formats_agree() {
    let args = |format| {
        [
            "modes",
            "--fuselage-frequency",
            "120",
            "--southwell",
            "7",
            "--format",
            format,
        ]
    };
    let doc = json(&args("json"));
    assert_eq!(doc["fuselage_bending_frequency"], 120.0);
    assert_eq!(doc["southwell_rear"], 7.0);
    let csv = tandem(&args("csv"));
    let mut lines = csv.lines();
    assert!(
        lines
            .next()
            .expect("header")
            .starts_with("mode,frequency_rad_s,")
    );
    let from_csv: Vec<f64> = lines
        .map(|l| {
            l.split(',')
                .nth(1)
                .expect("column")
                .parse()
                .expect("number")
        })
        .collect();
    // serde_json's default float parser may be one ulp off.
    for (c, j) in from_csv.iter().zip(frequencies(&doc)) {
        assert!((c - j).abs() <= 1e-13 * j, "{c} vs {j}");
    }
    let table = tandem(&["modes"]);
    assert!(
        table.contains("30.326") && table.contains("162.033"),
        "{table}"
    );
}

#[test]
fn matrix_prints_the_paper_order() {
    let a16 = tandem(&["matrix", "--omega", "30"]);
    assert!(a16.contains("A16"));
    let header: Vec<&str> = a16
        .lines()
        .find(|l| l.trim_start().starts_with("b1") && l.contains("wf"))
        .expect("header row")
        .split_whitespace()
        .collect();
    assert_eq!(header, ["b1", "wf", "a0", "a1", "c0", "c1"]);
    let doc = json(&["matrix", "--omega", "0", "--format", "json"]);
    assert_eq!(doc["order"], serde_json::json!(["b1", "a1", "c1", "wf"]));
    let s11 = doc["rows"][0][0].as_f64().expect("entry");
    assert!((s11 / 0.0001516 - 1.0).abs() < 0.012, "A17 (1,1) = {s11}");
}
