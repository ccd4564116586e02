//! The coupled system with N bending modes per component (PHYSICS.md §19).
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use tandem::solver::synthesis::{
    BendingModes, BladeModeSource, ComponentModes, frequencies, matrices,
};
use tandem::solver::{self, Parameters};
use tandem::{Helicopter, presets};

fn example() -> Helicopter {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/examples/tn3849-structure.toml"
    ))
    .expect("the example");
    Helicopter::from_toml(&text).expect("valid")
}

/// With one mode per component and the model's own mode data, the synthesis is the paper's
/// eight-coordinate system: M and K entry for entry, the frequencies to 1e-12, at rest and
/// turning, for both presets.
#[test]
fn one_mode_each_is_the_eight_coordinate_system() {
    for preset in [presets::TN3849, presets::TN3849_AUTHORS] {
        let h = Helicopter::from_toml(preset.toml).expect("preset");
        for omega in [0.0, 20.0, 30.0] {
            let p = Parameters::of(&h)
                .with_rotor_speed(omega)
                .with_fuselage_bending_frequency(95.0);
            let given = ComponentModes::given(&h, &p);
            assert_eq!(given.layout().count(), 8);
            let (m, k) = matrices(&h, &given, omega);
            let k8 = solver::stiffness_matrix(&h, &p);
            for i in 0..8 {
                for j in 0..8 {
                    let scale = h.mass[(i, i)].abs().max(h.mass[(j, j)].abs());
                    assert!(
                        (m[(i, j)] - h.mass[(i, j)]).abs() <= 1e-14 * scale,
                        "M[{i},{j}]"
                    );
                    assert!((k[(i, j)] - k8[(i, j)]).abs() <= 1e-12 * k8[(i, i)].abs().max(1.0));
                }
            }
            let got = frequencies(&h, &given, omega).expect("frequencies");
            let paper = solver::solve(&h, &p).expect("modes");
            let expected: Vec<f64> = paper.elastic.iter().map(|m| m.frequency).collect();
            assert_eq!(got.len(), expected.len(), "Ω = {omega}");
            for (a, b) in got.iter().zip(&expected) {
                assert!((a - b).abs() <= 1e-12 * b, "Ω = {omega}: {a} against {b}");
            }
        }
    }
}

/// More modes per component: 5 + 3N coordinates, and the coupled frequencies converge from
/// above as N grows (each added mode relaxes a constraint: Rayleigh–Ritz); the lowest ones
/// settle first.
#[test]
fn more_modes_lower_the_frequencies_and_converge() {
    let h = example();
    let omega = 30.0;
    let runs: Vec<Vec<f64>> = (1..=4)
        .map(|n| {
            let modes = ComponentModes::from_structure(&h, n, BladeModeSource::Southwell, omega)
                .expect("component modes");
            assert_eq!(modes.layout().count(), 5 + 3 * n);
            frequencies(&h, &modes, omega).expect("frequencies")
        })
        .collect();
    for pair in runs.windows(2) {
        for (coarse, fine) in pair[0].iter().zip(&pair[1]) {
            assert!(fine <= &(coarse * (1.0 + 1e-12)), "{coarse} -> {fine}");
        }
    }
    // The first six move less from N = 3 to 4 than from N = 1 to 2.
    let steps =
        |a: &[f64], b: &[f64]| -> Vec<f64> { a.iter().zip(b).map(|(x, y)| x - y).collect() };
    let (early, late) = (steps(&runs[0], &runs[1]), steps(&runs[2], &runs[3]));
    for (i, (early, late)) in early.iter().zip(&late).take(6).enumerate() {
        assert!(
            late <= &(early + 1e-9),
            "mode {}: {early} then {late}",
            i + 1
        );
    }
}

/// The exact rotating blades against the Southwell form: the same at rest, within 1 % at the
/// operating speed for the example (its Southwell coefficients are the Rayleigh quotients).
#[test]
fn exact_rotating_blades_against_the_southwell_form() {
    let h = example();
    let [southwell, exact] =
        tandem::solver::synthesis::southwell_and_exact(&h, BendingModes::all(2), 0.0)
            .expect("at rest");
    assert_eq!(southwell, exact);
    let [southwell, exact] =
        tandem::solver::synthesis::southwell_and_exact(&h, BendingModes::all(2), 30.0)
            .expect("turning");
    for (s, x) in southwell.iter().zip(&exact).take(6) {
        assert!((s / x - 1.0).abs() < 0.01, "{s} against {x}");
    }
    // The error of the Southwell form is not zero where the blades bend.
    assert!(
        southwell
            .iter()
            .zip(&exact)
            .any(|(s, x)| (s / x - 1.0).abs() > 1e-3)
    );
}

/// The app's bundle with a structural model: the component modes, the convergence in N and
/// the Campbell overlay, and an incremental analysis (Ω dragged) equal to a full one.
#[test]
fn the_analysis_of_a_model_with_structure() {
    use tandem::analysis::{
        AnalysisSettings, CONVERGENCE_MODES, STRUCTURE_CAMPBELL_POINTS, analyse, analyse_from,
    };
    let h = example();
    let settings = AnalysisSettings {
        campbell_points: 41,
        response_points: 50,
        trend_points: 7,
        ..AnalysisSettings::default()
    };
    let p = Parameters::of(&h);
    let full = analyse(&h, &p, &settings).expect("analysis");
    let structure = full.structure.as_ref().expect("the example has structure");
    let convergence = structure
        .convergence
        .as_ref()
        .expect("all three components");
    assert_eq!(convergence.len(), CONVERGENCE_MODES);
    let campbell = structure.campbell.as_ref().expect("overlay");
    assert_eq!(campbell.rotor_speeds.len(), STRUCTURE_CAMPBELL_POINTS);
    // One mode each from the structure is what the overlay's Southwell form shows at Ω = 30.
    let k = campbell
        .rotor_speeds
        .iter()
        .position(|w| *w == 30.0)
        .expect("Ω = 30 sampled");
    assert_eq!(campbell.southwell[k], convergence[0]);
    // The exact blades, recomputed there with the fuselage's modes kept from rest.
    let [_, exact] = tandem::solver::synthesis::southwell_and_exact(&h, BendingModes::all(1), 30.0)
        .expect("Ω = 30");
    assert_eq!(campbell.exact[k], exact);
    assert_eq!(
        structure.front.as_ref().expect("front").modes.len(),
        CONVERGENCE_MODES
    );
    // The coupled modes at Ω with 2/3/3 modes, from the blades the tab solved at Ω: the same
    // as solving the blades again.
    let counts = BendingModes {
        fuselage: 2,
        front: 3,
        rear: 3,
    };
    let with_counts = AnalysisSettings {
        structure_modes: counts,
        ..settings
    };
    let analysed = analyse(&h, &p, &with_counts).expect("analysis");
    let coupled = analysed
        .structure
        .as_ref()
        .and_then(|s| s.coupled.as_ref())
        .expect("coupled modes");
    let at_rest =
        ComponentModes::from_structure(&h, CONVERGENCE_MODES, BladeModeSource::Southwell, 0.0)
            .expect("modes");
    let turning = at_rest.turning(&h, counts, p.rotor_speed).expect("turning");
    let cold = tandem::solver::synthesis::Synthesis::new(&h, &turning)
        .and_then(|s| s.modes(p.rotor_speed))
        .expect("cold");
    assert_eq!(coupled.modes, cold);
    let dragged = p.with_rotor_speed(25.0);
    let incremental = analyse_from(&h, &dragged, &settings, Some(&full)).expect("incremental");
    assert_eq!(incremental, analyse(&h, &dragged, &settings).expect("full"));
    // The shipped preset has none.
    let preset = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let plain = analyse(&preset, &Parameters::of(&preset), &settings).expect("analysis");
    assert!(plain.structure.is_none());
}

/// The given modes filled in from the structure: the paper's eight-coordinate model then gives
/// the synthesis's one-mode-each frequencies from the structure, to 1e-12.
#[test]
fn given_modes_filled_from_the_structure_give_the_synthesis_frequencies() {
    use tandem::solver::structure::{fuselage_with_computed_mode, rotor_with_computed_mode};
    let h = example();
    let mut model = h.model.clone();
    model.rotor.front = rotor_with_computed_mode(&model.rotor.front).expect("front");
    model.rotor.rear = rotor_with_computed_mode(&model.rotor.rear).expect("rear");
    model.fuselage =
        fuselage_with_computed_mode(&model.fuselage, h.fuselage.hub_distance).expect("fuselage");
    let filled = Helicopter::new(&model).expect("still valid");
    for omega in [0.0, 30.0] {
        let p = Parameters::of(&filled).with_rotor_speed(omega);
        let eight: Vec<f64> = solver::solve(&filled, &p)
            .expect("modes")
            .elastic
            .iter()
            .map(|m| m.frequency)
            .collect();
        let modes = ComponentModes::from_structure(&h, 1, BladeModeSource::Southwell, omega)
            .expect("component modes");
        let synthesis = frequencies(&h, &modes, omega).expect("frequencies");
        assert_eq!(eight.len(), synthesis.len());
        for (a, b) in eight.iter().zip(&synthesis) {
            assert!((a - b).abs() <= 1e-12 * b, "Ω = {omega}: {a} against {b}");
        }
    }
}

/// The synthesis's response (direct solve) with one given mode each is the 8-coordinate direct
/// solve, for every load case and a few stations and frequencies.
#[test]
fn the_synthesis_response_is_the_eight_coordinate_direct_solve() {
    use tandem::solver::response::{
        HubForce, HubForces, LoadCase, Method, ResponseSettings, direct_response,
    };
    use tandem::solver::synthesis::Synthesis;
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let p = Parameters::of(&h);
    let synthesis = Synthesis::new(&h, &ComponentModes::given(&h, &p)).expect("synthesis");
    for case in LoadCase::ALL {
        for station in [0.0, 0.45, 1.0] {
            let settings = ResponseSettings {
                case,
                hub_forces: HubForces {
                    front: HubForce::new(0.3, 40.0),
                    rear: HubForce::new(0.9, -75.0),
                },
                station,
                method: Method::Full,
            };
            for w in [5.0, 31.3, 90.0, 170.0] {
                let got = synthesis
                    .response(&settings, p.rotor_speed, p.structural_damping, w)
                    .expect("synthesis response");
                let expected = direct_response(&h, &p, &settings, w).expect("direct");
                let scale = expected.amplitude;
                assert!(
                    (got.in_phase - expected.in_phase).abs() <= 1e-10 * scale
                        && (got.out_of_phase - expected.out_of_phase).abs() <= 1e-10 * scale,
                    "case {case:?}, s = {station}, ω = {w}: {got:?} against {expected:?}"
                );
            }
        }
    }
}

/// Every plot of the N-mode model, from the synthesis of one given mode each (the paper's
/// system), is the paper model's to 1e-10: the Campbell diagram tracked curve for curve with
/// its S/A, dominant coordinates, crossings, veerings and nP resonances; figs. 4–5 tracked;
/// the response with each mode's term; the blade-passage response against Ω; the margins;
/// the forced motion.
#[test]
fn every_n_mode_plot_with_one_given_mode_is_the_papers() {
    use tandem::analysis::{Model, forced_motion};
    use tandem::solver::campbell::{campbell, margins};
    use tandem::solver::response::{LoadCase, Method, ResponseSettings, response_curve};
    use tandem::solver::sweep::{Swept, TrackedSweep, sweep};
    use tandem::solver::synthesis::{
        Synthesis, harmonic_response, synthesis_campbell, synthesis_margins, synthesis_trend,
    };
    use tandem::solver::trends::rotor_speed_trends;
    let close = |a: f64, b: f64, what: &str| {
        assert!(
            (a - b).abs() <= 1e-10 * b.abs().max(1e-12),
            "{what}: {a} against {b}"
        );
    };
    let same_tracking = |ours: &TrackedSweep, paper: &TrackedSweep, what: &str| {
        assert_eq!(ours.curves.len(), paper.curves.len(), "{what}");
        for (c, (a, b)) in ours.curves.iter().zip(&paper.curves).enumerate() {
            for (x, y) in a.frequencies.iter().zip(&b.frequencies) {
                close(*x, *y, &format!("{what} curve {c}"));
            }
            assert_eq!(a.symmetry, b.symmetry, "{what} curve {c}");
            assert_eq!(a.dominant, b.dominant, "{what} curve {c}");
            assert_eq!(a.sorted_index, b.sorted_index, "{what} curve {c}");
        }
        let events = |t: &TrackedSweep| (t.crossings.len(), t.veerings.len());
        assert_eq!(events(ours), events(paper), "{what}");
        for (x, y) in ours.crossings.iter().zip(&paper.crossings) {
            assert_eq!(x.curves, y.curves, "{what}");
            close(x.at, y.at, what);
        }
    };
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let p = Parameters::of(&h).with_rotor_speed(30.0);
    let given = Synthesis::new(&h, &ComponentModes::given(&h, &p)).expect("synthesis");

    let speeds = solver::linspace(0.0, 40.0, 81);
    let ours = synthesis_campbell(&h, &given, &speeds).expect("ours");
    let paper = campbell(&h, &p, &speeds).expect("paper");
    same_tracking(&ours.tracked, &paper.tracked, "Campbell");
    assert_eq!(ours.intersections.len(), paper.intersections.len());
    for (x, y) in ours.intersections.iter().zip(&paper.intersections) {
        assert_eq!((x.curve, x.harmonic), (y.curve, y.harmonic));
        close(x.rotor_speed, y.rotor_speed, "resonance");
    }
    for (x, y) in ours
        .uncoupled
        .front_bending
        .iter()
        .zip(&paper.uncoupled.front_bending)
    {
        close(*x, *y, "uncoupled blade bending");
    }
    close(
        ours.uncoupled.fuselage_bending,
        paper.uncoupled.fuselage_bending,
        "fuselage",
    );

    for (swept, (from, to)) in [
        (Swept::FuselageFrequency, (40.0, 160.0)),
        (Swept::Southwell, (0.0, 12.0)),
    ] {
        let values = solver::linspace(from, to, 31);
        let ours = synthesis_trend(&h, &given, swept, &values, 30.0).expect("ours");
        let paper = sweep(&h, &p, swept, &values).expect("paper");
        same_tracking(&ours, &paper, &format!("{swept:?}"));
    }

    let modes = solver::solve(&h, &p).expect("paper modes");
    let at = given.modes(30.0).expect("modes");
    for method in [Method::Paper, Method::Full] {
        let settings = ResponseSettings {
            case: LoadCase::III,
            method,
            ..ResponseSettings::PAPER
        };
        let forcing = [10.0, 45.0, 90.0, 170.0];
        let ours = given
            .response_curve(&at, &settings, p.structural_damping, &forcing)
            .expect("ours");
        let paper = response_curve(&h, &modes, &settings, &forcing).expect("paper");
        assert_eq!(ours.mode_numbers, paper.mode_numbers);
        // Each mode's part of the response (P, Q scale with the mode's normalization).
        for (a, b) in ours.terms.iter().zip(&paper.terms) {
            let scale = b.in_phase.abs() + b.out_of_phase.abs();
            assert!(
                (a.in_phase - b.in_phase).abs() <= 1e-10 * scale
                    && (a.out_of_phase - b.out_of_phase).abs() <= 1e-10 * scale
            );
        }
        for (a, b) in ours.points.iter().zip(&paper.points) {
            close(a.amplitude, b.amplitude, "response");
        }
        let forced = |model| forced_motion(&h, model, &settings, 88.0).expect("forced");
        let structural = Model::Synthesis {
            synthesis: &given,
            modes: &at,
            damping: p.structural_damping,
        };
        let (a, b) = (forced(structural), forced(Model::Given(&modes)));
        let largest = b.coordinates.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for (x, y) in a.coordinates.iter().zip(&b.coordinates) {
            assert!((x - y).norm() <= 1e-10 * largest, "forced {x} against {y}");
        }
        let numbers = |m: &tandem::analysis::ForcedMotion| -> Vec<usize> {
            m.shares.iter().map(|s| s.0).collect()
        };
        assert_eq!(numbers(&a), numbers(&b));
    }

    let settings = ResponseSettings::PAPER;
    let speeds = solver::linspace(0.0, 40.0, 21);
    let ours =
        harmonic_response(&given, &settings, p.structural_damping, 3, &speeds).expect("ours");
    let paper = rotor_speed_trends(&h, &p, &settings, 3, &speeds)
        .expect("paper")
        .harmonic;
    assert_eq!(ours.rotor_speeds, paper.rotor_speeds);
    for (a, b) in ours.points.iter().zip(&paper.points) {
        close(a.amplitude, b.amplitude, "3P response");
    }

    let band = (28.5, 31.5);
    let ours = synthesis_margins(&h, &given, 30.0, band, 11).expect("ours");
    let paper = margins(&h, &p, band, 11).expect("paper");
    for (a, b) in ours.modes.iter().zip(&paper.modes) {
        for (x, y) in a.margins.iter().zip(&b.margins) {
            close(*x, *y, "margin");
        }
    }
}

/// A structure can drive its component's given mode: the coupled model then uses the first
/// computed mode (frequency, Rayleigh K, ordinates), recomputed from the table on every load,
/// and the switch survives a TOML round trip.
#[test]
fn a_structure_can_be_the_given_mode() {
    use tandem::solver::structure::{fuselage_with_computed_mode, rotor_with_computed_mode};
    let mut model = example().model;
    for structure in [
        &mut model.rotor.front.structure,
        &mut model.rotor.rear.structure,
    ] {
        structure.as_mut().expect("blade table").use_computed_mode = true;
    }
    model
        .fuselage
        .structure
        .as_mut()
        .expect("fuselage table")
        .use_computed_mode = true;
    let text = model.to_toml().expect("export");
    assert!(text.contains("use_computed_mode = true"), "{text}");
    let h = Helicopter::from_toml(&text).expect("valid");
    let front = rotor_with_computed_mode(&model.rotor.front).expect("computed");
    assert_eq!(h.model.rotor.front, front);
    assert_ne!(front.bending_frequency, model.rotor.front.bending_frequency);
    let l = example().fuselage.hub_distance;
    let fuselage = fuselage_with_computed_mode(&model.fuselage, l).expect("computed");
    assert_eq!(h.model.fuselage, fuselage);
    let p = Parameters::of(&h);
    assert_eq!(p.southwell_front, front.southwell);
    assert_eq!(p.fuselage_bending_frequency, fuselage.bending_frequency);
    // The 8-coordinate model on the computed modes is the one-mode synthesis from the
    // structure.
    let direct = solver::solve(&h, &p).expect("solve").frequencies();
    let synthesis = frequencies(
        &h,
        &ComponentModes::from_structure(&h, 1, BladeModeSource::Southwell, p.rotor_speed)
            .expect("modes"),
        p.rotor_speed,
    )
    .expect("synthesis");
    for (a, b) in direct.iter().zip(&synthesis) {
        assert!((a - b).abs() <= 1e-12 * b, "{a} against {b}");
    }
    // Off, the given mode is as written.
    assert_eq!(
        example().model.rotor.front.bending_frequency,
        model.rotor.front.bending_frequency
    );
}

/// The synthesis's coupled modes with three modes per component from the structure: each
/// solves K q = ω² M q, they are M-orthonormal (rigid and elastic together), and their
/// frequencies are [`Synthesis::frequencies`]; two zero-frequency modes turning, four at rest.
#[test]
fn the_synthesis_modes_are_m_orthonormal_eigenvectors() {
    use tandem::solver::synthesis::Synthesis;
    let h = example();
    let modes =
        ComponentModes::from_structure(&h, 3, BladeModeSource::Southwell, 0.0).expect("modes");
    let synthesis = Synthesis::new(&h, &modes).expect("synthesis");
    for (omega, rigid) in [(30.0, 2), (0.0, 4)] {
        let (m, k) = matrices(&h, &modes, omega);
        let solved = synthesis.modes(omega).expect("modes");
        assert_eq!(solved.rigid_body.len(), rigid, "Ω = {omega}");
        assert_eq!(solved.rigid_body.len() + solved.elastic.len(), 14);
        let expected = synthesis.frequencies(omega).expect("frequencies");
        let got: Vec<f64> = solved.elastic.iter().map(|m| m.frequency).collect();
        // The frequencies alone come from the condensed problem: the same to round-off.
        assert_eq!(got.len(), expected.len());
        for (a, b) in got.iter().zip(&expected) {
            assert!((a - b).abs() <= 1e-12 * b, "Ω = {omega}: {a} against {b}");
        }
        let all: Vec<_> = solved.rigid_body.iter().chain(&solved.elastic).collect();
        let scale = k.diagonal().amax();
        for (i, a) in all.iter().enumerate() {
            let qa = nalgebra::DVector::from_column_slice(&a.coefficients);
            let residual = &k * &qa - &m * &qa * a.frequency.powi(2);
            assert!(
                residual.amax() <= 1e-9 * scale,
                "Ω = {omega}, mode {i}: {residual}"
            );
            for (j, b) in all.iter().enumerate() {
                let qb = nalgebra::DVector::from_column_slice(&b.coefficients);
                let product = qa.dot(&(&m * &qb));
                let expected = if i == j { 1.0 } else { 0.0 };
                assert!(
                    (product - expected).abs() <= 1e-10,
                    "Ω = {omega}: q{i}ᵀ M q{j} = {product}"
                );
            }
        }
    }
}

/// The modal sum over every synthesis mode (the zero-frequency ones as ω_r = 0) is the direct
/// solve, with three modes per component and phased hub forces.
#[test]
fn the_synthesis_modal_sum_is_its_direct_solve() {
    use tandem::solver::response::{HubForce, HubForces, LoadCase, Method, ResponseSettings};
    use tandem::solver::synthesis::Synthesis;
    let h = example();
    let omega = 30.0;
    let modes =
        ComponentModes::from_structure(&h, 3, BladeModeSource::Exact, omega).expect("modes");
    let synthesis = Synthesis::new(&h, &modes).expect("synthesis");
    let solved = synthesis.modes(omega).expect("modes");
    let settings = ResponseSettings {
        case: LoadCase::V,
        hub_forces: HubForces {
            front: HubForce::new(0.7, 25.0),
            rear: HubForce::new(0.4, -110.0),
        },
        station: 0.3,
        method: Method::Full,
    };
    let forcing = [4.0, 29.0, 61.0, 95.0, 180.0];
    let modal = synthesis
        .response_curve(&solved, &settings, 0.05, &forcing)
        .expect("modal");
    for (point, &w) in modal.points.iter().zip(&forcing) {
        let direct = synthesis
            .response(&settings, omega, 0.05, w)
            .expect("direct");
        let scale = direct.amplitude;
        assert!(
            (point.in_phase - direct.in_phase).abs() <= 1e-9 * scale
                && (point.out_of_phase - direct.out_of_phase).abs() <= 1e-9 * scale,
            "ω = {w}: {point:?} against {direct:?}"
        );
    }
}

/// With one given mode each, the synthesis's modes are the paper's: frequencies, S/A labels,
/// kinetic-energy shares and drawn shapes (the 8-coordinate vector scaled to unit generalized
/// mass, up to sign); and its modal response is the 8-coordinate one for both methods.
#[test]
fn one_given_mode_each_gives_the_papers_modes_shapes_and_response() {
    use tandem::solver::Coefficients;
    use tandem::solver::response::{LoadCase, Method, ResponseSettings, response_curve};
    use tandem::solver::shape::{Component, energy_shares, energy_shares_of, mode_shape, shape_of};
    use tandem::solver::synthesis::Synthesis;
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    for omega in [0.0, 30.0] {
        let p = Parameters::of(&h).with_rotor_speed(omega);
        let synthesis = Synthesis::new(&h, &ComponentModes::given(&h, &p)).expect("synthesis");
        let ours = synthesis.modes(omega).expect("modes");
        let paper = solver::solve(&h, &p).expect("paper");
        assert_eq!(ours.elastic.len(), paper.elastic.len());
        for (a, b) in ours.elastic.iter().zip(&paper.elastic) {
            assert!((a.frequency - b.frequency).abs() <= 1e-12 * b.frequency);
            assert_eq!(a.symmetry, b.symmetry, "mode {}", b.number);
            // The uncoupled component mode it is mostly made of, and that mode's frequency.
            let alone = synthesis.uncoupled(&a.coefficients, omega);
            let component = Component::dominant(&h, &b.coefficients);
            assert_eq!(alone.component, component, "mode {}", b.number);
            let expected = component.frequency(&h, &p);
            assert!((alone.frequency - expected).abs() <= 1e-12 * expected.max(1.0));
            let kept: Vec<usize> = component.coordinates().iter().map(|c| c.index()).collect();
            assert_eq!(alone.coordinates, kept);
            let d = synthesis.deflections(&a.coefficients);
            let (e1, e2) = (energy_shares_of(&h, &d), energy_shares(&h, &b.coefficients));
            for (x, y) in [
                (e1.fuselage, e2.fuselage),
                (e1.rotors, e2.rotors),
                (e1.engine, e2.engine),
            ] {
                assert!((x - y).abs() <= 1e-10, "mode {}: {x} against {y}", b.number);
            }
            let unit = b.coefficients.0.map(|x| x / b.generalized_mass.sqrt());
            let sign = if unit[4] * a.coefficients[4] < 0.0 {
                -1.0
            } else {
                1.0
            };
            let expected = mode_shape(&h, &Coefficients(unit.map(|x| sign * x)));
            let got = shape_of(&h, &d);
            let lines = |s: &tandem::solver::shape::ModeShape| {
                let mut all = s.fuselage.clone();
                all.extend(&s.front_blade);
                all.extend(&s.rear_blade);
                all.extend([s.engine, s.engine_mount]);
                all
            };
            for (x, y) in lines(&got).iter().zip(lines(&expected)) {
                assert!(
                    (x[0] - y[0]).abs() <= 1e-9 && (x[1] - y[1]).abs() <= 1e-9,
                    "{x:?} {y:?}"
                );
            }
        }
        for method in [Method::Paper, Method::Full] {
            let settings = ResponseSettings {
                case: LoadCase::IV,
                method,
                ..ResponseSettings::PAPER
            };
            let forcing = [3.0, 31.0, 88.0, 150.0];
            let expected = response_curve(&h, &paper, &settings, &forcing).expect("paper");
            let got = synthesis
                .response_curve(&ours, &settings, p.structural_damping, &forcing)
                .expect("ours");
            for (a, b) in got.points.iter().zip(&expected.points) {
                let scale = b.amplitude;
                assert!(
                    (a.in_phase - b.in_phase).abs() <= 1e-10 * scale
                        && (a.out_of_phase - b.out_of_phase).abs() <= 1e-10 * scale,
                    "Ω = {omega}, {method:?}: {a:?} against {b:?}"
                );
            }
        }
    }
}

/// With 2/3/3 modes: the coordinates' names in order (b0, b0bar, a0, c0, b1–b2, a1–a3, c1–c3,
/// wf), and a vector on a_3 alone is the blades' third bending mode, uncoupled at the front
/// blade's own third frequency at Ω (the blade solved by itself).
#[test]
fn the_coordinates_are_named_and_a_blade_mode_alone_is_its_own() {
    use tandem::solver::shape::Component;
    use tandem::solver::structure::blade_modes;
    use tandem::solver::synthesis::Synthesis;
    let h = example();
    let omega = 30.0;
    let counts = BendingModes {
        fuselage: 2,
        front: 3,
        rear: 3,
    };
    let at_rest =
        ComponentModes::from_structure(&h, 4, BladeModeSource::Southwell, 0.0).expect("modes");
    let synthesis = Synthesis::new(&h, &at_rest.turning(&h, counts, omega).expect("turning"))
        .expect("synthesis");
    let names: Vec<String> = (0..synthesis.layout().count())
        .map(|i| synthesis.layout().name(i).0)
        .collect();
    let expected = [
        "b0", "b0bar", "a0", "c0", "b1", "b2", "a1", "a2", "a3", "c1", "c2", "c3", "wf",
    ];
    assert_eq!(names, expected);
    assert_eq!(synthesis.layout().name(8).1, "front blade bending 3");
    let mut q = vec![0.0; 13];
    q[8] = 1.0;
    let alone = synthesis.uncoupled(&q, omega);
    assert_eq!(
        (alone.component, alone.number),
        (Component::BladeBending, 3)
    );
    assert_eq!(alone.coordinates, vec![8, 11]);
    assert_eq!(alone.name(), "blade bending 3");
    let own = blade_modes(&h.model.rotor.front, omega, 3).expect("blade");
    assert!((alone.frequency - own.modes[2].frequency).abs() <= 1e-9 * alone.frequency);
    let mut engine = vec![0.0; 13];
    engine[12] = 1.0;
    let alone = synthesis.uncoupled(&engine, omega);
    assert_eq!(alone.component, Component::Engine);
    let mount = h.engine.mount_frequency;
    assert!((alone.frequency - mount).abs() <= 1e-12 * mount);
}

/// The layout numbers every coordinate once, in the paper's order for one mode each: the
/// eight-coordinate enum's indices are the layout's, and any counts give contiguous groups
/// b0, b̄0, a0, c0, b…, a…, c…, w_f.
#[test]
fn the_layout_numbers_each_coordinate_once() {
    use tandem::solver::{Coordinate, Layout};
    let indices: Vec<usize> = Coordinate::ALL.iter().map(|c| c.index()).collect();
    assert_eq!(indices, (0..8).collect::<Vec<_>>());
    let names: Vec<String> = (0..8).map(|i| Layout::PAPER.name(i).0).collect();
    let expected: Vec<String> = Coordinate::ALL
        .iter()
        .map(|c| c.name().to_owned())
        .collect();
    assert_eq!(names, expected);
    let layout = Layout {
        fuselage: 2,
        front: 3,
        rear: 1,
        absorbers: 2,
    };
    let mut all = vec![
        Layout::TRANSLATION,
        Layout::PITCH,
        Layout::FRONT_FLAPPING,
        Layout::REAR_FLAPPING,
    ];
    all.extend((0..2).map(|k| layout.fuselage_bending(k)));
    all.extend((0..3).map(|k| layout.front_bending(k)));
    all.extend((0..1).map(|k| layout.rear_bending(k)));
    all.push(layout.engine());
    all.extend((0..2).map(|k| layout.absorber(k)));
    assert_eq!(all, (0..layout.count()).collect::<Vec<_>>());
    assert_eq!(layout.count(), 13);
    assert_eq!(
        layout.name(layout.front_bending(2)).1,
        "front blade bending 3"
    );
    assert_eq!(layout.name(layout.absorber(1)).0, "z2");
}

/// Two fuselage modes are coupled only through the hubs and the engine (PHYSICS.md §19): the
/// assembler's M[b1, b2] by hand from the modes' ordinates there.
#[test]
fn two_fuselage_modes_couple_through_the_hubs_and_the_engine() {
    let h = example();
    let modes = ComponentModes::from_structure_each(
        &h,
        BendingModes {
            fuselage: 2,
            front: 1,
            rear: 1,
        },
        BladeModeSource::Southwell,
        0.0,
    )
    .expect("modes");
    let (m, _) = matrices(&h, &modes, 0.0);
    let at = |k: usize, s: f64| {
        let stations = &h.fuselage.stations;
        tandem::solver::components::interpolate_along(
            stations,
            |i| modes.fuselage[k].ordinates[i],
            s,
        )
    };
    let e = h.engine.position_over_l;
    let expected = h.engine.mass * at(0, e) * at(1, e)
        + h.front.hub_mass() * at(0, 0.0) * at(1, 0.0)
        + h.rear.hub_mass() * at(0, 1.0) * at(1, 1.0);
    assert!(
        expected.abs() > 1e-6,
        "the hubs and engine must couple them"
    );
    assert!((m[(4, 5)] - expected).abs() <= 1e-12 * expected.abs());
    assert_eq!(m[(4, 5)], m[(5, 4)]);
}

/// The N-mode model's resonance margins are its own frequencies' distances from the nP lines:
/// each mode's margin at each harmonic, evaluated independently from its frequencies (blades
/// by the Southwell form, as the app's) at every speed of the band (0 where it crosses the
/// line there).
#[test]
fn the_n_mode_margins_are_its_frequencies_distance_from_the_harmonics() {
    use tandem::solver::campbell::BandSpeeds;
    use tandem::solver::synthesis::{southwell_and_exact, structural_model, synthesis_margins};
    let h = example();
    let counts = BendingModes::all(2);
    let band = (28.5, 31.5);
    let model = structural_model(&h, counts).expect("model");
    let margins = synthesis_margins(&h, &model, 30.0, band, 11).expect("margins");
    let speeds = BandSpeeds::new(30.0, band, 11).expect("band").speeds;
    let exact: Vec<Vec<f64>> = speeds
        .iter()
        .map(|&w| southwell_and_exact(&h, counts, w).expect("frequencies")[0].clone())
        .collect();
    assert_eq!(margins.modes.len(), 5 + 3 * 2 - 2);
    let mut crossings = 0;
    for mode in &margins.modes {
        let curve: Vec<f64> = exact.iter().map(|f| f[mode.number - 1]).collect();
        for (line, margin) in margins.per_rev.iter().zip(&mode.margins) {
            let n = f64::from(line.harmonic);
            let excess: Vec<f64> = curve.iter().zip(&speeds).map(|(f, w)| f - n * w).collect();
            let expected = if excess.windows(2).any(|d| d[0] * d[1] <= 0.0) {
                crossings += 1;
                0.0
            } else {
                excess
                    .iter()
                    .zip(&speeds)
                    .map(|(d, w)| 100.0 * d.abs() / (n * w))
                    .fold(f64::INFINITY, f64::min)
            };
            assert!(
                (margin - expected).abs() <= 1e-9 * expected.max(1.0),
                "mode {} at {}P: {margin} against {expected}",
                mode.number,
                line.harmonic
            );
        }
    }
    assert!(
        crossings > 0,
        "the example has a mode on an nP line in this band"
    );
}

/// The example made exactly fore-aft symmetric: both rotors alike, the fuselage's stations,
/// masses and beam mirrored about mid-span, the engine there.
fn fore_aft_symmetric_structure() -> Helicopter {
    let mut model = example().model;
    model.rotor.rear = model.rotor.front.clone();
    let (masses, modes) = ([1.5, 1.0, 2.0, 1.0, 1.5], [1.0, -0.2, -0.6, -0.2, 1.0]);
    model.fuselage.stations = (0..5)
        .map(|i| tandem::model::FuselageStation {
            s_over_l: i as f64 / 4.0,
            length: 64.88,
            mass: masses[i],
            mode: modes[i],
        })
        .collect();
    model.fuselage.cg_over_l = None;
    model.fuselage.gyration_over_l = None;
    model.fuselage.mass = None;
    model.engine.position_over_l = 0.5;
    Helicopter::new(&model).expect("valid")
}

/// The N-mode model's Campbell diagram is tracked by shape as the paper model's: on a fore-aft
/// symmetric helicopter with three modes per component, symmetric and antisymmetric modes do
/// not couple, so their curves cross, and each tracked curve keeps its S/A label at every
/// speed, through the crossings. With one given mode per component (the paper's system) the
/// tracked frequencies are the paper model's tracked curves.
#[test]
fn the_n_mode_campbell_diagram_keeps_each_mode_through_crossings() {
    use tandem::solver::synthesis::tracked_campbell;
    let h = fore_aft_symmetric_structure();
    let speeds = solver::linspace(0.0, 40.0, 81);
    let campbell = tracked_campbell(&h, BendingModes::all(3), &speeds).expect("tracked");
    assert_eq!(campbell.curves.len(), 5 + 3 * 3 - 2);
    for (c, curve) in campbell.curves.iter().enumerate() {
        assert_eq!(curve.frequencies.len(), 81);
        assert!(
            curve.symmetry.iter().all(|s| *s == curve.symmetry[0]),
            "curve {c} changes S/A: {:?}",
            curve.symmetry
        );
    }
    let mixed = campbell.crossings.iter().filter(|x| {
        let (a, b) = x.curves;
        campbell.curves[a].symmetry[0] != campbell.curves[b].symmetry[0]
    });
    assert!(mixed.count() > 0, "an S curve crosses an A curve");

    // One given mode each: the paper's eight coordinates, tracked as the paper model tracks
    // them (curve for curve, through the preset's veerings).
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let p = Parameters::of(&h);
    let speeds = solver::linspace(0.0, 40.0, 81);
    let given = ComponentModes::given(&h, &p);
    let synthesis = tandem::solver::synthesis::Synthesis::new(&h, &given).expect("synthesis");
    let ours = tandem::solver::synthesis::tracked_campbell_of(&synthesis, &speeds).expect("ours");
    let paper = tandem::solver::campbell::campbell(&h, &p, &speeds).expect("paper");
    assert_eq!(ours.curves.len(), paper.tracked.curves.len());
    for (a, b) in ours.curves.iter().zip(&paper.tracked.curves) {
        for (x, y) in a.frequencies.iter().zip(&b.frequencies) {
            // At rest the flapping pair is 0 in both.
            assert!((x - y).abs() <= 1e-9 * y, "{x} against {y}");
        }
        let labels: Vec<_> = b.symmetry.clone();
        assert_eq!(a.symmetry, labels);
    }
}

/// The N-mode model in every plot at the sliders' ends — at rest, barely turning, the top
/// speed, with no damping and the most, the full and the paper's method: an analysis with
/// finite frequencies and responses, never a panic; the ghost is the paper's.
#[test]
fn the_n_mode_analysis_holds_at_the_sliders_ends() {
    use tandem::analysis::{AnalysisSettings, Basis, Shown, analyse};
    use tandem::solver::response::{LoadCase, Method, ResponseSettings};
    let h = example();
    let counts = BendingModes::all(3);
    let ends = [
        (0.0, LoadCase::III, Method::Full),
        (0.5, LoadCase::V, Method::Paper),
    ];
    for omega in [0.0, 0.01, 40.0] {
        for (damping, case, method) in ends {
            let p = Parameters {
                structural_damping: damping,
                ..Parameters::of(&h).with_rotor_speed(omega)
            };
            let settings = AnalysisSettings {
                basis: Basis::Structure,
                structure_modes: counts,
                trend_points: 11,
                campbell_points: 21,
                response_points: 41,
                response: ResponseSettings {
                    case,
                    method,
                    ..ResponseSettings::PAPER
                },
                ..AnalysisSettings::default()
            };
            let what = format!("Ω = {omega}, g = {damping}, {case:?}, {method:?}");
            let a = analyse(&h, &p, &settings).unwrap_or_else(|e| panic!("{what}: {e}"));
            assert_eq!(a.shown, Shown::Structure(counts), "{what}");
            assert!(a.ghost.is_some(), "{what}");
            let curves = &a.outputs.campbell.tracked.curves;
            let finite = curves
                .iter()
                .flat_map(|c| &c.frequencies)
                .all(|f| f.is_finite());
            assert!(finite, "{what}");
            // Undamped, a forcing frequency may hit a natural one: ∞ there, never NaN.
            let points = &a.outputs.response.points;
            assert!(points.iter().all(|r| !r.amplitude.is_nan()), "{what}");
        }
    }
}
