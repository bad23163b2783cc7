//! The band integral of response spectra: the adaptive Gauss–Kronrod integral over a road's
//! band from panels placed on the response's peaks (estimated, or a mechanism's exact
//! undamped modes by [`resonances`]) and short enough for the wheelbase delay's oscillating
//! cross term, each by the shortest Kronrod rule its distance from the integrand's poles
//! allows (docs/MODEL.md, "The integral and its error").

use nalgebra::{DMatrix, SymmetricEigen};

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::spectral::lanes::{exp_lanes, padded};
use crate::spectral::quadrature::{integrate_driving, Integral, Points};

/// Undamped natural frequencies (Hz) with their modal damping ratios `φᵀCφ/(2ω)` of the
/// mass-normalised modes (`Kφ = ω²Mφ`, `φᵀMφ = 1`) of a mechanism of `N` coordinates: where
/// its response peaks, and how sharply.
pub fn resonances<const N: usize>(mech: &Mechanism) -> Result<Vec<(f64, f64)>, RideError> {
    if mech.dof() != N {
        return Err(RideError::InvalidModel(format!("{} coordinates, expected {N}", mech.dof())));
    }
    let (mut k, mut c) = ([[0.0; N]; N], [[0.0; N]; N]);
    mech.assemble_stiffness_damping_into(k.as_flattened_mut(), c.as_flattened_mut());
    let (kt, ct) = if mech.has_diagonal_mass() {
        let s: [f64; N] = std::array::from_fn(|i| 1.0 / mech.coordinates[i].inertia.sqrt());
        let kt = DMatrix::<f64>::from_fn(N, N, |i, j| k[j][i] * s[i] * s[j]);
        let ct: [[f64; N]; N] =
            std::array::from_fn(|i| std::array::from_fn(|j| c[j][i] * s[i] * s[j]));
        (kt, ct)
    } else {
        // M = L Lᵀ with inerters: the congruences L⁻¹ K L⁻ᵀ and L⁻¹ C L⁻ᵀ.
        let l = mech.mass_matrix().cholesky().ok_or_else(not_definite)?.l();
        let congruent = |x: &[[f64; N]; N]| {
            let x = DMatrix::from_fn(N, N, |i, j| x[j][i]);
            let y = l.solve_lower_triangular(&x).ok_or_else(not_definite)?;
            l.solve_lower_triangular(&y.transpose()).ok_or_else(not_definite)
        };
        let (kt, cd) = (congruent(&k)?, congruent(&c)?);
        (kt, std::array::from_fn(|i| std::array::from_fn(|j| cd[(i, j)])))
    };
    let eig = SymmetricEigen::new(kt);
    let mut out = Vec::with_capacity(N);
    for (m, &lambda) in eig.eigenvalues.iter().enumerate() {
        if lambda.is_nan() || lambda <= 0.0 {
            return Err(RideError::InvalidModel(
                "the stiffness matrix is not positive definite".into(),
            ));
        }
        let v = eig.eigenvectors.column(m);
        let w = lambda.sqrt();
        let mut vcv = 0.0;
        for (i, row) in ct.iter().enumerate() {
            vcv += v[i] * row.iter().zip(v.iter()).map(|(c, v)| c * v).sum::<f64>();
        }
        let zeta = vcv / (2.0 * w);
        out.push((w / (2.0 * std::f64::consts::PI), zeta));
    }
    Ok(out)
}

fn not_definite() -> RideError {
    RideError::InvalidModel("the mass matrix is not positive definite".into())
}

/// `∫ psd(f) df` over `band` (Hz) for a vector of one-sided PSDs, in `ln f` from panels
/// that bracket the `peaks` (frequency in Hz and damping ratio each, e.g.
/// [`resonances`]), to a relative error bound `tol` on every component.
/// `period` (Hz) is the shortest period in f of an oscillating factor of the integrand
/// (`1/τ` for the wheelbase delay's `e^{jωτ}`; `f64::INFINITY` if none): no starting
/// panel spans more than [`MAX_PERIODS_PER_PANEL`] of them. `psd` is given many frequencies
/// four at a time (a short last chunk padded with its final one) and writes the PSDs at
/// each into its second argument. The `peaks` are taken as all the integrand's poles (see
/// [`band_integral_ln`] for others). (Always inlined, like [`integrate`].)
#[inline(always)]
pub fn band_integral<const K: usize>(
    band: (f64, f64),
    peaks: &[(f64, f64)],
    period: f64,
    tol: f64,
    mut psd: impl FnMut(&[f64], &mut [[f64; K]]),
) -> Integral<K> {
    let integrand = |u: &[f64], y: &mut [[f64; K]]| in_ln_f(u, y, |f, y| psd(f, y));
    band_integral_ln(band, peaks, &[], period, tol, integrand)
}

/// The integrands in `ln f`, `f·G(f)` at `f = e^u`, for the abscissae `u` into `out`:
/// `kernel` writes `G` at four frequencies at a time (a short last chunk padded with its
/// final one, the padding's values discarded), then each is scaled by its `f`
/// (`d f = f d(ln f)`). The loop of [`band_integral`] and of a caller of
/// [`band_integral_ln`] whose kernel is vector code (always inlined, so that it is
/// compiled as that caller is).
#[inline(always)]
pub fn in_ln_f<const K: usize>(
    u: &[f64],
    out: &mut [[f64; K]],
    mut kernel: impl FnMut(&[f64; 4], &mut [[f64; K]; 4]),
) {
    in_ln_f_scaled(u, out, |f, y| {
        kernel(f, y);
        for (y, &f) in y.iter_mut().zip(f) {
            scale_by(y, f);
        }
    })
}

/// [`in_ln_f`] for a `kernel` that writes `f·G(f)` itself (the product the same as
/// [`in_ln_f`]'s, formed where the value is: one pass over the values fewer).
#[inline(always)]
pub fn in_ln_f_scaled<const K: usize>(
    u: &[f64],
    out: &mut [[f64; K]],
    mut kernel: impl FnMut(&[f64; 4], &mut [[f64; K]; 4]),
) {
    for (u, out) in u.chunks(4).zip(out.chunks_mut(4)) {
        let f = exp_lanes::<4>(&padded(u));
        match <&mut [[f64; K]; 4]>::try_from(&mut *out) {
            Ok(full) => kernel(&f, full),
            Err(_) => {
                let mut y = [[0.0; K]; 4];
                kernel(&f, &mut y);
                out.copy_from_slice(&y[..out.len()]);
            }
        }
    }
}

/// [`band_integral`] with the integrand in `ln f`: given abscissae `u`, `integrand` writes
/// `f·G(f)` at `f = e^u` (`d f = f d(ln f)`; [`in_ln_f`] is the form [`band_integral`]
/// uses). For a caller that runs that loop itself, e.g. compiled for a vector unit.
/// `poles` are the integrand's poles besides the `peaks` (e.g. a weighting filter's), in
/// `ln f` ([`pole_in_ln_f`]): with the peaks they decide which panels are far enough from
/// every pole for the 7- or the 11-point rule ([`SEVEN_POINT_RHO`], [`ELEVEN_POINT_RHO`]).
#[inline(always)]
pub fn band_integral_ln<const K: usize>(
    band: (f64, f64),
    peaks: &[(f64, f64)],
    poles: &[(f64, f64)],
    period: f64,
    tol: f64,
    integrand: impl FnMut(&[f64], &mut [[f64; K]]),
) -> Integral<K> {
    band_integral_ln_driving(band, peaks, poles, period, tol, K, integrand)
}

/// [`band_integral_ln`] in which only the first `driving` components drive the refinement
/// (the rest ride along on the same panels: [`integrate_driving`]).
#[inline(always)]
pub fn band_integral_ln_driving<const K: usize>(
    band: (f64, f64),
    peaks: &[(f64, f64)],
    poles: &[(f64, f64)],
    period: f64,
    tol: f64,
    driving: usize,
    integrand: impl FnMut(&[f64], &mut [[f64; K]]),
) -> Integral<K> {
    let breaks = breakpoints(band, peaks, period);
    // A shorter rule where the integrand is smooth on the panel's scale: every pole far
    // enough (`ρ ≥ SEVEN_POINT_RHO`, `ELEVEN_POINT_RHO`) and the oscillating factor
    // turning by at most π.
    let peaks_ln: Vec<(f64, f64)> = peaks.iter().map(|&p| pole_in_ln_f(p)).collect();
    let points = |a: f64, b: f64| {
        if b.exp() - a.exp() > 0.5 * period {
            return Points::Fifteen;
        }
        let rho = nearest_pole(a, b, &peaks_ln).min(nearest_pole(a, b, poles));
        if rho >= SEVEN_POINT_RHO {
            Points::Seven
        } else if rho >= ELEVEN_POINT_RHO {
            Points::Eleven
        } else {
            Points::Fifteen
        }
    };
    integrate_driving(integrand, &breaks, tol, 1e-12, 400, points, driving)
}

/// The Bernstein-ellipse parameter ρ of its nearest pole above which a panel takes the
/// 7-point Kronrod rule: its error, like `ρ^−11`, is then ~10⁻⁷ of the panel's share, as
/// the 15-point rule's is on the panels beside a peak. (A panel no wider than the
/// narrowest damping ratio ζ has `ρ ≥ 2 + √5` from every pole ζ off the axis.)
pub const SEVEN_POINT_RHO: f64 = 4.0;

/// The same for the 11-point rule, which errs like `ρ^−17`: as small at 2.5.
pub const ELEVEN_POINT_RHO: f64 = 2.5;

/// A pole of natural frequency f (Hz) and damping ratio ζ in `ln f`, `ln f + i·asin ζ`:
/// `(ln f, asin ζ)`.
pub fn pole_in_ln_f((f, zeta): (f64, f64)) -> (f64, f64) {
    (f.ln(), zeta.clamp(0.0, 1.0).asin())
}

/// The smallest Bernstein-ellipse parameter of the panel `[a, b]` (in `ln f`) over the
/// poles `(re, im)` ([`pole_in_ln_f`]), each taken 10 % nearer in f than given (the peaks are
/// estimates): a rule of degree d on the panel errs like `ρ^−(d+1)`. (The ellipse through
/// z has foci ±1 and `ρ + 1/ρ = |z − 1| + |z + 1|`.)
fn nearest_pole(a: f64, b: f64, poles: &[(f64, f64)]) -> f64 {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let margin = 0.1f64.ln_1p();
    let mut sum = f64::INFINITY;
    for &(re, im) in poles {
        let d = re - c;
        let (x, y) = ((d.abs() - margin).max(0.0) / h, im / h);
        sum = sum.min(((x - 1.0).powi(2) + y * y).sqrt() + ((x + 1.0).powi(2) + y * y).sqrt());
    }
    let semi = 0.5 * sum;
    semi + (semi * semi - 1.0).sqrt()
}

/// The change of variable's factor: `y ← f·y`, component by component.
#[inline(always)]
pub fn scale_by<const K: usize>(y: &mut [f64; K], f: f64) {
    for v in y.iter_mut() {
        *v *= f;
    }
}

/// Periods of an oscillating factor one starting panel may span. Fifteen Kronrod nodes
/// resolve a few periods, but over many they and the embedded Gauss rule can agree by
/// chance on a wrong value: the cross term of the wheelbase delay makes ~`n_max (a+b)` ≈ 26
/// periods over the ISO band, and with the panels of the resonances alone at 5 m/s and
/// waviness 1.5 the rear–front cross term of pitch was integrated 0.1 % wrong with a
/// converged error bound. Eight periods per panel leaves every variance within 2·10⁻⁵ of
/// a converged integral over 120 random designs and roads (5–40 m/s, waviness 1.5–3).
pub const MAX_PERIODS_PER_PANEL: f64 = 8.0;

/// The widest starting panel, as a ratio of its end frequencies. With the error bound of
/// [`crate::spectral::stochastic::VARIANCE_TOLERANCE`], 5 needs 17 % fewer frequencies than
/// 3 for the same worst error over 1000 random designs and roads (docs/MODEL.md).
pub const MAX_PANEL_RATIO: f64 = 5.0;

/// The starting panels in `ln f`: the band's ends and each peak inside it (points closer
/// than a quarter of the narrowest peak's width merged), no panel wider than a factor
/// [`MAX_PANEL_RATIO`] in frequency nor than [`MAX_PERIODS_PER_PANEL`] periods of `period`
/// (Hz). A peak then sits at a panel's edge, sampled densely by the Kronrod nodes of both
/// neighbours, and the adaptive halving resolves it.
fn breakpoints(band: (f64, f64), peaks: &[(f64, f64)], period: f64) -> Vec<f64> {
    let (lo, hi) = (band.0.ln(), band.1.ln());
    let mut b = Vec::with_capacity(peaks.len() + 2);
    b.extend([lo, hi]);
    b.extend(peaks.iter().map(|r| r.0.ln()).filter(|x| *x > lo && *x < hi));
    b.sort_by(f64::total_cmp);
    let narrowest = peaks.iter().map(|r| r.1.clamp(1e-3, 0.5)).fold(0.5, f64::min);
    let mut out: Vec<f64> = Vec::with_capacity(2 * b.len() + 8);
    for x in b {
        match out.last() {
            Some(&last) if x - last < 0.25 * narrowest && x < hi => {}
            Some(&last) => {
                let pieces = ((x - last) / MAX_PANEL_RATIO.ln()).ceil().max(1.0) as usize;
                for k in 1..pieces {
                    out.push(last + (x - last) * k as f64 / pieces as f64);
                }
                out.push(x);
            }
            None => out.push(x),
        }
    }
    if out.last() != Some(&hi) {
        out.push(hi);
    }
    // Split panels that span too many periods, evenly in f.
    let mut capped: Vec<f64> = Vec::with_capacity(2 * out.len() + 8);
    capped.push(out[0]);
    // (Each edge's frequency found once: it ends one panel and starts the next.)
    let mut edge = out[0].exp();
    for w in out.windows(2) {
        let (a, b) = (edge, w[1].exp());
        edge = b;
        let periods = (b - a) / period;
        let pieces = (periods / MAX_PERIODS_PER_PANEL).ceil().clamp(1.0, 1e3) as usize;
        for k in 1..pieces {
            capped.push((a + (b - a) * k as f64 / pieces as f64).ln());
        }
        capped.push(w[1]);
    }
    capped
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_pole_is_measured_by_its_bernstein_ellipse() {
        // A pole 0.2 above the centre of a panel of half-width 0.1 (within the 10 % margin
        // of it in f): z = 2i, ρ = 2 + √5.
        let (a, b) = (-0.1, 0.1);
        let above = [pole_in_ln_f((1.0, 0.2f64.sin()))];
        assert!((nearest_pole(a, b, &above) - (2.0 + 5f64.sqrt())).abs() < 1e-12);
        // On the real axis beyond the margin: z = 3 (half-widths past the centre), ρ = 3 + √8.
        let beyond = [pole_in_ln_f(((0.3 + 0.1f64.ln_1p()).exp(), 0.0))];
        assert!((nearest_pole(a, b, &beyond) - (3.0 + 8f64.sqrt())).abs() < 1e-9);
        // The nearest of several decides; none gives no bound.
        let both = [above[0], beyond[0]];
        assert_eq!(nearest_pole(a, b, &both), nearest_pole(a, b, &above));
        assert_eq!(nearest_pole(a, b, &[]), f64::INFINITY);
    }
}
