//! What a frame dragging Ω solves (issue 30): `analyse_from` with the previous frame's analysis
//! re-solves only what depends on Ω, and the optional parts only when asked for; each count is
//! that of the solver calls the part needs, made here directly. The counter
//! (`Analysis::eigen_solves`) counts every eigenproblem: a part kept adds none.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use tandem::analysis::{AnalysisSettings, Basis, CONVERGENCE_MODES, Parts, analyse, analyse_from};
use tandem::model::{Absorber, ModelFile};
use tandem::ranges::MARGIN_POINTS;
use tandem::solver::campbell::margins;
use tandem::solver::sweep::{Swept, sweep};
use tandem::solver::synthesis::{BendingModes, Synthesis, synthesis_margins, synthesis_trend};
use tandem::solver::{Parameters, eigen_solves, linspace, solve};
use tandem::{Helicopter, presets};

/// The eigenproblems `f` solves.
fn solves<T>(f: impl FnOnce() -> T) -> u64 {
    let before = eigen_solves();
    let _ = f();
    eigen_solves() - before
}

fn band(settings: &AnalysisSettings, p: &Parameters) -> (f64, f64) {
    let w = p.rotor_speed;
    (w * (1.0 - settings.band), w * (1.0 + settings.band))
}

const NO_PARTS: Parts = Parts {
    trends: false,
    structure_at_speed: false,
};

/// The paper's model: a drag of Ω re-solves the modes at Ω, figs. 4–5 and the margins, and
/// keeps the Campbell diagram and the rotor-speed trends (hundreds of solves); without figs.
/// 4–5 asked for, the modes and the margins alone.
#[test]
fn a_drag_of_the_rotor_speed_solves_only_what_depends_on_it() {
    let h = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let p = Parameters::of(&h);
    for parts in [Parts::ALL, NO_PARTS] {
        let settings = AnalysisSettings {
            parts,
            ..AnalysisSettings::default()
        };
        let first = analyse(&h, &p.with_rotor_speed(29.9), &settings).expect("first");
        assert!(first.eigen_solves > settings.campbell_points as u64);
        let dragged = analyse_from(&h, &p, &settings, Some(&first)).expect("dragged");
        let trend = |swept, (from, to)| {
            solves(|| sweep(&h, &p, swept, &linspace(from, to, settings.trend_points)))
        };
        let trends = if parts.trends {
            trend(Swept::FuselageFrequency, settings.fuselage_range)
                + trend(Swept::Southwell, settings.southwell_range)
        } else {
            0
        };
        let expected = solves(|| solve(&h, &p))
            + trends
            + solves(|| margins(&h, &p, band(&settings, &p), MARGIN_POINTS));
        assert_eq!(dragged.eigen_solves, expected, "{parts:?}");
        assert_eq!(dragged, analyse(&h, &p, &settings).expect("full"));
        assert_eq!(
            dragged.outputs.fuselage_trend.values.is_empty(),
            !parts.trends
        );
    }
}

/// The N-mode model (N = 3) in every plot: a drag of Ω solves the paper model's modes and
/// margins (its ghost), the N-mode model's modes at Ω and its margins; its Campbell diagram,
/// the overlay, the component modes and the blade-passage response are kept. The Structure
/// tab's parts, when asked for, add the two blades' finite elements, the four convergence
/// syntheses and the coupled modes with exact blades, and nothing else.
#[test]
fn a_drag_with_the_n_mode_model_keeps_what_does_not_depend_on_the_rotor_speed() {
    let h = Helicopter::from_toml(presets::STRUCTURE_EXAMPLE).expect("example");
    let p = Parameters::of(&h);
    let settings = AnalysisSettings {
        structure_modes: BendingModes::all(3),
        basis: Basis::Structure,
        parts: NO_PARTS,
        ..AnalysisSettings::default()
    };
    let first = analyse(&h, &p.with_rotor_speed(29.9), &settings).expect("first");
    let dragged = analyse_from(&h, &p, &settings, Some(&first)).expect("dragged");
    let synthesis: &Synthesis = dragged
        .structure
        .as_ref()
        .and_then(|s| s.model())
        .expect("the N-mode model");
    let band = band(&settings, &p);
    let expected = solves(|| solve(&h, &p))
        + solves(|| margins(&h, &p, band, MARGIN_POINTS))
        + solves(|| synthesis.modes(p.rotor_speed))
        + solves(|| synthesis_margins(&h, synthesis, p.rotor_speed, band, MARGIN_POINTS));
    assert_eq!(dragged.eigen_solves, expected);
    assert_eq!(dragged, analyse(&h, &p, &settings).expect("full"));
    let structure = dragged.structure.as_ref().expect("structure");
    assert!(structure.front.is_none() && structure.convergence.is_none());
    assert!(structure.coupled.is_none() && structure.campbell.is_some());

    // The Structure tab asked for: its blades, convergence and coupled modes, once each.
    let tab = AnalysisSettings {
        parts: Parts {
            structure_at_speed: true,
            ..NO_PARTS
        },
        ..settings
    };
    let first = analyse(&h, &p.with_rotor_speed(29.9), &tab).expect("first");
    let with_tab = analyse_from(&h, &p, &tab, Some(&first)).expect("dragged");
    let blades = 2;
    let coupled = 1;
    assert_eq!(
        with_tab.eigen_solves,
        expected + blades + CONVERGENCE_MODES as u64 + coupled
    );
    assert_eq!(with_tab, analyse(&h, &p, &tab).expect("full"));
    // Asked for again after a frame without it: computed, as a full analysis.
    let again = analyse_from(&h, &p.with_rotor_speed(30.1), &tab, Some(&dragged)).expect("again");
    assert_eq!(
        again,
        analyse(&h, &p.with_rotor_speed(30.1), &tab).expect("full")
    );
}

/// The paper's helicopter with an absorber (the e2e's: at the cockpit, 3P, undamped): a drag
/// of Ω keeps the given modes' synthesis (it depends on ω_f1 and K) with its Campbell diagram,
/// and solves its modes at Ω, its figs. 4–5 and margins, and the ghost's.
#[test]
fn a_drag_with_an_absorber_keeps_its_synthesis() {
    let mut model = ModelFile::from_toml(presets::TN3849.toml).expect("preset");
    model.absorbers = vec![Absorber {
        s_over_l: 0.0,
        mass: 0.28,
        frequency: 90.0,
        damping_ratio: 0.0,
    }];
    let h = Helicopter::new(&model).expect("valid");
    let p = Parameters::of(&h);
    let settings = AnalysisSettings::default();
    let first = analyse(&h, &p.with_rotor_speed(29.9), &settings).expect("first");
    let dragged = analyse_from(&h, &p, &settings, Some(&first)).expect("dragged");
    let synthesis = dragged.absorbed.as_ref().expect("the absorbers' synthesis");
    let band = band(&settings, &p);
    let (n, w) = (settings.trend_points, p.rotor_speed);
    let paper_trend = |swept, (from, to)| solves(|| sweep(&h, &p, swept, &linspace(from, to, n)));
    let trend = |swept, (from, to)| {
        let values = linspace(from, to, n.div_ceil(2));
        solves(|| synthesis_trend(&h, synthesis, swept, &values, w))
    };
    let expected = solves(|| solve(&h, &p))
        + paper_trend(Swept::FuselageFrequency, settings.fuselage_range)
        + paper_trend(Swept::Southwell, settings.southwell_range)
        + solves(|| margins(&h, &p, band, MARGIN_POINTS))
        + solves(|| synthesis.modes(w))
        + trend(Swept::FuselageFrequency, settings.fuselage_range)
        + trend(Swept::Southwell, settings.southwell_range)
        + solves(|| synthesis_margins(&h, synthesis, w, band, MARGIN_POINTS));
    assert_eq!(dragged.eigen_solves, expected);
    assert_eq!(dragged, analyse(&h, &p, &settings).expect("full"));
}
