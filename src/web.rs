//! The web entry: starts the app on the page's canvas and shows a message in the page if it
//! fails to start or panics; in a design map's worker (`assets/map-worker.js`, no window) the
//! module computes its share of a map instead ([`MapWorker`]).

use tandem::solver::design::{MapJob, encode_cell};
use wasm_bindgen::JsCast as _;

/// Id of the canvas in `web/index.html`.
const CANVAS_ID: &str = "tandem_canvas";

/// The fragment that makes the app panic in its first frame: the browser test's trigger for
/// the crash screen (it harms nothing but the page that asks for it).
const PANIC_TRIGGER: &str = "#tandem-test-panic";

pub fn start() {
    // A worker runs the same module for the map's cells alone.
    if web_sys::window().is_none() {
        return;
    }
    report_time("main");
    wasm_bindgen_futures::spawn_local(async {
        let runner = eframe::WebRunner::new();
        // After eframe's own hook (installed by `new`), which it still calls first.
        report_panics_to_the_page();
        let result = match canvas() {
            Ok(canvas) => runner
                .start(
                    canvas,
                    eframe::WebOptions::default(),
                    Box::new(|cc| {
                        report_time("app");
                        tandem::app::install_fonts(&cc.egui_ctx);
                        let (fragment, saved) = page_state();
                        if fragment.as_deref() == Some(PANIC_TRIGGER) {
                            return Ok(Box::new(PanicOnFirstFrame));
                        }
                        let app =
                            tandem::app::TandemApp::restore(fragment.as_deref(), saved.as_deref())?;
                        report_time("analysed");
                        Ok(Box::new(FirstFrameTimed { app, drawn: false }))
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
    });
}

/// Logs when the start reaches `what` (ms since the page's start): the browser test reads it
/// to tell the module's compile and start from the app's first frame.
fn report_time(what: &str) {
    if let Some(performance) = web_sys::window().and_then(|w| w.performance()) {
        let message = format!("tandem start: {what} at {:.0} ms", performance.now());
        web_sys::console::log_1(&message.into());
    }
}

/// The app, with the start and end of its first frame reported (see [`report_time`]).
struct FirstFrameTimed {
    app: tandem::app::TandemApp,
    drawn: bool,
}

impl eframe::App for FirstFrameTimed {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        if self.drawn {
            return eframe::App::ui(&mut self.app, ui, frame);
        }
        report_time("first_frame");
        eframe::App::ui(&mut self.app, ui, frame);
        report_time("first_frame_drawn");
        self.drawn = true;
        // The design map's workers start now, idle until a map is asked for.
        let _ = tandem::app::io::workers::shared(ui.ctx());
    }
}

/// The test trigger's app.
struct PanicOnFirstFrame;

impl eframe::App for PanicOnFirstFrame {
    fn ui(&mut self, _ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        panic!("the test trigger {PANIC_TRIGGER} asked for a panic");
    }
}

/// A panic's message goes to the page's crash screen (`tandemCrashed` in web/index.html)
/// before the module traps (panic = "abort"); the page's error handler shows the screen for any
/// other trap.
fn report_panics_to_the_page() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        previous(info);
        let Some(window) = web_sys::window() else {
            return;
        };
        if let Ok(crashed) = js_sys::Reflect::get(&window, &"tandemCrashed".into())
            && let Ok(crashed) = crashed.dyn_into::<js_sys::Function>()
        {
            let _ = crashed.call1(&window, &info.to_string().into());
        }
    }));
}

/// The link's fragment and the saved state, if the page has them.
fn page_state() -> (Option<String>, Option<String>) {
    let Some(window) = web_sys::window() else {
        return (None, None);
    };
    let fragment = window.location().hash().ok();
    let saved = tandem::app::io::persistence::load_from_browser();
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

/// A design map's worker's share of a map (`assets/map-worker.js` calls it): the cells of
/// its share, coarse first, a slice of time at a time, as records
/// (`tandem::solver::design::encode_cell`).
#[wasm_bindgen::prelude::wasm_bindgen]
pub struct MapWorker {
    job: MapJob,
}

#[wasm_bindgen::prelude::wasm_bindgen]
impl MapWorker {
    /// Share `share` of `of` of the map whose model (JSON) and numbers are given
    /// (`tandem::app::io::workers::encode_request`).
    #[wasm_bindgen::prelude::wasm_bindgen(constructor)]
    pub fn new(
        model: &[u8],
        numbers: &[f64],
        share: usize,
        of: usize,
    ) -> Result<MapWorker, wasm_bindgen::JsError> {
        let job = tandem::app::io::workers::worker_job(model, numbers, share, of)
            .map_err(|e| wasm_bindgen::JsError::new(&e))?;
        Ok(Self { job })
    }

    /// The next cells of its share, computed for about `budget_ms`.
    pub fn advance(&mut self, budget_ms: f64) -> Vec<f64> {
        let start = web_time::Instant::now();
        let mut records = Vec::new();
        while !self.job.exhausted() && start.elapsed().as_secs_f64() * 1e3 < budget_ms {
            for (index, cell) in self.job.advance(16) {
                records.extend(encode_cell(index, &cell));
            }
        }
        records
    }

    /// Whether its share is all computed.
    pub fn exhausted(&self) -> bool {
        self.job.exhausted()
    }
}
