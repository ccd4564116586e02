//! The paper's reduced matrix (A1–A15, physics.md §10): the rigid set eliminated through its
//! stiffness-free inertia equation, symmetrized by √ε.

use nalgebra::DMatrix;
use serde::Serialize;

use super::{Coordinate, Parameters, SolveError, stiffness_diagonal};
use crate::model::Helicopter;

/// S = ε^(-1/2) (δ − βᵀ α⁻¹ β) ε^(-1/2); its eigenvalues are 1/ω² of the elastic modes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReducedMatrix {
    /// Row (and column) coordinates in the order the paper prints: A16 at Ω > 0, A17 at Ω = 0.
    pub order: Vec<Coordinate>,
    /// The symmetric matrix S, s²/rad² (the paper prints S − I/ω²).
    pub rows: Vec<Vec<f64>>,
}

impl ReducedMatrix {
    /// S as an nalgebra matrix.
    pub fn matrix(&self) -> DMatrix<f64> {
        let n = self.order.len();
        DMatrix::from_fn(n, n, |i, j| self.rows[i][j])
    }
}

/// The printed orders: A16 `[b1, wf, a0, a1, c0, c1]`; A17 `[b1, a1, c1, wf]`.
const WITH_FLAPPING: [Coordinate; 6] = [
    Coordinate::B1,
    Coordinate::Wf,
    Coordinate::A0,
    Coordinate::A1,
    Coordinate::C0,
    Coordinate::C1,
];
const WITHOUT_FLAPPING: [Coordinate; 4] = [
    Coordinate::B1,
    Coordinate::A1,
    Coordinate::C1,
    Coordinate::Wf,
];

/// Builds A13 for any rotor speed.
pub fn reduced_matrix(
    helicopter: &Helicopter,
    parameters: &Parameters,
) -> Result<ReducedMatrix, SolveError> {
    parameters.validate().map_err(SolveError::Parameter)?;
    let stiffness = stiffness_diagonal(helicopter, parameters);
    let m = &helicopter.mass.matrix;
    let rigid: Vec<usize> = Coordinate::ALL
        .iter()
        .map(|c| c.index())
        .filter(|&i| stiffness[i] == 0.0)
        .collect();
    let flapping_stiff = stiffness[Coordinate::A0.index()] > 0.0;
    let order: Vec<Coordinate> = if flapping_stiff {
        WITH_FLAPPING.to_vec()
    } else {
        WITHOUT_FLAPPING.to_vec()
    };
    let elastic: Vec<usize> = order.iter().map(|c| c.index()).collect();

    let alpha = DMatrix::from_fn(rigid.len(), rigid.len(), |i, j| m[(rigid[i], rigid[j])]);
    let beta = DMatrix::from_fn(rigid.len(), elastic.len(), |i, j| m[(rigid[i], elastic[j])]);
    let delta = DMatrix::from_fn(elastic.len(), elastic.len(), |i, j| {
        m[(elastic[i], elastic[j])]
    });
    let alpha = alpha
        .cholesky()
        .ok_or(SolveError::NotPositiveDefinite("rigid-body mass block α"))?;
    let condensed = &delta - beta.transpose() * alpha.solve(&beta);
    let scale: Vec<f64> = elastic
        .iter()
        .map(|&i| stiffness[i].sqrt().recip())
        .collect();
    let rows = (0..elastic.len())
        .map(|i| {
            (0..elastic.len())
                .map(|j| scale[i] * condensed[(i, j)] * scale[j])
                .collect()
        })
        .collect();
    Ok(ReducedMatrix { order, rows })
}
