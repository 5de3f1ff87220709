use crate::system::System;

/// One classical fourth-order Runge–Kutta step of size h, in place:
/// y ← (((y + h/6 k1) + h/3 k2) + h/3 k3) + h/6 k4. The batched phase-diagram kernel repeats
/// this arithmetic in this order, so both give the same bits.
#[inline(always)]
pub fn rk4_step<S: System<N>, const N: usize>(sys: &S, y: &mut [f64; N], h: f64) {
    let (h2, h3, h6) = (0.5 * h, h / 3.0, h / 6.0);
    let mut k = [0.0; N];
    let mut tmp = [0.0; N];
    let mut acc = [0.0; N];
    sys.rhs(y, &mut k);
    for i in 0..N {
        acc[i] = y[i] + h6 * k[i];
        tmp[i] = y[i] + h2 * k[i];
    }
    let mut k2 = [0.0; N];
    sys.rhs(&tmp, &mut k2);
    for i in 0..N {
        acc[i] += h3 * k2[i];
        tmp[i] = y[i] + h2 * k2[i];
    }
    sys.rhs(&tmp, &mut k);
    for i in 0..N {
        acc[i] += h3 * k[i];
        tmp[i] = y[i] + h * k[i];
    }
    sys.rhs(&tmp, &mut k2);
    for i in 0..N {
        y[i] = acc[i] + h6 * k2[i];
    }
}
