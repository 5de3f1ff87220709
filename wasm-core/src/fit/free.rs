//! The parameters a fit may free, by their JSON names, and what the track can tell apart.
//!
//! From kinematics alone eqs. (1)–(2) depend on the parameters only through the coefficients of
//! `InertialCoeffs` (γv0/m, γ/m, ω, (M + γ_R ω)/J, γ_R/J, (m/2)μ̃lω²/J with J = m l²/4), and
//! eqs. (5)–(6) only through v0, ω, κ0 = (m/2)μ̃lω²/γ_R and M/γ_R. A set of free parameters is
//! identifiable when the map from them to those coefficients has full rank; otherwise the fit is
//! refused with the combination the track can fit.

use nalgebra::DMatrix;

use crate::models::InertialCoeffs;
use crate::params::{ModelKind, Params};

/// A parameter of `Params` that a fit can free.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Free {
    M,
    Gamma,
    GammaR,
    Mu,
    V0,
    L,
    Omega,
    TorqueM,
}

pub const ALL: [Free; 8] =
    [Free::M, Free::Gamma, Free::GammaR, Free::Mu, Free::V0, Free::L, Free::Omega, Free::TorqueM];

impl Free {
    pub fn parse(s: &str) -> Option<Self> {
        ALL.into_iter().find(|f| f.name() == s)
    }

    pub fn name(self) -> &'static str {
        match self {
            Free::M => "m",
            Free::Gamma => "gamma",
            Free::GammaR => "gamma_r",
            Free::Mu => "mu",
            Free::V0 => "v0",
            Free::L => "l",
            Free::Omega => "omega",
            Free::TorqueM => "torque_m",
        }
    }

    pub fn get(self, p: &Params) -> f64 {
        match self {
            Free::M => p.m,
            Free::Gamma => p.gamma,
            Free::GammaR => p.gamma_r,
            Free::Mu => p.mu,
            Free::V0 => p.v0,
            Free::L => p.l,
            Free::Omega => p.omega,
            Free::TorqueM => p.torque_m,
        }
    }

    pub fn set(self, p: &mut Params, v: f64) {
        match self {
            Free::M => p.m = v,
            Free::Gamma => p.gamma = v,
            Free::GammaR => p.gamma_r = v,
            Free::Mu => p.mu = v,
            Free::V0 => p.v0 = v,
            Free::L => p.l = v,
            Free::Omega => p.omega = v,
            Free::TorqueM => p.torque_m = v,
        }
    }

    /// Positive by nature (> 0): fitted as its logarithm, so every step stays in range.
    pub fn positive(self) -> bool {
        matches!(self, Free::M | Free::Gamma | Free::GammaR | Free::L)
    }

    /// The fitted coordinate of a value (its logarithm for a positive parameter), and back.
    pub fn to_coord(self, v: f64) -> f64 {
        if self.positive() {
            libm::log(v)
        } else {
            v
        }
    }

    pub fn from_coord(self, u: f64) -> f64 {
        if self.positive() {
            libm::exp(u)
        } else {
            u
        }
    }
}

/// Parse `--free m,gamma_r,…` (each name once).
pub fn parse_list(s: &str) -> Result<Vec<Free>, String> {
    let mut out = vec![];
    for name in s.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let f = Free::parse(name).ok_or_else(|| {
            format!("--free: '{name}' is not a parameter the fit can free; allowed: {}", ALL.map(Free::name).join(", "))
        })?;
        if out.contains(&f) {
            return Err(format!("--free: {name} is named twice"));
        }
        out.push(f);
    }
    if out.is_empty() {
        return Err(format!("--free: name at least one parameter to fit, of {}", ALL.map(Free::name).join(", ")));
    }
    Ok(out)
}

/// The coefficients the model's trajectories depend on, with their names.
fn coefficients(model: ModelKind, p: &Params) -> Vec<f64> {
    match model {
        ModelKind::Inertial => {
            // eqs. (1)–(2) divided through by m and J (models.rs)
            let c = InertialCoeffs::new(p);
            vec![c.gv, c.gm, c.omega, c.a, c.b, c.kj]
        }
        // eqs. (5)–(6)
        ModelKind::Overdamped => vec![p.v0, p.omega, p.kappa0(), p.torque_m / p.gamma_r],
    }
}

fn coefficient_names(model: ModelKind) -> &'static [&'static str] {
    match model {
        ModelKind::Inertial => {
            &["gamma v0/m", "gamma/m", "omega", "(torque_m + gamma_r omega)/J", "gamma_r/J", "mu omega²/l"]
        }
        ModelKind::Overdamped => &["v0", "omega", "kappa0 = (m/2) mu l omega²/gamma_r", "torque_m/gamma_r"],
    }
}

fn equations(model: ModelKind) -> &'static str {
    match model {
        ModelKind::Inertial => "eqs. (1)–(2)",
        ModelKind::Overdamped => "the overdamped eqs. (5)–(6)",
    }
}

/// Refuse a set of free parameters the model cannot separate, naming what it can fit.
pub fn check_identifiable(model: ModelKind, p: &Params, free: &[Free]) -> Result<(), String> {
    let base = coefficients(model, p);
    let n = free.len();
    let mut jac = DMatrix::<f64>::zeros(base.len(), n);
    for (k, f) in free.iter().enumerate() {
        let u = f.to_coord(f.get(p));
        let h = 1e-6 * u.abs().max(1.0);
        let at = |du: f64| {
            let mut q = *p;
            f.set(&mut q, f.from_coord(u + du));
            coefficients(model, &q)
        };
        let (plus, minus) = (at(h), at(-h));
        for j in 0..base.len() {
            // relative changes, every coefficient on the same footing (an absolute one where the
            // coefficient is 0, as M/γ_R at M = 0)
            let scale = if base[j].abs() > 1e-6 { base[j].abs() } else { 1.0 };
            jac[(j, k)] = (plus[j] - minus[j]) / (2.0 * h * scale);
        }
    }
    // a parameter the equations do not hold
    for (k, f) in free.iter().enumerate() {
        if jac.column(k).amax() < 1e-9 {
            return Err(format!("{} does not enter {}: fix it (leave it out of --free)", f.name(), equations(model)));
        }
    }
    let svd = jac.clone().svd(false, true);
    let s = &svd.singular_values;
    let (max, min) = (s.max(), s.min());
    if n <= base.len() && min > 1e-7 * max {
        return Ok(());
    }
    // the direction the track cannot see: the parameters that move along it, and their coefficients
    let v_t = svd.v_t.as_ref().expect("asked for V");
    let k_min = (0..s.len()).min_by(|&a, &b| s[a].total_cmp(&s[b])).unwrap_or(0);
    let null = v_t.row(k_min);
    let involved: Vec<usize> = (0..n).filter(|&k| null[k].abs() > 0.05).collect();
    let params: Vec<&str> = involved.iter().map(|&k| free[k].name()).collect();
    let names = coefficient_names(model);
    let combos: Vec<&str> =
        (0..base.len()).filter(|&j| involved.iter().any(|&k| jac[(j, k)].abs() > 1e-9)).map(|j| names[j]).collect();
    let j_note =
        if model == ModelKind::Inertial && combos.iter().any(|c| c.contains("/J")) { " (J = m l²/4)" } else { "" };
    Err(format!(
        "{} enter {} only as {}{j_note}: the track cannot tell them apart; fix one of them",
        join_and(&params),
        equations(model),
        join_and(&combos)
    ))
}

fn join_and(items: &[&str]) -> String {
    match items {
        [] => String::new(),
        [a] => a.to_string(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_what_the_kinematics_cannot_separate_and_names_the_combination() {
        let p = Params::default();
        let inertial = |s: &str| check_identifiable(ModelKind::Inertial, &p, &parse_list(s).unwrap());
        let overdamped = |s: &str| check_identifiable(ModelKind::Overdamped, &p, &parse_list(s).unwrap());
        // with γ and l known, m and γ_R are identifiable; so are μ̃ and v0
        assert_eq!(inertial("m,gamma_r,v0,mu"), Ok(()));
        // m, γ and γ_R together (M = 0): the kinematics see only their ratios
        let e = inertial("m,gamma,gamma_r,torque_m").unwrap_err();
        assert!(e.starts_with("m, gamma and gamma_r enter eqs. (1)–(2) only as"), "{e}");
        let with_torque = Params { torque_m: 0.3, ..p };
        let e = check_identifiable(ModelKind::Inertial, &with_torque, &parse_list("m,gamma,gamma_r,torque_m").unwrap())
            .unwrap_err();
        assert!(e.starts_with("m, gamma, gamma_r and torque_m enter eqs. (1)–(2) only as"), "{e}");
        assert!(
            e.contains("gamma/m")
                && e.contains("gamma_r/J")
                && e.contains("(J = m l²/4)")
                && e.ends_with("fix one of them"),
            "{e}"
        );
        // the overdamped model sees m, μ̃, l and γ_R only in κ0
        let e = overdamped("m,mu").unwrap_err();
        assert!(e.starts_with("m and mu enter the overdamped eqs. (5)–(6) only as kappa0"), "{e}");
        assert_eq!(overdamped("m,v0"), Ok(()));
        assert_eq!(
            overdamped("gamma").unwrap_err(),
            "gamma does not enter the overdamped eqs. (5)–(6): fix it (leave it out of --free)"
        );
    }

    #[test]
    fn parses_the_free_list() {
        assert_eq!(parse_list("m, gamma_r").unwrap(), vec![Free::M, Free::GammaR]);
        assert!(parse_list("m,m").unwrap_err().contains("named twice"));
        assert!(parse_list("mass").unwrap_err().contains("allowed: m, gamma, gamma_r, mu, v0, l, omega, torque_m"));
        assert!(parse_list("").is_err());
    }
}
