//! What surrounds the panels: cutting the screen into cells ([`layout`]), the look
//! ([`style`]), the messages ([`notices`]) and the text readout ([`readout`]); and [`Shell`],
//! the chrome's own state.

pub mod layout;
pub(crate) mod notices;
pub(crate) mod readout;
pub(crate) mod style;

/// The chrome's state: nothing the analysis depends on, nothing saved.
#[derive(Default)]
pub struct Shell {
    /// The messages for the user (a refused link, an import, a saved file).
    pub notices: notices::Notices,
    /// The last link made with "Copy link", shown for copying by hand.
    pub link: Option<String>,
    /// The list of keys is shown.
    pub keys_open: bool,
    /// The zoom factor last set on the context (None before the first frame).
    pub applied_zoom: Option<f32>,
}
