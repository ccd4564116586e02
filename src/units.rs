//! Display units. The solver works in the paper's rad/s throughout; these convert on the way
//! to the screen (and back from a slider), nowhere else.

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

/// How frequencies ω are shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FrequencyUnit {
    /// rad/s, the paper's.
    #[default]
    RadPerSec,
    /// Cycles per second, ω/2π.
    Hertz,
    /// Cycles per minute, 60 ω/2π.
    CyclesPerMinute,
    /// Per rotor revolution, ω/Ω (undefined at rest).
    PerRev,
}

/// How the rotor speed Ω is shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RotorSpeedUnit {
    /// rad/s, the paper's.
    #[default]
    RadPerSec,
    /// Revolutions per minute, 60 Ω/2π.
    Rpm,
}

/// The user's choice of display units.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Units {
    pub frequency: FrequencyUnit,
    pub rotor_speed: RotorSpeedUnit,
}

impl FrequencyUnit {
    pub const ALL: [Self; 4] = [
        Self::RadPerSec,
        Self::Hertz,
        Self::CyclesPerMinute,
        Self::PerRev,
    ];

    /// The unit as printed after a number.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::RadPerSec => "rad/s",
            Self::Hertz => "Hz",
            Self::CyclesPerMinute => "cpm",
            Self::PerRev => "per rev",
        }
    }

    /// Shown value per rad/s at rotor speed Ω; `None` for per-rev at rest.
    pub fn scale(self, rotor_speed: f64) -> Option<f64> {
        match self {
            Self::RadPerSec => Some(1.0),
            Self::Hertz => Some(1.0 / TAU),
            Self::CyclesPerMinute => Some(60.0 / TAU),
            Self::PerRev => (rotor_speed > 0.0).then(|| 1.0 / rotor_speed),
        }
    }

    /// The unit that does not depend on Ω: itself, or rad/s in place of per-rev (for
    /// quantities such as ω_f1 that a slider sets independently of Ω).
    #[must_use]
    pub fn absolute(self) -> Self {
        match self {
            Self::PerRev => Self::RadPerSec,
            unit => unit,
        }
    }

    /// The unit actually used at Ω: per-rev falls back to rad/s at rest.
    #[must_use]
    pub fn at(self, rotor_speed: f64) -> Self {
        if self.scale(rotor_speed).is_some() {
            self
        } else {
            Self::RadPerSec
        }
    }

    /// `frequency` (rad/s) in this unit at Ω, with its symbol, to `decimals` places; per-rev
    /// at rest is shown in rad/s.
    pub fn format(self, frequency: f64, rotor_speed: f64, decimals: usize) -> String {
        let unit = self.at(rotor_speed);
        let scale = unit.scale(rotor_speed).unwrap_or(1.0);
        format!("{:.decimals$} {}", frequency * scale, unit.symbol())
    }
}

impl RotorSpeedUnit {
    pub const ALL: [Self; 2] = [Self::RadPerSec, Self::Rpm];

    pub fn symbol(self) -> &'static str {
        match self {
            Self::RadPerSec => "rad/s",
            Self::Rpm => "rpm",
        }
    }

    /// Shown value per rad/s.
    pub fn scale(self) -> f64 {
        match self {
            Self::RadPerSec => 1.0,
            Self::Rpm => 60.0 / TAU,
        }
    }
}
