//! What comes in and goes out: a link's bytes ([`codec`]), where the state is
//! kept ([`persistence`]), what differs between the desktop and the page ([`platform`]), files
//! written ([`export`]) and the design map's workers ([`workers`]).

pub mod codec;
pub(crate) mod export;
pub mod persistence;
pub mod platform;
pub mod workers;
