//! What a lesson's claims and numbers are: each quantity evaluated by the solver at the step's
//! settings (PHYSICS.md's model, the given modes with the step's absorber if any).

use super::{Checked, Claim, Quantity, Settings, Slider};
use crate::model::ModelFile;
use crate::solver::response::{HubForces, Method, ResponseSettings, response_at};
use crate::solver::synthesis::{ComponentModes, Synthesis, SynthesisForcedMotion, SynthesisModes};
use crate::solver::{Condition, Helicopter, Parameters, Symmetry, solve, solve_three_mode};

/// Evaluates `claim` for a step whose settings are `step` on the model `helicopter`.
pub fn check(helicopter: &Helicopter, step: &Settings, claim: &Claim) -> Result<Checked, String> {
    let value = |q: &Quantity| value_of(helicopter, step, q);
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
            let other = with_blades(helicopter, at.blades.or(step.blades))?;
            let helicopter = other.as_ref().unwrap_or(helicopter);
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

/// The number `q` is at the step's settings `step` (changed by its own `at`) on `helicopter`.
pub fn value_of(helicopter: &Helicopter, step: &Settings, q: &Quantity) -> Result<f64, String> {
    let blades = q.at().and_then(|at| at.blades).or(step.blades);
    if let Some(other) = with_blades(helicopter, blades)? {
        return value_of(&other, step, q);
    }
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
        Quantity::Crossing {
            mode,
            n,
            vary,
            from,
            to,
            at,
        } => crossing(helicopter, step, (*mode, *n), (*vary, *from, *to), at),
        Quantity::Southwell { at } => Ok(parameters(at).southwell_front),
        Quantity::Ratio { a, b } => {
            Ok(value_of(helicopter, step, a)? / value_of(helicopter, step, b)?)
        }
        Quantity::PercentApart { a, b } => {
            let ratio = value_of(helicopter, step, a)? / value_of(helicopter, step, b)?;
            Ok(100.0 * (ratio - 1.0).abs())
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

/// The value of `vary` in [from, to] where mode `mode` meets n Ω: bisection on ω − n Ω, which
/// must change sign over the range.
fn crossing(
    helicopter: &Helicopter,
    step: &Settings,
    (mode, n): (usize, f64),
    (vary, from, to): (Slider, f64, f64),
    at: &Settings,
) -> Result<f64, String> {
    if !(from.is_finite() && to.is_finite() && 0.0 < from && from < to) {
        return Err(format!("crossing: from {from} to {to} is not a range"));
    }
    let gap = |x: f64| {
        let mut at = *at;
        match vary {
            Slider::Omega => at.omega = Some(x),
            Slider::FuselageFrequency => at.fuselage_frequency = Some(x),
            Slider::Southwell => at.southwell = Some(x),
        }
        let omega = at
            .or(step)
            .parameters(Parameters::of(helicopter))
            .rotor_speed;
        value_of(helicopter, step, &Quantity::Frequency { mode, at }).map(|w| w - n * omega)
    };
    let (mut low, mut high) = (from, to);
    let (mut g_low, g_high) = (gap(low)?, gap(high)?);
    if g_low * g_high > 0.0 {
        return Err(format!(
            "crossing: mode {mode} does not meet {n}P between {from} and {to}"
        ));
    }
    while high - low > 1e-9 * high {
        let mid = 0.5 * (low + high);
        let g = gap(mid)?;
        if g * g_low > 0.0 {
            (low, g_low) = (mid, g);
        } else {
            high = mid;
        }
    }
    Ok(0.5 * (low + high))
}

/// `helicopter` with `blades` on each rotor, if that is not what it has (None: it is).
fn with_blades(helicopter: &Helicopter, blades: Option<u32>) -> Result<Option<Helicopter>, String> {
    let rotor = &helicopter.model.rotor;
    match blades {
        Some(b) if rotor.front.blades != b || rotor.rear.blades != b => {
            let mut model = helicopter.model.clone();
            model.rotor.front.blades = b;
            model.rotor.rear.blades = b;
            Helicopter::new(&model)
                .map(Some)
                .map_err(|e| format!("blades = {b}: {e}"))
        }
        _ => Ok(None),
    }
}
