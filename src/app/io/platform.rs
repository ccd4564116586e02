//! What differs between the desktop and the page: saving a file (a dialog, or a browser
//! download), picking one, and on the web the address, the storage and the page's text readout.

use std::cell::RefCell;
use std::rc::Rc;

/// The page's elements the app writes (see [`publish`]): the text readout of the result, the
/// message shown to the user, and the layout's rectangles as JSON.
pub const PAGE_ELEMENTS: [&str; 3] = ["readout", "notice", "layout"];

/// A file the user picked or dropped, waiting for the next frame.
#[derive(Debug, Clone)]
pub struct Picked {
    pub name: String,
    /// Its contents, or why they could not be read.
    pub bytes: Result<Vec<u8>, String>,
}

/// Files picked asynchronously (the browser's picker answers after the frame that asked).
pub type Inbox = Rc<RefCell<Vec<Picked>>>;

/// An image as a PNG file.
pub fn encode_png(image: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [width, height] = image.size;
    let (width, height) = (
        u32::try_from(width).map_err(|e| e.to_string())?,
        u32::try_from(height).map_err(|e| e.to_string())?,
    );
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width, height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer
        .write_image_data(image.as_raw())
        .map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())?;
    Ok(bytes)
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    use super::{Inbox, Picked};
    use crate::app::flow::document::MAX_IMPORT_BYTES;

    /// Asks where to save and writes the file; `Ok(None)` when the user cancels.
    pub fn save_file(name: &str, _mime: &str, bytes: &[u8]) -> Result<Option<String>, String> {
        let Some(path) = rfd::FileDialog::new().set_file_name(name).save_file() else {
            return Ok(None);
        };
        std::fs::write(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(Some(path.display().to_string()))
    }

    /// Asks for a model file and reads it (refusing large files before reading them).
    pub fn pick_model_file(inbox: &Inbox, _ctx: &egui::Context) -> Result<(), String> {
        let Some(path) = rfd::FileDialog::new()
            .add_filter("Tandem model (TOML)", &["toml"])
            .pick_file()
        else {
            return Ok(());
        };
        let size = std::fs::metadata(&path)
            .map_err(|e| format!("{}: {e}", path.display()))?
            .len();
        if size > MAX_IMPORT_BYTES as u64 {
            return Err(format!(
                "{}: {size} bytes, more than the {MAX_IMPORT_BYTES} an import may have",
                path.display()
            ));
        }
        let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let name = path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        inbox.borrow_mut().push(Picked {
            name,
            bytes: Ok(bytes),
        });
        Ok(())
    }

    /// Reads a dropped file (refusing large files before reading them).
    #[allow(clippy::needless_pass_by_value)] // the web's reader takes it into its task
    pub fn read_dropped(
        file: egui::DroppedFileHandle,
        inbox: &Inbox,
        _ctx: &egui::Context,
    ) -> Result<(), String> {
        let path = file.path();
        let name = path.display().to_string();
        if let Ok(metadata) = std::fs::metadata(path)
            && metadata.len() > MAX_IMPORT_BYTES as u64
        {
            return Err(format!(
                "{name}: {} bytes, more than the {MAX_IMPORT_BYTES} an import may have",
                metadata.len()
            ));
        }
        let bytes = file.bytes().map_err(|e| format!("{name}: {e}"))?;
        inbox.borrow_mut().push(Picked {
            name,
            bytes: Ok(bytes),
        });
        Ok(())
    }

    /// The desktop has no page address.
    pub fn share(_fragment: &str) -> Option<String> {
        None
    }

    /// The desktop has no page.
    pub fn publish(_id: &str, _text: &str) {}

    /// The desktop has no console the browser test reads.
    pub fn log(_message: &str) {}

    /// The window full screen, or back.
    pub fn toggle_fullscreen(ctx: &egui::Context) -> Result<(), String> {
        let fullscreen = ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
        ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(!fullscreen));
        Ok(())
    }
}

#[cfg(target_arch = "wasm32")]
mod imp {
    use wasm_bindgen::JsCast as _;

    use super::{Inbox, Picked};

    fn document() -> Result<web_sys::Document, String> {
        web_sys::window()
            .and_then(|w| w.document())
            .ok_or_else(|| "no document".to_owned())
    }

    #[allow(clippy::needless_pass_by_value)] // the shape `map_err` takes
    fn js_error(e: wasm_bindgen::JsValue) -> String {
        e.as_string().unwrap_or_else(|| format!("{e:?}"))
    }

    /// Offers the bytes as a browser download.
    pub fn save_file(name: &str, mime: &str, bytes: &[u8]) -> Result<Option<String>, String> {
        let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
        let options = web_sys::BlobPropertyBag::new();
        options.set_type(mime);
        let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
            .map_err(js_error)?;
        let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js_error)?;
        let anchor: web_sys::HtmlAnchorElement = document()?
            .create_element("a")
            .map_err(js_error)?
            .dyn_into()
            .map_err(|_| "not an anchor".to_owned())?;
        anchor.set_href(&url);
        anchor.set_download(name);
        anchor.click();
        let _ = web_sys::Url::revoke_object_url(&url);
        Ok(Some(format!("{name} (download)")))
    }

    /// Opens the browser's file picker; the file arrives in `inbox` a few frames later.
    pub fn pick_model_file(inbox: &Inbox, ctx: &egui::Context) -> Result<(), String> {
        let inbox = inbox.clone();
        let ctx = ctx.clone();
        wasm_bindgen_futures::spawn_local(async move {
            let Some(file) = rfd::AsyncFileDialog::new()
                .add_filter("Tandem model (TOML)", &["toml"])
                .pick_file()
                .await
            else {
                return;
            };
            let bytes = file.read().await;
            inbox.borrow_mut().push(Picked {
                name: file.file_name(),
                bytes: Ok(bytes),
            });
            ctx.request_repaint();
        });
        Ok(())
    }

    /// Reads a file dropped on the page; it arrives in `inbox` a few frames later.
    pub fn read_dropped(
        file: egui::DroppedFileHandle,
        inbox: &Inbox,
        ctx: &egui::Context,
    ) -> Result<(), String> {
        let inbox = inbox.clone();
        let ctx = ctx.clone();
        wasm_bindgen_futures::spawn_local(async move {
            let name = file.path().display().to_string();
            // A file that cannot be read says so when it arrives.
            let bytes = file.bytes_async().await;
            inbox.borrow_mut().push(Picked { name, bytes });
            ctx.request_repaint();
        });
        Ok(())
    }

    /// Puts `fragment` in the address bar (without a new history entry) and returns the whole
    /// link.
    pub fn share(fragment: &str) -> Option<String> {
        let window = web_sys::window()?;
        let href = window.location().href().ok()?;
        let base = href.split('#').next().unwrap_or(&href);
        let link = format!("{base}#{fragment}");
        if let Ok(history) = window.history() {
            let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&link));
        }
        Some(link)
    }

    /// The page full screen (the browser's Fullscreen API), or back.
    pub fn toggle_fullscreen(_ctx: &egui::Context) -> Result<(), String> {
        let document = document()?;
        if document.fullscreen_element().is_some() {
            document.exit_fullscreen();
            Ok(())
        } else {
            document
                .document_element()
                .ok_or("no document element")?
                .request_fullscreen()
                .map_err(js_error)
        }
    }

    /// Writes `text` into the page's element `id` (one of [`super::PAGE_ELEMENTS`]; a page
    /// without it is left alone).
    pub fn publish(id: &str, text: &str) {
        if let Ok(Some(element)) = document().map(|d| d.get_element_by_id(id)) {
            element.set_text_content(Some(text));
        }
    }

    /// A line on the browser's console (the browser test reads the timings there).
    pub fn log(message: &str) {
        web_sys::console::log_1(&message.into());
    }
}

pub use imp::{log, pick_model_file, publish, read_dropped, save_file, share, toggle_fullscreen};
