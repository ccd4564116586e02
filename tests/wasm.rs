//! The library compiled to wasm32 and run in headless Chromium (wasm-bindgen-test): the same
//! frequencies as natively (PHYSICS.md §14), and the per-frame analysis with the app's clock
//! (web-time, which is performance.now here; std's Instant would panic in the browser), and a
//! link carrying an edited model (deflate and base64 in wasm).
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]
#![cfg(target_arch = "wasm32")]

use tandem::analysis::{AnalysisSettings, analyse};
use tandem::solver::{self, Parameters};
use tandem::{Helicopter, presets};
use wasm_bindgen_test::{console_log, wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

const FREQUENCIES: [(f64, &[f64]); 2] = [
    (0.0, &[25.443, 25.815, 82.890, 161.918]),
    (30.0, &[30.326, 31.493, 72.385, 80.445, 91.846, 162.033]),
];

#[wasm_bindgen_test]
fn same_frequencies_as_native() {
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    for (omega, expected) in FREQUENCIES {
        let modes = solver::solve(&h, &Parameters::of(&h).with_rotor_speed(omega)).expect("solve");
        let got = modes.frequencies();
        assert_eq!(got.len(), expected.len());
        for (g, e) in got.iter().zip(expected) {
            assert!(((g - e) / e).abs() < 1e-4, "Ω = {omega}: {g} vs {e}");
        }
    }
}

#[wasm_bindgen_test]
fn per_frame_analysis_in_the_browser() {
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let settings = AnalysisSettings::default();
    let mut times = Vec::new();
    for i in 0..15 {
        let p = Parameters::of(&h).with_rotor_speed(20.0 + f64::from(i));
        let start = web_time::Instant::now();
        let analysis = analyse(&h, &p, &settings).expect("analysis");
        times.push(start.elapsed().as_secs_f64() * 1e3);
        assert_eq!(
            analysis.outputs.campbell.rotor_speeds().len(),
            tandem::ranges::CAMPBELL_POINTS
        );
    }
    times.sort_by(f64::total_cmp);
    console_log!(
        "wasm per-frame analysis: median {:.3} ms over 15 runs",
        times[7]
    );
}

#[wasm_bindgen_test]
fn an_edited_model_travels_in_a_link() {
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let mut state = tandem::app::AppState::for_preset(&presets::TN3849, &h);
    state.model.engine.mass = 0.1 + 0.2;
    state.parameters = state.parameters.with_rotor_speed(21.7);
    let fragment = tandem::app::session::to_fragment(&state).expect("a link");
    assert!(fragment.contains("&model="), "{fragment}");
    let restored = tandem::app::session::from_fragment(&fragment).expect("opens");
    assert_eq!(restored.state, state);
    assert_eq!(restored.helicopter.model.engine.mass, 0.1 + 0.2);
}
