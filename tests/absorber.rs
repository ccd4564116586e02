//! Tuned absorbers (PHYSICS.md §21) against closed forms and identities: Den Hartog's
//! two-degree-of-freedom absorber, a tuned absorber holding its station still, a light one
//! changing nothing, the modal sum equal to the direct solve, and each field's rule.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use nalgebra::{Complex, DMatrix, DVector};
use tandem::analysis::{AnalysisSettings, Shown, analyse};
use tandem::model::{Absorber, ModelError, ModelFile};
use tandem::solver::absorber::{
    direct_solve, equal_peak_fixed_points, equal_peak_tuning, mounted_mass_entries,
};
use tandem::solver::response::{LoadCase, Method, ResponseSettings};
use tandem::solver::synthesis::{ComponentModes, Synthesis};
use tandem::solver::{Parameters, solve};
use tandem::{Helicopter, presets};

fn paper_model() -> ModelFile {
    ModelFile::from_toml(presets::TN3849.toml).expect("preset")
}

fn with_absorbers(absorbers: &[Absorber]) -> Helicopter {
    let mut model = paper_model();
    model.absorbers = absorbers.to_vec();
    Helicopter::new(&model).expect("valid")
}

fn absorber(s_over_l: f64, mass: f64, frequency: f64, damping_ratio: f64) -> Absorber {
    Absorber {
        s_over_l,
        mass,
        frequency,
        damping_ratio,
    }
}

/// |x1| K1 / F of a one-mode primary (mass 1, ω1 = 40 rad/s, undamped) carrying an absorber of
/// mass ratio μ, tuned to `ratio` ω1 with damping ratio ζ, built with the assembler's sprung-mass
/// entries and solved by the app's direct solve.
fn primary_amplitude(mu: f64, ratio: f64, zeta: f64, frequency: f64) -> f64 {
    let (primary_mass, w1) = (1.0, 40.0);
    let a = absorber(0.0, mu * primary_mass, ratio * w1, zeta);
    let mut mass = DMatrix::zeros(2, 2);
    mass[(0, 0)] = primary_mass;
    mounted_mass_entries(&[(0, 1.0)], 1, a.mass, &mut |i, j, v| {
        mass[(i, j)] += v;
        if i != j {
            mass[(j, i)] += v;
        }
    });
    let k1 = primary_mass * w1 * w1;
    let force = DVector::from_vec(vec![Complex::new(1.0, 0.0), Complex::new(0.0, 0.0)]);
    let q = direct_solve(
        &mass,
        &[k1, a.stiffness()],
        &[(1, a.dashpot())],
        0.0,
        frequency,
        &force,
    )
    .expect("solve");
    q[0].norm() * k1
}

/// Den Hartog: tuned to 1/(1 + μ), every damping passes through two fixed points of height
/// √(1 + 2/μ); with the equal-peak ζ the two peaks are (nearly) equal and at that height.
#[test]
fn den_hartog_equal_peaks_on_a_one_mode_primary() {
    let w1 = 40.0;
    for mu in [0.02, 0.05, 0.2] {
        let (ratio, zeta) = equal_peak_tuning(mu);
        assert!((ratio - 1.0 / (1.0 + mu)).abs() < 1e-15);
        assert!((zeta - (3.0 * mu / (8.0 * (1.0 + mu).powi(3))).sqrt()).abs() < 1e-15);
        let (fixed, height) = equal_peak_fixed_points(mu);
        assert!((height - (1.0 + 2.0 / mu).sqrt()).abs() < 1e-12);
        for damping in [0.01, zeta, 0.3, 2.0] {
            for g in fixed {
                let got = primary_amplitude(mu, ratio, damping, g * w1);
                assert!(
                    (got - height).abs() <= 1e-9 * height,
                    "μ = {mu}, ζ = {damping}: {got} at the fixed point, expected {height}"
                );
            }
        }
        // Mistuned (to the primary itself), the fixed points differ in height.
        let (a, b) = (
            primary_amplitude(mu, 1.0, 0.01, fixed[0] * w1),
            primary_amplitude(mu, 1.0, 0.3, fixed[0] * w1),
        );
        assert!(
            (a - b).abs() > 1e-3 * a,
            "μ = {mu}: mistuned, no fixed point there"
        );
        // The optimal curve's two peaks, each beside its fixed point (Den Hartog's ζ is the
        // mean of the two that put a peak at each fixed point: close for a light absorber).
        if mu > 0.05 {
            continue;
        }
        let curve: Vec<(f64, f64)> = (0..=20_000)
            .map(|i| {
                let g = 0.5 + f64::from(i) * 5e-5;
                (g, primary_amplitude(mu, ratio, zeta, g * w1))
            })
            .collect();
        let peaks: Vec<f64> = curve
            .windows(3)
            .filter(|w| w[1].1 > w[0].1 && w[1].1 >= w[2].1)
            .map(|w| w[1].1)
            .collect();
        assert_eq!(peaks.len(), 2, "μ = {mu}: two peaks, got {peaks:?}");
        for peak in &peaks {
            assert!(
                *peak >= height * (1.0 - 1e-6) && *peak <= height * 1.03,
                "μ = {mu}: peak {peak} against the fixed points' {height}"
            );
        }
        assert!(
            (peaks[0] - peaks[1]).abs() <= 0.03 * height,
            "μ = {mu}: {peaks:?}"
        );
    }
}

fn case(case: LoadCase, station: f64, method: Method) -> ResponseSettings {
    ResponseSettings {
        case,
        station,
        method,
        ..ResponseSettings::PAPER
    }
}

/// An undamped absorber tuned to ω holds its own station still at ω (its spring's force
/// cancels the rest there), with g_h on the structure: in the full method the response there is
/// zero to round-off, by the modal sum and the direct solve alike.
#[test]
fn an_undamped_tuned_absorber_holds_its_station_still() {
    for (station, w) in [(0.0, 90.0), (0.3, 75.0)] {
        let h = with_absorbers(&[absorber(station, 0.05, w, 0.0)]);
        let p = Parameters::of(&h).with_rotor_speed(30.0);
        let synthesis = Synthesis::new(&h, &ComponentModes::given(&h, &p)).expect("synthesis");
        let modes = synthesis.modes(30.0).expect("modes");
        let settings = case(LoadCase::III, station, Method::Full);
        let direct = synthesis.response(&settings, 30.0, 0.1, w).expect("direct");
        let modal = synthesis
            .response_curve(&modes, &settings, 0.1, &[w, w * 1.05])
            .expect("modal");
        let without = with_absorbers(&[]);
        let bare = tandem::solver::response::response_curve(
            &without,
            &solve(
                &without,
                &Parameters {
                    structural_damping: 0.1,
                    ..p
                },
            )
            .expect("modes"),
            &settings,
            &[w, w * 1.05],
        )
        .expect("bare");
        let scale = bare.points[0].amplitude;
        assert!(
            direct.amplitude <= 1e-12 * scale,
            "s/l = {station}: {direct:?}"
        );
        assert!(
            modal.points[0].amplitude <= 1e-10 * scale,
            "s/l = {station}"
        );
        // Off its tuning it does not: the test can fail.
        assert!(modal.points[1].amplitude > 1e-3 * bare.points[1].amplitude);
    }
}

/// With damped absorbers and g_h, the modal sum over all modes (the modes coupled by the
/// absorbers' dashpots and g_h-free springs) equals the direct solve, for the given modes and
/// for the N-mode model.
#[test]
fn the_modal_sum_is_the_direct_solve_with_absorbers() {
    let absorbers = [
        absorber(0.0, 0.04, 88.0, 0.08),
        absorber(0.7, 0.02, 130.0, 0.2),
    ];
    let h = with_absorbers(&absorbers);
    let p = Parameters::of(&h).with_rotor_speed(30.0);
    let given = Synthesis::new(&h, &ComponentModes::given(&h, &p)).expect("given");
    assert_eq!(given.layout().count(), 10);
    let mut structure = ModelFile::from_toml(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/assets/examples/tn3849-structure.toml"
        ))
        .expect("example"),
    )
    .expect("parse");
    structure.absorbers = absorbers.to_vec();
    let hs = Helicopter::new(&structure).expect("valid");
    let counts = tandem::solver::synthesis::BendingModes::all(3);
    let n_mode = tandem::solver::synthesis::structural_model(&hs, counts).expect("N-mode");
    assert_eq!(n_mode.layout().count(), 5 + 9 + 2);
    for synthesis in [&given, &n_mode] {
        let modes = synthesis.modes(30.0).expect("modes");
        let settings = case(LoadCase::II, 0.2, Method::Full);
        let forcing = [7.0, 45.0, 88.0, 91.0, 130.0, 200.0];
        let modal = synthesis
            .response_curve(&modes, &settings, 0.1, &forcing)
            .expect("modal");
        for (point, &w) in modal.points.iter().zip(&forcing) {
            let direct = synthesis.response(&settings, 30.0, 0.1, w).expect("direct");
            let scale = direct.amplitude;
            assert!(
                (point.in_phase - direct.in_phase).abs() <= 1e-9 * scale
                    && (point.out_of_phase - direct.out_of_phase).abs() <= 1e-9 * scale,
                "ω = {w}: {point:?} against {direct:?}"
            );
        }
    }
}

/// A (nearly) massless absorber changes nothing: the paper model's frequencies (with the
/// absorber's own added at ω_a) and its response.
#[test]
fn a_massless_absorber_changes_nothing() {
    let w_a = 120.0;
    let h = with_absorbers(&[absorber(0.2, 1e-12, w_a, 0.1)]);
    let p = Parameters {
        structural_damping: 0.1,
        ..Parameters::of(&h).with_rotor_speed(30.0)
    };
    let synthesis = Synthesis::new(&h, &ComponentModes::given(&h, &p)).expect("synthesis");
    let modes = synthesis.modes(30.0).expect("modes");
    let paper = solve(&h, &p).expect("paper");
    let mut got: Vec<f64> = modes.elastic.iter().map(|m| m.frequency).collect();
    let own = got
        .iter()
        .position(|w| (w - w_a).abs() < 1e-3)
        .expect("the absorber's own mode at ω_a");
    got.remove(own);
    assert_eq!(got.len(), paper.elastic.len());
    for (a, b) in got.iter().zip(&paper.elastic) {
        assert!(
            (a - b.frequency).abs() <= 1e-8 * b.frequency,
            "{a} against {}",
            b.frequency
        );
    }
    let settings = case(LoadCase::I, 0.0, Method::Full);
    let forcing = [20.0, 60.0, 90.0, 119.0, 160.0];
    let with = synthesis
        .response_curve(&modes, &settings, 0.1, &forcing)
        .expect("with");
    let bare =
        tandem::solver::response::response_curve(&h, &paper, &settings, &forcing).expect("bare");
    for (a, b) in with.points.iter().zip(&bare.points) {
        assert!(
            (a.amplitude - b.amplitude).abs() <= 1e-8 * b.amplitude,
            "{a:?} {b:?}"
        );
    }
}

/// The app's analysis with an absorber shows the given modes with it, the paper model without
/// it as the ghost, and its response is the synthesis's.
#[test]
fn the_analysis_shows_the_absorber_and_the_helicopter_without_it_faint() {
    let h = with_absorbers(&[absorber(0.0, 0.05, 90.0, 0.05)]);
    let p = Parameters::of(&h).with_rotor_speed(30.0);
    let settings = AnalysisSettings::default();
    let analysis = analyse(&h, &p, &settings).expect("analysis");
    assert_eq!(analysis.shown, Shown::GivenWithAbsorbers);
    let bare = analyse(&with_absorbers(&[]), &p, &settings).expect("bare");
    assert_eq!(analysis.ghost.as_deref(), Some(&bare.outputs));
    let synthesis = Synthesis::new(&h, &ComponentModes::given(&h, &p)).expect("synthesis");
    let modes = synthesis.modes(30.0).expect("modes");
    let expected = synthesis
        .response_curve(
            &modes,
            &settings.response,
            p.structural_damping,
            &settings.forcing_frequencies(),
        )
        .expect("response");
    assert_eq!(analysis.outputs.response, expected);
    assert_eq!(analysis.shown_modes().len(), bare.shown_modes().len() + 1);
}

/// Each field's rule names the field and the value; at most 8; TOML round-trips.
#[test]
fn absorbers_are_checked_field_by_field_and_round_trip() {
    let mut model = paper_model();
    model.absorbers = vec![
        absorber(1.2, 0.05, 90.0, 0.0),
        absorber(0.0, 0.0, f64::NAN, -0.1),
    ];
    let Err(ModelError::Invalid(errors)) = model.validate() else {
        panic!("refused");
    };
    let text: Vec<String> = errors.iter().map(ToString::to_string).collect();
    for expected in [
        "absorber[0].s_over_l: must be within [0, 1]",
        "absorber[1].mass: must be > 0, got 0",
        "absorber[1].frequency: must be a finite number, got NaN",
        "absorber[1].damping_ratio: must be >= 0, got -0.1",
    ] {
        assert!(
            text.iter().any(|t| t.starts_with(expected)),
            "{expected} in {text:?}"
        );
    }
    model.absorbers = vec![absorber(0.5, 0.01, 80.0, 0.0); 9];
    let Err(ModelError::Invalid(errors)) = model.validate() else {
        panic!("refused");
    };
    assert_eq!(
        errors[0].to_string(),
        "absorber: at most 8 absorbers, got 9"
    );
    model.absorbers = vec![
        absorber(0.0, 0.05, 90.0, 0.1),
        absorber(0.6, 0.02, 120.0, 0.0),
    ];
    let toml = model.to_toml().expect("toml");
    assert!(toml.contains("[[absorber]]"), "{toml}");
    assert_eq!(ModelFile::from_toml(&toml).expect("parse"), model);
    // Without absorbers the file has none written.
    assert!(!paper_model().to_toml().expect("toml").contains("absorber"));
}
