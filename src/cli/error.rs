//! The CLI's one error type: what went wrong, named by the flag or file that caused it. Each
//! error is made where it is found and printed once, by `main`.

use std::fmt;

use tandem::FieldError;
use tandem::solver::SolveError;

/// Why a command printed nothing (exit code 2).
#[derive(Debug)]
pub enum CliError {
    /// A flag's value is unusable.
    Flag { flag: String, message: String },
    /// The model file cannot be read or is not a valid model.
    Model { source: String, message: String },
    /// The solver refused; `flag` is the flag whose value it refused, where one did.
    Solve {
        flag: Option<&'static str>,
        error: SolveError,
    },
    /// The native window could not open.
    Window(String),
}

impl CliError {
    /// A flag's value refused with `message`.
    pub fn flag(flag: &str, message: impl Into<String>) -> Self {
        Self::Flag {
            flag: flag.to_owned(),
            message: message.into(),
        }
    }

    /// A parameter refused by its own validation, named by the flag that set it.
    pub fn parameter(error: &FieldError) -> Self {
        let flag = match error.field.as_str() {
            "rotor_speed" => "--omega",
            "fuselage_bending_frequency" => "--fuselage-frequency",
            "southwell_front" | "southwell_rear" => "--southwell",
            "structural_damping" => "--damping",
            other => other,
        };
        Self::flag(flag, error.message.clone())
    }

    /// What the solver refused, named by the flag (or the model's part) it concerns.
    pub fn solve_for(flag: &'static str) -> impl Fn(SolveError) -> Self {
        move |error| Self::Solve {
            flag: Some(flag),
            error,
        }
    }

    /// What `--bending-modes`' synthesis refused.
    pub fn bending_modes(error: SolveError) -> Self {
        Self::solve_for("--bending-modes")(error)
    }
}

impl From<SolveError> for CliError {
    fn from(error: SolveError) -> Self {
        Self::Solve { flag: None, error }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Flag { flag, message } => write!(f, "{flag}: {message}"),
            Self::Model { source, message } => write!(f, "{source}:\n{message}"),
            Self::Solve {
                flag: Some(flag),
                error,
            } => write!(f, "{flag}: {error}"),
            Self::Solve { flag: None, error } => write!(f, "{error}"),
            Self::Window(message) => f.write_str(message),
        }
    }
}
