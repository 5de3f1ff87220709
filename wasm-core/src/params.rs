//! Physical parameters, initial conditions and their validation.
//!
//! Units: the paper's (Sec. "Inertial Dynamics"): γv0, l and 1/ω are the units of force,
//! length and time, so with the defaults l = ω = 1 and v0 = 1/γ.

use serde::{Deserialize, Serialize};

pub use crate::schema::FieldError;
pub use crate::schema::PARAM_MAX;
use crate::schema::{initial as initial_ranges, params as ranges};

/// The physical parameters of eqs. (1)–(4).
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// total mass m = m1 + m2
    pub m: f64,
    /// scaled mass difference μ̃ = (m1 − m2)/m
    pub mu: f64,
    /// rod length l
    pub l: f64,
    /// translational friction γ
    pub gamma: f64,
    /// rotational friction γ_R
    pub gamma_r: f64,
    /// self-propulsion speed v0
    pub v0: f64,
    /// global rotation ω (> 0: counter-clockwise about +z)
    pub omega: f64,
    /// internal torque M (circle swimmers)
    pub torque_m: f64,
    /// translational diffusion D_t: f = γ √(2 D_t) ξ(t), ⟨ξ_i(t) ξ_j(t')⟩ = δ_ij δ(t − t')
    pub noise_t: f64,
    /// rotational diffusion D_r: g = γ_R √(2 D_r) ξ(t)
    pub noise_r: f64,
    /// seed of the noise
    pub seed: u64,
}

impl Default for Params {
    /// The Fig. 4 parameters at m = 0.2, in paper units (v0 = 1/γ).
    fn default() -> Self {
        Params {
            m: 0.2,
            mu: 1.0,
            l: 1.0,
            gamma: 0.5,
            gamma_r: 0.2,
            v0: 2.0,
            omega: 1.0,
            torque_m: 0.0,
            noise_t: 0.0,
            noise_r: 0.0,
            seed: 1,
        }
    }
}

impl Params {
    pub fn validate(&self) -> Result<(), FieldError> {
        ranges::M.check(self.m)?;
        ranges::MU.check(self.mu)?;
        ranges::L.check(self.l)?;
        ranges::GAMMA.check(self.gamma)?;
        ranges::GAMMA_R.check(self.gamma_r)?;
        ranges::V0.check(self.v0)?;
        ranges::OMEGA.check(self.omega)?;
        ranges::TORQUE_M.check(self.torque_m)?;
        ranges::NOISE_T.check(self.noise_t)?;
        ranges::NOISE_R.check(self.noise_r)?;
        // each value in range, yet a ratio of the equations may overflow (denormal inputs)
        let j = self.inertia();
        let ratios: [(&'static str, f64, f64); 4] = [
            ("m", self.gamma / self.m, self.m),
            ("l", self.gamma_r / j, self.l),
            ("gamma_r", self.kappa0(), self.gamma_r),
            ("gamma", self.gamma * self.v0 / self.m, self.gamma),
        ];
        for (field, ratio, value) in ratios {
            if !ratio.is_finite() {
                return Err(FieldError::number(
                    field,
                    value,
                    "a value whose ratios in the equations (γ/m, γ_R/J, κ0, γv0/m) stay finite",
                ));
            }
        }
        Ok(())
    }

    /// J = m l²/4, the moment of inertia of the dumbbell (below eq. 2).
    pub fn inertia(&self) -> f64 {
        self.m * self.l * self.l / 4.0
    }

    /// (m/2) μ̃ l ω²: the prefactor of the rototactic torque, eq. (4).
    pub fn torque_coefficient(&self) -> f64 {
        0.5 * self.m * self.mu * self.l * self.omega * self.omega
    }

    /// κ0 = (m/2) μ̃ l ω² / γ_R (the section on overdamped dynamics).
    pub fn kappa0(&self) -> f64 {
        self.torque_coefficient() / self.gamma_r
    }

    /// eq. (4): τ = −(m/2) μ̃ l ω² R sin(θ − φ) = −(m/2) μ̃ l ω² (y cos φ − x sin φ).
    #[inline(always)]
    pub fn torque(&self, x: f64, y: f64, c: f64, s: f64) -> f64 {
        -self.torque_coefficient() * (y * c - x * s)
    }

    pub fn has_noise(&self) -> bool {
        self.noise_t > 0.0 || self.noise_r > 0.0
    }
}

/// Which equations of motion to integrate.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    /// eqs. (1)-(2)
    Inertial,
    /// eqs. (5)-(6)
    Overdamped,
}

impl ModelKind {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "inertial" => Some(ModelKind::Inertial),
            "overdamped" => Some(ModelKind::Overdamped),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Inertial => "inertial",
            ModelKind::Overdamped => "overdamped",
        }
    }
}

/// The initial-velocity convention of the inertial model (docs/physics.md).
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum InitVelocity {
    /// Ṙ = 0 and φ̇ = 0 in the rest frame (default)
    Rest,
    /// at rest relative to the rotating fluid: Ṙ = ω × R, φ̇ = ω
    Fluid,
    /// the overdamped velocities: Ṙ = v0 n̂ + ω × R, φ̇ from eq. (6)
    Swim,
}

impl InitVelocity {
    pub const ALLOWED: &'static str = "one of rest, fluid, swim";
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "rest" => Some(InitVelocity::Rest),
            "fluid" => Some(InitVelocity::Fluid),
            "swim" => Some(InitVelocity::Swim),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            InitVelocity::Rest => "rest",
            InitVelocity::Fluid => "fluid",
            InitVelocity::Swim => "swim",
        }
    }
}

/// The initial condition (R_int, θ_int, φ_int) and the initial-velocity convention.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Initial {
    pub r0: f64,
    pub theta0: f64,
    pub phi0: f64,
    pub init_velocity: InitVelocity,
}

impl Default for Initial {
    /// The Fig. 5 initial condition.
    fn default() -> Self {
        Initial { r0: 2.5, theta0: 0.0, phi0: std::f64::consts::FRAC_PI_4, init_velocity: InitVelocity::Rest }
    }
}

pub use crate::schema::{ANGLE_MAX, R_MAX};

impl Initial {
    pub fn validate(&self) -> Result<(), FieldError> {
        initial_ranges::R0.check(self.r0)?;
        initial_ranges::THETA0.check(self.theta0)?;
        initial_ranges::PHI0.check(self.phi0)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_in_paper_units() {
        let p = Params::default();
        p.validate().unwrap();
        assert_eq!(p.gamma * p.v0, 1.0);
        Initial::default().validate().unwrap();
    }

    #[test]
    fn each_invalid_parameter_names_its_field() {
        type Set = Box<dyn Fn(&mut Params)>;
        let cases: Vec<(&str, Set)> = vec![
            ("m", Box::new(|p| p.m = -1.0)),
            ("m", Box::new(|p| p.m = 0.0)),
            ("m", Box::new(|p| p.m = f64::NAN)),
            ("mu", Box::new(|p| p.mu = 1.5)),
            ("l", Box::new(|p| p.l = 0.0)),
            ("gamma", Box::new(|p| p.gamma = -0.5)),
            ("gamma_r", Box::new(|p| p.gamma_r = f64::INFINITY)),
            ("v0", Box::new(|p| p.v0 = -1.0)),
            ("omega", Box::new(|p| p.omega = 1e9)),
            ("torque_m", Box::new(|p| p.torque_m = f64::NEG_INFINITY)),
            ("noise_t", Box::new(|p| p.noise_t = -1e-3)),
            ("noise_r", Box::new(|p| p.noise_r = f64::NAN)),
        ];
        for (field, set) in cases {
            let mut p = Params::default();
            set(&mut p);
            let e = p.validate().unwrap_err();
            assert_eq!(e.field, field);
            let msg = e.to_string();
            assert!(msg.starts_with(field) && msg.contains(" is not allowed: a finite number in "), "{msg}");
        }
    }

    #[test]
    fn the_model_and_initial_velocity_parsers_read_exactly_their_names() {
        // every accepted spelling, and its name back
        for m in [ModelKind::Inertial, ModelKind::Overdamped] {
            assert_eq!(ModelKind::parse(m.name()), Some(m));
        }
        assert_eq!(ModelKind::parse("inertial"), Some(ModelKind::Inertial));
        assert_eq!(ModelKind::parse("overdamped"), Some(ModelKind::Overdamped));
        for v in [InitVelocity::Rest, InitVelocity::Fluid, InitVelocity::Swim] {
            assert_eq!(InitVelocity::parse(v.name()), Some(v));
        }
        assert_eq!(InitVelocity::parse("rest"), Some(InitVelocity::Rest));
        assert_eq!(InitVelocity::parse("fluid"), Some(InitVelocity::Fluid));
        assert_eq!(InitVelocity::parse("swim"), Some(InitVelocity::Swim));
        // and every near miss refused: case, spaces, abbreviations, the other enum's names
        for bad in ["", "Inertial", "INERTIAL", " inertial", "inertial ", "overdamp", "over-damped", "rest", "1"] {
            assert_eq!(ModelKind::parse(bad), None, "{bad:?}");
        }
        for bad in ["", "Rest", "REST", " rest", "swimming", "fluid ", "inertial", "0"] {
            assert_eq!(InitVelocity::parse(bad), None, "{bad:?}");
        }
        assert_eq!(InitVelocity::ALLOWED, "one of rest, fluid, swim");
    }

    #[test]
    fn each_bound_itself_is_allowed_or_refused_as_the_range_says() {
        // m is (0, 1000]: 0 refused, the smallest positive number and 1000 allowed, past it refused
        let with = |m: f64| Params { m, ..Params::default() }.validate();
        assert!(with(0.0).is_err());
        assert!(with(1e-3).is_ok());
        assert!(with(1000.0).is_ok());
        assert!(with(1000.0 * (1.0 + f64::EPSILON)).is_err());
        // μ̃ is [-1, 1]: both ends allowed, just past either refused
        for mu in [-1.0, 0.0, 1.0] {
            assert!(Params { mu, ..Params::default() }.validate().is_ok(), "mu = {mu}");
        }
        for mu in [-1.0 - 1e-12, 1.0 + 1e-12] {
            assert_eq!(Params { mu, ..Params::default() }.validate().unwrap_err().field, "mu");
        }
        // the noise strengths are [0, …): zero is no noise and allowed
        assert!(Params { noise_t: 0.0, noise_r: 0.0, ..Params::default() }.validate().is_ok());
        // R_int is [0, 10000]: the centre itself is a start
        assert!(Initial { r0: 0.0, ..Initial::default() }.validate().is_ok());
        assert_eq!(Initial { r0: -1e-9, ..Initial::default() }.validate().unwrap_err().field, "r0");
        assert_eq!(Initial { theta0: f64::INFINITY, ..Initial::default() }.validate().unwrap_err().field, "theta0");
        assert_eq!(Initial { phi0: f64::NAN, ..Initial::default() }.validate().unwrap_err().field, "phi0");
    }

    #[test]
    fn has_noise_is_either_strength_above_zero() {
        assert!(!Params::default().has_noise());
        assert!(Params { noise_t: 1e-9, ..Params::default() }.has_noise());
        assert!(Params { noise_r: 1e-9, ..Params::default() }.has_noise());
        assert!(Params { noise_t: 0.1, noise_r: 0.2, ..Params::default() }.has_noise());
    }

    #[test]
    fn error_message_has_value_and_range() {
        let p = Params { m: -1.0, ..Params::default() };
        assert_eq!(p.validate().unwrap_err().to_string(), "m = -1 is not allowed: a finite number in (0, 1000]");
        let i = Initial { r0: f64::NAN, ..Initial::default() };
        assert_eq!(i.validate().unwrap_err().to_string(), "r0 = NaN is not allowed: a finite number in [0, 10000]");
    }

    #[test]
    fn torque_cartesian_equals_polar_form() {
        // eq. (4): −(m/2)μ̃lω² R sin(θ − φ)
        let p = Params { m: 0.3, mu: 0.7, l: 1.3, omega: 0.9, ..Params::default() };
        let (r, th, ph) = (2.3_f64, 0.4_f64, -1.1_f64);
        let polar = -p.torque_coefficient() * r * (th - ph).sin();
        let cart = p.torque(r * th.cos(), r * th.sin(), ph.cos(), ph.sin());
        assert!((polar - cart).abs() < 1e-14);
    }
}
