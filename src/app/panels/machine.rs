//! The helicopter drawn as a side view (fig. 3 as a machine): the fuselage, each rotor's blades
//! on its mast, the engine on its spring, the absorbers hanging on theirs, the cockpit and the
//! fuselage's nodes; or the paper's
//! unfolded line. The mode-shape panel decides what is drawn; this draws it.

use egui::Color32;
use egui_plot::{Line, MarkerShape, PlotPoint, PlotUi, Points, Text};

use crate::app::shell::style::Ink;
use crate::solver::shape::{ModeShape, fuselage_nodes};

/// Heights at rest of the machine view, in: the masts (the rear rotor higher, as on tandem
/// helicopters, so that the overlapping discs clear) and the engine above its mount.
pub const FRONT_MAST: f64 = 40.0;
pub const REAR_MAST: f64 = 80.0;
pub const ENGINE_HEIGHT: f64 = 30.0;
/// How far below its station an absorber hangs at rest, in.
pub const ABSORBER_DROP: f64 = 25.0;

/// One drawn shape: its legend name, colour and lines; an overlay is drawn thin and faint.
pub struct Drawn {
    pub name: String,
    pub color: Color32,
    pub shape: ModeShape,
    pub overlay: bool,
}

/// The machine from the side, deflected by `shape` (σ-line data, see
/// [`crate::solver::shape`]): the fuselage beam; each rotor's mast on its hub and its two
/// blades seen edge-on, both halves of the disc deflecting alike (all blades move together);
/// the engine as a block on a spring above its mount.
pub fn machine_items(
    plot: &mut PlotUi<'_>,
    shape: &ModeShape,
    color: Color32,
    name: &str,
    thickness: f32,
) {
    let line = |plot: &mut PlotUi<'_>, points: Vec<[f64; 2]>, width: f32| {
        plot.line(
            Line::new(name.to_owned(), points)
                .color(color)
                .width(width * thickness),
        );
    };
    line(plot, shape.fuselage.clone(), 5.0);
    // The front blade runs tip to hinge, the rear one hinge to tip.
    let rotors = [
        (
            shape.front_blade.last().copied(),
            &shape.front_blade,
            FRONT_MAST,
        ),
        (
            shape.rear_blade.first().copied(),
            &shape.rear_blade,
            REAR_MAST,
        ),
    ];
    for (hub, blade, mast) in rotors {
        let Some([hub_sigma, hub_deflection]) = hub else {
            continue;
        };
        line(
            plot,
            vec![
                [hub_sigma, hub_deflection],
                [hub_sigma, hub_deflection + mast],
            ],
            3.0,
        );
        let half: Vec<[f64; 2]> = blade.iter().map(|&[s, w]| [s, w + mast]).collect();
        let other: Vec<[f64; 2]> = half
            .iter()
            .map(|&[s, w]| [2.0 * hub_sigma - s, w])
            .collect();
        line(plot, half, 2.0);
        line(plot, other, 2.0);
    }
    let [sigma, mount] = shape.engine_mount;
    let top = shape.engine[1] + ENGINE_HEIGHT;
    line(plot, spring(sigma, mount, top), 1.0);
    plot.points(
        Points::new(name.to_owned(), vec![[sigma, top]])
            .shape(MarkerShape::Square)
            .radius(8.0)
            .color(color),
    );
    // Each absorber hangs below its station on its spring.
    for &([_, mass], [sigma, base]) in &shape.absorbers {
        let bottom = mass - ABSORBER_DROP;
        line(plot, spring(sigma, base, bottom), 1.0);
        plot.points(
            Points::new(name.to_owned(), vec![[sigma, bottom]])
                .shape(MarkerShape::Diamond)
                .radius(7.0)
                .color(color),
        );
    }
}

/// A zig-zag spring at σ from deflection `from` to `to`.
fn spring(sigma: f64, from: f64, to: f64) -> Vec<[f64; 2]> {
    (0..=8)
        .map(|i| {
            let t = f64::from(i) / 8.0;
            let wiggle = match i % 4 {
                1 => 6.0,
                3 => -6.0,
                _ => 0.0,
            };
            [sigma + wiggle, from + t * (to - from)]
        })
        .collect()
}

/// The cockpit (at the front hub, where the response is read) and the nodes of each drawn
/// fuselage line.
pub fn marks_items(plot: &mut PlotUi<'_>, shapes: &[Drawn], rest: &ModeShape, ink: Ink) {
    if let Some(&[sigma, _]) = rest.fuselage.first() {
        plot.points(
            Points::new("cockpit", vec![[sigma, -12.0]])
                .shape(MarkerShape::Up)
                .radius(6.0)
                .color(ink.strong),
        );
        plot.text(Text::new("", PlotPoint::new(sigma, -24.0), "cockpit"));
    }
    let nodes: Vec<[f64; 2]> = shapes
        .iter()
        .filter(|d| !d.overlay)
        .flat_map(|d| fuselage_nodes(&d.shape))
        .map(|sigma| [sigma, 0.0])
        .collect();
    plot.points(
        Points::new("fuselage nodes", nodes)
            .shape(MarkerShape::Circle)
            .radius(4.0)
            .filled(false)
            .color(ink.strong),
    );
}

/// The lines of one deflected shape: blades and fuselage, the engine on its mount.
pub fn shape_items(plot: &mut PlotUi<'_>, shape: &ModeShape, color: Color32, name: &str) {
    for part in [&shape.front_blade, &shape.fuselage, &shape.rear_blade] {
        plot.line(
            Line::new(name.to_owned(), part.clone())
                .color(color)
                .width(2.5),
        );
    }
    plot.line(
        Line::new(name.to_owned(), vec![shape.engine_mount, shape.engine])
            .color(color)
            .width(1.0),
    );
    plot.points(
        Points::new(name.to_owned(), vec![shape.engine])
            .shape(MarkerShape::Square)
            .radius(6.0)
            .color(color),
    );
    for &(mass, base) in &shape.absorbers {
        plot.line(
            Line::new(name.to_owned(), vec![base, mass])
                .color(color)
                .width(1.0),
        );
        plot.points(
            Points::new(name.to_owned(), vec![mass])
                .shape(MarkerShape::Diamond)
                .radius(5.0)
                .color(color),
        );
    }
}
