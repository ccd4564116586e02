//! What comes in and goes out: the saved state and the link ([`session`]), where the state is
//! kept ([`persistence`]), what differs between the desktop and the page ([`platform`]), files
//! written ([`export`]) and the design map's workers ([`workers`]).

pub(crate) mod export;
pub mod persistence;
pub mod platform;
pub mod session;
pub mod workers;
