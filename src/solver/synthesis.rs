//! The coupled system with any number of bending modes per component (PHYSICS.md §19): the
//! paper's eight coordinates with b1, a1 and c1 each becoming a list, 5 + N_f + N_F + N_R
//! coordinates in all. Each mode's entries are the paper's (§6, §7) with that mode's
//! ordinates; two modes of one component are orthogonal, as the paper assumes of its given
//! modes (§8). With one mode each and the model's own mode data this is the 8-coordinate
//! system entry for entry.

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::components::{FuselageProperties, RotorProperties, interpolate_along};
use super::modes::Symmetry;
use super::response::{Method, ResponsePoint, ResponseSettings, check_inputs};
use super::shape::{Component, Deflections};
use super::structure::{ELEMENTS, blade_beam};
use super::sweep::Swept;
use super::{Helicopter, Parameters, SolveError};
use crate::model::{Fuselage, FuselageStation, Rotor};

/// One bending mode of a component: its frequency, its Southwell coefficient (0 for the
/// fuselage, and for a blade mode computed at the rotor speed itself) and its ordinates at the
/// model's stations.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComponentMode {
    /// ω at rest (or at the rotor speed, for exact rotating modes), rad/s.
    pub frequency: f64,
    /// K of ω² = ω₀² + K Ω².
    pub southwell: f64,
    /// At the model's blade or fuselage stations.
    pub ordinates: Vec<f64>,
}

/// The bending modes of every component.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComponentModes {
    pub fuselage: Vec<ComponentMode>,
    pub front: Vec<ComponentMode>,
    pub rear: Vec<ComponentMode>,
}

/// Bending modes per component, N_f, N_F and N_R. Read from a bare number (the same N for
/// all three, as older saved states hold it) or from the three.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(from = "BendingModesForm")]
pub struct BendingModes {
    pub fuselage: usize,
    pub front: usize,
    pub rear: usize,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum BendingModesForm {
    Each {
        fuselage: usize,
        front: usize,
        rear: usize,
    },
    All(usize),
}

impl From<BendingModesForm> for BendingModes {
    fn from(form: BendingModesForm) -> Self {
        match form {
            BendingModesForm::Each {
                fuselage,
                front,
                rear,
            } => Self {
                fuselage,
                front,
                rear,
            },
            BendingModesForm::All(n) => Self::all(n),
        }
    }
}

impl BendingModes {
    /// N modes of every component.
    pub const fn all(n: usize) -> Self {
        Self {
            fuselage: n,
            front: n,
            rear: n,
        }
    }

    /// The most of the three.
    pub fn largest(self) -> usize {
        self.fuselage.max(self.front).max(self.rear)
    }

    /// `Err` naming the first count outside [1, `most`].
    pub fn validate(self, most: usize) -> Result<(), String> {
        for (name, n) in [
            ("fuselage", self.fuselage),
            ("front", self.front),
            ("rear", self.rear),
        ] {
            if !(1..=most).contains(&n) {
                return Err(format!(
                    "bending_modes.{name}: must be within [1, {most}], got {n}"
                ));
            }
        }
        Ok(())
    }
}

impl std::fmt::Display for BendingModes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.fuselage == self.front && self.front == self.rear {
            write!(f, "{}", self.front)
        } else {
            write!(f, "{}/{}/{}", self.fuselage, self.front, self.rear)
        }
    }
}

/// Where blade modes come from when computed from the structure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BladeModes {
    /// The modes at rest with their Rayleigh Southwell coefficients: ω² = ω₀² + K Ω².
    Southwell,
    /// The modes recomputed at the rotor speed (frequencies and shapes): exact.
    Exact,
}

impl ComponentModes {
    /// The model's own given modes, one per component, with the parameters' ω_f1 and K.
    pub fn given(helicopter: &Helicopter, parameters: &Parameters) -> Self {
        let model = &helicopter.model;
        let blade = |rotor: &Rotor, southwell: f64| ComponentMode {
            frequency: rotor.bending_frequency,
            southwell,
            ordinates: rotor.stations.iter().map(|s| s.mode).collect(),
        };
        Self {
            fuselage: vec![ComponentMode {
                frequency: parameters.fuselage_bending_frequency,
                southwell: 0.0,
                ordinates: model.fuselage.stations.iter().map(|s| s.mode).collect(),
            }],
            front: vec![blade(&model.rotor.front, parameters.southwell_front)],
            rear: vec![blade(&model.rotor.rear, parameters.southwell_rear)],
        }
    }

    /// `count` modes of each component computed from its structural table (finite elements,
    /// PHYSICS.md §18); the blades' as `blades` says at `rotor_speed`.
    pub fn from_structure(
        helicopter: &Helicopter,
        count: usize,
        blades: BladeModes,
        rotor_speed: f64,
    ) -> Result<Self, SolveError> {
        let model = &helicopter.model;
        let l = helicopter.fuselage.hub_distance;
        Ok(Self {
            fuselage: fuselage_component_modes(&model.fuselage, l, count)?,
            front: blade_component_modes(&model.rotor.front, count, blades, rotor_speed)?,
            rear: blade_component_modes(&model.rotor.rear, count, blades, rotor_speed)?,
        })
    }

    /// The same fuselage modes with each blade's `count` modes recomputed from its structure
    /// as `blades` says at `rotor_speed`: the fuselage's do not depend on Ω.
    pub fn with_blades(
        &self,
        helicopter: &Helicopter,
        count: usize,
        blades: BladeModes,
        rotor_speed: f64,
    ) -> Result<Self, SolveError> {
        let rotors = &helicopter.model.rotor;
        Ok(Self {
            fuselage: self.fuselage.clone(),
            front: blade_component_modes(&rotors.front, count, blades, rotor_speed)?,
            rear: blade_component_modes(&rotors.rear, count, blades, rotor_speed)?,
        })
    }

    /// The first `counts` modes of each component, the blades' recomputed at `rotor_speed`
    /// (exact).
    pub fn turning(
        &self,
        helicopter: &Helicopter,
        counts: BendingModes,
        rotor_speed: f64,
    ) -> Result<Self, SolveError> {
        Ok(self
            .with_blades(
                helicopter,
                counts.front.max(counts.rear),
                BladeModes::Exact,
                rotor_speed,
            )?
            .truncated_each(counts))
    }

    /// [`Self::turning`] from each blade's modes already solved at `rotor_speed` (as many as
    /// `counts` asks at least, else `None`): the same modes, no finite elements solved again.
    pub fn turning_from(
        &self,
        front: &super::structure::BladeModes,
        rear: &super::structure::BladeModes,
        counts: BendingModes,
        rotor_speed: f64,
    ) -> Option<Self> {
        if front.rotor_speed != rotor_speed || rear.rotor_speed != rotor_speed {
            return None;
        }
        let blade = |solved: &super::structure::BladeModes, n: usize| {
            (solved.modes.len() >= n).then(|| {
                solved
                    .modes
                    .iter()
                    .take(n)
                    .map(|m| ComponentMode {
                        frequency: m.frequency,
                        southwell: 0.0,
                        ordinates: m.ordinates.clone(),
                    })
                    .collect()
            })
        };
        Some(Self {
            fuselage: self
                .fuselage
                .iter()
                .take(counts.fuselage)
                .cloned()
                .collect(),
            front: blade(front, counts.front)?,
            rear: blade(rear, counts.rear)?,
        })
    }

    /// [`Self::from_structure`] with `counts.fuselage` fuselage modes, and so on.
    pub fn from_structure_each(
        helicopter: &Helicopter,
        counts: BendingModes,
        blades: BladeModes,
        rotor_speed: f64,
    ) -> Result<Self, SolveError> {
        Ok(
            Self::from_structure(helicopter, counts.largest(), blades, rotor_speed)?
                .truncated_each(counts),
        )
    }

    /// The first `count` modes of each component.
    #[must_use]
    pub fn truncated(&self, count: usize) -> Self {
        self.truncated_each(BendingModes::all(count))
    }

    /// The first `counts.fuselage` fuselage modes, and so on.
    #[must_use]
    pub fn truncated_each(&self, counts: BendingModes) -> Self {
        let first = |modes: &[ComponentMode], n: usize| modes.iter().take(n).cloned().collect();
        Self {
            fuselage: first(&self.fuselage, counts.fuselage),
            front: first(&self.front, counts.front),
            rear: first(&self.rear, counts.rear),
        }
    }

    /// The number of coordinates, 5 + N_f + N_F + N_R.
    pub fn coordinates(&self) -> usize {
        5 + self.fuselage.len() + self.front.len() + self.rear.len()
    }
}

fn blade_component_modes(
    rotor: &Rotor,
    count: usize,
    blades: BladeModes,
    rotor_speed: f64,
) -> Result<Vec<ComponentMode>, SolveError> {
    let beam = blade_beam(rotor)
        .ok_or_else(|| SolveError::Beam("a rotor has no [structure] table".into()))?;
    let stations: Vec<f64> = rotor.stations.iter().map(|s| s.r).collect();
    let speed = match blades {
        BladeModes::Southwell => 0.0,
        BladeModes::Exact => rotor_speed,
    };
    let modes = beam.modes(speed, ELEMENTS, count)?;
    // The Rayleigh quotient's matrices only for the Southwell form (not per frame).
    let matrices = (blades == BladeModes::Southwell).then(|| beam.matrices(ELEMENTS));
    Ok(modes
        .elastic
        .iter()
        .map(|mode| {
            let v = nalgebra::DVector::from_column_slice(&mode.dofs);
            let southwell = matrices.as_ref().map_or(0.0, |(mass, _, geometric)| {
                v.dot(&(geometric * &v)) / v.dot(&(mass * &v))
            });
            ComponentMode {
                frequency: mode.frequency,
                southwell,
                ordinates: stations
                    .iter()
                    .map(|&r| mode.deflection_at(beam.length, r))
                    .collect(),
            }
        })
        .collect())
}

fn fuselage_component_modes(
    fuselage: &Fuselage,
    l: f64,
    count: usize,
) -> Result<Vec<ComponentMode>, SolveError> {
    let modes = super::structure::fuselage_modes(fuselage, l, count)?;
    Ok(modes
        .into_iter()
        .map(|m| ComponentMode {
            frequency: m.frequency,
            southwell: 0.0,
            ordinates: m.ordinates,
        })
        .collect())
}

/// Each mode's integrals by the 8-coordinate code, the station ordinates swapped in.
struct Integrals {
    fuselage: Vec<FuselageProperties>,
    front: Vec<RotorProperties>,
    rear: Vec<RotorProperties>,
}

fn integrals(helicopter: &Helicopter, modes: &ComponentModes) -> Integrals {
    let model = &helicopter.model;
    let e = helicopter.engine.position_over_l;
    let fuselage: Vec<FuselageProperties> = modes
        .fuselage
        .iter()
        .map(|mode| {
            let mut f = model.fuselage.clone();
            for (station, y) in f.stations.iter_mut().zip(&mode.ordinates) {
                station.mode = *y;
            }
            FuselageProperties::from_fuselage(&f, e)
        })
        .collect();
    let blade = |rotor: &Rotor, mode: &ComponentMode| {
        let mut r = rotor.clone();
        for (station, x) in r.stations.iter_mut().zip(&mode.ordinates) {
            station.mode = *x;
        }
        RotorProperties::from_rotor(&r)
    };
    let front: Vec<RotorProperties> = modes
        .front
        .iter()
        .map(|m| blade(&model.rotor.front, m))
        .collect();
    let rear: Vec<RotorProperties> = modes
        .rear
        .iter()
        .map(|m| blade(&model.rotor.rear, m))
        .collect();
    Integrals {
        fuselage,
        front,
        rear,
    }
}

/// M and K(Ω) of the synthesis, in the order b0, b̄0, a0, c0, b1…, a1…, c1…, w_f.
pub fn matrices(
    helicopter: &Helicopter,
    modes: &ComponentModes,
    rotor_speed: f64,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let Integrals {
        fuselage,
        front,
        rear,
    } = integrals(helicopter, modes);
    let e = helicopter.engine.position_over_l;
    let (f0, r0) = (&helicopter.front, &helicopter.rear);
    let body = &helicopter.fuselage;
    let (mf, me) = (body.mass, helicopter.engine.mass);
    let (front_hub, rear_hub) = (f0.hub_mass(), r0.hub_mass());
    let n = modes.coordinates();
    let (b1, a1) = (4, 4 + fuselage.len());
    let c1 = a1 + front.len();
    let wf = n - 1;
    let mut m = DMatrix::zeros(n, n);
    let mut set = |i: usize, j: usize, value: f64| {
        m[(i, j)] = value;
        m[(j, i)] = value;
    };
    // The rigid and flapping coordinates, as in the 8-coordinate M.
    set(0, 0, mf + me + front_hub + rear_hub);
    set(0, 1, mf * body.cg_over_l + me * e + rear_hub);
    set(1, 1, mf * body.gyration_sq + me * e * e + rear_hub);
    set(0, 2, f0.flapping_moment);
    set(0, 3, r0.flapping_moment);
    set(1, 3, r0.flapping_moment);
    set(0, wf, me);
    set(1, wf, me * e);
    set(2, 2, f0.flapping_mass);
    set(3, 3, r0.flapping_mass);
    set(wf, wf, me);
    for (k, fk) in fuselage.iter().enumerate() {
        let (y0, yl, ye) = (fk.mode_front, fk.mode_rear, fk.mode_engine);
        let i = b1 + k;
        set(0, i, me * ye + front_hub * y0 + rear_hub * yl);
        set(1, i, me * e * ye + rear_hub * yl);
        set(2, i, y0 * f0.flapping_moment);
        set(3, i, yl * r0.flapping_moment);
        set(i, wf, me * ye);
        for (q, fq) in fuselage.iter().enumerate().skip(k) {
            // Two fuselage modes are orthogonal in the fuselage's own mass; the hubs and the
            // engine couple them.
            let own = if q == k { fk.bending_mass } else { 0.0 };
            let (z0, zl, ze) = (fq.mode_front, fq.mode_rear, fq.mode_engine);
            set(
                i,
                b1 + q,
                own + me * ye * ze + front_hub * y0 * z0 + rear_hub * yl * zl,
            );
        }
        for (j, x) in front.iter().enumerate() {
            set(i, a1 + j, y0 * x.bending_moment);
        }
        for (j, z) in rear.iter().enumerate() {
            set(i, c1 + j, yl * z.bending_moment);
        }
    }
    for (j, x) in front.iter().enumerate() {
        set(0, a1 + j, x.bending_moment);
        set(a1 + j, a1 + j, x.bending_mass);
    }
    for (j, z) in rear.iter().enumerate() {
        set(0, c1 + j, z.bending_moment);
        set(1, c1 + j, z.bending_moment);
        set(c1 + j, c1 + j, z.bending_mass);
    }
    let k = stiffness(
        helicopter,
        modes,
        &Integrals {
            fuselage,
            front,
            rear,
        },
        rotor_speed,
    );
    (m, k)
}

/// K(Ω): diagonal, each bending mode's generalized mass times its ω², the blades' with KΩ².
fn stiffness(
    helicopter: &Helicopter,
    modes: &ComponentModes,
    integrals: &Integrals,
    rotor_speed: f64,
) -> DMatrix<f64> {
    let Integrals {
        fuselage,
        front,
        rear,
    } = integrals;
    let (f0, r0) = (&helicopter.front, &helicopter.rear);
    let n = modes.coordinates();
    let (b1, a1) = (4, 4 + fuselage.len());
    let c1 = a1 + front.len();
    let me = helicopter.engine.mass;
    let omega_sq = rotor_speed * rotor_speed;
    let mut k = DMatrix::zeros(n, n);
    k[(2, 2)] = f0.flapping_mass * omega_sq;
    k[(3, 3)] = r0.flapping_mass * omega_sq;
    for (i, (p, mode)) in fuselage.iter().zip(&modes.fuselage).enumerate() {
        k[(b1 + i, b1 + i)] = mode.frequency.powi(2) * p.bending_mass;
    }
    let rotating = |p: &RotorProperties, mode: &ComponentMode| {
        p.bending_mass * (mode.frequency.powi(2) + mode.southwell * omega_sq)
    };
    for (j, (p, mode)) in front.iter().zip(&modes.front).enumerate() {
        k[(a1 + j, a1 + j)] = rotating(p, mode);
    }
    for (j, (p, mode)) in rear.iter().zip(&modes.rear).enumerate() {
        k[(c1 + j, c1 + j)] = rotating(p, mode);
    }
    k[(n - 1, n - 1)] = me * helicopter.engine.mount_frequency.powi(2);
    k
}

/// The coupled frequencies at `rotor_speed` with `counts` modes of each component from the
/// structure, blades by the Southwell form and exact (recomputed at Ω): both, ascending.
pub fn southwell_and_exact(
    helicopter: &Helicopter,
    counts: BendingModes,
    rotor_speed: f64,
) -> Result<[Vec<f64>; 2], SolveError> {
    let solve = |blades| {
        let modes = ComponentModes::from_structure_each(helicopter, counts, blades, rotor_speed)?;
        frequencies(helicopter, &modes, rotor_speed)
    };
    Ok([solve(BladeModes::Southwell)?, solve(BladeModes::Exact)?])
}

/// The synthesis prepared for solving at any rotor speed: M does not depend on Ω, and K(Ω) =
/// K₀ + Ω² K₂ is diagonal, so each solve is one product with M's inverse Cholesky factor and
/// one symmetric eigenproblem.
#[derive(Debug, Clone, PartialEq)]
pub struct Synthesis {
    mass: DMatrix<f64>,
    /// L⁻¹ with M = L Lᵀ.
    inverse_factor: DMatrix<f64>,
    /// The fuselage's stations, where its modes' ordinates are given.
    stations: Vec<FuselageStation>,
    /// The component modes, to read the deflections of a coupled mode.
    modes: ComponentModes,
    /// The diagonals of K₀ and K₂.
    at_rest: Vec<f64>,
    per_omega_squared: Vec<f64>,
}

impl Synthesis {
    /// Refused if M is not positive definite or any entry is not finite.
    pub fn new(helicopter: &Helicopter, modes: &ComponentModes) -> Result<Self, SolveError> {
        let (mass, at_rest) = matrices(helicopter, modes, 0.0);
        let (_, at_one) = matrices(helicopter, modes, 1.0);
        if mass.iter().chain(at_one.iter()).any(|x| !x.is_finite()) {
            return Err(SolveError::NonFinite("synthesis matrices"));
        }
        let factor = mass
            .clone()
            .cholesky()
            .ok_or(SolveError::NotPositiveDefinite("synthesis mass matrix"))?
            .l();
        let inverse_factor = factor
            .try_inverse()
            .ok_or(SolveError::Singular("synthesis mass matrix"))?;
        let at_rest: Vec<f64> = at_rest.diagonal().iter().copied().collect();
        let per_omega_squared = at_one
            .diagonal()
            .iter()
            .zip(&at_rest)
            .map(|(one, rest)| one - rest)
            .collect();
        Ok(Self {
            mass,
            inverse_factor,
            stations: helicopter.fuselage.stations.clone(),
            modes: modes.clone(),
            at_rest,
            per_omega_squared,
        })
    }

    /// The number of coordinates, 5 + N_f + N_F + N_R.
    pub fn coordinates(&self) -> usize {
        self.at_rest.len()
    }

    /// The deflection row of fuselage station s/l: [1, s/l, 0, 0, y_k(s)…, 0…, 0…, 0] (the
    /// modes interpolated linearly, PHYSICS.md §3).
    fn station_row(&self, s_over_l: f64) -> DVector<f64> {
        let mut row = DVector::zeros(self.at_rest.len());
        row[0] = 1.0;
        row[1] = s_over_l;
        for (k, mode) in self.modes.fuselage.iter().enumerate() {
            row[4 + k] = interpolate_along(&self.stations, |i| ordinate(mode, i), s_over_l);
        }
        row
    }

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
        settings
            .hub_forces
            .validate()
            .map_err(SolveError::Parameter)?;
        if !(frequency.is_finite() && frequency > 0.0 && damping.is_finite()) {
            return Err(SolveError::Beam(format!(
                "the forcing frequency must be > 0 and the damping finite, got {frequency} and \
                 {damping}"
            )));
        }
        let forces = settings.case.hub_forces(settings.hub_forces);
        let (front, rear) = (self.station_row(0.0), self.station_row(1.0));
        let force: DVector<Complex<f64>> =
            front.map(|x| x * forces.front.complex()) + rear.map(|x| x * forces.rear.complex());
        let w2 = rotor_speed * rotor_speed;
        let n = self.at_rest.len();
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

    /// The coupled elastic natural frequencies (rad/s, ascending) at `rotor_speed`: the
    /// zero-frequency modes (the free helicopter's two, and the flapping at rest) left out.
    pub fn frequencies(&self, rotor_speed: f64) -> Result<Vec<f64>, SolveError> {
        let eigen = self.eigen(rotor_speed)?;
        let zero = zero_eigenvalue(&eigen.eigenvalues);
        let mut elastic: Vec<f64> = eigen
            .eigenvalues
            .iter()
            .filter(|v| **v > zero)
            .map(|v| v.sqrt())
            .collect();
        elastic.sort_by(f64::total_cmp);
        Ok(elastic)
    }

    /// L⁻¹ K(Ω) L⁻ᵀ's eigen-decomposition: its eigenvalues are ω², its eigenvectors v give
    /// the M-orthonormal modes L⁻ᵀ v.
    fn eigen(
        &self,
        rotor_speed: f64,
    ) -> Result<nalgebra::SymmetricEigen<f64, nalgebra::Dyn>, SolveError> {
        let w2 = rotor_speed * rotor_speed;
        let l = &self.inverse_factor;
        let n = l.nrows();
        // L⁻¹ diag(k) L⁻ᵀ, lower triangle (L⁻¹ is lower triangular).
        let k: Vec<f64> = self
            .at_rest
            .iter()
            .zip(&self.per_omega_squared)
            .map(|(k0, k2)| k0 + w2 * k2)
            .collect();
        let a = DMatrix::<f64>::from_fn(n, n, |i, j| {
            (0..=i.min(j)).map(|m| l[(i, m)] * k[m] * l[(j, m)]).sum()
        });
        if a.iter().any(|x| !x.is_finite()) {
            return Err(SolveError::NonFinite("synthesis eigenproblem"));
        }
        nalgebra::SymmetricEigen::try_new(a, 1e-14, 10_000).ok_or(SolveError::NoConvergence)
    }

    /// The coupled modes at `rotor_speed`, M-orthonormal, each with its largest coefficient
    /// positive; elastic ones ascending.
    pub fn modes(&self, rotor_speed: f64) -> Result<SynthesisModes, SolveError> {
        let eigen = self.eigen(rotor_speed)?;
        let zero = zero_eigenvalue(&eigen.eigenvalues);
        let back = self.inverse_factor.transpose();
        let (front, rear) = (self.station_row(0.0), self.station_row(1.0));
        let mut all: Vec<(f64, SynthesisMode)> = eigen
            .eigenvalues
            .iter()
            .zip(eigen.eigenvectors.column_iter())
            .map(|(&value, v)| {
                let mut q = &back * v;
                let largest = q
                    .iter()
                    .fold(0.0_f64, |a, x| if x.abs() > a.abs() { *x } else { a });
                if largest < 0.0 {
                    q.neg_mut();
                }
                let symmetry = if front.dot(&q) * rear.dot(&q) > 0.0 {
                    Symmetry::S
                } else {
                    Symmetry::A
                };
                let dominant = (0..q.len())
                    .map(|i| (i, self.mass[(i, i)] * q[i] * q[i]))
                    .fold(
                        (0, f64::NEG_INFINITY),
                        |best, c| if c.1 > best.1 { c } else { best },
                    )
                    .0;
                let mode = SynthesisMode {
                    frequency: if value > zero { value.sqrt() } else { 0.0 },
                    symmetry,
                    dominant,
                    coefficients: q.iter().copied().collect(),
                };
                (value, mode)
            })
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (rigid_body, elastic): (Vec<_>, Vec<_>) =
            all.into_iter().partition(|(v, _)| *v <= zero);
        Ok(SynthesisModes {
            rotor_speed,
            rigid_body: rigid_body.into_iter().map(|(_, m)| m).collect(),
            elastic: elastic.into_iter().map(|(_, m)| m).collect(),
        })
    }

    /// The name of coordinate `index` and what it moves: b0, b0bar, a0, c0, then b1…, a1…,
    /// c1… (the k-th bending mode of the fuselage, a front and a rear blade), w_f.
    pub fn coordinate_name(&self, index: usize) -> (String, String) {
        let counts = [
            self.modes.fuselage.len(),
            self.modes.front.len(),
            self.modes.rear.len(),
        ];
        let mut first = 4;
        for ((letter, what), count) in
            [("b", "fuselage"), ("a", "front blade"), ("c", "rear blade")]
                .into_iter()
                .zip(counts)
        {
            if (first..first + count).contains(&index) {
                let k = index - first + 1;
                return (format!("{letter}{k}"), format!("{what} bending {k}"));
            }
            first += count;
        }
        let (name, what) = match index {
            0 => ("b0", "rigid translation"),
            1 => ("b0bar", "rigid pitch"),
            2 => ("a0", "front flapping"),
            3 => ("c0", "rear flapping"),
            _ => ("wf", "engine on its mount"),
        };
        (name.into(), what.into())
    }

    /// The uncoupled component mode a modal vector `q` is mostly made of, as
    /// [`Component::dominant`] with N modes: of both blades' flapping (a0, c0), their k-th
    /// bending (a_k, c_k), the fuselage's k-th bending (b_k) and the engine (w_f), the one
    /// with the largest Σ M_ii q_i², ties to the first; its own frequency at `rotor_speed`.
    pub fn uncoupled(&self, q: &[f64], rotor_speed: f64) -> UncoupledMode {
        let (nf, nb) = (self.modes.fuselage.len(), self.modes.front.len());
        let (a1, c1) = (4 + nf, 4 + nf + nb);
        let blade = |modes: &[ComponentMode], k: usize| {
            modes
                .get(k)
                .map(|m| (m.frequency.powi(2) + m.southwell * rotor_speed.powi(2)).sqrt())
        };
        let energy = |u: &UncoupledMode| -> f64 {
            u.coordinates
                .iter()
                .map(|&i| self.mass[(i, i)] * q.get(i).copied().unwrap_or(0.0).powi(2))
                .sum()
        };
        let mut candidates = Vec::new();
        for k in 0..nb.max(self.modes.rear.len()) {
            let coordinates = [(a1 + k, k < nb), (c1 + k, k < self.modes.rear.len())]
                .into_iter()
                .filter_map(|(i, exists)| exists.then_some(i))
                .collect();
            candidates.push(UncoupledMode {
                component: Component::BladeBending,
                number: k + 1,
                coordinates,
                frequency: blade(&self.modes.front, k)
                    .or_else(|| blade(&self.modes.rear, k))
                    .unwrap_or(0.0),
            });
        }
        for (k, mode) in self.modes.fuselage.iter().enumerate() {
            candidates.push(UncoupledMode {
                component: Component::FuselageBending,
                number: k + 1,
                coordinates: vec![4 + k],
                frequency: mode.frequency,
            });
        }
        let wf = self.coordinates().saturating_sub(1);
        candidates.push(UncoupledMode {
            component: Component::Engine,
            number: 1,
            coordinates: vec![wf],
            // M's and K's w_f entries are M_e and M_e ω_e².
            frequency: (self.at_rest.get(wf).copied().unwrap_or(0.0)
                / self.mass.get((wf, wf)).copied().unwrap_or(1.0))
            .sqrt(),
        });
        let flapping = UncoupledMode {
            component: Component::Flapping,
            number: 1,
            coordinates: vec![2, 3],
            frequency: rotor_speed,
        };
        let mut best = (energy(&flapping), flapping);
        for candidate in candidates {
            let own = energy(&candidate);
            if own > best.0 {
                best = (own, candidate);
            }
        }
        best.1
    }

    /// The deflection fields of coefficients `q` (in this synthesis's coordinates): each
    /// component's bending the sum of its modes' ordinates times their amplitudes.
    pub fn deflections(&self, q: &[f64]) -> Deflections {
        let at = |i: usize| q.get(i).copied().unwrap_or(0.0);
        let (b1, a1) = (4, 4 + self.modes.fuselage.len());
        let c1 = a1 + self.modes.front.len();
        let field = |modes: &[ComponentMode], first: usize| -> Vec<f64> {
            let stations = modes.first().map_or(0, |m| m.ordinates.len());
            (0..stations)
                .map(|i| {
                    modes
                        .iter()
                        .enumerate()
                        .map(|(k, mode)| at(first + k) * ordinate(mode, i))
                        .sum()
                })
                .collect()
        };
        Deflections {
            translation: at(0),
            pitch: at(1),
            flapping: [at(2), at(3)],
            fuselage: field(&self.modes.fuselage, b1),
            front: field(&self.modes.front, a1),
            rear: field(&self.modes.rear, c1),
            engine: at(self.at_rest.len().saturating_sub(1)),
        }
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
        if !damping.is_finite() {
            return Err(SolveError::Beam(format!(
                "the damping must be finite, got {damping}"
            )));
        }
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

/// Eigenvalues at or below this are zero frequencies: 1e-10 of the largest.
fn zero_eigenvalue(values: &DVector<f64>) -> f64 {
    1e-10 * values.iter().fold(0.0_f64, |a, v| a.max(v.abs()))
}

/// Ordinate `i` of a component mode (0 past its table).
fn ordinate(mode: &ComponentMode, i: usize) -> f64 {
    mode.ordinates.get(i).copied().unwrap_or(0.0)
}

/// One coupled mode of a synthesis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SynthesisMode {
    /// ω_r, rad/s (0 for the zero-frequency modes).
    pub frequency: f64,
    /// S if both hubs move the same way.
    pub symmetry: Symmetry,
    /// The coordinate with the largest share M_ii q_i² ([`Synthesis::coordinate_name`]).
    pub dominant: usize,
    /// q, M-orthonormal (qᵀ M q = 1), its largest entry positive.
    pub coefficients: Vec<f64>,
}

/// An uncoupled component mode of the synthesis: a component's k-th mode alone.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UncoupledMode {
    pub component: Component,
    /// k (1 for the flapping and the engine).
    pub number: usize,
    /// The coordinates it moves.
    pub coordinates: Vec<usize>,
    /// Its own frequency, rad/s.
    pub frequency: f64,
}

impl UncoupledMode {
    /// "fuselage bending 2", "blade flapping".
    pub fn name(&self) -> String {
        match self.component {
            Component::BladeBending | Component::FuselageBending => {
                format!("{} {}", self.component.name(), self.number)
            }
            Component::Flapping | Component::Engine => self.component.name().to_owned(),
        }
    }

    /// The part of `q` in this mode's coordinates, the others zero.
    pub fn part(&self, q: &[f64]) -> Vec<f64> {
        let mut part = vec![0.0; q.len()];
        for &i in &self.coordinates {
            if let (Some(p), Some(x)) = (part.get_mut(i), q.get(i)) {
                *p = *x;
            }
        }
        part
    }
}

/// All coupled modes of a synthesis at one rotor speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SynthesisModes {
    /// Ω, rad/s.
    pub rotor_speed: f64,
    /// An M-orthonormal basis of the zero-frequency modes (rigid body; flapping at rest).
    pub rigid_body: Vec<SynthesisMode>,
    /// The elastic modes, ascending.
    pub elastic: Vec<SynthesisMode>,
}

/// The coupled elastic natural frequencies (rad/s, ascending) of the synthesis at `rotor_speed`
/// (see [`Synthesis::frequencies`]).
pub fn frequencies(
    helicopter: &Helicopter,
    modes: &ComponentModes,
    rotor_speed: f64,
) -> Result<Vec<f64>, SolveError> {
    Synthesis::new(helicopter, modes)?.frequencies(rotor_speed)
}

/// The coupled frequencies against rotor speed from the structural tables, N modes per
/// component, the blades by the Southwell form and exact: the Southwell form's error seen on
/// the Campbell diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StructureCampbell {
    /// The bending modes of each component.
    pub bending_modes: BendingModes,
    pub rotor_speeds: Vec<f64>,
    /// `southwell[k]`: the elastic frequencies at `rotor_speeds[k]`, ascending.
    pub southwell: Vec<Vec<f64>>,
    pub exact: Vec<Vec<f64>>,
}

/// [`StructureCampbell`] with `bending_modes` modes of each component at `rotor_speeds`.
pub fn structure_campbell(
    helicopter: &Helicopter,
    bending_modes: BendingModes,
    rotor_speeds: &[f64],
) -> Result<StructureCampbell, SolveError> {
    let modes =
        ComponentModes::from_structure_each(helicopter, bending_modes, BladeModes::Southwell, 0.0)?;
    let at_rest = Synthesis::new(helicopter, &modes)?;
    let mut southwell = Vec::with_capacity(rotor_speeds.len());
    let mut exact = Vec::with_capacity(rotor_speeds.len());
    for &omega in rotor_speeds {
        southwell.push(at_rest.frequencies(omega)?);
        let turning = modes.turning(helicopter, bending_modes, omega)?;
        exact.push(frequencies(helicopter, &turning, omega)?);
    }
    Ok(StructureCampbell {
        bending_modes,
        rotor_speeds: rotor_speeds.to_vec(),
        southwell,
        exact,
    })
}

/// Figs. 4 and 5 with N modes per component: at each of `values`, the first fuselage mode's
/// frequency ([`Swept::FuselageFrequency`]) or both blades' first-mode K ([`Swept::Southwell`])
/// set to it, the coupled frequencies at `rotor_speed` (ascending, untracked).
pub fn sweep_first_modes(
    helicopter: &Helicopter,
    base: &ComponentModes,
    swept: Swept,
    values: &[f64],
    rotor_speed: f64,
) -> Result<Vec<Vec<f64>>, SolveError> {
    values
        .iter()
        .map(|&value| {
            if !(value.is_finite() && value >= 0.0) {
                return Err(SolveError::Beam(format!(
                    "the swept value must be >= 0, got {value}"
                )));
            }
            let mut modes = base.clone();
            match swept {
                Swept::FuselageFrequency => {
                    if let Some(first) = modes.fuselage.first_mut() {
                        first.frequency = value;
                    }
                }
                Swept::Southwell => {
                    for blade in [&mut modes.front, &mut modes.rear] {
                        if let Some(first) = blade.first_mut() {
                            first.southwell = value;
                        }
                    }
                }
                Swept::RotorSpeed => {
                    return Synthesis::new(helicopter, &modes)?.frequencies(value);
                }
            }
            frequencies(helicopter, &modes, rotor_speed)
        })
        .collect()
}
