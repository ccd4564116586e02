//! The result as text: the page's readout (for screen readers and the browser test) and a mode's
//! label in the mode list.

use std::fmt::Write as _;

use crate::analysis::Analysis;
use crate::analysis::{ModeSummary, Shown};
use crate::units::{FrequencyUnit, Units};

/// The current result as text: the parameters and each mode's label.
pub fn readout(analysis: &Analysis, units: Units) -> String {
    let p = &analysis.parameters;
    let s = &analysis.settings.response;
    let mut text = format!(
        "Ω = {} rad/s, ω_f1 = {} rad/s, K = {} / {}, g_h = {}, {}, {:?}",
        p.rotor_speed,
        p.fuselage_bending_frequency,
        p.southwell_front,
        p.southwell_rear,
        p.structural_damping,
        s.case_label(),
        s.method
    );
    match analysis.shown {
        Shown::Structure(n) => {
            let _ = write!(text, ", N-mode model ({n} per component)");
        }
        Shown::GivenWithAbsorbers => text.push_str(", with the absorbers"),
        Shown::Given => {}
    }
    for mode in analysis.shown_modes() {
        text.push('\n');
        text.push_str(&mode_label(mode, p.rotor_speed, units));
    }
    text
}

/// The text of a mode in the mode list: number, S/A, frequency in the chosen unit and, unless
/// that is per-rev already, per-rev.
pub fn mode_label(mode: impl Into<ModeSummary>, rotor_speed: f64, units: Units) -> String {
    let mode = mode.into();
    let unit = units.frequency.at(rotor_speed);
    let per_rev = crate::report::per_rev(mode.frequency, rotor_speed)
        .filter(|_| unit != FrequencyUnit::PerRev)
        .map_or_else(String::new, |p| format!("  {p:.2}P"));
    format!(
        "Mode {}  {:?}  {}{per_rev}",
        mode.number,
        mode.symmetry,
        unit.format(mode.frequency, rotor_speed, 3)
    )
}
