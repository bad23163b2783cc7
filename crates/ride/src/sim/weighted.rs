//! Exact sampled histories with a frequency weighting of one output appended to the state
//! (ISO 2631-1's Wk on the seat acceleration, say): the weighted signal is that of the
//! continuous-time filter, not of a discretised one.
//!
//! # Method
//! The road input of a segment, `r_w(τ) = α + βτ + γ cos ωτ + η sin ωτ`, is itself the
//! output of a linear *exosystem* of four states per wheel — `p = α + βτ` (ṗ = β), β
//! (β̇ = 0), `c = γ cos ωτ + η sin ωτ` (ċ = ω s) and `s = η cos ωτ − γ sin ωτ` (ṡ = −ω c) —
//! with `r = p + c` and `ṙ = β + ω s`. The car's state x, the filter's state z
//! (`ż = A_f z + b_f y`, y the output being weighted) and the exosystem together form one
//! *autonomous* linear system `Ẋ = M X` whose matrix depends on the design and ω only. So
//! `X(t + τ) = e^{Mτ} X(t)` exactly: the whole history is products with matrix
//! exponentials, and a road event only resets the exosystem's states to the new piece.
//!
//! The exponentials are those of nalgebra (Padé, scaling and squaring) on `M` balanced by a
//! diagonal similarity (Osborne's iteration in powers of two, so balancing is exact), cached
//! by step length: a profile on a regular grid at constant speed has only a handful of
//! distinct gaps between events and samples. Step lengths are resolved to 1e-12 s in the
//! cache (a time error of at most 5e-13 s per step).

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector};

use crate::error::RideError;
use crate::road::RoadInput;
use crate::sim::segments::segments;
use crate::sim::Simulator;
use crate::weighting::FilterStateSpace;

/// Most distinct step lengths kept in the cache of exponentials.
const CACHE: usize = 256;

/// Resolution of step lengths in the cache, s.
const RESOLUTION: f64 = 1e-12;

/// One sample of a weighted run: every output of the simulator and the weighted one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightedSample<'a, const O: usize> {
    /// Time, s.
    pub time: f64,
    /// The simulator's outputs.
    pub outputs: &'a [f64; O],
    /// The weighted output.
    pub weighted: f64,
}

/// The augmented system of a simulator, one weighted output and one road frequency.
struct Augmented {
    /// `M`, balanced: `M_b = D⁻¹ M D`.
    m: DMatrix<f64>,
    /// The balancing scales D.
    scale: Vec<f64>,
    /// `e^{M_b τ}` by quantised τ.
    cache: HashMap<i64, DMatrix<f64>>,
}

impl Augmented {
    fn transition(&mut self, tau: f64) -> &DMatrix<f64> {
        let key = (tau / RESOLUTION).round() as i64;
        if !self.cache.contains_key(&key) {
            if self.cache.len() >= CACHE {
                self.cache.clear();
            }
            let e = (&self.m * (key as f64 * RESOLUTION)).exp();
            self.cache.insert(key, e);
        }
        &self.cache[&key]
    }

    /// `X ← e^{Mτ} X` on the balanced state.
    fn advance(&mut self, x: &mut DVector<f64>, tau: f64) {
        if tau > 0.5 * RESOLUTION {
            *x = self.transition(tau) * &*x;
        }
    }
}

/// Balances `m` by a diagonal similarity with power-of-two scales (Osborne's iteration in
/// the 1-norm): returns `D⁻¹ m D` and D.
fn balance(mut m: DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let n = m.nrows();
    let mut scale = vec![1.0; n];
    for _ in 0..50 {
        let mut changed = false;
        for i in 0..n {
            let c: f64 = (0..n).filter(|&j| j != i).map(|j| m[(j, i)].abs()).sum();
            let r: f64 = (0..n).filter(|&j| j != i).map(|j| m[(i, j)].abs()).sum();
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let mut f = 1.0;
            let (mut c2, r2) = (c, r);
            while c2 < r2 / 2.0 {
                c2 *= 2.0;
                f *= 2.0;
            }
            while c2 > r2 * 2.0 {
                c2 /= 2.0;
                f /= 2.0;
            }
            if f != 1.0 && (c2 + r2 / f) < 0.95 * (c + r) {
                // Column i times f, row i divided by f: D⁻¹ M D with D_ii = f.
                for j in 0..n {
                    m[(j, i)] *= f;
                    m[(i, j)] /= f;
                }
                scale[i] *= f;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    (m, scale)
}

impl<const N: usize, const S: usize, const O: usize, const W: usize> Simulator<N, S, O, W> {
    /// `M` of the car, the filter on output `output` and the exosystem at frequency `omega`.
    fn augmented(&self, output: usize, filter: &FilterStateSpace, omega: f64) -> Augmented {
        let nf = filter.b.len();
        let (fz, ex) = (S, S + nf);
        let mut m = DMatrix::zeros(S + nf + 4 * W, S + nf + 4 * W);
        for (j, col) in self.sys.a.iter().enumerate() {
            for (i, &v) in col.iter().enumerate() {
                m[(i, j)] = v;
            }
        }
        // The weighted output y = c·x + d_r·r + d_v·ṙ drives the filter: ż = A_f z + b_f y.
        for (i, row) in filter.a.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                m[(fz + i, fz + j)] = v;
            }
            for k in 0..S {
                m[(fz + i, k)] = filter.b[i] * self.c[k][output];
            }
        }
        for w in 0..W {
            let (p, beta, c, s) = (ex + 4 * w, ex + 4 * w + 1, ex + 4 * w + 2, ex + 4 * w + 3);
            // r = p + c, ṙ = β + ω s.
            for i in 0..S {
                m[(i, p)] += self.sys.b_r[w][i];
                m[(i, c)] += self.sys.b_r[w][i];
                m[(i, beta)] += self.sys.b_v[w][i];
                m[(i, s)] += omega * self.sys.b_v[w][i];
            }
            for i in 0..nf {
                let (dr, dv) = (self.d_r[w][output], self.d_v[w][output]);
                m[(fz + i, p)] += filter.b[i] * dr;
                m[(fz + i, c)] += filter.b[i] * dr;
                m[(fz + i, beta)] += filter.b[i] * dv;
                m[(fz + i, s)] += filter.b[i] * omega * dv;
            }
            m[(p, beta)] = 1.0;
            m[(c, s)] = omega;
            m[(s, c)] = -omega;
        }
        let (m, scale) = balance(m);
        Augmented { m, scale, cache: HashMap::new() }
    }

    /// Runs the simulation with output `output` weighted by `filter`, calling `visit` at
    /// `t = 0, Δ, 2Δ, …, ≤ t_end` with every output and the weighted one; the car starts at
    /// rest on the roads' initial levels, the filter at rest.
    pub fn weighted_run(
        &self,
        input: &RoadInput,
        output: usize,
        filter: &FilterStateSpace,
        sample: f64,
        t_end: f64,
        mut visit: impl FnMut(WeightedSample<'_, O>),
    ) -> Result<(), RideError> {
        if output >= O {
            return Err(RideError::InvalidModel(format!(
                "output {output} to weight: the simulator has {O}"
            )));
        }
        let count = Self::samples(sample, t_end)?;
        let segs = segments::<W>(input);
        let nf = filter.b.len();
        let ex = S + nf;
        let mut aug = self.augmented(output, filter, input.omega);
        let scale = aug.scale.clone();
        // The balanced state X_b = D⁻¹ X.
        let mut x = DVector::zeros(S + nf + 4 * W);
        let x0 = self.initial_state(input);
        for i in 0..S {
            x[i] = x0[i] / scale[i];
        }
        for w in 0..W {
            x[ex + 4 * w] = input.initial[w] / scale[ex + 4 * w];
        }
        let (mut t_cur, mut next) = (0.0, 0);
        for k in 0..count {
            let t = k as f64 * sample;
            while next < segs.len() && segs[next].start <= t + 1e-12 {
                let seg = &segs[next];
                aug.advance(&mut x, seg.start - t_cur);
                t_cur = seg.start;
                for (w, p) in seg.pieces.iter().enumerate() {
                    let b = ex + 4 * w;
                    for (j, v) in [p.alpha, p.beta, p.gamma, p.eta].into_iter().enumerate() {
                        x[b + j] = v / scale[b + j];
                    }
                }
                next += 1;
            }
            aug.advance(&mut x, t - t_cur);
            t_cur = t;
            let state: [f64; S] = std::array::from_fn(|i| x[i] * scale[i]);
            let exo = |w: usize, j: usize| x[ex + 4 * w + j] * scale[ex + 4 * w + j];
            let r: [f64; W] = std::array::from_fn(|w| exo(w, 0) + exo(w, 2));
            let rd: [f64; W] = std::array::from_fn(|w| exo(w, 1) + input.omega * exo(w, 3));
            let outputs = self.outputs_at(&state, &r, &rd);
            let weighted = (0..nf).map(|i| filter.c[i] * x[S + i] * scale[S + i]).sum::<f64>()
                + filter.d * outputs[output];
            visit(WeightedSample { time: t, outputs: &outputs, weighted });
        }
        Ok(())
    }
}
