//! Why an integration stopped early, and the check that a state is still finite.

use std::fmt;

/// Why an integration stopped early. Never passed on as NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum IntegrationError {
    /// The adaptive step fell below its minimum at time t.
    StepSizeUnderflow { t: f64 },
    /// The state became NaN or infinite at time t.
    NonFinite { t: f64 },
    /// More steps than the budget allows.
    StepBudget { t: f64 },
    /// A fixed-step run passed the radius its step is stable to (it has no r_stop there).
    BeyondStepLimit { t: f64, r: f64 },
}

impl IntegrationError {
    pub fn time(&self) -> f64 {
        match *self {
            IntegrationError::StepSizeUnderflow { t }
            | IntegrationError::NonFinite { t }
            | IntegrationError::StepBudget { t }
            | IntegrationError::BeyondStepLimit { t, .. } => t,
        }
    }
}

/// Written as its message ("step size underflow at t = …") in JSON.
impl serde::Serialize for IntegrationError {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.to_string())
    }
}

impl fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntegrationError::StepSizeUnderflow { t } => {
                write!(f, "step size underflow at t = {t}")
            }
            IntegrationError::NonFinite { t } => write!(f, "non-finite state at t = {t}"),
            IntegrationError::StepBudget { t } => write!(f, "step budget exhausted at t = {t}"),
            IntegrationError::BeyondStepLimit { t, r } => write!(
                f,
                "passed R = {r}, beyond which its fixed step is not stable, at t = {t}: give an r_stop or integrate with dopri5"
            ),
        }
    }
}

impl std::error::Error for IntegrationError {}

/// True when every component is finite.
#[inline]
pub fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}
