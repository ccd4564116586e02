//! A draft written out as a lesson file (docs/LESSONS.md): the step's recorded state as its
//! `set`, its answer rule as `expect` with the same quantity as the value `{expected}`.

use std::collections::BTreeMap;

use serde::Serialize;

use super::{Draft, DraftClaim, DraftQuantity, DraftStep, Recorded, Rule, highlight_name};
use crate::lessons::{Hub, Slider};
use crate::model::Absorber;
use crate::solver::response::{HubForces, LoadCase, Method};
use crate::solver::{Coordinate, Symmetry};

#[derive(Serialize)]
struct LessonFile<'a> {
    name: &'a str,
    title: &'a str,
    preset: &'a str,
    step: Vec<StepFile<'a>>,
}

#[derive(Serialize)]
struct StepFile<'a> {
    title: &'a str,
    text: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    brief: Option<&'a str>,
    look: &'a str,
    highlight: Vec<&'static str>,
    question: &'a str,
    answer: &'a str,
    set: SetFile,
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    values: BTreeMap<&'static str, QuantityFile>,
    #[serde(skip_serializing_if = "Option::is_none")]
    expect: Option<ExpectFile<'a>>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    claims: Vec<ClaimFile>,
}

/// A lesson step's `set` (the lessons' `Settings`), everything recorded.
#[derive(Serialize)]
struct SetFile {
    omega: f64,
    fuselage_frequency: f64,
    southwell: f64,
    case: LoadCase,
    #[serde(skip_serializing_if = "Option::is_none")]
    hub_forces: Option<HubForces>,
    #[serde(skip_serializing_if = "Option::is_none")]
    mode: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    forcing_frequency: Option<f64>,
    method: Method,
    #[serde(skip_serializing_if = "Option::is_none")]
    absorber: Option<Absorber>,
    #[serde(skip_serializing_if = "Option::is_none")]
    blades: Option<u32>,
}

/// The lessons' quantities a rule is judged by.
#[derive(Clone, Serialize)]
#[serde(tag = "quantity", rename_all = "snake_case")]
enum QuantityFile {
    Frequency {
        mode: usize,
    },
    Crossing {
        mode: usize,
        n: f64,
        from: f64,
        to: f64,
    },
    Response {
        case: LoadCase,
        #[serde(skip_serializing_if = "Option::is_none")]
        hub_forces: Option<HubForces>,
        frequency: f64,
    },
    Harmonic {
        n: f64,
    },
    UncoupledFuselage,
    UncoupledBlade,
    Participation {
        mode: usize,
        hub: Hub,
    },
    Share {
        mode: usize,
        coordinate: Coordinate,
    },
    Value {
        value: f64,
    },
}

/// A lesson's claim, of the kinds the writer states.
#[derive(Serialize)]
#[serde(tag = "claim", rename_all = "snake_case")]
enum ClaimFile {
    Within {
        a: QuantityFile,
        b: QuantityFile,
        percent: f64,
    },
    Differs {
        a: QuantityFile,
        b: QuantityFile,
        percent: f64,
    },
    Greater {
        a: QuantityFile,
        b: QuantityFile,
    },
    Less {
        a: QuantityFile,
        b: QuantityFile,
    },
    Rises {
        quantity: QuantityFile,
        from: SliderFile,
        to: SliderFile,
    },
    Falls {
        quantity: QuantityFile,
        from: SliderFile,
        to: SliderFile,
    },
    Dominant {
        mode: usize,
        coordinate: Coordinate,
    },
    ModeSymmetry {
        mode: usize,
        symmetry: Symmetry,
    },
    Peak {
        case: LoadCase,
        between: [f64; 2],
        present: bool,
    },
}

/// One slider's value, as a claim's state (`{ fuselage_frequency = 110.0 }`).
#[derive(Serialize)]
struct SliderFile {
    #[serde(skip_serializing_if = "Option::is_none")]
    omega: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    fuselage_frequency: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    southwell: Option<f64>,
}

/// A choice's option.
#[derive(Serialize)]
struct OptionFile<'a> {
    label: &'a str,
    claim: ClaimFile,
}

#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
enum ExpectFile<'a> {
    Number {
        value: QuantityFile,
        unit: &'static str,
        tolerance: f64,
        what: String,
    },
    Choice {
        what: &'a str,
        options: Vec<OptionFile<'a>>,
    },
}

/// The name a step's answer prints its rule's value by: `{expected}`.
pub const EXPECTED: &str = "expected";

impl Draft {
    /// The draft as a lesson file's TOML (read back by [`crate::lessons::Lesson::from_toml`],
    /// which refuses it as it would a file).
    pub fn to_toml(&self) -> Result<String, String> {
        let file = LessonFile {
            name: &self.name,
            title: &self.title,
            preset: &self.preset,
            step: self.steps.iter().map(StepFile::of).collect(),
        };
        toml::to_string(&file).map_err(|e| e.to_string())
    }
}

impl<'a> StepFile<'a> {
    fn of(step: &'a DraftStep) -> Self {
        let expect = expect_of(&step.rule, &step.recorded);
        let values = expect
            .iter()
            .filter_map(|e| match e {
                ExpectFile::Number { value, .. } => Some((EXPECTED, value.clone())),
                ExpectFile::Choice { .. } => None,
            })
            .collect();
        Self {
            title: &step.title,
            text: &step.text,
            brief: Some(step.brief.as_str()).filter(|b| !b.trim().is_empty()),
            look: &step.look,
            highlight: step.highlight.iter().map(|p| highlight_name(*p)).collect(),
            question: &step.question,
            answer: &step.answer,
            set: SetFile::of(&step.recorded),
            values,
            expect,
            claims: step
                .claims
                .iter()
                .map(|c| ClaimFile::of(c, &step.recorded))
                .collect(),
        }
    }
}

impl QuantityFile {
    fn of(q: DraftQuantity, recorded: &Recorded) -> Self {
        match q {
            DraftQuantity::Frequency { mode } => Self::Frequency { mode },
            DraftQuantity::Harmonic { n } => Self::Harmonic { n },
            DraftQuantity::UncoupledFuselage => Self::UncoupledFuselage,
            DraftQuantity::UncoupledBlade => Self::UncoupledBlade,
            DraftQuantity::Response { frequency } => Self::Response {
                case: recorded.case,
                hub_forces: recorded.hub_forces,
                frequency,
            },
            DraftQuantity::Participation { mode, hub } => Self::Participation { mode, hub },
            DraftQuantity::Share { mode, coordinate } => Self::Share { mode, coordinate },
            DraftQuantity::Value { value } => Self::Value { value },
        }
    }
}

impl SliderFile {
    fn of(vary: Slider, value: f64) -> Self {
        let only = |s: Slider| (s == vary).then_some(value);
        Self {
            omega: only(Slider::Omega),
            fuselage_frequency: only(Slider::FuselageFrequency),
            southwell: only(Slider::Southwell),
        }
    }
}

impl ClaimFile {
    /// A drafted claim as the lesson's, its response in the step's load case.
    fn of(claim: &DraftClaim, recorded: &Recorded) -> Self {
        let q = |q: &DraftQuantity| QuantityFile::of(*q, recorded);
        match claim {
            DraftClaim::Within { a, b, percent } => Self::Within {
                a: q(a),
                b: q(b),
                percent: *percent,
            },
            DraftClaim::Differs { a, b, percent } => Self::Differs {
                a: q(a),
                b: q(b),
                percent: *percent,
            },
            DraftClaim::Greater { a, b } => Self::Greater { a: q(a), b: q(b) },
            DraftClaim::Less { a, b } => Self::Less { a: q(a), b: q(b) },
            DraftClaim::Rises {
                quantity,
                vary,
                from,
                to,
            } => Self::Rises {
                quantity: q(quantity),
                from: SliderFile::of(*vary, *from),
                to: SliderFile::of(*vary, *to),
            },
            DraftClaim::Falls {
                quantity,
                vary,
                from,
                to,
            } => Self::Falls {
                quantity: q(quantity),
                from: SliderFile::of(*vary, *from),
                to: SliderFile::of(*vary, *to),
            },
            DraftClaim::Dominant { mode, coordinate } => Self::Dominant {
                mode: *mode,
                coordinate: *coordinate,
            },
            DraftClaim::ModeSymmetry { mode, symmetry } => Self::ModeSymmetry {
                mode: *mode,
                symmetry: *symmetry,
            },
            DraftClaim::Peak { from, to, present } => Self::Peak {
                case: recorded.case,
                between: [*from, *to],
                present: *present,
            },
        }
    }
}

impl SetFile {
    fn of(recorded: &Recorded) -> Self {
        Self {
            omega: recorded.omega,
            fuselage_frequency: recorded.fuselage_frequency,
            southwell: recorded.southwell,
            case: recorded.case,
            hub_forces: recorded.hub_forces,
            mode: recorded.mode,
            forcing_frequency: recorded.forcing_frequency,
            method: recorded.method,
            absorber: recorded.absorber,
            blades: recorded.blades,
        }
    }
}

/// The rule as a lesson's `expect`: a crossing is looked for within half to one and a half
/// times the recorded Ω; a response is in the step's load case.
fn expect_of<'a>(rule: &'a Rule, recorded: &Recorded) -> Option<ExpectFile<'a>> {
    let (value, unit, what) = match *rule {
        Rule::OnDemand => return None,
        Rule::Choice {
            ref what,
            ref options,
        } => {
            return Some(ExpectFile::Choice {
                what,
                options: options
                    .iter()
                    .map(|o| OptionFile {
                        label: &o.label,
                        claim: ClaimFile::of(&o.claim, recorded),
                    })
                    .collect(),
            });
        }
        Rule::Frequency { mode, .. } => (
            QuantityFile::Frequency { mode },
            "rad/s",
            format!("mode {mode}'s natural frequency is"),
        ),
        Rule::Crossing { mode, n, .. } => (
            QuantityFile::Crossing {
                mode,
                n: f64::from(n),
                from: 0.5 * recorded.omega,
                to: 1.5 * recorded.omega,
            },
            "rad/s",
            format!("mode {mode} reaches {n}P at Ω ="),
        ),
        Rule::Response { frequency, .. } => (
            QuantityFile::Response {
                case: recorded.case,
                hub_forces: recorded.hub_forces,
                frequency,
            },
            "in/lb",
            format!("the cockpit amplitude at {frequency} rad/s is"),
        ),
    };
    Some(ExpectFile::Number {
        value,
        unit,
        tolerance: rule.tolerance(),
        what,
    })
}

impl Rule {
    /// The tolerance of the answer, %.
    fn tolerance(&self) -> f64 {
        match *self {
            Self::OnDemand | Self::Choice { .. } => 0.0,
            Self::Frequency { tolerance, .. }
            | Self::Crossing { tolerance, .. }
            | Self::Response { tolerance, .. } => tolerance,
        }
    }
}
