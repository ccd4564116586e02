//! `cargo bench --bench solve`: the solver's costs on the literal preset. Figures are
//! recorded in docs/PERFORMANCE.md.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use tandem::analysis::{AnalysisSettings, analyse};
use tandem::solver::response::{LoadCase, ResponseSettings, response_curve};
use tandem::solver::{self, Parameters, campbell::campbell, linspace};
use tandem::{Helicopter, presets};

fn main() {
    divan::main();
}

fn preset() -> (Helicopter, Parameters) {
    match Helicopter::from_toml(presets::TN3849.toml) {
        Ok(h) => {
            let p = Parameters::of(&h);
            (h, p)
        }
        Err(e) => panic!("the shipped preset must load: {e}"),
    }
}

/// One solve at Ω = 30: K(Ω), the condensed eigenproblem, normalization, labels.
#[divan::bench]
fn one_solve(bencher: divan::Bencher) {
    let (h, p) = preset();
    bencher.bench(|| solver::solve(divan::black_box(&h), divan::black_box(&p)));
}

/// Fig. 2: 400 rotor speeds over 0–40 rad/s with mode tracking, events and intersections.
#[divan::bench]
fn campbell_400(bencher: divan::Bencher) {
    let (h, p) = preset();
    let speeds = linspace(0.0, 40.0, 400);
    bencher.bench(|| campbell(divan::black_box(&h), &p, &speeds));
}

/// The four load cases at 800 forcing frequencies each, modes already solved.
#[divan::bench]
fn response_4x800(bencher: divan::Bencher) {
    let (h, p) = preset();
    let modes = solver::solve(&h, &p).unwrap_or_else(|e| panic!("{e}"));
    let frequencies = linspace(0.0, 200.0, 800);
    bencher.bench(|| {
        LoadCase::ALL.map(|case| {
            let settings = ResponseSettings {
                case,
                ..ResponseSettings::PAPER
            };
            response_curve(&h, divan::black_box(&modes), &settings, &frequencies)
        })
    });
}

/// Everything the app recomputes when a slider moves (`analysis::analyse`).
#[divan::bench]
fn frame_bundle(bencher: divan::Bencher) {
    let (h, p) = preset();
    let settings = AnalysisSettings::default();
    bencher.bench(|| analyse(divan::black_box(&h), divan::black_box(&p), &settings));
}

/// What the app recomputes while Ω is dragged: the Campbell diagram and the rotor-speed
/// trends are reused from the previous frame (`analysis::analyse_from`).
#[divan::bench]
fn frame_rotor_speed_drag(bencher: divan::Bencher) {
    let (h, p) = preset();
    let settings = AnalysisSettings::default();
    let previous =
        analyse(&h, &p.with_rotor_speed(29.9), &settings).unwrap_or_else(|e| panic!("{e}"));
    bencher.bench(|| {
        tandem::analysis::analyse_from(divan::black_box(&h), &p, &settings, Some(&previous))
    });
}

fn edited_state() -> tandem::app::AppState {
    let (h, _) = preset();
    let mut state = tandem::app::AppState::for_preset(&presets::TN3849, &h);
    state.model.engine.mass = 3.0; // edited: the link carries the model
    state
}

/// The saved state (JSON), made when the state changed (the web writes it to browser storage).
#[divan::bench]
fn saved_state(bencher: divan::Bencher) {
    let state = edited_state();
    bencher.bench(|| {
        tandem::app::session::to_saved(divan::black_box(&state), &tandem::app::Views::default())
    });
}

/// "Copy link" with an edited model: JSON, deflate, base64url.
#[divan::bench]
fn link(bencher: divan::Bencher) {
    let state = edited_state();
    bencher.bench(|| tandem::app::session::to_fragment(divan::black_box(&state)));
}

fn structure_example() -> Helicopter {
    let text = include_str!("../assets/examples/tn3849-structure.toml");
    Helicopter::from_toml(text).unwrap_or_else(|e| panic!("the example must load: {e}"))
}

/// One blade's bending modes from its structure at Ω = 30 (finite elements, at rest and at Ω).
#[divan::bench(args = [20, 40])]
fn blade_from_structure(bencher: divan::Bencher, elements: usize) {
    let h = structure_example();
    let beam = tandem::solver::structure::blade_beam(&h.model.rotor.front).expect("structure");
    bencher.bench(|| beam.modes(30.0, elements, 3));
}

/// The coupled frequencies with N modes per component from the structure (Southwell form):
/// the component modes at rest are computed once; a frame re-solves the synthesis.
#[divan::bench(args = [1, 3])]
fn synthesis_solve(bencher: divan::Bencher, n: usize) {
    use tandem::solver::synthesis::{BladeModeSource, ComponentModes, frequencies};
    let h = structure_example();
    let modes =
        ComponentModes::from_structure(&h, n, BladeModeSource::Southwell, 30.0).expect("modes");
    bencher.bench(|| frequencies(&h, divan::black_box(&modes), 30.0));
}

/// The N-mode synthesis's coupled frequencies (eigenvalues alone) at 400 rotor speeds, no
/// tracking, the synthesis prepared once: the work `benches/synthesis_numpy.py` times in numpy
/// (which also forms M's factor outside its timing).
#[divan::bench(args = [1, 3])]
fn synthesis_sweep_400(bencher: divan::Bencher, n: usize) {
    use tandem::solver::synthesis::{BladeModeSource, ComponentModes, Synthesis};
    let h = structure_example();
    let modes =
        ComponentModes::from_structure(&h, n, BladeModeSource::Southwell, 0.0).expect("modes");
    let synthesis = Synthesis::new(&h, &modes).expect("synthesis");
    let speeds = linspace(0.0, 40.0, 400);
    bencher.bench(|| {
        divan::black_box(&speeds)
            .iter()
            .map(|w| synthesis.frequencies(*w))
            .collect::<Vec<_>>()
    });
}

/// Preparing that synthesis (the integrals, M, its factor and the condensed A₀, A₂): once per
/// model, N or blade modes.
#[divan::bench(args = [1, 3])]
fn synthesis_prepare(bencher: divan::Bencher, n: usize) {
    use tandem::solver::synthesis::{BladeModeSource, ComponentModes, Synthesis};
    let h = structure_example();
    let modes =
        ComponentModes::from_structure(&h, n, BladeModeSource::Southwell, 0.0).expect("modes");
    bencher.bench(|| Synthesis::new(&h, divan::black_box(&modes)));
}

/// The whole bundle for the example with structural tables, the Campbell overlay on N = 3
/// modes per component (Southwell form and exact blades at 21 speeds), and a frame dragging
/// Ω there (the turning blades, the convergence's syntheses and the N = 3 coupled modes
/// re-solved) or K (that and the paper's Campbell diagram, fig. 4 and the rotor-speed trends).
/// A frame of a model with structural tables at N = 3 (the Structure tab's part), the plots
/// on the paper's model.
#[divan::bench(args = ["bundle", "rotor_speed_drag", "southwell_drag"])]
fn frame_structure(bencher: divan::Bencher, frame: &str) {
    structure_frame(bencher, frame, tandem::analysis::Basis::Given);
}

/// A frame with the N-mode model (N = 3) in every plot, the paper's as its ghost, every part
/// asked for (`AnalysisSettings::default()`'s `Parts::ALL`).
#[divan::bench(args = ["bundle", "rotor_speed_drag", "damping_drag"])]
fn frame_n_mode_model(bencher: divan::Bencher, frame: &str) {
    structure_frame(bencher, frame, tandem::analysis::Basis::Structure);
}

/// The N-mode model's Ω drag with only the parts of the lower panel's tab asked for: the
/// Structure tab (its blades at Ω, convergence, coupled modes; no figs. 4–5), as in the e2e,
/// or the Trends tab (figs. 4–5, not the Structure tab's), or neither.
#[divan::bench(args = ["structure_tab", "trends_tab", "neither"])]
fn frame_n_mode_model_drag(bencher: divan::Bencher, tab: &str) {
    let parts = tandem::analysis::Parts {
        trends: tab == "trends_tab",
        structure_at_speed: tab == "structure_tab",
    };
    structure_frame_with(
        bencher,
        "rotor_speed_drag",
        tandem::analysis::Basis::Structure,
        parts,
    );
}

fn structure_frame(bencher: divan::Bencher, frame: &str, basis: tandem::analysis::Basis) {
    structure_frame_with(bencher, frame, basis, tandem::analysis::Parts::ALL);
}

fn structure_frame_with(
    bencher: divan::Bencher,
    frame: &str,
    basis: tandem::analysis::Basis,
    parts: tandem::analysis::Parts,
) {
    let h = structure_example();
    let p = tandem::solver::Parameters::of(&h);
    let settings = AnalysisSettings {
        structure_modes: tandem::solver::synthesis::BendingModes::all(3),
        basis,
        parts,
        ..AnalysisSettings::default()
    };
    let before = match frame {
        "rotor_speed_drag" => Some(p.with_rotor_speed(29.9)),
        "southwell_drag" => Some(p.with_southwell(p.southwell_front - 0.05)),
        "damping_drag" => Some(tandem::solver::Parameters {
            structural_damping: p.structural_damping - 0.01,
            ..p
        }),
        _ => None,
    };
    let previous = before.map(|q| analyse(&h, &q, &settings).unwrap_or_else(|e| panic!("{e}")));
    bencher.bench(|| {
        tandem::analysis::analyse_from(divan::black_box(&h), &p, &settings, previous.as_ref())
    });
}

/// The paper's helicopter with an absorber at the cockpit tuned to 3P (every plot from the given
/// modes with it, the helicopter without it faint): a frame while Ω or ω_f1 is dragged, and a
/// whole analysis (the absorber itself edited: a new model).
#[divan::bench(args = ["rotor_speed_drag", "fuselage_drag", "model_changed"])]
fn frame_with_absorber(bencher: divan::Bencher, frame: &str) {
    let mut model = tandem::model::ModelFile::from_toml(tandem::presets::TN3849.toml)
        .unwrap_or_else(|e| panic!("{e}"));
    model.absorbers = vec![tandem::model::Absorber {
        s_over_l: 0.0,
        mass: 0.28,
        frequency: 90.0,
        damping_ratio: 0.05,
    }];
    let h = Helicopter::new(&model).unwrap_or_else(|e| panic!("{e}"));
    let p = tandem::solver::Parameters::of(&h);
    let settings = AnalysisSettings::default();
    let before = match frame {
        "rotor_speed_drag" => Some(p.with_rotor_speed(29.9)),
        "fuselage_drag" => {
            Some(p.with_fuselage_bending_frequency(p.fuselage_bending_frequency - 0.1))
        }
        _ => None,
    };
    let previous = before.map(|q| analyse(&h, &q, &settings).unwrap_or_else(|e| panic!("{e}")));
    bencher.bench(|| {
        tandem::analysis::analyse_from(divan::black_box(&h), &p, &settings, previous.as_ref())
    });
}

/// The e2e's absorber frame as the app asks it: the link
/// `preset=tn3849&omega=30&wf=89.2&kf=6.2&kr=6.2&g=0.1&case=III&method=full&ab=0:0.28:90:0`
/// (one undamped absorber at the cockpit tuned to 3P, load case III, the full method, g_h =
/// 0.1), the settings `TandemApp::recompute_if_needed` passes, the previous frame at Ω − 0.1;
/// every part asked for (the Trends tab shown, as the link opens), or figs. 4–5 not.
#[divan::bench(args = ["rotor_speed_drag", "rotor_speed_drag_no_trends"])]
fn frame_absorber_link(bencher: divan::Bencher, frame: &str) {
    use tandem::solver::response::Method;
    let mut model = tandem::model::ModelFile::from_toml(tandem::presets::TN3849.toml)
        .unwrap_or_else(|e| panic!("{e}"));
    model.absorbers = vec![tandem::model::Absorber {
        s_over_l: 0.0,
        mass: 0.28,
        frequency: 90.0,
        damping_ratio: 0.0,
    }];
    let h = Helicopter::new(&model).unwrap_or_else(|e| panic!("{e}"));
    let p = Parameters {
        rotor_speed: 30.0,
        fuselage_bending_frequency: 89.2,
        southwell_front: 6.2,
        southwell_rear: 6.2,
        structural_damping: 0.1,
    };
    let settings = AnalysisSettings {
        response: ResponseSettings {
            case: LoadCase::III,
            method: Method::Full,
            ..ResponseSettings::PAPER
        },
        parts: tandem::analysis::Parts {
            trends: frame == "rotor_speed_drag",
            ..tandem::analysis::Parts::ALL
        },
        ..AnalysisSettings::default()
    };
    let before = p.with_rotor_speed(29.9);
    let previous = analyse(&h, &before, &settings).unwrap_or_else(|e| panic!("{e}"));
    bencher.bench(|| {
        tandem::analysis::analyse_from(divan::black_box(&h), &p, &settings, Some(&previous))
    });
}

/// `tandem map`'s work for a 1000 × 1000 design map (ω_f1 60–140 against ω_e 80–180, the margin
/// from 3P and 6P over ±5 % of Ω at 5 speeds, no amplitude) on every core, and a 200 × 200 one
/// on one thread (the app's map, which wasm computes on the page's one thread).
#[divan::bench(args = [1000, 200], sample_count = 3, sample_size = 1)]
fn design_map(bencher: divan::Bencher, cells: usize) {
    use tandem::solver::design::{Axis, Design, DesignParameter, Grid, MapSettings};
    let (h, p) = preset();
    let mut settings = MapSettings::blade_passages(&h, 0.05, 5);
    settings.amplitude = false;
    let axis = |parameter, from, to| Axis {
        parameter,
        from,
        to,
        count: cells,
    };
    let design = Design {
        model: h.model.clone(),
        parameters: p,
    };
    let x = axis(DesignParameter::FuselageFrequency, 60.0, 140.0);
    let y = axis(DesignParameter::EngineFrequency, 80.0, 180.0);
    let grid = Grid::new(design, x, y, 1_000_000).unwrap_or_else(|e| panic!("{e}"));
    let threads = if cells == 200 { 1 } else { 0 };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap_or_else(|e| panic!("{e}"));
    bencher.bench(|| pool.install(|| grid.evaluate_all(&h, &settings).map(|c| c.len())));
}
