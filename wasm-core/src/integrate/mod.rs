//! Integrators, generic over a [`System`](crate::models::System): fixed-step RK4, adaptive
//! Dormand–Prince 5(4) with dense output, and stochastic Heun for the noisy models.
//! None allocates in its inner loop; the caller drives the loop step by step.

pub(crate) mod dopri5;
mod error;
pub mod etd;
mod heun;
mod rk4;
pub mod step_control;

pub use dopri5::{Dopri5, Tolerances};
pub use error::{all_finite, IntegrationError};
pub use etd::{etdrk4_step, exp_heun_step, EtdCoeffs, ExpHeunCoeffs, Split};
pub use heun::heun_step;
pub use rk4::rk4_step;
