//! One function a subcommand: the model and flags in, the report's text out. With
//! `--bending-modes` a subcommand runs on the N-mode synthesis (`report::synthesis`), else on
//! the paper's model.

use tandem::Helicopter;
use tandem::analysis::{Model, forced_motion};
use tandem::ranges::{self, MAX_POINTS};
use tandem::report::json::ModelJson;
use tandem::report::{self, Format, synthesis};
use tandem::solver::campbell::campbell as campbell_diagram;
use tandem::solver::response::response_curve;
use tandem::solver::sweep::{Swept, sweep as swept};
use tandem::solver::synthesis::{self as synthesis_model, BendingModes, ComponentModes, Synthesis};
use tandem::solver::trends::rotor_speed_trends;
use tandem::solver::{self, Layout, Parameters};

use super::args::{
    BladeArgs, CampbellArgs, Common, ConvergenceArgs, ForcedArgs, FuselageArgs, HarmonicArgs,
    Loading, MarginsArgs, MatrixArgs, ModesArgs, ResponseArgs, RotorName, SchemaArgs, SweepArgs,
    SweptName, ThreeModeArgs, check_mode_count,
};
use super::error::CliError;

/// `tandem modes`.
pub fn modes(args: &ModesArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let (format, counts, omega) = (
        args.common.format(),
        args.bending_modes,
        parameters.rotor_speed,
    );
    if let (true, Some(n)) = (args.exact_blades, counts) {
        let model = model_json(&helicopter, counts);
        let report = synthesis::exact_modes_report(&helicopter, model, n, omega, format)
            .map_err(CliError::bending_modes)?;
        return Ok(with_model(&helicopter, counts, format, report));
    }
    if let Some(model) = synthesis_of(&helicopter, &parameters, counts)? {
        let modes = model.modes(omega).map_err(CliError::bending_modes)?;
        let given = counts.is_none().then_some(&parameters);
        let title = &helicopter.model.title;
        let model = model_json(&helicopter, counts);
        let report = synthesis::coupled_modes_report(model, title, &modes, given, format);
        return Ok(with_model(&helicopter, counts, format, report));
    }
    let modes = solver::solve(&helicopter, &parameters)?;
    Ok(report::modes_report(
        &helicopter.model.title,
        &modes,
        format,
    ))
}

/// `tandem matrix`: the paper's A13 of its model, the synthesis's matrices of any other.
pub fn matrix(args: &MatrixArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let (format, counts, omega) = (
        args.common.format(),
        args.bending_modes,
        parameters.rotor_speed,
    );
    if let Some(model) = synthesis_of(&helicopter, &parameters, counts)? {
        let modes = model.component_modes();
        let model = model_json(&helicopter, counts);
        let report = synthesis::matrices_report(&helicopter, model, modes, omega, format);
        return Ok(with_model(&helicopter, counts, format, report));
    }
    let matrix = solver::reduced_matrix(&helicopter, &parameters)?;
    Ok(report::matrix_report(omega, &matrix, format))
}

/// The JSON's description of the model a subcommand runs on (as [`synthesis_of`] chooses it).
fn model_json(helicopter: &Helicopter, counts: Option<BendingModes>) -> ModelJson {
    let layout = Layout {
        absorbers: helicopter.model.absorbers.len(),
        ..counts.map_or(Layout::PAPER, Layout::from)
    };
    ModelJson::new(layout, counts)
}

/// Refuses an absorber where `what` is of the paper's eight coordinates alone, which would
/// leave it out unsaid; names the flag, or the model file's table, that added it.
pub(super) fn paper_model_only(
    helicopter: &Helicopter,
    common: &Common,
    what: &str,
) -> Result<(), CliError> {
    if helicopter.model.absorbers.is_empty() {
        return Ok(());
    }
    let flag = if common.absorber.is_empty() {
        "[[absorber]]"
    } else {
        "--absorber"
    };
    Err(CliError::flag(
        flag,
        format!("{what}, which have no absorbers: remove the absorbers"),
    ))
}

/// `tandem schema`.
pub fn schema(args: &SchemaArgs) -> Result<String, CliError> {
    report::schemas::schema_text(&args.document)
        .ok_or_else(|| CliError::flag("schema", format!("no document {}", args.document)))
}

/// The synthesis a subcommand runs on: the N-mode model of `--bending-modes`, or the given
/// modes with the model's absorbers (PHYSICS.md §21); none for the paper's eight coordinates.
fn synthesis_of(
    helicopter: &Helicopter,
    parameters: &Parameters,
    counts: Option<BendingModes>,
) -> Result<Option<Synthesis>, CliError> {
    match counts {
        Some(n) => synthesis_model::structural_model(helicopter, n)
            .map(Some)
            .map_err(CliError::bending_modes),
        None if helicopter.model.absorbers.is_empty() => Ok(None),
        None => Ok(Some(Synthesis::new(
            helicopter,
            &ComponentModes::given(helicopter, parameters),
        )?)),
    }
}

/// The model's name in a table's first line.
fn model_line(counts: Option<BendingModes>, absorbers: usize) -> String {
    let model = counts.map_or_else(
        || "the given modes".to_owned(),
        |n| {
            format!(
                "{n} bending mode(s) per component from the structural tables (blades by the \
                 Southwell form)"
            )
        },
    );
    let with = match absorbers {
        0 => String::new(),
        1 => " with 1 absorber".to_owned(),
        n => format!(" with {n} absorbers"),
    };
    format!("model: {model}{with}\n")
}

/// `report` with the model's line above it in a table (unless it is the paper's eight
/// coordinates).
fn with_model(
    helicopter: &Helicopter,
    counts: Option<BendingModes>,
    format: Format,
    report: String,
) -> String {
    let absorbers = helicopter.model.absorbers.len();
    if format == Format::Table && (counts.is_some() || absorbers > 0) {
        model_line(counts, absorbers) + &report
    } else {
        report
    }
}

/// The parameters with `loading`'s g_h, validated.
fn loaded(parameters: Parameters, loading: &Loading) -> Result<Parameters, CliError> {
    let parameters = Parameters {
        structural_damping: loading.damping,
        ..parameters
    };
    parameters.validate().map_err(|e| CliError::parameter(&e))?;
    Ok(parameters)
}

/// `tandem response`.
pub fn response(args: &ResponseArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let parameters = loaded(parameters, &args.loading)?;
    let (Some(_), Some(_), Some(_)) = (args.range.from, args.range.to, args.range.points) else {
        return Err(CliError::flag(
            "response",
            "needs --from, --to and --points",
        ));
    };
    let frequencies = args.range.values((0.0, 0.0, 1))?;
    let settings = args.loading.settings()?;
    let (format, counts) = (args.common.format(), args.loading.bending_modes);
    let omega = parameters.rotor_speed;
    let curve = if let Some(model) = synthesis_of(&helicopter, &parameters, counts)? {
        let modes = model.modes(omega).map_err(CliError::bending_modes)?;
        let damping = parameters.structural_damping;
        model
            .response_curve(&modes, &settings, damping, &frequencies)
            .map_err(CliError::bending_modes)?
    } else {
        let modes = solver::solve(&helicopter, &parameters)?;
        response_curve(&helicopter, &modes, &settings, &frequencies)?
    };
    let (quantity, force) = (args.quantity, args.force);
    if !(force.is_finite() && force > 0.0) {
        return Err(CliError::flag(
            "--force",
            format!("must be a positive number of lb, got {force}"),
        ));
    }
    let curve = quantity.curve(&curve, force);
    let unit = format!("{} at {force} lb hub forces", quantity.unit());
    let model = model_json(&helicopter, counts);
    let mut report = report::response_report(model, omega, &curve, &unit, format);
    if let Some(criterion) = args.criterion {
        if !(criterion.is_finite() && criterion > 0.0) {
            return Err(CliError::flag(
                "--criterion",
                format!("must be a positive number, got {criterion}"),
            ));
        }
        if format == Format::Table {
            report.push_str(&report::criterion_text(&curve, criterion, quantity.unit()));
        }
    }
    Ok(with_model(&helicopter, counts, format, report))
}

/// `tandem forced`.
pub fn forced(args: &ForcedArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let parameters = loaded(parameters, &args.loading)?;
    let omega = parameters.rotor_speed;
    let blades = f64::from(helicopter.model.rotor.front.blades);
    let frequency = args.at.unwrap_or(blades * omega);
    let settings = args.loading.settings()?;
    let (format, counts) = (args.common.format(), args.loading.bending_modes);
    let motion = if let Some(synthesis) = synthesis_of(&helicopter, &parameters, counts)? {
        let modes = synthesis.modes(omega).map_err(CliError::bending_modes)?;
        let model = Model::Synthesis {
            synthesis: &synthesis,
            modes: &modes,
            damping: parameters.structural_damping,
        };
        forced_motion(&helicopter, model, &settings, frequency)
    } else {
        let modes = solver::solve(&helicopter, &parameters)?;
        forced_motion(&helicopter, Model::Given(&modes), &settings, frequency)
    }
    .map_err(CliError::solve_for("--at"))?;
    let model = model_json(&helicopter, counts);
    let report = report::forced_report(model, &motion, frequency, omega, format);
    Ok(with_model(&helicopter, counts, format, report))
}

/// `tandem harmonic`.
pub fn harmonic(args: &HarmonicArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let parameters = loaded(parameters, &args.loading)?;
    let (from, to) = ranges::ROTOR_SPEED;
    let speeds = args.range.values((from, to, ranges::TREND_POINTS))?;
    let harmonic = args.harmonic.unwrap_or(helicopter.model.rotor.front.blades);
    let settings = args.loading.settings()?;
    let (format, counts) = (args.common.format(), args.loading.bending_modes);
    let response = match synthesis_of(&helicopter, &parameters, counts)? {
        Some(model) => synthesis_model::harmonic_response(
            &model,
            &settings,
            parameters.structural_damping,
            harmonic,
            &speeds,
        )
        .map_err(CliError::bending_modes)?,
        None => {
            rotor_speed_trends(&helicopter, &parameters, &settings, harmonic, &speeds)
                .map_err(CliError::solve_for("--harmonic"))?
                .harmonic
        }
    };
    Ok(with_model(
        &helicopter,
        counts,
        format,
        report::harmonic_report(model_json(&helicopter, counts), &response, format),
    ))
}

/// `tandem three-mode`.
pub fn three_mode(args: &ThreeModeArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    paper_model_only(
        &helicopter,
        &args.common,
        "three-mode compares the paper's eight coordinates with their three-mode approximation \
         (fig. 6)",
    )?;
    let (from, to) = ranges::ROTOR_SPEED;
    let speeds = args.range.values((from, to, ranges::TREND_POINTS))?;
    let settings = tandem::solver::response::ResponseSettings::PAPER;
    let blades = helicopter.model.rotor.front.blades;
    let trends = rotor_speed_trends(&helicopter, &parameters, &settings, blades, &speeds)?;
    Ok(report::three_mode_report(
        &trends.three_mode,
        args.common.format(),
    ))
}

/// `tandem campbell`.
pub fn campbell(args: &CampbellArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let (from, to) = ranges::ROTOR_SPEED;
    let format = args.common.format();
    let speeds = args.range.values((from, to, ranges::CAMPBELL_POINTS))?;
    let counts = args.bending_modes;
    let model = model_json(&helicopter, counts);
    if let (true, Some(n)) = (args.exact_blades, counts) {
        let report = synthesis::exact_campbell_report(&helicopter, model, n, &speeds, format)
            .map_err(CliError::bending_modes)?;
        return Ok(with_model(&helicopter, counts, format, report));
    }
    let fan = match synthesis_of(&helicopter, &parameters, counts)? {
        Some(model) => synthesis_model::synthesis_campbell(&helicopter, &model, &speeds)
            .map_err(CliError::bending_modes)?,
        None => campbell_diagram(&helicopter, &parameters, &speeds)?,
    };
    let report = report::campbell_report(model, &fan, format);
    Ok(with_model(&helicopter, counts, format, report))
}

/// `tandem sweep`.
pub fn sweep(args: &SweepArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let (parameter, (from, to)) = match args.parameter {
        SweptName::FuselageFrequency => {
            (Swept::FuselageFrequency, ranges::FUSELAGE_BENDING_FREQUENCY)
        }
        SweptName::Southwell => (Swept::Southwell, ranges::SOUTHWELL),
    };
    let values = args.range.values((from, to, ranges::TREND_POINTS))?;
    let (omega, format) = (parameters.rotor_speed, args.common.format());
    let trend = match synthesis_of(&helicopter, &parameters, args.bending_modes)? {
        Some(model) => {
            synthesis_model::synthesis_trend(&helicopter, &model, parameter, &values, omega)
                .map_err(CliError::bending_modes)?
        }
        None => swept(&helicopter, &parameters, parameter, &values)?,
    };
    let model = model_json(&helicopter, args.bending_modes);
    let report = report::sweep_report(model, parameter.name(), omega, &trend, format);
    Ok(with_model(&helicopter, args.bending_modes, format, report))
}

/// `tandem margins`.
pub fn margins(args: &MarginsArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let half = args.band / 100.0;
    if !(half.is_finite() && half > 0.0 && half < 1.0) {
        return Err(CliError::flag(
            "--band",
            format!("must be within (0, 100) percent, got {}", args.band),
        ));
    }
    if !(2..=MAX_POINTS).contains(&args.points) {
        return Err(CliError::flag(
            "--points",
            format!("must be within [2, {MAX_POINTS}], got {}", args.points),
        ));
    }
    let omega = parameters.rotor_speed;
    if omega <= 0.0 {
        return Err(CliError::flag(
            "--omega",
            format!("margins need --omega > 0 (a band around the rotor speed), got {omega}"),
        ));
    }
    let band = (omega * (1.0 - half), omega * (1.0 + half));
    let format = args.common.format();
    let found = match synthesis_of(&helicopter, &parameters, args.bending_modes)? {
        Some(model) => {
            synthesis_model::synthesis_margins(&helicopter, &model, omega, band, args.points)
                .map_err(CliError::bending_modes)?
        }
        None => solver::campbell::margins(&helicopter, &parameters, band, args.points)?,
    };
    let model = model_json(&helicopter, args.bending_modes);
    let report = report::margins_report(model, &found, format);
    Ok(with_model(&helicopter, args.bending_modes, format, report))
}

/// `tandem blade`.
pub fn blade(args: &BladeArgs) -> Result<String, CliError> {
    check_mode_count("--modes", args.modes)?;
    let (helicopter, parameters) = args.common.load()?;
    let (name, rotor, field) = match args.rotor {
        RotorName::Front => ("front", &helicopter.model.rotor.front, "rotor.front"),
        RotorName::Rear => ("rear", &helicopter.model.rotor.rear, "rotor.rear"),
    };
    let modes = solver::structure::blade_modes(rotor, parameters.rotor_speed, args.modes)
        .map_err(CliError::solve_for(field))?;
    let stations: Vec<f64> = rotor.stations.iter().map(|s| s.r).collect();
    Ok(report::blade_report(
        name,
        &modes,
        &stations,
        args.common.format(),
    ))
}

/// `tandem fuselage`.
pub fn fuselage(args: &FuselageArgs) -> Result<String, CliError> {
    check_mode_count("--modes", args.modes)?;
    let (helicopter, _) = args.common.load()?;
    let fuselage = &helicopter.model.fuselage;
    let modes =
        solver::structure::fuselage_modes(fuselage, helicopter.fuselage.hub_distance, args.modes)
            .map_err(CliError::solve_for("fuselage"))?;
    let stations: Vec<f64> = fuselage.stations.iter().map(|s| s.s_over_l).collect();
    Ok(report::fuselage_report(
        &modes,
        &stations,
        args.common.format(),
    ))
}

/// `tandem convergence`.
pub fn convergence(args: &ConvergenceArgs) -> Result<String, CliError> {
    check_mode_count("--max-modes", args.max_modes)?;
    let (helicopter, parameters) = args.common.load()?;
    synthesis::convergence_table(
        &helicopter,
        args.max_modes,
        parameters.rotor_speed,
        args.common.format(),
    )
    .map_err(CliError::solve_for("convergence"))
}
