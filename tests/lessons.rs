//! Every claim of every shipped lesson holds in the model: a lesson can never say what the
//! solver does not show.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use tandem::lessons::{Claim, Lesson, Quantity, SHIPPED, check};
use tandem::{Helicopter, presets};

#[test]
fn every_claim_of_every_lesson_holds() {
    for text in SHIPPED {
        let lesson = Lesson::from_toml(text).expect("the lesson parses");
        let preset = presets::find(&lesson.preset).expect("its preset exists");
        let helicopter = Helicopter::from_toml(preset.toml).expect("preset");
        assert!(lesson.steps.len() >= 4, "{} steps", lesson.steps.len());
        for step in &lesson.steps {
            assert!(!step.claims.is_empty(), "{}: no claims", step.title);
            for claim in &step.claims {
                let checked = check(&helicopter, &step.set, claim)
                    .unwrap_or_else(|e| panic!("{}: {e}", step.title));
                assert!(
                    checked.holds,
                    "{}: {claim:?}: {}",
                    step.title, checked.detail
                );
            }
        }
    }
}

#[test]
fn a_false_claim_is_found_false() {
    let helicopter = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let step = Default::default();
    // Mode 5 at Ω = 30 is 91.8 rad/s: not within 1 % of 80.
    let claim = Claim::Within {
        a: Quantity::Frequency {
            mode: 5,
            at: tandem::lessons::Settings {
                omega: Some(30.0),
                ..Default::default()
            },
        },
        b: Quantity::Value { value: 80.0 },
        percent: 1.0,
    };
    let checked = check(&helicopter, &step, &claim).expect("evaluates");
    assert!(!checked.holds, "{}", checked.detail);
}

#[test]
fn the_names_the_app_offers_are_the_shipped_lessons() {
    let names: Vec<String> = SHIPPED
        .iter()
        .map(|text| Lesson::from_toml(text).expect("parses").name)
        .collect();
    assert_eq!(names, tandem::lessons::NAMES);
}
