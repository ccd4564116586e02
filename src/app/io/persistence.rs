//! The saved state on both platforms, under one storage key: the web saves it on every change
//! into the browser's storage and reads it at start (`web.rs`); the desktop saves it through
//! eframe's storage when the window closes and reads it when the window opens (`cli`). What is
//! saved, and how it is checked when read, is `session`'s; when, `TandemApp::persist`.

/// Key of the saved state in browser storage and eframe's storage.
pub const STORAGE_KEY: &str = "tandem.state";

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
pub fn store(json: &str) -> Result<(), String> {
    let js_error = |e: wasm_bindgen::JsValue| e.as_string().unwrap_or_else(|| format!("{e:?}"));
    let storage = web_sys::window()
        .ok_or("no window")?
        .local_storage()
        .map_err(js_error)?
        .ok_or("the browser offers no storage here")?;
    storage.set_item(STORAGE_KEY, json).map_err(js_error)
}

/// The desktop saves through eframe's storage when the window closes (`TandemApp::save`).
#[cfg(not(target_arch = "wasm32"))]
#[allow(clippy::unnecessary_wraps)] // the web's signature
pub fn store(_json: &str) -> Result<(), String> {
    Ok(())
}
