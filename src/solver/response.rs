//! Forced response to a unit harmonic force (PHYSICS.md §12, the paper's eqs. 12–28).
//!
//! The response at a fuselage station to a force F0 e^{iωt} is φ(t) = Re[(X − iY) e^{iωt}]:
//! X is the in-phase and Y the out-of-phase component. Structural damping g multiplies the
//! whole of K, which makes the modal sum exact.

use nalgebra::{Complex, SMatrix, SVector};
use serde::{Deserialize, Serialize};

use super::modes::Modes;
use super::{DOF, SolveError, stiffness_diagonal};
use crate::model::FieldError;
use crate::solver::Helicopter;

/// Where the unit force acts (each case has unit total magnitude).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum LoadCase {
    /// At the front hub.
    I,
    /// At the rear hub.
    II,
    /// Half at each hub, in phase.
    III,
    /// Half at each hub, opposite: a pure pitching moment.
    IV,
}

impl LoadCase {
    /// All four cases.
    pub const ALL: [Self; 4] = [Self::I, Self::II, Self::III, Self::IV];

    /// The roman numeral.
    pub const fn name(self) -> &'static str {
        match self {
            Self::I => "I",
            Self::II => "II",
            Self::III => "III",
            Self::IV => "IV",
        }
    }

    /// What the case means.
    pub const fn description(self) -> &'static str {
        match self {
            Self::I => "unit force at the front hub",
            Self::II => "unit force at the rear hub",
            Self::III => "half at each hub, in phase",
            Self::IV => "half at each hub, opposite (pitching moment)",
        }
    }

    /// The generalized force vector f (the hubs' deflection rows, PHYSICS.md §12).
    pub fn force(self, helicopter: &Helicopter) -> SVector<f64, DOF> {
        let front = hub_row(helicopter.fuselage.mode_front, 0.0);
        let rear = hub_row(helicopter.fuselage.mode_rear, 1.0);
        match self {
            Self::I => front,
            Self::II => rear,
            Self::III => (front + rear) * 0.5,
            Self::IV => (front - rear) * 0.5,
        }
    }
}

/// The deflection row [1, s/l, 0, 0, y1(s), 0, 0, 0] of a fuselage point.
fn hub_row(mode: f64, s_over_l: f64) -> SVector<f64, DOF> {
    let mut c = SVector::zeros();
    c[0] = 1.0;
    c[1] = s_over_l;
    c[4] = mode;
    c
}

/// The deflection row of fuselage station s/l (y1 interpolated linearly, PHYSICS.md §3).
pub fn station_row(helicopter: &Helicopter, s_over_l: f64) -> SVector<f64, DOF> {
    hub_row(helicopter.fuselage.mode_at(s_over_l), s_over_l)
}

/// Which modes the response sums.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// The paper's: the elastic modes only (eqs. 22–28).
    Paper,
    /// All 8 modes, the rigid-body motion of the free helicopter included; equals the direct
    /// solve (K(1 + ig) − ω²M)⁻¹ f.
    Full,
}

/// The response at one forcing frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ResponsePoint {
    /// Forcing frequency ω, rad/s.
    pub frequency: f64,
    /// X, in/lb.
    pub in_phase: f64,
    /// Y, in/lb.
    pub out_of_phase: f64,
    /// |φ| = √(X² + Y²), in/lb.
    pub amplitude: f64,
}

/// One elastic mode's share of one point: the paper's P_r, Q_r and their products with the
/// mode's deflection at the station (which sum to X and Y).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModalTerm {
    /// P_r (eq. 25), in.
    pub p: f64,
    /// Q_r (eq. 26), in.
    pub q: f64,
    /// P_r φ_r(C): this mode's part of X.
    pub in_phase: f64,
    /// Q_r φ_r(C): this mode's part of Y.
    pub out_of_phase: f64,
}

impl ModalTerm {
    /// Magnitude of this mode's contribution at the station.
    pub fn amplitude(&self) -> f64 {
        self.in_phase.hypot(self.out_of_phase)
    }
}

/// What the response is computed for, besides the modes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ResponseSettings {
    /// Load case.
    pub case: LoadCase,
    /// Response station s/l (0 = front hub, the paper's cockpit; extrapolates past the ends).
    pub station: f64,
    /// Modal sum over the elastic modes or over all.
    pub method: Method,
}

impl ResponseSettings {
    /// The paper's: case I, cockpit at the front hub, elastic modes.
    pub const PAPER: Self = Self {
        case: LoadCase::I,
        station: 0.0,
        method: Method::Paper,
    };
}

/// A response curve: points and, per point, each elastic mode's term.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponseCurve {
    /// What it was computed for.
    pub settings: ResponseSettings,
    /// Structural damping g used.
    pub damping: f64,
    /// The points, in the order of the requested frequencies.
    pub points: Vec<ResponsePoint>,
    /// The paper's numbers of the elastic modes, in the order of `terms`' rows.
    pub mode_numbers: Vec<usize>,
    /// `terms[i * modes + r]`: mode r's term at point i.
    #[serde(skip)]
    pub terms: Vec<ModalTerm>,
}

impl ResponseCurve {
    /// The elastic modes' terms at point `i` (empty if out of range).
    pub fn terms_at(&self, i: usize) -> &[ModalTerm] {
        let n = self.mode_numbers.len();
        self.terms.get(i * n..(i + 1) * n).unwrap_or(&[])
    }
}

/// The per-mode constants of a modal sum: modal force factor A_r/F0, deflection at the
/// station φ_r(C) and ω_r; plus the rigid modes' −φ(A)φ(C) for the full method.
struct ModalSum {
    elastic: Vec<(f64, f64, f64)>,
    rigid: f64,
}

impl ModalSum {
    fn new(helicopter: &Helicopter, modes: &Modes, settings: &ResponseSettings) -> Self {
        let force = settings.case.force(helicopter);
        let station = station_row(helicopter, settings.station);
        let elastic = modes
            .elastic
            .iter()
            .map(|mode| {
                let q = mode.vector();
                let a = force.dot(&q) / (mode.frequency.powi(2) * mode.generalized_mass);
                (a, station.dot(&q), mode.frequency)
            })
            .collect();
        let rigid = match settings.method {
            Method::Paper => 0.0,
            // Each rigid mode (unit generalized mass) adds −φ(A) φ(C) / ω².
            Method::Full => modes
                .rigid_body
                .iter()
                .map(|r| {
                    let q = SVector::<f64, DOF>::from(r.0);
                    -force.dot(&q) * station.dot(&q)
                })
                .sum(),
        };
        Self { elastic, rigid }
    }

    fn point(&self, frequency: f64, damping: f64, terms: &mut Vec<ModalTerm>) -> ResponsePoint {
        let (mut x, mut y) = (0.0, 0.0);
        for &(a, deflection, natural) in &self.elastic {
            let detuning = 1.0 - (frequency / natural).powi(2);
            let denominator = detuning * detuning + damping * damping;
            let (p, q) = if denominator > 0.0 {
                (a * detuning / denominator, a * damping / denominator)
            } else {
                // Undamped and exactly at resonance: the in-phase part vanishes, the
                // out-of-phase part is unbounded.
                (0.0, a.signum() * f64::INFINITY)
            };
            let term = ModalTerm {
                p,
                q,
                in_phase: p * deflection,
                out_of_phase: q * deflection,
            };
            x += term.in_phase;
            y += term.out_of_phase;
            terms.push(term);
        }
        if self.rigid != 0.0 {
            x += self.rigid / (frequency * frequency);
        }
        ResponsePoint {
            frequency,
            in_phase: x,
            out_of_phase: y,
            amplitude: x.hypot(y),
        }
    }
}

fn check_inputs(settings: &ResponseSettings, frequencies: &[f64]) -> Result<(), SolveError> {
    let bad = |field: &str, message: String| {
        Err(SolveError::Parameter(FieldError {
            field: field.into(),
            message,
        }))
    };
    if !settings.station.is_finite() {
        return bad(
            "station",
            format!("must be a finite number, got {}", settings.station),
        );
    }
    for &w in frequencies {
        if !w.is_finite() || w < 0.0 {
            return bad("forcing_frequency", format!("must be >= 0, got {w}"));
        }
        if w == 0.0 && settings.method == Method::Full {
            return bad(
                "forcing_frequency",
                "must be > 0 when the rigid-body modes are included (a free body under a \
                 static force has no steady response), got 0"
                    .into(),
            );
        }
    }
    Ok(())
}

/// The response at each of `frequencies` for modes already solved (their parameters give g).
pub fn response_curve(
    helicopter: &Helicopter,
    modes: &Modes,
    settings: &ResponseSettings,
    frequencies: &[f64],
) -> Result<ResponseCurve, SolveError> {
    check_inputs(settings, frequencies)?;
    let damping = modes.parameters.structural_damping;
    let sum = ModalSum::new(helicopter, modes, settings);
    let mut terms = Vec::with_capacity(frequencies.len() * modes.elastic.len());
    let points = frequencies
        .iter()
        .map(|&w| sum.point(w, damping, &mut terms))
        .collect();
    Ok(ResponseCurve {
        settings: *settings,
        damping,
        points,
        mode_numbers: modes.elastic.iter().map(|m| m.number).collect(),
        terms,
    })
}

/// The response at one frequency without its modal terms (no allocation for the terms).
pub fn response_at(
    helicopter: &Helicopter,
    modes: &Modes,
    settings: &ResponseSettings,
    frequency: f64,
) -> Result<ResponsePoint, SolveError> {
    check_inputs(settings, &[frequency])?;
    let sum = ModalSum::new(helicopter, modes, settings);
    let mut terms = Vec::new();
    Ok(sum.point(frequency, modes.parameters.structural_damping, &mut terms))
}

/// The cross-check: z = c_s (K(1 + ig) − ω²M)⁻¹ f by complex LU, X = Re z, Y = −Im z.
/// Includes the rigid-body motion, so it equals [`Method::Full`].
pub fn direct_response(
    helicopter: &Helicopter,
    parameters: &super::Parameters,
    case: LoadCase,
    station: f64,
    frequency: f64,
) -> Result<ResponsePoint, SolveError> {
    parameters.validate().map_err(SolveError::Parameter)?;
    let settings = ResponseSettings {
        case,
        station,
        method: Method::Full,
    };
    check_inputs(&settings, &[frequency])?;
    let k = stiffness_diagonal(helicopter, parameters);
    let g = parameters.structural_damping;
    let w2 = frequency * frequency;
    let dynamic = SMatrix::<Complex<f64>, DOF, DOF>::from_fn(|i, j| {
        let stiffness = if i == j {
            Complex::new(k[i], k[i] * g)
        } else {
            Complex::new(0.0, 0.0)
        };
        stiffness - Complex::new(w2 * helicopter.mass[(i, j)], 0.0)
    });
    let force = case.force(helicopter).map(|x| Complex::new(x, 0.0));
    let solution = dynamic
        .lu()
        .solve(&force)
        .ok_or(SolveError::Singular("dynamic stiffness K(1 + ig) − ω²M"))?;
    let z = station_row(helicopter, station)
        .map(|x| Complex::new(x, 0.0))
        .dot(&solution);
    Ok(ResponsePoint {
        frequency,
        in_phase: z.re,
        out_of_phase: -z.im,
        amplitude: z.norm(),
    })
}

/// A local maximum of the amplitude, with the elastic mode that resonates there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Forcing frequency at the peak (the grid point), rad/s.
    pub frequency: f64,
    /// Amplitude there, in/lb.
    pub amplitude: f64,
    /// The paper's number of the dominant mode: the one with the largest out-of-phase term
    /// |Q_r φ_r(C)|, the resonant part (the in-phase terms also carry every mode's static
    /// flexibility, which can exceed the resonant mode's off its own peak).
    pub dominant_mode: usize,
}

/// The interior local maxima of a curve's amplitude, ascending in frequency.
pub fn peaks(curve: &ResponseCurve) -> Vec<Peak> {
    let points = &curve.points;
    (1..points.len().saturating_sub(1))
        .filter(|&i| {
            let a = points[i].amplitude;
            a > points[i - 1].amplitude && a >= points[i + 1].amplitude
        })
        .map(|i| {
            let terms = curve.terms_at(i);
            let dominant = (0..terms.len())
                .max_by(|&a, &b| {
                    terms[a]
                        .out_of_phase
                        .abs()
                        .total_cmp(&terms[b].out_of_phase.abs())
                })
                .and_then(|r| curve.mode_numbers.get(r).copied())
                .unwrap_or(0);
            Peak {
                frequency: points[i].frequency,
                amplitude: points[i].amplitude,
                dominant_mode: dominant,
            }
        })
        .collect()
}
