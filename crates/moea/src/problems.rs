//! Test problems with analytic Pareto fronts: ZDT1–4 and 6 (Zitzler, Deb & Thiele 2000) and
//! DTLZ1, DTLZ2 (Deb, Thiele, Laumanns & Zitzler 2002) with any number of objectives.

use std::convert::Infallible;
use std::f64::consts::PI;

use crate::indicators::hypervolume;
use crate::problem::{Evaluation, Outcome, Problem};

/// A ZDT problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Zdt {
    /// Convex front f2 = 1 − √f1; 30 variables in [0, 1].
    Zdt1,
    /// Concave front f2 = 1 − f1²; 30 variables.
    Zdt2,
    /// Disconnected front f2 = 1 − √f1 − f1 sin(10πf1); 30 variables.
    Zdt3,
    /// ZDT1's front behind 21⁹ local fronts; x1 ∈ [0, 1], 9 variables in [−5, 5].
    Zdt4,
    /// Non-uniform concave front f2 = 1 − f1², f1 ≥ 0.2808; 10 variables.
    Zdt6,
}

impl Zdt {
    /// Number of variables (the standard sizes).
    pub fn variables(self) -> usize {
        match self {
            Zdt::Zdt4 | Zdt::Zdt6 => 10,
            _ => 30,
        }
    }

    /// Smallest f1 on the front.
    fn f1_min(self) -> f64 {
        match self {
            Zdt::Zdt6 => 0.280_775_319_1,
            _ => 0.0,
        }
    }

    fn h(self, f1: f64, g: f64) -> f64 {
        let r = f1 / g;
        match self {
            Zdt::Zdt1 | Zdt::Zdt4 => 1.0 - r.sqrt(),
            Zdt::Zdt2 | Zdt::Zdt6 => 1.0 - r * r,
            Zdt::Zdt3 => 1.0 - r.sqrt() - r * (10.0 * PI * f1).sin(),
        }
    }

    /// `n` points of the analytic front (non-dominated ones, for ZDT3's pieces).
    pub fn pareto_front(self, n: usize) -> Vec<Vec<f64>> {
        let lo = self.f1_min();
        let pts: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                let f1 = lo + (1.0 - lo) * i as f64 / (n - 1) as f64;
                vec![f1, self.h(f1, 1.0)]
            })
            .collect();
        if self == Zdt::Zdt3 {
            let mut best = f64::INFINITY;
            pts.into_iter()
                .filter(|p| {
                    let keep = p[1] < best;
                    best = best.min(p[1]);
                    keep
                })
                .collect()
        } else {
            pts
        }
    }

    /// Hypervolume of the analytic front for the reference point (r, r): in closed form for
    /// ZDT1/2/4/6, from 200 001 front points for ZDT3 (relative error < 1e-6).
    pub fn front_hypervolume(self, r: f64) -> f64 {
        let lo = self.f1_min();
        // ∫_lo^1 (r − h(f1)) df1 + (r − 1)·r for f1 ∈ [1, r].
        let tail = (r - 1.0) * r;
        match self {
            Zdt::Zdt1 | Zdt::Zdt4 => (r - 1.0) + 2.0 / 3.0 + tail,
            Zdt::Zdt2 => (r - 1.0) + 1.0 / 3.0 + tail,
            Zdt::Zdt6 => (r - 1.0) * (1.0 - lo) + (1.0 - lo.powi(3)) / 3.0 + tail,
            Zdt::Zdt3 => hypervolume(&self.pareto_front(200_001), &[r, r]),
        }
    }
}

impl Problem for Zdt {
    type Error = Infallible;

    fn bounds(&self) -> Vec<(f64, f64)> {
        let n = self.variables();
        (0..n).map(|i| if *self == Zdt::Zdt4 && i > 0 { (-5.0, 5.0) } else { (0.0, 1.0) }).collect()
    }

    fn objectives(&self) -> usize {
        2
    }

    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Infallible> {
        let n = x.len() as f64;
        let rest = &x[1..];
        let (f1, g) = match self {
            Zdt::Zdt1 | Zdt::Zdt2 | Zdt::Zdt3 => {
                (x[0], 1.0 + 9.0 * rest.iter().sum::<f64>() / (n - 1.0))
            }
            Zdt::Zdt4 => (
                x[0],
                1.0 + 10.0 * (n - 1.0)
                    + rest.iter().map(|v| v * v - 10.0 * (4.0 * PI * v).cos()).sum::<f64>(),
            ),
            Zdt::Zdt6 => (
                1.0 - (-4.0 * x[0]).exp() * (6.0 * PI * x[0]).sin().powi(6),
                1.0 + 9.0 * (rest.iter().sum::<f64>() / (n - 1.0)).powf(0.25),
            ),
        };
        Ok(Evaluation::objectives(vec![f1, g * self.h(f1, g)]).into())
    }

    fn parallel(&self) -> bool {
        false
    }
}

/// A DTLZ problem with `m` objectives and `m + k − 1` variables in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dtlz {
    /// 1 (linear front Σf = 1/2), 2, 3 or 4 (spherical front Σf² = 1; 3 with DTLZ1's
    /// multimodal g, 4 with the biased mapping x ↦ x¹⁰⁰).
    pub kind: u8,
    /// Number of objectives m.
    pub objectives: usize,
    /// Size of the distance part k (standard: 5 for DTLZ1, 10 for DTLZ2–4).
    pub k: usize,
}

impl Dtlz {
    /// DTLZ1 with the standard k = 5.
    pub fn dtlz1(m: usize) -> Self {
        Self { kind: 1, objectives: m, k: 5 }
    }

    /// DTLZ2 with the standard k = 10 (3 objectives: 12 variables).
    pub fn dtlz2(m: usize) -> Self {
        Self { kind: 2, objectives: m, k: 10 }
    }

    /// DTLZ3 with the standard k = 10: DTLZ2's sphere behind DTLZ1's 3^k − 1 local fronts.
    pub fn dtlz3(m: usize) -> Self {
        Self { kind: 3, objectives: m, k: 10 }
    }

    /// DTLZ4 with the standard k = 10: DTLZ2 with the position variables raised to 100,
    /// which crowds designs towards the front's edges.
    pub fn dtlz4(m: usize) -> Self {
        Self { kind: 4, objectives: m, k: 10 }
    }

    /// The problem of DTLZ `kind` (1–4) with its standard k.
    pub fn new(kind: u8, m: usize) -> Option<Self> {
        match kind {
            1 => Some(Self::dtlz1(m)),
            2 => Some(Self::dtlz2(m)),
            3 => Some(Self::dtlz3(m)),
            4 => Some(Self::dtlz4(m)),
            _ => None,
        }
    }

    /// Exact hypervolume of the analytic front for the reference point (r, …, r), r ≥ 1:
    /// the box minus the simplex Σf < 1/2 (DTLZ1) or the ball octant Σf² < 1 (DTLZ2).
    pub fn front_hypervolume(&self, r: f64) -> f64 {
        let m = self.objectives as i32;
        let fact: f64 = (1..=self.objectives).map(|i| i as f64).product();
        if self.kind == 1 {
            r.powi(m) - 0.5f64.powi(m) / fact
        } else {
            // Volume of the unit m-ball, over 2^m.
            let ball = PI.powf(m as f64 / 2.0) / gamma_half(self.objectives + 2);
            r.powi(m) - ball / 2f64.powi(m)
        }
    }

    /// The analytic front where it meets the reference directions `w` (on the simplex):
    /// `w/2` on DTLZ1's plane, `w/|w|` on the sphere — the reference set of IGD, as pymoo
    /// takes it.
    pub fn front_on(&self, directions: &[Vec<f64>]) -> Vec<Vec<f64>> {
        directions
            .iter()
            .map(|w| {
                if self.kind == 1 {
                    w.iter().map(|v| 0.5 * v).collect()
                } else {
                    let n = w.iter().map(|v| v * v).sum::<f64>().sqrt();
                    w.iter().map(|v| v / n).collect()
                }
            })
            .collect()
    }

    /// Points of the analytic front on a grid of `per_axis` values of each angle/weight.
    pub fn pareto_front(&self, per_axis: usize) -> Vec<Vec<f64>> {
        let m = self.objectives;
        let mut out = Vec::new();
        let mut idx = vec![0usize; m - 1];
        loop {
            let u: Vec<f64> = idx.iter().map(|&i| i as f64 / (per_axis - 1) as f64).collect();
            out.push(self.front_point(&u));
            let mut d = 0;
            while d < m - 1 {
                idx[d] += 1;
                if idx[d] < per_axis {
                    break;
                }
                idx[d] = 0;
                d += 1;
            }
            if d == m - 1 {
                break;
            }
        }
        out
    }

    fn front_point(&self, u: &[f64]) -> Vec<f64> {
        let mut x = u.to_vec();
        x.extend(std::iter::repeat_n(0.5, self.k));
        self.evaluate(&x).expect("infallible").evaluated().expect("evaluates every design").f
    }
}

/// Γ(n/2) for a positive integer n.
fn gamma_half(n: usize) -> f64 {
    if n.is_multiple_of(2) {
        (1..n / 2).map(|i| i as f64).product()
    } else {
        // Γ(1/2) = √π, Γ(x + 1) = x Γ(x).
        let mut g = PI.sqrt();
        let mut x = 0.5;
        while x < n as f64 / 2.0 - 0.25 {
            g *= x;
            x += 1.0;
        }
        g
    }
}

impl Problem for Dtlz {
    type Error = Infallible;

    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); self.objectives + self.k - 1]
    }

    fn objectives(&self) -> usize {
        self.objectives
    }

    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Infallible> {
        let m = self.objectives;
        let xm = &x[m - 1..];
        let mut f = vec![0.0; m];
        let rastrigin = || {
            100.0
                * (xm.len() as f64
                    + xm.iter()
                        .map(|v| (v - 0.5).powi(2) - (20.0 * PI * (v - 0.5)).cos())
                        .sum::<f64>())
        };
        if self.kind == 1 {
            let g = rastrigin();
            for (j, fj) in f.iter_mut().enumerate() {
                let mut v = 0.5 * (1.0 + g);
                v *= x[..m - 1 - j].iter().product::<f64>();
                if j > 0 {
                    v *= 1.0 - x[m - 1 - j];
                }
                *fj = v;
            }
        } else {
            let g: f64 = if self.kind == 3 {
                rastrigin()
            } else {
                xm.iter().map(|v| (v - 0.5).powi(2)).sum()
            };
            let position = |t: f64| if self.kind == 4 { t.powi(100) } else { t };
            for (j, fj) in f.iter_mut().enumerate() {
                let mut v = 1.0 + g;
                v *=
                    x[..m - 1 - j].iter().map(|&t| (position(t) * PI / 2.0).cos()).product::<f64>();
                if j > 0 {
                    v *= (position(x[m - 1 - j]) * PI / 2.0).sin();
                }
                *fj = v;
            }
        }
        Ok(Evaluation::objectives(f).into())
    }

    fn parallel(&self) -> bool {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn optimal_designs_lie_on_the_analytic_fronts() {
        for p in [Zdt::Zdt1, Zdt::Zdt2, Zdt::Zdt3] {
            let mut x = vec![0.0; 30];
            x[0] = 0.25;
            let f = p.evaluate(&x).unwrap().evaluated().unwrap().f;
            assert!((f[1] - p.h(0.25, 1.0)).abs() < 1e-15);
        }
        let f = Dtlz::dtlz2(3)
            .evaluate(&[0.3, 0.7, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5])
            .unwrap()
            .evaluated()
            .unwrap()
            .f;
        assert!((f.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-14);
        let f = Dtlz::dtlz1(3)
            .evaluate(&[0.3, 0.7, 0.5, 0.5, 0.5, 0.5, 0.5])
            .unwrap()
            .evaluated()
            .unwrap()
            .f;
        assert!((f.iter().sum::<f64>() - 0.5).abs() < 1e-14);
        // DTLZ3 and DTLZ4 with 5 objectives: on the unit sphere at x_M = 0.5.
        for p in [Dtlz::dtlz3(5), Dtlz::dtlz4(5)] {
            let mut x = vec![0.5; 14];
            x[..4].copy_from_slice(&[0.9, 0.2, 0.6, 0.95]);
            let f = p.evaluate(&x).unwrap().evaluated().unwrap().f;
            assert_eq!(f.len(), 5);
            assert!((f.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-14, "{p:?}");
            // Off the distance optimum, g > 0 lifts the point off the sphere.
            x[10] = 0.9;
            let f = p.evaluate(&x).unwrap().evaluated().unwrap().f;
            assert!(f.iter().map(|v| v * v).sum::<f64>() > 1.0 + 1e-3);
        }
        // DTLZ4's bias: x1 = 0.9 maps to 0.9¹⁰⁰ ≈ 2.7e-5, so f_M = sin(π/2·2.7e-5)(1 + g).
        let mut x = vec![0.5; 12];
        x[0] = 0.9;
        x[1] = 0.3;
        let f = Dtlz::dtlz4(3).evaluate(&x).unwrap().evaluated().unwrap().f;
        assert!((f[2] - (0.9f64.powi(100) * PI / 2.0).sin()).abs() < 1e-15);
        assert_eq!(Dtlz::new(3, 3), Some(Dtlz::dtlz3(3)));
        assert_eq!(Dtlz::new(5, 3), None);
        let ref_front = Dtlz::dtlz2(3).front_on(&[vec![1.0, 0.0, 0.0], vec![0.5, 0.5, 0.0]]);
        assert!((ref_front[1][0] - 0.5f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn closed_form_front_hypervolumes_match_dense_fronts() {
        for p in [Zdt::Zdt1, Zdt::Zdt2, Zdt::Zdt6] {
            let dense = hypervolume(&p.pareto_front(200_001), &[1.1, 1.1]);
            assert!((dense / p.front_hypervolume(1.1) - 1.0).abs() < 1e-5, "{p:?}");
        }
        // DTLZ2 (3 objectives): 1.331 − π/6.
        assert!((Dtlz::dtlz2(3).front_hypervolume(1.1) - (1.331 - PI / 6.0)).abs() < 1e-12);
        let dense = hypervolume(&Dtlz::dtlz2(3).pareto_front(120), &[1.1, 1.1, 1.1]);
        assert!((dense / Dtlz::dtlz2(3).front_hypervolume(1.1) - 1.0).abs() < 0.01, "{dense}");
    }
}
