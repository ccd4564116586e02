//! Lessons: guided steps through the paper's findings, written as data (`assets/lessons/*.toml`)
//! so that a lecturer can write or translate one without touching Rust. Each step sets the
//! sliders, says what to look at, asks a question with its answer, and states claims that
//! [`check`] evaluates against the solver — a lesson cannot say what the model does not show
//! (`tests/lessons.rs` checks every shipped step).

use serde::Deserialize;

use crate::model::{Absorber, ModelFile};
use crate::solver::response::{HubForces, LoadCase, Method, ResponseSettings, response_at};
use crate::solver::synthesis::{ComponentModes, Synthesis, SynthesisForcedMotion, SynthesisModes};
use crate::solver::{Condition, Helicopter, Parameters, Symmetry, solve, solve_three_mode};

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
    /// Its answer, shown on demand.
    pub answer: String,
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
        p
    }

    /// These settings with `base`'s where these leave them out.
    fn or(self, base: &Self) -> Self {
        Self {
            omega: self.omega.or(base.omega),
            fuselage_frequency: self.fuselage_frequency.or(base.fuselage_frequency),
            southwell: self.southwell.or(base.southwell),
            case: self.case.or(base.case),
            hub_forces: self.hub_forces.or(base.hub_forces),
            mode: self.mode.or(base.mode),
            forcing_frequency: self.forcing_frequency.or(base.forcing_frequency),
            method: self.method.or(base.method),
            absorber: if self.no_absorber {
                None
            } else {
                self.absorber.or(base.absorber)
            },
            no_absorber: self.no_absorber,
        }
    }
}

/// A number the model gives, at the step's settings changed by `at`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(tag = "quantity", rename_all = "snake_case", deny_unknown_fields)]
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
    /// The engine's motion on its mount, w_f, over the mode's largest other coordinate.
    EngineShare {
        mode: usize,
        #[serde(default)]
        at: Settings,
    },
}

/// What must hold.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "claim", rename_all = "snake_case", deny_unknown_fields)]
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
    /// a greater than b.
    Greater { a: Quantity, b: Quantity },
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
    /// Parses a lesson; a step without claims or text is refused.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        let lesson: Self = toml::from_str(text).map_err(|e| e.message().to_owned())?;
        if lesson.steps.is_empty() {
            return Err(format!("lesson {:?} has no steps", lesson.name));
        }
        for (k, step) in lesson.steps.iter().enumerate() {
            if let Some(brief) = &step.brief
                && brief.chars().count() > BRIEF_CHARS
            {
                return Err(format!(
                    "step[{k}].brief: at most {BRIEF_CHARS} characters (it is the projector \
                     view's), got {}",
                    brief.chars().count()
                ));
            }
        }
        Ok(lesson)
    }
}

/// The longest brief: two lines of the projector view's band at 1024 × 768.
pub const BRIEF_CHARS: usize = 170;

/// The shipped lessons.
pub const SHIPPED: [&str; 2] = [
    include_str!("../assets/lessons/tn3849.toml"),
    include_str!("../assets/lessons/fixing-a-resonance.toml"),
];
/// Their names, in the same order (the app's buttons; a test checks they match).
pub const NAMES: [&str; 2] = ["tn3849", "fixing-a-resonance"];

/// A shipped lesson by name; one that does not parse says so (it is never skipped).
pub fn find(name: &str) -> Result<Lesson, String> {
    let text = NAMES
        .iter()
        .zip(SHIPPED)
        .find_map(|(n, text)| (*n == name).then_some(text))
        .ok_or_else(|| format!("no lesson named {name:?}"))?;
    let lesson =
        Lesson::from_toml(text).map_err(|e| format!("lesson {name:?} does not read: {e}"))?;
    if lesson.name == name {
        Ok(lesson)
    } else {
        Err(format!("lesson {name:?} calls itself {:?}", lesson.name))
    }
}

/// Evaluates `claim` for a step whose settings are `step` on the model `helicopter`.
pub fn check(helicopter: &Helicopter, step: &Settings, claim: &Claim) -> Result<Checked, String> {
    let value = |q: &Quantity| quantity(helicopter, step, q);
    Ok(match claim {
        Claim::Within { a, b, percent } | Claim::Differs { a, b, percent } => {
            let (a, b) = (value(a)?, value(b)?);
            let off = 100.0 * (a / b - 1.0).abs();
            let within = off <= *percent;
            let holds = if matches!(claim, Claim::Within { .. }) {
                within
            } else {
                !within
            };
            Checked {
                holds,
                detail: format!("{a:.4} against {b:.4}: {off:.2} % apart (limit {percent} %)"),
            }
        }
        Claim::Greater { a, b } => {
            let (a, b) = (value(a)?, value(b)?);
            Checked {
                holds: a > b,
                detail: format!("{a:.4e} against {b:.4e}"),
            }
        }
        Claim::Symmetry { pattern, at } => {
            let p = at.parameters(step.parameters(Parameters::of(helicopter)));
            let modes = solve(helicopter, &p).map_err(|e| e.to_string())?;
            let labels: String = modes
                .elastic
                .iter()
                .map(|m| match m.symmetry {
                    Symmetry::S => 'S',
                    Symmetry::A => 'A',
                })
                .collect();
            Checked {
                holds: labels == *pattern,
                detail: format!("{labels} against {pattern}"),
            }
        }
    })
}

fn quantity(helicopter: &Helicopter, step: &Settings, q: &Quantity) -> Result<f64, String> {
    let base = step.parameters(Parameters::of(helicopter));
    let parameters = |at: &Settings| at.parameters(base);
    let mode_of = |at: &Settings, number: usize| {
        let modes = solve(helicopter, &parameters(at)).map_err(|e| e.to_string())?;
        modes
            .elastic
            .iter()
            .find(|m| m.number == number)
            .cloned()
            .ok_or_else(|| format!("no mode {number} at these settings"))
    };
    match q {
        Quantity::Value { value } => Ok(*value),
        Quantity::Frequency { mode, at } => match Absorbed::of(helicopter, at.or(step))? {
            Some(absorbed) => absorbed.frequency(*mode),
            None => Ok(mode_of(at, *mode)?.frequency),
        },
        Quantity::ThreeMode { mode, at } => {
            let three = solve_three_mode(helicopter, &parameters(at)).map_err(|e| e.to_string())?;
            mode.checked_sub(3)
                .and_then(|i| three.frequencies.get(i).copied())
                .ok_or_else(|| format!("the three-mode analysis has modes 3–5, not {mode}"))
        }
        Quantity::Harmonic { n, at } => Ok(n * parameters(at).rotor_speed),
        Quantity::UncoupledFuselage { at } => Ok(parameters(at).fuselage_bending_frequency),
        Quantity::UncoupledBlade { at } => {
            let p = parameters(at);
            Ok(helicopter
                .front
                .rotating_bending_frequency(p.rotor_speed, p.southwell_front))
        }
        Quantity::UncoupledEngine => Ok(helicopter.engine.mount_frequency),
        Quantity::Response { .. } | Quantity::Stroke { .. } => {
            response_quantity(helicopter, step, q)
        }
        Quantity::EngineShare { mode, at } => {
            let q = mode_of(at, *mode)?.coefficients;
            let wf = crate::solver::Coordinate::Wf;
            let others = crate::solver::Coordinate::ALL
                .iter()
                .filter(|c| **c != wf)
                .fold(0.0_f64, |a, c| a.max(q.get(*c).abs()));
            Ok(q.get(wf).abs() / others)
        }
    }
}

/// A response or an absorber's stroke, in/lb, of the model with the step's absorber if any.
fn response_quantity(
    helicopter: &Helicopter,
    step: &Settings,
    q: &Quantity,
) -> Result<f64, String> {
    let (case, hub_forces, frequency, at, stroke) = match q {
        Quantity::Response {
            case,
            hub_forces,
            frequency,
            at,
        } => (*case, *hub_forces, *frequency, at, false),
        Quantity::Stroke {
            case,
            frequency,
            at,
        } => (*case, HubForces::DEFAULT, *frequency, at, true),
        _ => return Err("not a response".into()),
    };
    let all = at.or(step);
    let settings = ResponseSettings {
        case,
        hub_forces,
        station: 0.0,
        method: all.method.unwrap_or(Method::Paper),
    };
    let Some(absorbed) = Absorbed::of(helicopter, all)? else {
        if stroke {
            return Err("a stroke needs an absorber in the step's settings".into());
        }
        let p = at.parameters(step.parameters(Parameters::of(helicopter)));
        let modes = solve(helicopter, &p).map_err(|e| e.to_string())?;
        return response_at(helicopter, &modes, &settings, frequency)
            .map(|r| r.amplitude)
            .map_err(|e| e.to_string());
    };
    let motion = absorbed.forced(&settings, frequency)?;
    if !stroke {
        return Ok(motion.station.amplitude);
    }
    let z = absorbed.synthesis.layout().absorber(0);
    motion
        .coordinates
        .get(z)
        .map(|x| x.norm())
        .ok_or_else(|| "no absorber coordinate".to_owned())
}

/// The given modes with a step's absorber (PHYSICS.md §21), solved at its parameters.
struct Absorbed {
    synthesis: Synthesis,
    modes: SynthesisModes,
    damping: f64,
}

impl Absorbed {
    /// None if the settings have no absorber.
    fn of(helicopter: &Helicopter, settings: Settings) -> Result<Option<Self>, String> {
        let Some(absorber) = settings.absorber else {
            return Ok(None);
        };
        let model = ModelFile {
            absorbers: vec![absorber],
            ..helicopter.model.clone()
        };
        let with = Helicopter::new(&model).map_err(|e| format!("absorber: {e}"))?;
        let p = settings.parameters(Parameters::of(helicopter));
        let synthesis =
            Synthesis::new(&with, &ComponentModes::given(&with, &p)).map_err(|e| e.to_string())?;
        let modes = synthesis.modes(p.rotor_speed).map_err(|e| e.to_string())?;
        Ok(Some(Self {
            synthesis,
            modes,
            damping: p.structural_damping,
        }))
    }

    fn frequency(&self, number: usize) -> Result<f64, String> {
        let first = Condition::of(self.modes.rotor_speed).first_mode_number();
        number
            .checked_sub(first)
            .and_then(|i| self.modes.elastic.get(i))
            .map(|m| m.frequency)
            .ok_or_else(|| format!("no mode {number} with the absorber at these settings"))
    }

    fn forced(
        &self,
        settings: &ResponseSettings,
        frequency: f64,
    ) -> Result<SynthesisForcedMotion, String> {
        self.synthesis
            .forced_motion(&self.modes, settings, self.damping, frequency)
            .map_err(|e| e.to_string())
    }
}
