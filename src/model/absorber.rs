//! Tuned vibration absorbers on the fuselage (PHYSICS.md §21): each a mass on a spring and a
//! dashpot, attached at a station, and the rule of each of its fields.

use serde::{Deserialize, Serialize};

use super::{FieldError, check, check_positive, push};

/// Most absorbers a model may carry.
pub const MAX_ABSORBERS: usize = 8;

/// A mass on a spring (and a dashpot) attached to the fuselage at station s/l.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Absorber {
    /// Where it is attached, s/l aft of the front hub, within the fuselage ([0, 1]).
    pub s_over_l: f64,
    /// m_a, lb-sec²/in.
    pub mass: f64,
    /// ω_a = √(k_a/m_a), rad/s: the absorber alone on a rigid base.
    pub frequency: f64,
    /// ζ_a, the viscous damping ratio of the absorber alone: its dashpot is c_a = 2 ζ_a m_a ω_a.
    #[serde(default)]
    pub damping_ratio: f64,
}

impl Absorber {
    /// k_a = m_a ω_a², lb/in.
    pub fn stiffness(&self) -> f64 {
        self.mass * self.frequency * self.frequency
    }

    /// c_a = 2 ζ_a m_a ω_a, lb-sec/in.
    pub fn dashpot(&self) -> f64 {
        2.0 * self.damping_ratio * self.mass * self.frequency
    }

    /// Every field's rule, under `path` (`absorber[2]`).
    pub fn check(&self, path: &str, errors: &mut Vec<FieldError>) {
        check(
            errors,
            &format!("{path}.s_over_l"),
            self.s_over_l,
            (0.0..=1.0).contains(&self.s_over_l),
            "within [0, 1] (on the fuselage, between the hubs)",
        );
        check_positive(errors, &format!("{path}.mass"), self.mass);
        check_positive(errors, &format!("{path}.frequency"), self.frequency);
        check(
            errors,
            &format!("{path}.damping_ratio"),
            self.damping_ratio,
            self.damping_ratio >= 0.0,
            ">= 0",
        );
    }
}

/// At most [`MAX_ABSORBERS`], each by its rule.
pub(super) fn check_absorbers(absorbers: &[Absorber], errors: &mut Vec<FieldError>) {
    if absorbers.len() > MAX_ABSORBERS {
        push(
            errors,
            "absorber",
            format!("at most {MAX_ABSORBERS} absorbers, got {}", absorbers.len()),
        );
    }
    for (i, absorber) in absorbers.iter().enumerate() {
        absorber.check(&format!("absorber[{i}]"), errors);
    }
}
