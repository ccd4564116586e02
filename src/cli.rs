//! Command-line interface: parses flags, loads the model, prints a report. Errors go to stderr
//! with exit code 2.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};
use tandem::ranges::{self, MAX_POINTS};
use tandem::report::{self, Format};
use tandem::solver::campbell::{campbell, margins};
use tandem::solver::response::{
    HubForce, HubForces, LoadCase, Method, ResponseSettings, response_curve,
};
use tandem::solver::sweep::{Swept, sweep};
use tandem::solver::synthesis::BendingModes;
use tandem::solver::{self, Parameters, linspace};
use tandem::{Helicopter, presets};

/// Coupled frequencies and mode shapes of tandem helicopters (NACA TN 3849). Without a
/// subcommand it opens the app in a window.
#[derive(Parser)]
#[command(name = "tandem", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Open the window on a link made by "Copy link" (the whole address or the part after
    /// '#'); a link that cannot be used opens the defaults and says why.
    #[arg(long, value_name = "LINK")]
    link: Option<String>,
}

#[derive(Subcommand)]
enum Command {
    /// Elastic natural frequencies (rad/s, Hz, per-rev), modal coefficients, generalized masses
    /// and S/A labels.
    #[command(allow_negative_numbers = true)]
    Modes(ModesArgs),
    /// The paper's reduced matrix A13 (printed as A16 at Omega = 30, A17 at Omega = 0).
    /// With --bending-modes N: the synthesis's M and K(Ω) = K₀ + Ω² K₂ instead (JSON: the
    /// matrices as rows), for another tool to solve.
    #[command(allow_negative_numbers = true)]
    Matrix(ModesArgs),
    /// Response at a fuselage station to a unit harmonic force, over forcing frequencies.
    #[command(allow_negative_numbers = true)]
    Response(ResponseArgs),
    /// Campbell diagram: tracked coupled frequencies against rotor speed, uncoupled curves,
    /// crossings, veerings and nP resonances.
    #[command(allow_negative_numbers = true)]
    Campbell(CampbellArgs),
    /// Natural frequencies against the fuselage frequency (fig. 4) or the Southwell
    /// coefficient (fig. 5) at fixed rotor speed.
    #[command(allow_negative_numbers = true)]
    Sweep(SweepArgs),
    /// Smallest distance of each mode from each nP line over a band around the rotor speed.
    #[command(allow_negative_numbers = true)]
    Margins(MarginsArgs),
    /// A blade's bending modes from its structure (finite elements) at --omega: frequencies,
    /// Southwell coefficients, ordinates at the model's stations.
    #[command(allow_negative_numbers = true)]
    Blade(BladeArgs),
    /// The fuselage's free-free bending modes from its structure, and their ordinates.
    #[command(allow_negative_numbers = true)]
    Fuselage(FuselageArgs),
    /// The coupled frequencies against the number of bending modes per component (1 to
    /// --max-modes), from the structural tables: is one mode per component enough?
    #[command(allow_negative_numbers = true)]
    Convergence(ConvergenceArgs),
}

#[derive(Args)]
struct ModesArgs {
    #[command(flatten)]
    common: Common,
    /// Bending modes per component, from the structural tables (PHYSICS.md §19): the
    /// frequencies with the blades by the Southwell form and exact [default: the model's own
    /// one mode each].
    #[arg(long, value_name = "N|Nf,NF,NR", value_parser = parse_bending_modes)]
    bending_modes: Option<BendingModes>,
}

#[derive(Args)]
struct ConvergenceArgs {
    #[command(flatten)]
    common: Common,
    /// Largest number of bending modes per component.
    #[arg(long, value_name = "N", default_value_t = 4)]
    max_modes: usize,
}

#[derive(Args)]
struct BladeArgs {
    #[command(flatten)]
    common: Common,
    /// Which rotor's blade.
    #[arg(long, value_enum, default_value_t = RotorName::Front)]
    rotor: RotorName,
    /// Bending modes to compute.
    #[arg(long, value_name = "N", default_value_t = 3)]
    modes: usize,
}

#[derive(Args)]
struct FuselageArgs {
    #[command(flatten)]
    common: Common,
    /// Bending modes to compute.
    #[arg(long, value_name = "N", default_value_t = 3)]
    modes: usize,
}

#[derive(Clone, Copy, ValueEnum)]
enum RotorName {
    Front,
    Rear,
}

/// Most component modes asked for at once.
const MAX_COMPONENT_MODES: usize = 20;

/// `--bending-modes`: N for every component, or N_f,N_F,N_R (fuselage, front, rear).
fn parse_bending_modes(text: &str) -> Result<BendingModes, String> {
    let counts = text
        .split(',')
        .map(|n| n.trim().parse::<usize>().map_err(|e| format!("{n:?}: {e}")))
        .collect::<Result<Vec<_>, _>>()?;
    let modes = match counts.as_slice() {
        [n] => BendingModes::all(*n),
        [fuselage, front, rear] => BendingModes {
            fuselage: *fuselage,
            front: *front,
            rear: *rear,
        },
        _ => return Err("one count (every component) or three (fuselage,front,rear)".into()),
    };
    modes
        .validate(MAX_COMPONENT_MODES)
        .map_err(|e| e.to_string())?;
    Ok(modes)
}

fn check_mode_count(modes: usize) -> Result<(), String> {
    if (1..=MAX_COMPONENT_MODES).contains(&modes) {
        Ok(())
    } else {
        Err(format!(
            "--modes: must be within [1, {MAX_COMPONENT_MODES}], got {modes}"
        ))
    }
}

#[derive(Args)]
struct Range {
    /// First value.
    #[arg(long, value_name = "W0")]
    from: Option<f64>,
    /// Last value (inclusive).
    #[arg(long, value_name = "W1")]
    to: Option<f64>,
    /// Number of equally spaced values from --from to --to.
    #[arg(long, value_name = "N")]
    points: Option<usize>,
}

impl Range {
    /// The values, with defaults for what was not given.
    fn values(&self, default: (f64, f64, usize)) -> Result<Vec<f64>, String> {
        let from = self.from.unwrap_or(default.0);
        let to = self.to.unwrap_or(default.1);
        let points = self.points.unwrap_or(default.2);
        if !from.is_finite() || !to.is_finite() || from > to {
            return Err(format!(
                "--from/--to: need finite values with --from <= --to, got {from} and {to}"
            ));
        }
        if !(1..=MAX_POINTS).contains(&points) {
            return Err(format!(
                "--points: must be within [1, {MAX_POINTS}], got {points}"
            ));
        }
        Ok(linspace(from, to, points))
    }
}

#[derive(Args)]
struct ResponseArgs {
    #[command(flatten)]
    common: Common,
    /// Load case: I front hub, II rear hub, III half at each in phase, IV half at each
    /// opposite, V a force at each hub with its own amplitude and phase (--front-force,
    /// --rear-force).
    #[arg(long, value_parser = parse_case)]
    case: LoadCase,
    /// Case V: the front hub's force, amplitude[@phase in degrees] [default: 0.5@0].
    #[arg(long, value_name = "A[@DEG]", value_parser = parse_hub_force)]
    front_force: Option<HubForce>,
    /// Case V: the rear hub's force, amplitude[@phase in degrees] [default: 0.5@-90].
    #[arg(long, value_name = "A[@DEG]", value_parser = parse_hub_force)]
    rear_force: Option<HubForce>,
    /// Structural damping g_h.
    #[arg(long, value_name = "G", default_value_t = solver::PAPER_STRUCTURAL_DAMPING)]
    damping: f64,
    /// Response station s/l (0 = front hub, the paper's cockpit).
    #[arg(long, value_name = "S", default_value_t = 0.0)]
    station: f64,
    /// paper: elastic modes only (eqs. 22-28); full: with the rigid-body motion.
    #[arg(long, value_parser = parse_method, default_value = "paper")]
    method: Method,
    /// Forcing frequencies, rad/s (--from, --to and --points are required).
    #[command(flatten)]
    range: Range,
    /// Bending modes per component from the structural tables, the blades recomputed at
    /// --omega: the response by the direct solve of that synthesis (rigid-body motion included).
    #[arg(long, value_name = "N|Nf,NF,NR", value_parser = parse_bending_modes)]
    bending_modes: Option<BendingModes>,
}

impl ResponseArgs {
    /// Case V's forces: the defaults where not given; refused with another case.
    fn hub_forces(&self) -> Result<HubForces, String> {
        if self.case != LoadCase::V && (self.front_force, self.rear_force) != (None, None) {
            return Err("--front-force and --rear-force need --case V".into());
        }
        let default = HubForces::DEFAULT;
        let hub_forces = HubForces {
            front: self.front_force.unwrap_or(default.front),
            rear: self.rear_force.unwrap_or(default.rear),
        };
        hub_forces.validate().map_err(|e| {
            let flag = if e.field.contains("front") {
                "--front-force"
            } else {
                "--rear-force"
            };
            format!("{flag}: {}", e.message)
        })?;
        Ok(hub_forces)
    }
}

#[derive(Args)]
struct CampbellArgs {
    #[command(flatten)]
    common: Common,
    /// Bending modes per component from the structural tables: each coupled frequency
    /// (sorted, not tracked) with the blades by the Southwell form and exact.
    #[arg(long, value_name = "N|Nf,NF,NR", value_parser = parse_bending_modes)]
    bending_modes: Option<BendingModes>,
    /// Rotor speeds, rad/s [default: --from 0 --to 40 --points 401].
    #[command(flatten)]
    range: Range,
}

#[derive(Args)]
struct SweepArgs {
    /// The swept quantity.
    #[arg(value_enum)]
    parameter: SweptName,
    #[command(flatten)]
    common: Common,
    /// Swept values [default: fuselage-frequency 40..160, southwell 0..12, 61 points].
    #[command(flatten)]
    range: Range,
    /// Bending modes per component from the structural tables (Southwell form): the swept
    /// value is the first fuselage mode's frequency or the blades' first-mode K.
    #[arg(long, value_name = "N|Nf,NF,NR", value_parser = parse_bending_modes)]
    bending_modes: Option<BendingModes>,
}

#[derive(Args)]
struct MarginsArgs {
    #[command(flatten)]
    common: Common,
    /// Half-width of the operating band around --omega, percent.
    #[arg(long, value_name = "PERCENT", default_value_t = 100.0 * ranges::MARGIN_BAND)]
    band: f64,
    /// Rotor speeds sampled across the band.
    #[arg(long, value_name = "N", default_value_t = ranges::MARGIN_POINTS)]
    points: usize,
}

/// The N-mode synthesis at --omega: each coupled frequency by the Southwell form and exact.
fn synthesis_modes(common: &Common, n: BendingModes) -> Result<String, String> {
    let (helicopter, parameters) = common.load()?;
    let omega = parameters.rotor_speed;
    let [southwell, exact] = solver::synthesis::southwell_and_exact(&helicopter, n, omega)
        .map_err(|e| format!("--bending-modes: {e}"))?;
    let rows: Vec<(f64, Vec<f64>)> = southwell
        .iter()
        .zip(&exact)
        .enumerate()
        .map(|(i, (s, x))| ((i + 1) as f64, vec![*s, *x, 100.0 * (s / x - 1.0)]))
        .collect();
    let header = [
        "mode",
        "southwell_rad_s",
        "exact_rad_s",
        "southwell_error_percent",
    ];
    let title = format!(
        "{n} bending mode(s) per component from the structural tables, {} coordinates, \
         Omega = {omega} rad/s; blades by the Southwell form and recomputed at Omega (exact)",
        solver::Layout::from(n).count()
    );
    Ok(report::frequency_table(
        &title,
        &header.map(str::to_owned),
        &rows,
        common.format.into(),
    ))
}

/// The synthesis's M, K₀ and K₂ (K(Ω) = K₀ + Ω² K₂) with N modes per component from the
/// structure, the blades by the Southwell form.
fn synthesis_matrices(common: &Common, n: BendingModes) -> Result<String, String> {
    use solver::synthesis::{BladeModeSource, ComponentModes, matrices};
    let (helicopter, _) = common.load()?;
    let modes =
        ComponentModes::from_structure_each(&helicopter, n, BladeModeSource::Southwell, 0.0)
            .map_err(|e| format!("--bending-modes: {e}"))?;
    let (mass, at_rest) = matrices(&helicopter, &modes, 0.0);
    let (_, at_one) = matrices(&helicopter, &modes, 1.0);
    let rows = |m: &nalgebra::DMatrix<f64>| -> Vec<Vec<f64>> {
        m.row_iter().map(|r| r.iter().copied().collect()).collect()
    };
    let document = serde_json::json!({
        "bending_modes": n,
        "coordinates": modes.layout().count(),
        "mass": rows(&mass),
        "stiffness_at_rest": rows(&at_rest),
        "stiffness_per_omega_squared": rows(&(at_one - &at_rest)),
    });
    serde_json::to_string_pretty(&document).map_err(|e| e.to_string())
}

/// The response by the direct solve of the N-mode synthesis, the blades exact at --omega.
fn synthesis_response(
    args: &ResponseArgs,
    helicopter: &Helicopter,
    parameters: &Parameters,
    frequencies: &[f64],
    n: BendingModes,
) -> Result<String, String> {
    use solver::synthesis::{BladeModeSource, ComponentModes, Synthesis};
    let omega = parameters.rotor_speed;
    let synthesis =
        ComponentModes::from_structure_each(helicopter, n, BladeModeSource::Exact, omega)
            .and_then(|modes| Synthesis::new(helicopter, &modes))
            .map_err(|e| format!("--bending-modes: {e}"))?;
    let settings = ResponseSettings {
        case: args.case,
        hub_forces: args.hub_forces()?,
        station: args.station,
        method: Method::Full,
    };
    let rows = frequencies
        .iter()
        .map(|&w| {
            let p = synthesis
                .response(&settings, omega, parameters.structural_damping, w)
                .map_err(|e| format!("--bending-modes: {e}"))?;
            Ok((w, vec![p.in_phase, p.out_of_phase, p.amplitude]))
        })
        .collect::<Result<Vec<_>, String>>()?;
    let header = ["frequency", "in_phase", "out_of_phase", "amplitude"].map(str::to_owned);
    let title = format!(
        "Response at s/l = {} to {}, {n} bending mode(s) per component from the structural \
         tables (blades recomputed at Omega = {omega} rad/s), direct solve, g = {}; in/lb",
        settings.station,
        settings.case_label(),
        parameters.structural_damping
    );
    Ok(report::frequency_table(
        &title,
        &header,
        &rows,
        args.common.format.into(),
    ))
}

/// Figs. 4 and 5 with N modes per component: the first fuselage mode's frequency or the
/// blades' first-mode K swept, the coupled frequencies (ascending, the lowest six).
fn synthesis_sweep(args: &SweepArgs, n: BendingModes) -> Result<String, String> {
    use solver::synthesis::{BladeModeSource, ComponentModes};
    let (helicopter, parameters) = args.common.load()?;
    let omega = parameters.rotor_speed;
    let base =
        ComponentModes::from_structure_each(&helicopter, n, BladeModeSource::Southwell, omega)
            .map_err(|e| format!("--bending-modes: {e}"))?;
    let (name, (from, to)) = match args.parameter {
        SweptName::FuselageFrequency => ("fuselage_frequency", ranges::FUSELAGE_BENDING_FREQUENCY),
        SweptName::Southwell => ("southwell", ranges::SOUTHWELL),
    };
    let values = args.range.values((from, to, ranges::TREND_POINTS))?;
    let swept = match args.parameter {
        SweptName::FuselageFrequency => Swept::FuselageFrequency,
        SweptName::Southwell => Swept::Southwell,
    };
    let shown = 6;
    let rows = solver::synthesis::sweep_first_modes(&helicopter, &base, swept, &values, omega)
        .map_err(|e| format!("--bending-modes: {e}"))?
        .into_iter()
        .zip(values)
        .map(|(f, value)| {
            let lowest = (0..shown).map(|i| f.get(i).copied().unwrap_or(f64::NAN));
            (value, lowest.collect())
        })
        .collect::<Vec<_>>();
    let header: Vec<String> = std::iter::once(name.to_owned())
        .chain((1..=shown).map(|i| format!("mode{i}_rad_s")))
        .collect();
    let title = format!(
        "Coupled frequencies against {name} (the first mode's), {n} bending mode(s) per \
         component from the structural tables, Omega = {omega} rad/s"
    );
    Ok(report::frequency_table(
        &title,
        &header,
        &rows,
        args.common.format.into(),
    ))
}

/// The coupled frequencies against rotor speed with N modes per component, both ways.
fn synthesis_campbell(common: &Common, range: &Range, n: BendingModes) -> Result<String, String> {
    let (helicopter, _) = common.load()?;
    let (from, to) = ranges::ROTOR_SPEED;
    let speeds = range.values((from, to, 41))?;
    let shown = 6;
    let mut rows = Vec::with_capacity(speeds.len());
    for omega in speeds {
        let [southwell, exact] = solver::synthesis::southwell_and_exact(&helicopter, n, omega)
            .map_err(|e| format!("--bending-modes: {e}"))?;
        let pick = |v: &[f64]| {
            (0..shown)
                .map(|i| v.get(i).copied().unwrap_or(f64::NAN))
                .collect()
        };
        let mut values: Vec<f64> = pick(&southwell);
        values.extend(pick(&exact) as Vec<f64>);
        rows.push((omega, values));
    }
    let header: Vec<String> = std::iter::once("omega".to_owned())
        .chain((1..=shown).map(|i| format!("southwell{i}")))
        .chain((1..=shown).map(|i| format!("exact{i}")))
        .collect();
    let title = format!(
        "Coupled frequencies (rad/s, ascending; the lowest {shown}) against rotor speed, {n} \
         bending mode(s) per component: blades by the Southwell form and exact"
    );
    Ok(report::frequency_table(
        &title,
        &header,
        &rows,
        common.format.into(),
    ))
}

/// The coupled frequencies (Southwell form) for 1 to --max-modes modes per component.
fn convergence(args: &ConvergenceArgs) -> Result<String, String> {
    check_mode_count(args.max_modes).map_err(|e| e.replace("--modes", "--max-modes"))?;
    let (helicopter, parameters) = args.common.load()?;
    let omega = parameters.rotor_speed;
    let shown = 6;
    let mut rows = Vec::new();
    for n in 1..=args.max_modes {
        let modes = solver::synthesis::ComponentModes::from_structure(
            &helicopter,
            n,
            solver::synthesis::BladeModeSource::Southwell,
            omega,
        )
        .map_err(|e| format!("convergence: {e}"))?;
        let f = solver::synthesis::frequencies(&helicopter, &modes, omega)
            .map_err(|e| e.to_string())?;
        rows.push((
            n as f64,
            (0..shown)
                .map(|i| f.get(i).copied().unwrap_or(f64::NAN))
                .collect(),
        ));
    }
    let header: Vec<String> = std::iter::once("modes_per_component".to_owned())
        .chain((1..=shown).map(|i| format!("mode{i}_rad_s")))
        .collect();
    let title = format!(
        "Coupled frequencies against the bending modes per component (from the structural \
         tables, Southwell form), Omega = {omega} rad/s"
    );
    Ok(report::frequency_table(
        &title,
        &header,
        &rows,
        args.common.format.into(),
    ))
}

fn blade(args: &BladeArgs) -> Result<String, String> {
    check_mode_count(args.modes)?;
    let (helicopter, parameters) = args.common.load()?;
    let (name, rotor) = match args.rotor {
        RotorName::Front => ("front", &helicopter.model.rotor.front),
        RotorName::Rear => ("rear", &helicopter.model.rotor.rear),
    };
    let modes = solver::structure::blade_modes(rotor, parameters.rotor_speed, args.modes)
        .map_err(|e| format!("rotor.{name}: {e}"))?;
    let stations: Vec<f64> = rotor.stations.iter().map(|s| s.r).collect();
    Ok(report::blade_report(
        name,
        &modes,
        &stations,
        args.common.format.into(),
    ))
}

fn fuselage(args: &FuselageArgs) -> Result<String, String> {
    check_mode_count(args.modes)?;
    let (helicopter, _) = args.common.load()?;
    let fuselage = &helicopter.model.fuselage;
    let modes =
        solver::structure::fuselage_modes(fuselage, helicopter.fuselage.hub_distance, args.modes)
            .map_err(|e| format!("fuselage: {e}"))?;
    let stations: Vec<f64> = fuselage.stations.iter().map(|s| s.s_over_l).collect();
    Ok(report::fuselage_report(
        &modes,
        &stations,
        args.common.format.into(),
    ))
}

fn parse_case(text: &str) -> Result<LoadCase, String> {
    LoadCase::ALL
        .into_iter()
        .find(|c| c.name().eq_ignore_ascii_case(text))
        .ok_or_else(|| format!("invalid value '{text}': use I, II, III, IV or V"))
}

/// "0.5" or "0.5@-90": amplitude and phase in degrees.
fn parse_hub_force(text: &str) -> Result<HubForce, String> {
    let (amplitude, phase) = text.split_once('@').unwrap_or((text, "0"));
    let number = |what: &str, t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| format!("invalid {what} '{t}': write amplitude[@phase], e.g. 0.5@60"))
    };
    Ok(HubForce::new(
        number("amplitude", amplitude)?,
        number("phase", phase)?,
    ))
}

fn parse_method(text: &str) -> Result<Method, String> {
    match text {
        "paper" => Ok(Method::Paper),
        "full" => Ok(Method::Full),
        _ => Err(format!("invalid value '{text}': use paper or full")),
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum SweptName {
    FuselageFrequency,
    Southwell,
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
        let (source, text) = if let Some(path) = &self.config {
            (
                path.display().to_string(),
                std::fs::read_to_string(path)
                    .map_err(|e| format!("cannot read {}: {e}", path.display()))?,
            )
        } else {
            let preset = match self.preset {
                PresetName::Tn3849 => presets::TN3849,
                PresetName::Tn3849Authors => presets::TN3849_AUTHORS,
            };
            (format!("preset {}", preset.name), preset.toml.to_owned())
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
            .map_err(|e| format!("{} (from the command line)", flag_name(&e)))?;
        Ok((helicopter, parameters))
    }
}

/// Names a parameter error by the flag that set it.
fn flag_name(error: &tandem::FieldError) -> String {
    let flag = match error.field.as_str() {
        "rotor_speed" => "--omega",
        "fuselage_bending_frequency" => "--fuselage-frequency",
        "southwell_front" | "southwell_rear" => "--southwell",
        other => other,
    };
    format!("{flag}: {}", error.message)
}

fn run(command: &Command) -> Result<String, String> {
    let fail = |e: solver::SolveError| e.to_string();
    match command {
        Command::Modes(ModesArgs {
            common,
            bending_modes: Some(n),
        }) => synthesis_modes(common, *n),
        Command::Convergence(args) => convergence(args),
        Command::Modes(ModesArgs { common, .. }) => {
            let (helicopter, parameters) = common.load()?;
            let modes = solver::solve(&helicopter, &parameters).map_err(fail)?;
            Ok(report::modes_report(
                &helicopter.model.title,
                &modes,
                common.format.into(),
            ))
        }
        Command::Matrix(ModesArgs {
            common,
            bending_modes: Some(n),
        }) => synthesis_matrices(common, *n),
        Command::Matrix(ModesArgs { common, .. }) => {
            let (helicopter, parameters) = common.load()?;
            let matrix = solver::reduced_matrix(&helicopter, &parameters).map_err(fail)?;
            Ok(report::matrix_report(
                parameters.rotor_speed,
                &matrix,
                common.format.into(),
            ))
        }
        Command::Response(args) => {
            let (helicopter, parameters) = args.common.load()?;
            let parameters = Parameters {
                structural_damping: args.damping,
                ..parameters
            };
            parameters
                .validate()
                .map_err(|e| format!("--damping: {}", e.message))?;
            let (Some(_), Some(_), Some(_)) = (args.range.from, args.range.to, args.range.points)
            else {
                return Err("response needs --from, --to and --points".into());
            };
            let frequencies = args.range.values((0.0, 0.0, 1))?;
            if let Some(n) = args.bending_modes {
                return synthesis_response(args, &helicopter, &parameters, &frequencies, n);
            }
            let modes = solver::solve(&helicopter, &parameters).map_err(fail)?;
            let hub_forces = args.hub_forces()?;
            let settings = ResponseSettings {
                case: args.case,
                hub_forces,
                station: args.station,
                method: args.method,
            };
            let curve =
                response_curve(&helicopter, &modes, &settings, &frequencies).map_err(fail)?;
            Ok(report::response_report(
                parameters.rotor_speed,
                &curve,
                args.common.format.into(),
            ))
        }
        Command::Campbell(CampbellArgs {
            common,
            range,
            bending_modes: Some(n),
        }) => synthesis_campbell(common, range, *n),
        Command::Campbell(args) => {
            let (helicopter, parameters) = args.common.load()?;
            let (from, to) = ranges::ROTOR_SPEED;
            let speeds = args.range.values((from, to, ranges::CAMPBELL_POINTS))?;
            let fan = campbell(&helicopter, &parameters, &speeds).map_err(fail)?;
            Ok(report::campbell_report(&fan, args.common.format.into()))
        }
        Command::Sweep(
            args @ SweepArgs {
                bending_modes: Some(n),
                ..
            },
        ) => synthesis_sweep(args, *n),
        Command::Sweep(args) => sweep_command(args),
        Command::Blade(args) => blade(args),
        Command::Fuselage(args) => fuselage(args),
        Command::Margins(args) => margins_command(args),
    }
}

fn sweep_command(args: &SweepArgs) -> Result<String, String> {
    let (helicopter, parameters) = args.common.load()?;
    let (swept, (from, to)) = match args.parameter {
        SweptName::FuselageFrequency => {
            (Swept::FuselageFrequency, ranges::FUSELAGE_BENDING_FREQUENCY)
        }
        SweptName::Southwell => (Swept::Southwell, ranges::SOUTHWELL),
    };
    let values = args.range.values((from, to, ranges::TREND_POINTS))?;
    let trend = sweep(&helicopter, &parameters, swept, &values).map_err(|e| e.to_string())?;
    Ok(report::sweep_report(
        swept.name(),
        parameters.rotor_speed,
        &trend,
        args.common.format.into(),
    ))
}

fn margins_command(args: &MarginsArgs) -> Result<String, String> {
    let (helicopter, parameters) = args.common.load()?;
    let half = args.band / 100.0;
    if !(half.is_finite() && half > 0.0 && half < 1.0) {
        return Err(format!(
            "--band: must be within (0, 100) percent, got {}",
            args.band
        ));
    }
    if !(2..=MAX_POINTS).contains(&args.points) {
        return Err(format!(
            "--points: must be within [2, {MAX_POINTS}], got {}",
            args.points
        ));
    }
    let omega = parameters.rotor_speed;
    let band = (omega * (1.0 - half), omega * (1.0 + half));
    let report = margins(&helicopter, &parameters, band, args.points)
        .map_err(|e| format!("{e} (margins need --omega > 0)"))?;
    Ok(report::margins_report(&report, args.common.format.into()))
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let Some(command) = &cli.command else {
        return match open_window(cli.link.as_deref()) {
            Ok(()) => ExitCode::SUCCESS,
            Err(message) => {
                eprintln!("error: {message}");
                ExitCode::from(2)
            }
        };
    };
    match run(command) {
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

/// The app in a native window: on `link` if given, else with the state it had when it was last
/// closed.
#[cfg(feature = "app")]
fn open_window(link: Option<&str>) -> Result<(), String> {
    let fragment = link.map(|l| l.split_once('#').map_or(l, |(_, f)| f).to_owned());
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 800.0])
            .with_title("Tandem — NACA TN 3849"),
        ..Default::default()
    };
    eframe::run_native(
        "Tandem",
        options,
        Box::new(|cc| {
            tandem::app::install_fonts(&cc.egui_ctx);
            let saved = cc
                .storage
                .and_then(|s| s.get_string(tandem::app::session::STORAGE_KEY));
            Ok(Box::new(tandem::app::TandemApp::restore(
                fragment.as_deref(),
                saved.as_deref(),
            )?))
        }),
    )
    .map_err(|e| e.to_string())
}

/// Built without the app (`--no-default-features`): the CLI alone.
#[cfg(not(feature = "app"))]
fn open_window(_link: Option<&str>) -> Result<(), String> {
    Err(
        "this tandem was built without the app (feature \"app\"); give a subcommand, see --help"
            .into(),
    )
}
