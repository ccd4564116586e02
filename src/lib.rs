//! Tandem: the coupled vertical vibrations of a tandem helicopter after NACA TN 3849
//! (Brooks & Houbolt, 1956).
//!
//! The library is pure: a model ([`model::ModelFile`], read from TOML) is validated into a
//! [`model::Helicopter`]; [`solver`] turns a helicopter and the slider [`solver::Parameters`]
//! into natural frequencies and modal coefficients; [`report`] formats results as text.
//! Nothing here draws or touches files.

pub mod analysis;
#[cfg(feature = "app")]
pub mod app;
pub mod model;
pub mod presets;
pub mod ranges;
pub mod report;
pub mod solver;
pub mod units;

pub use model::{FieldError, ModelError, ModelFile};
pub use solver::{Coordinate, Helicopter, Modes, Parameters, SolveError};
