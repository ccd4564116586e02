//! Lessons: guided steps through the paper's findings, written as data (`assets/lessons/*.toml`)
//! so that a lecturer can write or translate one without touching Rust. Each step sets the
//! sliders, says what to look at, asks a question with its answer, and states claims that
//! [`check`] evaluates against the solver — a lesson cannot say what the model does not show
//! (`tests/lessons.rs` checks every shipped step).

mod forms;
mod quantity;
mod render;

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::model::Absorber;
use crate::solver::response::{HubForces, LoadCase, Method};
use crate::solver::{Coordinate, Helicopter, Parameters, Symmetry};

pub use self::quantity::{check, value_of};
pub use self::render::{
    Answer, Expected, Rendered, Verdict, judge, quote, render, render_step, typed_numbers,
};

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

/// Slider values and view a step sets; what it leaves out keeps the preset's value.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Settings {
    /// Rotor speed Ω, rad/s.
    pub omega: Option<f64>,
    /// Fuselage bending frequency ω_f1, rad/s.
    pub fuselage_frequency: Option<f64>,
    /// Southwell coefficient K of both rotors.
    pub southwell: Option<f64>,
    /// Structural damping g (left out: the preset's).
    pub structural_damping: Option<f64>,
    /// Load case of the response.
    pub case: Option<LoadCase>,
    /// Case V's hub forces.
    pub hub_forces: Option<HubForces>,
    /// The mode to show, by number.
    pub mode: Option<usize>,
    /// Show the forced motion at this forcing frequency, rad/s.
    pub forcing_frequency: Option<f64>,
    /// The response's method (left out: as it was; the claims' default, the paper's).
    pub method: Option<Method>,
    /// A tuned absorber on the fuselage (PHYSICS.md §21); left out, the model has none.
    pub absorber: Option<Absorber>,
    /// Blades on each rotor (p = q; each blade with the preset's mass and bending); left
    /// out, the preset's.
    pub blades: Option<u32>,
    /// A claim's quantity without the step's absorber (`at = { no_absorber = true }`).
    #[serde(default)]
    pub no_absorber: bool,
}

/// A panel a step points at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Look {
    Controls,
    Campbell,
    ModeShape,
    Response,
    /// Figs. 4–6 and the blade-passage trend.
    Trends,
}

impl Settings {
    /// The parameters of these settings, the others from `base`.
    pub fn parameters(&self, base: Parameters) -> Parameters {
        let mut p = base;
        if let Some(omega) = self.omega {
            p = p.with_rotor_speed(omega);
        }
        if let Some(w) = self.fuselage_frequency {
            p = p.with_fuselage_bending_frequency(w);
        }
        if let Some(k) = self.southwell {
            p = p.with_southwell(k);
        }
        if let Some(g) = self.structural_damping {
            p.structural_damping = g;
        }
        p
    }

    /// These settings with `base`'s where these leave them out.
    fn or(self, base: &Self) -> Self {
        // `no_absorber` holds through a merge unless these settings name an absorber.
        let no_absorber = self.no_absorber || (base.no_absorber && self.absorber.is_none());
        Self {
            omega: self.omega.or(base.omega),
            fuselage_frequency: self.fuselage_frequency.or(base.fuselage_frequency),
            southwell: self.southwell.or(base.southwell),
            structural_damping: self.structural_damping.or(base.structural_damping),
            case: self.case.or(base.case),
            hub_forces: self.hub_forces.or(base.hub_forces),
            mode: self.mode.or(base.mode),
            forcing_frequency: self.forcing_frequency.or(base.forcing_frequency),
            method: self.method.or(base.method),
            blades: self.blades.or(base.blades),
            absorber: if no_absorber {
                None
            } else {
                self.absorber.or(base.absorber)
            },
            no_absorber,
        }
    }

    /// The value these settings (over `base`'s) give the slider `vary`.
    fn slider(&self, base: Parameters, vary: Slider) -> f64 {
        let p = self.parameters(base);
        match vary {
            Slider::Omega => p.rotor_speed,
            Slider::FuselageFrequency => p.fuselage_bending_frequency,
            Slider::Southwell => p.southwell_front,
        }
    }

    /// These settings with the slider `vary` at `value`.
    fn with_slider(mut self, vary: Slider, value: f64) -> Self {
        match vary {
            Slider::Omega => self.omega = Some(value),
            Slider::FuselageFrequency => self.fuselage_frequency = Some(value),
            Slider::Southwell => self.southwell = Some(value),
        }
        self
    }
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

/// A hub, where a participation is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Hub {
    Front,
    Rear,
}

/// A quantity's own `at`, by reference or by mutable reference as the quantity is given
/// (one list of the kinds that take one, for [`Quantity::at`] and its shift).
macro_rules! own_at {
    ($quantity:expr) => {
        match $quantity {
            Quantity::Frequency { at, .. }
            | Quantity::ThreeMode { at, .. }
            | Quantity::Harmonic { at, .. }
            | Quantity::UncoupledFuselage { at }
            | Quantity::UncoupledBlade { at }
            | Quantity::Response { at, .. }
            | Quantity::Stroke { at, .. }
            | Quantity::Crossing { at, .. }
            | Quantity::Southwell { at }
            | Quantity::Share { at, .. }
            | Quantity::Participation { at, .. }
            | Quantity::RotorSpeed { at }
            | Quantity::AbsorberMass { at }
            | Quantity::AbsorberTuning { at }
            | Quantity::AbsorberDamping { at }
            | Quantity::AbsorberMassShare { at }
            | Quantity::StructuralDamping { at }
            | Quantity::PeakResponse { at, .. } => Some(at),
            Quantity::Value { .. }
            | Quantity::UncoupledEngine
            | Quantity::Ratio { .. }
            | Quantity::PercentApart { .. }
            | Quantity::PercentFrom { .. }
            | Quantity::Slope { .. }
            | Quantity::Named { .. } => None,
        }
    };
}

impl Quantity {
    /// The quantity's own changes to the step's settings, if it takes any.
    pub fn at(&self) -> Option<&Settings> {
        own_at!(self)
    }

    /// The quantity with `extra` over its own settings (and over those of each part of a
    /// ratio, percentage or slope): the same quantity in another state.
    #[must_use]
    pub fn shifted(&self, extra: &Settings) -> Self {
        let mut q = self.clone();
        q.shift(extra);
        q
    }

    fn shift(&mut self, extra: &Settings) {
        match self {
            Self::Ratio { a, b } | Self::PercentApart { a, b } => {
                a.shift(extra);
                b.shift(extra);
            }
            Self::PercentFrom { a, reference } => {
                a.shift(extra);
                reference.shift(extra);
            }
            Self::Slope { of, .. } => of.shift(extra),
            other => {
                if let Some(at) = own_at!(other) {
                    *at = extra.or(at);
                }
            }
        }
    }

    /// Each part of the quantity (itself first), for a search through it.
    fn parts(&self) -> Vec<&Self> {
        let mut all = vec![self];
        match self {
            Self::Ratio { a, b } | Self::PercentApart { a, b } => {
                all.extend(a.parts());
                all.extend(b.parts());
            }
            Self::PercentFrom { a, reference } => {
                all.extend(a.parts());
                all.extend(reference.parts());
            }
            Self::Slope { of, .. } => all.extend(of.parts()),
            _ => {}
        }
        all
    }

    /// `Named` parts replaced by the step's values of those names.
    fn resolve(&mut self, values: &BTreeMap<String, Quantity>) -> Result<(), String> {
        match self {
            Self::Named { name } => {
                let value = values
                    .get(name.as_str())
                    .ok_or_else(|| format!("no value named {}", quote(name)))?;
                if value
                    .parts()
                    .iter()
                    .any(|q| matches!(q, Self::Named { .. }))
                {
                    return Err(format!("the value {} names another", quote(name)));
                }
                *self = value.clone();
                Ok(())
            }
            Self::Ratio { a, b } | Self::PercentApart { a, b } => {
                a.resolve(values)?;
                b.resolve(values)
            }
            Self::PercentFrom { a, reference } => {
                a.resolve(values)?;
                reference.resolve(values)
            }
            Self::Slope { of, .. } => of.resolve(values),
            _ => Ok(()),
        }
    }

    /// Whether the number depends on the response's method (paper or full).
    pub fn depends_on_method(&self) -> bool {
        self.parts().iter().any(|q| {
            matches!(
                q,
                Self::Response { .. } | Self::Stroke { .. } | Self::PeakResponse { .. }
            )
        })
    }
}

/// A slider a crossing varies.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Slider {
    /// Rotor speed Ω.
    #[default]
    Omega,
    /// Fuselage bending frequency ω_f1.
    FuselageFrequency,
    /// Southwell coefficient K.
    Southwell,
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

impl Claim {
    /// The quantities the claim compares (none for a mode's shape, symmetry or a peak).
    fn quantities_mut(&mut self) -> Vec<&mut Quantity> {
        match self {
            Self::Within { a, b, .. }
            | Self::Differs { a, b, .. }
            | Self::Greater { a, b }
            | Self::Less { a, b } => vec![a, b],
            Self::Rises { quantity, .. } | Self::Falls { quantity, .. } => vec![quantity],
            Self::Symmetry { .. }
            | Self::Dominant { .. }
            | Self::ModeSymmetry { .. }
            | Self::Peak { .. } => Vec::new(),
        }
    }

    /// Whether what the claim says depends on the response's method.
    pub fn depends_on_method(&self) -> bool {
        matches!(self, Self::Peak { .. })
            || self
                .clone()
                .quantities_mut()
                .iter()
                .any(|q| q.depends_on_method())
    }
}

impl Step {
    /// Every claim of the step: its own, and those of its choice's options.
    pub fn all_claims(&self) -> impl Iterator<Item = &Claim> {
        let options = match &self.expect {
            Some(Expect::Choice { options, .. }) => options.as_slice(),
            _ => &[],
        };
        self.claims.iter().chain(options.iter().map(|o| &o.claim))
    }

    /// Whether the step's numbers, claims or answer depend on the response's method.
    pub fn depends_on_method(&self) -> bool {
        let number = match &self.expect {
            Some(Expect::Number { value, .. }) => value.depends_on_method(),
            _ => false,
        };
        number
            || self.values.values().any(Quantity::depends_on_method)
            || self.all_claims().any(Claim::depends_on_method)
    }

    /// `Named` quantities replaced by the step's values.
    fn resolve(&mut self) -> Result<(), String> {
        let values = &self.values;
        let mut claims: Vec<&mut Claim> = self.claims.iter_mut().collect();
        let mut number = None;
        match &mut self.expect {
            Some(Expect::Choice { options, .. }) => {
                claims.extend(options.iter_mut().map(|o| &mut o.claim));
            }
            Some(Expect::Number { value, .. }) => number = Some(value.as_mut()),
            None => {}
        }
        for claim in claims {
            for q in claim.quantities_mut() {
                q.resolve(values)?;
            }
        }
        number.map_or(Ok(()), |q| q.resolve(values))
    }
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
