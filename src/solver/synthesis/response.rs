//! The N-mode synthesis's forced response (PHYSICS.md §12 with its coordinates): by the direct
//! solve and by the modal sum over its modes; the two agree (tests/synthesis.rs).

use nalgebra::{Complex, DMatrix, DVector};

use super::{Synthesis, SynthesisMode, SynthesisModes};
use crate::model::FieldError;
use crate::solver::SolveError;
use crate::solver::response::{Method, ResponsePoint, ResponseSettings, check_inputs};

impl Synthesis {
    /// The response at fuselage station s/l to the hub forces of `case` at forcing frequency
    /// ω, by the direct solve c_s [K(1 + ig) − ω²M]⁻¹ f (rigid-body motion included, as the
    /// full method): X − iY. PHYSICS.md §12 with the synthesis's coordinates.
    pub fn response(
        &self,
        settings: &ResponseSettings,
        rotor_speed: f64,
        damping: f64,
        frequency: f64,
    ) -> Result<ResponsePoint, SolveError> {
        // The direct solve includes the rigid-body motion, as the full method does.
        let full = ResponseSettings {
            method: Method::Full,
            ..*settings
        };
        check_inputs(&full, &[frequency])?;
        check_damping(damping)?;
        let forces = settings.case.hub_forces(settings.hub_forces);
        let (front, rear) = (self.station_row(0.0), self.station_row(1.0));
        let force: DVector<Complex<f64>> =
            front.map(|x| x * forces.front.complex()) + rear.map(|x| x * forces.rear.complex());
        let w2 = rotor_speed * rotor_speed;
        let n = self.layout.count();
        let dynamic = DMatrix::from_fn(n, n, |i, j| {
            let k = if i == j {
                let k = self.at_rest[i] + w2 * self.per_omega_squared[i];
                Complex::new(k, k * damping)
            } else {
                Complex::new(0.0, 0.0)
            };
            k - Complex::new(frequency * frequency * self.mass[(i, j)], 0.0)
        });
        let solution = dynamic
            .lu()
            .solve(&force)
            .ok_or(SolveError::Singular("dynamic stiffness K(1 + ig) − ω²M"))?;
        let z = self
            .station_row(settings.station)
            .map(Complex::from)
            .dot(&solution);
        Ok(ResponsePoint::of(frequency, z))
    }

    /// The response at fuselage station s/l by the modal sum over `modes` (this synthesis's,
    /// at its rotor speed): Σ φ_r(C) φ_rᵀ f / (ω_r²(1 + ig) − ω²), over the elastic modes
    /// ([`Method::Paper`]) or all, the zero-frequency ones with ω_r = 0 ([`Method::Full`]):
    /// then it is the direct solve [`Self::response`].
    pub fn response_curve(
        &self,
        modes: &SynthesisModes,
        settings: &ResponseSettings,
        damping: f64,
        frequencies: &[f64],
    ) -> Result<Vec<ResponsePoint>, SolveError> {
        check_inputs(settings, frequencies)?;
        check_damping(damping)?;
        let forces = settings.case.hub_forces(settings.hub_forces);
        let (front, rear) = (self.station_row(0.0), self.station_row(1.0));
        let station = self.station_row(settings.station);
        let rigid: &[SynthesisMode] = match settings.method {
            Method::Paper => &[],
            Method::Full => &modes.rigid_body,
        };
        // Each mode's φᵀf φ(C) and ω_r².
        let terms: Vec<(Complex<f64>, f64)> = rigid
            .iter()
            .chain(&modes.elastic)
            .map(|mode| {
                let q = DVector::from_column_slice(&mode.coefficients);
                let force =
                    forces.front.complex() * front.dot(&q) + forces.rear.complex() * rear.dot(&q);
                (force * station.dot(&q), mode.frequency.powi(2))
            })
            .collect();
        Ok(frequencies
            .iter()
            .map(|&w| {
                let z = terms
                    .iter()
                    .map(|&(numerator, w2)| numerator / Complex::new(w2 - w * w, w2 * damping))
                    .sum();
                ResponsePoint::of(w, z)
            })
            .collect())
    }
}

/// `Err` naming g_h unless it is finite.
fn check_damping(damping: f64) -> Result<(), SolveError> {
    if damping.is_finite() {
        Ok(())
    } else {
        Err(SolveError::Parameter(FieldError {
            field: "structural_damping".into(),
            message: format!("must be a finite number, got {damping}"),
        }))
    }
}
