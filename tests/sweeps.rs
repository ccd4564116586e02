//! Sweeps (PHYSICS.md §13, §17): every point equals a single solve, mode tracking through a
//! crossing, a veering and the near-degenerate flapping pair, nP intersections, margins and
//! the trend claims of the paper.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

mod common;

use tandem::solver::campbell::{campbell, margins};
use tandem::solver::response::{LoadCase, Method, ResponseSettings, response_at};
use tandem::solver::sweep::{CURVES, Swept, TrackedCurve, sweep};
use tandem::solver::trends::rotor_speed_trends;
use tandem::solver::{self, Parameters, Symmetry, linspace};
use tandem::{Helicopter, presets};

fn preset() -> Helicopter {
    Helicopter::from_toml(presets::TN3849.toml).expect("preset")
}

fn fore_aft_symmetric() -> Helicopter {
    Helicopter::new(&common::fore_aft_symmetric()).expect("valid")
}

fn single_solve(h: &Helicopter, p: &Parameters) -> Vec<f64> {
    let f = solver::solve(h, p).expect("solves").frequencies();
    // At rest the two flapping modes have frequency 0.
    let mut padded = vec![0.0; CURVES - f.len()];
    padded.extend(f);
    padded
}

#[test]
fn every_sweep_point_equals_a_single_solve() {
    let h = preset();
    let base = Parameters::of(&h);
    let speeds = linspace(0.0, 40.0, 21);
    let fan = campbell(&h, &base, &speeds).expect("campbell");
    let fuselage = linspace(40.0, 160.0, 13);
    let fig4 = sweep(&h, &base, Swept::FuselageFrequency, &fuselage).expect("fig 4");
    let southwell = linspace(0.0, 12.0, 13);
    let fig5 = sweep(&h, &base, Swept::Southwell, &southwell).expect("fig 5");
    let check = |sorted: &[Vec<f64>], curves: &[TrackedCurve], points: Vec<Parameters>| {
        assert_eq!(sorted.len(), CURVES);
        for (k, p) in points.iter().enumerate() {
            let direct = single_solve(&h, p);
            let column: Vec<f64> = sorted.iter().map(|s| s[k]).collect();
            let mut tracked: Vec<f64> = curves.iter().map(|c| c.frequencies[k]).collect();
            tracked.sort_by(f64::total_cmp);
            // Warm-started points (each from the previous point's modes) agree with a cold
            // solve to rounding.
            for (i, expected) in direct.iter().enumerate() {
                let tolerance = 1e-13 * expected;
                assert!(
                    (column[i] - expected).abs() <= tolerance,
                    "point {k} mode {i}: {} against {expected}",
                    column[i]
                );
                assert_eq!(
                    tracked[i], column[i],
                    "tracked curves are a permutation at point {k}"
                );
            }
        }
    };
    check(
        &fan.tracked.sorted,
        &fan.tracked.curves,
        speeds.iter().map(|&w| base.with_rotor_speed(w)).collect(),
    );
    check(
        &fig4.sorted,
        &fig4.curves,
        fuselage
            .iter()
            .map(|&w| base.with_fuselage_bending_frequency(w))
            .collect(),
    );
    check(
        &fig5.sorted,
        &fig5.curves,
        southwell.iter().map(|&k| base.with_southwell(k)).collect(),
    );
    assert_eq!(fan.uncoupled.flapping, speeds);
    for (k, w) in speeds.iter().enumerate() {
        let expected = (25.3_f64.powi(2) + 6.2 * w * w).sqrt();
        assert!((fan.uncoupled.front_bending[k] - expected).abs() < 1e-12);
    }
    assert_eq!(
        (fan.uncoupled.fuselage_bending, fan.uncoupled.engine),
        (89.2, 130.0)
    );
    let lines: Vec<(u32, bool)> = fan
        .per_rev
        .iter()
        .map(|l| (l.harmonic, l.blade_passage))
        .collect();
    assert_eq!(
        lines,
        [
            (1, false),
            (2, false),
            (3, true),
            (4, false),
            (5, false),
            (6, false)
        ]
    );
}

#[test]
fn exact_symmetry_gives_a_crossing_between_a_symmetric_and_an_antisymmetric_curve() {
    let h = fore_aft_symmetric();
    let fan = campbell(&h, &Parameters::of(&h), &linspace(0.0, 80.0, 161)).expect("campbell");
    for curve in &fan.tracked.curves {
        assert!(
            curve.symmetry.iter().all(|s| *s == curve.symmetry[0]),
            "a curve keeps its symmetry when S and A decouple exactly"
        );
    }
    assert_eq!(
        fan.tracked.crossings.len(),
        1,
        "{:?}",
        fan.tracked.crossings
    );
    let crossing = fan.tracked.crossings[0];
    let (a, b) = crossing.curves;
    assert_ne!(
        fan.tracked.curves[a].symmetry[0],
        fan.tracked.curves[b].symmetry[0]
    );
    // A direct solve at the interpolated speed finds the two modes nearly coincident.
    let p = Parameters::of(&h).with_rotor_speed(crossing.at);
    let f = single_solve(&h, &p);
    let nearest = f
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(f64::INFINITY, f64::min);
    assert!(nearest < 0.05, "gap at the crossing {nearest}");
    assert!((crossing.frequency - 170.0).abs() < 0.5, "{crossing:?}");
    // The frequency-sorted view swaps the two: before and after, the A mode changes rank.
    let k = fan
        .rotor_speeds()
        .iter()
        .position(|&w| w > crossing.at)
        .expect("after");
    assert_ne!(
        fan.tracked.curves[a].sorted_index[k - 1],
        fan.tracked.curves[a].sorted_index[k]
    );
}

#[test]
fn paper_preset_veers_near_sixty_three_between_modes_five_and_six() {
    let h = preset();
    let fan = campbell(&h, &Parameters::of(&h), &linspace(0.0, 80.0, 161)).expect("campbell");
    assert!(
        fan.tracked.crossings.is_empty(),
        "no exact crossings: {:?}",
        fan.tracked.crossings
    );
    let veering = fan
        .tracked
        .veerings
        .iter()
        .find(|v| (v.at - 63.0).abs() < 2.0)
        .unwrap_or_else(|| panic!("no veering near 63 rad/s: {:?}", fan.tracked.veerings));
    let k = fan
        .rotor_speeds()
        .iter()
        .position(|&w| w == veering.at)
        .expect("grid point");
    let (a, b) = veering.curves;
    let ranks = [
        fan.tracked.curves[a].sorted_index[k],
        fan.tracked.curves[b].sorted_index[k],
    ];
    assert_eq!(ranks, [4, 5], "modes 5 and 6");
    assert!(veering.gap < 0.02 && veering.exchange > 0.5, "{veering:?}");
    // The broad veering of the symmetric blade and fuselage modes near the operating speed.
    assert!(
        fan.tracked
            .veerings
            .iter()
            .any(|v| (v.at - 30.6).abs() < 1.0 && v.curves == (2, 4)),
        "{:?}",
        fan.tracked.veerings
    );
}

#[test]
fn near_degenerate_flapping_pair_keeps_its_identity() {
    let h = preset();
    let fan = campbell(&h, &Parameters::of(&h), &linspace(0.0, 40.0, 401)).expect("campbell");
    let labels = [Symmetry::S, Symmetry::A];
    for (c, label) in labels.iter().enumerate() {
        let curve = &fan.tracked.curves[c];
        assert!(curve.symmetry.iter().all(|s| s == label), "curve {c}");
        assert!(curve.confidence.iter().all(|m| *m > 0.99), "curve {c}");
        // From rest the flapping frequencies rise like Ω: 1.01–1.05 per rev at Ω = 30.
        assert_eq!(curve.frequencies[0], 0.0);
        assert!((curve.frequencies[300] / 30.0 - [1.011, 1.050][c]).abs() < 1e-3);
    }
    let gap: f64 = fan.tracked.curves[1].frequencies[300] - fan.tracked.curves[0].frequencies[300];
    assert!(
        gap > 0.0 && gap < 1.2,
        "the pair is 1.17 rad/s apart at Ω = 30"
    );
}

#[test]
fn per_rev_intersections_lie_on_their_lines() {
    let h = preset();
    let base = Parameters::of(&h);
    let fan = campbell(&h, &base, &linspace(0.0, 40.0, 401)).expect("campbell");
    assert!(!fan.intersections.is_empty());
    for x in &fan.intersections {
        let f = single_solve(&h, &base.with_rotor_speed(x.rotor_speed));
        let n = f64::from(x.harmonic);
        let closest = f
            .iter()
            .map(|w| (w - n * x.rotor_speed).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(closest < 1e-3 * x.frequency, "{x:?}: off by {closest}");
    }
    // Mode 5 is above 3P at Ω = 30 (91.85 > 90) and below it at Ω = 32 (94.7 < 96): it
    // meets the blade-passage line in between.
    assert!(
        fan.intersections
            .iter()
            .any(|x| x.harmonic == 3 && x.curve == 4 && (30.0..32.0).contains(&x.rotor_speed)),
        "{:?}",
        fan.intersections
    );
}

#[test]
fn margins_match_direct_solves_over_the_band() {
    let h = preset();
    let base = Parameters::of(&h);
    let band = (28.5, 31.5);
    let report = margins(&h, &base, band, 31).expect("margins");
    assert_eq!(report.modes.len(), 6);
    let speeds = linspace(band.0, band.1, 31);
    for row in &report.modes {
        for (n, margin) in (1..).zip(&row.margins) {
            let nf = f64::from(n);
            let excess: Vec<f64> = speeds
                .iter()
                .map(|&w| single_solve(&h, &base.with_rotor_speed(w))[row.number - 1] - nf * w)
                .collect();
            let expected = if excess.windows(2).any(|d| d[0] * d[1] <= 0.0) {
                0.0
            } else {
                speeds
                    .iter()
                    .zip(&excess)
                    .map(|(w, d)| 100.0 * d.abs() / (nf * w))
                    .fold(f64::INFINITY, f64::min)
            };
            assert!((margin - expected).abs() < 1e-9, "mode {} {n}P", row.number);
        }
    }
    // Mode 5 (91.85 rad/s at Ω = 30) crosses 3P inside the band; the flapping mode 1 sits
    // about 1 % above 1P.
    let mode5 = &report.modes[4];
    assert_eq!((mode5.closest_harmonic, mode5.smallest_margin), (3, 0.0));
    assert!(report.modes[0].closest_harmonic == 1 && report.modes[0].smallest_margin < 1.5);
    assert!(
        margins(&h, &base, (31.0, 40.0), 5).is_err(),
        "band must hold Ω"
    );
    assert!(
        margins(&h, &base, (0.0, 40.0), 5).is_err(),
        "nP is 0 at Ω = 0"
    );
}

/// Largest relative change of a tracked curve over a sweep.
fn change(frequencies: &[f64]) -> f64 {
    let (lo, hi) = frequencies
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(lo, hi), f| {
            (lo.min(*f), hi.max(*f))
        });
    hi / lo - 1.0
}

#[test]
fn fuselage_frequency_moves_the_symmetric_modes_only() {
    // PHYSICS.md §17 over ω_f1 = 60–120 at Ω = 30: antisymmetric modes 2 and 4 ≤ 0.01 %,
    // symmetric modes 3 and 5 about 31–32 %.
    let h = preset();
    let sweep = sweep(
        &h,
        &Parameters::of(&h),
        Swept::FuselageFrequency,
        &linspace(60.0, 120.0, 61),
    )
    .expect("fig 4");
    let at = |c: usize| {
        sweep
            .curves
            .iter()
            .position(|k| k.sorted_index[30] == c)
            .expect("curve")
    };
    for mode in [2, 4] {
        let curve = &sweep.curves[at(mode - 1)];
        assert!(
            change(&curve.frequencies) < 1e-3,
            "mode {mode}: {}",
            change(&curve.frequencies)
        );
        assert!(curve.symmetry.iter().all(|s| *s == Symmetry::A));
    }
    for mode in [3, 5] {
        let c = change(&sweep.curves[at(mode - 1)].frequencies);
        assert!(c > 0.25, "mode {mode}: {c}");
    }
}

#[test]
fn southwell_coefficient_moves_the_blade_modes() {
    // PHYSICS.md §17: d ln ω / d ln K ≈ 0.24, 0.45, 0.21 for modes 3, 4, 5 at K = 6.2; the
    // flapping and engine modes are insensitive (< 0.03 %).
    let h = preset();
    let values = [5.2, 6.2 * 0.99, 6.2, 6.2 * 1.01, 7.2];
    let sweep = sweep(&h, &Parameters::of(&h), Swept::Southwell, &values).expect("fig 5");
    for (mode, slope) in [(3, 0.24), (4, 0.45), (5, 0.21)] {
        let f = &sweep.sorted[mode - 1];
        let got = (f[3] / f[1]).ln() / (values[3] / values[1]).ln();
        assert!((got - slope).abs() < 0.015, "mode {mode}: {got}");
    }
    // K = 5.2 to 7.2 moves mode 4 by about ±7–8 %, the flapping and engine modes < 0.03 %.
    let f4 = &sweep.sorted[3];
    for (f, sign) in [(f4[0], -1.0), (f4[4], 1.0)] {
        let moved = sign * (f / f4[2] - 1.0);
        assert!((0.065..0.085).contains(&moved), "mode 4 moved {moved}");
    }
    for mode in [1, 2, 6] {
        let f = &sweep.sorted[mode - 1];
        assert!((f[4] / f[0] - 1.0).abs() < 3e-4, "mode {mode}");
    }
}

#[test]
fn three_mode_analysis_is_half_to_seven_percent_low() {
    let h = preset();
    let comparison = rotor_speed_trends(
        &h,
        &Parameters::of(&h),
        &ResponseSettings::PAPER,
        3,
        &[0.0, 20.0, 30.0],
    )
    .expect("fig 6")
    .three_mode;
    // PHYSICS.md §17: Ω = 30: −2.6, −2.0, −5.0 %; Ω = 20: −0.8, −2.0, −6.1 %; Ω = 0: −0.8,
    // −2.0, −5.6 %.
    let expected = [[-0.8, -2.0, -5.6], [-0.8, -2.0, -6.1], [-2.6, -2.0, -5.0]];
    for (row, want) in comparison.difference_percent.iter().zip(expected) {
        for (d, w) in row.iter().zip(want) {
            assert!((-7.0..=-0.5).contains(d), "{row:?}");
            assert!((d - w).abs() < 0.06, "{d} vs {w}");
        }
    }
}

#[test]
fn blade_passage_response_equals_single_responses() {
    let h = preset();
    let base = Parameters::of(&h);
    let settings = ResponseSettings {
        case: LoadCase::III,
        method: Method::Full,
        ..ResponseSettings::PAPER
    };
    let speeds = linspace(0.0, 40.0, 9);
    let trend = rotor_speed_trends(&h, &base, &settings, 3, &speeds)
        .expect("3P response")
        .harmonic;
    assert_eq!(
        trend.rotor_speeds,
        speeds[1..],
        "Ω = 0 (no forcing frequency) is left out"
    );
    for (w, point) in trend.rotor_speeds.iter().zip(&trend.points) {
        let p = base.with_rotor_speed(*w);
        let direct = solver::response::direct_response(&h, &p, &settings, 3.0 * w).expect("direct");
        assert!((point.amplitude - direct.amplitude).abs() < 1e-10 * direct.amplitude);
        assert_eq!(point.frequency, 3.0 * w);
        let modes = solver::solve(&h, &p).expect("solve");
        assert_eq!(
            *point,
            response_at(&h, &modes, &settings, 3.0 * w).expect("point")
        );
    }
    assert!(rotor_speed_trends(&h, &base, &settings, 0, &speeds).is_err());
}

#[test]
fn the_per_frame_analysis_is_the_sum_of_its_parts() {
    use tandem::analysis::{AnalysisSettings, analyse};
    let h = preset();
    let base = Parameters::of(&h);
    let settings = AnalysisSettings::default();
    let all = analyse(&h, &base, &settings).expect("analysis");
    assert_eq!(all.modes, solver::solve(&h, &base).expect("solve"));
    assert_eq!(all.reduced, solver::reduced_matrix(&h, &base).expect("A13"));
    assert_eq!(
        all.outputs.campbell,
        campbell(&h, &base, &linspace(0.0, 40.0, settings.campbell_points)).expect("campbell")
    );
    let points = settings.response_points;
    assert_eq!(all.outputs.response.points.len(), points);
    assert_eq!(all.outputs.response.settings, settings.response);
    let margins = all.outputs.margins.expect("margins at Ω = 30");
    assert_eq!(margins.band, (28.5, 31.5));
    assert_eq!(all.outputs.rotor_speed_trends.harmonic.harmonic, 3);
    assert_eq!(
        all.outputs.fuselage_trend.values.len(),
        settings.trend_points
    );
    // At rest there are no margins; the full method leaves out ω = 0.
    let at_rest = analyse(
        &h,
        &base.with_rotor_speed(0.0),
        &AnalysisSettings {
            response: ResponseSettings {
                method: Method::Full,
                ..ResponseSettings::PAPER
            },
            ..settings
        },
    )
    .expect("analysis at rest");
    assert!(at_rest.outputs.margins.is_none());
    assert_eq!(at_rest.outputs.response.points.len(), points - 1);
}

#[test]
fn incremental_analysis_equals_a_full_one() {
    use tandem::analysis::{AnalysisSettings, analyse, analyse_from};
    let h = preset();
    let settings = AnalysisSettings {
        campbell_points: 41,
        response_points: 50,
        trend_points: 7,
        ..AnalysisSettings::default()
    };
    let base = Parameters::of(&h);
    let steps = [
        base.with_rotor_speed(25.0),
        base.with_rotor_speed(25.0)
            .with_fuselage_bending_frequency(100.0),
        base.with_rotor_speed(25.0)
            .with_fuselage_bending_frequency(100.0)
            .with_southwell(7.0),
        Parameters {
            structural_damping: 0.2,
            ..base.with_rotor_speed(0.0)
        },
        base,
    ];
    // Another load case (its forces dragged) or method at the same parameters.
    let five = AnalysisSettings {
        response: ResponseSettings {
            case: LoadCase::V,
            ..settings.response
        },
        ..settings
    };
    let full = AnalysisSettings {
        response: ResponseSettings {
            method: Method::Full,
            ..five.response
        },
        ..settings
    };
    let mut previous = analyse(&h, &base, &settings).expect("first");
    let runs = steps.iter().map(|p| (p, &settings)).chain([
        (&base, &five),
        (&base, &full),
        (&base, &settings),
    ]);
    for (p, s) in runs {
        let incremental = analyse_from(&h, p, s, Some(&previous)).expect("incremental");
        assert_eq!(
            incremental,
            analyse(&h, p, s).expect("full"),
            "{p:?}, {s:?}"
        );
        previous = incremental;
    }
}

#[test]
fn warm_started_sweeps_stay_on_the_cold_solves_over_a_fine_grid() {
    // 800 rotor speeds through the preset's veerings, and the fore-aft symmetric helicopter's
    // exact crossings: most points start from the previous one's modes, so an error would
    // accumulate along the grid. Both solvers are backward stable: they agree on ω² to
    // rounding of the largest, which is what a cold solve itself guarantees.
    for h in [preset(), fore_aft_symmetric()] {
        let base = Parameters::of(&h);
        let speeds = linspace(0.0, 80.0, 800);
        let fan = campbell(&h, &base, &speeds).expect("campbell");
        let mut worst = 0.0_f64;
        for (k, &w) in speeds.iter().enumerate() {
            let direct = single_solve(&h, &base.with_rotor_speed(w));
            let largest = direct.iter().fold(0.0_f64, |m, f| m.max(f * f));
            for (i, expected) in direct.iter().enumerate() {
                let difference = (fan.tracked.sorted[i][k].powi(2) - expected.powi(2)).abs();
                worst = worst.max(difference / largest);
            }
        }
        eprintln!("worst {worst:e}");
        assert!(
            worst <= 1e-13,
            "largest difference in ω², relative: {worst:e}"
        );
    }
}
