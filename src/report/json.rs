//! The CLI's JSON documents (docs/CLI.md): one type a subcommand, whatever the model (the
//! paper's eight coordinates, the given modes with absorbers, the N-mode synthesis), so that a
//! script written against one model reads the next. What a richer model adds is an optional
//! key; `model` says which model it is. The JSON Schemas in docs/schemas/ are generated from
//! these types ([`super::schemas::schema_text`]).
//!
//! The solver's own records (a response point, a tracked curve …) are written as the solver
//! serializes them, and their schemas are derived on the solver's types themselves (with
//! `#[schemars(deny_unknown_fields)]`, so the schema refuses a key serde does not write without
//! changing what the app's saved state accepts); tests/schemas.rs holds them to the output.

use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};
use serde::Serialize;
use serde::ser::SerializeMap as _;

use crate::solver::campbell::{Campbell, Intersection, PerRevLine, UncoupledCurves};
use crate::solver::response::{ModalTerm, Peak, ResponseCurve, ResponsePoint, ResponseSettings};
use crate::solver::sweep::{Crossing, TrackedCurve, TrackedSweep, Veering};
use crate::solver::synthesis::{BendingModes, SynthesisModes};
use crate::solver::{Condition, Layout, Modes, Parameters, Symmetry};

/// A subcommand's document: the model it was solved on, then its own keys (its schema:
/// [`document_schema`]).
#[derive(Serialize)]
pub struct Document<T> {
    /// Which model the results are of.
    pub model: ModelJson,
    #[serde(flatten)]
    pub body: T,
}

/// `body` with `model` above it, as JSON text.
pub fn document<T: Serialize>(model: ModelJson, body: T) -> String {
    super::to_json(&Document { model, body })
}

/// Which coupled model a document is of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ModelKind {
    /// The paper's eight coordinates b0 … wf.
    Paper,
    /// The model's given modes with its absorbers (PHYSICS.md §21).
    GivenModesWithAbsorbers,
    /// N bending modes per component from the structural tables (PHYSICS.md §19).
    NMode,
}

/// The model a document is of, and its generalized coordinates.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModelJson {
    pub kind: ModelKind,
    /// N_f, N_F, N_R of the N-mode model.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bending_modes: Option<BendingModesJson>,
    /// The number of absorbers (coordinates z1, z2, …).
    pub absorbers: usize,
    /// The coordinates' names in order (b0, b0bar, a0, c0, b1, …, wf, z1, …): the keys of
    /// `coefficients` and the meaning of a `dominant` index.
    pub coordinates: Vec<String>,
    /// Where each coordinate sits (not written: `coordinates` says it).
    #[serde(skip)]
    pub layout: Layout,
}

/// Bending modes per component.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BendingModesJson {
    pub fuselage: usize,
    pub front: usize,
    pub rear: usize,
}

impl ModelJson {
    /// The paper's eight coordinates.
    pub fn paper() -> Self {
        Self::new(Layout::PAPER, None)
    }

    /// The model of `layout`: the N-mode model of `counts` where given, else the given modes
    /// (the paper's where there is no absorber).
    pub fn new(layout: Layout, counts: Option<BendingModes>) -> Self {
        let kind = match counts {
            Some(_) => ModelKind::NMode,
            None if layout.absorbers > 0 => ModelKind::GivenModesWithAbsorbers,
            None => ModelKind::Paper,
        };
        Self {
            kind,
            bending_modes: counts.map(|n| BendingModesJson {
                fuselage: n.fuselage,
                front: n.front,
                rear: n.rear,
            }),
            absorbers: layout.absorbers,
            coordinates: (0..layout.count()).map(|i| layout.name(i).0).collect(),
            layout,
        }
    }
}

/// Values keyed by coordinate name, in the coordinates' order.
#[derive(Debug, Clone, PartialEq)]
pub struct CoordinateValues(pub Vec<(String, f64)>);

impl CoordinateValues {
    /// `values[i]` named by `layout`'s coordinate i.
    pub fn of(layout: Layout, values: &[f64]) -> Self {
        Self(
            values
                .iter()
                .enumerate()
                .map(|(i, &x)| (layout.name(i).0, x))
                .collect(),
        )
    }
}

impl Serialize for CoordinateValues {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (name, x) in &self.0 {
            map.serialize_entry(name, x)?;
        }
        map.end()
    }
}

impl JsonSchema for CoordinateValues {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "CoordinateValues".into()
    }

    fn json_schema(_: &mut SchemaGenerator) -> Schema {
        // Keyed by `model.coordinates`, whose names depend on the model.
        json_schema!({
            "type": "object",
            "additionalProperties": { "type": "number", "format": "double" }
        })
    }
}

/// `tandem modes`: the elastic modes at one rotor speed.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModesJson {
    pub title: String,
    /// Ω, rad/s.
    pub omega: f64,
    /// ω_f1, rad/s, where the model takes it as given (not the N-mode model's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fuselage_bending_frequency: Option<f64>,
    /// K of the front blades, where given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub southwell_front: Option<f64>,
    /// K of the rear blades, where given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub southwell_rear: Option<f64>,
    /// Zero-frequency modes not listed (rigid body; and the flapping at Ω = 0).
    pub rigid_body_modes: usize,
    pub modes: Vec<ModeJson>,
}

/// One elastic mode.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModeJson {
    /// The paper's mode number (from 3 at Ω = 0, where modes 1–2 have zero frequency).
    pub number: usize,
    /// ω_r, rad/s.
    pub frequency: f64,
    pub frequency_hz: f64,
    /// ω_r/Ω; null at Ω = 0.
    pub per_rev: Option<f64>,
    pub symmetry: Symmetry,
    /// qᵀ M q in this normalization (1 where the modes are M-orthonormal).
    pub generalized_mass: f64,
    /// The coordinate set to 1 (the paper's b1, or the largest where b1 is negligible);
    /// absent where the mode is M-orthonormal instead, its largest coefficient positive.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub normalized_by: Option<String>,
    /// The coordinate with the largest share M_ii q_i², where the model says.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dominant: Option<String>,
    /// q, keyed by coordinate name (`model.coordinates`).
    pub coefficients: CoordinateValues,
}

impl ModesJson {
    /// The paper's modes, normalized as Table II.
    pub fn paper(title: &str, modes: &Modes) -> Self {
        let p = &modes.parameters;
        let list = modes
            .elastic
            .iter()
            .map(|mode| ModeJson {
                generalized_mass: mode.generalized_mass,
                normalized_by: Some(mode.normalized_by.name().to_owned()),
                ..ModeJson::at(
                    p.rotor_speed,
                    (mode.number, mode.frequency, mode.symmetry),
                    CoordinateValues::of(Layout::PAPER, &mode.coefficients.0),
                )
            })
            .collect();
        Self::of(
            title,
            p.rotor_speed,
            Some(p),
            modes.rigid_body_count(),
            list,
        )
    }

    /// A synthesis's modes (M-orthonormal) in `layout`'s coordinates; `given` the parameters
    /// of the given modes (none for the N-mode model, whose modes are from the structure).
    pub fn synthesis(
        title: &str,
        layout: Layout,
        modes: &SynthesisModes,
        given: Option<&Parameters>,
    ) -> Self {
        let omega = modes.rotor_speed;
        let first = Condition::of(omega).first_mode_number();
        let list = modes
            .elastic
            .iter()
            .enumerate()
            .map(|(i, mode)| ModeJson {
                dominant: Some(layout.name(mode.dominant).0),
                ..ModeJson::at(
                    omega,
                    (first + i, mode.frequency, mode.symmetry),
                    CoordinateValues::of(layout, &mode.coefficients),
                )
            })
            .collect();
        Self::of(title, omega, given, modes.rigid_body.len(), list)
    }

    fn of(
        title: &str,
        omega: f64,
        given: Option<&Parameters>,
        rigid_body_modes: usize,
        modes: Vec<ModeJson>,
    ) -> Self {
        Self {
            title: title.to_owned(),
            omega,
            fuselage_bending_frequency: given.map(|p| p.fuselage_bending_frequency),
            southwell_front: given.map(|p| p.southwell_front),
            southwell_rear: given.map(|p| p.southwell_rear),
            rigid_body_modes,
            modes,
        }
    }
}

impl ModeJson {
    /// Mode `number` of `frequency` at rotor speed `omega`, M-orthonormal.
    fn at(
        omega: f64,
        (number, frequency, symmetry): (usize, f64, Symmetry),
        coefficients: CoordinateValues,
    ) -> Self {
        Self {
            number,
            frequency,
            frequency_hz: super::hertz(frequency),
            per_rev: super::per_rev(frequency, omega),
            symmetry,
            generalized_mass: 1.0,
            normalized_by: None,
            dominant: None,
            coefficients,
        }
    }
}

/// `tandem modes --bending-modes N --exact-blades`: each coupled frequency with the blades by
/// the Southwell form and recomputed at Ω.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ExactModesJson {
    pub title: String,
    pub omega: f64,
    pub modes: Vec<ExactModeJson>,
}

#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ExactModeJson {
    pub number: usize,
    pub southwell_rad_s: f64,
    pub exact_rad_s: f64,
    /// 100 (southwell/exact − 1).
    pub southwell_error_percent: f64,
}

impl ExactModesJson {
    /// The pairs of frequencies at `omega`, numbered as the paper's modes.
    pub fn new(title: String, omega: f64, southwell: &[f64], exact: &[f64]) -> Self {
        let first = Condition::of(omega).first_mode_number();
        let modes = southwell
            .iter()
            .zip(exact)
            .enumerate()
            .map(|(i, (&s, &x))| ExactModeJson {
                number: first + i,
                southwell_rad_s: s,
                exact_rad_s: x,
                southwell_error_percent: 100.0 * (s / x - 1.0),
            })
            .collect();
        Self {
            title,
            omega,
            modes,
        }
    }
}

/// `tandem campbell --bending-modes N --exact-blades`: the coupled frequencies (ascending, not
/// tracked) at each rotor speed, the blades by the Southwell form and exact.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ExactCampbellJson {
    pub title: String,
    pub rotor_speeds: Vec<f64>,
    /// southwell[k]: the frequencies at rotor_speeds[k], rad/s.
    pub southwell: Vec<Vec<f64>>,
    pub exact: Vec<Vec<f64>>,
}

/// `tandem convergence`: the lowest coupled frequencies with 1, 2, … modes per component.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConvergenceJson {
    pub title: String,
    pub omega: f64,
    pub rows: Vec<ConvergenceRow>,
}

#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConvergenceRow {
    pub modes_per_component: usize,
    /// The lowest elastic frequencies, rad/s, ascending.
    pub frequencies: Vec<f64>,
}

/// `tandem matrix`: the paper's reduced matrix A13 of its model; the synthesis's M, K₀ and K₂
/// (K(Ω) = K₀ + Ω² K₂) of any other, in `model.coordinates`' order.
#[derive(Serialize, JsonSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct MatrixJson {
    pub omega: f64,
    /// The paper's model: the order of A13's rows and columns (A16's at Ω > 0, A17's at rest).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub order: Option<Vec<String>>,
    /// The paper's model: A13 = S, row by row.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rows: Option<Vec<Vec<f64>>>,
    /// The synthesis: M.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass: Option<Vec<Vec<f64>>>,
    /// The synthesis: K₀.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stiffness_at_rest: Option<Vec<Vec<f64>>>,
    /// The synthesis: K₂.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stiffness_per_omega_squared: Option<Vec<Vec<f64>>>,
}

/// `tandem response`.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ResponseJson<'a> {
    /// The load case, I–V.
    pub case: &'static str,
    pub omega: f64,
    pub settings: &'a ResponseSettings,
    /// g_h.
    pub damping: f64,
    pub points: Vec<PointJson<'a>>,
    /// The paper's numbers of the modes summed.
    pub mode_numbers: &'a [usize],
    pub peaks: Vec<Peak>,
}

/// One forcing frequency: the response and each mode's term.
#[derive(Serialize, JsonSchema)]
// The schema's only: serde does not support deny_unknown_fields beside `flatten`.
#[schemars(deny_unknown_fields)]
pub struct PointJson<'a> {
    #[serde(flatten)]
    pub point: &'a ResponsePoint,
    pub modes: Vec<TermJson<'a>>,
}

/// One mode's term of a response point: its paper's number and the solver's term.
#[derive(Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct TermJson<'a> {
    pub number: usize,
    #[serde(flatten)]
    pub term: &'a ModalTerm,
}

impl<'a> ResponseJson<'a> {
    pub fn new(omega: f64, curve: &'a ResponseCurve, peaks: Vec<Peak>) -> Self {
        let points = curve
            .points
            .iter()
            .enumerate()
            .map(|(i, point)| PointJson {
                point,
                modes: curve
                    .mode_numbers
                    .iter()
                    .zip(curve.terms_at(i))
                    .map(|(&number, term)| TermJson { number, term })
                    .collect(),
            })
            .collect();
        Self {
            case: curve.settings.case.name(),
            omega,
            settings: &curve.settings,
            damping: curve.damping,
            points,
            mode_numbers: &curve.mode_numbers,
            peaks,
        }
    }
}

/// `tandem forced`.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ForcedJson<'a> {
    /// ω, rad/s.
    pub frequency: f64,
    pub omega: f64,
    /// The response at the station.
    pub station: &'a ResponsePoint,
    /// Every coordinate's amplitude and phase per unit force, in `model.coordinates`' order.
    pub coordinates: Vec<CoordinateJson>,
    /// Each mode's share of the motion's modal energy, largest first.
    pub shares: Vec<ShareJson>,
}

#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CoordinateJson {
    pub coordinate: String,
    pub amplitude: f64,
    pub phase_degrees: f64,
}

#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShareJson {
    /// The paper's mode number.
    pub mode: usize,
    /// Its share, 0–1.
    pub share: f64,
}

/// `tandem campbell`: tracked coupled frequencies against rotor speed.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CampbellJson<'a> {
    pub rotor_speeds: &'a [f64],
    pub curves: &'a [TrackedCurve],
    /// sorted[j][k]: the j-th lowest frequency at rotor_speeds[k], untracked.
    pub sorted: &'a [Vec<f64>],
    pub crossings: &'a [Crossing],
    pub veerings: &'a [Veering],
    pub uncoupled: &'a UncoupledCurves,
    pub per_rev: &'a [PerRevLine],
    pub intersections: &'a [Intersection],
}

impl<'a> From<&'a Campbell> for CampbellJson<'a> {
    fn from(c: &'a Campbell) -> Self {
        let t = &c.tracked;
        Self {
            rotor_speeds: &t.values,
            curves: &t.curves,
            sorted: &t.sorted,
            crossings: &t.crossings,
            veerings: &t.veerings,
            uncoupled: &c.uncoupled,
            per_rev: &c.per_rev,
            intersections: &c.intersections,
        }
    }
}

/// `tandem sweep`: tracked frequencies against a swept parameter.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepJson<'a> {
    /// fuselage-frequency or southwell.
    pub parameter: &'a str,
    pub omega: f64,
    pub values: &'a [f64],
    pub curves: &'a [TrackedCurve],
    pub sorted: &'a [Vec<f64>],
    pub crossings: &'a [Crossing],
    pub veerings: &'a [Veering],
}

impl<'a> SweepJson<'a> {
    pub fn new(parameter: &'a str, omega: f64, sweep: &'a TrackedSweep) -> Self {
        Self {
            parameter,
            omega,
            values: &sweep.values,
            curves: &sweep.curves,
            sorted: &sweep.sorted,
            crossings: &sweep.crossings,
            veerings: &sweep.veerings,
        }
    }
}
