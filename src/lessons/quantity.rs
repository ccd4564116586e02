//! What a lesson's claims and numbers are: each quantity evaluated by the solver at the step's
//! settings (PHYSICS.md's model, the given modes with the step's absorber if any).

use super::{Checked, Claim, Hub, Quantity, Settings, Slider};
use crate::model::ModelFile;
use crate::solver::response::{
    HubForces, LoadCase, Method, ResponseSettings, response_at, response_curve,
};
use crate::solver::synthesis::{ComponentModes, Synthesis, SynthesisForcedMotion, SynthesisModes};
use crate::solver::{
    Coefficients, Condition, Coordinate, ElasticMode, Helicopter, Parameters, Symmetry, solve,
    solve_three_mode,
};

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
        Claim::Greater { a, b } | Claim::Less { a, b } => {
            let (a, b) = (value(a)?, value(b)?);
            Checked {
                holds: if matches!(claim, Claim::Greater { .. }) {
                    a > b
                } else {
                    a < b
                },
                detail: format!("{a:.4e} against {b:.4e}"),
            }
        }
        Claim::Rises { quantity, from, to } | Claim::Falls { quantity, from, to } => {
            let before = value(&quantity.shifted(from))?;
            let after = value(&quantity.shifted(to))?;
            let rises = matches!(claim, Claim::Rises { .. });
            Checked {
                holds: if rises {
                    after > before
                } else {
                    after < before
                },
                detail: format!("from {before:.4e} to {after:.4e}"),
            }
        }
        Claim::Dominant {
            mode,
            coordinate,
            at,
        } => {
            let q = mode_at(helicopter, step, at, *mode)?.coefficients;
            let (largest, _) = largest(&q);
            Checked {
                holds: largest == *coordinate,
                detail: format!("mode {mode}'s largest coordinate is {largest}"),
            }
        }
        Claim::ModeSymmetry { mode, symmetry, at } => {
            let found = mode_at(helicopter, step, at, *mode)?.symmetry;
            Checked {
                holds: found == *symmetry,
                detail: format!("mode {mode} is {found:?}"),
            }
        }
        Claim::Peak {
            case,
            from,
            to,
            present,
            at,
        } => {
            let found = peaks_between(helicopter, &at.or(step), *case, (*from, *to))?;
            let listed: Vec<String> = found.iter().map(|w| format!("{w:.2}")).collect();
            Checked {
                holds: found.is_empty() != *present,
                detail: format!(
                    "peaks between {from} and {to} rad/s: [{}]",
                    listed.join(", ")
                ),
            }
        }
        Claim::Symmetry { pattern, at } => symmetry_pattern(helicopter, step, at, pattern)?,
    })
}

/// Whether the elastic modes' symmetries, lowest first, read `pattern` ("SASA…") at the
/// step's settings changed by `at`.
fn symmetry_pattern(
    helicopter: &Helicopter,
    step: &Settings,
    at: &Settings,
    pattern: &str,
) -> Result<Checked, String> {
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
    Ok(Checked {
        holds: labels == pattern,
        detail: format!("{labels} against {pattern}"),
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
        Quantity::PeakResponse { case, from, to, at } => {
            let grid = grid((*from, *to))?;
            let amplitudes = amplitudes(helicopter, &at.or(step), *case, &grid)?;
            Ok(amplitudes.into_iter().fold(0.0, f64::max))
        }
        Quantity::Ratio { a, b } => {
            Ok(value_of(helicopter, step, a)? / value_of(helicopter, step, b)?)
        }
        Quantity::PercentApart { a, b } => {
            let ratio = value_of(helicopter, step, a)? / value_of(helicopter, step, b)?;
            Ok(100.0 * (ratio - 1.0).abs())
        }
        Quantity::PercentFrom { a, reference } => {
            let ratio = value_of(helicopter, step, a)? / value_of(helicopter, step, reference)?;
            Ok(100.0 * (ratio - 1.0))
        }
        Quantity::Share { .. }
        | Quantity::Participation { .. }
        | Quantity::Slope { .. }
        | Quantity::RotorSpeed { .. }
        | Quantity::StructuralDamping { .. }
        | Quantity::AbsorberMass { .. }
        | Quantity::AbsorberTuning { .. }
        | Quantity::AbsorberDamping { .. }
        | Quantity::AbsorberMassShare { .. } => described(helicopter, step, q),
        Quantity::Named { name } => Err(format!("the value {name} is not resolved")),
    }
}

/// A mode's share, participation, a slope, a slider's value or the step's absorber's.
fn described(helicopter: &Helicopter, step: &Settings, q: &Quantity) -> Result<f64, String> {
    match q {
        Quantity::Share {
            mode,
            coordinate,
            at,
        } => {
            let q = mode_at(helicopter, step, at, *mode)?.coefficients;
            Ok(q.get(*coordinate).abs() / largest(&q).1)
        }
        Quantity::Participation { mode, hub, at } => {
            let m = mode_at(helicopter, step, at, *mode)?;
            let phi = match hub {
                Hub::Front => m.coefficients.front_hub(helicopter),
                Hub::Rear => m.coefficients.rear_hub(helicopter),
            };
            Ok(phi * phi / m.generalized_mass)
        }
        Quantity::Slope { of, vary } => {
            let settings = of.at().map_or(*step, |at| at.or(step));
            let x = settings.slider(Parameters::of(helicopter), *vary);
            let h = 1e-4 * x.abs().max(1.0);
            let at = |x: f64| {
                let shifted = of.shifted(&Settings::default().with_slider(*vary, x));
                value_of(helicopter, step, &shifted)
            };
            Ok((at(x + h)? - at(x - h)?) / (2.0 * h))
        }
        Quantity::RotorSpeed { at } => Ok(at
            .or(step)
            .parameters(Parameters::of(helicopter))
            .rotor_speed),
        Quantity::StructuralDamping { at } => Ok(at
            .or(step)
            .parameters(Parameters::of(helicopter))
            .structural_damping),
        Quantity::AbsorberMass { at }
        | Quantity::AbsorberTuning { at }
        | Quantity::AbsorberDamping { at }
        | Quantity::AbsorberMassShare { at } => {
            let absorber = at
                .or(step)
                .absorber
                .ok_or("the step's settings have no absorber")?;
            Ok(match q {
                Quantity::AbsorberMass { .. } => absorber.mass,
                Quantity::AbsorberTuning { .. } => absorber.frequency,
                Quantity::AbsorberDamping { .. } => absorber.damping_ratio,
                // The translation's own mass is the whole helicopter's (PHYSICS.md §6).
                _ => absorber.mass / helicopter.mass[(0, 0)],
            })
        }
        _ => Err("not a described quantity".into()),
    }
}

/// The coordinate of `q`'s largest coefficient, and its size.
fn largest(q: &Coefficients) -> (Coordinate, f64) {
    Coordinate::ALL
        .iter()
        .map(|c| (*c, q.get(*c).abs()))
        .fold(
            (Coordinate::B0, 0.0),
            |best, c| if c.1 > best.1 { c } else { best },
        )
}

/// Mode `number` at the step's settings changed by `at`, of the model without an absorber (a
/// mode's shape and participation are the given modes'; a step with an absorber says so).
fn mode_at(
    helicopter: &Helicopter,
    step: &Settings,
    at: &Settings,
    number: usize,
) -> Result<ElasticMode, String> {
    if at.or(step).absorber.is_some() {
        return Err("a mode's shape is of the model without its absorber: add \
                    at = { no_absorber = true }"
            .into());
    }
    let other = with_blades(helicopter, at.blades.or(step.blades))?;
    let helicopter = other.as_ref().unwrap_or(helicopter);
    let p = at.parameters(step.parameters(Parameters::of(helicopter)));
    solve(helicopter, &p)
        .map_err(|e| e.to_string())?
        .elastic
        .into_iter()
        .find(|m| m.number == number)
        .ok_or_else(|| format!("no mode {number} at these settings"))
}

/// The steps of the grid a peak is looked for on.
const PEAK_GRID: usize = 400;

/// The forcing frequencies in (from, to) where the cockpit response in `case` has a local
/// maximum on a grid of [`PEAK_GRID`] steps, at `settings` (their method, absorber, blades).
fn peaks_between(
    helicopter: &Helicopter,
    settings: &Settings,
    case: LoadCase,
    (from, to): (f64, f64),
) -> Result<Vec<f64>, String> {
    let grid = grid((from, to))?;
    let amplitudes = amplitudes(helicopter, settings, case, &grid)?;
    Ok((1..grid.len() - 1)
        .filter(|&i| amplitudes[i] > amplitudes[i - 1] && amplitudes[i] >= amplitudes[i + 1])
        .map(|i| grid[i])
        .collect())
}

/// [`PEAK_GRID`] steps over [from, to], rad/s.
fn grid((from, to): (f64, f64)) -> Result<Vec<f64>, String> {
    if !(from.is_finite() && to.is_finite() && 0.0 < from && from < to) {
        return Err(format!("from {from} to {to} is not a range of frequencies"));
    }
    Ok((0..=PEAK_GRID)
        .map(|i| from + (to - from) * i as f64 / PEAK_GRID as f64)
        .collect())
}

/// The cockpit amplitude in `case` at each of `frequencies`, in/lb: the modes solved once.
fn amplitudes(
    helicopter: &Helicopter,
    settings: &Settings,
    case: LoadCase,
    frequencies: &[f64],
) -> Result<Vec<f64>, String> {
    let other = with_blades(helicopter, settings.blades)?;
    let helicopter = other.as_ref().unwrap_or(helicopter);
    let response = ResponseSettings {
        case,
        hub_forces: settings.hub_forces.unwrap_or_default(),
        station: 0.0,
        method: settings.method.unwrap_or(Method::Paper),
    };
    if let Some(absorbed) = Absorbed::of(helicopter, *settings)? {
        return frequencies
            .iter()
            .map(|&w| absorbed.forced(&response, w).map(|m| m.station.amplitude))
            .collect();
    }
    let p = settings.parameters(Parameters::of(helicopter));
    let modes = solve(helicopter, &p).map_err(|e| e.to_string())?;
    let curve =
        response_curve(helicopter, &modes, &response, frequencies).map_err(|e| e.to_string())?;
    Ok(curve.points.iter().map(|p| p.amplitude).collect())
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
