//! The two traits the integrators and the models meet at: a right-hand side (`System`) and its
//! split into a linear decay and the rest (`Split`, for the exponential schemes of
//! integrate/etd.rs). Both the models and the integrators use this module; it uses neither.

/// An autonomous ODE system ẏ = f(y) with a state of N components.
pub trait System<const N: usize> {
    fn rhs(&self, y: &[f64; N], dy: &mut [f64; N]);

    /// Additive noise: σ_i such that dy_i gains σ_i dW_i. Zero for deterministic systems.
    fn noise_amplitudes(&self) -> [f64; N] {
        [0.0; N]
    }

    /// Restore invariants after a step that broke them (the noise moves φ but not cos φ, sin φ).
    fn resync(&self, _y: &mut [f64; N]) {}
}

/// A system u̇ = L u + N(u): `rates()[i] = −L_ii ≥ 0`, `pairs()` the (slow, fast) components with
/// L_slow,fast = 1 (a slow component that integrates a fast one, which has a rate of its own), and
/// `nonlinear` writes N(u) = f(u) − L u for every component.
pub trait Split<const N: usize>: System<N> {
    fn rates(&self) -> [f64; N];
    fn nonlinear(&self, u: &[f64; N], du: &mut [f64; N]);
    /// The pairs (slow, fast) of the block structure; none by default.
    fn pairs(&self) -> &'static [(usize, usize)] {
        &[]
    }
    /// Put the state back on an invariant the exact flow conserves and the scheme does not (the
    /// unit circle of cos φ, sin φ), after a deterministic step; a projection onto the invariant
    /// keeps the order of the method (Hairer, Lubich & Wanner, Geometric Numerical Integration,
    /// IV.4). None by default.
    fn project(&self, _u: &mut [f64; N]) {}
}
