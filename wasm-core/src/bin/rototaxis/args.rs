//! Command-line flags: `--name value` or `--name=value` (tokenised by lexopt), each parsed with
//! an error that names the flag, the value and the allowed range.

use rototaxis_core::classify::{ClassifySettings, EarlyStop, Grid, MapMethod, DEFAULT_RTOL};
use rototaxis_core::params::{FieldError, InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::schema::{self, IntRange};
use rototaxis_core::trajectory::{Method, TrajectorySettings};
use std::collections::BTreeMap;

/// A usage error: printed as one line, exit code 2.
#[derive(Debug)]
pub struct UsageError(pub String);

impl From<FieldError> for UsageError {
    fn from(e: FieldError) -> Self {
        UsageError(format!("--{}: {} is not allowed: {}", e.field.replace('_', "-"), e.value, e.allowed))
    }
}

pub struct Flags {
    values: BTreeMap<String, String>,
    used: std::cell::RefCell<Vec<String>>,
    /// flags of this subcommand that do not apply to what was asked, each with the condition
    /// under which it does: given, they are refused with that, not as unknown
    inapplicable: std::cell::RefCell<BTreeMap<String, String>>,
    /// `--help` or `-h` was given
    pub help: bool,
}

impl Flags {
    pub fn parse(args: &[String]) -> Result<Self, UsageError> {
        use lexopt::Arg::{Long, Short, Value};
        let mut values = BTreeMap::new();
        let mut help = false;
        let mut parser = lexopt::Parser::from_args(args);
        while let Some(arg) = parser.next().map_err(|e| UsageError(e.to_string()))? {
            match arg {
                Long("help") | Short('h') => help = true,
                Long(name) => {
                    let name = name.to_string();
                    let value = parser.value().map_err(|_| UsageError(format!("--{name}: missing value")))?;
                    let value = value.into_string().map_err(|_| UsageError(format!("--{name}: not valid UTF-8")))?;
                    if values.insert(name.clone(), value).is_some() {
                        return Err(UsageError(format!("--{name}: given twice")));
                    }
                }
                Short(c) => return Err(UsageError(format!("-{c}: unknown flag; flags are --name value"))),
                Value(v) => {
                    return Err(UsageError(format!(
                        "unexpected argument '{}': flags are --name value",
                        v.to_string_lossy()
                    )))
                }
            }
        }
        Ok(Flags { values, used: Default::default(), inapplicable: Default::default(), help })
    }

    /// The model, parameter and initial-condition flags every subcommand accepts: parsed and
    /// validated, so a bad one is refused whether or not the subcommand uses it.
    pub fn common(&self) -> Result<(), UsageError> {
        self.model()?;
        self.params()?;
        self.initial()?;
        Ok(())
    }

    fn raw(&self, name: &str) -> Option<&String> {
        self.used.borrow_mut().push(name.to_string());
        self.values.get(name)
    }

    pub fn f64(&self, name: &str, default: f64) -> Result<f64, UsageError> {
        match self.raw(name) {
            None => Ok(default),
            Some(v) => match v.trim().parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(UsageError(format!("--{name}: '{v}' is not allowed: a finite number"))),
            },
        }
    }

    /// `--name`, an integer in the core's `range` (wasm-core/src/schema.rs).
    pub fn uint(&self, name: &str, default: u64, range: IntRange) -> Result<u64, UsageError> {
        match self.raw(name) {
            None => Ok(default),
            Some(v) => match v.trim().parse::<u64>() {
                Ok(x) if range.contains(x) => Ok(x),
                _ => Err(UsageError(format!("--{name}: '{v}' is not allowed: {}", range.allowed()))),
            },
        }
    }

    /// Was `--name` given? (Does not count as reading it.)
    pub fn has(&self, name: &str) -> bool {
        self.values.contains_key(name)
    }

    pub fn string(&self, name: &str) -> Option<String> {
        self.raw(name).cloned()
    }

    /// `--name` is a flag of this subcommand that does not apply to what was asked: given, it
    /// is refused as "--name applies {when}" rather than as an unknown flag.
    pub fn applies_only(&self, name: &str, when: &str) {
        self.inapplicable.borrow_mut().insert(name.to_string(), when.to_string());
    }

    /// Every flag given must have been read by the subcommand.
    pub fn finish(&self) -> Result<(), UsageError> {
        let used = self.used.borrow();
        let inapplicable = self.inapplicable.borrow();
        for name in self.values.keys() {
            if !used.contains(name) {
                return Err(UsageError(match inapplicable.get(name) {
                    Some(when) => format!("--{name} applies {when}"),
                    None => format!("--{name}: unknown flag for this subcommand"),
                }));
            }
        }
        Ok(())
    }

    pub fn model(&self) -> Result<ModelKind, UsageError> {
        match self.raw("model") {
            None => Ok(ModelKind::Inertial),
            Some(v) => ModelKind::parse(v)
                .ok_or_else(|| UsageError(format!("--model: '{v}' is not allowed: one of inertial, overdamped"))),
        }
    }

    /// The physical parameters. In paper units v0 follows 1/γ unless --v0 is given.
    pub fn params(&self) -> Result<Params, UsageError> {
        let d = Params::default();
        let gamma = self.f64("gamma", d.gamma)?;
        let p = Params {
            m: self.f64("m", d.m)?,
            mu: self.f64("mu", d.mu)?,
            l: self.f64("l", d.l)?,
            gamma,
            gamma_r: self.f64("gamma-r", d.gamma_r)?,
            v0: self.f64("v0", if gamma > 0.0 { 1.0 / gamma } else { d.v0 })?,
            omega: self.f64("omega", d.omega)?,
            torque_m: self.f64("torque-m", d.torque_m)?,
            noise_t: self.f64("noise-t", d.noise_t)?,
            noise_r: self.f64("noise-r", d.noise_r)?,
            seed: self.uint("seed", d.seed, schema::params::SEED)?,
        };
        p.validate()?;
        Ok(p)
    }

    pub fn init_velocity(&self) -> Result<InitVelocity, UsageError> {
        match self.raw("init-velocity") {
            None => Ok(InitVelocity::Rest),
            Some(v) => InitVelocity::parse(v)
                .ok_or_else(|| UsageError(format!("--init-velocity: '{v}' is not allowed: {}", InitVelocity::ALLOWED))),
        }
    }

    pub fn initial(&self) -> Result<Initial, UsageError> {
        let d = Initial::default();
        let ic = Initial {
            r0: self.f64("r0", d.r0)?,
            theta0: self.f64("theta0", d.theta0)?,
            phi0: self.f64("phi0", d.phi0)?,
            init_velocity: self.init_velocity()?,
        };
        ic.validate()?;
        Ok(ic)
    }

    pub fn method(&self) -> Result<Method, UsageError> {
        let fixed = || {
            for name in ["rtol", "atol", "dt-max"] {
                self.applies_only(name, "with --method dopri5 (the default)");
            }
            self.f64("dt", 0.01)
        };
        let method = match self.string("method").as_deref() {
            None | Some("dopri5") => {
                self.applies_only(
                    "dt",
                    "with --method rk4 or etdrk4 (a fixed step; dopri5 takes --rtol, --atol, --dt-max)",
                );
                Method::Dopri5 {
                    rtol: self.f64("rtol", 1e-9)?,
                    atol: self.f64("atol", 1e-11)?,
                    dt_max: self.f64("dt-max", 0.1)?,
                }
            }
            Some("rk4") => Method::Rk4 { dt: fixed()? },
            Some("etdrk4") => Method::Etdrk4 { dt: fixed()? },
            Some(v) => return Err(UsageError(format!("--method: '{v}' is not allowed: one of dopri5, etdrk4, rk4"))),
        };
        method.validate()?;
        Ok(method)
    }

    pub fn trajectory_settings(&self) -> Result<TrajectorySettings, UsageError> {
        let d = TrajectorySettings::default();
        let s = TrajectorySettings {
            model: self.model()?,
            method: self.method()?,
            t_end: self.f64("t", d.t_end)?,
            samples: self.uint("samples", d.samples as u64, schema::trajectory::SAMPLES)? as usize,
            // an escaping swimmer ends as an escape at max(100, 20 R_int), as on the page; `none`: never
            r_stop: match self.string("r-stop").as_deref() {
                Some("none") => None,
                Some(_) => Some(self.f64("r-stop", 0.0)?),
                None => Some(rototaxis_core::trajectory::default_limit_radius(&self.initial()?)),
            },
            max_steps: d.max_steps,
        };
        s.validate()?;
        Ok(s)
    }

    /// The map settings; validated with the parameters (a noisy map's method, the step count at
    /// the step the parameters allow).
    pub fn classify_settings(&self) -> Result<ClassifySettings, UsageError> {
        let d = ClassifySettings::default();
        let s = ClassifySettings {
            model: self.model()?,
            t_end: self.f64("t", d.t_end)?,
            cutoff: self.f64("cutoff", d.cutoff)?,
            method: self.map_method()?,
            rtol: self.f64("rtol", DEFAULT_RTOL)?,
            // without --dt, the core's default for the map's noise (ClassifySettings::dt_for)
            dt: self.raw("dt").is_some().then(|| self.f64("dt", 0.0)).transpose()?,
            early: self.early()?,
            refine: self.uint("refine", 1, schema::classify::REFINE)? as u32,
        };
        s.validate_for(&self.params()?)?;
        Ok(s)
    }

    /// `--method etdrk4|rk4|dopri5`: how a map integrates its noise-free inertial cells (default rk4).
    pub fn map_method(&self) -> Result<MapMethod, UsageError> {
        match self.string("method") {
            None => Ok(ClassifySettings::default().method),
            Some(v) => MapMethod::parse(&v)
                .ok_or_else(|| UsageError(format!("--method: '{v}' is not allowed: {}", MapMethod::ALLOWED))),
        }
    }

    /// `--early settle|all|escape|off`: the exact shortcuts of the phase diagrams (default settle).
    pub fn early(&self) -> Result<EarlyStop, UsageError> {
        Ok(match self.string("early").as_deref() {
            None | Some("settle") => EarlyStop::default(),
            Some("all") => EarlyStop { escape: true, settle: true },
            Some("escape") => EarlyStop { escape: true, settle: false },
            Some("off") => EarlyStop::OFF,
            Some(v) => {
                return Err(UsageError(format!("--early: '{v}' is not allowed: one of settle, all, escape, off")))
            }
        })
    }

    pub fn grid(&self) -> Result<Grid, UsageError> {
        let d = Grid::default();
        let g = Grid {
            nx: self.uint("nx", d.nx as u64, schema::grid::NX)? as u32,
            ny: self.uint("ny", d.ny as u64, schema::grid::NY)? as u32,
            phi_min: self.f64("phi-min", d.phi_min)?,
            phi_max: self.f64("phi-max", d.phi_max)?,
            r_min: self.f64("r-min", d.r_min)?,
            r_max: self.f64("r-max", d.r_max)?,
            theta0: self.f64("theta0", d.theta0)?,
            init_velocity: self.init_velocity()?,
        };
        g.validate()?;
        Ok(g)
    }
}
