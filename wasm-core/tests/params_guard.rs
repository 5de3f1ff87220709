//! The parameter check's last guard (`Params::validate`): every value in its range, yet a ratio
//! of the equations (γ/m, γ_R/J with J = m l²/4, κ0, γ v0/m) overflowing — refused, naming the
//! field whose smallness makes it overflow; and the message's spelling of an infinite value.
//! Each case is one that cargo-mutants found untested (issue #19).

use rototaxis_core::params::Params;

fn refused(p: Params) -> (String, String) {
    let e = p.validate().expect_err("the ratio overflows: refused");
    (e.field.to_string(), e.value)
}

#[test]
fn a_mass_so_small_that_gamma_over_m_overflows_is_refused_naming_m() {
    // γ/m = 0.5/1e-310 overflows (and γ_R/J after it: m is named first)
    let (field, _) = refused(Params { m: 1e-310, ..Params::default() });
    assert_eq!(field, "m");
}

#[test]
fn a_rod_so_short_that_gamma_r_over_j_overflows_is_refused_naming_l() {
    // J = m l²/4 = 5e-322: γ_R/J overflows while γ/m, κ0 and γ v0/m stay finite
    let p = Params { l: 1e-160, ..Params::default() };
    assert!((p.gamma / p.m).is_finite() && (p.gamma * p.v0 / p.m).is_finite());
    let (field, _) = refused(p);
    assert_eq!(field, "l");
}

#[test]
fn gamma_v0_over_m_overflowing_alone_is_refused_naming_gamma() {
    // γ v0/m = 1e6/1e-303 overflows; γ/m = 1e306, (γ + v0)/m = 2e306 and γ_R/J do not
    let p = Params { m: 1e-303, gamma: 1000.0, v0: 1000.0, ..Params::default() };
    assert!((p.gamma / p.m).is_finite() && ((p.gamma + p.v0) / p.m).is_finite());
    let (field, _) = refused(p);
    assert_eq!(field, "gamma");
}

#[test]
fn the_same_small_values_with_finite_ratios_are_allowed() {
    assert!(Params { m: 1e-300, ..Params::default() }.validate().is_ok());
    assert!(Params { l: 1e-100, ..Params::default() }.validate().is_ok());
}

#[test]
fn an_infinite_value_is_named_inf_or_minus_inf() {
    assert_eq!(refused(Params { m: f64::INFINITY, ..Params::default() }), ("m".into(), "inf".into()));
    assert_eq!(
        refused(Params { torque_m: f64::NEG_INFINITY, ..Params::default() }),
        ("torque_m".into(), "-inf".into())
    );
    assert_eq!(refused(Params { gamma: f64::NAN, ..Params::default() }), ("gamma".into(), "NaN".into()));
}
