//! The lesson writer's draft read by the lessons' own reader and every claim and option
//! checked by the solver on its preset's model: the compute layer's, kept until the draft's
//! TOML changes (a keystroke, a drag), not made at every frame.

/// The draft read as a lesson and checked on its preset's model.
#[derive(Debug, Clone)]
pub struct Reading {
    /// The draft's TOML as read (or why it has none).
    pub text: Result<String, String>,
    /// Its TOML if the lessons' reader takes it and the model bears it out, else why not.
    pub toml: Result<String, String>,
    /// By step, by claim: `None` if it holds, else why not.
    pub claims: Vec<Vec<Option<String>>>,
    /// The same for each step's options.
    pub options: Vec<Vec<Option<String>>>,
}

impl Reading {
    fn refused(text: Result<String, String>, why: String) -> Self {
        Self {
            text,
            toml: Err(why),
            claims: Vec::new(),
            options: Vec::new(),
        }
    }

    /// Reads the draft's TOML `text` again if it changed since this reading (true then).
    pub fn update(kept: &mut Option<Self>, text: Result<String, String>) -> bool {
        if kept.as_ref().is_some_and(|r| r.text == text) {
            return false;
        }
        *kept = Some(match text {
            Ok(toml) => check_draft(toml),
            Err(e) => Self::refused(Err(e.clone()), e),
        });
        true
    }
}

/// `text` read by the lessons' reader and every claim checked on the preset's model.
fn check_draft(text: String) -> Reading {
    use crate::lessons::{Expect, Lesson, check, problems};
    let read = Lesson::from_toml(&text).and_then(|lesson| {
        let helicopter = crate::presets::named(&lesson.preset)
            .and_then(|preset| preset.helicopter())
            .map_err(|e| e.to_string())?;
        Ok((lesson, helicopter))
    });
    let (lesson, helicopter) = match read {
        Ok(read) => read,
        Err(e) => {
            return Reading::refused(Ok(text), e);
        }
    };
    let verdicts = |step: &crate::lessons::Step, claims: &mut dyn Iterator<Item = &_>| {
        claims
            .map(|claim| match check(&helicopter, &step.set, claim) {
                Ok(checked) if checked.holds => None,
                Ok(checked) => Some(checked.detail),
                Err(e) => Some(e),
            })
            .collect::<Vec<_>>()
    };
    let claims = lesson
        .steps
        .iter()
        .map(|step| verdicts(step, &mut step.claims.iter()))
        .collect();
    let options = lesson
        .steps
        .iter()
        .map(|step| match &step.expect {
            Some(Expect::Choice { options, .. }) => {
                verdicts(step, &mut options.iter().map(|o| &o.claim))
            }
            _ => Vec::new(),
        })
        .collect();
    let found = problems(&lesson, &helicopter, 3);
    Reading {
        text: Ok(text.clone()),
        toml: if found.is_empty() {
            Ok(text)
        } else {
            Err(found.join("; "))
        },
        claims,
        options,
    }
}
