//! What surrounds the panels: cutting the screen into cells ([`layout`]), the look
//! ([`style`]), the messages ([`notices`]), the keyboard ([`keys`]) and the text readout
//! ([`readout`]).

pub mod keys;
pub mod layout;
pub(crate) mod notices;
pub(crate) mod readout;
pub(crate) mod style;
