//! The design map (PHYSICS.md §22): two design parameters on the axes, each cell coloured by
//! the smallest resonance margin from the blade passages over the operating band (or by the
//! cockpit amplitude at pP), the margin target's contour, today's design marked, a hover
//! readout; a click moves the design there. Computed a little each frame, coarse first. Below
//! it, "Find the nearest design" with the margin target: the detuning, its path on the map,
//! "Apply" and "Undo".

mod detune;
mod drawing;

pub use self::detune::VARY;

use egui::{Color32, RichText, Ui};
use egui_plot::{Line, MarkerShape, Plot, PlotImage, PlotPoint, Points};
use serde::{Deserialize, Serialize};

use self::drawing::{cell_at, contour_points, path_on};
use crate::app::flow::actions::{Action, StateAction};
use crate::app::flow::map::MapQuery;
use crate::app::panels::{Inputs, View};
use crate::app::shell::layout;
use crate::app::shell::style::Ink;
use crate::ranges::{MAP_BAND_POINTS, MARGIN_BAND};
use crate::solver::design::{Axis, Design, DesignParameter, MapJob, MapSettings, parse_harmonics};
use crate::solver::detune::Bound;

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

/// What the panel keeps of its drawing between frames, in egui's memory (not saved): the
/// texture of the cells drawn and of which job, the design before the last move (for "Undo")
/// and the height of the detuning's controls below the plot (points).
#[derive(Clone, Default)]
struct MapDrawing {
    texture: Option<egui::TextureHandle>,
    /// The job (its number) and how many of its cells the texture shows.
    drawn: (u64, usize),
    undo: Option<Design>,
    below: f32,
}

impl MapDrawing {
    fn id() -> egui::Id {
        egui::Id::unique("tandem.design_map.drawing")
    }

    fn load(ctx: &egui::Context) -> Self {
        ctx.data_mut(|d| d.get_temp::<Self>(Self::id()))
            .unwrap_or_default()
    }

    fn store(self, ctx: &egui::Context) {
        ctx.data_mut(|d| d.insert_temp(Self::id(), self));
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
}

impl View for DesignMapView {
    /// The controls, the map and the detuning; the map asked for when it is not the one the
    /// compute layer has.
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        let design = current(inputs);
        self.controls_ui(ui, &design);
        let query = self.query(inputs, &design);
        let mut actions = Vec::new();
        if !inputs.map.asked(&query) {
            actions.push(Action::State(StateAction::AskMap(Box::new(query))));
        }
        let mut drawing = MapDrawing::load(ui.ctx());
        actions.extend(self.map_ui(ui, inputs, &design, &mut drawing));
        // What is drawn below the plot, measured for the next frame's plot height.
        let top = ui.cursor().top();
        actions.extend(self.detune_ui(ui, inputs, &design, &mut drawing));
        drawing.below = ui.cursor().top() - top;
        drawing.store(ui.ctx());
        actions
    }
}

impl DesignMapView {
    /// The map these controls show of `design`: the axes, and what a cell measures.
    fn query(&self, inputs: Inputs<'_>, design: &Design) -> MapQuery {
        let x = self.axis(self.x, self.x_range, design);
        let y = self.axis(self.y, self.y_range, design);
        let mut settings =
            MapSettings::blade_passages(inputs.helicopter, MARGIN_BAND, MAP_BAND_POINTS);
        match parse_harmonics(&self.harmonics) {
            Ok(Some(harmonics)) => settings.harmonics = harmonics,
            Ok(None) => {}
            // A bad entry keeps the last good map's harmonics (it is named under the field).
            Err(_) => {
                if let Some(job) = inputs.map.job() {
                    settings.harmonics.clone_from(&job.settings.harmonics);
                }
            }
        }
        settings.response.case = inputs.state.case;
        settings.response.hub_forces = inputs.state.hub_forces;
        // The amplitude costs a whole solve a cell: only when it colours the map.
        settings.amplitude = self.colouring == Colouring::Amplitude;
        MapQuery {
            // The map does not depend on today's values of its own axes.
            design: design.with(x.parameter, x.from).with(y.parameter, y.from),
            x,
            y,
            settings,
        }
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

    /// The coloured cells, the contour, today's design, the detuning's path; hover and click.
    fn map_ui(
        &self,
        ui: &mut Ui,
        inputs: Inputs<'_>,
        design: &Design,
        drawing: &mut MapDrawing,
    ) -> Vec<Action> {
        if let Some(message) = inputs.map.message() {
            ui.label(RichText::new(message).color(ui.visuals().error_fg_color));
        }
        let Some(job) = inputs.map.job() else {
            return Vec::new();
        };
        self.plot_ui(ui, inputs, design, (job, inputs.map.job_number()), drawing)
    }

    /// The map of `job` drawn, its hover and click.
    fn plot_ui(
        &self,
        ui: &mut Ui,
        inputs: Inputs<'_>,
        design: &Design,
        (job, number): (&MapJob, u64),
        drawing: &mut MapDrawing,
    ) -> Vec<Action> {
        let (x, y) = (job.grid.x, job.grid.y);
        let progress = job.progress();
        let texture = self.texture(ui, (job, number), drawing);
        let ink = Ink::of(ui);
        let target = self.target;
        let (cx, cy) = (design.value(x.parameter), design.value(y.parameter));
        let contour = contour_points(job, target);
        let path: Vec<[f64; 2]> = inputs
            .map
            .detuning()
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
            .height((ui.available_height() - drawing.below - 40.0).max(160.0))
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
        self.colour_bar_ui(ui, progress, inputs.map.took_ms());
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
                    drawing.undo = Some(design.clone());
                    actions.extend(design_actions(inputs, &moved));
                }
            }
        }
        actions
    }

    /// The texture of the cells computed so far (the rest from the coarser pass), redrawn when
    /// more cells came in.
    fn texture(
        &self,
        ui: &Ui,
        (job, number): (&MapJob, u64),
        drawing: &mut MapDrawing,
    ) -> egui::TextureHandle {
        let computed = (job.progress() * job.grid.len() as f64) as usize;
        if let Some(texture) = &drawing.texture
            && drawing.drawn == (number, computed)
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
        let texture = match drawing.texture.take() {
            Some(mut texture) => {
                texture.set(image, options);
                texture
            }
            None => ui.ctx().load_texture("design_map", image, options),
        };
        drawing.drawn = (number, computed);
        drawing.texture = Some(texture.clone());
        texture
    }

    /// The colour bar with its units, and the progress while the map is computed.
    fn colour_bar_ui(&self, ui: &mut Ui, progress: f64, took_ms: Option<f64>) {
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
            } else if let Some(ms) = took_ms {
                ui.label(RichText::new(format!("computed in {ms:.0} ms")).weak());
            }
        });
    }
}
