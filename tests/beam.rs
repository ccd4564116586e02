//! The beam finite elements (PHYSICS.md §18) against closed forms and published tables.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use tandem::solver::beam::{Beam, Root, Section};

/// A uniform beam of length 1, m = 1, EI = 1: ω = (βL)².
fn uniform(root: Root, root_offset: f64, length: f64) -> Beam {
    Beam {
        length,
        sections: vec![Section {
            x: 0.0,
            mass: 1.0,
            stiffness: 1.0,
        }],
        lumped: Vec::new(),
        root,
        root_offset,
    }
}

fn close(got: f64, expected: f64, relative: f64) -> bool {
    (got - expected).abs() <= relative * expected.abs()
}

/// (βL)² of the first three elastic modes of uniform beams: Blevins, *Formulas for Natural
/// Frequency and Mode Shape* (1979), table 8-1 (βL = 1.87510407, 4.69409113, 7.85475744
/// clamped-free; 3.92660231, 7.06858275, 10.21017612 pinned-free; 4.73004074, 7.85320462,
/// 10.9956078 free-free).
#[test]
fn uniform_beams_match_the_closed_forms() {
    let cases = [
        (Root::Clamped, [1.875_104_07, 4.694_091_13, 7.854_757_44], 0),
        (Root::Hinged, [3.926_602_31, 7.068_582_75, 10.210_176_12], 1),
        (Root::Free, [4.730_040_74, 7.853_204_62, 10.995_607_8], 2),
    ];
    for (root, beta, rigid) in cases {
        let modes = uniform(root, 0.0, 1.0).modes(0.0, 40, 3).expect("modes");
        assert_eq!(modes.rigid.len(), rigid, "{root:?}");
        // ω² is zero to rounding (1e-11 of the first elastic ω²).
        assert!(
            modes.rigid.iter().all(|w| w.abs() < 1e-5),
            "{root:?}: {:?}",
            modes.rigid
        );
        for (mode, b) in modes.elastic.iter().zip(beta) {
            assert!(
                close(mode.frequency, b * b, 1e-5),
                "{root:?}: {} against {}",
                mode.frequency,
                b * b
            );
        }
    }
}

/// Hermite cubic elements converge as h⁴ in the frequencies: halving the elements divides the
/// error by about 16.
#[test]
fn the_error_falls_as_the_fourth_power_of_the_element_length() {
    let exact = 4.694_091_13_f64.powi(2);
    let error = |n| {
        let modes = uniform(Root::Clamped, 0.0, 1.0)
            .modes(0.0, n, 2)
            .expect("modes");
        modes.elastic[1].frequency - exact
    };
    let (e4, e8, e16) = (error(4), error(8), error(16));
    assert!(
        e4 > e8 && e8 > e16 && e16 > 0.0,
        "from above: {e4} {e8} {e16}"
    );
    for ratio in [e4 / e8, e8 / e16] {
        let order = ratio.log2();
        assert!(
            (3.6..=4.4).contains(&order),
            "order {order} ({e4}, {e8}, {e16})"
        );
    }
}

/// An articulated blade's rigid flapping: exactly Ω with the hinge on the shaft, and with a
/// hinge offset e the classical ω²/Ω² = 1 + (3/2) e/(R − e) of a uniform blade (e.g. Johnson,
/// *Helicopter Theory* (1980), §9-3).
#[test]
fn the_articulated_blade_flaps_at_once_per_revolution() {
    for omega in [1.0, 20.0, 30.0, 100.0] {
        let modes = uniform(Root::Hinged, 0.0, 200.0)
            .modes(omega, 20, 1)
            .expect("modes");
        assert!(
            close(modes.rigid[0], omega, 1e-12),
            "{:?} at {omega}",
            modes.rigid
        );
        // And the blade's bending rises above its non-rotating frequency.
        let at_rest = uniform(Root::Hinged, 0.0, 200.0)
            .modes(0.0, 20, 1)
            .expect("modes");
        assert!(modes.elastic[0].frequency > at_rest.elastic[0].frequency);
    }
    let (radius, offset) = (210.0, 10.0);
    let modes = uniform(Root::Hinged, offset, radius - offset)
        .modes(30.0, 20, 1)
        .expect("modes");
    let expected = 30.0 * (1.0 + 1.5 * offset / (radius - offset)).sqrt();
    assert!(
        close(modes.rigid[0], expected, 1e-12),
        "{} against {expected}",
        modes.rigid[0]
    );
}

/// A uniform cantilever rotating about its root: ω̄ = ω √(m L⁴/EI) against the rotating-speed
/// parameter Ω̄ = Ω √(m L⁴/EI), from D. H. Hodges and M. J. Rutkowski, "Free-vibration
/// analysis of rotating beams by a variable-order finite-element method", AIAA Journal 19
/// (1981), table 1 (the same values as Wright et al., J. Appl. Mech. 49 (1982)).
#[test]
fn the_rotating_uniform_cantilever_matches_the_published_table() {
    let table = [
        (0.0, 3.5160, 22.0345),
        (1.0, 3.6816, 22.1810),
        (2.0, 4.1373, 22.6149),
        (3.0, 4.7973, 23.3203),
        (4.0, 5.5850, 24.2734),
        (6.0, 7.3604, 26.8091),
        (8.0, 9.2568, 29.9954),
        (10.0, 11.2023, 33.6404),
        (12.0, 13.1702, 37.6031),
    ];
    let beam = uniform(Root::Clamped, 0.0, 1.0);
    let mut previous = [0.0, 0.0];
    for (omega, first, second) in table {
        let modes = beam.modes(omega, 40, 2).expect("modes");
        let got = [modes.elastic[0].frequency, modes.elastic[1].frequency];
        assert!(
            close(got[0], first, 2e-4),
            "Ω̄ = {omega}: {} against {first}",
            got[0]
        );
        assert!(
            close(got[1], second, 2e-4),
            "Ω̄ = {omega}: {} against {second}",
            got[1]
        );
        assert!(
            got[0] > previous[0] && got[1] > previous[1],
            "rising with Ω"
        );
        previous = got;
    }
}

/// The modes are mass-orthogonal to one another and to the rigid-body modes, for a
/// non-uniform free beam with lumped masses and a rotating hinged one.
#[test]
fn modes_are_mass_orthogonal_to_each_other_and_to_the_rigid_modes() {
    let sections = vec![
        Section {
            x: 0.0,
            mass: 2.0,
            stiffness: 5.0,
        },
        Section {
            x: 0.6,
            mass: 0.5,
            stiffness: 1.0,
        },
        Section {
            x: 1.0,
            mass: 1.0,
            stiffness: 3.0,
        },
    ];
    for (root, omega) in [(Root::Free, 0.0), (Root::Hinged, 4.0), (Root::Clamped, 2.0)] {
        let beam = Beam {
            length: 1.0,
            sections: sections.clone(),
            lumped: vec![(0.35, 0.4), (0.8, 0.2)],
            root,
            root_offset: 0.0,
        };
        let elements = 24;
        let modes = beam.modes(omega, elements, 4).expect("modes");
        let (mass, _, _) = beam.matrices(elements);
        let v = |dofs: &[f64]| nalgebra::DVector::from_column_slice(dofs);
        let h = 1.0 / elements as f64;
        let translation = v(&(0..mass.nrows())
            .map(|i| if i % 2 == 0 { 1.0 } else { 0.0 })
            .collect::<Vec<_>>());
        let rotation = v(&(0..mass.nrows())
            .map(|i| if i % 2 == 0 { (i / 2) as f64 * h } else { 1.0 })
            .collect::<Vec<_>>());
        let rigid: Vec<_> = match root {
            Root::Free => vec![translation, rotation],
            Root::Hinged => vec![rotation],
            Root::Clamped => vec![],
        };
        for (i, a) in modes.elastic.iter().enumerate() {
            let a = v(&a.dofs);
            let norm = a.dot(&(&mass * &a));
            for r in &rigid {
                let scale = (norm * r.dot(&(&mass * r))).sqrt();
                assert!(
                    a.dot(&(&mass * r)).abs() < 1e-12 * scale,
                    "{root:?} mode {i} ⟂ rigid"
                );
            }
            for b in &modes.elastic[i + 1..] {
                let b = v(&b.dofs);
                let scale = (norm * b.dot(&(&mass * &b))).sqrt();
                assert!(a.dot(&(&mass * &b)).abs() < 1e-10 * scale, "{root:?}");
            }
        }
    }
}

/// The paper's blade (Table I's stations and its given mode x1): the Southwell coefficient by
/// the Rayleigh quotient of the mode, against the paper's K = 6.2 (which came from its ref. 4).
#[test]
fn the_papers_blade_southwell_coefficient_by_the_rayleigh_quotient() {
    let h = tandem::Helicopter::from_toml(tandem::presets::TN3849.toml).expect("preset");
    let k = tandem::solver::structure::given_mode_southwell(&h.model.rotor.front);
    // 5.24 (PHYSICS.md §18): 15 % under the paper's 6.2.
    assert!((k / 6.2 - 1.0).abs() < 0.2, "K = {k}");
}

fn example() -> tandem::model::ModelFile {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/examples/tn3849-structure.toml"
    ))
    .expect("the example");
    tandem::model::ModelFile::from_toml(&text).expect("parses")
}

/// The two Southwell coefficients of a computed mode agree where they must: (ω² − ω₀²)/Ω²
/// tends to the Rayleigh quotient of the mode at rest as Ω → 0 (first-order perturbation),
/// and the station-sum Rayleigh quotient of the given-mode model, fed the computed mode's
/// ordinates, is the finite elements' one to the lumping of the paper's sums.
#[test]
fn the_southwell_coefficient_two_ways() {
    use tandem::solver::structure::{blade_modes, given_mode_southwell};
    let model = example();
    let rotor = &model.rotor.front;
    let slow = blade_modes(rotor, 0.5, 2).expect("modes");
    for mode in &slow.modes {
        let from_frequencies = mode.southwell_from_frequencies.expect("rotating");
        assert!(
            close(from_frequencies, mode.southwell_rayleigh, 1e-4),
            "mode {}: {from_frequencies} against {}",
            mode.number,
            mode.southwell_rayleigh
        );
    }
    // At the operating speed the Southwell form is no longer exact, but close for mode 1.
    let operating = blade_modes(rotor, 30.0, 1).expect("modes");
    let k = operating.modes[0]
        .southwell_from_frequencies
        .expect("rotating");
    assert!(close(k, operating.modes[0].southwell_rayleigh, 0.02), "{k}");
    // The computed mode at rest as the model's given mode.
    let at_rest = blade_modes(rotor, 0.0, 1).expect("modes");
    let mut given = rotor.clone();
    for (station, x) in given.stations.iter_mut().zip(&at_rest.modes[0].ordinates) {
        station.mode = *x;
    }
    let lumped = given_mode_southwell(&given);
    assert!(
        close(lumped, at_rest.modes[0].southwell_rayleigh, 0.03),
        "{lumped} against {}",
        at_rest.modes[0].southwell_rayleigh
    );
    assert_eq!(at_rest.flapping, Some(0.0), "no flapping stiffness at rest");
}

/// Structural tables are checked like the rest of the model, each value named by its path,
/// and survive a TOML round trip.
#[test]
fn structural_tables_are_validated_and_round_trip() {
    let model = example();
    model.validate().expect("the example is valid");
    let text = model.to_toml().expect("export");
    assert_eq!(
        tandem::model::ModelFile::from_toml(&text).expect("import"),
        model
    );
    let mut bad = model.clone();
    if let Some(s) = bad.rotor.front.structure.as_mut() {
        s.stations[2].stiffness = -1.0;
        s.hinge_offset = 300.0;
    }
    if let Some(s) = bad.fuselage.structure.as_mut() {
        s.masses.push(tandem::model::LumpedMass {
            s_over_l: 2.0,
            mass: 1.0,
        });
    }
    let message = bad.validate().expect_err("refused").to_string();
    for field in [
        "rotor.front.structure.stations[2].stiffness",
        "rotor.front.structure.hinge_offset",
        "fuselage.structure.masses[0].s_over_l",
    ] {
        assert!(message.contains(field), "{field} in {message}");
    }
}

/// A uniform beam given by 1000 equal sections, and carrying 1000 point masses of no mass at
/// all, is the one-section beam: the tension's prepared sums over many pieces add up.
#[test]
fn many_sections_and_point_masses_describe_the_same_beam() {
    let one = uniform(Root::Clamped, 0.3, 1.0);
    let many = Beam {
        sections: (0..1000)
            .map(|i| Section {
                x: i as f64 / 999.0,
                mass: 1.0,
                stiffness: 1.0,
            })
            .collect(),
        lumped: (0..1000).map(|i| (i as f64 / 1000.0, 0.0)).collect(),
        ..one.clone()
    };
    let (a, b) = (
        one.modes(3.0, 20, 3).expect("one"),
        many.modes(3.0, 20, 3).expect("many"),
    );
    for (x, y) in a.elastic.iter().zip(&b.elastic) {
        assert!(
            close(y.frequency, x.frequency, 1e-12),
            "{} against {}",
            y.frequency,
            x.frequency
        );
    }
}
