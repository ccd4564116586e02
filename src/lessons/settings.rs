//! What a step sets (the sliders, the load case, the view, the absorber, the blades), and the
//! small names a lesson's quantities use: the panels it points at, a hub, a slider.

use serde::{Deserialize, Serialize};

use crate::model::Absorber;
use crate::solver::Parameters;
use crate::solver::response::{HubForces, LoadCase, Method};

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
    pub(super) fn or(self, base: &Self) -> Self {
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
    pub(super) fn slider(&self, base: Parameters, vary: Slider) -> f64 {
        let p = self.parameters(base);
        match vary {
            Slider::Omega => p.rotor_speed,
            Slider::FuselageFrequency => p.fuselage_bending_frequency,
            Slider::Southwell => p.southwell_front,
        }
    }

    /// These settings with the slider `vary` at `value`.
    pub(super) fn with_slider(mut self, vary: Slider, value: f64) -> Self {
        match vary {
            Slider::Omega => self.omega = Some(value),
            Slider::FuselageFrequency => self.fuselage_frequency = Some(value),
            Slider::Southwell => self.southwell = Some(value),
        }
        self
    }
}

/// A hub, where a participation is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Hub {
    Front,
    Rear,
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
