//! Models shared by the tests.

use tandem::model::{FuselageStation, ModelFile};
use tandem::presets;

/// Identical rotors, a fuselage symmetric about s/l = 0.5 and the engine at mid-length:
/// symmetric and antisymmetric modes decouple exactly.
pub fn fore_aft_symmetric() -> ModelFile {
    let mut model = ModelFile::from_toml(presets::TN3849.toml).expect("preset parses");
    let stations = [
        (0.0, 1.5, 1.0),
        (0.25, 1.0, -0.2),
        (0.5, 2.0, -0.6),
        (0.75, 1.0, -0.2),
        (1.0, 1.5, 1.0),
    ];
    model.fuselage.stations = stations
        .iter()
        .map(|&(s_over_l, mass, mode)| FuselageStation {
            s_over_l,
            length: 40.0,
            mass,
            mode,
        })
        .collect();
    model.engine.position_over_l = 0.5;
    model
}
