//! The printed numbers of NACA TN 3849: A16, A17, Table II and the natural frequencies of
//! PHYSICS.md §14, for both presets. Tolerances follow PHYSICS.md §§14–16.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use tandem::solver::{self, Coordinate, Modes, Parameters};
use tandem::{Helicopter, presets};

fn load(preset: presets::Preset) -> Helicopter {
    Helicopter::from_toml(preset.toml).unwrap_or_else(|e| panic!("{}: {e}", preset.name))
}

fn modes_at(helicopter: &Helicopter, rotor_speed: f64) -> Modes {
    let parameters = Parameters::of(helicopter).with_rotor_speed(rotor_speed);
    solver::solve(helicopter, &parameters).unwrap_or_else(|e| panic!("Ω = {rotor_speed}: {e}"))
}

fn relative_error(ours: f64, printed: f64) -> f64 {
    ((ours - printed) / printed).abs()
}

/// Upper triangle of a printed symmetric matrix, row by row.
fn full(upper: &[&[f64]]) -> Vec<Vec<f64>> {
    let n = upper.len();
    let mut m = vec![vec![0.0; n]; n];
    for (i, row) in upper.iter().enumerate() {
        for (k, value) in row.iter().enumerate() {
            m[i][i + k] = *value;
            m[i + k][i] = *value;
        }
    }
    m
}

/// A16 (Ω = 30), order [b1, wf, a0, a1, c0, c1], with wf-a0 and wf-a1 one decimal place
/// smaller than the transcription (PHYSICS.md §15.9).
fn a16() -> Vec<Vec<f64>> {
    full(&[
        &[
            0.0001715,
            -0.00002270,
            0.00008273,
            -0.00001944,
            0.0001195,
            -0.00002808,
        ],
        &[
            0.00004242,
            -0.0000004435,
            0.0000001042,
            -0.00003199,
            0.000007518,
        ],
        &[0.001030, 0.00001907, 0.00002841, -0.000006676],
        &[0.0001563, -0.000006676, 0.000001569],
        &[0.001039, 0.00001684],
        &[0.0001568],
    ])
}

/// A17 (Ω = 0), order [b1, a1, c1, wf].
fn a17() -> Vec<Vec<f64>> {
    full(&[
        &[0.0001516, -0.00006283, -0.00009185, -0.00001905],
        &[0.001515, 0.00001759, -0.0000003405],
        &[0.001521, 0.00002506],
        &[0.00004143],
    ])
}

/// Compares every entry of the lower triangle; `loose` lists the (row, col) entries that are
/// small differences of large numbers, with their own tolerance.
fn compare_matrix(
    name: &str,
    helicopter: &Helicopter,
    rotor_speed: f64,
    printed: &[Vec<f64>],
    order: &[Coordinate],
    tolerance: f64,
    loose: &[((usize, usize), f64)],
) {
    let parameters = Parameters::of(helicopter).with_rotor_speed(rotor_speed);
    let reduced = solver::reduced_matrix(helicopter, &parameters).expect("reduced matrix");
    assert_eq!(reduced.order, order, "{name}: row order");
    let mut checked = 0;
    for i in 0..printed.len() {
        for j in 0..=i {
            let tol = loose
                .iter()
                .find(|((a, b), _)| (*a, *b) == (i, j) || (*b, *a) == (i, j))
                .map_or(tolerance, |(_, t)| *t);
            let error = relative_error(reduced.rows[i][j], printed[i][j]);
            assert!(
                error <= tol,
                "{name} ({}, {}) = {:e}, printed {:e}: error {:.3} % > {:.2} %",
                order[i],
                order[j],
                reduced.rows[i][j],
                printed[i][j],
                100.0 * error,
                100.0 * tol
            );
            assert!(
                (reduced.rows[i][j] - reduced.rows[j][i]).abs() <= 1e-18,
                "{name} is not symmetric at ({i}, {j})"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, printed.len() * (printed.len() + 1) / 2);
}

use Coordinate::{A0, A1, B1, C0, C1, Wf};
const A16_ORDER: [Coordinate; 6] = [B1, Wf, A0, A1, C0, C1];
const A17_ORDER: [Coordinate; 4] = [B1, A1, C1, Wf];

#[test]
fn a16_literal_preset() {
    // 19 entries within 1.5 % (PHYSICS.md §14: max 1.4 %); wf-a0 and wf-a1 depend on a small
    // difference of fuselage inertia terms and are 18 % off under the literal data.
    compare_matrix(
        "A16 (L)",
        &load(presets::TN3849),
        30.0,
        &a16(),
        &A16_ORDER,
        0.015,
        &[((1, 2), 0.20), ((1, 3), 0.20)],
    );
}

#[test]
fn a16_authors_preset() {
    // PHYSICS.md §14: 19 entries max 0.63 %; the two corrected entries 0.9 %.
    compare_matrix(
        "A16 (P)",
        &load(presets::TN3849_AUTHORS),
        30.0,
        &a16(),
        &A16_ORDER,
        0.0065,
        &[((1, 2), 0.01), ((1, 3), 0.01)],
    );
}

#[test]
fn a17_literal_preset() {
    // a1-wf (3.4e-7) nearly cancels: 23 % under L; the others ≤ 1.1 %.
    compare_matrix(
        "A17 (L)",
        &load(presets::TN3849),
        0.0,
        &a17(),
        &A17_ORDER,
        0.012,
        &[((1, 3), 0.25)],
    );
}

#[test]
fn a17_authors_preset() {
    // PHYSICS.md §14: all 10 entries within 0.79 %.
    compare_matrix(
        "A17 (P)",
        &load(presets::TN3849_AUTHORS),
        0.0,
        &a17(),
        &A17_ORDER,
        0.008,
        &[],
    );
}

/// PHYSICS.md §14, model L, rad/s; the paper's mode numbers 3–6 at Ω = 0.
const FREQUENCIES: [(f64, &[f64]); 3] = [
    (0.0, &[25.443, 25.815, 82.890, 161.918]),
    (20.0, &[20.348, 21.000, 55.066, 56.995, 84.952, 161.964]),
    (30.0, &[30.326, 31.493, 72.385, 80.445, 91.846, 162.033]),
];

#[test]
fn natural_frequencies_literal_preset() {
    let helicopter = load(presets::TN3849);
    for (rotor_speed, expected) in FREQUENCIES {
        let modes = modes_at(&helicopter, rotor_speed);
        let got = modes.frequencies();
        assert_eq!(got.len(), expected.len(), "Ω = {rotor_speed}: {got:?}");
        for (g, e) in got.iter().zip(expected) {
            assert!(
                relative_error(*g, *e) <= 1e-4,
                "Ω = {rotor_speed}: {g} vs {e}"
            );
        }
        let symmetry = modes
            .elastic
            .iter()
            .fold(String::new(), |s, m| s + &format!("{:?}", m.symmetry));
        let expected_symmetry = if rotor_speed == 0.0 { "SASA" } else { "SASASA" };
        assert_eq!(symmetry, expected_symmetry, "Ω = {rotor_speed}");
        let numbers: Vec<usize> = modes.elastic.iter().map(|m| m.number).collect();
        let first = if rotor_speed == 0.0 { 3 } else { 1 };
        assert_eq!(numbers, (first..=6).collect::<Vec<_>>());
    }
}

#[test]
fn authors_preset_frequencies_within_0_06_percent_of_literal() {
    let (literal, authors) = (load(presets::TN3849), load(presets::TN3849_AUTHORS));
    for (rotor_speed, _) in FREQUENCIES {
        let l = modes_at(&literal, rotor_speed).frequencies();
        let p = modes_at(&authors, rotor_speed).frequencies();
        for (a, b) in l.iter().zip(&p) {
            assert!(
                relative_error(*b, *a) < 6e-4,
                "Ω = {rotor_speed}: {b} vs {a}"
            );
        }
    }
}

/// Table II, [b0, b0bar, a0, c0, a1, c1, wf] per mode (b1 = 1 throughout); `None` is the
/// printed Ω = 20, mode 4 c1, which repeats the c0 entry (PHYSICS.md §15.12).
type Column = [Option<f64>; 7];

fn table_ii() -> Vec<(f64, Vec<Column>)> {
    fn col(values: [f64; 7]) -> Column {
        values.map(Some)
    }
    vec![
        (
            0.0,
            vec![
                col([-2.362, -0.6313, 2.652, 3.299, -182.1, -226.5, -0.1233]),
                col([86.36, -157.3, -144.2, 115.7, 2802.0, -2250.0, -1.212]),
                col([-0.02010, 0.1598, -1.224, -1.886, 1.043, 1.607, -0.1182]),
                col([0.02635, -1.736, -1.301, 1.174, 1.032, -0.9300, 4.266]),
            ],
        ),
        (
            20.0,
            vec![
                col([-3.925, -0.9383, 153.4, 187.5, 0.6192, 0.7558, -0.1227]),
                col([123.1, -225.3, -2183.0, 1782.0, -26.11, 21.31, -1.146]),
                col([-0.2716, -0.04228, -0.9310, -1.308, -21.40, -30.06, -0.1252]),
                [
                    Some(32.21),
                    Some(-56.51),
                    Some(-62.22),
                    Some(43.95),
                    Some(1060.0),
                    None,
                    Some(-2.282),
                ],
                col([-0.01219, 0.1701, -1.310, -2.028, 1.684, 2.608, -0.1171]),
                col([0.03148, -1.748, -1.330, 1.204, 1.148, -1.040, 4.273]),
            ],
        ),
        (
            30.0,
            vec![
                col([-1.552, -0.4512, 61.00, 77.30, 0.1760, 0.2225, -0.1239]),
                col([62.72, -113.6, -1123.0, 881.8, -15.41, 12.11, -1.312]),
                col([-0.07493, 0.09865, -1.369, -2.045, -4.654, -6.968, -0.1223]),
                col([35.59, -60.30, -69.86, 45.57, 1188.0, -776.4, -5.586]),
                col([0.009242, 0.2010, -1.425, -2.242, 3.734, 5.883, -0.1128]),
                col([0.04096, -1.775, -1.366, 1.266, 1.389, -1.274, 4.293]),
            ],
        ),
    ]
}

const TABLE_II_ROWS: [Coordinate; 7] = [
    Coordinate::B0,
    Coordinate::B0bar,
    Coordinate::A0,
    Coordinate::C0,
    Coordinate::A1,
    Coordinate::C1,
    Coordinate::Wf,
];

/// Checks Table II coefficient by coefficient. Every entry must be within `tolerance`
/// (relative), except those in `loose` — (Ω, mode number, coordinate, tolerance) — and the
/// shape scaled by its largest coefficient must agree within `shape_tolerance` of that
/// coefficient. Returns the number of entries compared.
fn compare_table_ii(
    helicopter: &Helicopter,
    tolerance: f64,
    loose: &[(f64, usize, Coordinate, f64)],
    shape_tolerance: f64,
) -> usize {
    let mut compared = 0;
    for (rotor_speed, columns) in table_ii() {
        let modes = modes_at(helicopter, rotor_speed);
        assert_eq!(modes.elastic.len(), columns.len());
        for (mode, printed) in modes.elastic.iter().zip(&columns) {
            assert_eq!(mode.normalized_by, Coordinate::B1);
            assert_eq!(mode.coefficients.get(Coordinate::B1), 1.0);
            let printed_max = printed
                .iter()
                .flatten()
                .fold(1.0_f64, |a, x| a.max(x.abs()));
            let ours_max = mode
                .coefficients
                .0
                .iter()
                .fold(0.0_f64, |a, x| a.max(x.abs()));
            for (coordinate, value) in TABLE_II_ROWS.iter().zip(printed) {
                let Some(value) = value else { continue };
                let ours = mode.coefficients.get(*coordinate);
                let tol = loose
                    .iter()
                    .find(|(w, n, c, _)| *w == rotor_speed && *n == mode.number && c == coordinate)
                    .map_or(tolerance, |l| l.3);
                let error = relative_error(ours, *value);
                assert!(
                    error <= tol,
                    "Table II Ω = {rotor_speed}, mode {}, {coordinate}: {ours:.5} vs {value}: \
                     {:.2} % > {:.1} %",
                    mode.number,
                    100.0 * error,
                    100.0 * tol
                );
                let shape_error = (ours / ours_max - value / printed_max).abs();
                assert!(
                    shape_error <= shape_tolerance,
                    "Table II shape Ω = {rotor_speed}, mode {}, {coordinate}: {shape_error:.2e}",
                    mode.number
                );
                compared += 1;
            }
        }
    }
    compared
}

#[test]
fn table_ii_authors_preset() {
    // PHYSICS.md §14: under P the median error is 0.24 %, with two known groups above 2 %:
    // Ω = 30 mode 4 (~2.6 %, b1 is 1/1188 of a1) and mode 6 a1, c1 (~4 %) and b0 (4.8 %).
    // The 4 % on mode 6 a1 is 1.2 % of that mode's largest coefficient: shape tolerance 1.5 %.
    let loose = [
        (30.0, 6, Coordinate::B0, 0.05),
        (30.0, 6, Coordinate::A1, 0.045),
        (30.0, 6, Coordinate::C1, 0.045),
    ];
    let compared = compare_table_ii(&load(presets::TN3849_AUTHORS), 0.03, &loose, 0.015);
    assert_eq!(
        compared, 111,
        "every printed coefficient but b1 and the duplicate"
    );
}

#[test]
fn table_ii_literal_preset() {
    // PHYSICS.md §16: about 8 % under L, except the entries that are small differences of
    // large numbers: the b0 of the engine mode 6 (≈ 0.03, 21 %) and of mode 5 at Ω = 30.
    let loose = [
        (0.0, 6, Coordinate::B0, 0.25),
        (20.0, 6, Coordinate::B0, 0.25),
        (30.0, 6, Coordinate::B0, 0.25),
        (30.0, 5, Coordinate::B0, 0.15),
    ];
    let compared = compare_table_ii(&load(presets::TN3849), 0.08, &loose, 0.02);
    assert_eq!(compared, 111);
}

#[test]
fn reduced_matrix_eigenvalues_are_inverse_squared_frequencies() {
    for preset in presets::ALL {
        let helicopter = load(preset);
        for rotor_speed in [0.0, 7.5, 30.0] {
            let parameters = Parameters::of(&helicopter).with_rotor_speed(rotor_speed);
            let reduced = solver::reduced_matrix(&helicopter, &parameters).expect("A13");
            let mut inverse: Vec<f64> = reduced
                .matrix()
                .symmetric_eigenvalues()
                .iter()
                .map(|x| 1.0 / x.sqrt())
                .collect();
            inverse.sort_by(f64::total_cmp);
            let direct = modes_at(&helicopter, rotor_speed).frequencies();
            assert_eq!(inverse.len(), direct.len());
            for (a, b) in inverse.iter().zip(&direct) {
                assert!(
                    relative_error(*a, *b) < 1e-10,
                    "Ω = {rotor_speed}: {a} vs {b}"
                );
            }
        }
    }
}
