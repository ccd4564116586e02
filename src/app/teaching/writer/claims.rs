//! A step's claims as the writer records them, and their editors: what must hold in the model
//! for the step's words to be true (docs/LESSONS.md's kinds, the ones a form can state), each
//! checked by the solver as it is written.

use egui::{RichText, Ui};
use serde::{Deserialize, Serialize};

use crate::lessons::{Hub, Slider};
use crate::solver::{Coordinate, Symmetry};

/// A claim as the writer records it. Externally tagged, as the rest of the saved draft: an
/// internally tagged reader buffers its input, kB more of the web bundle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum DraftClaim {
    /// a within `percent` % of b (measured from b).
    Within {
        a: DraftQuantity,
        b: DraftQuantity,
        percent: f64,
    },
    /// a more than `percent` % away from b.
    Differs {
        a: DraftQuantity,
        b: DraftQuantity,
        percent: f64,
    },
    /// a above b.
    Greater { a: DraftQuantity, b: DraftQuantity },
    /// a below b.
    Less { a: DraftQuantity, b: DraftQuantity },
    /// The quantity is larger with the slider `vary` at `to` than at `from`.
    Rises {
        quantity: DraftQuantity,
        vary: Slider,
        from: f64,
        to: f64,
    },
    /// The quantity is smaller with the slider at `to` than at `from`.
    Falls {
        quantity: DraftQuantity,
        vary: Slider,
        from: f64,
        to: f64,
    },
    /// A mode's largest coordinate.
    Dominant { mode: usize, coordinate: Coordinate },
    /// A mode's symmetry.
    ModeSymmetry { mode: usize, symmetry: Symmetry },
    /// A peak of the step's response between two forcing frequencies, or none.
    Peak { from: f64, to: f64, present: bool },
}

/// A number a claim compares, at the step's settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum DraftQuantity {
    /// A mode's natural frequency, rad/s.
    Frequency { mode: usize },
    /// n times the rotor speed.
    Harmonic { n: f64 },
    /// ω_f1.
    UncoupledFuselage,
    /// The rotating blade alone.
    UncoupledBlade,
    /// The cockpit amplitude in the step's load case at a forcing frequency, in/lb.
    Response { frequency: f64 },
    /// φ(hub)²/M_r of a mode at a hub.
    Participation { mode: usize, hub: Hub },
    /// |q_c| / max |q| of a mode.
    Share { mode: usize, coordinate: Coordinate },
    /// A number as written.
    Value { value: f64 },
}

impl Default for DraftClaim {
    fn default() -> Self {
        Self::Greater {
            a: DraftQuantity::Frequency { mode: 5 },
            b: DraftQuantity::Harmonic { n: 3.0 },
        }
    }
}

impl DraftClaim {
    /// Each kind a form states, by name, with its fields at their defaults.
    fn kinds() -> [(&'static str, Self); 9] {
        let (a, b) = (
            DraftQuantity::Frequency { mode: 5 },
            DraftQuantity::Harmonic { n: 3.0 },
        );
        let (vary, from, to) = (Slider::FuselageFrequency, 80.0, 110.0);
        [
            ("is within … % of", Self::Within { a, b, percent: 5.0 }),
            (
                "is more than … % from",
                Self::Differs { a, b, percent: 5.0 },
            ),
            ("is above", Self::Greater { a, b }),
            ("is below", Self::Less { a, b }),
            (
                "rises with a slider",
                Self::Rises {
                    quantity: a,
                    vary,
                    from,
                    to,
                },
            ),
            (
                "falls with a slider",
                Self::Falls {
                    quantity: a,
                    vary,
                    from,
                    to,
                },
            ),
            (
                "a mode's largest coordinate",
                Self::Dominant {
                    mode: 6,
                    coordinate: Coordinate::Wf,
                },
            ),
            (
                "a mode's symmetry",
                Self::ModeSymmetry {
                    mode: 5,
                    symmetry: Symmetry::S,
                },
            ),
            (
                "a peak of the response",
                Self::Peak {
                    from: 85.0,
                    to: 95.0,
                    present: true,
                },
            ),
        ]
    }

    fn kind(&self) -> &'static str {
        kind_name(self, Self::kinds())
    }
}

/// The name `kinds` gives the variant of `value` (its fields aside).
pub(super) fn kind_name<T>(
    value: &T,
    kinds: impl IntoIterator<Item = (&'static str, T)>,
) -> &'static str {
    kinds
        .into_iter()
        .find(|(_, k)| std::mem::discriminant(value) == std::mem::discriminant(k))
        .map_or("", |(name, _)| name)
}

impl DraftQuantity {
    const KINDS: [(&'static str, Self); 8] = [
        ("mode frequency", Self::Frequency { mode: 5 }),
        ("harmonic nP", Self::Harmonic { n: 3.0 }),
        ("ω_f1 alone", Self::UncoupledFuselage),
        ("rotating blade alone", Self::UncoupledBlade),
        ("cockpit response", Self::Response { frequency: 90.0 }),
        (
            "participation at a hub",
            Self::Participation {
                mode: 5,
                hub: Hub::Front,
            },
        ),
        (
            "share of a coordinate",
            Self::Share {
                mode: 5,
                coordinate: Coordinate::B1,
            },
        ),
        ("number", Self::Value { value: 1.0 }),
    ];

    fn kind(self) -> &'static str {
        kind_name(&self, Self::KINDS)
    }
}

/// The step's claims, each with its editor, whether it holds (`verdicts`, by claim: `None`
/// holds, else why not), Remove, and Add a claim.
pub(super) fn claims_ui(ui: &mut Ui, claims: &mut Vec<DraftClaim>, verdicts: &[Option<String>]) {
    ui.label("claims (what must hold in the model for the words to be true):");
    let mut removed = None;
    for (k, claim) in claims.iter_mut().enumerate() {
        ui.push_id(("claim", k), |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label(format!("claim {}:", k + 1));
                claim_ui(ui, claim);
                if ui.small_button(format!("Remove claim {}", k + 1)).clicked() {
                    removed = Some(k);
                }
            });
            verdict_ui(ui, verdicts.get(k));
        });
    }
    if let Some(k) = removed {
        claims.remove(k);
    }
    if ui.small_button("Add a claim").clicked() {
        claims.push(DraftClaim::default());
    }
}

/// "holds", or why not, under a claim.
pub(super) fn verdict_ui(ui: &mut Ui, verdict: Option<&Option<String>>) {
    match verdict {
        Some(None) => {
            ui.label(RichText::new("holds in the model").small());
        }
        Some(Some(why)) => {
            ui.label(
                RichText::new(format!("does not hold: {why}"))
                    .small()
                    .color(ui.visuals().warn_fg_color),
            );
        }
        None => {}
    }
}

/// One claim: its kind, then its fields.
pub(super) fn claim_ui(ui: &mut Ui, claim: &mut DraftClaim) {
    let kind = claim.kind();
    match claim {
        DraftClaim::Within { a, .. }
        | DraftClaim::Differs { a, .. }
        | DraftClaim::Greater { a, .. }
        | DraftClaim::Less { a, .. } => quantity_ui(ui, "a", a),
        DraftClaim::Rises { quantity, .. } | DraftClaim::Falls { quantity, .. } => {
            quantity_ui(ui, "quantity", quantity);
        }
        _ => {}
    }
    choice_ui(ui, "claim", kind, DraftClaim::kinds(), |c| *claim = c);
    match claim {
        DraftClaim::Within { b, percent, .. } | DraftClaim::Differs { b, percent, .. } => {
            number(ui, "percent", percent, 0.01..=1000.0);
            quantity_ui(ui, "b", b);
        }
        DraftClaim::Greater { b, .. } | DraftClaim::Less { b, .. } => quantity_ui(ui, "b", b),
        DraftClaim::Rises { vary, from, to, .. } | DraftClaim::Falls { vary, from, to, .. } => {
            let sliders = [
                ("Ω", Slider::Omega),
                ("ω_f1", Slider::FuselageFrequency),
                ("K", Slider::Southwell),
            ];
            let name = sliders
                .iter()
                .find(|(_, s)| s == vary)
                .map_or("", |(n, _)| n);
            choice_ui(ui, "slider", name, sliders, |s| *vary = s);
            number(ui, "from", from, 0.0..=1000.0);
            number(ui, "to", to, 0.0..=1000.0);
        }
        DraftClaim::Dominant { mode, coordinate } => {
            whole(ui, "mode", mode);
            let all = Coordinate::ALL.map(|c| (c.name(), c));
            choice_ui(ui, "coordinate", coordinate.name(), all, |c| {
                *coordinate = c;
            });
        }
        DraftClaim::ModeSymmetry { mode, symmetry } => {
            whole(ui, "mode", mode);
            let all = [("S", Symmetry::S), ("A", Symmetry::A)];
            let name = if *symmetry == Symmetry::S { "S" } else { "A" };
            choice_ui(ui, "symmetry", name, all, |s| *symmetry = s);
        }
        DraftClaim::Peak { from, to, present } => {
            ui.checkbox(present, "present");
            number(ui, "from ω", from, 0.1..=1000.0);
            number(ui, "to ω", to, 0.1..=1000.0);
        }
    }
}

/// A quantity: its kind, then its numbers.
fn quantity_ui(ui: &mut Ui, label: &str, q: &mut DraftQuantity) {
    ui.push_id(label, |ui| {
        choice_ui(ui, label, q.kind(), DraftQuantity::KINDS, |k| *q = k);
        match q {
            DraftQuantity::Frequency { mode } => whole(ui, "mode", mode),
            DraftQuantity::Harmonic { n } => number(ui, "n", n, 0.5..=24.0),
            DraftQuantity::UncoupledFuselage | DraftQuantity::UncoupledBlade => {}
            DraftQuantity::Response { frequency } => number(ui, "ω", frequency, 0.1..=1000.0),
            DraftQuantity::Participation { mode, hub } => {
                whole(ui, "mode", mode);
                let all = [("front", Hub::Front), ("rear", Hub::Rear)];
                let name = if *hub == Hub::Front { "front" } else { "rear" };
                choice_ui(ui, "hub", name, all, |h| *hub = h);
            }
            DraftQuantity::Share { mode, coordinate } => {
                whole(ui, "mode", mode);
                let all = Coordinate::ALL.map(|c| (c.name(), c));
                choice_ui(ui, "coordinate", coordinate.name(), all, |c| {
                    *coordinate = c;
                });
            }
            DraftQuantity::Value { value } => number(ui, "value", value, -1e9..=1e9),
        }
    });
}

/// A combo box (found by `label`) offering `all`, the one named `shown` selected.
fn choice_ui<T, const N: usize>(
    ui: &mut Ui,
    label: &str,
    shown: &str,
    all: [(&'static str, T); N],
    mut choose: impl FnMut(T),
) {
    egui::ComboBox::from_id_salt(label)
        .selected_text(shown)
        .show_ui(ui, |ui| {
            for (name, value) in all {
                if ui.selectable_label(name == shown, name).clicked() && name != shown {
                    choose(value);
                }
            }
        })
        .response
        .widget_info(|| egui::WidgetInfo::labeled(egui::Role::ComboBox, true, label));
}

/// A labelled number.
pub(super) fn number(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    range: std::ops::RangeInclusive<f64>,
) {
    let label = ui.label(label);
    ui.add(egui::DragValue::new(value).range(range).speed(0.1))
        .labelled_by(label.id);
}

/// A labelled mode number.
pub(super) fn whole(ui: &mut Ui, label: &str, value: &mut usize) {
    let label = ui.label(label);
    ui.add(egui::DragValue::new(value).range(1..=64))
        .labelled_by(label.id);
}
