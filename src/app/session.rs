//! The state outside the running app: the saved state (browser storage or eframe's) and the
//! shareable link's URL fragment. Both decode into a state that is checked as a whole before it
//! replaces anything; on any doubt the caller keeps the defaults and shows the message.

use serde::{Deserialize, Serialize};

use crate::analysis::Basis;
use crate::app::flow::state::AppState;
pub use crate::app::io::codec::MAX_FRAGMENT_LEN;
use crate::app::io::codec::{pack, unpack};
use crate::app::views::Views;
use crate::model::{Absorber, ModelFile};
use crate::presets;
use crate::solver::Helicopter;
use crate::solver::response::{HubForce, HubForces, LoadCase, Method};
use crate::solver::synthesis::BendingModes;
use crate::solver::{self, Parameters};
use crate::units::{FrequencyUnit, RotorSpeedUnit, Units};

/// Version of the saved state's layout. A saved state of another version is not guessed at: the
/// app starts from the defaults and says so.
pub const SCHEMA_VERSION: u32 = 2;
/// Version of the link's layout (`v=` in the fragment).
pub const LINK_VERSION: u32 = 1;
/// Largest model a link may inflate to (a compression bomb stops here).
const MAX_MODEL_BYTES: usize = 1 << 20;

/// A decoded state that passed every check, with the helicopter its model gives.
#[derive(Debug, Clone)]
pub struct Restored {
    pub state: AppState,
    pub views: Views,
    pub helicopter: Helicopter,
}

/// Checks a decoded state as a whole: a known preset, valid parameters and model, a view scale
/// within its slider's range, and a solve that succeeds.
pub fn restore(state: AppState, views: Views) -> Result<Restored, String> {
    if presets::find(&state.preset).is_none() {
        return Err(format!("preset: no preset named {:?}", state.preset));
    }
    state.parameters.validate().map_err(|e| e.to_string())?;
    state.hub_forces.validate().map_err(|e| e.to_string())?;
    state
        .bending_modes
        .validate(crate::analysis::CONVERGENCE_MODES)
        .map_err(|e| e.to_string())?;
    if !(-180.0..=180.0).contains(&state.index_angle) {
        return Err(format!(
            "index_angle: must be within [-180, 180] degrees, got {}",
            state.index_angle
        ));
    }
    if let Some(w) = state.forcing_frequency
        && !(w.is_finite() && w > 0.0)
    {
        return Err(format!("forcing_frequency: must be > 0 rad/s, got {w}"));
    }
    views.validate()?;
    let helicopter = Helicopter::new(&state.model)
        .map_err(|e| format!("model: {}", e.to_string().replace('\n', "; ")))?;
    solver::solve(&helicopter, &state.parameters).map_err(|e| e.to_string())?;
    Ok(Restored {
        state,
        views,
        helicopter,
    })
}

#[derive(Serialize)]
struct SavedRef<'a> {
    schema: u32,
    state: &'a AppState,
    views: &'a Views,
}

/// The saved layout's version, read first (every other field skipped): the state is read only
/// once the schema is known.
#[derive(Deserialize)]
struct Schema {
    schema: u32,
}

/// The saved layout.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Saved {
    #[serde(rename = "schema")]
    _schema: u32,
    state: AppState,
    views: Views,
}

/// The state and views as last saved (the web saves on change), and why the last save failed.
#[derive(Default)]
pub struct LastSave {
    saved: Option<(AppState, Views)>,
    failed: Option<String>,
}

impl LastSave {
    /// Saves the state (into the browser's storage) when it changed since the last save;
    /// returns the message to show when that fails, once until the reason changes (the state
    /// stays unsaved, and is tried again when it changes).
    pub fn save(&mut self, state: &AppState, views: &Views) -> Option<String> {
        if self
            .saved
            .as_ref()
            .is_some_and(|(s, v)| (s, v) == (state, views))
        {
            return None;
        }
        match to_saved(state, views).and_then(|json| crate::app::io::persistence::store(&json)) {
            Ok(()) => {
                self.saved = Some((state.clone(), views.clone()));
                self.failed = None;
                None
            }
            Err(message) if self.failed.as_deref() == Some(message.as_str()) => None,
            Err(message) => {
                self.failed = Some(message.clone());
                Some(format!("Not saved in the browser: {message}"))
            }
        }
    }
}

/// The state and views as saved: JSON with its schema version. Fails only if they hold what
/// JSON cannot (a non-finite number), and says so.
pub fn to_saved(state: &AppState, views: &Views) -> Result<String, String> {
    serde_json::to_string(&SavedRef {
        schema: SCHEMA_VERSION,
        state,
        views,
    })
    .map_err(|e| format!("the state could not be written as JSON: {e}"))
}

/// A saved state, checked. The message says why it was not usable.
pub fn from_saved(text: &str) -> Result<Restored, String> {
    let fail =
        |why: String| format!("The saved state was not used ({why}); starting from the defaults.");
    // Read as bytes, like a link's model: one JSON reader in the bundle.
    let bytes = text.as_bytes();
    let Schema { schema } =
        serde_json::from_slice(bytes).map_err(|e| fail(format!("unreadable: {e}")))?;
    if schema != SCHEMA_VERSION {
        return Err(fail(format!(
            "it was saved by another version of Tandem, schema {schema}; \
             this one reads schema {SCHEMA_VERSION}"
        )));
    }
    let saved: Saved =
        serde_json::from_slice(bytes).map_err(|e| fail(format!("unreadable: {e}")))?;
    restore(saved.state, saved.views).map_err(fail)
}

/// The link's fields: short keys, the model only when edited.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Link {
    v: u32,
    preset: String,
    /// Ω, rad/s.
    omega: f64,
    /// ω_f1, rad/s.
    wf: f64,
    /// K_F,1 and K_R,1.
    kf: f64,
    kr: f64,
    /// g_h.
    g: f64,
    case: LoadCase,
    /// Case V's hub forces: front and rear amplitude and phase (degrees), only for case V.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    fa: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    fp: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    ra: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    rp: Option<f64>,
    method: Method,
    /// The forced motion's frequency, rad/s, if picked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    fw: Option<f64>,
    mode: usize,
    /// The N-mode model's modes per component, when the plots show it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    nm: Option<String>,
    fu: FrequencyUnit,
    su: RotorSpeedUnit,
    /// The absorbers added to the preset's model, `S:MASS:FREQUENCY:ZETA` each, `;` between
    /// (none when the model is carried whole).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    ab: Option<String>,
    /// The edited model: JSON, deflated, base64url.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    model: Option<String>,
}

/// The preset's own model, if the preset exists and parses.
fn preset_model(name: &str) -> Option<ModelFile> {
    presets::named(name).and_then(|p| p.model()).ok()
}

/// The URL fragment (without `#`) that reopens this view: slider values, load case, method,
/// selected mode, units, preset and, if edited, the model.
pub fn to_fragment(state: &AppState) -> Result<String, String> {
    let p = &state.parameters;
    // A preset with absorbers added carries only the absorbers.
    let preset_with_absorbers = preset_model(&state.preset).map(|model| ModelFile {
        absorbers: state.model.absorbers.clone(),
        ..model
    });
    let edited = preset_with_absorbers.as_ref() != Some(&state.model);
    let absorbers = &state.model.absorbers;
    let ab = (!edited && !absorbers.is_empty()).then(|| {
        let each: Vec<String> = absorbers.iter().map(ToString::to_string).collect();
        each.join(";")
    });
    let (v, forces) = (state.case == LoadCase::V, state.hub_forces);
    let link = Link {
        v: LINK_VERSION,
        preset: state.preset.clone(),
        omega: p.rotor_speed,
        wf: p.fuselage_bending_frequency,
        kf: p.southwell_front,
        kr: p.southwell_rear,
        g: p.structural_damping,
        case: state.case,
        fa: v.then_some(forces.front.amplitude),
        fp: v.then_some(forces.front.phase),
        ra: v.then_some(forces.rear.amplitude),
        rp: v.then_some(forces.rear.phase),
        method: state.method,
        fw: state.forcing_frequency,
        mode: state.selected_mode,
        nm: (state.basis == Basis::Structure).then(|| state.bending_modes.to_string()),
        fu: state.units.frequency,
        su: state.units.rotor_speed,
        ab,
        model: edited.then(|| encode_model(&state.model)).transpose()?,
    };
    serde_urlencoded::to_string(&link).map_err(|e| format!("the link could not be written: {e}"))
}

fn encode_model(model: &ModelFile) -> Result<String, String> {
    let json =
        serde_json::to_vec(model).map_err(|e| format!("the model could not be written: {e}"))?;
    Ok(pack(&json))
}

fn decode_model(text: &str) -> Result<ModelFile, String> {
    let json = unpack(text, MAX_MODEL_BYTES).map_err(|e| format!("model: {e}"))?;
    serde_json::from_slice(&json).map_err(|e| format!("model: {e}"))
}

/// Opens a link's fragment (with or without the leading `#`). Everything not in a link takes
/// the preset's defaults. The message names what is wrong.
pub fn from_fragment(fragment: &str) -> Result<Restored, String> {
    let fail = |why: String| format!("The link was not used ({why}); showing the defaults.");
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    if fragment.len() > MAX_FRAGMENT_LEN {
        return Err(fail(format!(
            "it is {} characters long, more than {MAX_FRAGMENT_LEN}",
            fragment.len()
        )));
    }
    let pairs: Vec<(String, String)> =
        serde_urlencoded::from_str(fragment).map_err(|e| fail(e.to_string()))?;
    let version = pairs
        .iter()
        .find(|(k, _)| k == "v")
        .map(|(_, v)| v.as_str());
    if version != Some(LINK_VERSION.to_string().as_str()) {
        return Err(fail(format!(
            "link version {}, this Tandem reads version {LINK_VERSION}",
            version.unwrap_or("missing")
        )));
    }
    let link: Link = serde_urlencoded::from_str(fragment).map_err(|e| fail(e.to_string()))?;
    let preset = presets::named(&link.preset).map_err(|e| fail(e.to_string()))?;
    let mut model = match &link.model {
        Some(text) => decode_model(text).map_err(fail)?,
        None => preset.model().map_err(|e| fail(e.to_string()))?,
    };
    if let Some(text) = &link.ab {
        let absorbers: Result<Vec<Absorber>, String> =
            text.split(';').map(str::parse::<Absorber>).collect();
        model.absorbers = absorbers.map_err(|e| fail(format!("ab: {e}")))?;
    }
    let helicopter = Helicopter::new(&model)
        .map_err(|e| fail(format!("model: {}", e.to_string().replace('\n', "; "))))?;
    let defaults = AppState::for_preset(&preset, &helicopter);
    let structure = link
        .nm
        .as_deref()
        .map(|text| {
            text.parse::<BendingModes>()
                .map_err(|e| fail(format!("nm: {e}")))
        })
        .transpose()?;
    let state = AppState {
        bending_modes: structure.unwrap_or(defaults.bending_modes),
        basis: if structure.is_some() {
            Basis::Structure
        } else {
            Basis::Given
        },
        parameters: Parameters {
            rotor_speed: link.omega,
            fuselage_bending_frequency: link.wf,
            southwell_front: link.kf,
            southwell_rear: link.kr,
            structural_damping: link.g,
        },
        case: link.case,
        hub_forces: HubForces {
            front: HubForce::new(
                link.fa.unwrap_or(HubForces::DEFAULT.front.amplitude),
                link.fp.unwrap_or(HubForces::DEFAULT.front.phase),
            ),
            rear: HubForce::new(
                link.ra.unwrap_or(HubForces::DEFAULT.rear.amplitude),
                link.rp.unwrap_or(HubForces::DEFAULT.rear.phase),
            ),
        },
        method: link.method,
        forcing_frequency: link.fw,
        selected_mode: link.mode,
        units: Units {
            frequency: link.fu,
            rotor_speed: link.su,
        },
        ..defaults
    };
    restore(state, Views::default()).map_err(fail)
}
