use crate::rng::Rng;
use crate::system::System;

/// One stochastic Heun step for additive noise (strong order 1 when the noise is additive):
/// predictor ỹ = y + f(y)h + σ ΔW, corrector y' = y + (f(y) + f(ỹ))h/2 + σ ΔW.
pub fn heun_step<S: System<N>, const N: usize>(sys: &S, y: &mut [f64; N], h: f64, rng: &mut Rng) {
    let sigma = sys.noise_amplitudes();
    let sqrt_h = h.sqrt();
    let mut dw = [0.0; N];
    for i in 0..N {
        if sigma[i] != 0.0 {
            dw[i] = sigma[i] * sqrt_h * rng.normal();
        }
    }
    let mut f0 = [0.0; N];
    let mut f1 = [0.0; N];
    let mut pred = [0.0; N];
    sys.rhs(y, &mut f0);
    for i in 0..N {
        pred[i] = y[i] + h * f0[i] + dw[i];
    }
    sys.resync(&mut pred);
    sys.rhs(&pred, &mut f1);
    for i in 0..N {
        y[i] += 0.5 * h * (f0[i] + f1[i]) + dw[i];
    }
    sys.resync(y);
}
