//! A mode drawn as a side view of the helicopter (PHYSICS.md §11, fig. 3), and where its
//! kinetic energy sits.
//!
//! The longitudinal coordinate σ runs rearward from the leading edge of the front rotor disk:
//! front blade σ = R_F − r, fuselage σ = R_F + s, rear blade σ = R_F + l + r, engine
//! σ = R_F + l_e. Deflections follow eqs. 3–6.

use serde::Serialize;

use super::Coordinate::{A0, A1, B0, B0bar, B1, C0, C1, Wf};
use super::modes::Coefficients;
use crate::model::Rotor;
use crate::solver::Helicopter;

/// Polylines of one modal vector, (σ, deflection) in inches.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeShape {
    /// The fuselage through its stations.
    pub fuselage: Vec<[f64; 2]>,
    /// A front blade from its tip (σ = 0) to the hinge at the front hub.
    pub front_blade: Vec<[f64; 2]>,
    /// A rear blade from the hinge at the rear hub to its tip.
    pub rear_blade: Vec<[f64; 2]>,
    /// The engine mass.
    pub engine: [f64; 2],
    /// The fuselage point the engine is mounted on.
    pub engine_mount: [f64; 2],
}

/// Shares of a mode's kinetic energy, summing to 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EnergyShares {
    pub fuselage: f64,
    pub rotors: f64,
    pub engine: f64,
}

/// The blade's bending mode through the hinge (x1 = 0 at r = 0), its stations, and linearly
/// extrapolated to the tip: (r, x1) pairs.
fn blade_mode_points(rotor: &Rotor) -> Vec<(f64, f64)> {
    let mut points = vec![(0.0, 0.0)];
    points.extend(rotor.stations.iter().map(|s| (s.r, s.mode)));
    if let [.., (r0, x0), (r1, x1)] = points[..]
        && r1 < rotor.radius
        && r1 > r0
    {
        let slope = (x1 - x0) / (r1 - r0);
        points.push((rotor.radius, x1 + slope * (rotor.radius - r1)));
    }
    points
}

/// The side view of modal vector `q`.
pub fn mode_shape(helicopter: &Helicopter, q: &Coefficients) -> ModeShape {
    let model = &helicopter.model;
    let fuselage = &helicopter.fuselage;
    let (front, rear) = (&model.rotor.front, &model.rotor.rear);
    let l = fuselage.hub_distance;
    let rigid = |s_over_l: f64| q.get(B0) + q.get(B0bar) * s_over_l;
    let fuselage_line = fuselage
        .stations
        .iter()
        .map(|s| {
            [
                front.radius + s.s_over_l * l,
                rigid(s.s_over_l) + q.get(B1) * s.mode,
            ]
        })
        .collect();
    let front_hub = q.front_hub(helicopter);
    let rear_hub = q.rear_hub(helicopter);
    let blade = |rotor: &Rotor, hub: f64, flap: f64, bend: f64| -> Vec<(f64, f64)> {
        let radius = rotor.radius;
        blade_mode_points(rotor)
            .into_iter()
            .map(|(r, x)| (r, hub + flap * r / radius + bend * x))
            .collect()
    };
    let mut front_blade: Vec<[f64; 2]> = blade(front, front_hub, q.get(A0), q.get(A1))
        .into_iter()
        .map(|(r, w)| [front.radius - r, w])
        .collect();
    front_blade.reverse();
    let rear_blade = blade(rear, rear_hub, q.get(C0), q.get(C1))
        .into_iter()
        .map(|(r, w)| [front.radius + l + r, w])
        .collect();
    let e = helicopter.engine.position_over_l;
    let mount = rigid(e) + q.get(B1) * fuselage.mode_engine;
    let sigma = front.radius + e * l;
    ModeShape {
        fuselage: fuselage_line,
        front_blade,
        rear_blade,
        engine: [sigma, mount + q.get(Wf)],
        engine_mount: [sigma, mount],
    }
}

/// Where the fuselage line of `shape` crosses zero deflection (σ, in): the nodes of its
/// motion, linearly interpolated between stations. A free-free bending mode has two.
pub fn fuselage_nodes(shape: &ModeShape) -> Vec<f64> {
    shape
        .fuselage
        .windows(2)
        .filter_map(|pair| {
            let ([s0, y0], [s1, y1]) = (pair[0], pair[1]);
            (y0 * y1 < 0.0 || (y1 == 0.0 && y0 != 0.0)).then(|| s0 + (s1 - s0) * y0 / (y0 - y1))
        })
        .collect()
}

/// Kinetic energy (∝ Σ m w²) of each component in a mode, from the displacement fields:
/// fuselage stations, the engine mass, and each rotor's blades with the blade mass not in the
/// station table at the hinge (PHYSICS.md §3).
pub fn energy_shares(helicopter: &Helicopter, q: &Coefficients) -> EnergyShares {
    let model = &helicopter.model;
    let fuselage: f64 = model
        .fuselage
        .stations
        .iter()
        .map(|s| s.mass * (q.get(B0) + q.get(B0bar) * s.s_over_l + q.get(B1) * s.mode).powi(2))
        .sum();
    let e = helicopter.engine.position_over_l;
    let engine = helicopter.engine.mass
        * (q.get(B0) + q.get(B0bar) * e + q.get(B1) * helicopter.fuselage.mode_engine + q.get(Wf))
            .powi(2);
    let rotor = |rotor: &Rotor, hub: f64, flap: f64, bend: f64| {
        let lengths = super::components::blade_element_lengths(rotor);
        let blades = f64::from(rotor.blades);
        let distributed: f64 = rotor
            .stations
            .iter()
            .zip(&lengths)
            .map(|(s, dr)| s.mass * dr)
            .sum();
        let stations: f64 = rotor
            .stations
            .iter()
            .zip(&lengths)
            .map(|(s, dr)| s.mass * dr * (hub + flap * s.r / rotor.radius + bend * s.mode).powi(2))
            .sum();
        blades * ((rotor.blade_mass - distributed).max(0.0) * hub * hub + stations)
    };
    let rotors = rotor(
        &model.rotor.front,
        q.front_hub(helicopter),
        q.get(A0),
        q.get(A1),
    ) + rotor(
        &model.rotor.rear,
        q.rear_hub(helicopter),
        q.get(C0),
        q.get(C1),
    );
    let total = fuselage + engine + rotors;
    if total > 0.0 {
        EnergyShares {
            fuselage: fuselage / total,
            rotors: rotors / total,
            engine: engine / total,
        }
    } else {
        EnergyShares {
            fuselage: 0.0,
            rotors: 0.0,
            engine: 0.0,
        }
    }
}

/// An uncoupled component mode of the paper's model (PHYSICS.md §13's uncoupled curves): the
/// coordinates it moves and its own frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Component {
    /// Rigid flapping of both rotors' blades, a0 and c0: Ω.
    Flapping,
    /// First bending of both rotors' blades, a1 and c1: √(ω_1² + K Ω²).
    BladeBending,
    /// Fuselage bending b1: ω_f1.
    FuselageBending,
    /// The engine on its mount w_f: ω_e.
    Engine,
}

impl Component {
    /// The components of the elastic modes (the rigid b0, b̄0 are no component mode).
    pub const ALL: [Self; 4] = [
        Self::Flapping,
        Self::BladeBending,
        Self::FuselageBending,
        Self::Engine,
    ];

    /// The coordinates the component moves.
    pub const fn coordinates(self) -> &'static [super::Coordinate] {
        match self {
            Self::Flapping => &[A0, C0],
            Self::BladeBending => &[A1, C1],
            Self::FuselageBending => &[B1],
            Self::Engine => &[Wf],
        }
    }

    /// What it is called.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Flapping => "blade flapping",
            Self::BladeBending => "blade bending",
            Self::FuselageBending => "fuselage bending",
            Self::Engine => "engine on its mount",
        }
    }

    /// The uncoupled frequency, rad/s (of the front rotor for the blades' components).
    pub fn frequency(self, helicopter: &Helicopter, parameters: &super::Parameters) -> f64 {
        let omega = parameters.rotor_speed;
        match self {
            Self::Flapping => omega,
            Self::BladeBending => helicopter
                .front
                .rotating_bending_frequency(omega, parameters.southwell_front),
            Self::FuselageBending => parameters.fuselage_bending_frequency,
            Self::Engine => helicopter.engine.mount_frequency,
        }
    }

    /// The part of `q` in this component: its coordinates kept, the others zero.
    pub fn part(self, q: &Coefficients) -> Coefficients {
        let mut part = [0.0; super::DOF];
        for c in self.coordinates() {
            part[c.index()] = q.get(*c);
        }
        Coefficients(part)
    }

    /// The component a mode is mostly made of: the largest Σ M_ii q_i² over its coordinates
    /// (the kinetic energy each would have alone), ties to the first in [`Component::ALL`].
    pub fn dominant(helicopter: &Helicopter, q: &Coefficients) -> Self {
        let own = |c: Self| -> f64 {
            c.coordinates()
                .iter()
                .map(|x| helicopter.mass[(x.index(), x.index())] * q.get(*x).powi(2))
                .sum()
        };
        Self::ALL
            .into_iter()
            .fold((Self::Flapping, f64::NEG_INFINITY), |(best, e), c| {
                let energy = own(c);
                if energy > e { (c, energy) } else { (best, e) }
            })
            .0
    }
}
