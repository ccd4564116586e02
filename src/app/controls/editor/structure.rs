//! The editor's optional structural tables: a blade's hinge, offset and r · mass · EI, the
//! fuselage's sections and point masses (PHYSICS.md §18).

use egui::Ui;

use super::{Fields, modes_ui, use_computed_mode_ui};
use crate::model::{
    BladeSection, BladeStructure, Fuselage, FuselageSection, FuselageStructure, Hinge, LumpedMass,
    Rotor,
};

/// EI assumed when a structural table is started: the user enters the real one.
const STARTING_STIFFNESS: f64 = 1e6;

/// The blade's optional structural table: hinge, offset, r · mass · EI.
pub(super) fn blade_structure_ui(
    ui: &mut Ui,
    fields: &Fields<'_>,
    rotor: &mut Rotor,
    path: &str,
    modes: &mut usize,
) {
    let mut on = rotor.structure.is_some();
    if ui
        .checkbox(&mut on, "Structural table (mass and EI)")
        .on_hover_text("Compute this blade's modes from its mass and bending stiffness")
        .changed()
    {
        rotor.structure = on.then(|| BladeStructure {
            hinge: Hinge::Articulated,
            hinge_offset: 0.0,
            use_computed_mode: false,
            stations: rotor
                .stations
                .iter()
                .map(|s| BladeSection {
                    r: s.r,
                    mass: s.mass,
                    stiffness: STARTING_STIFFNESS,
                })
                .collect(),
        });
    }
    let Some(structure) = rotor.structure.as_mut() else {
        return;
    };
    use_computed_mode_ui(
        ui,
        &mut structure.use_computed_mode,
        "ω_1, K_1 (Rayleigh) and x_1",
    );
    let blade = if path.ends_with("front") {
        "front blade"
    } else {
        "rear blade"
    };
    modes_ui(ui, modes, blade);
    ui.horizontal(|ui| {
        ui.radio_value(&mut structure.hinge, Hinge::Articulated, "articulated");
        ui.radio_value(&mut structure.hinge, Hinge::Hingeless, "hingeless");
    });
    let at = format!("{path}.structure");
    fields.number(
        ui,
        &format!("{at}.hinge_offset"),
        "e (in)",
        "Hinge offset from the shaft axis",
        &mut structure.hinge_offset,
    );
    fields.stations(
        ui,
        &format!("{at}.stations"),
        "station",
        ["r", "mass", "stiffness"],
        "r (in) · m (lb-sec²/in²) · EI (lb-in²)",
        &mut structure.stations,
        |s: &mut BladeSection| [&mut s.r, &mut s.mass, &mut s.stiffness],
    );
}

/// The fuselage's optional structural table: s/l · mass · EI, and point masses.
pub(super) fn fuselage_structure_ui(
    ui: &mut Ui,
    fields: &Fields<'_>,
    f: &mut Fuselage,
    l: f64,
    modes: &mut usize,
) {
    let mut on = f.structure.is_some();
    if ui
        .checkbox(&mut on, "Structural table (mass and EI)")
        .on_hover_text("Compute the fuselage's free-free modes from its mass and stiffness")
        .changed()
    {
        let mass: f64 = f.stations.iter().map(|s| s.mass).sum();
        let per_length = mass / l.max(f64::MIN_POSITIVE);
        f.structure = on.then(|| FuselageStructure {
            stations: [0.0, 1.0]
                .map(|s_over_l| FuselageSection {
                    s_over_l,
                    mass: per_length,
                    stiffness: STARTING_STIFFNESS,
                })
                .to_vec(),
            masses: Vec::new(),
            use_computed_mode: false,
        });
    }
    let Some(structure) = f.structure.as_mut() else {
        return;
    };
    use_computed_mode_ui(ui, &mut structure.use_computed_mode, "ω_f1 and y_1");
    modes_ui(ui, modes, "fuselage");
    fields.stations(
        ui,
        "fuselage.structure.stations",
        "station",
        ["s_over_l", "mass", "stiffness"],
        "s/l · m (lb-sec²/in²) · EI (lb-in²)",
        &mut structure.stations,
        |s: &mut FuselageSection| [&mut s.s_over_l, &mut s.mass, &mut s.stiffness],
    );
    fields.stations(
        ui,
        "fuselage.structure.masses",
        "station",
        ["s_over_l", "mass"],
        "point masses: s/l · mass (lb-sec²/in)",
        &mut structure.masses,
        |m: &mut LumpedMass| [&mut m.s_over_l, &mut m.mass],
    );
}
