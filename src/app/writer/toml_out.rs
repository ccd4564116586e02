//! A draft written out as a lesson file (docs/LESSONS.md): the step's recorded state as its
//! `set`, its answer rule as `expect` with the same quantity as the value `{expected}`.

use std::collections::BTreeMap;

use serde::Serialize;

use super::{Draft, DraftStep, Recorded, Rule, highlight_name};
use crate::model::Absorber;
use crate::solver::response::{HubForces, LoadCase, Method};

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
    expect: Option<ExpectFile>,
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
}

#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
enum ExpectFile {
    Number {
        value: QuantityFile,
        unit: &'static str,
        tolerance: f64,
        what: String,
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
        let expect = expect_of(step.rule, &step.recorded);
        let values = expect
            .iter()
            .map(|ExpectFile::Number { value, .. }| (EXPECTED, value.clone()))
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
fn expect_of(rule: Rule, recorded: &Recorded) -> Option<ExpectFile> {
    let (value, unit, what) = match rule {
        Rule::OnDemand => return None,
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
    fn tolerance(self) -> f64 {
        match self {
            Self::OnDemand => 0.0,
            Self::Frequency { tolerance, .. }
            | Self::Crossing { tolerance, .. }
            | Self::Response { tolerance, .. } => tolerance,
        }
    }
}
