//! `tandem map` and `tandem detune` (PHYSICS.md §22): the design map over two parameters, on
//! every core, and the nearest design with a given margin.

use tandem::ranges::MAX_MAP_CELLS_CLI;
use tandem::report::design::{detune_report, map_report};
use tandem::solver::campbell::BandSpeeds;
use tandem::solver::design::{Design, DesignError, DesignParameter, Grid};
use tandem::solver::detune::{Bound, nearest_with_margin};

use super::args::{DetuneArgs, MapArgs};
use super::commands::paper_model_only;
use super::error::CliError;

/// `tandem map`.
pub fn map(args: &MapArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    paper_model_only(
        &helicopter,
        &args.common,
        "the design map is of the paper's eight coordinates",
    )?;
    let settings = args.margin.settings(&helicopter)?;
    let design = Design {
        model: helicopter.model.clone(),
        parameters,
    };
    let grid = Grid::new(design, args.x, args.y, MAX_MAP_CELLS_CLI).map_err(|e| {
        let flag = match e.field.as_str() {
            "x" => "--x",
            "y" => "--y",
            _ => "--x/--y",
        };
        CliError::flag(flag, e.message)
    })?;
    let cells = grid
        .evaluate_all(&helicopter, &settings)
        .map_err(|e| CliError::flag("--x/--y", format!("a design of the map: {e}")))?;
    let format = args.common.format();
    Ok(map_report(
        &grid.x,
        &grid.y,
        &settings.harmonics,
        settings.band,
        &cells,
        format,
    ))
}

/// `NAME` or `NAME:LOW:HIGH`, with today's value for the default bounds.
fn bound(text: &str, design: &Design) -> Result<Bound, CliError> {
    let bad = |message: String| CliError::flag("--vary", message);
    let mut fields = text.split(':');
    let parameter: DesignParameter = fields
        .next()
        .unwrap_or("")
        .parse()
        .map_err(|e: tandem::model::FieldError| bad(e.message))?;
    let rest: Vec<&str> = fields.collect();
    let (low, high) = match rest[..] {
        [] => parameter.default_span(design.value(parameter)),
        [low, high] => {
            let number = |t: &str| {
                t.parse::<f64>().map_err(|_| {
                    let quoted: String = t.chars().take(20).collect();
                    bad(format!(
                        "{}: the bound `{quoted}` is not a number",
                        parameter.name()
                    ))
                })
            };
            (number(low)?, number(high)?)
        }
        _ => {
            return Err(bad(format!(
                "expected NAME or NAME:LOW:HIGH, got `{}`",
                text.chars().take(40).collect::<String>()
            )));
        }
    };
    if !(low < high && parameter.allows(low) && parameter.allows(high)) {
        return Err(bad(format!(
            "{}: the bounds must increase and be values it takes, got {low} to {high}",
            parameter.name()
        )));
    }
    Ok(Bound {
        parameter,
        low,
        high,
    })
}

/// `tandem detune`.
pub fn detune(args: &DetuneArgs) -> Result<String, CliError> {
    let (helicopter, parameters) = args.common.load()?;
    paper_model_only(
        &helicopter,
        &args.common,
        "the detuning is of the paper's eight coordinates",
    )?;
    let settings = args.settings.settings(&helicopter)?;
    let design = Design {
        model: helicopter.model.clone(),
        parameters,
    };
    let bounds = args
        .vary
        .iter()
        .map(|text| bound(text, &design))
        .collect::<Result<Vec<_>, _>>()?;
    let start: Vec<f64> = bounds.iter().map(|b| design.value(b.parameter)).collect();
    let margin = |values: &[f64]| design.margin_with(&helicopter, &bounds, values, &settings);
    let detuned = nearest_with_margin(&start, &bounds, args.margin, margin).map_err(|e| {
        let flag = match &e {
            DesignError::Field(field) if field.field == "margin" => "--margin",
            _ => "--vary",
        };
        CliError::flag(flag, e.to_string())
    })?;
    let omega = parameters.rotor_speed;
    let band = (omega * (1.0 - settings.band), omega * (1.0 + settings.band));
    let per_design = BandSpeeds::new(omega, band, settings.band_points)
        .map_or(settings.band_points, |s| s.speeds.len())
        + 1;
    Ok(detune_report(
        &bounds,
        &start,
        args.margin,
        &detuned,
        detuned.evaluations * per_design,
        args.common.format(),
    ))
}
