//! Every claim of every shipped lesson holds in the model: a lesson can never say what the
//! solver does not show.
// A failed expectation is the test failing; pedantic lints are for the library and binary.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::pedantic)]

use tandem::lessons::{Claim, Lesson, Quantity, SHIPPED, Step, check, render_step};
use tandem::solver::response::Method;
use tandem::{Helicopter, presets};

/// The methods a step's claims must hold in: the one it sets, or both if it leaves it free.
fn methods(step: &Step) -> Vec<Method> {
    step.set
        .method
        .map_or_else(|| vec![Method::Paper, Method::Full], |m| vec![m])
}

#[test]
fn every_claim_of_every_lesson_holds_in_the_steps_method() {
    for text in SHIPPED {
        let lesson = Lesson::from_toml(text).expect("the lesson parses");
        let preset = presets::find(&lesson.preset).expect("its preset exists");
        let helicopter = Helicopter::from_toml(preset.toml).expect("preset");
        assert!(lesson.steps.len() >= 4, "{} steps", lesson.steps.len());
        for step in &lesson.steps {
            assert!(!step.claims.is_empty(), "{}: no claims", step.title);
            let mut shown = Vec::new();
            for method in methods(step) {
                let mut step = step.clone();
                step.set.method = Some(method);
                for claim in &step.claims {
                    let checked = check(&helicopter, &step.set, claim)
                        .unwrap_or_else(|e| panic!("{}: {e}", step.title));
                    assert!(
                        checked.holds,
                        "{} ({method:?}): {claim:?}: {}",
                        step.title, checked.detail
                    );
                }
                shown.push(render_step(&helicopter, &step).expect("renders"));
            }
            // A step that leaves the method free says and asks the same in either.
            assert!(
                shown.windows(2).all(|w| w[0] == w[1]),
                "{}: its words or answer depend on the method: pin it",
                step.title
            );
        }
    }
}

/// A step whose numbers depend on the method must set it: the reader refuses it otherwise.
#[test]
fn a_step_that_depends_on_the_method_must_set_it() {
    let text = SHIPPED[0].replace(", method = \"paper\" }", " }");
    let error = Lesson::from_toml(&text).unwrap_err();
    assert!(error.contains("step 8, set.method"), "{error}");
}

/// No number is typed into a lesson's words: each is printed from a value the solver gives.
#[test]
fn no_lesson_types_a_number() {
    use tandem::lessons::{Expect, typed_numbers};
    for text in SHIPPED {
        let lesson = Lesson::from_toml(text).expect("the lesson parses");
        for step in &lesson.steps {
            let mut words = vec![
                ("title", step.title.as_str()),
                ("text", &step.text),
                ("look", &step.look),
                ("question", &step.question),
                ("answer", &step.answer),
            ];
            words.extend(step.brief.as_deref().map(|b| ("brief", b)));
            match &step.expect {
                Some(Expect::Number { what, unit, .. }) => {
                    words.extend([("what", what.as_str()), ("unit", unit)]);
                }
                Some(Expect::Choice { what, options }) => {
                    words.push(("what", what));
                    words.extend(options.iter().map(|o| ("label", o.label.as_str())));
                }
                None => {}
            }
            for (field, words) in words {
                let typed = typed_numbers(words);
                assert!(
                    typed.is_empty(),
                    "{} {}, {field}: {typed:?} typed in {words:?}",
                    lesson.name,
                    step.title
                );
            }
        }
    }
}

#[test]
fn typed_numbers_are_found_and_names_are_not() {
    use tandem::lessons::typed_numbers;
    for (words, typed) in [
        ("At Ω = 30 rad/s", vec!["30"]),
        ("a mass of 0.28 lb and 2 % of it", vec!["0.28", "2"]),
        ("at ω_f1 = 110", vec!["110"]),
        ("modes 3, 4 and 5, mode 6 and 3P = {p3:.0} rad/s", vec![]),
        ("figs. 7–12 and fig. 4; step 2 of TN 3849", vec![]),
        ("{f:e} in/lb, {{30}}", vec!["30"]),
        ("mode 1 (S) and 12 more", vec!["12"]),
    ] {
        assert_eq!(typed_numbers(words), typed, "{words}");
    }
}

/// The statements the lessons once made, each a claim of its kind
/// (`tests/old-statements.lesson.toml`): every one is false in the model (issue 29), so a
/// lesson that said them again would fail `every_claim…` above.
#[test]
fn the_lessons_old_statements_are_false() {
    let helicopter = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let lesson = Lesson::from_toml(include_str!("old-statements.lesson.toml")).expect("reads");
    assert!(lesson.steps.len() >= 8, "{} statements", lesson.steps.len());
    for step in &lesson.steps {
        let [claim] = &step.claims[..] else {
            panic!("{}: one claim each", step.title)
        };
        let checked =
            check(&helicopter, &step.set, claim).unwrap_or_else(|e| panic!("{}: {e}", step.title));
        assert!(!checked.holds, "{}: holds ({})", step.title, checked.detail);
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

/// Every step of every shipped lesson renders its numbers from the solver (no placeholder
/// left; tests/app.rs draws every step, so a character the typeface lacks fails there), asks a
/// question the solver answers, and its judge takes the model's answer as right and a wrong
/// one as wrong.
#[test]
fn every_step_renders_its_numbers_and_judges_answers() {
    use tandem::lessons::{Answer, Expected, judge};
    for text in SHIPPED {
        let lesson = Lesson::from_toml(text).expect("the lesson parses");
        let preset = presets::find(&lesson.preset).expect("its preset exists");
        let helicopter = Helicopter::from_toml(preset.toml).expect("preset");
        for step in &lesson.steps {
            let shown =
                render_step(&helicopter, step).unwrap_or_else(|e| panic!("{}: {e}", step.title));
            let words = [&shown.text, &shown.look, &shown.question, &shown.answer];
            for words in words.into_iter().chain(shown.brief.as_ref()) {
                assert!(
                    !words.contains('{') && !words.contains('}'),
                    "{}: {words}",
                    step.title
                );
            }
            let expected = shown
                .expected
                .unwrap_or_else(|| panic!("{}: no question to judge", step.title));
            match &expected {
                Expected::Number {
                    value, tolerance, ..
                } => {
                    let right = judge(&expected, &Answer::Number(format!("{value}")));
                    assert!(right.right, "{}: {}", step.title, right.says);
                    let off = value * (1.0 + 2.0 * tolerance / 100.0);
                    let wrong = judge(&expected, &Answer::Number(format!("{off} units")));
                    assert!(
                        !wrong.right && wrong.says.starts_with("Not quite"),
                        "{}",
                        wrong.says
                    );
                }
                Expected::Choice { options, right, .. } => {
                    assert!(
                        judge(&expected, &Answer::Choice(*right)).right,
                        "{}",
                        step.title
                    );
                    let other = (right + 1) % options.len();
                    assert!(
                        !judge(&expected, &Answer::Choice(other)).right,
                        "{}",
                        step.title
                    );
                }
            }
        }
    }
}

/// The numbers come from the solver: step 6's mode 4 at K = 7.2 is the solver's (86.05 rad/s,
/// which the answer's prose once gave as 86.4), and a placeholder without its value, a bad
/// format or an unmatched brace is named.
#[test]
fn a_steps_numbers_are_the_solvers() {
    use std::collections::BTreeMap;
    use tandem::lessons::{find, render};
    let helicopter = Helicopter::from_toml(presets::TN3849.toml).expect("preset");
    let lesson = find("tn3849").expect("shipped");
    let step = &lesson.steps[5];
    let p = tandem::solver::Parameters::of(&helicopter)
        .with_rotor_speed(30.0)
        .with_southwell(7.2);
    let modes = tandem::solver::solve(&helicopter, &p).expect("solves");
    let mode4 = modes
        .elastic
        .iter()
        .find(|m| m.number == 4)
        .expect("mode 4");
    let shown = render_step(&helicopter, step).expect("renders");
    assert!(
        shown
            .answer
            .contains(&format!("to {:.2} rad/s", mode4.frequency)),
        "{}",
        shown.answer
    );
    let values = BTreeMap::from([("f".to_owned(), 0.000_145_5), ("g".to_owned(), 91.846)]);
    assert_eq!(
        render("{g} {g:.0} {f:e} {f} {{x}}", &values).unwrap(),
        "91.8 92 1.5e-4 0.000146 {x}"
    );
    for (bad, said) in [
        ("{h}", "no value named “h”"),
        ("{g:%}", "the format “%”"),
        ("{g", "without its `}`"),
        ("g}", "without its `{`"),
    ] {
        let error = render(bad, &values).unwrap_err();
        assert!(error.contains(said), "{bad}: {error}");
    }
}

/// A lesson beyond the limits is refused with the step and field named, quoting at most 60
/// characters of what it was given.
#[test]
fn bad_lessons_are_refused_by_step_and_field() {
    let good = SHIPPED[0];
    let long = "x".repeat(70_000);
    for (text, said) in [
        (
            good.replacen(
                "title = \"Three modes near",
                &format!("title = \"{long}"),
                1,
            ),
            "step 3, title: at most 120",
        ),
        (
            good.replacen("{p3:.0}", "{p4}", 1),
            "step 3, text: no value named “p4”",
        ),
        (
            good.replacen(
                "quantity = \"crossing\"",
                &format!("quantity = \"{long}\""),
                1,
            ),
            "step 3: unknown variant",
        ),
        (
            good.replacen("tolerance = 1.0", "tolerance = 0.0", 1),
            "step 3, expect.tolerance",
        ),
        (
            good.replacen("quantity = \"crossing\"", "quantity = \"southwell\"", 1),
            "step 3: unknown field `mode`: this quantity does not take it",
        ),
        (
            good.replacen("tolerance = 1.0", "", 1),
            "step 3: missing field `tolerance`",
        ),
        (
            good.replacen("\n[[step]]\n", "\n[[step]]\nbogus = 1\n", 1),
            "step 1: unknown field `bogus`",
        ),
    ] {
        let error = Lesson::from_toml(&text).unwrap_err();
        assert!(error.contains(said), "{error}");
        assert!(
            error.chars().count() < 500,
            "{} characters",
            error.chars().count()
        );
    }
    let error = tandem::lessons::find(&long).unwrap_err();
    assert!(error.chars().count() < 100, "{error}");
}
