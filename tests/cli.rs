//! The CLI's output: the frequencies, the JSON shape, CSV and the reduced matrix.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

mod common;

use common::{json, tandem, tandem_fails, words};
use serde_json::Value;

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
    // 30 rad/s × 60 / 2π = 286.48 rpm (the app's rpm readout uses the same helper).
    assert!(table.contains("(286.5 rpm)"), "{table}");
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

#[test]
fn response_json_has_the_points_asked_for() {
    let doc = json(&[
        "response", "--case", "I", "--from", "0", "--to", "150", "--points", "1501", "--format",
        "json",
    ]);
    let points = doc["points"].as_array().expect("points");
    assert_eq!(points.len(), 1501);
    assert_eq!(points[0]["frequency"], 0.0);
    assert_eq!(points[1500]["frequency"], 150.0);
    assert!((points[10]["frequency"].as_f64().expect("number") - 1.0).abs() < 1e-12);
    for key in ["in_phase", "out_of_phase", "amplitude"] {
        assert!(points[700][key].is_f64(), "{key}");
    }
    assert_eq!(
        points[700]["modes"].as_array().expect("modal terms").len(),
        6
    );
    let peaks: Vec<(f64, u64)> = doc["peaks"]
        .as_array()
        .expect("peaks")
        .iter()
        .map(|p| {
            (
                p["frequency"].as_f64().expect("f"),
                p["dominant_mode"].as_u64().expect("mode"),
            )
        })
        .collect();
    let expected = [(31.3, 2), (71.6, 3), (92.4, 5)];
    assert_eq!(peaks.len(), 3, "{peaks:?}");
    for ((f, m), (ef, em)) in peaks.iter().zip(expected) {
        assert!((f - ef).abs() <= 1.0 && *m == em, "{peaks:?}");
    }
    let full = json(&[
        "response",
        "--case",
        "iv",
        "--method",
        "full",
        "--damping",
        "0.05",
        "--station",
        "0.5",
        "--from",
        "10",
        "--to",
        "20",
        "--points",
        "3",
        "--format",
        "json",
    ]);
    assert_eq!(full["settings"]["method"], "full");
    assert_eq!(full["damping"], 0.05);
    let csv = tandem(&[
        "response", "--case", "II", "--from", "1", "--to", "2", "--points", "2", "--format", "csv",
    ]);
    assert_eq!(csv.lines().count(), 3);
    assert!(csv.starts_with("frequency,in_phase,out_of_phase,amplitude,mode1_in_phase"));
    // Case V with the whole force at the rear hub, a quarter period behind, is case II's
    // response turned by −90°: z_V = −i z_II with z = X − iY.
    let range = [
        "--from", "20", "--to", "100", "--points", "5", "--format", "json",
    ];
    let two = json(&[&["response", "--case", "II"][..], &range].concat());
    let five = json(
        &[
            &[
                "response",
                "--case",
                "V",
                "--front-force",
                "0",
                "--rear-force",
                "1@-90",
            ][..],
            &range,
        ]
        .concat(),
    );
    assert_eq!(five["settings"]["hub_forces"]["rear"]["phase"], -90.0);
    for (a, b) in two["points"]
        .as_array()
        .unwrap()
        .iter()
        .zip(five["points"].as_array().unwrap())
    {
        let (x2, y2) = (
            a["in_phase"].as_f64().unwrap(),
            a["out_of_phase"].as_f64().unwrap(),
        );
        let (x5, y5) = (
            b["in_phase"].as_f64().unwrap(),
            b["out_of_phase"].as_f64().unwrap(),
        );
        // −i (X − iY) = −Y − iX: X_V = −Y_II, Y_V = X_II.
        assert!(
            (x5 + y2).abs() <= 1e-12 * a["amplitude"].as_f64().unwrap(),
            "{a} {b}"
        );
        assert!(
            (y5 - x2).abs() <= 1e-12 * a["amplitude"].as_f64().unwrap(),
            "{a} {b}"
        );
    }
}

#[test]
fn campbell_sweep_and_margins_json() {
    let doc = json(&[
        "campbell", "--from", "0", "--to", "40", "--points", "41", "--format", "json",
    ]);
    assert_eq!(doc["rotor_speeds"].as_array().expect("speeds").len(), 41);
    let curves = doc["curves"].as_array().expect("curves");
    assert_eq!(curves.len(), 6);
    for (c, curve) in curves.iter().enumerate() {
        assert_eq!(curve["frequencies"].as_array().expect("f").len(), 41);
        assert_eq!(curve["symmetry"].as_array().expect("s").len(), 41);
        // Flapping has no frequency at rest.
        assert_eq!(curve["frequencies"][0] == 0.0, c < 2);
    }
    assert!(doc["crossings"].is_array() && doc["veerings"].is_array());
    assert_eq!(doc["per_rev"][2]["blade_passage"], true);
    let fig4 = json(&[
        "sweep",
        "fuselage-frequency",
        "--from",
        "60",
        "--to",
        "120",
        "--points",
        "7",
        "--format",
        "json",
    ]);
    assert_eq!(fig4["parameter"], "fuselage_frequency");
    assert_eq!(fig4["values"][6], 120.0);
    let fig5 = tandem(&["sweep", "southwell", "--points", "3", "--format", "csv"]);
    assert_eq!(fig5.lines().count(), 4);
    let margins = json(&[
        "margins", "--omega", "30", "--band", "5", "--format", "json",
    ]);
    let modes = margins["modes"].as_array().expect("modes");
    assert_eq!(modes.len(), 6);
    assert_eq!(modes[4]["closest_harmonic"], 3);
    assert_eq!(modes[4]["smallest_margin"], 0.0);
}

#[test]
fn blade_and_fuselage_modes_from_the_structural_tables() {
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/examples/tn3849-structure.toml"
    );
    let blade = json(&[
        "blade", "--config", example, "--omega", "30", "--modes", "3", "--format", "json",
    ]);
    assert!(
        (blade["flapping"].as_f64().unwrap() - 30.0).abs() < 1e-9,
        "1P"
    );
    let modes = blade["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3);
    let frequencies: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency"].as_f64().unwrap())
        .collect();
    assert!(
        frequencies.windows(2).all(|w| w[0] < w[1]),
        "{frequencies:?}"
    );
    assert_eq!(
        modes[0]["ordinates"].as_array().unwrap().len(),
        10,
        "at the model's stations"
    );
    let table = tandem(&[
        "blade", "--config", example, "--rotor", "rear", "--modes", "2",
    ]);
    assert!(
        table.contains("K_rayleigh") && table.contains("rear blade"),
        "{table}"
    );
    let fuselage = json(&[
        "fuselage", "--config", example, "--modes", "2", "--format", "json",
    ]);
    assert_eq!(fuselage.as_array().unwrap().len(), 2);
    assert_eq!(fuselage[0]["ordinates"].as_array().unwrap().len(), 9);
}

#[test]
fn bending_modes_and_convergence_tables() {
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/examples/tn3849-structure.toml"
    );
    let table = json(&[
        "convergence",
        "--config",
        example,
        "--max-modes",
        "3",
        "--format",
        "json",
    ]);
    let rows = table["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[2]["modes_per_component"], 3);
    let first = |n: usize| rows[n]["frequencies"][0].as_f64().unwrap();
    assert!(first(2) <= first(1) && first(1) <= first(0), "{rows:?}");
    let modes = json(&[
        "modes",
        "--config",
        example,
        "--bending-modes",
        "2",
        "--exact-blades",
        "--format",
        "json",
    ]);
    let rows = modes["modes"].as_array().unwrap();
    assert_eq!(
        rows.len(),
        9,
        "5 + 3·2 coordinates less the two rigid-body modes"
    );
    assert_eq!(rows[0]["number"], 1);
    assert!(rows[0]["exact_rad_s"].as_f64().unwrap() > 0.0);
    // Per component: one fuselage mode, three of each blade.
    let each = json(&[
        "modes",
        "--config",
        example,
        "--bending-modes",
        "1,3,3",
        "--format",
        "json",
    ]);
    assert_eq!(each["model"]["kind"], "n_mode");
    assert_eq!(each["model"]["bending_modes"]["front"], 3);
    assert_eq!(
        each["modes"].as_array().unwrap().len(),
        10,
        "5 + 1 + 3 + 3 − 2"
    );
    // The margins of the N-mode model: one row per elastic mode of 5 + 3·2 coordinates.
    let margins = json(&[
        "margins",
        "--config",
        example,
        "--bending-modes",
        "2",
        "--format",
        "json",
    ]);
    assert_eq!(margins["modes"].as_array().unwrap().len(), 9, "{margins}");
    for (bad, says) in [("1,3", "three"), ("0", "fuselage"), ("2,x,2", "\"x\"")] {
        let message = tandem_fails(&["modes", "--config", example, "--bending-modes", bad]);
        assert!(message.contains(says), "{bad}: {message}");
    }
    let campbell = tandem(&[
        "campbell",
        "--config",
        example,
        "--bending-modes",
        "1",
        "--exact-blades",
        "--from",
        "0",
        "--to",
        "30",
        "--points",
        "4",
        "--format",
        "csv",
    ]);
    assert_eq!(campbell.lines().count(), 5);
    assert!(campbell.starts_with("omega,southwell1"), "{campbell}");
    // Tracked: one curve per elastic mode of 5 + 3·2 coordinates, each across every speed.
    let tracked = json(&[
        "campbell",
        "--config",
        example,
        "--bending-modes",
        "2",
        "--points",
        "9",
        "--format",
        "json",
    ]);
    let curves = tracked["curves"].as_array().unwrap();
    assert_eq!(curves.len(), 9);
    assert!(
        curves
            .iter()
            .all(|c| c["frequencies"].as_array().unwrap().len() == 9)
    );
    assert!(tracked["crossings"].is_array());
    let response = json(&[
        "response",
        "--config",
        example,
        "--case",
        "III",
        "--from",
        "80",
        "--to",
        "100",
        "--points",
        "3",
        "--bending-modes",
        "2",
        "--format",
        "json",
    ]);
    // The paper model's report, of the N-mode model: its points with each mode's term.
    let rows = response["points"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    assert!(rows.iter().all(|r| r["amplitude"].as_f64().unwrap() > 0.0));
    assert_eq!(rows[0]["modes"].as_array().unwrap().len(), 5 + 3 * 2 - 2);
    let sweep = tandem(&[
        "sweep",
        "southwell",
        "--config",
        example,
        "--bending-modes",
        "2",
        "--points",
        "3",
        "--format",
        "csv",
    ]);
    assert!(sweep.starts_with("southwell,curve1S"), "{sweep}");
    assert_eq!(sweep.lines().count(), 4);
}

/// `tandem forced` and `tandem harmonic`, of the paper's model and of the N-mode model: the
/// forced motion's station amplitude is the response there, the blade-passage response at
/// Ω = 30 is the response at 90 rad/s, and the coordinates listed are the model's.
#[test]
fn forced_motion_and_the_harmonic_response_agree_with_the_response() {
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/examples/tn3849-structure.toml"
    );
    for bending in [None, Some("3")] {
        let with = |args: &[&str]| -> Value {
            let mut all: Vec<&str> = args.to_vec();
            all.extend(["--config", example, "--case", "III", "--format", "json"]);
            if let Some(n) = bending {
                all.extend(["--bending-modes", n]);
            }
            json(&all)
        };
        let response = with(&["response", "--from", "90", "--to", "90", "--points", "1"]);
        let amplitude = response["points"][0]["amplitude"].as_f64().unwrap();
        let forced = with(&["forced", "--at", "90"]);
        let station = forced["station"]["amplitude"].as_f64().unwrap();
        assert!(
            (station - amplitude).abs() <= 1e-12 * amplitude,
            "{bending:?}"
        );
        let coordinates = forced["coordinates"].as_array().unwrap();
        assert_eq!(coordinates.len(), if bending.is_some() { 14 } else { 8 });
        let shares: f64 = forced["shares"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["share"].as_f64().unwrap())
            .sum();
        assert!(
            (shares - 1.0).abs() < 1e-12,
            "{bending:?}: shares sum to {shares}"
        );
        let harmonic = with(&["harmonic", "--from", "30", "--to", "30", "--points", "1"]);
        assert_eq!(harmonic["harmonic"].as_u64(), Some(3));
        let at_30 = harmonic["points"][0]["amplitude"].as_f64().unwrap();
        assert!(
            (at_30 - amplitude).abs() <= 1e-12 * amplitude,
            "{bending:?}"
        );
    }
    let message = tandem_fails(&["forced", "--case", "I", "--at", "-5"]);
    assert!(message.contains("forcing_frequency"), "{message}");
}

/// `tandem three-mode` (fig. 6): at each speed the three-mode frequencies are the 3×3
/// problem's and the eight-mode ones the full solve's modes 3, 4, 5.
#[test]
fn three_mode_is_fig_6() {
    use tandem::solver::{Parameters, solve, solve_three_mode};
    let doc = json(&[
        "three-mode",
        "--from",
        "10",
        "--to",
        "30",
        "--points",
        "3",
        "--format",
        "json",
    ]);
    let h = tandem::Helicopter::from_toml(tandem::presets::TN3849.toml).unwrap();
    for (k, w) in [10.0, 20.0, 30.0].into_iter().enumerate() {
        let p = Parameters::of(&h).with_rotor_speed(w);
        let three = solve_three_mode(&h, &p).unwrap().frequencies;
        let modes = solve(&h, &p).unwrap();
        for i in 0..3 {
            let got = doc["three_mode"][k][i].as_f64().unwrap();
            assert!((got - three[i]).abs() <= 1e-12 * three[i], "Ω = {w}: {got}");
            let eight = modes
                .elastic
                .iter()
                .find(|m| m.number == 3 + i)
                .unwrap()
                .frequency;
            let got = doc["eight_mode"][k][i].as_f64().unwrap();
            assert!((got - eight).abs() <= 1e-12 * eight, "Ω = {w}: {got}");
        }
    }
}

/// `tandem three-mode`, `map` and `detune` are of the paper's model alone, and their JSON says
/// so: an absorber or `--bending-modes` is refused naming the flag, not left out unsaid.
#[test]
fn the_paper_only_subcommands_refuse_another_model() {
    let paper_only = [
        "three-mode --points 2",
        "map --x fuselage-frequency:80:90:2 --y southwell:5:6:2 --band-points 3",
        "detune --vary fuselage-frequency --band-points 3",
    ];
    for line in paper_only {
        let doc = json(&[words(line), words("--format json")].concat());
        assert_eq!(doc["model"]["kind"], "paper", "{line}");
        for (extra, flag) in [
            ("--absorber 0:0.28:90", "--absorber"),
            ("--bending-modes 2", "--bending-modes"),
        ] {
            let message = tandem_fails(&[words(line), words(extra)].concat());
            assert!(message.contains(flag), "{line} {extra}: {message}");
        }
    }
}

/// `tandem response --quantity acceleration --force F --criterion X`: the amplitude is
/// ω² F |x| / 386.09 of the displacement per unit force; a bad quantity or force is refused
/// naming the flag.
#[test]
fn the_response_in_g_under_real_forces() {
    let at_90 = "response --case III --from 90 --to 90 --points 1 --format json";
    let amplitude = |extra: &'static str| {
        let args = [words(at_90), words(extra)].concat();
        json(&args)["points"][0]["amplitude"].as_f64().unwrap()
    };
    let x = amplitude("");
    let a = amplitude("--quantity acceleration --force 250");
    let expected = 90.0 * 90.0 * 250.0 * x / 386.09;
    assert!(
        (a - expected).abs() <= 1e-12 * expected,
        "{a} against {expected}"
    );
    let table = tandem(&words(
        "response --case III --from 80 --to 100 --points 41 --quantity acceleration --force 250 \
         --criterion 0.5",
    ));
    assert!(table.contains("criterion 0.5 g: above it at"), "{table}");
    let two = "response --case I --from 1 --to 2 --points 2";
    for (bad, flag) in [("--quantity jerk", "--quantity"), ("--force -3", "--force")] {
        let message = tandem_fails(&[words(two), words(bad)].concat());
        assert!(message.contains(flag), "{message}");
    }
}

/// `--absorber` adds an absorber to the model: undamped at the cockpit and tuned to 3P it holds
/// the cockpit still there (the full method), the forced motion and the modes gain its
/// coordinate z1, the N-mode model takes it too; a malformed or invalid one names the flag.
#[test]
fn an_absorber_from_the_command_line() {
    let run = |line: &str| json(&words(line));
    let full = "response --case III --method full --from 90 --to 90 --points 1 --format json";
    let amplitude = |doc: Value| doc["points"][0]["amplitude"].as_f64().unwrap();
    let with = amplitude(run(&format!("{full} --absorber 0:0.28:90")));
    let without = amplitude(run(full));
    assert!(with <= 1e-12 * without, "{with} against {without}");
    let forced = run("forced --case III --at 90 --format json --absorber 0:0.28:90");
    assert_eq!(forced["coordinates"].as_array().unwrap().len(), 9);
    let table = tandem(&[
        "modes",
        "--absorber",
        "0:0.28:90:0.1",
        "--absorber",
        "0.6:0.1:130",
    ]);
    assert!(
        table.starts_with("model: the given modes with 2 absorbers"),
        "{table}"
    );
    assert!(table.contains("z2"), "{table}");
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/examples/tn3849-structure.toml"
    );
    let n_mode = run(&format!(
        "forced --config {example} --bending-modes 2 --case III --at 90 --format json \
         --absorber 0:0.28:90"
    ));
    assert_eq!(n_mode["coordinates"].as_array().unwrap().len(), 5 + 6 + 1);
    for (bad, said) in [
        ("0:1", "--absorber"),
        ("0:x:90", "the mass `x` is not a number"),
        ("0:-1:90", "absorber.mass: must be > 0, got -1"),
        ("1.5:0.1:90", "absorber.s_over_l"),
        ("0:0.1:90:-0.2", "absorber.damping_ratio"),
    ] {
        let message = tandem_fails(&["modes", "--absorber", bad]);
        assert!(message.contains(said), "{bad}: {message}");
    }
}
