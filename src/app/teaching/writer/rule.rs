//! A step's answer rule in the writer: a number the solver gives, or one of a few options each
//! with the claim that makes it right; and its editor.

use egui::Ui;
use serde::{Deserialize, Serialize};

use super::claims::{self, DraftClaim};
use super::field;

/// The rule a step's answer is judged by (its value, from the solver, is `{expected}` in the
/// step's words).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
// Externally tagged: an internally tagged enum's reader buffers its input, several kB more of
// the web bundle.
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Rule {
    /// No question to judge: the worked answer on demand.
    #[default]
    OnDemand,
    /// The natural frequency of a mode, rad/s.
    Frequency { mode: usize, tolerance: f64 },
    /// The rotor speed at which a mode meets nP (within half to one and a half times Ω).
    Crossing { mode: usize, n: u32, tolerance: f64 },
    /// The cockpit amplitude at a forcing frequency, in the step's load case, in/lb.
    Response { frequency: f64, tolerance: f64 },
    /// One of a few options, the right one the one whose claim holds (exactly one must).
    Choice {
        /// What the verdict begins with: "Right: the mode that shows is mode 1".
        what: String,
        options: Vec<DraftOption>,
    },
}

/// An option of a choice, and the claim that makes it the right one.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DraftOption {
    pub label: String,
    pub claim: DraftClaim,
}

impl Rule {
    pub(super) fn kinds() -> [(&'static str, Self); 5] {
        let option = |label: &str, mode| DraftOption {
            label: label.into(),
            claim: DraftClaim::Dominant {
                mode,
                coordinate: crate::solver::Coordinate::Wf,
            },
        };
        [
            ("shown on demand", Self::OnDemand),
            (
                "a mode's frequency",
                Self::Frequency {
                    mode: 5,
                    tolerance: 2.0,
                },
            ),
            (
                "the Ω where a mode meets nP",
                Self::Crossing {
                    mode: 5,
                    n: 3,
                    tolerance: 2.0,
                },
            ),
            (
                "the cockpit amplitude at ω",
                Self::Response {
                    frequency: 90.0,
                    tolerance: 10.0,
                },
            ),
            (
                "one of a few options",
                Self::Choice {
                    what: "the engine moves most in".into(),
                    options: vec![option("mode 5", 5), option("mode 6", 6)],
                },
            ),
        ]
    }

    pub(super) fn kind(&self) -> &'static str {
        claims::kind_name(self, Self::kinds())
    }
}

/// The answer rule: its kind and its numbers, or a choice's options with their claims and
/// whether each holds (`verdicts`).
pub(super) fn rule_ui(ui: &mut Ui, rule: &mut Rule, verdicts: &[Option<String>]) {
    ui.horizontal_wrapped(|ui| {
        egui::ComboBox::from_label("answer judged by")
            .selected_text(rule.kind())
            .show_ui(ui, |ui| {
                for (name, kind) in Rule::kinds() {
                    if ui.selectable_label(rule.kind() == name, name).clicked()
                        && rule.kind() != name
                    {
                        *rule = kind;
                    }
                }
            });
    });
    ui.horizontal_wrapped(|ui| {
        let tolerance = |ui: &mut Ui, tolerance: &mut f64| {
            claims::number(ui, "tolerance %", tolerance, 0.1..=50.0);
        };
        match rule {
            Rule::OnDemand | Rule::Choice { .. } => {}
            Rule::Frequency { mode, tolerance: t } => {
                claims::whole(ui, "mode", mode);
                tolerance(ui, t);
            }
            Rule::Crossing {
                mode,
                n,
                tolerance: t,
            } => {
                claims::whole(ui, "mode", mode);
                let label = ui.label("n");
                ui.add(egui::DragValue::new(n).range(1..=crate::ranges::MAX_HARMONIC))
                    .labelled_by(label.id);
                tolerance(ui, t);
            }
            Rule::Response {
                frequency,
                tolerance: t,
            } => {
                claims::number(ui, "ω (rad/s)", frequency, 0.1..=1000.0);
                tolerance(ui, t);
            }
        }
    });
    if let Rule::Choice { what, options } = rule {
        field(ui, "the verdict begins (\"Right: … mode 6\")", what, false);
        let mut removed = None;
        for (k, option) in options.iter_mut().enumerate() {
            ui.push_id(("option", k), |ui| {
                field(
                    ui,
                    &format!("option {} label", k + 1),
                    &mut option.label,
                    false,
                );
                ui.horizontal_wrapped(|ui| {
                    ui.label("right if:");
                    claims::claim_ui(ui, &mut option.claim);
                    if ui
                        .small_button(format!("Remove option {}", k + 1))
                        .clicked()
                    {
                        removed = Some(k);
                    }
                });
                claims::verdict_ui(ui, verdicts.get(k));
            });
        }
        if let Some(k) = removed {
            options.remove(k);
        }
        if options.len() < 8 && ui.small_button("Add an option").clicked() {
            options.push(DraftOption {
                label: format!("option {}", options.len() + 1),
                claim: DraftClaim::default(),
            });
        }
    }
}
