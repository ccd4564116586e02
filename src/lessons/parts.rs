//! What a quantity or a claim is made of: a quantity's own settings and parts, the same
//! quantity in another state, names resolved to the step's values, and whether the response's
//! method matters to it.

use std::collections::BTreeMap;

use super::{Claim, Expect, Quantity, Settings, Step, quote};

/// A quantity's own `at`, by reference or by mutable reference as the quantity is given
/// (one list of the kinds that take one, for [`Quantity::at`] and its shift).
macro_rules! own_at {
    ($quantity:expr) => {
        match $quantity {
            Quantity::Frequency { at, .. }
            | Quantity::ThreeMode { at, .. }
            | Quantity::Harmonic { at, .. }
            | Quantity::UncoupledFuselage { at }
            | Quantity::UncoupledBlade { at }
            | Quantity::Response { at, .. }
            | Quantity::Stroke { at, .. }
            | Quantity::Crossing { at, .. }
            | Quantity::Southwell { at }
            | Quantity::Share { at, .. }
            | Quantity::Participation { at, .. }
            | Quantity::RotorSpeed { at }
            | Quantity::AbsorberMass { at }
            | Quantity::AbsorberTuning { at }
            | Quantity::AbsorberDamping { at }
            | Quantity::AbsorberMassShare { at }
            | Quantity::StructuralDamping { at }
            | Quantity::PeakResponse { at, .. } => Some(at),
            Quantity::Value { .. }
            | Quantity::UncoupledEngine
            | Quantity::Ratio { .. }
            | Quantity::PercentApart { .. }
            | Quantity::PercentFrom { .. }
            | Quantity::Slope { .. }
            | Quantity::Named { .. } => None,
        }
    };
}

impl Quantity {
    /// The quantity's own changes to the step's settings, if it takes any.
    pub fn at(&self) -> Option<&Settings> {
        own_at!(self)
    }

    /// The quantity with `extra` over its own settings (and over those of each part of a
    /// ratio, percentage or slope): the same quantity in another state.
    #[must_use]
    pub fn shifted(&self, extra: &Settings) -> Self {
        let mut q = self.clone();
        q.shift(extra);
        q
    }

    fn shift(&mut self, extra: &Settings) {
        match self {
            Self::Ratio { a, b } | Self::PercentApart { a, b } => {
                a.shift(extra);
                b.shift(extra);
            }
            Self::PercentFrom { a, reference } => {
                a.shift(extra);
                reference.shift(extra);
            }
            Self::Slope { of, .. } => of.shift(extra),
            other => {
                if let Some(at) = own_at!(other) {
                    *at = extra.or(at);
                }
            }
        }
    }

    /// Each part of the quantity (itself first), for a search through it.
    fn parts(&self) -> Vec<&Self> {
        let mut all = vec![self];
        match self {
            Self::Ratio { a, b } | Self::PercentApart { a, b } => {
                all.extend(a.parts());
                all.extend(b.parts());
            }
            Self::PercentFrom { a, reference } => {
                all.extend(a.parts());
                all.extend(reference.parts());
            }
            Self::Slope { of, .. } => all.extend(of.parts()),
            _ => {}
        }
        all
    }

    /// `Named` parts replaced by the step's values of those names.
    fn resolve(&mut self, values: &BTreeMap<String, Quantity>) -> Result<(), String> {
        match self {
            Self::Named { name } => {
                let value = values
                    .get(name.as_str())
                    .ok_or_else(|| format!("no value named {}", quote(name)))?;
                if value
                    .parts()
                    .iter()
                    .any(|q| matches!(q, Self::Named { .. }))
                {
                    return Err(format!("the value {} names another", quote(name)));
                }
                *self = value.clone();
                Ok(())
            }
            Self::Ratio { a, b } | Self::PercentApart { a, b } => {
                a.resolve(values)?;
                b.resolve(values)
            }
            Self::PercentFrom { a, reference } => {
                a.resolve(values)?;
                reference.resolve(values)
            }
            Self::Slope { of, .. } => of.resolve(values),
            _ => Ok(()),
        }
    }

    /// Whether the number depends on the response's method (paper or full).
    pub fn depends_on_method(&self) -> bool {
        self.parts().iter().any(|q| {
            matches!(
                q,
                Self::Response { .. } | Self::Stroke { .. } | Self::PeakResponse { .. }
            )
        })
    }
}

impl Claim {
    /// The quantities the claim compares (none for a mode's shape, symmetry or a peak).
    fn quantities_mut(&mut self) -> Vec<&mut Quantity> {
        match self {
            Self::Within { a, b, .. }
            | Self::Differs { a, b, .. }
            | Self::Greater { a, b }
            | Self::Less { a, b } => vec![a, b],
            Self::Rises { quantity, .. } | Self::Falls { quantity, .. } => vec![quantity],
            Self::Symmetry { .. }
            | Self::Dominant { .. }
            | Self::ModeSymmetry { .. }
            | Self::Peak { .. } => Vec::new(),
        }
    }

    /// Whether what the claim says depends on the response's method.
    pub fn depends_on_method(&self) -> bool {
        matches!(self, Self::Peak { .. })
            || self
                .clone()
                .quantities_mut()
                .iter()
                .any(|q| q.depends_on_method())
    }
}

impl Step {
    /// Every claim of the step: its own, and those of its choice's options.
    pub fn all_claims(&self) -> impl Iterator<Item = &Claim> {
        let options = match &self.expect {
            Some(Expect::Choice { options, .. }) => options.as_slice(),
            _ => &[],
        };
        self.claims.iter().chain(options.iter().map(|o| &o.claim))
    }

    /// Whether the step's numbers, claims or answer depend on the response's method.
    pub fn depends_on_method(&self) -> bool {
        let number = match &self.expect {
            Some(Expect::Number { value, .. }) => value.depends_on_method(),
            _ => false,
        };
        number
            || self.values.values().any(Quantity::depends_on_method)
            || self.all_claims().any(Claim::depends_on_method)
    }

    /// `Named` quantities replaced by the step's values.
    pub(super) fn resolve(&mut self) -> Result<(), String> {
        let values = &self.values;
        let mut claims: Vec<&mut Claim> = self.claims.iter_mut().collect();
        let mut number = None;
        match &mut self.expect {
            Some(Expect::Choice { options, .. }) => {
                claims.extend(options.iter_mut().map(|o| &mut o.claim));
            }
            Some(Expect::Number { value, .. }) => number = Some(value.as_mut()),
            None => {}
        }
        for claim in claims {
            for q in claim.quantities_mut() {
                q.resolve(values)?;
            }
        }
        number.map_or(Ok(()), |q| q.resolve(values))
    }
}
