//! A step as the student reads it: its `{name}` placeholders replaced by the numbers the solver
//! gives, and the student's answer judged against the expectation the solver evaluates.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use super::{Expect, QUOTED_CHARS, Quantity, Step, check, value_of};
use crate::solver::Helicopter;

/// A step's words with its numbers in, and what its answer is judged by.
#[derive(Debug, Clone, PartialEq)]
pub struct Rendered {
    pub text: String,
    pub brief: Option<String>,
    pub look: String,
    pub question: String,
    pub answer: String,
    pub expected: Option<Expected>,
}

/// An expectation evaluated: the number and its tolerance, or the options and the right one.
#[derive(Debug, Clone, PartialEq)]
pub enum Expected {
    Number {
        value: f64,
        unit: String,
        tolerance: f64,
        what: String,
    },
    Choice {
        options: Vec<String>,
        right: usize,
        what: String,
    },
}

/// A student's answer: a number as typed (its unit may follow), or an option's index.
#[derive(Debug, Clone, PartialEq)]
pub enum Answer {
    Number(String),
    Choice(usize),
}

/// Whether an answer is right, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    pub right: bool,
    pub says: String,
}

/// `step` as the student reads it on `helicopter`: every value evaluated, every placeholder
/// filled, the expectation evaluated (a choice must have exactly one option whose claim holds).
pub fn render_step(helicopter: &Helicopter, step: &Step) -> Result<Rendered, String> {
    let mut values = BTreeMap::new();
    for (name, q) in &step.values {
        let v = value_of(helicopter, &step.set, q).map_err(|e| format!("values.{name}: {e}"))?;
        values.insert(name.clone(), v);
    }
    let fill = |field: &str, text: &str| render(text, &values).map_err(|e| format!("{field}: {e}"));
    let expected = match &step.expect {
        None => None,
        Some(Expect::Number {
            value,
            unit,
            tolerance,
            what,
        }) => Some(Expected::Number {
            value: expected_number(helicopter, step, value)?,
            unit: unit.clone(),
            tolerance: *tolerance,
            what: fill("expect.what", what)?,
        }),
        Some(Expect::Choice { options, what }) => {
            let mut right = Vec::new();
            for (k, option) in options.iter().enumerate() {
                let checked = check(helicopter, &step.set, &option.claim)
                    .map_err(|e| format!("expect.options[{k}]: {e}"))?;
                if checked.holds {
                    right.push(k);
                }
            }
            let [right] = right[..] else {
                return Err(format!(
                    "expect.options: exactly one option's claim must hold, {} do",
                    right.len()
                ));
            };
            Some(Expected::Choice {
                options: options.iter().map(|o| o.label.clone()).collect(),
                right,
                what: fill("expect.what", what)?,
            })
        }
    };
    Ok(Rendered {
        text: fill("text", &step.text)?,
        brief: step
            .brief
            .as_deref()
            .map(|b| fill("brief", b))
            .transpose()?,
        look: fill("look", &step.look)?,
        question: fill("question", &step.question)?,
        answer: fill("answer", &step.answer)?,
        expected,
    })
}

fn expected_number(helicopter: &Helicopter, step: &Step, value: &Quantity) -> Result<f64, String> {
    let v = value_of(helicopter, &step.set, value).map_err(|e| format!("expect.value: {e}"))?;
    if v.is_finite() && v != 0.0 {
        Ok(v)
    } else {
        Err(format!(
            "expect.value: a percentage of {v} cannot judge an answer"
        ))
    }
}

/// Each `{name}` (one decimal from 1 up, three significant figures below), `{name:.N}` (N
/// decimals) or `{name:e}` (two significant figures, as 1.5e-4) in `template` replaced by its
/// value; `{{` and `}}` are braces.
pub fn render(template: &str, values: &BTreeMap<String, f64>) -> Result<String, String> {
    let mut out = String::with_capacity(template.len());
    let mut rest = template;
    while let Some(open) = rest.find(['{', '}']) {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        if let Some(tail) = after.strip_prefix(&rest[open..=open]) {
            out.push_str(&rest[open..=open]);
            rest = tail;
            continue;
        }
        if rest[open..].starts_with('}') {
            return Err("a `}` without its `{` (write `}}` for a brace)".into());
        }
        let close = after
            .find('}')
            .ok_or("a `{` without its `}` (write `{{` for a brace)")?;
        let (name, format) = after[..close]
            .split_once(':')
            .unwrap_or((&after[..close], ""));
        let value = values
            .get(name.trim())
            .ok_or_else(|| format!("no value named {}", quote(name)))?;
        out.push_str(&number(*value, format)?);
        rest = &after[close + 1..];
    }
    out.push_str(rest);
    Ok(out)
}

/// Each `{name}` in `template` is among `values`, without evaluating them (a lesson is checked
/// as it is read).
pub(super) fn names_known(
    template: &str,
    values: &BTreeMap<String, Quantity>,
) -> Result<(), String> {
    let zeros: BTreeMap<String, f64> = values.keys().map(|k| (k.clone(), 1.0)).collect();
    render(template, &zeros).map(|_| ())
}

/// `value` printed as a format asks: "" (the default), ".N" or "e".
fn number(value: f64, format: &str) -> Result<String, String> {
    let mut out = String::new();
    match format.trim() {
        "" if value.abs() >= 1.0 => write!(out, "{value:.1}"),
        "" => write!(out, "{}", significant(value, 3)),
        "e" => write!(out, "{value:.1e}"),
        f => match f.strip_prefix('.').and_then(|n| n.parse::<usize>().ok()) {
            Some(n) if n <= 6 => write!(out, "{value:.n$}"),
            _ => return Err(format!("the format {} is not .N (N ≤ 6) or e", quote(f))),
        },
    }
    .map_err(|e| e.to_string())?;
    Ok(out)
}

/// `value` to `digits` significant figures, without an exponent.
fn significant(value: f64, digits: i32) -> String {
    if value == 0.0 || !value.is_finite() {
        return format!("{value}");
    }
    let decimals = (digits - 1 - value.abs().log10().floor() as i32).max(0);
    format!("{value:.0$}", decimals as usize)
}

/// Judges `answer` against `expected`: right or not, and why, with the model's value.
pub fn judge(expected: &Expected, answer: &Answer) -> Verdict {
    match (expected, answer) {
        (
            Expected::Number {
                value,
                unit,
                tolerance,
                what,
            },
            Answer::Number(typed),
        ) => {
            let Some(said) = leading_number(typed) else {
                return Verdict {
                    right: false,
                    says: format!("Type a number (in {unit}); {} is not one.", quote(typed)),
                };
            };
            let off = 100.0 * (said - value).abs() / value.abs();
            let model = format!("{what} {} {unit}", shown(*value));
            if off <= *tolerance {
                Verdict {
                    right: true,
                    says: format!(
                        "Right: {model}; you said {said}, {off:.1} % off (the step allows \
                         {tolerance} %)."
                    ),
                }
            } else {
                Verdict {
                    right: false,
                    says: format!(
                        "Not quite: {model}; you said {said}, {off:.0} % off (the step allows \
                         {tolerance} %)."
                    ),
                }
            }
        }
        (
            Expected::Choice {
                options,
                right,
                what,
            },
            Answer::Choice(chosen),
        ) => {
            let label = |k: usize| options.get(k).map_or("?", String::as_str);
            if chosen == right {
                Verdict {
                    right: true,
                    says: format!("Right: {what} {}.", label(*right)),
                }
            } else {
                Verdict {
                    right: false,
                    says: format!(
                        "Not quite: {what} {}, not {}.",
                        label(*right),
                        label(*chosen)
                    ),
                }
            }
        }
        _ => Verdict {
            right: false,
            says: "This question takes the other kind of answer.".into(),
        },
    }
}

/// A number as a verdict prints it: four significant figures, or an exponent when small.
fn shown(value: f64) -> String {
    if value != 0.0 && value.abs() < 0.01 {
        format!("{value:.2e}")
    } else {
        significant(value, 4)
    }
}

/// The number `typed` starts with ("31.1", "31,1 rad/s", "1.5e-4 in/lb").
fn leading_number(typed: &str) -> Option<f64> {
    let text = typed.trim().replace(',', ".");
    let end = text
        .char_indices()
        .find(|(_, c)| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E')))
        .map_or(text.len(), |(i, _)| i);
    // "2e" or "3-": the longest prefix that is a number.
    (1..=end)
        .rev()
        .find_map(|n| text.get(..n)?.parse::<f64>().ok())
        .filter(|v| v.is_finite())
}

/// `text` quoted, cut to [`QUOTED_CHARS`] characters.
pub fn quote(text: &str) -> String {
    if text.chars().count() > QUOTED_CHARS {
        let cut: String = text.chars().take(QUOTED_CHARS).collect();
        format!("“{cut}…”")
    } else {
        format!("“{text}”")
    }
}

/// A parser's message with each quoted stretch of input (between backticks or double quotes)
/// cut to [`QUOTED_CHARS`] characters, the whole to a few lines.
pub(super) fn quote_within(message: &str) -> String {
    let mut out = String::new();
    let mut inside = None;
    let mut run = 0;
    for c in message.chars() {
        match inside {
            Some(q) if c == q => {
                inside = None;
                out.push(c);
            }
            Some(_) => {
                run += 1;
                if run <= QUOTED_CHARS {
                    out.push(c);
                } else if run == QUOTED_CHARS + 1 {
                    out.push('…');
                }
            }
            None => {
                if c == '`' || c == '"' {
                    inside = Some(c);
                    run = 0;
                }
                out.push(c);
            }
        }
    }
    if out.chars().count() > 400 {
        out = out.chars().take(400).collect::<String>() + "…";
    }
    out
}

/// The numbers typed into `template` rather than printed from a value: every numeral outside
/// its `{name}` placeholders except a harmonic's (3P), a mode's, figure's or step's number
/// ("modes 3, 4 and 5", "figs. 7–12") and a symbol's subscript (ω_f1). A lesson's words say
/// no number the solver does not give (docs/LESSONS.md).
pub fn typed_numbers(template: &str) -> Vec<String> {
    // The placeholders out first, each left as a word.
    let mut words = String::with_capacity(template.len());
    let mut inside = false;
    let mut chars = template.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            // `{{` and `}}` are braces as written, the rest of the words.
            '{' | '}' if !inside && chars.peek() == Some(&c) => {
                chars.next();
                words.push(c);
            }
            '{' => inside = true,
            '}' => {
                inside = false;
                words.push('x');
            }
            _ if !inside => words.push(c),
            _ => {}
        }
    }
    let mut typed = Vec::new();
    let mut rest = words.as_str();
    let mut offset = 0;
    while let Some(start) = rest.find(|c: char| c.is_ascii_digit()) {
        let after = &rest[start..];
        let len = after
            .char_indices()
            .find(|&(k, c)| {
                !(c.is_ascii_digit()
                    || (c == '.' && after[k + 1..].starts_with(|d: char| d.is_ascii_digit())))
            })
            .map_or(after.len(), |(k, _)| k);
        let at = offset + start;
        if !numbered(&words[..at], &words[at + len..]) {
            typed.push(words[at..at + len].to_owned());
        }
        offset = at + len;
        rest = &words[offset..];
    }
    typed
}

/// Whether a numeral between `before` and `after` names something rather than measures it.
fn numbered(before: &str, after: &str) -> bool {
    let harmonic = after.starts_with('P') && !after[1..].starts_with(char::is_alphabetic);
    let subscript = before.ends_with("_f") || before.ends_with('_');
    // A list's earlier numbers and separators ("modes 3, 4 and 5", "figs. 7–12") back to its
    // first.
    let mut head = before;
    while let Some(cut) = [", ", " and ", " or ", "–", "-"]
        .iter()
        .find_map(|sep| head.strip_suffix(sep))
    {
        let trimmed = cut.trim_end_matches(|c: char| c.is_ascii_digit());
        if trimmed.len() == cut.len() {
            break;
        }
        head = trimmed;
    }
    let head = head.to_lowercase();
    let named = ["mode ", "modes ", "fig. ", "figs. ", "step ", "tn "]
        .iter()
        .any(|word| head.ends_with(word));
    harmonic || subscript || named
}
