//! The app as a document: the model being edited (`AppState.model`, perhaps invalid) and the
//! valid one solved (`TandemApp.helicopter`), the presets, and model files imported.

use crate::app::{AppState, TandemApp, io::platform};
use crate::model::{FieldError, ModelError, ModelFile};
use crate::presets;
use crate::solver::Helicopter;

/// The valid model, which the plots show while the edited one (`AppState.model`) is invalid.
pub(crate) struct Document {
    pub(crate) helicopter: Helicopter,
    /// Counts the models solved, so that an analysis is never reused across models.
    pub(crate) model_revision: u64,
    /// Why the edited model is not the one solved (empty when it is).
    pub(crate) model_errors: Vec<FieldError>,
}

pub(crate) fn load_preset(index: usize) -> Result<(presets::Preset, Helicopter), String> {
    let preset = presets::ALL.get(index).copied().ok_or("no such preset")?;
    let helicopter = preset.helicopter().map_err(|e| e.to_string())?;
    Ok((preset, helicopter))
}

impl TandemApp {
    /// Replaces the state and the model, dropping the analysis of the old model.
    pub(crate) fn replace(&mut self, state: AppState, helicopter: Helicopter) {
        self.state = state;
        self.document.helicopter = helicopter;
        self.document.model_errors.clear();
        self.document.model_revision += 1;
        self.compute.analysis = None;
        self.recompute_if_needed();
    }

    /// Switches to a preset's defaults (model, parameters, view), keeping the units.
    pub(crate) fn select_preset(&mut self, index: usize) {
        match load_preset(index) {
            Ok((preset, helicopter)) => {
                let units = self.state.units;
                let state = AppState {
                    units,
                    ..AppState::for_preset(&preset, &helicopter)
                };
                self.replace(state, helicopter);
            }
            Err(e) => self.shell.notices.push(e),
        }
    }

    /// Takes an edited model once it validates; keeps the last valid one otherwise and lists
    /// why. A changed ω_f1 or K in the data moves its slider too.
    pub(crate) fn apply_model_edit(&mut self) {
        if self.state.model == self.document.helicopter.model {
            self.document.model_errors.clear();
            return;
        }
        match Helicopter::new(&self.state.model) {
            Ok(helicopter) => {
                // The helicopter's model has the given modes its structures compute: the
                // editor shows those.
                self.state.model = helicopter.model.clone();
                let (old, new) = (&self.document.helicopter.model, &helicopter.model);
                let p = &mut self.state.parameters;
                if new.fuselage.bending_frequency != old.fuselage.bending_frequency {
                    p.fuselage_bending_frequency = new.fuselage.bending_frequency;
                }
                if new.rotor.front.southwell != old.rotor.front.southwell {
                    p.southwell_front = new.rotor.front.southwell;
                }
                if new.rotor.rear.southwell != old.rotor.rear.southwell {
                    p.southwell_rear = new.rotor.rear.southwell;
                }
                self.document.helicopter = helicopter;
                self.document.model_revision += 1;
                self.document.model_errors.clear();
            }
            Err(ModelError::Invalid(errors)) => self.document.model_errors = errors,
            Err(ModelError::Parse(message)) => {
                self.document.model_errors = vec![FieldError {
                    field: "model".into(),
                    message,
                }];
            }
        }
    }

    /// Reads a model file (picked or dropped) into the editor. A file that does not parse
    /// changes nothing; one that parses but has invalid values opens in the editor, marked.
    pub fn import_model(&mut self, name: &str, bytes: &[u8]) {
        let max = platform::MAX_IMPORT_BYTES;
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
        match parsed {
            Ok(model) => {
                self.state.model = model;
                self.apply_model_edit();
                self.shell
                    .notices
                    .push(if self.document.model_errors.is_empty() {
                        format!("Imported {name}.")
                    } else {
                        self.state.editor_open = true;
                        let first = self.document.model_errors.first().map(ToString::to_string);
                        format!(
                            "Imported {name}: {} invalid value(s), marked in the editor ({}); the \
                         plots keep the last valid model.",
                            self.document.model_errors.len(),
                            first.unwrap_or_default()
                        )
                    });
            }
            Err(message) => self
                .shell
                .notices
                .push(format!("Not imported {name}: {message}")),
        }
    }
}
