//! The web entry: starts the app on the page's canvas and shows a message in the page if it
//! fails to start or panics.

use wasm_bindgen::JsCast as _;

/// Id of the canvas in `web/index.html`.
const CANVAS_ID: &str = "tandem_canvas";

pub fn start() {
    wasm_bindgen_futures::spawn_local(async {
        let runner = eframe::WebRunner::new();
        let result = match canvas() {
            Ok(canvas) => runner
                .start(
                    canvas,
                    eframe::WebOptions::default(),
                    Box::new(|cc| {
                        tandem::app::install_fonts(&cc.egui_ctx);
                        let (fragment, saved) = page_state();
                        Ok(Box::new(tandem::app::TandemApp::restore(
                            fragment.as_deref(),
                            saved.as_deref(),
                        )?))
                    }),
                )
                .await
                .map_err(|e| e.as_string().unwrap_or_else(|| format!("{e:?}"))),
            Err(message) => Err(message),
        };
        match result {
            Ok(()) => set_status(None),
            Err(message) => set_status(Some(&format!(
                "Tandem could not start: {message}. It needs WebGL2 and WebAssembly."
            ))),
        }
        watch_for_panic(runner);
    });
}

/// The link's fragment and the saved state, if the page has them.
fn page_state() -> (Option<String>, Option<String>) {
    let Some(window) = web_sys::window() else {
        return (None, None);
    };
    let fragment = window.location().hash().ok();
    let saved = window
        .local_storage()
        .ok()
        .flatten()
        .and_then(|s| s.get_item(tandem::app::session::STORAGE_KEY).ok().flatten());
    (fragment, saved)
}

fn canvas() -> Result<web_sys::HtmlCanvasElement, String> {
    web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id(CANVAS_ID))
        .ok_or_else(|| format!("no element #{CANVAS_ID} in the page"))?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .map_err(|_| format!("#{CANVAS_ID} is not a canvas"))
}

/// Hides the loading indicator, or replaces it with `message`.
fn set_status(message: Option<&str>) {
    let Some(status) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("status"))
    else {
        return;
    };
    match message {
        None => status.remove(),
        Some(text) => {
            status.set_text_content(Some(text));
            let _ = status.set_attribute("class", "error");
        }
    }
}

/// Checks once a second whether the app panicked and says so in the page.
fn watch_for_panic(runner: eframe::WebRunner) {
    wasm_bindgen_futures::spawn_local(async move {
        loop {
            sleep_ms(1000).await;
            if runner.has_panicked() {
                let summary = runner
                    .panic_summary()
                    .map_or_else(|| "unknown error".to_owned(), |s| s.message());
                show_panic(&summary);
                return;
            }
        }
    });
}

fn show_panic(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Ok(element) = document.create_element("p") {
        element.set_text_content(Some(&format!(
            "Tandem stopped with an error: {message}. Reload the page to start again."
        )));
        let _ = element.set_attribute("class", "error");
        if let Some(body) = document.body() {
            let _ = body.append_child(&element);
        }
    }
}

async fn sleep_ms(ms: i32) {
    let promise = js_sys::Promise::new(&mut |resolve, _| {
        if let Some(window) = web_sys::window() {
            let _ = window.set_timeout_with_callback_and_timeout_and_arguments_0(&resolve, ms);
        }
    });
    let _ = wasm_bindgen_futures::JsFuture::from(promise).await;
}
