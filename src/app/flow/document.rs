//! The app as a document: the model being edited (`AppState.model`, perhaps invalid) and the
//! valid one solved, the presets, model files imported, and the designs pinned beside it.

use crate::app::flow::pins::Pin;
use crate::app::flow::state::AppState;
use crate::model::{FieldError, ModelError, ModelFile};
use crate::presets;
use crate::solver::Helicopter;

/// Largest file the app imports.
pub const MAX_IMPORT_BYTES: usize = 1 << 20;

/// The valid model, which the plots show while the edited one (`AppState.model`) is invalid.
pub struct Document {
    pub helicopter: Helicopter,
    /// Counts the models solved, so that an analysis is never reused across models.
    pub model_revision: u64,
    /// Why the edited model is not the one solved (empty when it is).
    pub model_errors: Vec<FieldError>,
    /// The designs pinned to compare with (not saved: they are results).
    pub pins: Vec<Pin>,
}

/// Preset `index` and its helicopter.
pub fn load_preset(index: usize) -> Result<(presets::Preset, Helicopter), String> {
    let preset = presets::ALL.get(index).copied().ok_or("no such preset")?;
    let helicopter = preset.helicopter().map_err(|e| e.to_string())?;
    Ok((preset, helicopter))
}

impl Document {
    /// A document of `helicopter`'s model, nothing pinned.
    pub fn new(helicopter: Helicopter) -> Self {
        Self {
            helicopter,
            model_revision: 0,
            model_errors: Vec::new(),
            pins: Vec::new(),
        }
    }

    /// Replaces the state and the model.
    pub fn replace(&mut self, state: &mut AppState, new: AppState, helicopter: Helicopter) {
        *state = new;
        self.helicopter = helicopter;
        self.model_errors.clear();
        self.model_revision += 1;
    }

    /// Switches to a preset's defaults (model, parameters, view), keeping the units.
    pub fn select_preset(&mut self, state: &mut AppState, index: usize) -> Result<(), String> {
        let (preset, helicopter) = load_preset(index)?;
        let new = AppState {
            units: state.units,
            ..AppState::for_preset(&preset, &helicopter)
        };
        self.replace(state, new, helicopter);
        Ok(())
    }

    /// Takes the edited model once it validates; keeps the last valid one otherwise and lists
    /// why. A changed ω_f1 or K in the data moves its slider too.
    pub fn apply_edit(&mut self, state: &mut AppState) {
        if state.model == self.helicopter.model {
            self.model_errors.clear();
            return;
        }
        match Helicopter::new(&state.model) {
            Ok(helicopter) => {
                // The helicopter's model has the given modes its structures compute: the
                // editor shows those.
                state.model = helicopter.model.clone();
                let (old, new) = (&self.helicopter.model, &helicopter.model);
                let p = &mut state.parameters;
                if new.fuselage.bending_frequency != old.fuselage.bending_frequency {
                    p.fuselage_bending_frequency = new.fuselage.bending_frequency;
                }
                if new.rotor.front.southwell != old.rotor.front.southwell {
                    p.southwell_front = new.rotor.front.southwell;
                }
                if new.rotor.rear.southwell != old.rotor.rear.southwell {
                    p.southwell_rear = new.rotor.rear.southwell;
                }
                self.helicopter = helicopter;
                self.model_revision += 1;
                self.model_errors.clear();
            }
            Err(ModelError::Invalid(errors)) => self.model_errors = errors,
            Err(ModelError::Parse(message)) => {
                self.model_errors = vec![FieldError {
                    field: "model".into(),
                    message,
                }];
            }
        }
    }

    /// Reads a model file (picked or dropped) into the editor, and says what came of it. A
    /// file that does not parse changes nothing; one that parses but has invalid values opens
    /// in the editor, marked.
    pub fn import(&mut self, state: &mut AppState, name: &str, bytes: &[u8]) -> String {
        let max = MAX_IMPORT_BYTES;
        let parsed = if bytes.len() > max {
            Err(format!(
                "{} bytes, more than the {max} an import may have",
                bytes.len()
            ))
        } else {
            std::str::from_utf8(bytes)
                .map_err(|e| format!("not UTF-8 text ({e})"))
                .and_then(|text| ModelFile::from_toml(text).map_err(|e| e.to_string()))
        };
        let model = match parsed {
            Ok(model) => model,
            Err(message) => return format!("Not imported {name}: {message}"),
        };
        state.model = model;
        self.apply_edit(state);
        let Some(first) = self.model_errors.first() else {
            return format!("Imported {name}.");
        };
        state.editor_open = true;
        format!(
            "Imported {name}: {} invalid value(s), marked in the editor ({first}); the plots keep \
             the last valid model.",
            self.model_errors.len(),
        )
    }
}
