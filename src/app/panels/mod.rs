//! The panels: each draws its plot from the analysis and returns actions. The Campbell
//! diagram, the mode shape (with the helicopter drawn as a [`machine`]), the response, and the
//! lower panel's tabs: trends, tables, structure, the design map.

pub(crate) mod campbell;
pub mod design_map;
pub(crate) mod lower;
pub(crate) mod machine;
pub(crate) mod mode_shape;
pub(crate) mod response;
pub(crate) mod structure;
pub(crate) mod tables;
pub(crate) mod trends;
