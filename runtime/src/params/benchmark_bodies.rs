//! The four bodies of the benchmark parameter set and the letters their parameters carry
//! (mB, IBxx, …): for the readers and writers of benchmark parameter sets.

/// The rigid bodies of the Whipple model; their parameter names end in (or, for
/// inertias, carry after the `I`) the body's letter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Body {
    RearWheel,
    RearFrame,
    FrontFrame,
    FrontWheel,
}

impl Body {
    pub(crate) const ALL: [Body; 4] = [Body::RearWheel, Body::RearFrame, Body::FrontFrame, Body::FrontWheel];

    pub(crate) fn letter(self) -> char {
        match self {
            Body::RearWheel => 'R',
            Body::RearFrame => 'B',
            Body::FrontFrame => 'H',
            Body::FrontWheel => 'F',
        }
    }
}
