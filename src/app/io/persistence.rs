//! The saved state on both platforms, under one storage key: the web saves it on every change
//! into the browser's storage and reads it at start (`web.rs`); the desktop saves it through
//! eframe's storage when the window closes and reads it when the window opens (`cli`). What is
//! saved, and how it is checked when read, is `session`'s.

use crate::app::{TandemApp, session};

/// Key of the saved state in browser storage and eframe's storage.
pub const STORAGE_KEY: &str = "tandem.state";

impl TandemApp {
    /// The state to save (JSON with its schema version).
    pub fn saved_state(&self) -> Result<String, String> {
        session::to_saved(&self.state, &self.views)
    }

    /// Saves the state when it changed and was solved (an invalid model or value is not worth
    /// returning to after a reload: it would be refused, so the last good save stays).
    pub(crate) fn persist(&mut self) {
        let solved = self.document.model_errors.is_empty() && self.compute.error.is_none();
        let current = (&self.state, &self.views);
        if !solved
            || self
                .io
                .saved
                .as_ref()
                .is_some_and(|(s, v)| (s, v) == current)
        {
            return;
        }
        match self.saved_state().and_then(|json| store(&json)) {
            Ok(()) => {
                self.io.saved = Some((self.state.clone(), self.views.clone()));
                self.io.save_failed = None;
            }
            // Said once: the state stays unsaved, and is tried again when it changes.
            Err(message) => {
                if self.io.save_failed.as_deref() != Some(message.as_str()) {
                    self.shell
                        .notices
                        .push(format!("Not saved in the browser: {message}"));
                    self.io.save_failed = Some(message);
                }
            }
        }
    }

    /// Saves the state in eframe's storage (the desktop, when the window closes), if it was
    /// solved.
    pub(crate) fn save_to(&self, storage: &mut dyn eframe::Storage) {
        if self.document.model_errors.is_empty() && self.compute.error.is_none() {
            match self.saved_state() {
                Ok(json) => storage.set_string(STORAGE_KEY, json),
                // The window is closing: the log is the only place left to say it.
                Err(message) => eprintln!("tandem: the state was not saved: {message}"),
            }
        }
    }
}

/// The state eframe's storage holds (the desktop), if any.
pub fn load_from(storage: &dyn eframe::Storage) -> Option<String> {
    storage.get_string(STORAGE_KEY)
}

/// The state the browser's storage holds, if any.
#[cfg(target_arch = "wasm32")]
pub fn load_from_browser() -> Option<String> {
    web_sys::window()?
        .local_storage()
        .ok()
        .flatten()?
        .get_item(STORAGE_KEY)
        .ok()
        .flatten()
}

/// Saves the state in the browser's storage; says why not where storage is off or full.
#[cfg(target_arch = "wasm32")]
fn store(json: &str) -> Result<(), String> {
    let js_error = |e: wasm_bindgen::JsValue| e.as_string().unwrap_or_else(|| format!("{e:?}"));
    let storage = web_sys::window()
        .ok_or("no window")?
        .local_storage()
        .map_err(js_error)?
        .ok_or("the browser offers no storage here")?;
    storage.set_item(STORAGE_KEY, json).map_err(js_error)
}

/// The desktop saves through eframe's storage when the window closes ([`TandemApp::save_to`]).
#[cfg(not(target_arch = "wasm32"))]
#[allow(clippy::unnecessary_wraps)] // the web's signature
fn store(_json: &str) -> Result<(), String> {
    Ok(())
}
