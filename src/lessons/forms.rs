//! The lessons' tagged tables (a quantity, an answer's rule, a claim) as they are read: one
//! flat table of optional fields with its tag a plain enum, then checked: the fields its kind
//! needs, and none it does not take. Serde's internally tagged enums would buffer each table
//! first, and that buffering's reader was ~60 kB of the web bundle (docs/PERFORMANCE.md).

use serde::Deserialize;

use super::{Choice, Claim, Expect, Quantity, Settings, Slider};
use crate::solver::response::{HubForces, LoadCase};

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
    Southwell,
    Ratio,
    PercentApart,
    EngineShare,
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
    at: Option<Settings>,
}

impl TryFrom<QuantityForm> for Quantity {
    type Error = String;

    fn try_from(f: QuantityForm) -> Result<Self, String> {
        use QuantityKind as K;
        let given = [
            ("value", f.value.is_some()),
            ("mode", f.mode.is_some()),
            ("n", f.n.is_some()),
            ("case", f.case.is_some()),
            ("hub_forces", f.hub_forces.is_some()),
            ("frequency", f.frequency.is_some()),
            ("vary", f.vary.is_some()),
            ("from", f.from.is_some()),
            ("to", f.to.is_some()),
            ("a", f.a.is_some()),
            ("b", f.b.is_some()),
            ("at", f.at.is_some()),
        ];
        let takes: &[&str] = match f.quantity {
            K::Value => &["value"],
            K::Frequency | K::ThreeMode | K::EngineShare => &["mode", "at"],
            K::Harmonic => &["n", "at"],
            K::UncoupledFuselage | K::UncoupledBlade | K::Southwell => &["at"],
            K::UncoupledEngine => &[],
            K::Response => &["case", "hub_forces", "frequency", "at"],
            K::Stroke => &["case", "frequency", "at"],
            K::Crossing => &["mode", "n", "vary", "from", "to", "at"],
            K::Ratio | K::PercentApart => &["a", "b"],
        };
        only("quantity", &given, takes)?;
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
            K::EngineShare => Self::EngineShare {
                mode: need(f.mode, "mode")?,
                at,
            },
            K::Harmonic => Self::Harmonic {
                n: need(f.n, "n")?,
                at,
            },
            K::UncoupledFuselage => Self::UncoupledFuselage { at },
            K::UncoupledBlade => Self::UncoupledBlade { at },
            K::Southwell => Self::Southwell { at },
            K::UncoupledEngine => Self::UncoupledEngine,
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
            K::Ratio => Self::Ratio {
                a: need(f.a, "a")?,
                b: need(f.b, "b")?,
            },
            K::PercentApart => Self::PercentApart {
                a: need(f.a, "a")?,
                b: need(f.b, "b")?,
            },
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
            ("at", f.at.is_some()),
        ];
        let takes: &[&str] = match f.claim {
            ClaimKind::Within | ClaimKind::Differs => &["a", "b", "percent"],
            ClaimKind::Greater => &["a", "b"],
            ClaimKind::Symmetry => &["pattern", "at"],
        };
        only("claim", &given, takes)?;
        Ok(match f.claim {
            ClaimKind::Within => Self::Within {
                a: need(f.a, "a")?,
                b: need(f.b, "b")?,
                percent: need(f.percent, "percent")?,
            },
            ClaimKind::Differs => Self::Differs {
                a: need(f.a, "a")?,
                b: need(f.b, "b")?,
                percent: need(f.percent, "percent")?,
            },
            ClaimKind::Greater => Self::Greater {
                a: need(f.a, "a")?,
                b: need(f.b, "b")?,
            },
            ClaimKind::Symmetry => Self::Symmetry {
                pattern: need(f.pattern, "pattern")?,
                at: f.at.unwrap_or_default(),
            },
        })
    }
}
