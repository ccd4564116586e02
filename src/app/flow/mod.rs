//! How the app's state changes: the actions a panel or a control returns ([`actions`]),
//! carrying them out ([`apply`]), the model being edited and the one solved ([`document`]), and
//! the state itself, what the analysis depends on ([`state`]).

pub mod actions;
pub(crate) mod apply;
pub(crate) mod compute;
pub(crate) mod document;
pub mod map;
pub(crate) mod pins;
pub mod reading;
pub mod state;
