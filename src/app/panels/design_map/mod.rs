//! The design map (PHYSICS.md §22): two design parameters on the axes, each cell coloured by
//! the smallest resonance margin from the blade passages over the operating band (or by the
//! cockpit amplitude at pP), the margin target's contour, today's design marked, a hover
//! readout; a click moves the design there. Computed a little each frame, coarse first. Below
//! it, "Find the nearest design" with the margin target: the detuning, its path on the map,
//! "Apply" and "Undo".

mod detune;
mod drawing;

pub use self::detune::VARY;

use std::rc::Rc;

use egui::{Color32, RichText, Ui};
use egui_plot::{Line, MarkerShape, Plot, PlotImage, PlotPoint, Points};
use serde::{Deserialize, Serialize};

use self::drawing::{cell_at, contour_points, path_on};
use crate::app::flow::actions::{Action, StateAction};
use crate::app::io::workers::MapWorkers;
use crate::app::panels::Inputs;
use crate::app::shell::layout;
use crate::app::shell::style::Ink;
use crate::ranges::{MAP_BAND_POINTS, MARGIN_BAND, MAX_MAP_CELLS};
use crate::solver::design::{
    Axis, CELL_RECORD, Cell, Design, DesignParameter, Grid, MapJob, MapSettings, decode_cell,
    parse_harmonics,
};
use crate::solver::detune::{Bound, Detuned};

/// The labels the tests find.
pub const FIND: &str = "Find the nearest design";
pub const APPLY: &str = "Apply";
pub const UNDO: &str = "Undo";
pub const TARGET: &str = "margin target";
pub const HARMONICS: &str = "harmonics";

const HOVER: &str = "Each cell is a design: the two parameters set, everything else as now. \
    Its colour is the smallest distance of any elastic mode from the harmonics chosen (the \
    blade passages pP and 2pP unless typed) over ±5 % of Ω, |ω − nΩ| / (nΩ), or the cockpit \
    amplitude at pP. Dots: the margin target's contour; the cross: today's design. Click to \
    move the design there.";
/// What colours the cells.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Colouring {
    #[default]
    Margin,
    Amplitude,
}

/// The computation of the map shown, kept between frames (not saved; every two equal).
#[derive(Clone, Default)]
pub struct Computed {
    job: Option<Box<MapJob>>,
    texture: Option<egui::TextureHandle>,
    /// Cells drawn into the texture.
    drawn: usize,
    /// The detuning found, with the design it started from (for "Undo").
    detuned: Option<(Vec<Bound>, Detuned, Design)>,
    undo: Option<Design>,
    message: Option<String>,
    /// When the map was asked for, how long it took (ms, once done) and its longest frame's
    /// share of the work (ms).
    started: Option<web_time::Instant>,
    pub took_ms: Option<f64>,
    longest_ms: f64,
    /// Frames that computed or took in cells, and their work in all (ms).
    frames: usize,
    working_ms: f64,
    /// The page's workers (none natively), and whether they compute the map shown.
    workers: Option<Rc<MapWorkers>>,
    remote: bool,
    /// The height of the detuning's controls below the plot last frame (points).
    below: f32,
}

impl PartialEq for Computed {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for Computed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Computed")
            .field("drawn", &self.drawn)
            .field("took_ms", &self.took_ms)
            .finish_non_exhaustive()
    }
}

/// The design map's own state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DesignMapView {
    pub x: DesignParameter,
    pub y: DesignParameter,
    /// Each axis's range (none: ± its default span around today's value).
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    /// Cells along each axis.
    pub resolution: usize,
    pub colouring: Colouring,
    /// The margin target, %.
    pub target: f64,
    /// The harmonics n of nP the margin is taken from, as typed ("3, 6"; empty: the blade
    /// passages pP and 2pP of each rotor).
    pub harmonics: String,
    /// The parameters the detuning varies.
    pub vary: Vec<DesignParameter>,
    /// The bounds edited (any other varied parameter's: the map's range or its default span).
    pub bounds: Vec<Bound>,
    #[serde(skip)]
    pub computed: Computed,
}

impl Default for DesignMapView {
    fn default() -> Self {
        Self {
            x: DesignParameter::FuselageFrequency,
            y: DesignParameter::EngineFrequency,
            x_range: None,
            y_range: None,
            resolution: 200,
            colouring: Colouring::Margin,
            target: 10.0,
            harmonics: String::new(),
            vary: vec![
                DesignParameter::FuselageFrequency,
                DesignParameter::EngineFrequency,
            ],
            bounds: Vec::new(),
            computed: Computed::default(),
        }
    }
}

/// Today's design: the solved model and the sliders.
fn current(inputs: Inputs<'_>) -> Design {
    Design {
        model: inputs.helicopter.model.clone(),
        parameters: inputs.state.parameters,
    }
}

/// The actions that make `design` today's.
fn design_actions(inputs: Inputs<'_>, design: &Design) -> Vec<Action> {
    let mut actions = Vec::new();
    if design.parameters != inputs.state.parameters {
        actions.push(Action::State(StateAction::SetParameters(design.parameters)));
    }
    if design.model != inputs.helicopter.model {
        actions.push(Action::State(StateAction::EditModel(Box::new(
            design.model.clone(),
        ))));
    }
    actions
}

/// The perceptually uniform colour of `t` in [0, 1] (viridis).
fn colour(t: f64) -> Color32 {
    let c = colorous::VIRIDIS.eval_continuous(t.clamp(0.0, 1.0));
    Color32::from_rgb(c.r, c.g, c.b)
}

/// Margins are coloured from 0 to this, %.
const MARGIN_TOP: f64 = 20.0;

impl DesignMapView {
    /// The axis of `parameter` with its range, `resolution` values.
    fn axis(&self, parameter: DesignParameter, range: Option<(f64, f64)>, design: &Design) -> Axis {
        let (from, to) = range.unwrap_or_else(|| parameter.default_span(design.value(parameter)));
        Axis {
            parameter,
            from,
            to,
            count: self.resolution,
        }
    }

    /// How much of the map is computed (none before it is asked for), 0 to 1.
    pub fn progress(&self) -> Option<f64> {
        self.computed.job.as_ref().map(|job| job.progress())
    }

    /// The last detuning's outcome.
    pub fn detuned(&self) -> Option<&Detuned> {
        self.computed.detuned.as_ref().map(|(_, found, _)| found)
    }

    /// The map's cell at (i, j), once computed.
    pub fn cell(&self, i: usize, j: usize) -> Option<(Design, Cell)> {
        let job = self.computed.job.as_ref()?;
        let index = j * job.grid.x.count + i;
        let cell = job.cells.get(index)?.as_ref()?.as_ref().ok()?;
        Some((job.grid.design(index), *cell))
    }

    pub fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        let design = current(inputs);
        self.controls_ui(ui, &design);
        let x = self.axis(self.x, self.x_range, &design);
        let y = self.axis(self.y, self.y_range, &design);
        let mut settings =
            MapSettings::blade_passages(inputs.helicopter, MARGIN_BAND, MAP_BAND_POINTS);
        match parse_harmonics(&self.harmonics) {
            Ok(Some(harmonics)) => settings.harmonics = harmonics,
            Ok(None) => {}
            // A bad entry keeps the last good map's harmonics (it is named under the field).
            Err(_) => {
                if let Some(job) = &self.computed.job {
                    settings.harmonics.clone_from(&job.settings.harmonics);
                }
            }
        }
        settings.response.case = inputs.state.case;
        settings.response.hub_forces = inputs.state.hub_forces;
        // The amplitude costs a whole solve a cell: only when it colours the map.
        settings.amplitude = self.colouring == Colouring::Amplitude;
        self.restart_if_changed(ui.ctx(), inputs, &design, x, y, settings);
        self.advance(ui);
        let mut actions = self.map_ui(ui, inputs, &design);
        // What is drawn below the plot, measured for the next frame's plot height.
        let top = ui.cursor().top();
        actions.extend(self.detune_ui(ui, inputs, &design));
        self.computed.below = ui.cursor().top() - top;
        actions
    }

    /// The axes, their ranges, the colouring and the resolution.
    fn controls_ui(&mut self, ui: &mut Ui, design: &Design) {
        let (x, y) = (self.x, self.y);
        for (name, parameter, range, other) in [
            ("x", &mut self.x, &mut self.x_range, y),
            ("y", &mut self.y, &mut self.y_range, x),
        ] {
            ui.horizontal_wrapped(|ui| {
                let before = *parameter;
                egui::ComboBox::from_label(format!("{name} axis"))
                    .selected_text(parameter.label())
                    .show_ui(ui, |ui| {
                        for p in DesignParameter::ALL.into_iter().filter(|p| *p != other) {
                            ui.selectable_value(parameter, p, p.label());
                        }
                    });
                if *parameter != before {
                    *range = None;
                }
                let (mut from, mut to) =
                    range.unwrap_or_else(|| parameter.default_span(design.value(*parameter)));
                let speed = (to - from).abs() / 200.0;
                let a = ui.add(egui::DragValue::new(&mut from).speed(speed));
                ui.label("to");
                let b = ui.add(egui::DragValue::new(&mut to).speed(speed));
                layout::record(ui.ctx(), &format!("map.{name}_from"), a.rect);
                if a.changed() || b.changed() {
                    *range = Some((from, to));
                }
            });
        }
        ui.horizontal_wrapped(|ui| {
            ui.label("harmonics nP:");
            let field = ui.add(
                egui::TextEdit::singleline(&mut self.harmonics)
                    .hint_text("pP, 2pP")
                    .desired_width(80.0),
            );
            let text = &self.harmonics;
            field.widget_info(|| egui::WidgetInfo {
                label: Some(HARMONICS.to_owned()),
                ..egui::WidgetInfo::text_edit(true, text, text, "pP, 2pP")
            });
            if let Err(e) = parse_harmonics(&self.harmonics) {
                ui.label(RichText::new(format!("{e}")).color(ui.visuals().error_fg_color));
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.radio_value(&mut self.colouring, Colouring::Margin, "margin");
            ui.radio_value(
                &mut self.colouring,
                Colouring::Amplitude,
                "cockpit amplitude at pP",
            );
            egui::ComboBox::from_label("cells")
                .selected_text(format!("{0} × {0}", self.resolution))
                .show_ui(ui, |ui| {
                    for n in [50, 100, 200, 400] {
                        ui.selectable_value(&mut self.resolution, n, format!("{n} × {n}"));
                    }
                });
        });
    }

    /// A new job when the design (its parameters off the axes), the axes or the settings
    /// changed; a bad range keeps the last good map and says why.
    fn restart_if_changed(
        &mut self,
        ctx: &egui::Context,
        inputs: Inputs<'_>,
        design: &Design,
        x: Axis,
        y: Axis,
        settings: MapSettings,
    ) {
        // The map does not depend on today's values of its own axes.
        let key = design.with(x.parameter, x.from).with(y.parameter, y.from);
        let same = self.computed.job.as_ref().is_some_and(|job| {
            job.grid.design == key && job.grid.x == x && job.grid.y == y && job.settings == settings
        });
        if same {
            return;
        }
        match Grid::new(key, x, y, MAX_MAP_CELLS) {
            Ok(grid) => {
                let base = inputs.helicopter.clone();
                let job = MapJob::new(grid, settings, base);
                self.computed.workers = crate::app::io::workers::shared(ctx);
                let workers = self.computed.workers.as_deref();
                self.computed.remote = workers.is_some_and(|w| w.submit(&job.request()));
                self.computed.job = Some(Box::new(job));
                self.computed.drawn = 0;
                self.computed.message = None;
                self.computed.started = Some(web_time::Instant::now());
                self.computed.took_ms = None;
                self.computed.longest_ms = 0.0;
                self.computed.frames = 0;
                self.computed.working_ms = 0.0;
            }
            Err(e) => self.computed.message = Some(format!("Not updated: {e}")),
        }
    }

    /// Takes in the cells the workers sent, or (no workers) computes cells for at most ~40 ms
    /// this frame (under the 50 ms a frame may freeze); asks for the next frame until done.
    fn advance(&mut self, ui: &Ui) {
        let Some(job) = self.computed.job.as_mut() else {
            return;
        };
        if job.done() {
            return;
        }
        let start = web_time::Instant::now();
        let workers = self.computed.workers.as_deref().filter(|w| !w.failed());
        if let Some(workers) = workers.filter(|_| self.computed.remote) {
            for record in workers.drain().chunks_exact(CELL_RECORD) {
                if let Some((index, cell)) = decode_cell(record) {
                    job.accept(index, cell);
                }
            }
            // A worker's last cells ask for a frame at once; until then about three a second:
            // where frames are drawn in software (a headless browser) each takes a core from the
            // workers for ~150 ms, and a 200 × 200 map is done before the first of them.
            ui.ctx()
                .request_repaint_after(std::time::Duration::from_millis(300));
        } else {
            while !job.done() && start.elapsed().as_secs_f64() < 0.040 {
                job.advance(32);
            }
            ui.ctx().request_repaint();
        }
        let frame = start.elapsed().as_secs_f64() * 1e3;
        self.computed.longest_ms = self.computed.longest_ms.max(frame);
        self.computed.frames += 1;
        self.computed.working_ms += frame;
        if job.done()
            && let Some(started) = self.computed.started
        {
            let ms = started.elapsed().as_secs_f64() * 1e3;
            self.computed.took_ms = Some(ms);
            crate::app::io::platform::log(&format!(
                "tandem map: cells={} ms={ms:.0} longest_frame_ms={:.1} frames={} working_ms={:.0} \
                 workers={}",
                job.grid.len(),
                self.computed.longest_ms,
                self.computed.frames,
                self.computed.working_ms,
                self.computed.remote
            ));
        }
    }

    /// The coloured cells, the contour, today's design, the detuning's path; hover and click.
    fn map_ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>, design: &Design) -> Vec<Action> {
        if let Some(message) = &self.computed.message {
            ui.label(RichText::new(message).color(ui.visuals().error_fg_color));
        }
        let Some(job) = self.computed.job.take() else {
            return Vec::new();
        };
        let actions = self.plot_ui(ui, inputs, design, &job);
        self.computed.job = Some(job);
        actions
    }

    /// The map of `job` drawn, its hover and click.
    fn plot_ui(
        &mut self,
        ui: &mut Ui,
        inputs: Inputs<'_>,
        design: &Design,
        job: &MapJob,
    ) -> Vec<Action> {
        let (x, y) = (job.grid.x, job.grid.y);
        let progress = job.progress();
        let texture = self.texture(ui, job);
        let ink = Ink::of(ui);
        let target = self.target;
        let (cx, cy) = (design.value(x.parameter), design.value(y.parameter));
        let contour = contour_points(job, target);
        let path: Vec<[f64; 2]> = self
            .computed
            .detuned
            .as_ref()
            .map(|(bounds, found, _)| path_on(bounds, found, x.parameter, y.parameter, (cx, cy)))
            .unwrap_or_default();
        let plot = Plot::new("design_map")
            .x_axis_label(x.parameter.label())
            .y_axis_label(y.parameter.label())
            .include_x(x.from)
            .include_x(x.to)
            .include_y(y.from)
            .include_y(y.to)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .height((ui.available_height() - self.computed.below - 40.0).max(160.0))
            .show(ui, |plot| {
                let centre = PlotPoint::new(0.5 * (x.from + x.to), 0.5 * (y.from + y.to));
                let size = egui::vec2((x.to - x.from) as f32, (y.to - y.from) as f32);
                plot.image(PlotImage::new("map", texture.id(), centre, size));
                plot.points(
                    Points::new(format!("{target} % contour"), contour)
                        .radius(1.2)
                        .color(Color32::WHITE),
                );
                if path.len() > 1 {
                    plot.line(Line::new("detuning", path).color(ink.strong).width(2.0));
                }
                plot.points(
                    Points::new("today", vec![[cx, cy]])
                        .shape(MarkerShape::Cross)
                        .radius(8.0)
                        .color(ink.strong),
                );
                plot.pointer_coordinate()
            });
        layout::record(ui.ctx(), "map.plot", plot.response.rect);
        self.colour_bar_ui(ui, progress);
        let mut actions = Vec::new();
        if let Some(pointer) = plot.inner {
            let cell = cell_at(job, pointer.x, pointer.y);
            if let Some((value, cell)) = cell {
                let text = format!(
                    "{} = {:.4}, {} = {:.4}: margin {:.2} % (mode {} from {}P), cockpit \
                     {:.3e} in/lb at pP",
                    x.parameter.name(),
                    value.0,
                    y.parameter.name(),
                    value.1,
                    cell.margin,
                    cell.mode,
                    cell.harmonic,
                    cell.amplitude
                );
                plot.response.clone().on_hover_text(text);
                if plot.response.clicked() {
                    let moved = design.with(x.parameter, value.0).with(y.parameter, value.1);
                    self.computed.undo = Some(design.clone());
                    actions.extend(design_actions(inputs, &moved));
                }
            }
        }
        actions
    }

    /// The texture of the cells computed so far (the rest from the coarser pass), redrawn when
    /// more cells came in.
    fn texture(&mut self, ui: &Ui, job: &MapJob) -> egui::TextureHandle {
        let computed = (job.progress() * job.grid.len() as f64) as usize;
        if let Some(texture) = &self.computed.texture
            && self.computed.drawn == computed
            && computed > 0
        {
            return texture.clone();
        }
        let (nx, ny) = (job.grid.x.count, job.grid.y.count);
        let amplitudes: Vec<f64> = job
            .cells
            .iter()
            .flatten()
            .filter_map(|c| c.as_ref().ok().map(|c| c.amplitude))
            .filter(|a| *a > 0.0)
            .collect();
        let (low, high) = amplitudes
            .iter()
            .fold((f64::INFINITY, 0.0_f64), |(l, h), a| {
                (l.min(a.log10()), h.max(a.log10()))
            });
        let colouring = self.colouring;
        let mut pixels = Vec::with_capacity(nx * ny);
        // Image rows run top down, the y axis bottom up.
        for j in (0..ny).rev() {
            for i in 0..nx {
                pixels.push(match job.shown(i, j) {
                    None => Color32::GRAY,
                    Some(cell) => match colouring {
                        Colouring::Margin => colour(cell.margin / MARGIN_TOP),
                        Colouring::Amplitude => {
                            colour((cell.amplitude.log10() - low) / (high - low).max(1e-9))
                        }
                    },
                });
            }
        }
        let image = egui::ColorImage {
            size: [nx, ny],
            source_size: egui::vec2(nx as f32, ny as f32),
            pixels,
        };
        let options = egui::TextureOptions::NEAREST;
        let texture = match self.computed.texture.take() {
            Some(mut texture) => {
                texture.set(image, options);
                texture
            }
            None => ui.ctx().load_texture("design_map", image, options),
        };
        self.computed.drawn = computed;
        self.computed.texture = Some(texture.clone());
        texture
    }

    /// The colour bar with its units, and the progress while the map is computed.
    fn colour_bar_ui(&self, ui: &mut Ui, progress: f64) {
        ui.horizontal(|ui| {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(160.0, 12.0), egui::Sense::hover());
            let painter = ui.painter_at(rect);
            for k in 0..32 {
                let t = f64::from(k) / 31.0;
                let w = rect.width() / 32.0;
                let r = egui::Rect::from_min_size(
                    egui::pos2(rect.left() + w * k as f32, rect.top()),
                    egui::vec2(w + 0.5, rect.height()),
                );
                painter.rect_filled(r, 0.0, colour(t));
            }
            ui.label(match self.colouring {
                Colouring::Margin => format!(
                    "margin 0 … ≥ {MARGIN_TOP} % (white dots: {} %)",
                    self.target
                ),
                Colouring::Amplitude => {
                    "cockpit amplitude at pP, log scale, from low to high".into()
                }
            })
            .on_hover_text(HOVER);
            if progress < 1.0 {
                ui.label(format!("computing {:.0} %", 100.0 * progress));
            } else if let Some(ms) = self.computed.took_ms {
                ui.label(RichText::new(format!("computed in {ms:.0} ms")).weak());
            }
        });
    }
}
