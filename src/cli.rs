//! Command-line interface: parses flags, loads the model, prints a report. Errors go to stderr
//! with exit code 2.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};
use tandem::report::{self, Format};
use tandem::solver::{self, Parameters};
use tandem::{Helicopter, presets};

/// Coupled frequencies and mode shapes of tandem helicopters (NACA TN 3849).
#[derive(Parser)]
#[command(name = "tandem", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Elastic natural frequencies (rad/s, Hz, per-rev), modal coefficients, generalized masses
    /// and S/A labels.
    #[command(allow_negative_numbers = true)]
    Modes(Common),
    /// The paper's reduced matrix A13 (printed as A16 at Omega = 30, A17 at Omega = 0).
    #[command(allow_negative_numbers = true)]
    Matrix(Common),
}

#[derive(Args)]
struct Common {
    /// Model file (TOML, see docs/MODEL_FORMAT.md); overrides --preset.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Shipped model to use when no --config is given.
    #[arg(long, value_enum, default_value_t = PresetName::Tn3849)]
    preset: PresetName,
    /// Rotor speed Omega, rad/s.
    #[arg(long, value_name = "W", default_value_t = solver::OPERATING_ROTOR_SPEED)]
    omega: f64,
    /// Fuselage bending frequency omega_f1, rad/s [default: the model's].
    #[arg(long, value_name = "W")]
    fuselage_frequency: Option<f64>,
    /// Southwell coefficient K of both rotors' blades [default: the model's].
    #[arg(long, value_name = "K")]
    southwell: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = FormatName::Table)]
    format: FormatName,
}

#[derive(Clone, Copy, ValueEnum)]
enum PresetName {
    /// Table I as printed.
    Tn3849,
    /// Table I with l_cg/l = 0.465, k/l = 0.575.
    Tn3849Authors,
}

#[derive(Clone, Copy, ValueEnum)]
enum FormatName {
    Table,
    Json,
    Csv,
}

impl From<FormatName> for Format {
    fn from(name: FormatName) -> Self {
        match name {
            FormatName::Table => Format::Table,
            FormatName::Json => Format::Json,
            FormatName::Csv => Format::Csv,
        }
    }
}

impl Common {
    fn load(&self) -> Result<(Helicopter, Parameters), String> {
        let (source, text) = match &self.config {
            Some(path) => (
                path.display().to_string(),
                std::fs::read_to_string(path)
                    .map_err(|e| format!("cannot read {}: {e}", path.display()))?,
            ),
            None => {
                let preset = match self.preset {
                    PresetName::Tn3849 => presets::TN3849,
                    PresetName::Tn3849Authors => presets::TN3849_AUTHORS,
                };
                (format!("preset {}", preset.name), preset.toml.to_owned())
            }
        };
        let helicopter = Helicopter::from_toml(&text).map_err(|e| format!("{source}:\n{e}"))?;
        let mut parameters = Parameters::of(&helicopter).with_rotor_speed(self.omega);
        if let Some(w) = self.fuselage_frequency {
            parameters = parameters.with_fuselage_bending_frequency(w);
        }
        if let Some(k) = self.southwell {
            parameters = parameters.with_southwell(k);
        }
        parameters
            .validate()
            .map_err(|e| format!("{} (from the command line)", flag_name(e)))?;
        Ok((helicopter, parameters))
    }
}

/// Names a parameter error by the flag that set it.
fn flag_name(error: tandem::FieldError) -> String {
    let flag = match error.field.as_str() {
        "rotor_speed" => "--omega",
        "fuselage_bending_frequency" => "--fuselage-frequency",
        "southwell_front" | "southwell_rear" => "--southwell",
        other => other,
    };
    format!("{flag}: {}", error.message)
}

fn run(cli: &Cli) -> Result<String, String> {
    match &cli.command {
        Command::Modes(common) => {
            let (helicopter, parameters) = common.load()?;
            let modes = solver::solve(&helicopter, &parameters).map_err(|e| e.to_string())?;
            Ok(report::modes_report(
                &helicopter.model.title,
                &modes,
                common.format.into(),
            ))
        }
        Command::Matrix(common) => {
            let (helicopter, parameters) = common.load()?;
            let matrix =
                solver::reduced_matrix(&helicopter, &parameters).map_err(|e| e.to_string())?;
            Ok(report::matrix_report(
                parameters.rotor_speed,
                &matrix,
                common.format.into(),
            ))
        }
    }
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(&cli) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}
