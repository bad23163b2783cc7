//! Adaptive Gauss–Kronrod (7, 15) quadrature of a vector of integrands at once.
//!
//! Every panel is integrated by the 15-point Kronrod rule; the embedded 7-point Gauss rule
//! on the same nodes gives `|K15 − G7|`, a bound on the error of G7 and so, for smooth
//! integrands, a generous one on K15's (whose error is of far higher order). The panel with
//! the largest error relative to its component's total is halved until every component's
//! summed error bound is within the relative tolerance, or the panel budget is spent.
//! Nodes and weights are those of QUADPACK's `qk15` (Piessens et al. 1983).

/// Kronrod nodes on [−1, 1] (the positive half; x = 0 last).
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights.
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights of the 7-point rule, at the Kronrod nodes 1, 3, 5, 7.
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One integrated panel: its interval, the K15 estimate and the error bound per component.
#[derive(Debug, Clone, Copy)]
struct Panel<const K: usize> {
    a: f64,
    b: f64,
    value: [f64; K],
    error: [f64; K],
}

/// Nodes of one panel.
pub(crate) const NODES: usize = 15;

/// Panels whose abscissae go to the integrand at once: 60 abscissae fill vector lanes of 2
/// or 4 exactly, and the integrands at them stay in the first-level cache.
pub(crate) const PANELS_AT_ONCE: usize = 4;

/// The 15 Kronrod abscissae of `[a, b]`, in the order [`combine`] expects.
#[inline(always)]
fn abscissae(a: f64, b: f64) -> [f64; NODES] {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut x = [c; NODES];
    for j in 0..7 {
        x[2 * j] = c - h * XGK[j];
        x[2 * j + 1] = c + h * XGK[j];
    }
    x
}

/// The K15 and G7 estimates of a panel from its integrand values.
#[inline(always)]
fn combine<const K: usize>(a: f64, b: f64, y: &[[f64; K]]) -> Panel<K> {
    let h = 0.5 * (b - a);
    let mut kron = [0.0; K];
    let mut gauss = [0.0; K];
    for (i, yi) in y.iter().enumerate() {
        let j = if i == 14 { 7 } else { i / 2 };
        for k in 0..K {
            kron[k] += WGK[j] * yi[k];
            if j % 2 == 1 {
                gauss[k] += WG[j / 2] * yi[k];
            }
        }
    }
    let mut error = [0.0; K];
    for k in 0..K {
        kron[k] *= h;
        gauss[k] *= h;
        error[k] = (kron[k] - gauss[k]).abs();
    }
    Panel { a, b, value: kron, error }
}

/// Integrates the panels `intervals` onto `out`: their abscissae are given to `f`
/// [`PANELS_AT_ONCE`] panels at a time (so that it may evaluate them together, e.g. in
/// vector lanes), which writes the integrands at each. `x` and `y` are scratch space.
#[inline(always)]
fn push_panels<const K: usize>(
    intervals: &[(f64, f64)],
    f: &mut impl FnMut(&[f64], &mut [[f64; K]]),
    x: &mut Vec<f64>,
    y: &mut Vec<[f64; K]>,
    out: &mut Vec<Panel<K>>,
) {
    for group in intervals.chunks(PANELS_AT_ONCE) {
        x.clear();
        for &(a, b) in group {
            x.extend(abscissae(a, b));
        }
        // (Every entry is written by `f`: only new ones are zeroed.)
        y.resize(x.len(), [0.0; K]);
        f(x, y);
        for (&(a, b), yi) in group.iter().zip(y.chunks_exact(NODES)) {
            out.push(combine(a, b, yi));
        }
    }
}

/// The result of [`integrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integral<const K: usize> {
    /// The integrals.
    pub value: [f64; K],
    /// The largest over components of the summed error bound relative to the integral.
    pub relative_error: f64,
    /// Integrand evaluations.
    pub evaluations: usize,
}

/// Integrates `f` over `[a, b]`, starting from the panels between consecutive `breaks`
/// (sorted, inside [a, b]), until every component's error bound is at most `tol` of its
/// integral (components below `floor` times the largest one are not refined for), using
/// at most `max_panels` panels. `f` is given the abscissae of all the panels it is to
/// evaluate at once, and writes the integrands at each into its second argument. (Always
/// inlined, so that a caller compiled for a vector unit has its loop compiled so.)
#[inline(always)]
pub fn integrate<const K: usize>(
    mut f: impl FnMut(&[f64], &mut [[f64; K]]),
    breaks: &[f64],
    tol: f64,
    floor: f64,
    max_panels: usize,
) -> Integral<K> {
    let start: Vec<(f64, f64)> =
        breaks.windows(2).filter(|w| w[1] > w[0]).map(|w| (w[0], w[1])).collect();
    let nodes = NODES * PANELS_AT_ONCE;
    let (mut x, mut y) = (Vec::with_capacity(nodes), Vec::with_capacity(nodes));
    let mut panels: Vec<Panel<K>> = Vec::with_capacity(start.len() + 8);
    push_panels(&start, &mut f, &mut x, &mut y, &mut panels);
    let mut evaluations = NODES * panels.len();
    loop {
        let mut total = [0.0; K];
        let mut error = [0.0; K];
        for p in &panels {
            for k in 0..K {
                total[k] += p.value[k];
                error[k] += p.error[k];
            }
        }
        let largest = total.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let scale: [f64; K] =
            std::array::from_fn(|k| total[k].abs().max(floor * largest).max(f64::MIN_POSITIVE));
        let relative = (0..K).map(|k| error[k] / scale[k]).fold(0.0, f64::max);
        if relative <= tol || panels.len() >= max_panels {
            return Integral { value: total, relative_error: relative, evaluations };
        }
        // Halve the panel that contributes most to the worst relative error.
        let worst = (0..panels.len())
            .max_by(|&i, &j| {
                let r = |p: &Panel<K>| (0..K).map(|k| p.error[k] / scale[k]).fold(0.0, f64::max);
                r(&panels[i]).total_cmp(&r(&panels[j]))
            })
            .expect("at least one panel");
        let p = panels.swap_remove(worst);
        let mid = 0.5 * (p.a + p.b);
        push_panels(&[(p.a, mid), (mid, p.b)], &mut f, &mut x, &mut y, &mut panels);
        evaluations += 2 * NODES;
    }
}

/// [`integrate`] for an integrand of one abscissa at a time.
pub fn integrate_each<const K: usize>(
    mut f: impl FnMut(f64) -> [f64; K],
    breaks: &[f64],
    tol: f64,
    floor: f64,
    max_panels: usize,
) -> Integral<K> {
    let each = |x: &[f64], y: &mut [[f64; K]]| {
        for (xi, yi) in x.iter().zip(y) {
            *yi = f(*xi);
        }
    };
    integrate(each, breaks, tol, floor, max_panels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_exactly_and_peaks_to_tolerance() {
        // Degree 22 is exact for K15 on one panel.
        let r = integrate_each(|x| [x.powi(22), 1.0], &[0.0, 1.0], 1e-12, 0.0, 1);
        assert!((r.value[0] - 1.0 / 23.0).abs() < 1e-15 && (r.value[1] - 1.0).abs() < 1e-15);
        // A narrow Lorentzian: ∫ ε/((x−½)² + ε²) dx over [0, 1] = 2 atan(1/(2ε)).
        let eps: f64 = 1e-3;
        let exact = 2.0 * (0.5 / eps).atan();
        let r = integrate_each(
            |x| [eps / ((x - 0.5).powi(2) + eps * eps)],
            &[0.0, 1.0],
            1e-9,
            0.0,
            500,
        );
        assert!(r.relative_error <= 1e-9, "{r:?}");
        assert!((r.value[0] / exact - 1.0).abs() < 1e-10, "{} vs {exact}", r.value[0]);
    }
}
