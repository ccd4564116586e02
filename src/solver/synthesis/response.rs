//! The N-mode synthesis's forced response (PHYSICS.md §12 with its coordinates): by the direct
//! solve and by the modal sum over its modes; the two agree (tests/synthesis.rs).

use nalgebra::{Complex, DMatrix, DVector};

use super::{Synthesis, SynthesisMode, SynthesisModes};
use crate::model::FieldError;
use crate::solver::response::{
    Method, ModalFactor, ResponseCurve, ResponsePoint, ResponseSettings, check_inputs,
    station_point,
};
use crate::solver::{Condition, SolveError};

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
    /// then it is the direct solve [`Self::response`]. Each elastic mode's term is kept, as
    /// the paper model's curve keeps them.
    pub fn response_curve(
        &self,
        modes: &SynthesisModes,
        settings: &ResponseSettings,
        damping: f64,
        frequencies: &[f64],
    ) -> Result<ResponseCurve, SolveError> {
        check_inputs(settings, frequencies)?;
        check_damping(damping)?;
        let sum = self.modal_sum(modes, settings);
        let mut terms = Vec::with_capacity(frequencies.len() * modes.elastic.len());
        let points = frequencies
            .iter()
            .map(|&w| {
                station_point(
                    sum.rigid,
                    sum.factors.iter().copied(),
                    w,
                    damping,
                    &mut terms,
                )
            })
            .collect();
        let first = Condition::of(modes.rotor_speed).first_mode_number();
        Ok(ResponseCurve {
            settings: *settings,
            damping,
            points,
            mode_numbers: (first..first + modes.elastic.len()).collect(),
            terms,
        })
    }

    /// The forced motion at `frequency` by the same modal sum: every coordinate's complex
    /// amplitude, the response at the station and each elastic mode's share of the motion.
    pub fn forced_motion(
        &self,
        modes: &SynthesisModes,
        settings: &ResponseSettings,
        damping: f64,
        frequency: f64,
    ) -> Result<SynthesisForcedMotion, SolveError> {
        check_inputs(settings, &[frequency])?;
        check_damping(damping)?;
        let sum = self.modal_sum(modes, settings);
        let n = self.layout.count();
        let mut coordinates = vec![Complex::new(0.0, 0.0); n];
        // Only the full method has rigid terms, and it refuses ω = 0.
        for (mode, share) in &sum.rigid_shares {
            for (z, x) in coordinates.iter_mut().zip(&mode.coefficients) {
                *z += share * *x / (frequency * frequency);
            }
        }
        let factors: Vec<Complex<f64>> = sum
            .factors
            .iter()
            .map(|f| f.factor(frequency, damping))
            .collect();
        for (mode, factor) in modes.elastic.iter().zip(&factors) {
            for (z, x) in coordinates.iter_mut().zip(&mode.coefficients) {
                *z += factor * *x;
            }
        }
        // Each mode's modal amplitude η_r is its factor (unit generalized masses).
        let energies: Vec<f64> = factors.iter().map(Complex::norm_sqr).collect();
        let total: f64 = energies.iter().sum();
        let first = Condition::of(modes.rotor_speed).first_mode_number();
        let mut shares: Vec<(usize, f64)> = energies
            .iter()
            .enumerate()
            .map(|(i, e)| (first + i, if total > 0.0 { e / total } else { 0.0 }))
            .collect();
        shares.sort_by(|a, b| b.1.total_cmp(&a.1));
        let station = station_point(
            sum.rigid,
            sum.factors.iter().copied(),
            frequency,
            damping,
            &mut Vec::new(),
        );
        Ok(SynthesisForcedMotion {
            coordinates,
            station,
            shares,
        })
    }

    /// Each elastic mode's constants and the rigid modes' terms for `settings`' hub forces
    /// and station (unit generalized masses: the modes are M-orthonormal).
    fn modal_sum<'a>(&self, modes: &'a SynthesisModes, settings: &ResponseSettings) -> Sum<'a> {
        let forces = settings.case.hub_forces(settings.hub_forces);
        let (front, rear) = (self.station_row(0.0), self.station_row(1.0));
        let station = self.station_row(settings.station);
        let modal_force = |mode: &SynthesisMode| {
            let q = DVector::from_column_slice(&mode.coefficients);
            (
                forces.front.complex() * front.dot(&q) + forces.rear.complex() * rear.dot(&q),
                station.dot(&q),
            )
        };
        let factors = modes
            .elastic
            .iter()
            .map(|mode| {
                let (force, deflection) = modal_force(mode);
                ModalFactor {
                    force: force / mode.frequency.powi(2),
                    deflection,
                    natural: mode.frequency,
                }
            })
            .collect();
        let rigid_shares: Vec<(&SynthesisMode, Complex<f64>)> = match settings.method {
            Method::Paper => Vec::new(),
            // Each rigid mode adds −φ(A) φ(C) / ω².
            Method::Full => modes
                .rigid_body
                .iter()
                .map(|mode| (mode, -modal_force(mode).0))
                .collect(),
        };
        let rigid = modes
            .rigid_body
            .iter()
            .zip(&rigid_shares)
            .map(|(mode, (_, share))| share * modal_force(mode).1)
            .sum();
        Sum {
            factors,
            rigid,
            rigid_shares,
        }
    }
}

/// A modal sum of the synthesis.
struct Sum<'a> {
    factors: Vec<ModalFactor>,
    /// −Σ φ(A)φ(C) of the rigid modes (0 in the paper's method).
    rigid: Complex<f64>,
    /// Each rigid mode with its −φ(A).
    rigid_shares: Vec<(&'a SynthesisMode, Complex<f64>)>,
}

/// The N-mode model's forced motion at one frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct SynthesisForcedMotion {
    /// Every coordinate's complex amplitude q (in the synthesis's layout): the motion is
    /// Re[q e^{iωt}].
    pub coordinates: Vec<Complex<f64>>,
    /// The response at the settings' station.
    pub station: ResponsePoint,
    /// (mode number, share |η_r|² over the sum), the largest first.
    pub shares: Vec<(usize, f64)>,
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
