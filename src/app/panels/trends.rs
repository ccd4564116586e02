//! Figs. 4–6 and the vibration at the blade-passage frequency against rotor speed: in a 2×2
//! grid of cells, or one of them at a time where four do not fit (the projector view, a
//! small panel), chosen in the panel's menu.

use egui::{Rect, Stroke, Ui};
use egui_plot::{Line, LineStyle, Plot, PlotPoints, PlotUi, VLine};
use serde::{Deserialize, Serialize};

use crate::analysis::{Analysis, Model, Outputs};
use crate::app::flow::actions::Action;
use crate::app::flow::pins::{Faint, faint_layers, faint_style};
use crate::app::io::export::ExportButtons;
use crate::app::panels::{Inputs, View};
use crate::app::shell::layout;
use crate::app::shell::style::{Ink, curve_mode_number, frequency_ceiling, mode_color, mode_style};
use crate::solver::sweep::TrackedSweep;
use crate::solver::trends::{HarmonicResponse, RotorSpeedTrends};
use crate::units::Units;

const BLADE_PASSAGE_HOVER: &str = "The vibration a designer sees across the rpm range: the \
    response at the blade-passage frequency nΩ";

/// The trend plots, in the grid's order; the one shown alone where four do not fit.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Trend {
    /// Fig. 4: against the fuselage frequency.
    #[default]
    Fuselage,
    /// Fig. 5: against the Southwell coefficient.
    Southwell,
    /// Fig. 6: three-mode against eight-mode.
    ThreeMode,
    /// The cockpit's amplitude at the blade passage against Ω.
    BladePassage,
}

impl Trend {
    pub const ALL: [Self; 4] = [
        Self::Fuselage,
        Self::Southwell,
        Self::ThreeMode,
        Self::BladePassage,
    ];

    /// Its name in the panel's menu.
    const fn label(self) -> &'static str {
        match self {
            Self::Fuselage => "Fig. 4: ω_f1",
            Self::Southwell => "Fig. 5: K",
            Self::ThreeMode => "Fig. 6: three modes",
            Self::BladePassage => "blade passage against Ω",
        }
    }
}

/// One cell of the grid: its layout name, title, the title's hover text and its plot (which
/// returns its frame inside the axes).
type Cell<'a> = (
    &'a str,
    String,
    Option<&'a str>,
    &'a dyn Fn(&mut Ui) -> Rect,
);

/// The trend plots: the view state is the one shown alone where four do not fit.
impl View for Trend {
    fn ui(&mut self, ui: &mut Ui, inputs: Inputs<'_>) -> Vec<Action> {
        trends_ui(ui, inputs, self)
    }
}

/// The trend plots; `shown`, the one shown alone where four do not fit, is recorded (its
/// frame) as `lower.plot`.
fn trends_ui(ui: &mut Ui, inputs: Inputs<'_>, shown: &mut Trend) -> Vec<Action> {
    let Inputs {
        state, analysis, ..
    } = inputs;
    let p = &analysis.parameters;
    let units = state.units;
    let omega = p.rotor_speed;
    // Figs. 4 and 5 are at the current Ω; fig. 6 divides by each point's own Ω in per-rev.
    let unit = units.frequency.at(omega);
    let y_scale = unit.scale(omega).unwrap_or(1.0);
    let chrome = layout::Chrome::of(ui, "trends", inputs.projector, 2);
    let trends = &analysis.outputs.rotor_speed_trends;
    let faint = faint_layers(analysis, inputs.pins, Ink::of(ui));
    let faint: &[Faint<'_>] = &faint;
    let (current_fuselage, current_southwell, fig4) = swept_now(analysis);
    let fuselage_scale = units.frequency.absolute().scale(omega).unwrap_or(1.0);
    let plots: [Cell<'_>; 4] = [
        ("trends.fig4", fig4.to_owned(), None, &|ui| {
            let fuselage: Pick = |o| &o.fuselage_trend;
            let sweeps = (&analysis.outputs.fuselage_trend, faint, fuselage);
            let scales = (fuselage_scale, y_scale);
            sweep_plot(ui, "fig4", sweeps, scales, current_fuselage, unit.symbol())
        }),
        (
            "trends.fig5",
            "Fig. 5: against Southwell coefficient K".to_owned(),
            None,
            &|ui| {
                let southwell: Pick = |o| &o.southwell_trend;
                let sweeps = (&analysis.outputs.southwell_trend, faint, southwell);
                let scales = (1.0, y_scale);
                sweep_plot(ui, "fig5", sweeps, scales, current_southwell, unit.symbol())
            },
        ),
        (
            "trends.fig6",
            "Fig. 6: three-mode (dashed) against eight-mode".to_owned(),
            None,
            &|ui| three_mode_plot(ui, trends, units, omega),
        ),
        (
            "trends.blade_passage",
            format!(
                "Cockpit amplitude at {}P against Ω (case {})",
                trends.harmonic.harmonic,
                analysis.settings.response.case.name()
            ),
            Some(BLADE_PASSAGE_HOVER),
            &|ui| blade_passage_plot(ui, (&trends.harmonic, faint), units, omega),
        ),
    ];
    let chosen = Trend::ALL.iter().position(|t| t == shown).unwrap_or(0);
    if chrome.compact() {
        let (name, title, hover, plot) = &plots[chosen];
        let buttons = chrome.title_ui(ui, ("trends", title, *hover), |ui| {
            for trend in Trend::ALL {
                ui.selectable_value(shown, trend, trend.label());
            }
            ExportButtons::ui(ui, "trends", "the trend plot", false)
        });
        let area = ui.available_rect_before_wrap();
        let frame = layout::cell(ui, area, name, |ui| plot(ui));
        layout::record(ui.ctx(), "lower.plot", frame);
        ui.advance_cursor_after_rect(area);
        return buttons.actions("tandem-trends", area, None);
    }
    grid_ui(ui, &chrome, plots, chosen)
}

/// The four trend plots in a 2 × 2 grid; the `chosen` one's frame is recorded as
/// `lower.plot`.
fn grid_ui(
    ui: &mut Ui,
    chrome: &layout::Chrome,
    plots: [Cell<'_>; 4],
    chosen: usize,
) -> Vec<Action> {
    let buttons = ExportButtons::ui(ui, "trends", "the trend plots", false);
    let area = ui.available_rect_before_wrap();
    let cells = layout::grid(area, 2, 2, layout::GAP);
    let mut frames = Vec::new();
    for (cell, (name, title, hover, plot)) in cells.into_iter().zip(plots) {
        frames.push(layout::cell(ui, cell, name, |ui| {
            let label = ui.add(egui::Label::new(title).truncate());
            if let Some(hover) = hover {
                label.on_hover_text(hover);
            }
            plot(ui)
        }));
    }
    if let Some(frame) = frames.get(chosen) {
        layout::record(ui.ctx(), "lower.plot", *frame);
    }
    let smallest = frames.iter().copied().reduce(|a, b| {
        let least = |r: Rect| r.width().min(r.height());
        if least(b) < least(a) { b } else { a }
    });
    if let Some(frame) = smallest {
        chrome.measured(ui, frame);
    }
    ui.advance_cursor_after_rect(area);
    buttons.actions("tandem-trends", area, None)
}

/// Figs. 4–5's current ω_f1 and K — the N-mode model's own (its structure's), the paper
/// model's the sliders' — and fig. 4's title.
fn swept_now(analysis: &Analysis) -> (f64, f64, &'static str) {
    match analysis.model() {
        Model::Synthesis { synthesis, .. } => {
            let modes = synthesis.component_modes();
            (
                modes.fuselage.first().map_or(0.0, |m| m.frequency),
                modes.front.first().map_or(0.0, |m| m.southwell),
                "Fig. 4: against ω_f1 (the fuselage's EI scaled)",
            )
        }
        Model::Given(_) => (
            analysis.parameters.fuselage_bending_frequency,
            analysis.parameters.southwell_front,
            "Fig. 4: against fuselage frequency ω_f1",
        ),
    }
}

fn cursor(plot: &mut PlotUi<'_>, x: f64, ink: Ink) {
    plot.vline(VLine::new("current", x).stroke(Stroke::new(ink.width(1.5), ink.strong)));
}

/// Which sweep of a faint layer's outputs a plot draws.
type Pick = fn(&Outputs) -> &TrackedSweep;

/// Natural frequencies against a swept parameter, the faint layers (the paper model's behind
/// the N-mode model's, the pins) behind; `(x_scale, y_scale)` convert to the shown units.
fn sweep_plot(
    ui: &mut Ui,
    id: &str,
    (sweep, faint, pick): (&TrackedSweep, &[Faint<'_>], Pick),
    (x_scale, y_scale): (f64, f64),
    current: f64,
    y_unit: &str,
) -> Rect {
    let ink = Ink::of(ui);
    Plot::new(id)
        .y_axis_label(y_unit)
        .allow_drag(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            for layer in faint {
                let swept = pick(layer.outputs);
                for curve in &swept.curves {
                    let points: PlotPoints = swept
                        .values
                        .iter()
                        .zip(&curve.frequencies)
                        .map(|(x, f)| [x * x_scale, f * y_scale])
                        .collect();
                    plot.line(
                        Line::new(layer.name.as_str(), points)
                            .color(layer.colour)
                            .style(faint_style(layer))
                            .width(ink.width(1.5)),
                    );
                }
            }
            for (c, curve) in sweep.curves.iter().enumerate() {
                let points: PlotPoints = sweep
                    .values
                    .iter()
                    .zip(&curve.frequencies)
                    .map(|(x, f)| [x * x_scale, f * y_scale])
                    .collect();
                let number = curve_mode_number(curve, &sweep.values, current);
                plot.line(
                    Line::new(format!("curve {}", c + 1), points)
                        .color(mode_color(number))
                        .style(mode_style(number))
                        .width(ink.width(1.5)),
                );
            }
            cursor(plot, current * x_scale, ink);
        })
        .response
        .rect
}

fn three_mode_plot(ui: &mut Ui, trends: &RotorSpeedTrends, units: Units, omega: f64) -> Rect {
    let ink = Ink::of(ui);
    let speed = units.rotor_speed;
    Plot::new("fig6")
        .x_axis_label(format!("Ω ({})", speed.symbol()))
        .y_axis_label(units.frequency.symbol())
        .allow_drag(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            let c = &trends.three_mode;
            let ceiling = frequency_ceiling(units.frequency);
            let point = |w: f64, f: f64| {
                let y = f * units.frequency.scale(w)?;
                (y <= ceiling).then_some([w * speed.scale(), y])
            };
            let series = |values: &[[f64; 3]], i: usize| -> PlotPoints<'static> {
                c.rotor_speeds
                    .iter()
                    .zip(values)
                    .filter_map(|(w, f)| point(*w, f[i]))
                    .collect()
            };
            for i in 0..3 {
                let color = mode_color(i + 3);
                plot.line(
                    Line::new(format!("8-mode {}", i + 3), series(&c.eight_mode, i))
                        .color(color)
                        .width(ink.width(1.5)),
                );
                plot.line(
                    Line::new(format!("3-mode {}", i + 3), series(&c.three_mode, i))
                        .color(color)
                        .width(ink.width(1.5))
                        .style(LineStyle::Dashed { length: 5.0 }),
                );
            }
            cursor(plot, omega * speed.scale(), ink);
        })
        .response
        .rect
}

fn blade_passage_plot(
    ui: &mut Ui,
    (h, faint): (&HarmonicResponse, &[Faint<'_>]),
    units: Units,
    omega: f64,
) -> Rect {
    let ink = Ink::of(ui);
    let speed = units.rotor_speed;
    // Log scale: near rest the soft flapping modes make the response huge.
    let points = |h: &HarmonicResponse| -> PlotPoints {
        h.rotor_speeds
            .iter()
            .zip(&h.points)
            .map(|(w, r)| [w * speed.scale(), r.amplitude.max(1e-12).log10()])
            .collect()
    };
    Plot::new("blade_passage")
        .x_axis_label(format!("Ω ({})", speed.symbol()))
        .y_axis_label("log10 amplitude (in/lb)")
        .allow_drag(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            for layer in faint {
                plot.line(
                    Line::new(
                        layer.name.as_str(),
                        points(&layer.outputs.rotor_speed_trends.harmonic),
                    )
                    .color(layer.colour)
                    .style(faint_style(layer))
                    .width(ink.width(1.5)),
                );
            }
            plot.line(
                Line::new("amplitude", points(h))
                    .color(ink.strong)
                    .width(ink.width(2.0)),
            );
            cursor(plot, omega * speed.scale(), ink);
        })
        .response
        .rect
}
