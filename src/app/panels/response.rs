//! Figs. 7–12: the cockpit response to a unit oscillating force.

use egui::{Stroke, Ui};
use egui_plot::{HLine, Line, LineStyle, Plot, PlotPoints, PlotUi, VLine};
use serde::{Deserialize, Serialize};

use crate::analysis::Shown;
use crate::app::flow::actions::{Action, StateAction};
use crate::app::flow::pins::{Faint, faint_layers, faint_sample, faint_style};
use crate::app::io::export::ExportButtons;
use crate::app::panels::{Inputs, View};
use crate::app::shell::layout;
use crate::app::shell::style::{CRITERION, HARMONIC, Ink, Sample, key_ui, mode_color};
use crate::report::{response_csv, significant};
use crate::solver::quantity::{Quantity, above_criterion};
use crate::solver::response::{Method, ResponseCurve};

/// The response panel's own state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResponseView {
    /// Amplitude on a log scale.
    pub log_amplitude: bool,
    /// Displacement, velocity or acceleration (g).
    #[serde(default)]
    pub quantity: Quantity,
    /// The hub forces' amplitude, lb (the response is per this force; 1: per unit force).
    #[serde(default = "one_pound")]
    pub force: f64,
    /// A vibration criterion in the quantity's unit, drawn with where the response is above.
    #[serde(default)]
    pub criterion: Option<f64>,
    /// The vertical range last set on the elastic part (the full method); set again only when
    /// it changes, so that a zoom stays until the curve does.
    #[serde(skip)]
    elastic_range: Option<(f64, f64)>,
}

const fn one_pound() -> f64 {
    1.0
}

impl Default for ResponseView {
    fn default() -> Self {
        Self {
            log_amplitude: false,
            quantity: Quantity::default(),
            force: one_pound(),
            criterion: None,
            elastic_range: None,
        }
    }
}

/// The force field's range, lb.
pub const FORCE_RANGE: (f64, f64) = (1e-3, 1e6);

const QUANTITY_HOVER: &str = "The response as displacement (in), velocity (in/s) or \
    acceleration (g = 386.09 in/s²) under hub forces of the amplitude given, in lb";
const CRITERION_HOVER: &str = "A vibration criterion in the quantity's unit (e.g. 0.1 g): drawn \
    across the plot, with the forcing frequencies where the response is above it";

const HOVER: &str = "Response at the front-hub station (s/l = 0) per unit force, in/lb: \
    in-phase X, out-of-phase Y and amplitude |φ|; φ(t) = Re[(X − iY) e^{iωt}]. Click the plot \
    to see the forced motion at that frequency in the mode shape.";

/// The plot's axes: forcing frequency in the chosen unit, response in 1e-3 in/lb or log10.
#[derive(Clone, Copy)]
struct Axes {
    x_scale: f64,
    log: bool,
}

impl Axes {
    fn y(self, value: f64) -> f64 {
        if self.log {
            value.abs().max(1e-12).log10()
        } else {
            value * 1e3
        }
    }

    fn series(self, curve: &ResponseCurve, value: impl Fn(usize) -> f64) -> PlotPoints<'static> {
        curve
            .points
            .iter()
            .enumerate()
            .map(|(i, p)| [p.frequency * self.x_scale, self.y(value(i))])
            .collect()
    }
}

impl ResponseView {
    /// The plot's curves: the harmonics' markers, the pins' and the ghost's faint curves, the
    /// modal terms and their sum, the structural overlay, the criterion, the selected mode.
    fn items(
        &self,
        plot: &mut egui_plot::PlotUi<'_>,
        inputs: Inputs<'_>,
        curve: &ResponseCurve,
        (axes, ink): (Axes, Ink),
    ) {
        let Inputs {
            state, analysis, ..
        } = inputs;
        marker_items(plot, inputs, axes, ink);
        for layer in faint_layers(analysis, inputs.pins, ink) {
            let curve = self.quantity.curve(&layer.outputs.response, self.force);
            faint_item(plot, &layer, &curve, (axes, ink));
        }
        curve_items(plot, curve, axes, ink);
        structural_items(plot, inputs, axes, ink, (self.quantity, self.force));
        if let Some(criterion) = self.criterion {
            criterion_item(plot, axes.y(criterion), ink);
        }
        if let Some(mode) = analysis.shown_modes().get(state.selected_mode) {
            let number = mode.number;
            selected_mode_item(plot, curve, axes, ink, (state.selected_mode, number));
        }
    }
}

impl View for ResponseView {
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        let Inputs {
            state, analysis, ..
        } = inputs;
        let shown = self.quantity.curve(&analysis.outputs.response, self.force);
        let curve = &shown;
        let chrome = layout::Chrome::of(ui, "response", inputs.projector, 1);
        let heading = title(curve, analysis.shown);
        let buttons = chrome.title_ui(ui, ("response", &heading, Some(HOVER)), |ui| {
            ui.checkbox(&mut self.log_amplitude, "log")
                .on_hover_text("Amplitude on a logarithmic scale");
            let buttons = ExportButtons::ui(ui, "response", "the response curves", true);
            ui.end_row();
            self.quantity_ui(ui);
            buttons
        });
        let omega = analysis.parameters.rotor_speed;
        // Forcing frequency in the chosen unit (per-rev: of the current Ω).
        let unit = state.units.frequency.at(omega);
        let axes = Axes {
            x_scale: unit.scale(omega).unwrap_or(1.0),
            log: self.log_amplitude,
        };
        let elastic_range = elastic_range(curve, axes);
        let before = std::mem::replace(&mut self.elastic_range, elastic_range);
        let ink = Ink::of(ui);
        key_ui(ui, &self.key(inputs, ink), chrome.compact());
        let (plot, area) = layout::region(ui, |ui| {
            Plot::new("response")
                .x_axis_label(format!("forcing frequency ω ({})", unit.symbol()))
                .y_axis_label(self.y_label(axes.log))
                .allow_drag(false)
                .allow_scroll(false)
                .show(ui, |plot| {
                    match elastic_range {
                        Some((lo, hi)) if before != elastic_range => {
                            plot.set_plot_bounds_y(lo..=hi);
                        }
                        None if before.is_some() => plot.set_auto_bounds(true),
                        _ => {}
                    }
                    self.items(plot, inputs, curve, (axes, ink));
                    plot.pointer_coordinate()
                })
        });
        layout::record(ui.ctx(), "response.plot", plot.response.rect);
        if let Some(criterion) = self.criterion {
            let text = criterion_text(curve, criterion, self.quantity, unit, omega);
            chrome.notes_ui(ui, |ui| ui.label(text));
        }
        chrome.measured(ui, plot.response.rect);
        record_forcing_range(ui, &plot.transform, analysis.settings.forcing_range, axes);
        let picked = plot
            .inner
            .filter(|_| plot.response.clicked())
            .map(|pointer| pointer.x / axes.x_scale)
            .filter(|w| w.is_finite() && *w > 0.0);
        let csv = || response_csv(curve);
        let mut actions = buttons.actions(
            &format!("tandem-response-case-{}", curve.settings.case.name()),
            area,
            Some(&csv),
        );
        if let Some(w) = picked {
            // To 0.1 rad/s, as the rotor speed is picked on the Campbell diagram.
            actions.push(Action::State(StateAction::SetForcingFrequency(Some(
                (w * 10.0).round() / 10.0,
            ))));
        }
        actions
    }
}

/// The selected mode's own contribution, dotted (its `index` among the elastic modes).
fn selected_mode_item(
    plot: &mut egui_plot::PlotUi<'_>,
    curve: &crate::solver::response::ResponseCurve,
    axes: Axes,
    ink: Ink,
    (index, number): (usize, usize),
) {
    plot.line(
        Line::new(
            format!("mode {number} alone"),
            axes.series(curve, |i| {
                curve
                    .terms_at(i)
                    .get(index)
                    .map_or(0.0, crate::solver::response::ModalTerm::amplitude)
            }),
        )
        .color(mode_color(number))
        .style(LineStyle::Dotted { spacing: 4.0 })
        .width(ink.width(2.0)),
    );
}

/// Where the ends of the forcing range are on the screen, for the tests' clicks.
fn record_forcing_range(
    ui: &Ui,
    transform: &egui_plot::PlotTransform,
    (low, high): (f64, f64),
    axes: Axes,
) {
    let mid = transform.frame().center().y;
    for (name, w) in [
        ("response.forcing_min", low),
        ("response.forcing_max", high),
    ] {
        let x = transform.position_from_point_x(w * axes.x_scale);
        layout::record_point(ui.ctx(), name, x, mid);
    }
}

impl ResponseView {
    /// The key above the plot: what is drawn at these settings.
    fn key(&self, inputs: Inputs<'_>, ink: Ink) -> Vec<(Sample, String)> {
        let line = |color, width, dashed| Sample::Line {
            color,
            width,
            dashed,
        };
        let mut key = vec![(line(ink.strong, 2.0, false), "amplitude |φ|".to_owned())];
        if !self.log_amplitude {
            key.push((line(ink.text, 1.0, false), "in-phase X".into()));
            key.push((line(ink.weak, 1.0, true), "out-of-phase Y".into()));
        }
        if let Some(mode) = inputs
            .analysis
            .shown_modes()
            .get(inputs.state.selected_mode)
        {
            let color = mode_color(mode.number);
            key.push((
                line(color, 2.0, true),
                format!("mode {} alone", mode.number),
            ));
            key.push((line(color, 1.5, true), "natural frequencies".into()));
        }
        if let Some(coupled) = coupled(inputs) {
            key.push((line(ink.text, 2.5, true), structural_name(coupled)));
        }
        let faint = faint_layers(inputs.analysis, inputs.pins, ink);
        key.extend(faint.iter().map(faint_sample));
        key.push((line(HARMONIC, 2.0, false), "2P, blade passage".into()));
        if inputs.state.forcing_frequency.is_some() {
            key.push((line(ink.strong, 2.0, true), "forced motion ω".into()));
        }
        key
    }
}

/// The natural frequencies (dashed, in each mode's colour), 2P and the blade passage, and the
/// forced motion's frequency if one was picked.
fn marker_items(plot: &mut PlotUi<'_>, inputs: Inputs<'_>, axes: Axes, ink: Ink) {
    let analysis = inputs.analysis;
    // Only those within the forcing range: a vertical line widens the plot to reach it.
    let top = analysis.settings.forcing_range.1;
    for mode in analysis.shown_modes().iter().filter(|m| m.frequency <= top) {
        plot.vline(
            VLine::new("natural frequencies", mode.frequency * axes.x_scale)
                .style(LineStyle::Dashed { length: 5.0 })
                .stroke(Stroke::new(ink.width(1.5), mode_color(mode.number))),
        );
    }
    let blade_passage = analysis
        .outputs
        .campbell
        .per_rev
        .iter()
        .filter(|l| l.blade_passage)
        .map(|l| f64::from(l.harmonic))
        .fold(f64::INFINITY, f64::min);
    let omega = analysis.parameters.rotor_speed;
    for n in [2.0, blade_passage].into_iter().filter(|n| n.is_finite()) {
        plot.vline(
            VLine::new("2P and blade passage", n * omega * axes.x_scale)
                .stroke(Stroke::new(ink.width(2.0), HARMONIC)),
        );
    }
    if let Some(w) = inputs.state.forcing_frequency {
        plot.vline(
            VLine::new("forced motion ω", w * axes.x_scale)
                .style(LineStyle::Dotted { spacing: 3.0 })
                .stroke(Stroke::new(ink.width(2.0), ink.strong)),
        );
    }
}

/// The model's structural tables' N-mode synthesis, if it has them all.
fn coupled(inputs: Inputs<'_>) -> Option<&crate::analysis::CoupledModes> {
    inputs.analysis.structure.as_ref()?.coupled.as_ref()
}

/// The N-mode curve's name: its modes come from the structural tables, so it differs from the
/// paper's curve by N and by those modes unless the given ones are the tables' own.
fn structural_name(coupled: &crate::analysis::CoupledModes) -> String {
    format!(
        "|φ| from structure, N = {}, exact blades",
        coupled.bending_modes
    )
}

/// The amplitude by the N-mode synthesis from the structural tables (exact blades), dashed:
/// where it parts from the paper's one-mode curve, one mode per component is not enough.
fn structural_items(
    plot: &mut PlotUi<'_>,
    inputs: Inputs<'_>,
    axes: Axes,
    ink: Ink,
    (quantity, force): (Quantity, f64),
) {
    let Some(coupled) = coupled(inputs) else {
        return;
    };
    let points: PlotPoints<'static> = coupled
        .response
        .points
        .iter()
        .map(|p| quantity.point(p, force))
        .map(|p| [p.frequency * axes.x_scale, axes.y(p.amplitude)])
        .collect();
    plot.line(
        Line::new(structural_name(coupled), points)
            .color(ink.text)
            .width(ink.width(2.5))
            .style(LineStyle::Dashed { length: 10.0 }),
    );
}

/// Amplitude, and on a linear scale the in-phase and out-of-phase parts.
/// The panel's title: the load case, g_h and the model.
fn title(curve: &ResponseCurve, shown: Shown) -> String {
    let model = match shown {
        Shown::Given => String::new(),
        Shown::Structure(n) => format!(", N-mode model (N = {n})"),
        Shown::GivenWithAbsorbers => ", with the absorbers (faint: without)".into(),
    };
    format!(
        "Cockpit response, {}, g = {}{model}",
        curve.settings.case_label(),
        curve.damping
    )
}

/// In the full method the free body's 1/ω² rise towards ω = 0 would set the vertical range:
/// the plot's range on the elastic modes' part instead, padded, in plot units.
fn elastic_range(curve: &ResponseCurve, axes: Axes) -> Option<(f64, f64)> {
    Some(curve)
        .filter(|_| !axes.log && curve.settings.method == Method::Full)
        .and_then(ResponseCurve::elastic_range)
        .map(|(lo, hi)| {
            let (lo, hi) = (axes.y(lo), axes.y(hi));
            let pad = 0.05 * (hi - lo);
            (lo - pad, hi + pad)
        })
        .filter(|(lo, hi)| lo < hi)
}

fn criterion_item(plot: &mut PlotUi<'_>, y: f64, ink: Ink) {
    plot.hline(
        HLine::new("criterion", y)
            .style(LineStyle::Dashed { length: 8.0 })
            .stroke(Stroke::new(ink.width(2.0), CRITERION)),
    );
}

/// Where the response is above the criterion, in the frequency unit shown.
fn criterion_text(
    curve: &ResponseCurve,
    criterion: f64,
    quantity: Quantity,
    unit: crate::units::FrequencyUnit,
    omega: f64,
) -> String {
    let stretches = above_criterion(&curve.points, criterion);
    let limit = format!("{} {}", significant(criterion, 3), quantity.unit());
    if stretches.is_empty() {
        return format!("below {limit} at every forcing frequency shown");
    }
    let shown: Vec<String> = stretches
        .iter()
        .map(|(from, to)| {
            format!(
                "{}–{}",
                unit.format(*from, omega, 1),
                unit.format(*to, omega, 1)
            )
        })
        .collect();
    format!("above {limit} at {}", shown.join(", "))
}

impl ResponseView {
    /// The quantity, the hub forces' amplitude and the criterion.
    fn quantity_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            for quantity in Quantity::ALL {
                let label = format!("{} ({})", quantity.name(), quantity.unit());
                ui.selectable_value(&mut self.quantity, quantity, label)
                    .on_hover_text(QUANTITY_HOVER);
            }
            ui.label("force").on_hover_text(QUANTITY_HOVER);
            let (low, high) = FORCE_RANGE;
            ui.add(
                egui::DragValue::new(&mut self.force)
                    .range(low..=high)
                    .speed(1.0)
                    .suffix(" lb"),
            )
            .on_hover_text(QUANTITY_HOVER);
            let mut on = self.criterion.is_some();
            ui.checkbox(&mut on, "criterion")
                .on_hover_text(CRITERION_HOVER);
            match (on, self.criterion) {
                (true, None) => self.criterion = Some(self.default_criterion()),
                (false, Some(_)) => self.criterion = None,
                _ => {}
            }
            if let Some(criterion) = &mut self.criterion {
                ui.add(
                    egui::DragValue::new(criterion)
                        .range(1e-9..=1e9)
                        .speed(0.001)
                        .suffix(format!(" {}", self.quantity.unit())),
                )
                .on_hover_text(CRITERION_HOVER);
            }
        });
    }

    /// A first criterion: 0.1 g, or 1e-3 in, 0.1 in/s.
    fn default_criterion(&self) -> f64 {
        match self.quantity {
            Quantity::Displacement => 1e-3,
            Quantity::Velocity | Quantity::Acceleration => 0.1,
        }
    }

    fn y_label(&self, log: bool) -> String {
        let (name, unit) = (self.quantity.name(), self.quantity.unit());
        let force = if self.force == 1.0 {
            "per lb".to_owned()
        } else {
            format!("at {} lb", significant(self.force, 4))
        };
        if log {
            format!("log10 {name} ({unit} {force})")
        } else {
            format!("{name} (1e-3 {unit} {force})")
        }
    }
}

/// A faint layer's amplitude (the paper model's behind the N-mode model's, or a pin's).
fn faint_item(
    plot: &mut PlotUi<'_>,
    layer: &Faint<'_>,
    curve: &ResponseCurve,
    (axes, ink): (Axes, Ink),
) {
    plot.line(
        Line::new(
            layer.name.as_str(),
            axes.series(curve, |i| curve.points[i].amplitude),
        )
        .width(ink.width(1.5))
        .style(faint_style(layer))
        .color(layer.colour),
    );
}

fn curve_items(plot: &mut PlotUi<'_>, curve: &ResponseCurve, axes: Axes, ink: Ink) {
    plot.line(
        Line::new(
            "amplitude |φ|",
            axes.series(curve, |i| curve.points[i].amplitude),
        )
        .width(ink.width(2.0))
        .color(ink.strong),
    );
    if !axes.log {
        plot.line(
            Line::new(
                "in-phase X",
                axes.series(curve, |i| curve.points[i].in_phase),
            )
            .color(ink.text)
            .width(ink.width(1.5)),
        );
        plot.line(
            Line::new(
                "out-of-phase Y",
                axes.series(curve, |i| curve.points[i].out_of_phase),
            )
            .color(ink.weak)
            .width(ink.width(1.5))
            .style(LineStyle::Dashed { length: 6.0 }),
        );
    }
}
