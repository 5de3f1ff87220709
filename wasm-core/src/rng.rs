//! A small seeded generator (xoshiro256**, seeded by splitmix64) and normal deviates (the
//! ziggurat, with portable libm in its rare slow paths), so noisy runs repeat bit for bit on every
//! target.

#[derive(Debug, Clone)]
pub struct Rng {
    s: [u64; 4],
}

fn splitmix64(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Rng {
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        let s = [splitmix64(&mut x), splitmix64(&mut x), splitmix64(&mut x), splitmix64(&mut x)];
        Rng { s }
    }

    /// A generator for stream `k` of `seed` (one per phase-diagram cell).
    pub fn stream(seed: u64, k: u64) -> Self {
        let mut x = seed ^ k.wrapping_mul(0xD1B5_4A32_D192_ED03);
        Rng::new(splitmix64(&mut x))
    }

    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform in (0, 1).
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal deviate: the ziggurat of Marsaglia & Tsang (J. Stat. Softw. 5, 2000), 128
    /// layers, with the layer and the abscissa from separate bits of one 64-bit draw (Doornik's
    /// remedy for their correlation). Most draws cost one multiplication and one comparison; the
    /// wedges and the tail use libm's exp and log, so the bits are the same on every target.
    pub fn normal(&mut self) -> f64 {
        let z = ziggurat();
        loop {
            let u = self.next_u64();
            let i = (u & 127) as usize;
            // a signed 32-bit abscissa from the top bits
            let j = (u >> 32) as u32 as i32;
            let x = j as f64 * z.w[i];
            if (j.unsigned_abs() as u64) < z.k[i] as u64 {
                return x;
            }
            if i == 0 {
                // the tail beyond R, by Marsaglia's method
                loop {
                    let a = -libm::log(self.uniform()) / ZIG_R;
                    let b = -libm::log(self.uniform());
                    if b + b >= a * a {
                        return if j > 0 { ZIG_R + a } else { -ZIG_R - a };
                    }
                }
            }
            // the wedge between layers i − 1 and i
            if z.f[i] + self.uniform() * (z.f[i - 1] - z.f[i]) < libm::exp(-0.5 * x * x) {
                return x;
            }
        }
    }
}

/// The right end of the ziggurat's base layer and the area of each layer (128 layers).
const ZIG_R: f64 = 3.442619855899;
const ZIG_V: f64 = 9.91256303526217e-3;

/// The ziggurat's tables: k (acceptance bounds on |j|), w (scale of j to x) and f = e^{−x²/2} at
/// each layer's edge, computed once with libm (the same bits everywhere).
struct Ziggurat {
    k: [u32; 128],
    w: [f64; 128],
    f: [f64; 128],
}

fn ziggurat() -> &'static Ziggurat {
    static TABLES: std::sync::OnceLock<Ziggurat> = std::sync::OnceLock::new();
    TABLES.get_or_init(|| {
        let m1 = 2147483648.0; // 2^31
        let mut z = Ziggurat { k: [0; 128], w: [0.0; 128], f: [0.0; 128] };
        let mut dn = ZIG_R;
        let mut tn = dn;
        let q = ZIG_V / libm::exp(-0.5 * dn * dn);
        z.k[0] = ((dn / q) * m1) as u32;
        z.k[1] = 0;
        z.w[0] = q / m1;
        z.w[127] = dn / m1;
        z.f[0] = 1.0;
        z.f[127] = libm::exp(-0.5 * dn * dn);
        for i in (1..=126).rev() {
            dn = libm::sqrt(-2.0 * libm::log(ZIG_V / dn + libm::exp(-0.5 * dn * dn)));
            z.k[i + 1] = ((dn / tn) * m1) as u32;
            tn = dn;
            z.f[i] = libm::exp(-0.5 * dn * dn);
            z.w[i] = dn / m1;
        }
        z
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_deviates_have_unit_variance() {
        let mut r = Rng::new(7);
        let n = 200_000;
        let (mut s1, mut s2) = (0.0, 0.0);
        for _ in 0..n {
            let z = r.normal();
            s1 += z;
            s2 += z * z;
        }
        let mean = s1 / n as f64;
        let var = s2 / n as f64 - mean * mean;
        assert!(mean.abs() < 0.01, "{mean}");
        assert!((var - 1.0).abs() < 0.01, "{var}");
    }

    #[test]
    fn normal_deviates_follow_the_normal_distribution_into_the_tail() {
        // P(z < a) against Φ(a) = (1 + erf(a/√2))/2 at points in the layers, the wedges and the
        // tail beyond R = 3.44, each within 4.5 binomial standard errors of 2·10⁶ draws
        let mut r = Rng::stream(11, 3);
        let n = 2_000_000;
        let points = [-4.0, -3.5, -3.0, -2.0, -1.0, -0.3, 0.0, 0.3, 1.0, 2.0, 3.0, 3.5, 4.0];
        let mut below = [0u32; 13];
        let mut m4 = 0.0;
        for _ in 0..n {
            let z = r.normal();
            m4 += z * z * z * z;
            for (k, &a) in points.iter().enumerate() {
                if z < a {
                    below[k] += 1;
                }
            }
        }
        for (k, &a) in points.iter().enumerate() {
            let p = 0.5 * (1.0 + libm::erf(a / std::f64::consts::SQRT_2));
            let got = below[k] as f64 / n as f64;
            let se = (p * (1.0 - p) / n as f64).sqrt();
            assert!((got - p).abs() <= 4.5 * se, "P(z < {a}) = {got}, Φ = {p} ({:.1} SE)", (got - p) / se);
        }
        // the fourth moment is 3 (its standard error with these draws is about 0.007)
        assert!((m4 / n as f64 - 3.0).abs() < 0.04, "{}", m4 / n as f64);
    }

    #[test]
    fn same_seed_same_stream() {
        let mut a = Rng::stream(3, 11);
        let mut b = Rng::stream(3, 11);
        let mut c = Rng::stream(3, 12);
        let (x, y, z) = (a.next_u64(), b.next_u64(), c.next_u64());
        assert_eq!(x, y);
        assert_ne!(x, z);
    }
}
