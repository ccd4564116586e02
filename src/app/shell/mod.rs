//! What surrounds the panels: cutting the screen into cells ([`layout`]), the look
//! ([`style`]), the messages ([`notices`]) and the text readout
//! ([`readout`]).

pub mod layout;
pub(crate) mod notices;
pub(crate) mod readout;
pub(crate) mod style;
