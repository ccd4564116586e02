//! Identities the solver must satisfy whatever the data: eigen residual, M-orthogonality, a
//! hand-solved 2×2 problem, the kinetic energy behind M, mirror symmetry with different front
//! and rear rotors, exact fore-aft symmetry, and slider overrides equal to edited models.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

mod common;

use common::fore_aft_symmetric;
use nalgebra::{Matrix2, SMatrix, SVector};
use tandem::model::{BladeStation, FuselageStation, ModelFile};
use tandem::solver::{self, Coordinate, DOF, Factored, Modes, Parameters, Symmetry};
use tandem::{Helicopter, presets};

fn preset_model() -> ModelFile {
    ModelFile::from_toml(presets::TN3849.toml).expect("preset parses")
}

fn helicopter(model: &ModelFile) -> Helicopter {
    Helicopter::new(model).unwrap_or_else(|e| panic!("model must validate: {e}"))
}

fn solve(h: &Helicopter, parameters: &Parameters) -> Modes {
    solver::solve(h, parameters).unwrap_or_else(|e| panic!("solve: {e}"))
}

/// A model whose rear rotor differs from the front in every respect (p ≠ q).
fn unequal_rotors() -> ModelFile {
    let mut model = preset_model();
    let rear = &mut model.rotor.rear;
    rear.blades = 4;
    rear.radius = 180.0;
    rear.blade_mass = 0.15;
    rear.bending_frequency = 31.0;
    rear.southwell = 4.5;
    rear.stations = (0..8)
        .map(|i| {
            let r = 11.25 + 22.5 * f64::from(i);
            BladeStation {
                r,
                mass: 1.6e-3 - 1.2e-4 * f64::from(i),
                mode: -0.4 * (std::f64::consts::PI * r / 180.0).sin() + 0.9 * (r / 180.0).powi(2),
            }
        })
        .collect();
    model
}

/// The same helicopter seen from behind: rotors swapped, fuselage stations reversed.
fn mirrored(model: &ModelFile) -> ModelFile {
    let mut m = model.clone();
    std::mem::swap(&mut m.rotor.front, &mut m.rotor.rear);
    m.fuselage.stations = model
        .fuselage
        .stations
        .iter()
        .rev()
        .map(|s| FuselageStation {
            s_over_l: 1.0 - s.s_over_l,
            ..*s
        })
        .collect();
    m.engine.position_over_l = 1.0 - model.engine.position_over_l;
    m
}

fn all_vectors(modes: &Modes) -> Vec<SVector<f64, DOF>> {
    modes
        .rigid_body
        .iter()
        .map(|c| SVector::from(c.0))
        .chain(
            modes
                .elastic
                .iter()
                .map(tandem::solver::ElasticMode::vector),
        )
        .collect()
}

#[test]
fn eigen_residual_and_m_orthogonality() {
    for model in [
        preset_model(),
        ModelFile::from_toml(presets::TN3849_AUTHORS.toml).expect("preset"),
        unequal_rotors(),
    ] {
        let h = helicopter(&model);
        let m = &h.mass;
        for rotor_speed in [0.0, 0.5, 13.0, 30.0, 40.0] {
            let parameters = Parameters::of(&h).with_rotor_speed(rotor_speed);
            let modes = solve(&h, &parameters);
            let k = solver::stiffness_matrix(&h, &parameters);
            assert_eq!(modes.rigid_body.len() + modes.elastic.len(), DOF);
            for mode in &modes.elastic {
                let q = mode.vector();
                let w2 = mode.frequency.powi(2);
                let residual = (k * q - m * q * w2).norm() / (w2 * m.norm() * q.norm());
                assert!(residual < 1e-10, "Ω = {rotor_speed}: residual {residual:e}");
                let mass = (q.transpose() * m * q)[(0, 0)];
                assert!((mass - mode.generalized_mass).abs() <= 1e-12 * mass);
            }
            for rigid in &modes.rigid_body {
                let q = SVector::from(rigid.0);
                assert_eq!(
                    (k * q).norm(),
                    0.0,
                    "a rigid mode must have no strain energy"
                );
            }
            let vectors = all_vectors(&modes);
            for (i, a) in vectors.iter().enumerate() {
                for b in &vectors[..i] {
                    let cross = (a.transpose() * m * b)[(0, 0)];
                    let scale =
                        ((a.transpose() * m * a)[(0, 0)] * (b.transpose() * m * b)[(0, 0)]).sqrt();
                    assert!(
                        cross.abs() <= 1e-10 * scale,
                        "Ω = {rotor_speed}: modes not M-orthogonal: {:e}",
                        cross / scale
                    );
                }
            }
        }
    }
}

#[test]
fn two_by_two_with_coupled_mass_matches_hand_solution() {
    // K = diag(4, 6), M = [[2, 1], [1, 3]]: det(K − λM) = 5λ² − 24λ + 24 = 0.
    let k = Matrix2::new(4.0, 0.0, 0.0, 6.0);
    let m = Factored::<2>::new(Matrix2::new(2.0, 1.0, 1.0, 3.0)).expect("positive definite");
    let eigen = solver::generalized_eigen(&k, &m).expect("solves");
    let root = 96.0_f64.sqrt();
    let hand = [(24.0 - root) / 10.0, (24.0 + root) / 10.0];
    for (j, lambda) in hand.iter().enumerate() {
        assert!(
            (eigen.values[j] - lambda).abs() < 1e-14,
            "{} vs {lambda}",
            eigen.values[j]
        );
        // (4 − 2λ) q1 = λ q2
        let q = eigen.vectors.column(j);
        assert!(((4.0 - 2.0 * lambda) * q[0] - lambda * q[1]).abs() < 1e-14);
        let generalized_mass = (q.transpose() * m.matrix * q)[(0, 0)];
        assert!((generalized_mass - 1.0).abs() < 1e-14);
    }
}

#[test]
fn not_positive_definite_or_non_finite_matrices_are_refused() {
    assert!(Factored::<2>::new(Matrix2::new(1.0, 2.0, 2.0, 1.0)).is_none());
    assert!(Factored::<2>::new(Matrix2::new(f64::NAN, 0.0, 0.0, 1.0)).is_none());
    let m = Factored::<2>::new(Matrix2::identity()).expect("identity");
    let k = Matrix2::new(f64::NAN, 0.0, 0.0, 1.0);
    assert!(solver::generalized_eigen(&k, &m).is_err());
}

/// ½ q̇ᵀ M q̇ must equal the kinetic energy of the displacement fields (PHYSICS.md §2, §5)
/// evaluated station by station, less the inertia couplings the paper drops (§8), with the
/// blade mass not in the distribution placed at the hinge (§3).
#[test]
fn mass_matrix_is_the_kinetic_energy_of_the_displacement_fields() {
    let model = unequal_rotors();
    let h = helicopter(&model);
    let f = &h.fuselage;
    let y = |s: f64| f.mode_at(s);
    let velocities = [0.3, -1.1, 0.7, 0.45, -0.8, 1.3, -0.6, 0.9];
    let [b0, b0bar, a0, c0, b1, a1, c1, wf] = velocities;

    let mut energy = 0.0;
    let mut dropped = 0.0;
    for s in &model.fuselage.stations {
        let v = b0 + b0bar * s.s_over_l + b1 * s.mode;
        energy += s.mass * v * v;
        dropped += 2.0 * s.mass * s.mode * b1 * (b0 + b0bar * s.s_over_l);
    }
    let e = model.engine.position_over_l;
    let engine_velocity = b0 + b0bar * e + b1 * y(e) + wf;
    energy += model.engine.mass * engine_velocity.powi(2);
    let rotors = [
        (&model.rotor.front, b0 + b1 * y(0.0), a0, a1),
        (&model.rotor.rear, b0 + b0bar + b1 * y(1.0), c0, c1),
    ];
    for (rotor, hub, flap, bend) in rotors {
        let blades = f64::from(rotor.blades);
        let lengths = solver::components::blade_element_lengths(rotor);
        let distributed: f64 = rotor
            .stations
            .iter()
            .zip(&lengths)
            .map(|(s, dr)| s.mass * dr)
            .sum();
        energy += blades * (rotor.blade_mass - distributed) * hub * hub;
        for (s, dr) in rotor.stations.iter().zip(&lengths) {
            let v = hub + flap * s.r / rotor.radius + bend * s.mode;
            energy += blades * s.mass * dr * v * v;
            dropped += 2.0 * blades * s.mass * dr * flap * s.r / rotor.radius * bend * s.mode;
        }
    }
    let q = SVector::<f64, DOF>::from(velocities);
    let from_matrix = (q.transpose() * h.mass * q)[(0, 0)];
    let expected = energy - dropped;
    assert!(
        (from_matrix - expected).abs() <= 1e-12 * expected.abs(),
        "{from_matrix} vs {expected}"
    );
}

#[test]
fn mirrored_helicopter_with_unequal_rotors_has_the_same_modes() {
    let model = unequal_rotors();
    let (h, hm) = (helicopter(&model), helicopter(&mirrored(&model)));
    for rotor_speed in [0.0, 20.0, 30.0] {
        let modes = solve(&h, &Parameters::of(&h).with_rotor_speed(rotor_speed));
        let mirror = solve(&hm, &Parameters::of(&hm).with_rotor_speed(rotor_speed));
        assert_eq!(modes.elastic.len(), mirror.elastic.len());
        for (a, b) in modes.elastic.iter().zip(&mirror.elastic) {
            assert!((a.frequency - b.frequency).abs() < 1e-9 * a.frequency);
            assert_eq!(a.symmetry, b.symmetry);
            let (qa, qb) = (&a.coefficients, &b.coefficients);
            let close = |x: f64, y: f64| (x - y).abs() < 1e-7 * (1.0 + x.abs());
            use Coordinate::*;
            // Front and rear swap; the rear hub becomes the front: b0' = b0 + b̄0, b̄0' = −b̄0.
            assert!(close(qb.get(B0), qa.get(B0) + qa.get(B0bar)));
            assert!(close(qb.get(B0bar), -qa.get(B0bar)));
            assert!(close(qb.get(A0), qa.get(C0)) && close(qb.get(C0), qa.get(A0)));
            assert!(close(qb.get(A1), qa.get(C1)) && close(qb.get(C1), qa.get(A1)));
            assert!(close(qb.get(Wf), qa.get(Wf)) && qb.get(B1) == 1.0);
        }
        // Unequal rotors really change the answer.
        let equal = solve(
            &helicopter(&preset_model()),
            &Parameters::of(&h).with_rotor_speed(rotor_speed),
        );
        assert!((equal.frequencies()[0] - modes.frequencies()[0]).abs() > 0.1);
    }
}

#[test]
fn symmetric_helicopter_antisymmetric_modes_fall_back_to_the_largest_coefficient() {
    let h = helicopter(&fore_aft_symmetric());
    let modes = solve(&h, &Parameters::of(&h));
    let mut antisymmetric = 0;
    for mode in &modes.elastic {
        let c = &mode.coefficients;
        let largest = c.0.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        match mode.symmetry {
            Symmetry::A => {
                antisymmetric += 1;
                assert_ne!(mode.normalized_by, Coordinate::B1, "b1 is zero by symmetry");
                assert!(c.get(Coordinate::B1).abs() < 1e-8);
                assert_eq!(c.get(mode.normalized_by), 1.0);
                assert!(
                    (largest - 1.0).abs() < 1e-15,
                    "the largest coefficient is +1"
                );
                // The hubs move exactly opposite.
                assert!((c.front_hub(&h) + c.rear_hub(&h)).abs() < 1e-8 * largest);
            }
            Symmetry::S => {
                assert_eq!(mode.normalized_by, Coordinate::B1);
                assert!((c.front_hub(&h) - c.rear_hub(&h)).abs() < 1e-8 * largest);
            }
        }
    }
    assert_eq!(antisymmetric, 2, "flapping and bending antisymmetric pairs");
}

#[test]
fn rotor_speed_zero_has_four_zero_frequency_modes() {
    let h = helicopter(&preset_model());
    let modes = solve(&h, &Parameters::of(&h).with_rotor_speed(0.0));
    assert_eq!(modes.rigid_body_count(), 4);
    assert_eq!(modes.elastic.len(), 4);
    for rigid in &modes.rigid_body {
        for c in [
            Coordinate::B1,
            Coordinate::A1,
            Coordinate::C1,
            Coordinate::Wf,
        ] {
            assert_eq!(
                rigid.get(c),
                0.0,
                "zero-frequency modes use only b0, b0bar, a0, c0"
            );
        }
    }
    let spinning = solve(&h, &Parameters::of(&h).with_rotor_speed(1e-3));
    assert_eq!(spinning.rigid_body_count(), 2);
    // At a crawl the flapping modes sit at about Ω itself.
    assert!((spinning.frequencies()[0] / 1e-3 - 1.0).abs() < 0.05);
}

#[test]
fn slider_overrides_equal_an_edited_model() {
    let model = preset_model();
    let h = helicopter(&model);
    let mut edited = model.clone();
    edited.fuselage.bending_frequency = 120.0;
    edited.rotor.front.southwell = 8.0;
    edited.rotor.rear.southwell = 8.0;
    let he = helicopter(&edited);
    let overridden = Parameters::of(&h)
        .with_fuselage_bending_frequency(120.0)
        .with_southwell(8.0)
        .with_rotor_speed(25.0);
    let a = solve(&h, &overridden);
    let b = solve(&he, &Parameters::of(&he).with_rotor_speed(25.0));
    assert_eq!(a, b);
    assert_ne!(
        a.frequencies(),
        solve(&h, &Parameters::of(&h).with_rotor_speed(25.0)).frequencies()
    );
}

#[test]
fn bad_parameters_name_the_parameter() {
    let h = helicopter(&preset_model());
    let base = Parameters::of(&h);
    let cases = [
        (base.with_rotor_speed(f64::NAN), "rotor_speed"),
        (base.with_rotor_speed(-1.0), "rotor_speed"),
        (
            base.with_fuselage_bending_frequency(0.0),
            "fuselage_bending_frequency",
        ),
        (
            base.with_fuselage_bending_frequency(f64::INFINITY),
            "fuselage_bending_frequency",
        ),
        (base.with_southwell(-0.1), "southwell_front"),
        (
            Parameters {
                structural_damping: -1.0,
                ..base
            },
            "structural_damping",
        ),
    ];
    for (parameters, field) in cases {
        match solver::solve(&h, &parameters) {
            Err(solver::SolveError::Parameter(e)) => assert_eq!(e.field, field),
            other => panic!("{field}: expected a parameter error, got {other:?}"),
        }
        assert!(solver::reduced_matrix(&h, &parameters).is_err());
        assert!(solver::solve_three_mode(&h, &parameters).is_err());
    }
}

#[test]
fn fuselage_mode_interpolates_and_extrapolates_linearly() {
    let h = helicopter(&preset_model());
    let f = &h.fuselage;
    assert_eq!(
        (f.mode_front, f.mode_rear, f.mode_engine),
        (0.76, 1.0, -0.27)
    );
    assert!((f.mode_at(0.0625) - 0.56).abs() < 1e-12);
    assert!((f.mode_at(-0.125) - 1.16).abs() < 1e-12);
    assert!((f.mode_at(1.125) - 1.74).abs() < 1e-12);
    assert!((f.hub_distance - 259.52).abs() < 1e-9);
}

#[test]
fn three_mode_analysis_is_lower_than_the_eight_mode_one() {
    // PHYSICS.md §17 at Ω = 30: −2.6, −2.0 and −5.0 % against 8-mode modes 3, 4, 5.
    let h = helicopter(&preset_model());
    let parameters = Parameters::of(&h);
    let three = solver::solve_three_mode(&h, &parameters).expect("three-mode");
    let eight = solve(&h, &parameters).frequencies();
    for (i, expected) in [-2.6, -2.0, -5.0].iter().enumerate() {
        let change = 100.0 * (three.frequencies[i] / eight[i + 2] - 1.0);
        assert!(
            (change - expected).abs() < 0.06,
            "mode {}: {change:.2} %",
            i + 3
        );
        // b1 = 1, or (the antisymmetric blade mode, where b1 vanishes) the largest one = 1.
        assert!(
            three.coefficients[i].contains(&1.0),
            "{:?}",
            three.coefficients[i]
        );
    }
}

/// Deterministic pseudo-random numbers in [-1, 1) (a linear congruential generator).
fn pseudo_random(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

fn check_against_nalgebra<const N: usize>(a: SMatrix<f64, N, N>) {
    let ours = solver::symmetric_eigen(&a).expect("converges");
    let dynamic = nalgebra::DMatrix::from_fn(N, N, |i, j| a[(i, j)]);
    let mut reference: Vec<f64> = dynamic.symmetric_eigenvalues().iter().copied().collect();
    reference.sort_by(f64::total_cmp);
    let scale = a.norm().max(1e-300);
    // The values alone, as the N-mode synthesis's sweeps solve them, at any size.
    let alone = solver::symmetric_eigenvalues(dynamic).expect("converges");
    assert_eq!(alone.len(), N);
    for ((x, z), y) in ours.values.iter().zip(&alone).zip(&reference) {
        assert!((x - y).abs() <= 1e-13 * scale, "{x} vs {y}");
        assert!((z - y).abs() <= 1e-13 * scale, "values alone: {z} vs {y}");
    }
    let v = ours.vectors;
    let orthogonality = (v.transpose() * v - SMatrix::<f64, N, N>::identity()).norm();
    assert!(orthogonality < 1e-13, "{orthogonality:e}");
    let residual = (a * v - v * SMatrix::<f64, N, N>::from_diagonal(&ours.values)).norm();
    assert!(residual <= 1e-13 * scale, "{residual:e}");
}

#[test]
fn symmetric_eigen_agrees_with_nalgebra() {
    let mut seed = 7;
    for _ in 0..200 {
        let b = SMatrix::<f64, 8, 8>::from_fn(|_, _| pseudo_random(&mut seed));
        check_against_nalgebra(b + b.transpose());
        let c = SMatrix::<f64, 6, 6>::from_fn(|_, _| pseudo_random(&mut seed));
        check_against_nalgebra(c * c.transpose() * 1e-4);
    }
    // Degenerate, diagonal, zero, graded and 1×1 cases.
    check_against_nalgebra(SMatrix::<f64, 8, 8>::identity() * 3.0);
    check_against_nalgebra(SMatrix::<f64, 8, 8>::zeros());
    check_against_nalgebra(SMatrix::<f64, 4, 4>::from_diagonal(
        &[4.0, -1.0, 4.0, 0.0].into(),
    ));
    check_against_nalgebra(SMatrix::<f64, 5, 5>::from_fn(|i, j| {
        10f64.powi(-(i as i32 + j as i32)) * if i == j { 2.0 } else { 0.5 }
    }));
    check_against_nalgebra(SMatrix::<f64, 1, 1>::new(-2.5));
    for _ in 0..20 {
        let d = SMatrix::<f64, 12, 12>::from_fn(|_, _| pseudo_random(&mut seed));
        check_against_nalgebra(d + d.transpose());
        let e = SMatrix::<f64, 15, 15>::from_fn(|_, _| pseudo_random(&mut seed));
        check_against_nalgebra(e * e.transpose() * 1e6);
    }
    assert!(solver::symmetric_eigen(&SMatrix::<f64, 3, 3>::from_element(f64::NAN)).is_err());
    let nan = nalgebra::DMatrix::from_element(4, 4, f64::NAN);
    assert!(solver::symmetric_eigenvalues(nan).is_err());
    assert!(
        solver::symmetric_eigenvalues(nalgebra::DMatrix::zeros(0, 0)).is_ok_and(|v| v.is_empty())
    );
}

/// The solvers of any size with vectors (the syntheses' and the blades' finite elements'):
/// all pairs, and the lowest few by inverse iteration, against nalgebra on random, graded (a
/// stiff beam's spectrum spans many decades) and degenerate matrices.
#[test]
fn dynamic_eigen_solvers_agree_with_nalgebra() {
    let check = |a: &nalgebra::DMatrix<f64>, lowest: usize| {
        let n = a.nrows();
        let mut reference: Vec<f64> = a.symmetric_eigenvalues().iter().copied().collect();
        reference.sort_by(f64::total_cmp);
        let scale = a.norm().max(1e-300);
        let row_major = |a: &nalgebra::DMatrix<f64>| a.transpose().as_slice().to_vec();
        let all = solver::symmetric_eigen_rows(&mut row_major(a), n).expect("converges");
        let few =
            solver::lowest_symmetric_eigen_rows(&mut row_major(a), n, lowest).expect("converges");
        assert_eq!(all.0.len(), n);
        assert_eq!(few.0.len(), lowest.min(n));
        for (values, vectors) in [&all, &few] {
            for (j, (x, y)) in values.iter().zip(&reference).enumerate() {
                assert!((x - y).abs() <= 1e-13 * scale, "{j}: {x} vs {y}");
                let v = nalgebra::DVector::from_column_slice(&vectors[j * n..(j + 1) * n]);
                assert!((v.norm() - 1.0).abs() < 1e-13);
                let residual = (a * &v - &v * *x).norm();
                assert!(residual <= 1e-12 * scale, "{j}: residual {residual:e}");
            }
        }
        // The few are the same vectors as the all, up to sign.
        for j in 0..lowest.min(n) {
            let v = &all.1[j * n..(j + 1) * n];
            let w = &few.1[j * n..(j + 1) * n];
            let dot: f64 = v.iter().zip(w).map(|(a, b)| a * b).sum();
            let gap = [j.checked_sub(1), Some(j + 1)]
                .into_iter()
                .flatten()
                .filter_map(|k| reference.get(k))
                .map(|y| (y - reference[j]).abs())
                .fold(f64::INFINITY, f64::min);
            if gap > 1e-6 * scale {
                assert!(1.0 - dot.abs() < 1e-12, "{j}: |v·w| = {}", dot.abs());
            }
        }
    };
    let mut seed = 11;
    for n in [1, 2, 5, 12, 15, 40] {
        for _ in 0..5 {
            let b = nalgebra::DMatrix::from_fn(n, n, |_, _| pseudo_random(&mut seed));
            check(&(&b + b.transpose()), 4);
            check(&(&b * b.transpose() * 1e6), 4);
        }
        // Graded: eigenvalues from 1 to 10^(n/2 … ) in a random basis.
        let b = nalgebra::DMatrix::from_fn(n, n, |_, _| pseudo_random(&mut seed));
        let q = b.qr().q();
        let spectrum = nalgebra::DVector::from_fn(n, |i, _| 10f64.powf(8.0 * i as f64 / n as f64));
        check(
            &(&q * nalgebra::DMatrix::from_diagonal(&spectrum) * q.transpose()),
            4,
        );
    }
    check(&(nalgebra::DMatrix::identity(6, 6) * 3.0), 3);
    check(&nalgebra::DMatrix::zeros(4, 4), 2);
    assert!(
        solver::lowest_symmetric_eigen_rows(&mut [f64::NAN; 4], 2, 1).is_err()
            && solver::symmetric_eigen_rows(&mut [f64::NAN; 4], 2).is_err()
    );
}

#[test]
fn condensed_solve_equals_the_plain_eight_by_eight_problem() {
    for model in [preset_model(), unequal_rotors()] {
        let h = helicopter(&model);
        let mass = Factored::new(h.mass).expect("M positive definite");
        for rotor_speed in [0.0, 5.0, 30.0] {
            let parameters = Parameters::of(&h).with_rotor_speed(rotor_speed);
            let k = solver::stiffness_matrix(&h, &parameters);
            let plain = solver::generalized_eigen(&k, &mass).expect("8×8");
            let modes = solve(&h, &parameters);
            let zeros = modes.rigid_body_count();
            assert_eq!(zeros, if rotor_speed == 0.0 { 4 } else { 2 });
            let largest = plain.values[DOF - 1];
            for j in 0..zeros {
                assert!(plain.values[j].abs() < 1e-12 * largest);
            }
            for (mode, lambda) in modes.elastic.iter().zip(plain.values.iter().skip(zeros)) {
                let w = lambda.sqrt();
                assert!(
                    (mode.frequency - w).abs() < 1e-9 * w,
                    "{} vs {w}",
                    mode.frequency
                );
            }
        }
    }
}

#[test]
fn mode_shape_lines_follow_the_displacement_fields() {
    use tandem::solver::Coefficients;
    use tandem::solver::shape::{energy_shares, mode_shape};
    let h = helicopter(&preset_model());
    let modes = solve(&h, &Parameters::of(&h));
    for mode in &modes.elastic {
        let q = &mode.coefficients;
        let shape = mode_shape(&h, q);
        let r = 210.0;
        let l = h.fuselage.hub_distance;
        // Front blade from its tip (σ = 0) to the hinge at the front hub (σ = R).
        let hinge = shape.front_blade.last().expect("points");
        assert_eq!(hinge[0], r);
        assert!((hinge[1] - q.front_hub(&h)).abs() < 1e-12);
        assert_eq!(shape.front_blade[0][0], 0.0, "extrapolated to the tip");
        let rear_hinge = shape.rear_blade[0];
        assert_eq!(rear_hinge[0], r + l);
        assert!((rear_hinge[1] - q.rear_hub(&h)).abs() < 1e-12);
        // Fuselage stations: y = b0 + b0bar s/l + b1 y1.
        assert_eq!(shape.fuselage.len(), 9);
        let station = &preset_model().fuselage.stations[4];
        let expected = q.get(Coordinate::B0)
            + q.get(Coordinate::B0bar) * station.s_over_l
            + q.get(Coordinate::B1) * station.mode;
        assert!((shape.fuselage[4][1] - expected).abs() < 1e-12);
        assert!((shape.engine[1] - shape.engine_mount[1] - q.get(Coordinate::Wf)).abs() < 1e-12);
        let shares = energy_shares(&h, q);
        let sum = shares.fuselage + shares.rotors + shares.engine;
        assert!((sum - 1.0).abs() < 1e-12, "shares sum to 1: {shares:?}");
    }
    // PHYSICS.md §17: the engine's relative motion dominates only mode 6.
    let engine: Vec<f64> = modes
        .elastic
        .iter()
        .map(|m| energy_shares(&h, &m.coefficients).engine)
        .collect();
    let top = (0..6).max_by(|&a, &b| engine[a].total_cmp(&engine[b]));
    assert_eq!(top, Some(5), "{engine:?}");
    // Pure relative engine motion is all engine energy.
    let mut wf = [0.0; DOF];
    wf[Coordinate::Wf.index()] = 1.0;
    assert_eq!(energy_shares(&h, &Coefficients(wf)).engine, 1.0);
}

/// The fuselage-dominated mode 5 bends the fuselage through two nodes, as a free-free first
/// bending mode does; a rigid translation has none.
#[test]
fn the_fuselage_bending_mode_has_two_nodes() {
    use tandem::solver::shape::{fuselage_nodes, mode_shape};
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let modes = solver::solve(&h, &Parameters::of(&h)).expect("solve");
    let fifth = &modes.elastic[4];
    let nodes = fuselage_nodes(&mode_shape(&h, &fifth.coefficients));
    assert_eq!(nodes.len(), 2, "{nodes:?}");
    let (start, end) = (
        h.model.rotor.front.radius,
        h.model.rotor.front.radius + h.fuselage.hub_distance,
    );
    assert!(nodes.iter().all(|s| (start..=end).contains(s)), "{nodes:?}");
    let mut translation = [0.0; DOF];
    translation[Coordinate::B0.index()] = 1.0;
    let rigid = mode_shape(&h, &solver::Coefficients(translation));
    assert!(fuselage_nodes(&rigid).is_empty());
}

/// The uncoupled component each coupled mode is mostly made of (the mode-shape overlay) at
/// Ω = 30: the two flapping modes, the two blade-bending modes, the fuselage mode and the engine
/// (fig. 3's descriptions); and each component's part keeps only its own coordinates.
#[test]
fn each_mode_has_its_dominant_uncoupled_component() {
    use tandem::solver::shape::Component;
    let h = helicopter(&preset_model());
    let p = Parameters::of(&h);
    let modes = solve(&h, &p);
    let found: Vec<Component> = modes
        .elastic
        .iter()
        .map(|m| Component::dominant(&h, &m.coefficients))
        .collect();
    assert_eq!(
        found,
        [
            Component::Flapping,
            Component::Flapping,
            Component::BladeBending,
            Component::BladeBending,
            Component::FuselageBending,
            Component::Engine,
        ]
    );
    // Each coupled frequency lies near its component's, nearer than to any other component.
    for (mode, component) in modes.elastic.iter().zip(&found) {
        let own = (mode.frequency - component.frequency(&h, &p)).abs();
        for other in Component::ALL {
            assert!(own <= (mode.frequency - other.frequency(&h, &p)).abs() + 1e-9);
        }
        let part = component.part(&mode.coefficients);
        for c in Coordinate::ALL {
            let kept = component.coordinates().contains(&c);
            assert_eq!(
                part.get(c),
                if kept { mode.coefficients.get(c) } else { 0.0 }
            );
        }
    }
    assert_eq!(Component::Flapping.frequency(&h, &p), 30.0);
    assert_eq!(
        Component::FuselageBending.frequency(&h, &p),
        p.fuselage_bending_frequency
    );
}
