//! Adaptive Gauss–Kronrod quadrature of a vector of integrands at once.
//!
//! Every panel is integrated by the 15-point Kronrod rule, or, where the caller knows the
//! integrand to be smooth on the panel's scale (every pole far from it), by the 7-point
//! or 11-point one; the embedded Gauss rule (7, 5 or 3 points) on the same nodes gives
//! `|K − G|`, a bound on the error of G and so, for smooth integrands, a generous one on
//! K's (whose error is of far higher order). The panel with the largest
//! error relative to its component's total is halved until every component's summed
//! error bound is within the relative tolerance, or the panel budget is spent. The
//! 15-point nodes and weights are those of QUADPACK's `qk15` (Piessens et al. 1983); the
//! Kronrod extensions of the 3- and 5-point Gauss rules were solved here from their moment
//! conditions (exact to degrees 10 and 16) to 50 digits.

pub use crate::spectral::rules::Points;
use crate::spectral::rules::{Rule, K11, K15, K7};

/// One integrated panel: its interval, the Kronrod estimate and the error bound per
/// component.
#[derive(Debug, Clone, Copy)]
struct Panel<const K: usize> {
    a: f64,
    b: f64,
    value: [f64; K],
    error: [f64; K],
}

/// Nodes of a 15-point panel, the most of any.
pub(crate) const NODES: usize = 15;

/// Panels whose abscissae go to the integrand at once: 60 abscissae fill vector lanes of 2
/// or 4 exactly, and the integrands at them stay in the first-level cache.
pub(crate) const PANELS_AT_ONCE: usize = 4;

/// The Kronrod abscissae of `[a, b]` by `rule`, in the order [`combine`] expects, onto `x`.
#[inline(always)]
fn abscissae(a: f64, b: f64, rule: &Rule, x: &mut Vec<f64>) {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut out = [c; NODES];
    for (j, &xj) in rule.x[..rule.x.len() - 1].iter().enumerate() {
        out[2 * j] = c - h * xj;
        out[2 * j + 1] = c + h * xj;
    }
    x.extend_from_slice(&out[..rule.nodes()]);
}

/// The Kronrod and Gauss estimates of a panel from its integrand values; the Gauss rule
/// (and so an error estimate) only for the first `driving` components.
#[inline(always)]
fn combine<const K: usize>(
    a: f64,
    b: f64,
    rule: &Rule,
    y: &[[f64; K]],
    driving: usize,
) -> Panel<K> {
    let h = 0.5 * (b - a);
    let centre = rule.x.len() - 1;
    let mut kron = [0.0; K];
    let mut gauss = [0.0; K];
    for (i, yi) in y.iter().enumerate() {
        let j = if i == 2 * centre { centre } else { i / 2 };
        for k in 0..K {
            kron[k] = rule.wk[j].mul_add(yi[k], kron[k]);
        }
        if j % 2 == 1 {
            for k in 0..driving {
                gauss[k] = rule.wg[j / 2].mul_add(yi[k], gauss[k]);
            }
        }
    }
    let mut error = [0.0; K];
    for k in 0..K {
        kron[k] *= h;
    }
    for k in 0..driving {
        gauss[k] *= h;
        error[k] = (kron[k] - gauss[k]).abs();
    }
    Panel { a, b, value: kron, error }
}

/// Integrates the panels `intervals` onto `out`: their abscissae are given to `f`
/// [`PANELS_AT_ONCE`] panels at a time (so that it may evaluate them together, e.g. in
/// vector lanes), which writes the integrands at each; a panel `[a, b]` takes the rule
/// `points(a, b)`. `x` and `y` are scratch space. Gives the evaluations.
#[inline(always)]
fn push_panels<const K: usize>(
    intervals: &[(f64, f64)],
    f: &mut impl FnMut(&[f64], &mut [[f64; K]]),
    points: &impl Fn(f64, f64) -> Points,
    (x, y): (&mut Vec<f64>, &mut [[f64; K]]),
    out: &mut Vec<Panel<K>>,
    driving: usize,
) -> usize {
    let mut evaluations = 0;
    for group in intervals.chunks(PANELS_AT_ONCE) {
        x.clear();
        let mut rules = [Points::Fifteen; PANELS_AT_ONCE];
        for (&(a, b), rule) in group.iter().zip(&mut rules) {
            *rule = points(a, b);
            abscissae(a, b, rule.rule(), x);
        }
        // (Every entry is written by `f`.)
        f(x, &mut y[..x.len()]);
        let mut at = 0;
        for (&(a, b), rule) in group.iter().zip(rules) {
            let y = &y[at..at + rule.rule().nodes()];
            // (Each rule a constant at its call, so that the loops unroll with its weights.)
            out.push(match rule {
                Points::Fifteen => combine(a, b, &K15, y, driving),
                Points::Eleven => combine(a, b, &K11, y, driving),
                Points::Seven => combine(a, b, &K7, y, driving),
            });
            at += rule.rule().nodes();
        }
        evaluations += x.len();
    }
    evaluations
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
/// at most `max_panels` panels. A panel `[a, b]` takes the rule `points(a, b)` (the
/// caller vouches for the integrand's smoothness on it where that is not the 15-point
/// rule). `f` is given the abscissae of all the panels it is to evaluate at once, and
/// writes the integrands at each into its second argument.
/// (Always inlined, so that a caller compiled for a vector unit has its loop compiled so.)
#[inline(always)]
pub fn integrate<const K: usize>(
    f: impl FnMut(&[f64], &mut [[f64; K]]),
    breaks: &[f64],
    tol: f64,
    floor: f64,
    max_panels: usize,
    points: impl Fn(f64, f64) -> Points,
) -> Integral<K> {
    integrate_driving(f, breaks, tol, floor, max_panels, points, K)
}

/// [`integrate`] in which only the first `driving` components drive the refinement: the
/// others (*passengers*) are integrated on the same panels, by the same rules, with no error
/// estimate of their own — and the driving components' values are those [`integrate`] would
/// give them alone, to the bit. `relative_error` is the driving components'.
#[inline(always)]
pub fn integrate_driving<const K: usize>(
    mut f: impl FnMut(&[f64], &mut [[f64; K]]),
    breaks: &[f64],
    tol: f64,
    floor: f64,
    max_panels: usize,
    points: impl Fn(f64, f64) -> Points,
    driving: usize,
) -> Integral<K> {
    let driving = driving.min(K);
    let start: Vec<(f64, f64)> =
        breaks.windows(2).filter(|w| w[1] > w[0]).map(|w| (w[0], w[1])).collect();
    let nodes = NODES * PANELS_AT_ONCE;
    // The scratch of the abscissae and the integrand values, kept on the thread from one
    // integral to the next: neither allocated nor zeroed per design. (Taken out and put
    // back, so that a nested integral would only find it empty.)
    let (mut x, mut y) = SCRATCH.take();
    x.reserve(nodes);
    if y.len() < nodes * K {
        y.resize(nodes * K, 0.0);
    }
    let ys = y.as_chunks_mut::<K>().0;
    let mut panels: Vec<Panel<K>> = Vec::with_capacity(start.len() + 8);
    let mut evaluations =
        push_panels(&start, &mut f, &points, (&mut x, &mut *ys), &mut panels, driving);
    let result = loop {
        let mut total = [0.0; K];
        let mut error = [0.0; K];
        for p in &panels {
            for k in 0..K {
                total[k] += p.value[k];
            }
            // (A passenger's error is not estimated: it stays zero.)
            for k in 0..driving {
                error[k] += p.error[k];
            }
        }
        let largest = total[..driving].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let scale: [f64; K] =
            std::array::from_fn(|k| total[k].abs().max(floor * largest).max(f64::MIN_POSITIVE));
        let relative = (0..driving).map(|k| error[k] / scale[k]).fold(0.0, f64::max);
        if relative <= tol || panels.len() >= max_panels {
            break Integral { value: total, relative_error: relative, evaluations };
        }
        // Halve the panel that contributes most to the worst relative error.
        let worst = (0..panels.len())
            .max_by(|&i, &j| {
                let r =
                    |p: &Panel<K>| (0..driving).map(|k| p.error[k] / scale[k]).fold(0.0, f64::max);
                r(&panels[i]).total_cmp(&r(&panels[j]))
            })
            .expect("at least one panel");
        let p = panels.swap_remove(worst);
        let mid = 0.5 * (p.a + p.b);
        let halves = [(p.a, mid), (mid, p.b)];
        evaluations +=
            push_panels(&halves, &mut f, &points, (&mut x, &mut *ys), &mut panels, driving);
    };
    SCRATCH.set((x, y));
    result
}

thread_local! {
    /// [`integrate_driving`]'s scratch: abscissae, and integrand values `K` to a node.
    static SCRATCH: std::cell::Cell<(Vec<f64>, Vec<f64>)> =
        const { std::cell::Cell::new((Vec::new(), Vec::new())) };
}

/// [`integrate`] for an integrand of one abscissa at a time.
pub fn integrate_each<const K: usize>(
    f: impl FnMut(f64) -> [f64; K],
    breaks: &[f64],
    tol: f64,
    floor: f64,
    max_panels: usize,
) -> Integral<K> {
    integrate(pointwise(f), breaks, tol, floor, max_panels, |_, _| Points::Fifteen)
}

/// An integrand of many abscissae at once from one of one abscissa.
fn pointwise<const K: usize>(
    mut f: impl FnMut(f64) -> [f64; K],
) -> impl FnMut(&[f64], &mut [[f64; K]]) {
    move |x: &[f64], y: &mut [[f64; K]]| {
        for (xi, yi) in x.iter().zip(y) {
            *yi = f(*xi);
        }
    }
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

    /// One panel [0, 1] of `points` (`nodes` of them): exact for x^`degree`, not for
    /// x^(`degree` + 2) (off by more than `beyond`); its embedded Gauss rule exact for
    /// x^`gauss` + 1 (no error estimate) and not for x^`degree` (an estimate above 10⁻³).
    fn assert_degrees(points: Points, nodes: usize, degree: i32, gauss: i32, beyond: f64) {
        let [d, g] = [degree, gauss].map(f64::from);
        let rule = |_: f64, _: f64| points;
        let f = pointwise(|x: f64| [x.powi(degree), x.powi(gauss) + 1.0, x.powi(degree + 2)]);
        let r = integrate(f, &[0.0, 1.0], 0.0, 0.0, 1, rule);
        assert_eq!(r.evaluations, nodes);
        assert!((r.value[0] - 1.0 / (d + 1.0)).abs() < 1e-15, "{}", r.value[0]);
        assert!((r.value[1] - (1.0 + 1.0 / (g + 1.0))).abs() < 1e-15, "{}", r.value[1]);
        assert!((r.value[2] - 1.0 / (d + 3.0)).abs() > beyond, "{}", r.value[2]);
        let both = pointwise(|x: f64| [x.powi(gauss) + 1.0, x.powi(degree)]);
        let r = integrate(both, &[0.0, 1.0], 0.0, 0.0, 1, rule);
        assert!(r.relative_error > 1e-3, "{r:?}");
        let exact = pointwise(|x: f64| [x.powi(gauss) + 1.0]);
        let r = integrate(exact, &[0.0, 1.0], 0.0, 0.0, 1, rule);
        assert!(r.relative_error < 1e-15, "{r:?}");
    }

    #[test]
    fn the_seven_point_rule_is_exact_to_degree_ten_and_its_gauss_rule_to_five() {
        assert_degrees(Points::Seven, 7, 10, 5, 1e-9);
    }

    #[test]
    fn the_eleven_point_rule_is_exact_to_degree_sixteen_and_its_gauss_rule_to_nine() {
        assert_degrees(Points::Eleven, 11, 16, 9, 1e-12);
    }

    #[test]
    fn short_panels_take_seven_points_and_the_rest_fifteen() {
        // Panels [0, 0.1], [0.1, 1]: the first short.
        let r = integrate_mixed(&[0.0, 0.1, 1.0]);
        assert_eq!(r.evaluations, 7 + 15);
        assert!((r.value[0] - (1.0f64.exp() - 1.0)).abs() < 1e-14, "{r:?}");
    }

    #[test]
    fn passengers_leave_the_driving_components_as_they_are_alone() {
        // A narrow peak drives; a passenger peaking elsewhere is carried on the same panels.
        let eps: f64 = 2e-3;
        let peak = |x: f64, at: f64| eps / ((x - at).powi(2) + eps * eps);
        let breaks = [0.0, 0.3, 1.0];
        let rule = |a: f64, b: f64| if b - a < 0.5 { Points::Eleven } else { Points::Fifteen };
        let alone = integrate(pointwise(|x| [peak(x, 0.4)]), &breaks, 1e-6, 0.0, 300, rule);
        let both = pointwise(|x| [peak(x, 0.4), peak(x, 0.8), x.exp()]);
        let with = integrate_driving(both, &breaks, 1e-6, 0.0, 300, rule, 1);
        assert_eq!(with.value[0].to_bits(), alone.value[0].to_bits());
        assert_eq!(
            (with.evaluations, with.relative_error),
            (alone.evaluations, alone.relative_error)
        );
        // A smooth passenger comes out as exactly as the panels allow; a sharp one elsewhere
        // is not resolved (nothing refines for it).
        assert!((with.value[2] - (1.0f64.exp() - 1.0)).abs() < 1e-14, "{}", with.value[2]);
        let exact = (0.2 / eps).atan() + (0.8 / eps).atan();
        assert!((with.value[1] / exact - 1.0).abs() > 0.1, "{} vs {exact}", with.value[1]);
    }

    fn integrate_mixed(breaks: &[f64]) -> Integral<1> {
        let f = pointwise(|x: f64| [x.exp()]);
        integrate(f, breaks, 1e-3, 0.0, 10, |a, b| {
            if b - a <= 0.2 {
                Points::Seven
            } else {
                Points::Fifteen
            }
        })
    }
}
