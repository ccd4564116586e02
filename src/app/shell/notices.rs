//! The messages the app shows the user: what was imported, refused, exported or not saved.
//! Each is kept, in the order it came, until the user dismisses it or it has been shown for
//! [`SHOWN_SECONDS`]; a new one never replaces another.

/// How long a message stays once shown, seconds.
pub const SHOWN_SECONDS: f64 = 30.0;

/// One message.
#[derive(Debug, Clone, PartialEq)]
pub struct Notice {
    /// Names it for dismissing.
    pub id: u64,
    pub text: String,
    /// When it was first shown (the frame's time, seconds); none before that.
    shown_at: Option<f64>,
}

/// The messages shown, oldest first.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Notices {
    shown: Vec<Notice>,
    next_id: u64,
}

impl Notices {
    /// Adds a message; one equal to the newest shown again restarts its time instead.
    pub fn push(&mut self, text: impl Into<String>) {
        let text = text.into();
        if let Some(last) = self.shown.last_mut()
            && last.text == text
        {
            last.shown_at = None;
            return;
        }
        self.shown.push(Notice {
            id: self.next_id,
            text,
            shown_at: None,
        });
        self.next_id += 1;
    }

    /// Removes the message `id` (the user's "OK").
    pub fn dismiss(&mut self, id: u64) {
        self.shown.retain(|n| n.id != id);
    }

    /// At the frame's time `now`, seconds: starts the time of messages shown for the first
    /// time, drops those shown long enough, and says in how many seconds the next one goes.
    pub fn expire(&mut self, now: f64) -> Option<f64> {
        for notice in &mut self.shown {
            notice.shown_at.get_or_insert(now);
        }
        self.shown
            .retain(|n| n.shown_at.is_some_and(|t| now - t < SHOWN_SECONDS));
        self.shown
            .iter()
            .filter_map(|n| n.shown_at)
            .map(|t| SHOWN_SECONDS - (now - t))
            .reduce(f64::min)
    }

    /// The messages, oldest first.
    pub fn all(&self) -> &[Notice] {
        &self.shown
    }

    /// The newest message.
    pub fn latest(&self) -> Option<&str> {
        self.shown.last().map(|n| n.text.as_str())
    }

    /// All of them, one a line (the page's `#notice`).
    pub fn text(&self) -> String {
        let texts: Vec<&str> = self.shown.iter().map(|n| n.text.as_str()).collect();
        texts.join("\n")
    }
}
