//! The panels' own view state, kept in the saved state beside [`crate::app::AppState`]: what each
//! panel shows and how, the narrow screen's panel, the theme, the zoom and the projector view.
//! Nothing the analysis depends on.

use serde::{Deserialize, Serialize};

use crate::app::flow::actions::StateAction;

use crate::app::flow::state::{Panel, Theme};
use crate::app::panels::lower::LowerView;
use crate::app::panels::mode_shape::{AMPLITUDE_RANGE, ModeShapeView};
use crate::app::panels::response::{FORCE_RANGE, ResponseView};
use crate::app::teaching::lesson::{Progress, validate_progress};
use crate::app::teaching::writer::Draft;

/// The zooms a saved state may hold.
pub const ZOOM_RANGE: (f32, f32) = (0.25, 4.0);

/// The panels' own view state: what each shows and how, nothing the analysis depends on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Views {
    pub mode_shape: ModeShapeView,
    pub response: ResponseView,
    pub lower: LowerView,
    /// The panel shown on a narrow screen (a phone, a tablet upright), one at a time.
    pub narrow: Panel,
    /// Light or dark.
    pub theme: Theme,
    /// The user's zoom (egui's, Ctrl + / −), 1 = as designed.
    pub zoom: f32,
    /// The projector view: large type, two big plots, the sliders along the bottom.
    pub presentation: bool,
    /// The two plots of the projector view.
    pub presented: [Panel; 2],
    /// The answers given in each lesson, step by step ("Restart" clears a lesson's).
    #[serde(default)]
    pub lessons: Progress,
    /// The lesson being written ([`crate::app::teaching::writer`]), kept while the writer is
    /// closed.
    #[serde(default)]
    pub writer: Draft,
    /// The writer is shown (beside the plots; not in the projector view).
    #[serde(default)]
    pub writer_open: bool,
}

impl Default for Views {
    fn default() -> Self {
        Self {
            mode_shape: ModeShapeView::default(),
            response: ResponseView::default(),
            lower: LowerView::default(),
            narrow: Panel::default(),
            theme: Theme::default(),
            zoom: 1.0,
            presentation: false,
            presented: [Panel::Campbell, Panel::ModeShape],
            lessons: Progress::new(),
            writer: Draft::default(),
            writer_open: false,
        }
    }
}

impl Views {
    /// Follows the state actions that concern the screen or a panel's view state: a panel's
    /// view state has one writer, the panel, which follows them here as its own controls
    /// change it while it draws.
    pub fn follow(&mut self, action: &StateAction) {
        self.mode_shape.follow(action);
        match action {
            StateAction::TogglePresentation => self.presentation = !self.presentation,
            StateAction::SetTheme(theme) => self.theme = *theme,
            StateAction::ToggleWriter => {
                self.writer_open = !self.writer_open;
                self.writer.picking = false;
            }
            _ => {}
        }
    }

    /// `Err` naming the first value outside its control's range (a saved state or a link
    /// can hold anything).
    pub fn validate(&self) -> Result<(), String> {
        let (low, high) = ZOOM_RANGE;
        if !(low..=high).contains(&self.zoom) {
            return Err(format!(
                "views.zoom: must be within [{low}, {high}], got {}",
                self.zoom
            ));
        }
        let amplitude = self.mode_shape.amplitude;
        let (low, high) = AMPLITUDE_RANGE;
        if !(low..=high).contains(&amplitude) {
            return Err(format!(
                "mode_shape.amplitude: must be within [{low}, {high}], got {amplitude}"
            ));
        }
        let force = self.response.force;
        let (low, high) = FORCE_RANGE;
        if !(low..=high).contains(&force) {
            return Err(format!(
                "response.force: must be within [{low}, {high}] lb, got {force}"
            ));
        }
        validate_progress(&self.lessons)?;
        self.writer.validate()?;
        if let Some(criterion) = self.response.criterion
            && !(criterion.is_finite() && criterion > 0.0)
        {
            return Err(format!(
                "response.criterion: must be a positive number, got {criterion}"
            ));
        }
        Ok(())
    }
}
