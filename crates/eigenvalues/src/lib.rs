//! The eigenvalues alone of small symmetric problems: the design map's many solves (two a
//! cell) and the N-mode sweeps. A crate of its own so that the web bundle, built for size
//! (opt-level "z"), compiles these few kernels for speed (Cargo.toml's
//! `[profile.wasm-release.package.tandem-eigenvalues]`): the map is most of its time here.
//!
//! Householder reduction to tridiagonal form (tred2 of Numerical Recipes without its
//! eigenvector branch), then the implicit QL method with shifts (EISPACK tql2, after the
//! public-domain JAMA version), on plain slices. Tandem's `solver::eigen` solves the
//! eigenvectors with the same [`ql`], and `tests/identities.rs` checks both against nalgebra.

// The index loops follow the published algorithm line by line, which keeps it checkable; for
// the same reason `ql` is over 80 lines.
#![allow(clippy::needless_range_loop)]

use std::fmt;

/// QL iterations allowed per eigenvalue before giving up (EISPACK uses 30; two or three are
/// typical).
pub const MAX_ITERATIONS_PER_VALUE: usize = 60;

/// Why an eigenvalue problem was not solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Error {
    /// The matrix is not n×n.
    WrongSize,
    /// The matrix holds NaN or infinity (the QL iteration would not converge).
    NonFinite,
    /// The QL iteration did not converge within its cap.
    NoConvergence,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::WrongSize => "the matrix of the eigenproblem has the wrong size",
            Self::NonFinite => "the matrix of the eigenproblem has a non-finite entry",
            Self::NoConvergence => "the eigenvalue iteration did not converge",
        })
    }
}

impl std::error::Error for Error {}

/// The eigenvalues (ascending) of K x = λ M x for a diagonal K ≥ 0 (`stiffness`, n values)
/// and M = L Lᵀ given by L⁻¹ (`inverse_factor`, n×n row-major, lower triangular): those of
/// the standard form L⁻¹ K L⁻ᵀ, whose (i, j) entry is Σ_{m ≤ min(i, j)} L⁻¹ᵢₘ kₘ L⁻¹ⱼₘ.
pub fn generalized_eigenvalues_diagonal(
    stiffness: &[f64],
    inverse_factor: &[f64],
) -> Result<Vec<f64>, Error> {
    let n = stiffness.len();
    if inverse_factor.len() != n * n {
        return Err(Error::WrongSize);
    }
    if stiffness.iter().any(|k| !k.is_finite() || *k < 0.0) {
        return Err(Error::NonFinite);
    }
    let l = inverse_factor;
    let mut a = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..=i {
            let mut sum = 0.0;
            for m in 0..=j {
                sum += l[i * n + m] * stiffness[m] * l[j * n + m];
            }
            a[i * n + j] = sum;
            a[j * n + i] = sum;
        }
    }
    symmetric_eigenvalues_of(&mut a, n)
}

/// The eigenvalues of the symmetric n×n matrix `a` (row-major, both triangles given; it is
/// overwritten), ascending: Householder reduction to tridiagonal form without accumulating the
/// transformations (tred2 of Numerical Recipes with its eigenvector branch left out), then the
/// implicit QL ([`ql`]) with its iteration cap. No allocation but the result.
pub fn symmetric_eigenvalues_of(a: &mut [f64], n: usize) -> Result<Vec<f64>, Error> {
    if a.len() != n * n {
        return Err(Error::WrongSize);
    }
    if a.iter().any(|x| !x.is_finite()) {
        return Err(Error::NonFinite);
    }
    // Scaled to a largest entry of 1, as in `eigen_rows`.
    let largest = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let scale = if largest > 0.0 { largest } else { 1.0 };
    let inverse_scale = 1.0 / scale;
    for x in a.iter_mut() {
        *x *= inverse_scale;
    }
    let mut d = vec![0.0; n];
    let mut e = vec![0.0; n];
    reduce_to_tridiagonal(a, n, &mut e);
    for (i, x) in d.iter_mut().enumerate() {
        *x = a[i * n + i];
    }
    ql(&mut d, &mut e, |_, _, _| {})?;
    for x in &mut d {
        *x *= scale;
    }
    d.sort_by(f64::total_cmp);
    Ok(d)
}

/// Householder reduction of the row-major symmetric `a` (n×n): on return its diagonal is the
/// tridiagonal's and `e[1..]` the subdiagonal (e[0] = 0).
pub fn reduce_to_tridiagonal(a: &mut [f64], n: usize, e: &mut [f64]) {
    reduce_keeping_reflections(a, n, e, None);
}

/// [`reduce_to_tridiagonal`], keeping each reflection (for eigenvectors taken back through
/// them): row i's columns 0..i hold the vector u_i of the reflection I − u_i u_iᵀ / h_i
/// applied at step i, and `h_of[i]` its h_i (0 where none was), if asked for.
pub fn reduce_keeping_reflections(
    a: &mut [f64],
    n: usize,
    e: &mut [f64],
    mut h_of: Option<&mut [f64]>,
) {
    for i in (1..n).rev() {
        let l = i - 1;
        let row = i * n;
        let scale: f64 = a[row..=row + l].iter().map(|x| x.abs()).sum();
        if l == 0 || scale == 0.0 {
            e[i] = a[row + l];
            if let Some(h_of) = h_of.as_deref_mut() {
                h_of[i] = 0.0;
            }
            continue;
        }
        let mut h = 0.0;
        for x in &mut a[row..=row + l] {
            *x /= scale;
            h += *x * *x;
        }
        let f = a[row + l];
        let g = if f >= 0.0 { -h.sqrt() } else { h.sqrt() };
        e[i] = scale * g;
        h -= f * g;
        a[row + l] = f - g;
        if let Some(h_of) = h_of.as_deref_mut() {
            h_of[i] = h;
        }
        // p = A u / h over the leading block from its lower triangle, row by row: row j's
        // dot with u, and its entries times u_j added to the p_k of the columns before
        // (both along contiguous rows, four sums at a time).
        let u: Vec<f64> = a[row..=row + l].to_vec();
        e[..=l].fill(0.0);
        for j in 0..=l {
            let row_j = &a[j * n..j * n + j];
            let uj = u[j];
            for (p, x) in e[..j].iter_mut().zip(row_j) {
                *p += x * uj;
            }
            e[j] += dot(row_j, &u[..j]) + a[j * n + j] * uj;
        }
        let mut f = 0.0;
        for j in 0..=l {
            e[j] /= h;
            f += e[j] * u[j];
        }
        let hh = f / (h + h);
        for j in 0..=l {
            e[j] -= hh * u[j];
        }
        // A −= u qᵀ + q uᵀ on the lower triangle, q = p − (pᵀu / 2h) u.
        for j in 0..=l {
            let (f, g) = (u[j], e[j]);
            let row_j = &mut a[j * n..=j * n + j];
            for ((x, q), w) in row_j.iter_mut().zip(&e[..=j]).zip(&u[..=j]) {
                *x -= f * q + g * w;
            }
        }
    }
    if let Some(first) = e.first_mut() {
        *first = 0.0;
    }
}

/// Σ x_k y_k in four interleaved sums (a dependent chain of additions would wait on each).
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let mut sums = [0.0; 4];
    let (xs, ys) = (x.chunks_exact(4), y.chunks_exact(4));
    let tail: f64 = (xs.remainder().iter().zip(ys.remainder()))
        .map(|(a, b)| a * b)
        .sum();
    for (a, b) in xs.zip(ys) {
        for k in 0..4 {
            sums[k] += a[k] * b[k];
        }
    }
    (sums[0] + sums[1]) + (sums[2] + sums[3]) + tail
}

/// Implicit QL with shifts on the tridiagonal (d, e[1..]), d and e of one length:
/// `rotate(i, c, s)` is told each plane rotation of rows i and i + 1, to accumulate
/// eigenvectors (or not).
pub fn ql(
    d: &mut [f64],
    e: &mut [f64],
    mut rotate: impl FnMut(usize, f64, f64),
) -> Result<(), Error> {
    let n = d.len().min(e.len());
    if n == 0 {
        return Ok(());
    }
    for i in 1..n {
        e[i - 1] = e[i];
    }
    e[n - 1] = 0.0;
    let mut f = 0.0;
    let mut tst1 = 0.0_f64;
    for l in 0..n {
        tst1 = tst1.max(d[l].abs() + e[l].abs());
        // e[n-1] = 0 stops the search at the end.
        let mut m = l;
        while m < n - 1 && e[m].abs() > f64::EPSILON * tst1 {
            m += 1;
        }
        if m > l {
            let mut iterations = 0;
            loop {
                iterations += 1;
                if iterations > MAX_ITERATIONS_PER_VALUE {
                    return Err(Error::NoConvergence);
                }
                // Shift from the leading 2×2.
                let g = d[l];
                let mut p = (d[l + 1] - g) / (2.0 * e[l]);
                // |p| is huge only for a vanishing e[l]: avoid p² overflowing there.
                let mut r = if p.abs() < 1e100 {
                    (p * p + 1.0).sqrt()
                } else {
                    p.abs()
                };
                if p < 0.0 {
                    r = -r;
                }
                d[l] = e[l] / (p + r);
                d[l + 1] = e[l] * (p + r);
                let dl1 = d[l + 1];
                let mut h = g - d[l];
                for x in &mut d[l + 2..n] {
                    *x -= h;
                }
                f += h;
                // Implicit QL transformation.
                p = d[m];
                let (mut c, mut c2, mut c3) = (1.0, 1.0, 1.0);
                let el1 = e[l + 1];
                let (mut s, mut s2) = (0.0, 0.0);
                for i in (l..m).rev() {
                    c3 = c2;
                    c2 = c;
                    s2 = s;
                    let g = c * e[i];
                    h = c * p;
                    r = (p * p + e[i] * e[i]).sqrt();
                    e[i + 1] = s * r;
                    let inverse = 1.0 / r;
                    s = e[i] * inverse;
                    c = p * inverse;
                    p = c * d[i] - s * g;
                    d[i + 1] = h + s * (c * g + s * d[i]);
                    rotate(i, c, s);
                }
                p = -s * s2 * c3 * el1 * e[l] / dl1;
                e[l] = s * p;
                d[l] = c * p;
                if e[l].abs() <= f64::EPSILON * tst1 {
                    break;
                }
            }
        }
        d[l] += f;
        e[l] = 0.0;
    }
    Ok(())
}
