//! The generalized symmetric eigenproblem K q = ω² M q, for any small fixed size.
//!
//! M = L Lᵀ (Cholesky); the standard problem (L⁻¹ K L⁻ᵀ) v = λ v is solved by nalgebra's
//! symmetric QR with an iteration cap, and q = L⁻ᵀ v. The q are M-orthonormal.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, DimDiff, DimSub, OMatrix, OVector, SymmetricEigen, U1};

use super::SolveError;

/// Most QR sweeps allowed; an 8×8 problem needs a few dozen.
const MAX_ITERATIONS: usize = 1000;

/// A symmetric positive-definite matrix with its Cholesky factor inverted once, so that each
/// eigen solve costs two small matrix products and the symmetric QR.
#[derive(Debug, Clone)]
pub struct Factored<D: Dim>
where
    DefaultAllocator: Allocator<D, D>,
{
    /// The matrix itself.
    pub matrix: OMatrix<f64, D, D>,
    /// L⁻¹, where matrix = L Lᵀ.
    pub inverse_factor: OMatrix<f64, D, D>,
}

impl<D: Dim> Factored<D>
where
    DefaultAllocator: Allocator<D, D>,
{
    /// `None` unless the matrix is finite and positive definite.
    pub fn new(matrix: OMatrix<f64, D, D>) -> Option<Self> {
        if matrix.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let cholesky = matrix.clone().cholesky()?;
        let (rows, cols) = matrix.shape_generic();
        let identity = OMatrix::<f64, D, D>::identity_generic(rows, cols);
        let inverse_factor = cholesky.l().solve_lower_triangular(&identity)?;
        Some(Self {
            matrix,
            inverse_factor,
        })
    }
}

/// Eigenvalues ω² in ascending order with their M-orthonormal eigenvectors as columns.
#[derive(Debug, Clone)]
pub struct Eigen<D: Dim>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    pub values: OVector<f64, D>,
    pub vectors: OMatrix<f64, D, D>,
}

/// Solves K q = λ M q for a symmetric K and a factored M.
pub fn generalized_eigen<D>(
    stiffness: &OMatrix<f64, D, D>,
    mass: &Factored<D>,
) -> Result<Eigen<D>, SolveError>
where
    D: DimSub<U1>,
    DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<DimDiff<D, U1>>,
{
    // NaN can make the QR loop without converging: refuse it before starting.
    if stiffness.iter().any(|x| !x.is_finite()) {
        return Err(SolveError::NonFinite("stiffness matrix K"));
    }
    let l_inv = &mass.inverse_factor;
    let standard = l_inv * stiffness * l_inv.transpose();
    let standard = (&standard + standard.transpose()) * 0.5;
    let eigen = SymmetricEigen::try_new(standard, f64::EPSILON, MAX_ITERATIONS)
        .ok_or(SolveError::NoConvergence)?;

    let n = eigen.eigenvalues.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));

    let mut values = eigen.eigenvalues.clone();
    let mut standard_vectors = eigen.eigenvectors.clone();
    for (target, &source) in order.iter().enumerate() {
        values[target] = eigen.eigenvalues[source];
        standard_vectors.set_column(target, &eigen.eigenvectors.column(source));
    }
    let vectors = l_inv.tr_mul(&standard_vectors);
    Ok(Eigen { values, vectors })
}
