//! Road holding, rattle space and energy on a random road, from the RMS values of the
//! response and the static tyre loads.
//!
//! On a stationary Gaussian road every response of the linear model is a stationary
//! Gaussian process of zero mean, so its distribution is fixed by its variance σ² and its
//! level crossings by σ and the RMS σ' of its time derivative:
//!
//! - lift-off: the dynamic tyre force of wheel i is N(0, σ²_TF,i), and the tyre leaves the
//!   road while it is below −F_s,i (the static load): a fraction of the time
//!   `Φ(−F_s,i/σ_TF,i)`, Φ the standard normal CDF ([`lift_off_probability`]);
//! - rattle space: by Rice's formula a stationary Gaussian process of zero mean crosses the
//!   level `a` upwards `(1/2π)·(σ'/σ)·exp(−a²/(2σ²))` times per second on average, so a
//!   strut leaves `±s` (up through +s or down through −s) at the rate
//!   `(1/π)·(σ'_SD/σ_SD)·exp(−s²/(2σ²_SD))` ([`exceedance_rate`]);
//! - energy: a damper of rate c with deflection δ dissipates `c·δ̇²`, on average
//!   `c·σ'²_δ` ([`ModelStochastic`]'s `P_D`, summed over the suspension and seat dampers).
//!   With no tyre damping this is the mean power the road puts into the tyres.
//!
//! The metrics take the worst wheel (`P_LO`, `N_SD`) or the sum (`P_D`).

use crate::elements::Mechanism;
use crate::model::{Family, RmsMetric, MAX_WHEELS};
use crate::spectral::outcome::ModelStochastic;

/// The standard normal CDF `Φ(x) = ½·erfc(−x/√2)`, accurate to a few units in 10¹⁶ relative
/// in the lower tail (down to its underflow near x = −38.5) and absolutely elsewhere.
///
/// For x < 0 it is `½·erfcx(|x|/√2)·exp(−x²/2)` with the scaled complementary error function
/// `erfcx(t) = exp(t²)·erfc(t)` (which rounding in `|x|/√2` changes only by as much) and
/// `x²` split exactly into a double and its rounding error, so that `exp(−x²/2)` keeps
/// full relative accuracy where `exp(−(x/√2)²)` would lose `x²` units of rounding.
///
/// ```
/// use ride::spectral::holding::normal_cdf;
/// assert_eq!(normal_cdf(0.0), 0.5);
/// // Φ(−8) = 6.2209605742717841235e-16 (40 digits by mpmath).
/// assert!((normal_cdf(-8.0) / 6.2209605742717841235e-16 - 1.0).abs() < 2e-15);
/// ```
pub fn normal_cdf(x: f64) -> f64 {
    if x.is_nan() {
        f64::NAN
    } else if x <= 0.0 {
        upper_tail(-x)
    } else {
        1.0 - upper_tail(x)
    }
}

/// `Q(x) = Φ(−x) = 1 − Φ(x)` for `x ≥ 0`.
fn upper_tail(x: f64) -> f64 {
    // Φ(−40) ≈ 3.7·10⁻³⁵⁰ is below the smallest double.
    if x > 40.0 {
        return 0.0;
    }
    let (h, l) = two_square(x);
    // exp(−(h + l)/2) = exp(−h/2)·exp(−l/2), |l| ≤ ulp(h)/2, so exp(−l/2) = 1 − l/2 to
    // far below a rounding.
    let gauss = (-0.5 * h).exp() * (1.0 - 0.5 * l);
    0.5 * puruspe::error::erfcx(x * std::f64::consts::FRAC_1_SQRT_2) * gauss
}

/// `x²` as `h + l` exactly: h the rounded square, l its rounding error (Dekker's product,
/// without relying on a fused multiply–add).
fn two_square(x: f64) -> (f64, f64) {
    let h = x * x;
    // Veltkamp's split of x into 26 and 27 significant bits.
    let c = 134_217_729.0 * x; // 2^27 + 1
    let hi = c - (c - x);
    let lo = x - hi;
    let l = ((hi * hi - h) + 2.0 * hi * lo) + lo * lo;
    (h, l)
}

/// The probability that a tyre of static load `static_load` (N, > 0) has lifted off, its
/// dynamic force Gaussian of RMS `sigma` (N): `Φ(−F_s/σ)` (0 where σ = 0).
pub fn lift_off_probability(static_load: f64, sigma: f64) -> f64 {
    if sigma == 0.0 {
        return if static_load > 0.0 { 0.0 } else { 1.0 };
    }
    normal_cdf(-static_load / sigma)
}

/// The expected rate (1/s) at which a stationary Gaussian process of zero mean, RMS `sigma`
/// and RMS derivative `sigma_rate`, leaves `±level`: `(1/π)·(σ'/σ)·exp(−a²/(2σ²))` (Rice's
/// formula, up-crossings of +a and down-crossings of −a; 0 where σ = 0).
pub fn exceedance_rate(sigma: f64, sigma_rate: f64, level: f64) -> f64 {
    if sigma == 0.0 {
        return 0.0;
    }
    let z = level / sigma;
    std::f64::consts::FRAC_1_PI * (sigma_rate / sigma) * (-0.5 * z * z).exp()
}

impl ModelStochastic {
    /// Sets `P_LO`, `N_SD` and `P_D` from the RMS values already in, the static tyre loads
    /// `loads` (N, by wheel), the rattle space `rattle` (m) and the mechanism's dampers
    /// (its struts, then the seat's where the family has one).
    pub(crate) fn with_holding(
        mut self,
        loads: &[f64; MAX_WHEELS],
        rattle: f64,
        mech: &Mechanism,
    ) -> Self {
        let f: Family = self.family();
        let wheels = &self.wheels()[..f.wheels()];
        // Φ rises with its argument: the worst wheel is that of the largest −F_s/σ_TF,
        // found before one Φ (a wheel with σ_TF = 0 has −∞, or +∞ if it carries no load).
        let (mut worst, mut n_sd, mut p_d) = (f64::NEG_INFINITY, 0.0f64, 0.0);
        for ((w, &load), strut) in wheels.iter().zip(loads).zip(&mech.springs) {
            let x = match (w.tyre_force == 0.0, load > 0.0) {
                (false, _) => -load / w.tyre_force,
                (true, true) => f64::NEG_INFINITY,
                (true, false) => f64::INFINITY,
            };
            worst = worst.max(x);
            n_sd = n_sd.max(exceedance_rate(w.deflection, w.deflection_velocity, rattle));
            p_d += strut.damping * w.deflection_velocity * w.deflection_velocity;
        }
        let p_lo = normal_cdf(worst);
        if let (Some(v), Some(seat)) = (self.seat_deflection_velocity, mech.springs.get(f.wheels()))
        {
            p_d += seat.damping * v * v;
        }
        self.set(RmsMetric::LiftOffProbability, p_lo);
        self.set(RmsMetric::RattleExceedanceRate, n_sd);
        self.set(RmsMetric::DamperPower, p_d);
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Φ(x) to 20 digits, by mpmath 1.3.0 (`mp.dps = 40; ncdf(x)`), quoted as it printed
    /// them.
    #[allow(clippy::excessive_precision)]
    const MPMATH: [(f64, f64); 21] = [
        (0.0, 0.5),
        (-0.3, 0.382_088_577_811_047_366_93),
        (-0.5, 0.308_537_538_725_986_896_36),
        (-1.0, 0.158_655_253_931_457_051_41),
        (-1.5, 0.066_807_201_268_858_066_004),
        (-2.0, 0.022_750_131_948_179_207_2),
        (-2.5, 0.006_209_665_325_776_135_167),
        (-3.0, 0.001_349_898_031_630_094_526_7),
        (-4.0, 3.167_124_183_311_992_125_4e-5),
        (-5.0, 2.866_515_718_791_939_116_7e-7),
        (-6.5, 4.016_000_583_859_117_808_3e-11),
        (-8.0, 6.220_960_574_271_784_123_5e-16),
        (-10.0, 7.619_853_024_160_526_066e-24),
        (-15.0, 3.670_966_199_312_750_885_8e-51),
        (-20.0, 2.753_624_118_606_233_695_1e-89),
        (-30.0, 4.906_713_927_148_187_059_5e-198),
        (-37.0, 5.725_571_222_524_576_822_7e-300),
        (0.5, 0.691_462_461_274_013_103_64),
        (1.0, 0.841_344_746_068_542_948_59),
        (2.0, 0.977_249_868_051_820_792_8),
        (3.0, 0.998_650_101_968_369_905_47),
    ];

    #[test]
    fn the_normal_cdf_matches_mpmath_to_a_few_roundings() {
        let mut worst = 0.0f64;
        for (x, want) in MPMATH {
            let e = (normal_cdf(x) / want - 1.0).abs();
            worst = worst.max(e);
            assert!(e < 2e-15, "Φ({x}) = {:e}, mpmath {want:e}: {e:e}", normal_cdf(x));
        }
        eprintln!("worst relative error of Φ: {worst:e}");
        assert_eq!(normal_cdf(f64::NEG_INFINITY), 0.0);
        assert_eq!(normal_cdf(f64::INFINITY), 1.0);
        assert!(normal_cdf(f64::NAN).is_nan());
        assert_eq!(normal_cdf(-40.0), 0.0);
    }

    #[test]
    fn the_square_is_split_exactly() {
        for x in [0.1, 1.0 / 3.0, 2.0f64.sqrt(), 7.777_777, 37.5] {
            let (h, l) = two_square(x);
            // Against the fused multiply–add's exact rounding error.
            assert_eq!(l, x.mul_add(x, -h), "{x}");
        }
    }

    #[test]
    fn rice_and_lift_off_limits() {
        assert_eq!(exceedance_rate(0.0, 1.0, 0.08), 0.0);
        // At level 0: twice the zero up-crossing rate σ'/(2πσ).
        let (s, sr) = (0.02, 0.5);
        assert!((exceedance_rate(s, sr, 0.0) - sr / (std::f64::consts::PI * s)).abs() < 1e-15);
        assert_eq!(lift_off_probability(3000.0, 0.0), 0.0);
        assert_eq!(lift_off_probability(3000.0, 1500.0), normal_cdf(-2.0));
    }
}
