//! Design maps and detuning (PHYSICS.md §22): a map cell is `tandem margins` at that design, the
//! optimizer finds a closed-form answer, and on the paper's helicopter the design it finds has
//! the margin it claims and no grid point of a fine map is both nearer and feasible.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use tandem::presets;
use tandem::solver::campbell::margins;
use tandem::solver::design::{
    Axis, Design, DesignParameter, Grid, MapSettings, evaluate, parse_harmonics,
};
use tandem::solver::detune::{Bound, nearest_with_margin};
use tandem::solver::{Helicopter, Parameters};

fn paper() -> (Helicopter, Design) {
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let design = Design {
        model: h.model.clone(),
        parameters: Parameters::of(&h),
    };
    (h, design)
}

/// The smallest of `tandem margins` (the tracked modes) over `harmonics`, at a design built from
/// scratch.
fn independent_margin(design: &Design, settings: &MapSettings) -> f64 {
    let h = Helicopter::new(&design.model).expect("valid");
    let omega = design.parameters.rotor_speed;
    let band = (omega * (1.0 - settings.band), omega * (1.0 + settings.band));
    let found = margins(&h, &design.parameters, band, settings.band_points).expect("margins");
    let mut smallest = f64::INFINITY;
    for mode in &found.modes {
        for (line, margin) in found.per_rev.iter().zip(&mode.margins) {
            if settings.harmonics.contains(&line.harmonic) {
                smallest = smallest.min(*margin);
            }
        }
    }
    smallest
}

/// Sample cells of a map over every kind of parameter (K-only, M-changing, Ω) equal `tandem
/// margins` at their design, to 1e-9.
#[test]
fn a_map_cell_is_the_margins_at_its_design() {
    let (h, design) = paper();
    let settings = MapSettings {
        harmonics: vec![3, 6],
        ..MapSettings::blade_passages(&h, 0.05, 5)
    };
    for (x, y) in [
        ("fuselage-frequency:60:140:9", "engine-frequency:80:180:7"),
        ("blade-frequency:20:32:5", "engine-mass:1.5:4.5:4"),
        ("engine-position:0.4:0.9:5", "southwell:4:9:3"),
        ("rotor-speed:25:35:6", "fuselage-frequency:80:110:4"),
    ] {
        let (x, y): (Axis, Axis) = (x.parse().unwrap(), y.parse().unwrap());
        let grid = Grid::new(design.clone(), x, y, 1000).expect("grid");
        for index in [0, grid.len() / 3, grid.len() - 1] {
            let cell = grid.evaluate(&h, &settings, index).expect("cell");
            let expected = independent_margin(&grid.design(index), &settings);
            assert!(
                (cell.margin - expected).abs() <= 1e-9 * expected.max(1.0),
                "{x:?} × {y:?}, cell {index}: {} against {expected}",
                cell.margin
            );
            assert!(settings.harmonics.contains(&cell.harmonic));
        }
    }
}

/// A constructed margin, 100 |v − 1| (%), monotone either side of 1: from v = 1 with a 10 %
/// target the nearest feasible designs are 0.9 and 1.1 — found to 1e-4 of the range.
#[test]
fn the_optimizer_finds_a_closed_form_answer() {
    let bounds = [Bound {
        parameter: DesignParameter::FuselageFrequency,
        low: 0.5,
        high: 2.0,
    }];
    let found = nearest_with_margin(&[1.0], &bounds, 10.0, |v| Ok(100.0 * (v[0] - 1.0).abs()))
        .expect("found");
    assert!(found.found);
    let v = found.values[0];
    assert!(
        (v - 0.9).abs() <= 1.5e-4 || (v - 1.1).abs() <= 1.5e-4,
        "{v}"
    );
    assert!(found.margin >= 10.0);
    // Two parameters: 100 (|a − 1| + |b − 1|) has its nearest 10 % point at distance 0.1/√2 in
    // the scaled units (on the diagonal), not along an axis.
    let two = [
        bounds[0],
        Bound {
            parameter: DesignParameter::EngineFrequency,
            low: 0.5,
            high: 2.0,
        },
    ];
    let found = nearest_with_margin(&[1.0, 1.0], &two, 10.0, |v| {
        Ok(100.0 * ((v[0] - 1.0).abs() + (v[1] - 1.0).abs()))
    })
    .expect("found");
    let expected = 0.1 / 2.0_f64.sqrt() / 1.5;
    assert!(found.found && found.margin >= 10.0);
    assert!(
        (found.distance - expected).abs() <= 0.02 * expected,
        "{} against {expected}",
        found.distance
    );
    // Out of reach (at most 50 % within [0.5, 1.5]): said so, with the largest margin found.
    let near = [Bound {
        high: 1.5,
        ..bounds[0]
    }];
    let none =
        nearest_with_margin(&[1.0], &near, 60.0, |v| Ok(100.0 * (v[0] - 1.0).abs())).expect("runs");
    assert!(!none.found && (none.margin - 50.0).abs() < 1e-9, "{none:?}");
    // Bad input names the field.
    let bad = nearest_with_margin(&[1.0], &bounds, 0.0, |_| Ok(0.0)).unwrap_err();
    // Typed: the field is named, and the message says it.
    assert!(
        matches!(&bad, tandem::solver::design::DesignError::Field(f) if f.field == "margin"),
        "{bad}"
    );
    assert!(
        bad.to_string().starts_with("margin: must be within"),
        "{bad}"
    );
}

/// On the paper's helicopter, varying ω_f1 and ω_e for a 10 % margin from 3P and 6P: the
/// design found has the margin it claims (an independent evaluation), and no point of a fine
/// map within the bounds is both feasible and nearer by more than the grid's resolution.
#[test]
fn detuning_the_papers_helicopter() {
    let (h, design) = paper();
    let settings = MapSettings {
        harmonics: vec![3, 6],
        ..MapSettings::blade_passages(&h, 0.05, 5)
    };
    let bounds = [
        Bound {
            parameter: DesignParameter::FuselageFrequency,
            low: 62.44,
            high: 115.96,
        },
        Bound {
            parameter: DesignParameter::EngineFrequency,
            low: 91.0,
            high: 169.0,
        },
    ];
    let start = [89.2, 130.0];
    let margin = |v: &[f64]| {
        let d = design
            .with(bounds[0].parameter, v[0])
            .with(bounds[1].parameter, v[1]);
        let helicopter = d.helicopter(&h)?;
        Ok(evaluate(&helicopter, &d.parameters, &settings)?.margin)
    };
    let found = nearest_with_margin(&start, &bounds, 10.0, margin).expect("found");
    assert!(found.found);
    let at = design
        .with(bounds[0].parameter, found.values[0])
        .with(bounds[1].parameter, found.values[1]);
    let claimed = independent_margin(&at, &settings);
    assert!(
        claimed >= 10.0 - 1e-9,
        "claimed {} is {claimed}",
        found.margin
    );
    assert!((claimed - found.margin).abs() <= 1e-9 * claimed);
    let n = 41;
    let x: Axis = format!("fuselage-frequency:62.44:115.96:{n}")
        .parse()
        .unwrap();
    let y: Axis = format!("engine-frequency:91:169:{n}").parse().unwrap();
    let grid = Grid::new(design.clone(), x, y, 10_000).expect("grid");
    let resolution = (2.0_f64).sqrt() / (n - 1) as f64;
    for index in 0..grid.len() {
        let cell = grid.evaluate(&h, &settings, index).expect("cell");
        let (a, b) = grid.point(index);
        let distance = (((a - start[0]) / (bounds[0].high - bounds[0].low)).powi(2)
            + ((b - start[1]) / (bounds[1].high - bounds[1].low)).powi(2))
        .sqrt();
        assert!(
            cell.margin < 10.0 || distance >= found.distance - resolution,
            "({a}, {b}) has {} % at {distance}, nearer than {}",
            cell.margin,
            found.distance
        );
    }
}

/// Bad axes and settings are refused with the field named.
#[test]
fn bad_maps_are_refused_by_name() {
    let (h, design) = paper();
    for (text, said) in [
        ("fuselage:1:2:3", "no design parameter `fuselage`"),
        ("fuselage-frequency:1:2", "expected NAME:FROM:TO:COUNT"),
        ("southwell:a:2:3", "the start `a` is not a number"),
    ] {
        let error = text.parse::<Axis>().unwrap_err();
        assert!(error.message.contains(said), "{text}: {error}");
    }
    let axis = |t: &str| t.parse::<Axis>().unwrap();
    for (x, y, field, said) in [
        (
            "southwell:5:4:3",
            "fuselage-frequency:80:90:3",
            "x",
            "increasing",
        ),
        ("southwell:4:5:1", "fuselage-frequency:80:90:3", "x", "2 to"),
        (
            "southwell:4:5:3",
            "engine-position:0.5:1.5:3",
            "y",
            "does not take",
        ),
        ("southwell:4:5:3", "southwell:1:2:3", "axes", "both vary"),
        (
            "southwell:4:5:2000",
            "fuselage-frequency:80:90:2000",
            "axes",
            "more than",
        ),
    ] {
        let error = Grid::new(design.clone(), axis(x), axis(y), 1_000_000).unwrap_err();
        assert_eq!(error.field, field, "{x} {y}");
        assert!(error.message.contains(said), "{x} {y}: {}", error.message);
    }
    let mut settings = MapSettings::blade_passages(&h, 0.05, 5);
    assert_eq!(settings.harmonics, vec![3, 6]);
    settings.harmonics = vec![0];
    assert_eq!(settings.validate().unwrap_err().field, "harmonics");
    settings.harmonics = vec![65];
    assert_eq!(settings.validate().unwrap_err().field, "harmonics");
    // The app's field: "3P, 6" or "6 3 3"; empty is the default; each bad word quoted, cut.
    assert_eq!(parse_harmonics("3P, 6").unwrap(), Some(vec![3, 6]));
    assert_eq!(parse_harmonics(" 6 3 3 ").unwrap(), Some(vec![3, 6]));
    assert_eq!(parse_harmonics(" , ").unwrap(), None);
    for (text, said) in [
        ("3, 0", "\"0\""),
        ("3, 65P", "\"65P\""),
        ("2.5", "\"2.5\""),
        (&"9".repeat(40), "\"999999999999\""),
    ] {
        let error = parse_harmonics(text).unwrap_err();
        assert_eq!(error.field, "harmonics");
        assert!(error.message.ends_with(said), "{text}: {error}");
    }
    settings.harmonics = vec![3];
    settings.band = 1.5;
    assert_eq!(settings.validate().unwrap_err().field, "band");
}

/// PHYSICS.md §22: M does not depend on Ω and K(Ω) = K₀ + Ω² K₁ with K₀, K₁ ≥ 0, so each
/// elastic frequency ω_i(w) is nondecreasing and ω_i(w)/w nonincreasing across the band, and a
/// cell's margin from the band's two ends is the margin every speed across it gives. Checked on
/// designs over every kind of parameter, with and without an absorber, against 41 speeds: the
/// monotony itself, and the margin by the definition (a change of sign between two speeds: 0;
/// else the smallest distance).
#[test]
fn the_bands_ends_give_the_margin_of_every_speed_across_it() {
    use tandem::model::Absorber;
    use tandem::solver::{elastic_frequencies, linspace};
    let (_, mut design) = paper();
    let mut nonzero = 0;
    for absorbers in [vec![], vec![(0.0, 0.03, 90.0), (0.6, 0.08, 70.0)]] {
        design.model.absorbers = absorbers
            .iter()
            .map(|&(s_over_l, mass, frequency)| Absorber {
                s_over_l,
                mass,
                frequency,
                damping_ratio: 0.05,
            })
            .collect();
        let base = Helicopter::new(&design.model).expect("valid");
        for (x, y) in [
            ("fuselage-frequency:50:150:5", "engine-frequency:60:200:4"),
            ("blade-frequency:15:40:4", "engine-mass:1:6:3"),
            ("engine-position:0.1:0.95:4", "southwell:0:12:4"),
            ("rotor-speed:10:45:6", "fuselage-frequency:80:110:2"),
        ] {
            let grid = Grid::new(design.clone(), x.parse().unwrap(), y.parse().unwrap(), 100)
                .expect("grid");
            for index in 0..grid.len() {
                let cell_design = grid.design(index);
                let helicopter = cell_design.helicopter(&base).expect("valid");
                let p = cell_design.parameters;
                for (band, harmonics) in [(0.05, vec![3, 6]), (0.25, vec![1, 2, 3, 4, 6])] {
                    let settings = MapSettings {
                        harmonics: harmonics.clone(),
                        ..MapSettings::blade_passages(&helicopter, band, 5)
                    };
                    let cell = evaluate(&helicopter, &p, &settings).expect("cell");
                    let omega = p.rotor_speed;
                    let speeds = linspace(omega * (1.0 - band), omega * (1.0 + band), 41);
                    let curves: Vec<Vec<f64>> = speeds
                        .iter()
                        .map(|w| elastic_frequencies(&helicopter, &p.with_rotor_speed(*w)).unwrap())
                        .collect();
                    for pair in curves.windows(2).zip(speeds.windows(2)) {
                        let ([a, b], [wa, wb]) = pair else {
                            unreachable!()
                        };
                        for (fa, fb) in a.iter().zip(b) {
                            assert!(fb >= &(fa * (1.0 - 1e-12)), "{x} × {y} #{index}: ω falls");
                            assert!(fb / wb <= fa / wa * (1.0 + 1e-12), "ω/Ω rises");
                        }
                    }
                    let mut expected = f64::INFINITY;
                    for i in 0..curves[0].len() {
                        for &n in &harmonics {
                            let n = f64::from(n);
                            let excess: Vec<f64> = speeds
                                .iter()
                                .zip(&curves)
                                .map(|(w, f)| f[i] - n * w)
                                .collect();
                            let margin = if excess.windows(2).any(|d| d[0] * d[1] <= 0.0) {
                                0.0
                            } else {
                                speeds.iter().zip(&excess).fold(f64::INFINITY, |m, (w, d)| {
                                    m.min(100.0 * d.abs() / (n * w))
                                })
                            };
                            expected = expected.min(margin);
                        }
                    }
                    assert!(
                        (cell.margin - expected).abs() <= 1e-9 * expected.max(1.0),
                        "{x} × {y} #{index}, band {band}: {} against {expected}",
                        cell.margin
                    );
                    nonzero += usize::from(expected > 0.5);
                }
            }
        }
    }
    assert!(
        nonzero > 50,
        "the designs have margins to compare, not only crossings: {nonzero}"
    );
}
