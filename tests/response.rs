//! Forced response (PHYSICS.md §12, §17): modal sum = direct solve, the load-case identities,
//! the paper's peaks, the undamped limit and station interpolation.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use nalgebra::Complex;
use tandem::solver::response::{
    self, HubForce, HubForces, LoadCase, Method, ResponseSettings, direct_coordinates,
    direct_response, forced_coordinates, peaks, response_at, response_curve, station_row,
};
use tandem::solver::{self, Modes, Parameters, linspace};
use tandem::{Helicopter, presets};

fn preset() -> Helicopter {
    Helicopter::from_toml(presets::TN3849.toml).expect("preset")
}

fn modes(h: &Helicopter, parameters: &Parameters) -> Modes {
    solver::solve(h, parameters).expect("solves")
}

fn settings(case: LoadCase, station: f64, method: Method) -> ResponseSettings {
    ResponseSettings {
        case,
        hub_forces: HubForces::DEFAULT,
        station,
        method,
    }
}

#[test]
fn full_modal_sum_equals_the_direct_solve() {
    let h = preset();
    for (rotor_speed, damping) in [(30.0, 0.1), (0.0, 0.05), (17.0, 0.0), (40.0, 0.5)] {
        let parameters = Parameters {
            structural_damping: damping,
            ..Parameters::of(&h).with_rotor_speed(rotor_speed)
        };
        let m = modes(&h, &parameters);
        for case in LoadCase::ALL {
            for station in [0.0, 0.4, 1.0, -0.0625] {
                for w in [3.0, 29.0, 71.3, 90.0, 150.0, 400.0] {
                    let s = settings(case, station, Method::Full);
                    let modal = response_at(&h, &m, &s, w).expect("modal");
                    let direct = direct_response(&h, &parameters, &s, w).expect("direct");
                    let scale = direct.amplitude.max(1e-300);
                    assert!(
                        (modal.in_phase - direct.in_phase).abs() <= 1e-10 * scale
                            && (modal.out_of_phase - direct.out_of_phase).abs() <= 1e-10 * scale,
                        "Ω = {rotor_speed}, g = {damping}, case {}, s = {station}, ω = {w}: \
                         {modal:?} vs {direct:?}",
                        case.name()
                    );
                }
            }
        }
    }
}

#[test]
fn cases_three_and_four_are_half_sum_and_half_difference() {
    let h = preset();
    let m = modes(&h, &Parameters::of(&h));
    let frequencies = linspace(1.0, 180.0, 97);
    for method in [Method::Paper, Method::Full] {
        let curve = |case| {
            response_curve(&h, &m, &settings(case, 0.3, method), &frequencies).expect("curve")
        };
        let (one, two, three, four) = (
            curve(LoadCase::I),
            curve(LoadCase::II),
            curve(LoadCase::III),
            curve(LoadCase::IV),
        );
        for i in 0..frequencies.len() {
            let (a, b) = (one.points[i], two.points[i]);
            let scale = a.amplitude + b.amplitude;
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * scale;
            assert!(close(
                three.points[i].in_phase,
                f64::midpoint(a.in_phase, b.in_phase)
            ));
            assert!(close(
                three.points[i].out_of_phase,
                f64::midpoint(a.out_of_phase, b.out_of_phase)
            ));
            assert!(close(
                four.points[i].in_phase,
                (a.in_phase - b.in_phase) / 2.0
            ));
            assert!(close(
                four.points[i].out_of_phase,
                (a.out_of_phase - b.out_of_phase) / 2.0
            ));
        }
    }
}

/// Case V is linear in the hub forces (the paper's "adding X_I, X_II, Y_I and Y_II in the
/// proper sense and proportions", with phases): z_V = F_f z_I + F_r z_II, z = X − iY.
#[test]
fn case_five_combines_cases_one_and_two_with_phases() {
    let h = preset();
    let m = modes(&h, &Parameters::of(&h));
    let frequencies = linspace(1.0, 180.0, 61);
    let forces = HubForces {
        front: HubForce::new(0.7, 25.0),
        rear: HubForce::new(1.3, -140.0),
    };
    for method in [Method::Paper, Method::Full] {
        let curve = |case, hub_forces| {
            let s = ResponseSettings {
                hub_forces,
                ..settings(case, 0.2, method)
            };
            response_curve(&h, &m, &s, &frequencies).expect("curve")
        };
        let one = curve(LoadCase::I, forces);
        let two = curve(LoadCase::II, forces);
        let five = curve(LoadCase::V, forces);
        let z = |c: &response::ResponsePoint| Complex::new(c.in_phase, -c.out_of_phase);
        let (ff, fr) = (forces.front.complex(), forces.rear.complex());
        for (i, w) in frequencies.iter().enumerate() {
            let expected = ff * z(&one.points[i]) + fr * z(&two.points[i]);
            let got = z(&five.points[i]);
            assert!(
                (got - expected).norm() <= 1e-12 * expected.norm(),
                "{method:?}, ω = {w}: {got} vs {expected}"
            );
            // The modal terms still sum to X and Y.
            let x: f64 = five.terms_at(i).iter().map(|t| t.in_phase).sum();
            if method == Method::Paper {
                assert!((x - five.points[i].in_phase).abs() <= 1e-12 * expected.norm());
            }
        }
        // Cases I–IV are case V with their own hub forces.
        for case in [LoadCase::I, LoadCase::II, LoadCase::III, LoadCase::IV] {
            let own = curve(case, forces);
            let as_five = curve(LoadCase::V, case.hub_forces(forces));
            for (a, b) in own.points.iter().zip(&as_five.points) {
                assert!(
                    (z(a) - z(b)).norm() <= 1e-14 * z(a).norm().max(1e-12),
                    "case {case:?}"
                );
            }
        }
    }
}

/// The forced motion of every coordinate: the sum over all modes equals the direct solve, and
/// the station's deflection row applied to it is the response, for either method.
#[test]
fn forced_coordinates_match_the_direct_solve_and_the_response() {
    let h = preset();
    let parameters = Parameters::of(&h);
    let m = modes(&h, &parameters);
    for case in LoadCase::ALL {
        for w in [5.0, 31.3, 90.0, 170.0] {
            let full = settings(case, 0.0, Method::Full);
            let modal = forced_coordinates(&h, &m, &full, w).expect("modal");
            let direct = direct_coordinates(&h, &parameters, &full, w).expect("direct");
            assert!(
                (modal - direct).norm() <= 1e-10 * direct.norm(),
                "case {case:?}, ω = {w}"
            );
            for method in [Method::Paper, Method::Full] {
                let s = settings(case, 0.4, method);
                let q = forced_coordinates(&h, &m, &s, w).expect("coordinates");
                let z = station_row(&h, 0.4).map(Complex::from).dot(&q);
                let r = response_at(&h, &m, &s, w).expect("point");
                assert!((z.re - r.in_phase).abs() <= 1e-12 * r.amplitude);
                assert!((-z.im - r.out_of_phase).abs() <= 1e-12 * r.amplitude);
            }
        }
    }
}

#[test]
fn modal_terms_sum_to_the_response() {
    let h = preset();
    let m = modes(&h, &Parameters::of(&h));
    let curve =
        response_curve(&h, &m, &ResponseSettings::PAPER, &linspace(0.0, 200.0, 41)).expect("curve");
    assert_eq!(curve.mode_numbers, [1, 2, 3, 4, 5, 6]);
    for (i, point) in curve.points.iter().enumerate() {
        let terms = curve.terms_at(i);
        let x: f64 = terms.iter().map(|t| t.in_phase).sum();
        let y: f64 = terms.iter().map(|t| t.out_of_phase).sum();
        assert!((x - point.in_phase).abs() <= 1e-15 * point.amplitude.max(1e-12));
        assert!((y - point.out_of_phase).abs() <= 1e-15 * point.amplitude.max(1e-12));
        assert!((point.amplitude - x.hypot(y)).abs() <= 1e-15 * point.amplitude);
    }
    // At ω = 0 the paper's sum is the static flexibility of the elastic modes: no phase lag
    // beyond the damping's, Q/P = g for every mode.
    for t in curve.terms_at(0) {
        assert!((t.q - 0.1 * t.p).abs() <= 1e-15 * t.p.abs());
    }
}

/// PHYSICS.md §17: g = 0.1, Ω = 30, cockpit at s = 0, elastic modes only.
const PAPER_PEAKS: [(LoadCase, [f64; 3]); 4] = [
    (LoadCase::I, [31.3, 71.6, 92.4]),
    (LoadCase::II, [31.9, 71.4, 92.2]),
    (LoadCase::III, [30.0, 71.5, 92.2]),
    (LoadCase::IV, [31.6, 71.0, 91.7]),
];

#[test]
fn paper_peaks_and_their_dominant_modes() {
    let h = preset();
    let m = modes(&h, &Parameters::of(&h));
    let frequencies = linspace(0.0, 150.0, 1501);
    for (case, expected) in PAPER_PEAKS {
        let curve = response_curve(&h, &m, &settings(case, 0.0, Method::Paper), &frequencies)
            .expect("curve");
        let found = peaks(&curve);
        assert_eq!(found.len(), 3, "case {}: {found:?}", case.name());
        for (peak, w) in found.iter().zip(expected) {
            assert!(
                (peak.frequency - w).abs() <= 1.0,
                "case {}: peak at {} vs {w}",
                case.name(),
                peak.frequency
            );
        }
        let dominant: Vec<usize> = found.iter().map(|p| p.dominant_mode).collect();
        assert_eq!(dominant, [2, 3, 5], "case {}", case.name());
    }
}

#[test]
fn case_four_is_small_above_sixty_rad_per_second() {
    // PHYSICS.md §17: max above 60 rad/s is 0.035e-3 (IV) vs 0.166e-3 (III); at 90, III ≈ 4.5 IV.
    let h = preset();
    let m = modes(&h, &Parameters::of(&h));
    let frequencies = linspace(60.0, 150.0, 901);
    let max = |case| {
        let curve = response_curve(&h, &m, &settings(case, 0.0, Method::Paper), &frequencies)
            .expect("curve");
        curve.points.iter().map(|p| p.amplitude).fold(0.0, f64::max)
    };
    let (three, four) = (max(LoadCase::III), max(LoadCase::IV));
    assert!((three / 0.166e-3 - 1.0).abs() < 0.03, "III max {three:e}");
    assert!((four / 0.035e-3 - 1.0).abs() < 0.03, "IV max {four:e}");
    let at_90 = |case| {
        response_at(&h, &m, &settings(case, 0.0, Method::Paper), 90.0)
            .expect("point")
            .amplitude
    };
    let ratio = at_90(LoadCase::III) / at_90(LoadCase::IV);
    assert!((ratio - 4.5).abs() < 0.1, "III/IV at 90 rad/s = {ratio}");
}

#[test]
fn undamped_peaks_tend_to_the_natural_frequencies() {
    let h = preset();
    let mut previous = f64::INFINITY;
    for damping in [0.1, 0.01, 0.001] {
        let parameters = Parameters {
            structural_damping: damping,
            ..Parameters::of(&h)
        };
        let m = modes(&h, &parameters);
        let natural = m.frequencies();
        let frequencies = linspace(50.0, 100.0, 50_001);
        let curve = response_curve(
            &h,
            &m,
            &settings(LoadCase::I, 0.0, Method::Paper),
            &frequencies,
        )
        .expect("curve");
        // The peaks near modes 3 and 5 (72.4 and 91.8 rad/s).
        let found = peaks(&curve);
        let error = [natural[2], natural[4]]
            .iter()
            .map(|w| {
                found
                    .iter()
                    .map(|p| (p.frequency - w).abs())
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max);
        assert!(error < previous, "g = {damping}: peak offset {error}");
        previous = error;
    }
    assert!(
        previous < 0.01,
        "at g = 0.001 the peaks sit within 0.01 rad/s: {previous}"
    );
}

#[test]
fn station_between_stations_interpolates_linearly() {
    let h = preset();
    let m = modes(&h, &Parameters::of(&h));
    // Stations 2 and 3 are at s/l = 0.125 and 0.25; the response row is affine in s between.
    let (a, b, t) = (0.125, 0.25, 0.3);
    for method in [Method::Paper, Method::Full] {
        for w in [20.0, 72.0, 130.0] {
            let at = |s| response_at(&h, &m, &settings(LoadCase::II, s, method), w).expect("point");
            let (ra, rb, rt) = (at(a), at(b), at(a + t * (b - a)));
            let scale = ra.amplitude + rb.amplitude;
            assert!(
                (rt.in_phase - ((1.0 - t) * ra.in_phase + t * rb.in_phase)).abs() < 1e-12 * scale
            );
            assert!(
                (rt.out_of_phase - ((1.0 - t) * ra.out_of_phase + t * rb.out_of_phase)).abs()
                    < 1e-12 * scale
            );
        }
    }
    let row = response::station_row(&h, 0.1875);
    assert!(
        (row[4] - f64::midpoint(0.36, 0.03)).abs() < 1e-12,
        "y1 midway between stations 2 and 3"
    );
}

#[test]
fn bad_response_inputs_are_refused() {
    let h = preset();
    let m = modes(&h, &Parameters::of(&h));
    let paper = settings(LoadCase::I, 0.0, Method::Paper);
    assert!(response_at(&h, &m, &paper, f64::NAN).is_err());
    assert!(response_at(&h, &m, &paper, -1.0).is_err());
    assert!(response_at(&h, &m, &settings(LoadCase::I, f64::NAN, Method::Paper), 5.0).is_err());
    assert!(response_at(&h, &m, &settings(LoadCase::I, 0.0, Method::Full), 0.0).is_err());
    assert!(response_at(&h, &m, &paper, 0.0).is_ok());
    for (forces, field) in [
        (HubForce::new(-1.0, 0.0), "amplitude"),
        (HubForce::new(f64::INFINITY, 0.0), "amplitude"),
        (HubForce::new(1.0, f64::NAN), "phase"),
    ] {
        let s = ResponseSettings {
            hub_forces: HubForces {
                rear: forces,
                ..HubForces::DEFAULT
            },
            ..settings(LoadCase::V, 0.0, Method::Paper)
        };
        let message = response_at(&h, &m, &s, 5.0)
            .expect_err("refused")
            .to_string();
        assert!(
            message.contains(&format!("hub_forces.rear.{field}")),
            "{message}"
        );
    }
    // Undamped, exactly at resonance: unbounded but no NaN.
    let undamped = Parameters {
        structural_damping: 0.0,
        ..Parameters::of(&h)
    };
    let mu = modes(&h, &undamped);
    let at = response_at(&h, &mu, &paper, mu.elastic[2].frequency).expect("point");
    assert!(!at.in_phase.is_nan() && !at.amplitude.is_nan());
}

/// Forced at a natural frequency, by hub forces in proportion to the mode's own hub motion (a
/// case V), the motion is mostly that mode. Shares sum to 1.
#[test]
fn forced_at_a_natural_frequency_the_motion_is_that_mode() {
    let h = preset();
    let m = modes(&h, &Parameters::of(&h));
    for mode in &m.elastic {
        // Case V with each hub's force in proportion to the mode's own hub deflection.
        let hub = |at: f64| {
            let d = station_row(&h, at).dot(&mode.vector());
            HubForce::new(d.abs(), if d < 0.0 { 180.0 } else { 0.0 })
        };
        let s = ResponseSettings {
            hub_forces: HubForces {
                front: hub(0.0),
                rear: hub(1.0),
            },
            ..settings(LoadCase::V, 0.0, Method::Paper)
        };
        let motion = response::forced_motion(&h, &m, &s, mode.frequency).expect("motion");
        let shares = &motion.shares;
        let total: f64 = shares.iter().map(|(_, x)| x).sum();
        assert!((total - 1.0).abs() < 1e-12);
        let (number, share) = shares[0];
        // The one modal sum gives the response and the coordinates the separate calls give.
        assert_eq!(
            motion.station,
            response_at(&h, &m, &s, mode.frequency).expect("point")
        );
        let q = forced_coordinates(&h, &m, &s, mode.frequency).expect("coordinates");
        assert_eq!(motion.coordinates, q);
        assert_eq!(number, mode.number, "{shares:?}");
        assert!(share > 0.5, "mode {}: {share}", mode.number);
    }
}

/// The response plot's vertical range in the full method (`ResponseCurve::elastic_range`) is
/// the elastic modes' part: the paper method's curve (computed on its own) spans it, while the
/// free body's 1/ω² rise at 1 rad/s is over ten times higher and left out.
#[test]
fn the_full_methods_range_is_the_elastic_parts() {
    let h = preset();
    let p = Parameters::of(&h);
    let m = modes(&h, &p);
    let forcing = linspace(1.0, 200.0, 797);
    let curve_of = |method| {
        let s = settings(LoadCase::I, 0.0, method);
        response_curve(&h, &m, &s, &forcing).expect("curve")
    };
    let (full, paper) = (curve_of(Method::Full), curve_of(Method::Paper));
    let (lo, hi) = full.elastic_range().expect("a range");
    let extreme = |f: fn(f64, f64) -> f64, start: f64| {
        paper
            .points
            .iter()
            .flat_map(|p| [p.in_phase, p.out_of_phase, p.amplitude])
            .fold(start, f)
    };
    let (paper_lo, paper_hi) = (extreme(f64::min, f64::INFINITY), extreme(f64::max, 0.0));
    assert!(
        (hi - paper_hi).abs() <= 1e-12 * hi,
        "{hi} against {paper_hi}"
    );
    assert!(
        (lo - paper_lo).abs() <= 1e-12 * hi,
        "{lo} against {paper_lo}"
    );
    let rise = full.points[0].amplitude;
    assert!(
        rise > 10.0 * hi,
        "the rise at 1 rad/s, {rise}, against {hi}"
    );
}

/// The response as velocity and acceleration (in g) under F lb: |v| = ω F |x| leading x by 90°,
/// |a| = ω² F |x| / 386.09 opposite to x; each mode's part turns alike and still sums to the
/// point; the stretches above a criterion cross it where the amplitude does (hand values).
#[test]
fn velocity_acceleration_and_the_criterion() {
    use tandem::solver::quantity::{Quantity, STANDARD_GRAVITY, above_criterion};
    let h = preset();
    let p = Parameters::of(&h);
    let m = modes(&h, &p);
    let s = settings(LoadCase::III, 0.0, Method::Paper);
    let curve = response_curve(&h, &m, &s, &[40.0, 90.0, 150.0]).expect("curve");
    let force = 250.0;
    let v = Quantity::Velocity.curve(&curve, force);
    let a = Quantity::Acceleration.curve(&curve, force);
    for ((x, v), a) in curve.points.iter().zip(&v.points).zip(&a.points) {
        let w = x.frequency;
        let close = |got: f64, want: f64| assert!((got - want).abs() <= 1e-12 * want.abs());
        close(v.amplitude, w * force * x.amplitude);
        close(a.amplitude, w * w * force * x.amplitude / STANDARD_GRAVITY);
        // v = iω F x: X_v = ω F Y, Y_v = −ω F X; a = −ω² F x / g.
        close(v.in_phase, w * force * x.out_of_phase);
        close(v.out_of_phase, -w * force * x.in_phase);
        close(a.in_phase, -w * w * force * x.in_phase / STANDARD_GRAVITY);
    }
    for (i, point) in a.points.iter().enumerate() {
        let sum: f64 = a.terms_at(i).iter().map(|t| t.in_phase).sum();
        assert!((sum - point.in_phase).abs() <= 1e-12 * point.amplitude);
    }
    let at = |frequency: f64, amplitude: f64| tandem::solver::response::ResponsePoint {
        frequency,
        in_phase: amplitude,
        out_of_phase: 0.0,
        amplitude,
    };
    let points = [
        at(0.0, 0.0),
        at(1.0, 2.0),
        at(2.0, 0.0),
        at(3.0, 0.5),
        at(4.0, 3.0),
    ];
    assert_eq!(above_criterion(&points, 1.0), vec![(0.5, 1.5), (3.2, 4.0)]);
    assert_eq!(above_criterion(&points, 5.0), vec![]);
    assert_eq!(above_criterion(&points[1..2], 1.0), vec![(1.0, 1.0)]);
}

/// The rotors' index angle sets the hubs' relative phase at the n-th harmonic, n (ψ_i − 180°)
/// (PHYSICS.md §20): the paper's three blades 60° apart give its case III at 3P — the response
/// equal to case III's — and 0° case IV; hand values of the lead at other angles and harmonics.
#[test]
fn the_index_angle_gives_the_papers_in_phase_forces_at_3p() {
    use tandem::solver::loads::index_lead;
    for (index, harmonic, lead) in [
        (60.0, 3, 0.0),
        (0.0, 3, 180.0),
        (90.0, 3, 90.0),
        (60.0, 6, 0.0),
        (30.0, 2, 60.0),
    ] {
        let got = index_lead(index, harmonic);
        assert!(
            (got - lead).abs() < 1e-12,
            "ψ = {index}, n = {harmonic}: {got}"
        );
    }
    let h = preset();
    let m = modes(&h, &Parameters::of(&h));
    let half = HubForces {
        front: HubForce::new(0.5, 0.0),
        rear: HubForce::new(0.5, 37.0),
    };
    let forcing = [60.0, 90.0, 120.0];
    let response = |case, forces: HubForces| {
        let s = ResponseSettings {
            case,
            hub_forces: forces,
            ..settings(case, 0.0, Method::Paper)
        };
        response_curve(&h, &m, &s, &forcing).expect("curve").points
    };
    for (index, case) in [(60.0, LoadCase::III), (0.0, LoadCase::IV)] {
        let indexed = response(LoadCase::V, half.with_index_angle(index, 3));
        for (a, b) in indexed.iter().zip(response(case, HubForces::DEFAULT)) {
            assert!(
                (a.amplitude - b.amplitude).abs() <= 1e-12 * b.amplitude,
                "ψ = {index}"
            );
            assert!(
                (a.in_phase - b.in_phase).abs() <= 1e-12 * b.amplitude,
                "ψ = {index}"
            );
        }
    }
}
