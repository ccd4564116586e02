//! One function a subcommand: the model and flags in, the report's text out. With
//! `--bending-modes` a subcommand runs on the N-mode synthesis (`report::synthesis`), else on
//! the paper's model.

use tandem::ranges::{self, MAX_POINTS};
use tandem::report::{self, synthesis};
use tandem::solver::campbell::campbell as campbell_diagram;
use tandem::solver::response::{ResponseSettings, response_curve};
use tandem::solver::sweep::{Swept, sweep as swept};
use tandem::solver::{self, Parameters};

use super::args::{
    BladeArgs, CampbellArgs, ConvergenceArgs, FuselageArgs, MarginsArgs, ModesArgs, ResponseArgs,
    RotorName, SweepArgs, SweptName, check_mode_count,
};
use super::error::CliError;

/// `tandem modes`.
pub fn modes(args: &ModesArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let format = args.common.format();
    if let Some(n) = args.bending_modes {
        return synthesis::modes_table(&helicopter, n, parameters.rotor_speed, format)
            .map_err(CliError::bending_modes);
    }
    let modes = solver::solve(&helicopter, &parameters)?;
    Ok(report::modes_report(
        &helicopter.model.title,
        &modes,
        format,
    ))
}

/// `tandem matrix`.
pub fn matrix(args: &ModesArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    if let Some(n) = args.bending_modes {
        return synthesis::matrices_json(&helicopter, n).map_err(CliError::bending_modes);
    }
    let matrix = solver::reduced_matrix(&helicopter, &parameters)?;
    Ok(report::matrix_report(
        parameters.rotor_speed,
        &matrix,
        args.common.format(),
    ))
}

/// `tandem response`.
pub fn response(args: &ResponseArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let parameters = Parameters {
        structural_damping: args.damping,
        ..parameters
    };
    parameters.validate().map_err(|e| CliError::parameter(&e))?;
    let (Some(_), Some(_), Some(_)) = (args.range.from, args.range.to, args.range.points) else {
        return Err(CliError::flag(
            "response",
            "needs --from, --to and --points",
        ));
    };
    let frequencies = args.range.values((0.0, 0.0, 1))?;
    let settings = ResponseSettings {
        case: args.case,
        hub_forces: args.hub_forces()?,
        station: args.station,
        method: args.method,
    };
    let format = args.common.format();
    if let Some(n) = args.bending_modes {
        return synthesis::response_table(
            &helicopter,
            n,
            &parameters,
            &settings,
            &frequencies,
            format,
        )
        .map_err(CliError::bending_modes);
    }
    let modes = solver::solve(&helicopter, &parameters)?;
    let curve = response_curve(&helicopter, &modes, &settings, &frequencies)?;
    Ok(report::response_report(
        parameters.rotor_speed,
        &curve,
        format,
    ))
}

/// `tandem campbell`.
pub fn campbell(args: &CampbellArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    let (from, to) = ranges::ROTOR_SPEED;
    let format = args.common.format();
    if let Some(n) = args.bending_modes {
        let speeds = args.range.values((from, to, 41))?;
        if args.exact_blades {
            return synthesis::campbell_table(&helicopter, n, &speeds, format)
                .map_err(CliError::bending_modes);
        }
        let tracked = tandem::solver::synthesis::tracked_campbell(&helicopter, n, &speeds)
            .map_err(CliError::bending_modes)?;
        return Ok(synthesis::tracked_campbell_report(&tracked, format));
    }
    let speeds = args.range.values((from, to, ranges::CAMPBELL_POINTS))?;
    let fan = campbell_diagram(&helicopter, &parameters, &speeds)?;
    Ok(report::campbell_report(&fan, format))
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
    if let Some(n) = args.bending_modes {
        return synthesis::sweep_table(&helicopter, n, parameter, &values, omega, format)
            .map_err(CliError::bending_modes);
    }
    let trend = swept(&helicopter, &parameters, parameter, &values)?;
    Ok(report::sweep_report(
        parameter.name(),
        omega,
        &trend,
        format,
    ))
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
    let report = match args.bending_modes {
        Some(n) => tandem::solver::synthesis::synthesis_margins(
            &helicopter,
            n,
            &parameters,
            band,
            args.points,
        )
        .map_err(CliError::bending_modes)?,
        None => solver::campbell::margins(&helicopter, &parameters, band, args.points)?,
    };
    Ok(report::margins_report(&report, args.common.format()))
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
