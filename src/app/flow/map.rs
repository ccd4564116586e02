//! The design map's work, owned by the compute layer: the job of the map the panel asks for
//! ([`MapWork::ask`]), computed a little each frame the map is shown, coarse first, or by the
//! page's workers ([`MapWork::advance`]); and the detuning ("Find the nearest design",
//! [`MapWork::detune`]). The panel draws what is here and asks by actions.

use crate::solver::Helicopter;
use crate::solver::design::{
    Axis, CELL_RECORD, Cell, Design, Grid, MapJob, MapRequest, MapSettings, decode_cell,
};
use crate::solver::detune::{Bound, Detuned, nearest_with_margin};

/// What the map panel asks to be computed: today's design (its parameters off the axes, which
/// the map does not depend on), the axes and what a cell measures.
#[derive(Debug, Clone, PartialEq)]
pub struct MapQuery {
    pub design: Design,
    pub x: Axis,
    pub y: Axis,
    pub settings: MapSettings,
}

/// A detuning asked for: from `design`, the parameters of `bounds` varied within them, to the
/// margin `target` (%).
#[derive(Debug, Clone, PartialEq)]
pub struct DetuneQuery {
    pub design: Design,
    pub bounds: Vec<Bound>,
    pub target: f64,
}

/// The page's workers, as the map sees them (`io::workers` has them).
pub trait CellWorkers {
    /// Hands them a map's request; false if they did not take it.
    fn submit(&self, request: &MapRequest) -> bool;
    /// The cell records that came in since the last call ([`CELL_RECORD`] numbers each).
    fn drain(&self) -> Vec<f64>;
    /// They stopped working.
    fn failed(&self) -> bool;
}

/// What an [`MapWork::advance`] did.
pub enum Advanced {
    /// Nothing to do: no map asked for, or done.
    Idle,
    /// Cells came in from the workers: the next frame in a while.
    Waiting,
    /// Cells computed in the frame: the next frame at once.
    Computing,
    /// The map is done: what it took, for the log.
    Done(String),
}

/// The design map's job and the detuning, kept between frames.
#[derive(Debug, Default)]
pub struct MapWork {
    /// The last query asked (its map, or why there is none).
    asked: Option<MapQuery>,
    job: Option<Box<MapJob>>,
    /// Counts the jobs started, so that what is drawn of one is not taken for another's.
    jobs: u64,
    /// The job is the workers' (handed to them at the first advance).
    remote: Option<bool>,
    /// Why the last query made no map, or the last detuning found nothing.
    message: Option<String>,
    /// The detuning found, with its bounds and the design it started from.
    detuned: Option<(Vec<Bound>, Detuned, Design)>,
    /// When the map was asked for, how long it took (ms, once done), its longest frame's work
    /// (ms), the frames that computed or took in cells and their work in all (ms).
    started: Option<web_time::Instant>,
    took_ms: Option<f64>,
    longest_ms: f64,
    frames: usize,
    working_ms: f64,
}

impl MapWork {
    /// The map's job, once asked for.
    pub fn job(&self) -> Option<&MapJob> {
        self.job.as_deref()
    }

    /// Which job [`Self::job`] is (a new one each query that changes the map).
    pub fn job_number(&self) -> u64 {
        self.jobs
    }

    /// How much of the map is computed (none before it is asked for), 0 to 1.
    pub fn progress(&self) -> Option<f64> {
        self.job.as_ref().map(|job| job.progress())
    }

    /// The map's cell at (i, j), once computed, with its design.
    pub fn cell(&self, i: usize, j: usize) -> Option<(Design, Cell)> {
        let job = self.job.as_ref()?;
        let index = j * job.grid.x.count + i;
        let cell = job.cells.get(index)?.as_ref()?.as_ref().ok()?;
        Some((job.grid.design(index), *cell))
    }

    /// The last detuning: its bounds, what it found, and the design it started from.
    pub fn detuning(&self) -> Option<&(Vec<Bound>, Detuned, Design)> {
        self.detuned.as_ref()
    }

    /// The last detuning's outcome.
    pub fn detuned(&self) -> Option<&Detuned> {
        self.detuned.as_ref().map(|(_, found, _)| found)
    }

    /// Why the last query made no map, or the last detuning found nothing.
    pub fn message(&self) -> Option<&str> {
        self.message.as_deref()
    }

    /// How long the map took, ms, once done.
    pub fn took_ms(&self) -> Option<f64> {
        self.took_ms
    }

    /// Whether `query` was the last asked (its map is here, or why not).
    pub fn asked(&self, query: &MapQuery) -> bool {
        self.asked.as_ref() == Some(query)
    }

    /// A new job for `query` on `helicopter` unless it is the one being computed; a bad range
    /// keeps the last good map and says why.
    pub fn ask(&mut self, query: MapQuery, helicopter: &Helicopter) {
        if self.asked(&query) {
            return;
        }
        self.asked = Some(query.clone());
        let same = self.job.as_ref().is_some_and(|job| {
            job.grid.design == query.design
                && job.grid.x == query.x
                && job.grid.y == query.y
                && job.settings == query.settings
        });
        if same {
            self.message = None;
            return;
        }
        let MapQuery {
            design,
            x,
            y,
            settings,
        } = query;
        match Grid::new(design, x, y, crate::ranges::MAX_MAP_CELLS) {
            Ok(grid) => {
                *self = Self {
                    asked: self.asked.take(),
                    job: Some(Box::new(MapJob::new(grid, settings, helicopter.clone()))),
                    jobs: self.jobs + 1,
                    detuned: self.detuned.take(),
                    started: Some(web_time::Instant::now()),
                    ..Self::default()
                };
            }
            Err(e) => self.message = Some(format!("Not updated: {e}")),
        }
    }

    /// Takes in the cells the workers sent, or (none) computes cells for at most ~40 ms this
    /// frame (under the 50 ms a frame may freeze).
    pub fn advance(&mut self, workers: Option<&dyn CellWorkers>) -> Advanced {
        let Some(job) = self.job.as_mut() else {
            return Advanced::Idle;
        };
        if job.done() {
            return Advanced::Idle;
        }
        let start = web_time::Instant::now();
        let workers = workers.filter(|w| !w.failed());
        let remote = *self
            .remote
            .get_or_insert_with(|| workers.is_some_and(|w| w.submit(&job.request())));
        let advanced = if let Some(workers) = workers.filter(|_| remote) {
            for record in workers.drain().chunks_exact(CELL_RECORD) {
                if let Some((index, cell)) = decode_cell(record) {
                    job.accept(index, cell);
                }
            }
            Advanced::Waiting
        } else {
            while !job.done() && start.elapsed().as_secs_f64() < 0.040 {
                job.advance(32);
            }
            Advanced::Computing
        };
        let frame = start.elapsed().as_secs_f64() * 1e3;
        self.longest_ms = self.longest_ms.max(frame);
        self.frames += 1;
        self.working_ms += frame;
        match self.started.filter(|_| job.done()) {
            Some(started) => {
                let ms = started.elapsed().as_secs_f64() * 1e3;
                self.took_ms = Some(ms);
                Advanced::Done(format!(
                    "tandem map: cells={} ms={ms:.0} longest_frame_ms={:.1} frames={} \
                     working_ms={:.0} workers={remote}",
                    job.grid.len(),
                    self.longest_ms,
                    self.frames,
                    self.working_ms,
                ))
            }
            None => advanced,
        }
    }

    /// Runs the detuning of `query` on `helicopter` with the map's settings.
    pub fn detune(&mut self, query: DetuneQuery, helicopter: &Helicopter) {
        let Some(settings) = self.job.as_ref().map(|job| job.settings.clone()) else {
            return;
        };
        let DetuneQuery {
            design,
            bounds,
            target,
        } = query;
        let start: Vec<f64> = bounds.iter().map(|b| design.value(b.parameter)).collect();
        let margin = |v: &[f64]| design.margin_with(helicopter, &bounds, v, &settings);
        match nearest_with_margin(&start, &bounds, target, margin) {
            Ok(found) => {
                self.detuned = Some((bounds, found, design));
                self.message = None;
            }
            Err(e) => self.message = Some(format!("Not found: {e}")),
        }
    }
}
