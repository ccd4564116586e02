//! Fig. 2: the Campbell diagram, with the rotor-speed cursor that can be dragged.

use egui::{Color32, Response, Stroke, Ui};
use egui_plot::{
    Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, PlotTransform, PlotUi, Points, Span,
    Text, VLine,
};

use crate::analysis::{Analysis, Shown};
use crate::app::flow::actions::{Action, StateAction};
use crate::app::flow::pins::{Faint, faint_layers, faint_sample, faint_style};
use crate::app::io::export::ExportButtons;
use crate::app::panels::{Inputs, View};
use crate::app::shell::layout;
use crate::app::shell::style::{
    HARMONIC, Ink, Sample, curve_mode_number, frequency_ceiling, key_ui, mode_color, mode_style,
};
use crate::report::campbell_csv;
use crate::solver::campbell::Campbell;
use crate::solver::sweep::TrackedCurve;
use crate::units::{FrequencyUnit, Units};

/// The Campbell panel (it keeps no state of its own).
#[derive(Debug, Default)]
pub struct CampbellView;

const HOVER: &str = "Solid: coupled modes, tracked by shape (one colour per mode). Dashed: \
    uncoupled components. Grey rays: n per rev, blade passage bold. Drag or click to set Ω.";

/// Plot coordinates of (Ω, ω) in the chosen units; per-rev divides by each point's own Ω.
#[derive(Clone, Copy)]
struct Axes {
    units: Units,
    /// Highest plotted value (per-rev only: the hyperbolas of fixed frequencies go to infinity
    /// at rest).
    ceiling: f64,
    /// The last rotor speed of the diagram, rad/s.
    top: f64,
}

impl Axes {
    fn x(self, rotor_speed: f64) -> f64 {
        rotor_speed * self.units.rotor_speed.scale()
    }

    fn y(self, rotor_speed: f64, frequency: f64) -> Option<f64> {
        let y = frequency * self.units.frequency.scale(rotor_speed)?;
        (y <= self.ceiling).then_some(y)
    }

    fn point(self, rotor_speed: f64, frequency: f64) -> Option<[f64; 2]> {
        Some([self.x(rotor_speed), self.y(rotor_speed, frequency)?])
    }

    /// A polyline over the sweep's rotor speeds.
    fn curve(self, speeds: &[f64], frequency: impl Fn(usize, f64) -> f64) -> PlotPoints<'static> {
        speeds
            .iter()
            .enumerate()
            .filter_map(|(k, &w)| self.point(w, frequency(k, w)))
            .collect()
    }

    fn per_rev(self) -> bool {
        self.units.frequency == FrequencyUnit::PerRev
    }

    /// One rad/s in the plot's frequency unit (away from per-rev).
    fn frequency_scale(self) -> f64 {
        self.units.frequency.scale(1.0).unwrap_or(1.0)
    }
}

impl View for CampbellView {
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        let Inputs {
            state, analysis, ..
        } = inputs;
        let fan = &analysis.outputs.campbell;
        let axes = Axes {
            units: state.units,
            ceiling: frequency_ceiling(state.units.frequency),
            top: analysis.settings.rotor_speed_range.1,
        };
        let chrome = layout::Chrome::of(ui, "campbell", inputs.projector, 1);
        let heading = title(analysis.shown);
        let buttons = chrome.title_ui(ui, ("campbell", &heading, Some(HOVER)), |ui| {
            ExportButtons::ui(ui, "campbell", "the Campbell diagram", true)
        });
        let forcing_top = analysis.settings.forcing_range.1;
        let ink = Ink::of(ui);
        let faint = faint_layers(analysis, inputs.pins, ink);
        let mut key: Vec<(Sample, String)> = campbell_key(ink)
            .into_iter()
            .map(|(sample, name)| (sample, name.to_owned()))
            .collect();
        key.extend(faint.iter().map(faint_sample));
        if analysis
            .structure
            .as_ref()
            .is_some_and(|s| s.campbell.is_some())
        {
            let [southwell, exact] = structure_key(ink);
            if analysis.shown == Shown::Given {
                key.push((southwell.0, southwell.1.to_owned()));
            }
            key.push((exact.0, exact.1.to_owned()));
        }
        key_ui(ui, &key, chrome.compact());
        let (plot, area) = layout::region(ui, |ui| {
            Plot::new("campbell")
                .x_axis_label(format!(
                    "rotor speed Ω ({})",
                    state.units.rotor_speed.symbol()
                ))
                .y_axis_label(format!("frequency ({})", state.units.frequency.symbol()))
                .include_y(0.0)
                .include_y(if axes.per_rev() {
                    axes.ceiling
                } else {
                    forcing_top * axes.frequency_scale()
                })
                .allow_drag(false)
                .allow_zoom(false)
                .allow_scroll(false)
                .show(ui, |plot| {
                    band_items(plot, analysis, axes);
                    for layer in &faint {
                        faint_items(plot, layer, axes, ink);
                    }
                    per_rev_items(plot, fan, axes, ink);
                    uncoupled_items(plot, fan, axes, ink);
                    coupled_items(plot, fan, axes, analysis.parameters.rotor_speed, ink);
                    marker_items(plot, fan, axes, ink);
                    structure_items(plot, analysis, axes, ink);
                    plot.vline(
                        VLine::new("", axes.x(analysis.parameters.rotor_speed))
                            .stroke(Stroke::new(ink.width(2.0), ink.strong)),
                    );
                    plot.pointer_coordinate()
                })
        });
        layout::record(ui.ctx(), "campbell.plot", plot.response.rect);
        chrome.measured(ui, plot.response.rect);
        record_positions(ui.ctx(), &plot.transform, analysis, axes);
        let csv = || campbell_csv(fan);
        let mut actions = buttons.actions("tandem-campbell", area, Some(&csv));
        if let Some(pointer) = plot.inner {
            actions.extend(pointer_actions(&plot.response, analysis, axes, pointer));
        }
        actions
    }
}

/// The panel's title: which model's diagram it is.
fn title(shown: Shown) -> String {
    match shown {
        Shown::Given => "Campbell diagram (fig. 2): coupled frequencies against rotor speed".into(),
        Shown::Structure(n) => format!(
            "Campbell diagram of the N-mode model ({n} bending modes per component, from the \
             structure)"
        ),
        Shown::GivenWithAbsorbers => {
            "Campbell diagram (fig. 2) with the absorbers (faint: without)".into()
        }
    }
}

/// The Campbell diagram's key, above it.
fn campbell_key(ink: Ink) -> [(Sample, &'static str); 7] {
    let line = |color, width, dashed| Sample::Line {
        color,
        width,
        dashed,
    };
    let marker = |shape| Sample::Marker {
        color: ink.strong,
        shape,
    };
    [
        (line(mode_color(1), 2.0, false), "coupled (mode colours)"),
        (line(ink.text, 1.0, true), "uncoupled"),
        (line(ink.weak, 0.8, false), "n per rev"),
        (line(HARMONIC, 2.0, false), "blade passage"),
        (marker(MarkerShape::Cross), "crossing"),
        (marker(MarkerShape::Diamond), "veering"),
        (marker(MarkerShape::Circle), "nΩ = ω"),
    ]
}

/// The structural overlay's key: the Southwell form against the exact blades.
fn structure_key(ink: Ink) -> [(Sample, &'static str); 2] {
    [
        (
            Sample::Marker {
                color: ink.text,
                shape: MarkerShape::Square,
            },
            "from structure, Southwell",
        ),
        (
            Sample::Marker {
                color: ink.strong,
                shape: MarkerShape::Plus,
            },
            "exact blades",
        ),
    ]
}

/// From the structural tables, N modes per component (PHYSICS.md §19): the coupled
/// frequencies with the blades by the Southwell form (hollow squares, unless the N-mode model's
/// curves show them) and recomputed at each Ω (plus signs); where they part, the Southwell
/// form is in error.
fn structure_items(plot: &mut PlotUi<'_>, analysis: &Analysis, axes: Axes, ink: Ink) {
    let Some(overlay) = analysis
        .structure
        .as_ref()
        .and_then(|s| s.campbell.as_ref())
    else {
        return;
    };
    let points = |values: &[Vec<f64>]| -> Vec<[f64; 2]> {
        overlay
            .rotor_speeds
            .iter()
            .zip(values)
            .flat_map(|(w, f)| f.iter().take(6).filter_map(|f| axes.point(*w, *f)))
            .collect()
    };
    // With the N-mode model shown its curves are the Southwell form's points.
    if analysis.shown == Shown::Given {
        plot.points(
            Points::new("from structure, Southwell", points(&overlay.southwell))
                .shape(MarkerShape::Square)
                .filled(false)
                .radius(4.0)
                .color(ink.text),
        );
    }
    plot.points(
        Points::new("exact blades", points(&overlay.exact))
            .shape(MarkerShape::Plus)
            .radius(4.0)
            .color(ink.strong),
    );
}

/// Screen points of the plot for the tests: the ends of the rotor-speed axis
/// (`campbell.rotor_speed_min`, `…_max`, at mid height) and each elastic mode at the current Ω
/// (`campbell.mode{number}`).
fn record_positions(
    ctx: &egui::Context,
    transform: &PlotTransform,
    analysis: &Analysis,
    axes: Axes,
) {
    let mid = transform.frame().center().y;
    let at = |name: &str, x: f32, y: f32| layout::record_point(ctx, name, x, y);
    let (low, high) = analysis.settings.rotor_speed_range;
    at(
        "campbell.rotor_speed_min",
        transform.position_from_point_x(axes.x(low)),
        mid,
    );
    at(
        "campbell.rotor_speed_max",
        transform.position_from_point_x(axes.x(high)),
        mid,
    );
    let omega = analysis.parameters.rotor_speed;
    for mode in &analysis.modes.elastic {
        if let Some([x, y]) = axes.point(omega, mode.frequency) {
            let position = transform.position_from_point(&PlotPoint::new(x, y));
            at(
                &format!("campbell.mode{}", mode.number),
                position.x,
                position.y,
            );
        }
    }
}

/// The operating band of the margins, shaded.
fn band_items(plot: &mut PlotUi<'_>, analysis: &Analysis, axes: Axes) {
    if let Some(margins) = &analysis.outputs.margins {
        let (lo, hi) = margins.band;
        plot.span(
            Span::new("", axes.x(lo)..=axes.x(hi))
                .fill(Color32::from_rgba_unmultiplied(120, 120, 120, 30)),
        );
    }
}

/// The n-per-rev rays, blade passage bold, each labelled where it leaves the plot.
fn per_rev_items(plot: &mut PlotUi<'_>, fan: &Campbell, axes: Axes, ink: Ink) {
    let speeds = fan.rotor_speeds();
    for line in &fan.per_rev {
        let n = f64::from(line.harmonic);
        let (width, color) = if line.blade_passage {
            (2.0, HARMONIC)
        } else {
            (0.8, ink.weak)
        };
        plot.line(
            Line::new("n per rev", axes.curve(speeds, |_, w| n * w))
                .color(color)
                .width(ink.width(width)),
        );
        // At 190 rad/s (near the top of the plot) or the last Ω.
        let end = if axes.per_rev() {
            0.9 * axes.top
        } else {
            axes.top.min(190.0 / n)
        };
        if let Some([x, y]) = axes.point(end, n * end) {
            let lift = if axes.per_rev() {
                0.15
            } else {
                5.0 * axes.frequency_scale()
            };
            plot.text(Text::new(
                "",
                PlotPoint::new(x, y + lift),
                format!("{}P", line.harmonic),
            ));
        }
    }
}

/// The uncoupled components, dashed: flapping, blade bending, fuselage and engine.
fn uncoupled_items(plot: &mut PlotUi<'_>, fan: &Campbell, axes: Axes, ink: Ink) {
    let speeds = fan.rotor_speeds();
    let u = &fan.uncoupled;
    let dashed = |points| {
        Line::new("uncoupled (dashed)", points)
            .style(LineStyle::Dashed { length: 6.0 })
            .color(ink.text)
            .width(ink.width(1.5))
    };
    for values in [&u.flapping, &u.front_bending, &u.rear_bending] {
        plot.line(dashed(axes.curve(speeds, |k, _| values[k])));
    }
    for (name, value) in [("ω_f1", u.fuselage_bending), ("ω_e", u.engine)] {
        plot.line(dashed(axes.curve(speeds, |_, _| value)));
        let at = if axes.per_rev() {
            0.9 * axes.top
        } else {
            0.04 * axes.top
        };
        if let Some([x, y]) = axes.point(at, value) {
            plot.text(Text::new("", PlotPoint::new(x, y * 1.04), name));
        }
    }
}

/// A tracked curve's points with a frequency (none for the flapping at rest).
fn curve_points(fan: &Campbell, curve: &TrackedCurve, axes: Axes) -> PlotPoints<'static> {
    fan.rotor_speeds()
        .iter()
        .zip(&curve.frequencies)
        .filter(|(_, f)| **f > 0.0)
        .filter_map(|(w, f)| axes.point(*w, *f))
        .collect()
}

/// A faint layer's coupled modes (the paper model's behind the N-mode model's, or a pin's).
fn faint_items(plot: &mut PlotUi<'_>, layer: &Faint<'_>, axes: Axes, ink: Ink) {
    let fan = &layer.outputs.campbell;
    for curve in &fan.tracked.curves {
        plot.line(
            Line::new(layer.name.as_str(), curve_points(fan, curve, axes))
                .color(layer.colour)
                .style(faint_style(layer))
                .width(ink.width(1.5)),
        );
    }
}

/// The coupled modes, each in the colour and style of the mode it is at the current Ω.
fn coupled_items(plot: &mut PlotUi<'_>, fan: &Campbell, axes: Axes, omega: f64, ink: Ink) {
    for (c, curve) in fan.tracked.curves.iter().enumerate() {
        let number = curve_mode_number(curve, fan.rotor_speeds(), omega);
        let points = curve_points(fan, curve, axes);
        let label = match (curve.symmetry.first(), curve.dominant.first()) {
            (Some(symmetry), Some(dominant)) => {
                format!(
                    "curve {} ({symmetry:?}, {})",
                    c + 1,
                    fan.tracked.layout.name(*dominant).0
                )
            }
            _ => format!("curve {}", c + 1),
        };
        plot.line(
            Line::new(label, points)
                .color(mode_color(number))
                .style(mode_style(number))
                .width(ink.width(2.0)),
        );
    }
}

/// Crossings, veerings and nP resonances.
fn marker_items(plot: &mut PlotUi<'_>, fan: &Campbell, axes: Axes, ink: Ink) {
    let marks = |name: &str, points: Vec<[f64; 2]>, shape: MarkerShape| {
        Points::new(name.to_owned(), points)
            .shape(shape)
            .radius(5.0)
            .color(ink.strong)
    };
    plot.points(marks(
        "crossing",
        fan.tracked
            .crossings
            .iter()
            .filter_map(|c| axes.point(c.at, c.frequency))
            .collect(),
        MarkerShape::Cross,
    ));
    plot.points(marks(
        "veering",
        fan.tracked
            .veerings
            .iter()
            .filter_map(|v| axes.point(v.at, v.frequency))
            .collect(),
        MarkerShape::Diamond,
    ));
    plot.points(
        Points::new(
            "nP resonance",
            fan.intersections
                .iter()
                .filter_map(|x| axes.point(x.rotor_speed, x.frequency))
                .collect::<Vec<_>>(),
        )
        .radius(3.0)
        .color(ink.strong),
    );
}

/// Dragging or clicking sets Ω (to 0.1 rad/s); a click near a curve selects its mode; hovering
/// names the mode under the pointer.
fn pointer_actions(
    response: &Response,
    analysis: &Analysis,
    axes: Axes,
    pointer: PlotPoint,
) -> Vec<Action> {
    let fan = &analysis.outputs.campbell;
    // The pointer back in rad/s.
    let speed = pointer.x / axes.units.rotor_speed.scale();
    let nearest = nearest_curve(fan, axes, speed, pointer.y);
    let mut actions = Vec::new();
    if response.dragged() || response.clicked() {
        let speed = (speed * 10.0).round().clamp(0.0, axes.top * 10.0) / 10.0;
        // Only a change is asked for: a held drag asks nothing and the app can idle.
        if speed != analysis.parameters.rotor_speed {
            actions.push(Action::State(StateAction::SetRotorSpeed(speed)));
        }
        // The curve's rank among the elastic modes (the flapping pair has none at rest).
        let missing = crate::solver::sweep::CURVES - analysis.modes.elastic.len();
        if response.clicked()
            && let Some((curve, k)) = nearest
            && let Some(index) = fan.tracked.curves[curve].sorted_index[k].checked_sub(missing)
        {
            actions.push(Action::State(StateAction::SelectMode(index)));
        }
    } else if response.hovered()
        && let Some((c, k)) = nearest
    {
        hover_ui(response, fan, axes, (c, k), pointer.y);
    }
    actions
}

fn hover_ui(response: &Response, fan: &Campbell, axes: Axes, (c, k): (usize, usize), y: f64) {
    let curve = &fan.tracked.curves[c];
    let (f, w) = (curve.frequencies[k], fan.rotor_speeds()[k]);
    // Near the curve: 8 rad/s, or its equivalent in the plot's unit.
    let near = 8.0 * axes.units.frequency.scale(w).unwrap_or(1.0);
    if axes.y(w, f).is_some_and(|at| (at - y).abs() < near) {
        let unit = axes.units.frequency.absolute();
        let per_rev =
            crate::report::per_rev(f, w).map_or_else(String::new, |p| format!(" ({p:.2} per rev)"));
        response.clone().on_hover_text_at_pointer(format!(
            "curve {} — mode {} at Ω = {:.1} {}: {}{per_rev}, {:?}, mostly {}",
            c + 1,
            curve.sorted_index[k] + 1,
            axes.x(w),
            axes.units.rotor_speed.symbol(),
            unit.format(f, w, 2),
            curve.symmetry[k],
            fan.tracked.layout.name(curve.dominant[k]).0
        ));
    }
}

/// The tracked curve passing nearest (Ω, y) at the sweep point nearest Ω (rad/s), and that
/// point; `y` is in the plot's unit.
fn nearest_curve(fan: &Campbell, axes: Axes, speed: f64, y: f64) -> Option<(usize, usize)> {
    let k = (0..fan.rotor_speeds().len()).min_by(|&a, &b| {
        (fan.rotor_speeds()[a] - speed)
            .abs()
            .total_cmp(&(fan.rotor_speeds()[b] - speed).abs())
    })?;
    let w = fan.rotor_speeds()[k];
    let distance = |c: usize| {
        axes.y(w, fan.tracked.curves[c].frequencies[k])
            .map_or(f64::INFINITY, |f| (f - y).abs())
    };
    let c = (0..fan.tracked.curves.len()).min_by(|&a, &b| distance(a).total_cmp(&distance(b)))?;
    Some((c, k))
}
