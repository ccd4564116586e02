//! Lessons: guided steps through the paper's findings, written as data (`assets/lessons/*.toml`)
//! so that a lecturer can write or translate one without touching Rust. Each step sets the
//! sliders, says what to look at, asks a question with its answer, and states claims that
//! [`check`] evaluates against the solver — a lesson cannot say what the model does not show
//! (`tests/lessons.rs` checks every shipped step).

mod forms;
mod parts;
mod quantity;
mod render;
mod settings;

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::solver::response::{HubForces, LoadCase};
use crate::solver::{Coordinate, Helicopter, Symmetry};

pub use self::quantity::{check, value_of};
pub use self::render::{
    Answer, Expected, Rendered, Verdict, judge, quote, render, render_step, typed_numbers,
};
pub use self::settings::{Hub, Look, Settings, Slider};

/// A lesson as written.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// Short name, as in a link (`#lesson=tn3849`).
    pub name: String,
    pub title: String,
    /// The preset the lesson is about.
    pub preset: String,
    #[serde(rename = "step")]
    pub steps: Vec<Step>,
}

/// One step.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    pub title: String,
    /// What is happening and why, two or three sentences.
    pub text: String,
    /// The text shortened for the projector view, at most [`BRIEF_CHARS`] characters (left
    /// out: the text).
    #[serde(default)]
    pub brief: Option<String>,
    /// What to look at.
    pub look: String,
    /// The panels the step points at: the app frames them, and a narrow screen or the
    /// projector view shows them.
    #[serde(default)]
    pub highlight: Vec<Look>,
    /// A question the student answers by moving a slider.
    pub question: String,
    /// Its worked answer, offered once the student has answered.
    pub answer: String,
    /// What the student's answer is checked against (by the solver, never the text).
    #[serde(default)]
    pub expect: Option<Expect>,
    /// The step's numbers by name, each a quantity the solver evaluates: the text, brief,
    /// question and answer print them as `{name}`, `{name:.2}` or `{name:e}`.
    #[serde(default)]
    pub values: BTreeMap<String, Quantity>,
    /// What the step sets.
    #[serde(default)]
    pub set: Settings,
    /// What the model must show for the text to be true.
    #[serde(default)]
    pub claims: Vec<Claim>,
}

/// A number the model gives, at the step's settings changed by `at`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "forms::QuantityForm")]
pub enum Quantity {
    /// A number as written.
    Value { value: f64 },
    /// Natural frequency of mode `mode` (numbered as in the paper), rad/s; with the settings'
    /// absorber, of the model with it (one mode more).
    Frequency {
        mode: usize,
        #[serde(default)]
        at: Settings,
    },
    /// The same in the three-mode analysis (modes 3–5).
    ThreeMode {
        mode: usize,
        #[serde(default)]
        at: Settings,
    },
    /// n times the rotor speed, rad/s.
    Harmonic {
        n: f64,
        #[serde(default)]
        at: Settings,
    },
    /// The uncoupled fuselage bending frequency ω_f1, rad/s.
    UncoupledFuselage {
        #[serde(default)]
        at: Settings,
    },
    /// The uncoupled rotating front blade, √(ω_1² + K Ω²), rad/s.
    UncoupledBlade {
        #[serde(default)]
        at: Settings,
    },
    /// The engine on its mount, ω_e, rad/s.
    UncoupledEngine,
    /// Cockpit amplitude for `case` at forcing frequency `frequency`, in/lb: the paper's modal
    /// sum, or the full one if the settings say so; with the settings' absorber.
    Response {
        case: LoadCase,
        /// Case V's forces (default [`HubForces::DEFAULT`]).
        #[serde(default)]
        hub_forces: HubForces,
        frequency: f64,
        #[serde(default)]
        at: Settings,
    },
    /// The stroke of the absorber (its motion relative to the fuselage) per unit force for
    /// `case` at forcing frequency `frequency`, in/lb, in the settings' method.
    Stroke {
        case: LoadCase,
        frequency: f64,
        #[serde(default)]
        at: Settings,
    },
    /// The highest cockpit amplitude for `case` between forcing frequencies `from` and `to`,
    /// in/lb (a peak's height), in the settings' method, with their absorber.
    PeakResponse {
        case: LoadCase,
        from: f64,
        to: f64,
        #[serde(default)]
        at: Settings,
    },
    /// The value within [from, to] of the slider `vary` (Ω by default) at which mode `mode`
    /// meets n Ω (bisection): the rotor speed of a crossing, or the ω_f1 or K that puts a mode
    /// there.
    Crossing {
        mode: usize,
        n: f64,
        #[serde(default)]
        vary: Slider,
        from: f64,
        to: f64,
        #[serde(default)]
        at: Settings,
    },
    /// The Southwell coefficient K of the front blades.
    Southwell {
        #[serde(default)]
        at: Settings,
    },
    /// a / b.
    Ratio { a: Box<Quantity>, b: Box<Quantity> },
    /// 100 |a / b − 1|, %.
    PercentApart { a: Box<Quantity>, b: Box<Quantity> },
    /// 100 (a / reference − 1), %: how far a lies above the reference (negative: below),
    /// measured from the reference.
    PercentFrom {
        a: Box<Quantity>,
        reference: Box<Quantity>,
    },
    /// |q_c| / max |q| of mode `mode`'s coefficients: 1 for its largest coordinate.
    Share {
        mode: usize,
        coordinate: Coordinate,
        #[serde(default)]
        at: Settings,
    },
    /// A mode's participation at a hub, φ_r(hub)² / M_r (1/lb-sec²/in): how much a unit force
    /// there drives the mode, and how much of it the hub's own motion shows.
    Participation {
        mode: usize,
        hub: Hub,
        #[serde(default)]
        at: Settings,
    },
    /// d(of)/d(vary) at the step's settings (a central difference): how fast a quantity
    /// moves with a slider.
    Slope { of: Box<Quantity>, vary: Slider },
    /// Rotor speed Ω, rad/s.
    RotorSpeed {
        #[serde(default)]
        at: Settings,
    },
    /// The structural damping g.
    StructuralDamping {
        #[serde(default)]
        at: Settings,
    },
    /// The step's absorber's mass, lb-sec²/in.
    AbsorberMass {
        #[serde(default)]
        at: Settings,
    },
    /// The step's absorber's tuning frequency, rad/s.
    AbsorberTuning {
        #[serde(default)]
        at: Settings,
    },
    /// The step's absorber's damping ratio ζ.
    AbsorberDamping {
        #[serde(default)]
        at: Settings,
    },
    /// The absorber's mass over the helicopter's (without it).
    AbsorberMassShare {
        #[serde(default)]
        at: Settings,
    },
    /// One of the step's own `values`, by name: a claim that checks the very number the
    /// words print (resolved when the lesson is read; a value cannot name another).
    Named { name: String },
}

/// The rule a student's answer is judged by.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "forms::ExpectForm")]
pub enum Expect {
    /// A number in `unit`, right within `tolerance` % of `value`. `what` leads the verdict:
    /// "mode 5 reaches 3P at" 31.1 rad/s.
    Number {
        value: Box<Quantity>,
        unit: String,
        tolerance: f64,
        what: String,
    },
    /// One of `options`: the right one is the one whose claim holds (exactly one must).
    Choice { options: Vec<Choice>, what: String },
}

/// An option of a choice and the claim that makes it the right one.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Choice {
    pub label: String,
    pub claim: Claim,
}

/// What must hold.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "forms::ClaimForm")]
pub enum Claim {
    /// a within `percent` of b.
    Within {
        a: Quantity,
        b: Quantity,
        percent: f64,
    },
    /// a more than `percent` away from b.
    Differs {
        a: Quantity,
        b: Quantity,
        percent: f64,
    },
    /// a greater than b: a lies above b.
    Greater { a: Quantity, b: Quantity },
    /// a less than b: a lies below b.
    Less { a: Quantity, b: Quantity },
    /// The quantity is larger in the state `to` than in the state `from` (each over the
    /// step's settings and the quantity's own).
    Rises {
        quantity: Quantity,
        from: Settings,
        to: Settings,
    },
    /// The quantity is smaller in the state `to` than in the state `from`.
    Falls {
        quantity: Quantity,
        from: Settings,
        to: Settings,
    },
    /// Mode `mode`'s largest coefficient is that of `coordinate`.
    Dominant {
        mode: usize,
        coordinate: Coordinate,
        #[serde(default)]
        at: Settings,
    },
    /// Mode `mode` is symmetric (`symmetry = "S"`) or antisymmetric (`"A"`).
    ModeSymmetry {
        mode: usize,
        symmetry: Symmetry,
        #[serde(default)]
        at: Settings,
    },
    /// The cockpit response in `case` has a peak (a local maximum) between `from` and `to`
    /// rad/s (`present = true`), or none (`false`): in the step's method, with its damping and
    /// absorber.
    Peak {
        case: LoadCase,
        from: f64,
        to: f64,
        present: bool,
        #[serde(default)]
        at: Settings,
    },
    /// The modes' S/A labels in ascending order, e.g. "SASASA".
    Symmetry {
        pattern: String,
        #[serde(default)]
        at: Settings,
    },
}

/// The outcome of one claim: whether it holds and what was compared.
#[derive(Debug, Clone, PartialEq)]
pub struct Checked {
    pub holds: bool,
    pub detail: String,
}

impl Lesson {
    /// Parses a lesson and checks it against the limits: a refusal names the step and the
    /// field and quotes at most [`QUOTED_CHARS`] characters of the input.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        if text.len() > MAX_LESSON_BYTES {
            return Err(format!(
                "a lesson is at most {} kB, this one is {} kB",
                MAX_LESSON_BYTES / 1000,
                text.len() / 1000
            ));
        }
        let lesson: Self = toml::from_str(text).map_err(|e| {
            // The step the error is in: the `[[step]]` headers before it.
            let step = e
                .span()
                .and_then(|span| text.get(..span.start))
                .map_or(0, |before| {
                    before.lines().filter(|l| l.trim() == "[[step]]").count()
                });
            let place = if step > 0 {
                format!("step {step}: ")
            } else {
                String::new()
            };
            format!("{place}{}", render::quote_within(e.message()))
        })?;
        let mut lesson = lesson;
        lesson.validate()?;
        for (k, step) in lesson.steps.iter_mut().enumerate() {
            step.resolve()
                .map_err(|e| format!("step {}, claims: {e}", k + 1))?;
        }
        Ok(lesson)
    }

    /// The limits: a name and title, 1 to [`MAX_STEPS`] steps, each text within its length,
    /// each `{name}` one of the step's values, a choice of 2 to 8 options, a tolerance within
    /// (0, 100) %.
    fn validate(&self) -> Result<(), String> {
        let long = |field: &str, text: &str, most: usize| {
            let n = text.chars().count();
            if n > most {
                Err(format!("{field}: at most {most} characters, got {n}"))
            } else {
                Ok(())
            }
        };
        long("name", &self.name, 60)?;
        long("title", &self.title, 120)?;
        if self.name.trim().is_empty() {
            return Err("name: must not be empty".into());
        }
        if self.steps.is_empty() || self.steps.len() > MAX_STEPS {
            return Err(format!(
                "step: 1 to {MAX_STEPS} steps, got {}",
                self.steps.len()
            ));
        }
        for (k, step) in self.steps.iter().enumerate() {
            let at = |field: &str| format!("step {}, {field}", k + 1);
            long(&at("title"), &step.title, 120)?;
            for (field, text, most) in [
                ("text", step.text.as_str(), 1500),
                ("brief", step.brief.as_deref().unwrap_or(""), BRIEF_CHARS),
                ("look", step.look.as_str(), 600),
                ("question", step.question.as_str(), 400),
                ("answer", step.answer.as_str(), 1000),
            ] {
                long(&at(field), text, most)?;
                render::names_known(text, &step.values)
                    .map_err(|e| format!("{}: {e}", at(field)))?;
            }
            if step.set.method.is_none() && step.depends_on_method() {
                return Err(format!(
                    "{}: the step's numbers depend on the response's method: set it \
                     (\"paper\" or \"full\")",
                    at("set.method")
                ));
            }
            match &step.expect {
                Some(Expect::Number { tolerance, .. })
                    if !(tolerance.is_finite() && *tolerance > 0.0 && *tolerance < 100.0) =>
                {
                    return Err(format!(
                        "{}: must be within (0, 100) %, got {tolerance}",
                        at("expect.tolerance")
                    ));
                }
                Some(Expect::Choice { options, .. }) if !(2..=8).contains(&options.len()) => {
                    return Err(format!(
                        "{}: 2 to 8 options, got {}",
                        at("expect.options"),
                        options.len()
                    ));
                }
                Some(Expect::Choice { options, .. }) => {
                    for option in options {
                        long(&at("expect.options.label"), &option.label, 60)?;
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }
}

/// The longest brief: two lines of the projector view's band at 1024 × 768.
pub const BRIEF_CHARS: usize = 170;
/// The most steps a lesson has.
pub const MAX_STEPS: usize = 40;
/// The largest lesson file.
pub const MAX_LESSON_BYTES: usize = 200_000;
/// The most characters of the input a refusal quotes.
pub const QUOTED_CHARS: usize = 60;

/// What in `lesson` the model on `helicopter` does not bear out: a step whose numbers or
/// question do not evaluate, a claim that does not hold (at most `most` of them, in order).
pub fn problems(lesson: &Lesson, helicopter: &Helicopter, most: usize) -> Vec<String> {
    let mut found = Vec::new();
    for (k, step) in lesson.steps.iter().enumerate() {
        if let Err(e) = render_step(helicopter, step) {
            found.push(format!("step {}: {e}", k + 1));
        }
        for (c, claim) in step.claims.iter().enumerate() {
            match check(helicopter, &step.set, claim) {
                Ok(checked) if checked.holds => {}
                Ok(checked) => found.push(format!(
                    "step {}, claim {}: does not hold ({})",
                    k + 1,
                    c + 1,
                    checked.detail
                )),
                Err(e) => found.push(format!("step {}, claim {}: {e}", k + 1, c + 1)),
            }
        }
        if found.len() >= most {
            break;
        }
    }
    found.truncate(most);
    found
}

/// The shipped lessons.
pub const SHIPPED: [&str; 4] = [
    include_str!("../../assets/lessons/tn3849.toml"),
    include_str!("../../assets/lessons/fixing-a-resonance.toml"),
    include_str!("../../assets/lessons/one-shaker.toml"),
    include_str!("../../assets/lessons/blade-count.toml"),
];
/// Their names, in the same order (the app's buttons; a test checks they match).
pub const NAMES: [&str; 4] = ["tn3849", "fixing-a-resonance", "one-shaker", "blade-count"];

/// A shipped lesson by name; one that does not parse says so (it is never skipped).
pub fn find(name: &str) -> Result<Lesson, String> {
    let text = NAMES
        .iter()
        .zip(SHIPPED)
        .find_map(|(n, text)| (*n == name).then_some(text))
        .ok_or_else(|| format!("no lesson named {}", quote(name)))?;
    let lesson =
        Lesson::from_toml(text).map_err(|e| format!("lesson {name:?} does not read: {e}"))?;
    if lesson.name == name {
        Ok(lesson)
    } else {
        Err(format!("lesson {name:?} calls itself {:?}", lesson.name))
    }
}
