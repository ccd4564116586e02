//! The lessons' tagged tables (a quantity, an answer's rule, a claim) as they are read: one
//! flat table of optional fields with its tag a plain enum, then checked: the fields its kind
//! needs, and none it does not take. Serde's internally tagged enums would buffer each table
//! first, and that buffering's reader was ~60 kB of the web bundle (docs/PERFORMANCE.md).

use serde::Deserialize;

use super::{Choice, Claim, Expect, Hub, Quantity, Settings, Slider};
use crate::solver::response::{HubForces, LoadCase};
use crate::solver::{Coordinate, Symmetry};

/// A field the kind needs.
fn need<T>(field: Option<T>, name: &str) -> Result<T, String> {
    field.ok_or_else(|| format!("missing field `{name}`"))
}

/// Refuses a field given (of `given`: name, whether present) that `takes` does not list.
fn only(tag: &str, given: &[(&str, bool)], takes: &[&str]) -> Result<(), String> {
    match given
        .iter()
        .find(|(name, present)| *present && !takes.contains(name))
    {
        Some((name, _)) => Err(format!(
            "unknown field `{name}`: this {tag} does not take it"
        )),
        None => Ok(()),
    }
}

#[derive(Clone, Copy, Deserialize)]
#[serde(rename_all = "snake_case")]
enum QuantityKind {
    Value,
    Frequency,
    ThreeMode,
    Harmonic,
    UncoupledFuselage,
    UncoupledBlade,
    UncoupledEngine,
    Response,
    Stroke,
    Crossing,
    PeakResponse,
    Southwell,
    Ratio,
    PercentApart,
    PercentFrom,
    Share,
    Participation,
    Slope,
    RotorSpeed,
    StructuralDamping,
    AbsorberMass,
    AbsorberTuning,
    AbsorberDamping,
    AbsorberMassShare,
    Named,
}

impl QuantityKind {
    /// The fields a quantity of this kind takes.
    fn takes(self) -> &'static [&'static str] {
        use QuantityKind as K;
        match self {
            K::Value => &["value"],
            K::Frequency | K::ThreeMode => &["mode", "at"],
            K::Share => &["mode", "coordinate", "at"],
            K::Participation => &["mode", "hub", "at"],
            K::Harmonic => &["n", "at"],
            K::UncoupledFuselage
            | K::UncoupledBlade
            | K::Southwell
            | K::RotorSpeed
            | K::AbsorberMass
            | K::AbsorberTuning
            | K::AbsorberDamping
            | K::AbsorberMassShare
            | K::StructuralDamping => &["at"],
            K::UncoupledEngine => &[],
            K::PercentFrom => &["a", "reference"],
            K::Slope => &["of", "vary"],
            K::Named => &["name"],
            K::Response => &["case", "hub_forces", "frequency", "at"],
            K::Stroke => &["case", "frequency", "at"],
            K::Crossing => &["mode", "n", "vary", "from", "to", "at"],
            K::PeakResponse => &["case", "from", "to", "at"],
            K::Ratio | K::PercentApart => &["a", "b"],
        }
    }
}

/// A [`Quantity`] as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct QuantityForm {
    quantity: QuantityKind,
    value: Option<f64>,
    mode: Option<usize>,
    n: Option<f64>,
    case: Option<LoadCase>,
    hub_forces: Option<HubForces>,
    frequency: Option<f64>,
    vary: Option<Slider>,
    from: Option<f64>,
    to: Option<f64>,
    a: Option<Box<Quantity>>,
    b: Option<Box<Quantity>>,
    reference: Option<Box<Quantity>>,
    of: Option<Box<Quantity>>,
    coordinate: Option<Coordinate>,
    hub: Option<Hub>,
    name: Option<String>,
    at: Option<Settings>,
}

impl QuantityForm {
    /// Each field's name, and whether it is given.
    fn given(&self) -> [(&'static str, bool); 17] {
        [
            ("value", self.value.is_some()),
            ("mode", self.mode.is_some()),
            ("n", self.n.is_some()),
            ("case", self.case.is_some()),
            ("hub_forces", self.hub_forces.is_some()),
            ("frequency", self.frequency.is_some()),
            ("vary", self.vary.is_some()),
            ("from", self.from.is_some()),
            ("to", self.to.is_some()),
            ("a", self.a.is_some()),
            ("b", self.b.is_some()),
            ("reference", self.reference.is_some()),
            ("of", self.of.is_some()),
            ("coordinate", self.coordinate.is_some()),
            ("hub", self.hub.is_some()),
            ("name", self.name.is_some()),
            ("at", self.at.is_some()),
        ]
    }
}

impl TryFrom<QuantityForm> for Quantity {
    type Error = String;

    fn try_from(f: QuantityForm) -> Result<Self, String> {
        use QuantityKind as K;
        let given = f.given();
        only("quantity", &given, f.quantity.takes())?;
        let at = f.at.unwrap_or_default();
        Ok(match f.quantity {
            K::Value => Self::Value {
                value: need(f.value, "value")?,
            },
            K::Frequency => Self::Frequency {
                mode: need(f.mode, "mode")?,
                at,
            },
            K::ThreeMode => Self::ThreeMode {
                mode: need(f.mode, "mode")?,
                at,
            },
            K::Share => Self::Share {
                mode: need(f.mode, "mode")?,
                coordinate: need(f.coordinate, "coordinate")?,
                at,
            },
            K::Participation => Self::Participation {
                mode: need(f.mode, "mode")?,
                hub: need(f.hub, "hub")?,
                at,
            },
            K::PercentFrom => Self::PercentFrom {
                a: need(f.a, "a")?,
                reference: need(f.reference, "reference")?,
            },
            K::Slope => Self::Slope {
                of: need(f.of, "of")?,
                vary: need(f.vary, "vary")?,
            },
            K::RotorSpeed => Self::RotorSpeed { at },
            K::StructuralDamping => Self::StructuralDamping { at },
            K::AbsorberMass => Self::AbsorberMass { at },
            K::AbsorberTuning => Self::AbsorberTuning { at },
            K::AbsorberDamping => Self::AbsorberDamping { at },
            K::AbsorberMassShare => Self::AbsorberMassShare { at },
            K::Named => Self::Named {
                name: need(f.name, "name")?,
            },
            K::Harmonic => Self::Harmonic {
                n: need(f.n, "n")?,
                at,
            },
            K::UncoupledFuselage => Self::UncoupledFuselage { at },
            K::UncoupledBlade => Self::UncoupledBlade { at },
            K::Southwell => Self::Southwell { at },
            K::UncoupledEngine => Self::UncoupledEngine,
            K::Response | K::Stroke | K::Crossing | K::PeakResponse => Self::swept(&f, at)?,
            K::Ratio | K::PercentApart => {
                let (a, b) = (need(f.a, "a")?, need(f.b, "b")?);
                if matches!(f.quantity, K::Ratio) {
                    Self::Ratio { a, b }
                } else {
                    Self::PercentApart { a, b }
                }
            }
        })
    }
}

impl Quantity {
    /// The quantities taken over a load case's response or a sweep.
    fn swept(f: &QuantityForm, at: Settings) -> Result<Self, String> {
        use QuantityKind as K;
        Ok(match f.quantity {
            K::Response => Self::Response {
                case: need(f.case, "case")?,
                hub_forces: f.hub_forces.unwrap_or_default(),
                frequency: need(f.frequency, "frequency")?,
                at,
            },
            K::Stroke => Self::Stroke {
                case: need(f.case, "case")?,
                frequency: need(f.frequency, "frequency")?,
                at,
            },
            K::Crossing => Self::Crossing {
                mode: need(f.mode, "mode")?,
                n: need(f.n, "n")?,
                vary: f.vary.unwrap_or_default(),
                from: need(f.from, "from")?,
                to: need(f.to, "to")?,
                at,
            },
            K::PeakResponse => Self::PeakResponse {
                case: need(f.case, "case")?,
                from: need(f.from, "from")?,
                to: need(f.to, "to")?,
                at,
            },
            _ => return Err("quantity: not a response or a sweep".to_owned()),
        })
    }
}

#[derive(Clone, Copy, Deserialize)]
#[serde(rename_all = "snake_case")]
enum ExpectKind {
    Number,
    Choice,
}

/// An [`Expect`] as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ExpectForm {
    kind: ExpectKind,
    value: Option<Box<Quantity>>,
    unit: Option<String>,
    tolerance: Option<f64>,
    options: Option<Vec<Choice>>,
    what: String,
}

impl TryFrom<ExpectForm> for Expect {
    type Error = String;

    fn try_from(f: ExpectForm) -> Result<Self, String> {
        let given = [
            ("value", f.value.is_some()),
            ("unit", f.unit.is_some()),
            ("tolerance", f.tolerance.is_some()),
            ("options", f.options.is_some()),
        ];
        Ok(match f.kind {
            ExpectKind::Number => {
                only("kind", &given, &["value", "unit", "tolerance"])?;
                Self::Number {
                    value: need(f.value, "value")?,
                    unit: need(f.unit, "unit")?,
                    tolerance: need(f.tolerance, "tolerance")?,
                    what: f.what,
                }
            }
            ExpectKind::Choice => {
                only("kind", &given, &["options"])?;
                Self::Choice {
                    options: need(f.options, "options")?,
                    what: f.what,
                }
            }
        })
    }
}

#[derive(Clone, Copy, Deserialize)]
#[serde(rename_all = "snake_case")]
enum ClaimKind {
    Within,
    Differs,
    Greater,
    Less,
    Rises,
    Falls,
    Dominant,
    ModeSymmetry,
    Peak,
    Symmetry,
}

/// A [`Claim`] as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ClaimForm {
    claim: ClaimKind,
    a: Option<Quantity>,
    b: Option<Quantity>,
    percent: Option<f64>,
    pattern: Option<String>,
    quantity: Option<Quantity>,
    from: Option<Settings>,
    to: Option<Settings>,
    mode: Option<usize>,
    coordinate: Option<Coordinate>,
    symmetry: Option<Symmetry>,
    case: Option<LoadCase>,
    between: Option<[f64; 2]>,
    present: Option<bool>,
    at: Option<Settings>,
}

impl TryFrom<ClaimForm> for Claim {
    type Error = String;

    fn try_from(f: ClaimForm) -> Result<Self, String> {
        let given = [
            ("a", f.a.is_some()),
            ("b", f.b.is_some()),
            ("percent", f.percent.is_some()),
            ("pattern", f.pattern.is_some()),
            ("quantity", f.quantity.is_some()),
            ("from", f.from.is_some()),
            ("to", f.to.is_some()),
            ("mode", f.mode.is_some()),
            ("coordinate", f.coordinate.is_some()),
            ("symmetry", f.symmetry.is_some()),
            ("case", f.case.is_some()),
            ("between", f.between.is_some()),
            ("present", f.present.is_some()),
            ("at", f.at.is_some()),
        ];
        let takes: &[&str] = match f.claim {
            ClaimKind::Within | ClaimKind::Differs => &["a", "b", "percent"],
            ClaimKind::Greater | ClaimKind::Less => &["a", "b"],
            ClaimKind::Rises | ClaimKind::Falls => &["quantity", "from", "to"],
            ClaimKind::Dominant => &["mode", "coordinate", "at"],
            ClaimKind::ModeSymmetry => &["mode", "symmetry", "at"],
            ClaimKind::Peak => &["case", "between", "present", "at"],
            ClaimKind::Symmetry => &["pattern", "at"],
        };
        only("claim", &given, takes)?;
        Ok(match f.claim {
            ClaimKind::Within | ClaimKind::Differs => {
                let (a, b) = (need(f.a, "a")?, need(f.b, "b")?);
                let percent = need(f.percent, "percent")?;
                if matches!(f.claim, ClaimKind::Within) {
                    Self::Within { a, b, percent }
                } else {
                    Self::Differs { a, b, percent }
                }
            }
            ClaimKind::Greater | ClaimKind::Less => {
                let (a, b) = (need(f.a, "a")?, need(f.b, "b")?);
                if matches!(f.claim, ClaimKind::Greater) {
                    Self::Greater { a, b }
                } else {
                    Self::Less { a, b }
                }
            }
            ClaimKind::Rises | ClaimKind::Falls => {
                let quantity = need(f.quantity, "quantity")?;
                let (from, to) = (need(f.from, "from")?, need(f.to, "to")?);
                if matches!(f.claim, ClaimKind::Rises) {
                    Self::Rises { quantity, from, to }
                } else {
                    Self::Falls { quantity, from, to }
                }
            }
            ClaimKind::Dominant => Self::Dominant {
                mode: need(f.mode, "mode")?,
                coordinate: need(f.coordinate, "coordinate")?,
                at: f.at.unwrap_or_default(),
            },
            ClaimKind::ModeSymmetry => Self::ModeSymmetry {
                mode: need(f.mode, "mode")?,
                symmetry: need(f.symmetry, "symmetry")?,
                at: f.at.unwrap_or_default(),
            },
            ClaimKind::Peak => {
                let [from, to] = need(f.between, "between")?;
                Self::Peak {
                    case: need(f.case, "case")?,
                    from,
                    to,
                    present: need(f.present, "present")?,
                    at: f.at.unwrap_or_default(),
                }
            }
            ClaimKind::Symmetry => Self::Symmetry {
                pattern: need(f.pattern, "pattern")?,
                at: f.at.unwrap_or_default(),
            },
        })
    }
}
