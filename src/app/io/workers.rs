//! The design map's cells computed off the page's thread: on the web, module workers
//! (`assets/map-worker.js`) that each run the app's own compiled module and take a share of a
//! map ([`MapJob::share`]); the page's frames only take the cells in. Natively there are none,
//! and the map is computed in the frames ([`MapWorkers::start`] is `None`).
//!
//! [`MapJob::share`]: crate::solver::design::MapJob::share

use crate::app::flow::compute::Compute;
use crate::app::flow::map::{Advanced, CellWorkers};
use crate::model::ModelFile;
use crate::solver::design::{MapJob, MapRequest};

/// A map request as a worker is sent it: the model as JSON (the link's writer) and the rest
/// as numbers.
pub fn encode_request(request: &MapRequest) -> Result<(Vec<u8>, Vec<f64>), String> {
    let model = serde_json::to_vec(&request.model).map_err(|e| e.to_string())?;
    Ok((model, request.numbers()))
}

/// A worker's job: share `share` of `of` of the map [`encode_request`] wrote.
pub fn worker_job(
    model: &[u8],
    numbers: &[f64],
    share: usize,
    of: usize,
) -> Result<MapJob, String> {
    let model: ModelFile = serde_json::from_slice(model).map_err(|e| format!("model: {e}"))?;
    let request = MapRequest::from_numbers(model, numbers).map_err(|e| e.to_string())?;
    let job = MapJob::from_request(request, crate::ranges::MAX_MAP_CELLS);
    Ok(job.map_err(|e| e.to_string())?.share(share, of))
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    use crate::solver::design::MapRequest;

    /// None natively: the map is computed in the frames.
    pub struct MapWorkers(());

    impl MapWorkers {
        pub fn start(_ctx: &egui::Context) -> Result<Self, String> {
            Err("the desktop computes the map in its frames".into())
        }

        pub fn submit(&self, _request: &MapRequest) -> bool {
            false
        }

        pub fn drain(&self) -> Vec<f64> {
            Vec::new()
        }

        pub fn failed(&self) -> bool {
            true
        }
    }
}

#[cfg(target_arch = "wasm32")]
mod imp {
    use std::cell::RefCell;
    use std::rc::Rc;

    use js_sys::{Float64Array, Object, Reflect};
    use wasm_bindgen::JsCast as _;
    use wasm_bindgen::prelude::{Closure, JsValue};

    use crate::solver::design::MapRequest;

    /// The script each worker runs (copied into the bundle by `web/index.html`).
    const SCRIPT: &str = "./map-worker.js";
    /// Workers at most.
    const MAX_WORKERS: usize = 4;

    /// What the workers sent for the current map.
    #[derive(Default)]
    struct Inbox {
        job: u32,
        records: Vec<f64>,
        failed: bool,
    }

    /// The workers, and the records of the current map they sent.
    pub struct MapWorkers {
        workers: Vec<web_sys::Worker>,
        inbox: Rc<RefCell<Inbox>>,
        _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
        _on_error: Closure<dyn FnMut(web_sys::Event)>,
    }

    fn field(object: &JsValue, name: &str) -> JsValue {
        Reflect::get(object, &name.into()).unwrap_or(JsValue::UNDEFINED)
    }

    /// `{ name: value, … }`.
    fn message(fields: &[(&str, JsValue)]) -> Object {
        let object = Object::new();
        for (name, value) in fields {
            let _ = Reflect::set(&object, &(*name).into(), value);
        }
        object
    }

    impl MapWorkers {
        /// One worker per core but one (at least one, at most four), each sent the compiled
        /// module; why not if the page cannot start them. The page's own thread keeps a core:
        /// it draws the frame that asked for the map while the workers compute, and where
        /// frames are drawn in software (a headless browser) a worker on every core doubled
        /// that frame's ~200 ms and the map came later, not sooner.
        pub fn start(ctx: &egui::Context) -> Result<Self, String> {
            let window = web_sys::window().ok_or("no window")?;
            let cores = window.navigator().hardware_concurrency() as usize;
            let count = cores.saturating_sub(1).clamp(1, MAX_WORKERS);
            let inbox = Rc::new(RefCell::new(Inbox::default()));
            let on_message = {
                let (inbox, ctx) = (inbox.clone(), ctx.clone());
                Closure::<dyn FnMut(_)>::new(move |event: web_sys::MessageEvent| {
                    let data = event.data();
                    let mut inbox = inbox.borrow_mut();
                    if field(&data, "job").as_f64() != Some(f64::from(inbox.job)) {
                        return;
                    }
                    if field(&data, "error").is_truthy() {
                        inbox.failed = true;
                    }
                    if let Ok(records) = field(&data, "records").dyn_into::<Float64Array>() {
                        inbox.records.extend(records.to_vec());
                    }
                    // The frames ask for themselves while the map fills; its end is at once.
                    if field(&data, "last").is_truthy() || inbox.failed {
                        ctx.request_repaint();
                    }
                })
            };
            let on_error = {
                let (inbox, ctx) = (inbox.clone(), ctx.clone());
                Closure::<dyn FnMut(_)>::new(move |_: web_sys::Event| {
                    inbox.borrow_mut().failed = true;
                    ctx.request_repaint();
                })
            };
            let options = web_sys::WorkerOptions::new();
            options.set_type(web_sys::WorkerType::Module);
            let module = message(&[("module", wasm_bindgen::module())]);
            let mut workers = Vec::with_capacity(count);
            for _ in 0..count {
                let worker = web_sys::Worker::new_with_options(SCRIPT, &options)
                    .map_err(|e| format!("a map worker did not start: {e:?}"))?;
                worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
                worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
                worker
                    .post_message(&module)
                    .map_err(|e| format!("a map worker was not sent the module: {e:?}"))?;
                workers.push(worker);
            }
            Ok(Self {
                workers,
                inbox,
                _on_message: on_message,
                _on_error: on_error,
            })
        }

        /// Sends a new map, each worker its share; the last map's records are dropped.
        /// False if it could not be sent (then the frames compute it).
        pub fn submit(&self, request: &MapRequest) -> bool {
            let Ok((model, numbers)) = super::encode_request(request) else {
                return false;
            };
            let (model, numbers) = (
                js_sys::Uint8Array::from(model.as_slice()),
                Float64Array::from(numbers.as_slice()),
            );
            let mut inbox = self.inbox.borrow_mut();
            if inbox.failed {
                return false;
            }
            inbox.job = inbox.job.wrapping_add(1);
            inbox.records.clear();
            let of = self.workers.len();
            self.workers.iter().enumerate().all(|(share, worker)| {
                let task = message(&[
                    ("job", f64::from(inbox.job).into()),
                    ("model", model.clone().into()),
                    ("numbers", numbers.clone().into()),
                    ("share", (share as f64).into()),
                    ("of", (of as f64).into()),
                ]);
                worker.post_message(&task).is_ok()
            })
        }

        /// The records of the current map sent since the last call.
        pub fn drain(&self) -> Vec<f64> {
            std::mem::take(&mut self.inbox.borrow_mut().records)
        }

        /// Whether a worker failed (the frames then compute the map).
        pub fn failed(&self) -> bool {
            self.inbox.borrow().failed
        }
    }
}

pub use imp::MapWorkers;

/// More of the design map shown, computed in the frame or taken in from the page's workers;
/// the next frame asked for until it is done.
pub fn advance_map(compute: &mut Compute, ctx: &egui::Context) {
    let workers = shared(ctx);
    let workers = workers.as_deref().map(|w| w as &dyn CellWorkers);
    match compute.advance_map(workers) {
        Advanced::Idle => {}
        // Until a worker's last cells ask for a frame at once, about three a second: where
        // frames are drawn in software (a headless browser) each takes a core from the workers
        // for ~150 ms, and a 200 × 200 map is done before the first of them.
        Advanced::Waiting => ctx.request_repaint_after(std::time::Duration::from_millis(300)),
        Advanced::Computing => ctx.request_repaint(),
        Advanced::Done(line) => {
            super::platform::log(&line);
            ctx.request_repaint();
        }
    }
}

impl CellWorkers for MapWorkers {
    fn submit(&self, request: &MapRequest) -> bool {
        MapWorkers::submit(self, request)
    }

    fn drain(&self) -> Vec<f64> {
        MapWorkers::drain(self)
    }

    fn failed(&self) -> bool {
        MapWorkers::failed(self)
    }
}

thread_local! {
    static SHARED: std::cell::OnceCell<Option<std::rc::Rc<MapWorkers>>> =
        const { std::cell::OnceCell::new() };
}

/// The page's workers, started at the first call (the web entry calls it after the first
/// frame, so that they are ready when a map is asked for). Workers that cannot start say why
/// in the browser's console, once; the maps are then computed in the frames.
pub fn shared(ctx: &egui::Context) -> Option<std::rc::Rc<MapWorkers>> {
    SHARED.with(|s| {
        s.get_or_init(|| match MapWorkers::start(ctx) {
            Ok(workers) => Some(std::rc::Rc::new(workers)),
            Err(why) => {
                super::platform::log(&format!("Tandem computes maps in its frames: {why}"));
                None
            }
        })
        .clone()
    })
}
