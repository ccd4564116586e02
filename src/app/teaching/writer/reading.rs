//! The draft read by the lessons' own reader and every claim and option checked by the solver
//! on its preset's model, kept until the draft's TOML changes.

use super::Draft;

/// The draft read as a lesson and checked on its preset's model.
#[derive(Debug, Clone)]
pub(super) struct Reading {
    /// Its TOML if the lessons' reader takes it and the model bears it out, else why not.
    pub(super) toml: Result<String, String>,
    /// By step, by claim: `None` if it holds, else why not.
    pub(super) claims: Vec<Vec<Option<String>>>,
    /// The same for each step's options.
    pub(super) options: Vec<Vec<Option<String>>>,
}

impl Reading {
    fn refused(why: String) -> Self {
        Self {
            toml: Err(why),
            claims: Vec::new(),
            options: Vec::new(),
        }
    }
}

/// The draft read and checked. The reading is kept and done again only when the TOML changes
/// (a keystroke, a drag), not at every frame.
pub(super) fn read_draft(ctx: &egui::Context, draft: &Draft) -> Reading {
    let text = match draft.to_toml() {
        Ok(text) => text,
        Err(e) => {
            return Reading::refused(e);
        }
    };
    let id = egui::Id::unique("writer.read");
    let kept: Option<(String, Reading)> = ctx.data(|d| d.get_temp(id));
    match kept {
        Some((kept, reading)) if kept == text => reading,
        _ => {
            let reading = check_draft(text.clone());
            ctx.data_mut(|d| d.insert_temp(id, (text, reading.clone())));
            reading
        }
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
            return Reading::refused(e);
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
        toml: if found.is_empty() {
            Ok(text)
        } else {
            Err(found.join("; "))
        },
        claims,
        options,
    }
}
