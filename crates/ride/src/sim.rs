//! Exact simulation of `ẋ = A x + B_r r(t) + B_v ṙ(t)` over piecewise road inputs, and the
//! continuous-time maxima of linear outputs.
//!
//! # Method
//! Between two input events (a piece of some wheel's road starting), every road input is
//! `α + βτ + γ cos ωτ + η sin ωτ` ([`crate::road`]). On such a segment the response splits
//! into an analytic particular solution `x_p(τ) = p0 + p1 τ + pc cos ωτ + ps sin ωτ`, found by
//! linear solves with `A` and `iωI − A`, and a homogeneous part `e = x − x_p` with `ė = A e`.
//! Only `e` is stepped, by the exact transition matrix `Φ = e^{AΔt}` (one matrix exponential
//! per design). Events are placed exactly: `e` is carried to the event time by the Taylor
//! series of `e^{Aτ} e` (τ < Δt, summed to machine precision), the particular solution is
//! replaced, and the grid restarts at the event. The state is continuous across events;
//! outputs may jump (an ideal step jumps the tyre force), and both one-sided limits count.
//!
//! # Maxima in continuous time
//! At every grid point each output y and its derivative ẏ are exact. Where ẏ changes sign
//! inside a step, the peak is located on the degree-7 Hermite interpolant built from the exact
//! y, ẏ, ÿ, y⃛ at both ends; its error is below `(ωΔt)⁸/(8!·4⁴)` of the amplitude of the
//! fastest component, 1.1e-5 at the default `ωΔt ≤ 1.8` (ω: 5 % above the highest undamped
//! natural frequency, or the road's frequency if higher). Halving the step moves no metric by more
//! than 2e-6 relative on the step road and 3.3e-5 on the 50 Hz bump road (tested to 1e-4;
//! the contract is 5e-4).
//!
//! # Until the response has decayed
//! After the last event the road is constant and the mechanical energy of `e`,
//! `E = ½(qᵀK q + q̇ᵀM q̇)`, cannot grow (C is positive semi-definite). Any output then obeys
//! `|y(t)| ≤ |y_∞| + √(2E) · √(cᵀP⁻¹c)`, `P = diag(K, M)`. The simulation stops as soon as
//! this bound is below every running maximum: no later time can change a metric, so the
//! maxima are those of the infinite horizon, not of an arbitrary end time.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::elements::{Mechanism, StateSpace};
use crate::error::RideError;
use crate::kernels::{expm, matmul, matvec};
use crate::outputs::LinearOutput;
use crate::road::{Piece, RoadInput};

/// Options of the simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimOptions {
    /// Grid step, s; `None` chooses `radians_per_step / ω_max` from a bound on the fastest
    /// mode and the road frequency.
    pub step: Option<f64>,
    /// Largest phase advance of the fastest component per step, rad (default 1.8).
    pub radians_per_step: f64,
    /// Simulated time after which an undecayed response is an error, s (default 600).
    pub max_time: f64,
}

impl Default for SimOptions {
    fn default() -> Self {
        Self { step: None, radians_per_step: 1.8, max_time: 600.0 }
    }
}

/// The largest absolute value of one output and when it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// max |y(t)| over t ≥ 0.
    pub value: f64,
    /// A time at which it is reached, s.
    pub time: f64,
}

/// The result of [`Simulator::peaks`].
#[derive(Debug, Clone, PartialEq)]
pub struct PeakResult {
    /// Per output, in the order given to the simulator.
    pub peaks: Vec<Peak>,
    /// Time at which the decay bound proved every maximum final, s.
    pub decay_time: f64,
    /// Grid steps taken.
    pub steps: usize,
    /// The grid step used, s.
    pub step: f64,
}

/// Coefficients of one segment's particular solution and of its output part.
#[derive(Debug, Clone)]
struct Particular {
    p0: DVector<f64>,
    p1: DVector<f64>,
    pc: DVector<f64>,
    ps: DVector<f64>,
    g0: Vec<f64>,
    g1: Vec<f64>,
    gc: Vec<f64>,
    gs: Vec<f64>,
    constant: bool,
}

/// A linear system with outputs, prepared for exact simulation (one per design).
#[derive(Debug, Clone)]
pub struct Simulator {
    ss: StateSpace,
    outputs: Vec<LinearOutput>,
    /// C: the outputs of the homogeneous part, column-major (outputs × states).
    c_dense: DMatrix<f64>,
    /// Cᵀ, (CA)ᵀ, (CA²)ᵀ, (CA³)ᵀ: one contiguous column per output, for exact derivatives.
    c_t: DMatrix<f64>,
    ca_t: DMatrix<f64>,
    ca2_t: DMatrix<f64>,
    ca3_t: DMatrix<f64>,
    dr: DMatrix<f64>,
    dv: DMatrix<f64>,
    a_lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
    /// `−A⁻¹B_r`: the equilibrium state per unit road level.
    equilibrium: DMatrix<f64>,
    /// `C(−A⁻¹B_r) + D_r`: the equilibrium outputs per unit road level.
    equilibrium_out: DMatrix<f64>,
    k: DMatrix<f64>,
    m_diag: DVector<f64>,
    bound_coef: Vec<f64>,
    rate_bound_coef: Vec<f64>,
    omega_bound: f64,
    opts: SimOptions,
}

impl Simulator {
    /// Prepares the mechanism and its outputs; fails if K is not positive definite.
    #[inline]
    pub fn new(
        mech: &Mechanism,
        outputs: impl FnOnce(&StateSpace) -> Vec<LinearOutput>,
        opts: SimOptions,
    ) -> Result<Self, RideError> {
        mech.validate()?;
        let n = mech.dof();
        let k = mech.stiffness_matrix();
        let cmat = mech.damping_matrix();
        let ss = mech.state_space_with(&k, &cmat);
        let outputs = outputs(&ss);
        let m_diag = DVector::from_iterator(n, mech.coordinates.iter().map(|c| c.inertia));
        let k_inv = k.clone().cholesky().ok_or_else(|| {
            RideError::InvalidModel(
                "the stiffness matrix is not positive definite: some coordinate is not held by \
                 any spring (a zero stiffness?)"
                    .into(),
            )
        })?;
        let k_inv = k_inv.inverse();
        let a_lu = ss.a.clone().lu();
        let equilibrium = -a_lu
            .solve(&ss.b_r)
            .ok_or_else(|| RideError::InvalidModel("the state matrix is singular".into()))?;
        let nout = outputs.len();
        let w = mech.roads();
        let mut c_dense = DMatrix::zeros(nout, 2 * n);
        let mut dr = DMatrix::zeros(nout, w);
        let mut dv = DMatrix::zeros(nout, w);
        for (i, o) in outputs.iter().enumerate() {
            c_dense.set_row(i, &o.c.transpose());
            dr.set_row(i, &o.d_r.transpose());
            dv.set_row(i, &o.d_v.transpose());
        }
        let ca_dense = matmul(&c_dense, &ss.a);
        let equilibrium_out = matmul(&c_dense, &equilibrium) + &dr;
        let ca2 = matmul(&ca_dense, &ss.a);
        let mut kq = vec![0.0; n];
        let mut energy_norm = |c: &[f64]| {
            let (q, v) = c.split_at(n);
            matvec(k_inv.as_slice(), q, &mut kq);
            let s: f64 = (0..n).map(|i| q[i] * kq[i] + v[i] * v[i] / m_diag[i]).sum();
            s.max(0.0).sqrt()
        };
        // y = c·e = c'·ė where c' is known, and ė obeys the same equation as e: two bounds.
        let bound_coef = outputs.iter().map(|o| energy_norm(o.c.as_slice())).collect();
        let rate_bound_coef = outputs
            .iter()
            .map(|o| o.rate.as_ref().map_or(f64::INFINITY, |r| energy_norm(r.as_slice())))
            .collect();
        // The step follows the fastest mode: √λ_max(M^{-½}KM^{-½}) for the oscillations, and a
        // Gershgorin bound of M^{-½}CM^{-½} for the fastest decay an overdamped mode can have.
        let gersh = |x: &DMatrix<f64>| {
            (0..n)
                .map(|i| {
                    (0..n).map(|j| x[(i, j)].abs() / (m_diag[i] * m_diag[j]).sqrt()).sum::<f64>()
                })
                .fold(0.0, f64::max)
        };
        let omega_bound = frequency_scale(&k, &m_diag).max(gersh(&cmat));
        if let Some(s) = opts.step {
            crate::error::positive("step", s)?;
        }
        crate::error::positive("radians_per_step", opts.radians_per_step)?;
        crate::error::positive("max_time", opts.max_time)?;
        Ok(Self {
            c_t: c_dense.transpose(),
            ca_t: ca_dense.transpose(),
            ca3_t: matmul(&ca2, &ss.a).transpose(),
            ca2_t: ca2.transpose(),
            ss,
            outputs,
            c_dense,
            dr,
            dv,
            a_lu,
            equilibrium,
            equilibrium_out,
            k,
            m_diag,
            bound_coef,
            rate_bound_coef,
            omega_bound,
            opts,
        })
    }

    /// Number of states 2n.
    pub fn states(&self) -> usize {
        self.ss.a.nrows()
    }

    /// The state-space matrices.
    pub fn state_space(&self) -> &StateSpace {
        &self.ss
    }

    /// The outputs, in order.
    pub fn outputs(&self) -> &[LinearOutput] {
        &self.outputs
    }

    /// The frequency scale of the fastest mode that sets the step, rad/s.
    pub fn omega_bound(&self) -> f64 {
        self.omega_bound
    }

    /// The grid step for a road of angular frequency `omega`, s.
    pub fn step_for(&self, omega: f64) -> f64 {
        self.opts.step.unwrap_or(self.opts.radians_per_step / self.omega_bound.max(omega))
    }

    #[inline(always)]
    fn particular(&self, pieces: &[Piece], omega: f64) -> Particular {
        let n2 = self.states();
        let w = pieces.len();
        if pieces.iter().all(Piece::is_constant) {
            // Equilibrium on constant roads: x = −A⁻¹B_r α, precomputed per design.
            let alpha = DVector::from_iterator(w, pieces.iter().map(|p| p.alpha));
            // The time-dependent parts stay empty (no allocation): `constant` guards them.
            return Particular {
                p0: &self.equilibrium * &alpha,
                p1: DVector::zeros(0),
                pc: DVector::zeros(0),
                ps: DVector::zeros(0),
                g0: (&self.equilibrium_out * &alpha).iter().copied().collect(),
                g1: Vec::new(),
                gc: Vec::new(),
                gs: Vec::new(),
                constant: true,
            };
        }
        let col = |f: &dyn Fn(&Piece) -> f64| DVector::from_iterator(w, pieces.iter().map(f));
        let (alpha, beta, gamma, eta) =
            (col(&|p| p.alpha), col(&|p| p.beta), col(&|p| p.gamma), col(&|p| p.eta));
        let solve = |rhs: DVector<f64>| self.a_lu.solve(&rhs).expect("A is invertible when K > 0");
        let br_beta = &self.ss.b_r * &beta;
        let p1 = -solve(br_beta);
        let p0 = solve(&p1 - &self.ss.b_r * &alpha - &self.ss.b_v * &beta);
        let harmonic = gamma.iter().chain(eta.iter()).any(|&v| v != 0.0);
        let (pc, ps) = if harmonic {
            let i_omega = Complex64::new(0.0, omega);
            let shifted = DMatrix::from_fn(n2, n2, |i, j| {
                let d = if i == j { i_omega } else { Complex64::new(0.0, 0.0) };
                d - Complex64::new(self.ss.a[(i, j)], 0.0)
            });
            let rho =
                DVector::from_iterator(w, pieces.iter().map(|p| Complex64::new(p.gamma, -p.eta)));
            let b = DMatrix::from_fn(n2, w, |i, j| {
                Complex64::new(self.ss.b_r[(i, j)], omega * self.ss.b_v[(i, j)])
            });
            let z = shifted.lu().solve(&(b * rho)).expect("iω is not an eigenvalue of A");
            (z.map(|c| c.re), z.map(|c| -c.im))
        } else {
            (DVector::zeros(n2), DVector::zeros(n2))
        };
        let c = &self.c_dense;
        let v = |x: DVector<f64>| x.iter().copied().collect::<Vec<f64>>();
        let g0 = v(c * &p0 + &self.dr * &alpha + &self.dv * &beta);
        let g1 = v(c * &p1 + &self.dr * &beta);
        let gc = v(c * &pc + &self.dr * &gamma + &self.dv * (&eta * omega));
        let gs = v(c * &ps + &self.dr * &eta - &self.dv * (&gamma * omega));
        let constant = pieces.iter().all(Piece::is_constant);
        Particular { p0, p1, pc, ps, g0, g1, gc, gs, constant }
    }

    /// `e ← e^{Aτ} e` by the Taylor series, for `τ` up to a few grid steps.
    #[inline(always)]
    fn advance_taylor(&self, e: &mut DVector<f64>, tau: f64, buf: &mut [DVector<f64>; 2]) {
        if tau == 0.0 {
            return;
        }
        let [term, next] = buf;
        term.copy_from(e);
        let mut small = 0;
        for k in 1..200 {
            matvec(self.ss.a.as_slice(), term.as_slice(), next.as_mut_slice());
            std::mem::swap(term, next);
            let f = tau / k as f64;
            let (mut t, mut s) = (0.0f64, 0.0f64);
            for (ei, ti) in e.as_mut_slice().iter_mut().zip(term.as_mut_slice()) {
                *ti *= f;
                *ei += *ti;
                t = t.max(ti.abs());
                s = s.max(ei.abs());
            }
            if t <= 1e-17 * s || t == 0.0 {
                small += 1;
                if small == 2 {
                    break;
                }
            } else {
                small = 0;
            }
        }
    }

    /// Event times (merged) and, for each, the active piece of every wheel shifted to it.
    fn segments(input: &RoadInput) -> Vec<(f64, Vec<Piece>)> {
        let mut times: Vec<f64> = input.wheels.iter().flatten().map(|p| p.start).collect();
        times.sort_by(f64::total_cmp);
        times.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs().max(1.0));
        times
            .into_iter()
            .map(|t| {
                let pieces = input
                    .wheels
                    .iter()
                    .zip(&input.initial)
                    .map(|(ps, &init)| {
                        match ps.iter().rposition(|p| p.start <= t + 1e-12 * t.abs().max(1.0)) {
                            Some(k) => ps[k].shifted(t - ps[k].start, input.omega),
                            None => {
                                Piece { start: t, alpha: init, beta: 0.0, gamma: 0.0, eta: 0.0 }
                            }
                        }
                    })
                    .collect();
                (t, pieces)
            })
            .collect()
    }

    fn xp(&self, p: &Particular, tau: f64, omega: f64, out: &mut DVector<f64>) {
        let (s, c) = (omega * tau).sin_cos();
        out.copy_from(&p.p0);
        if !p.constant {
            out.axpy(tau, &p.p1, 1.0);
            out.axpy(c, &p.pc, 1.0);
            out.axpy(s, &p.ps, 1.0);
        }
    }

    /// The initial equilibrium state on the roads' initial levels.
    fn initial_state(&self, input: &RoadInput) -> DVector<f64> {
        let pieces: Vec<Piece> = input
            .initial
            .iter()
            .map(|&a| Piece { start: 0.0, alpha: a, beta: 0.0, gamma: 0.0, eta: 0.0 })
            .collect();
        self.particular(&pieces, 0.0).p0
    }

    /// The continuous-time maxima of |y| of every output over t ≥ 0, starting at rest.
    ///
    /// Each output is sampled on the grid; where a sample is a discrete local maximum of |y|
    /// (segment ends count, with their one neighbour), the two steps beside it are searched
    /// on the degree-7 Hermite interpolant of the exact y and its first three derivatives.
    pub fn peaks(&self, input: &RoadInput) -> Result<PeakResult, RideError> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { self.peaks_avx2(input) };
        }
        self.peaks_impl(input)
    }

    /// [`Self::peaks_impl`] compiled for AVX2 (no FMA: the same bits as the portable path).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn peaks_avx2(&self, input: &RoadInput) -> Result<PeakResult, RideError> {
        self.peaks_impl(input)
    }

    #[inline(always)]
    fn peaks_impl(&self, input: &RoadInput) -> Result<PeakResult, RideError> {
        let n2 = self.states();
        let n = n2 / 2;
        let nout = self.outputs.len();
        let omega = input.omega;
        let dt = self.step_for(omega);
        let phi = self.transition(dt);
        let segments = Self::segments(input);
        let mut peaks = vec![Peak { value: 0.0, time: 0.0 }; nout];
        let mut x = self.initial_state(input);
        // Before the first event the car rests in equilibrium: its outputs count too.
        let rest_rate = vec![0.0; input.initial.len()];
        for (pk, o) in peaks.iter_mut().zip(&self.outputs) {
            pk.value = o.eval(&x, &input.initial, &rest_rate).abs();
        }
        let mut es = [DVector::zeros(n2), DVector::zeros(n2), DVector::zeros(n2)];
        let mut ys = [vec![0.0; nout], vec![0.0; nout], vec![0.0; nout]];
        let mut taus = [0.0; 3];
        let mut xp = DVector::zeros(n2);
        let mut buf = [DVector::zeros(n2), DVector::zeros(n2)];
        let mut steps = 0usize;
        let last = segments.len() - 1;
        for (k, (t0, pieces)) in segments.iter().enumerate() {
            let t0 = *t0;
            let p = self.particular(pieces, omega);
            self.xp(&p, 0.0, omega, &mut xp);
            es[0].copy_from(&x);
            es[0] -= &xp;
            let length = if k < last { segments[k + 1].0 - t0 } else { f64::INFINITY };
            let scan = Scan { sim: self, p: &p, omega, t0 };
            scan.outputs(&es[0], 0.0, &mut ys[0]);
            for (pk, &y) in peaks.iter_mut().zip(&ys[0]) {
                update(pk, y, t0);
            }
            let mut m = 0usize; // index of the newest sample in this segment
            loop {
                let (cur, new) = (m % 3, (m + 1) % 3);
                let h = (length - taus[cur]).min(dt);
                let [a, b, c] = &mut es;
                let (src, dst) = match (cur, new) {
                    (0, 1) => (&*a, b),
                    (1, 2) => (&*b, c),
                    _ => (&*c, a),
                };
                if h == dt {
                    matvec(phi.as_slice(), src.as_slice(), dst.as_mut_slice());
                } else {
                    dst.copy_from(src);
                    self.advance_taylor(dst, h, &mut buf);
                }
                steps += 1;
                m += 1;
                taus[new] = taus[cur] + h;
                let [y_a, y_b, y_c] = &mut ys;
                let y_new = match new {
                    0 => y_a,
                    1 => y_b,
                    _ => y_c,
                };
                scan.outputs(&es[new], taus[new], y_new);
                for (pk, &y) in peaks.iter_mut().zip(&ys[new]) {
                    update(pk, y, t0 + taus[new]);
                }
                // Sample m−1 is now known with both neighbours (or is the segment start).
                let mid = (m - 1) % 3;
                for j in 0..nout {
                    let ym = ys[mid][j].abs();
                    if ym < REFINE_FRACTION * peaks[j].value || ym < ys[new][j].abs() {
                        continue;
                    }
                    if m >= 2 {
                        let prev = (m - 2) % 3;
                        if ym < ys[prev][j].abs() {
                            continue;
                        }
                        scan.refine(
                            j,
                            (&es[prev], taus[prev]),
                            (&es[mid], taus[mid]),
                            &mut peaks[j],
                        );
                    }
                    scan.refine(j, (&es[mid], taus[mid]), (&es[new], taus[new]), &mut peaks[j]);
                }
                let ended = if k < last {
                    taus[new] >= length
                } else if !m.is_multiple_of(4) {
                    // The decay bound costs two quadratic forms: test every fourth sample.
                    false
                } else {
                    debug_assert!(p.constant, "the last piece of every road is constant");
                    let amp = self.energy2(es[new].as_slice(), n).max(0.0).sqrt();
                    matvec(self.ss.a.as_slice(), es[new].as_slice(), buf[0].as_mut_slice());
                    let rate_amp = self.energy2(buf[0].as_slice(), n).max(0.0).sqrt();
                    let done = (0..nout).all(|j| {
                        let b = (self.bound_coef[j] * amp).min(self.rate_bound_coef[j] * rate_amp);
                        p.g0[j].abs() + b <= peaks[j].value
                    });
                    if !done && t0 + taus[new] > self.opts.max_time {
                        return Err(RideError::NotDecayed { max_time: self.opts.max_time });
                    }
                    done
                };
                if ended {
                    // The newest sample has one neighbour: it may end a rise that peaked
                    // inside the last step.
                    let prev = (m - 1) % 3;
                    for j in 0..nout {
                        if ys[new][j].abs() >= ys[prev][j].abs()
                            && ys[new][j].abs() >= REFINE_FRACTION * peaks[j].value
                        {
                            scan.refine(
                                j,
                                (&es[prev], taus[prev]),
                                (&es[new], taus[new]),
                                &mut peaks[j],
                            );
                        }
                    }
                    if k == last {
                        return Ok(PeakResult {
                            peaks,
                            decay_time: t0 + taus[new],
                            steps,
                            step: dt,
                        });
                    }
                    self.xp(&p, length, omega, &mut xp);
                    x.copy_from(&es[new]);
                    x += &xp;
                    taus = [0.0; 3];
                    break;
                }
            }
        }
        unreachable!("the last segment returns")
    }

    /// Samples every state, road input and output at `t = 0, Δ, 2Δ, …, ≤ t_end`.
    pub fn history(
        &self,
        input: &RoadInput,
        sample: f64,
        t_end: f64,
    ) -> Result<History, RideError> {
        crate::error::positive("sample step", sample)?;
        crate::error::positive("duration", t_end)?;
        let n2 = self.states();
        let omega = input.omega;
        let segments = Self::segments(input);
        let phi = self.transition(sample);
        let count = (t_end / sample + 1e-9).floor() as usize + 1;
        let mut hist = History { time: Vec::with_capacity(count), ..History::default() };
        let mut x = self.initial_state(input);
        let mut e = DVector::zeros(n2);
        let mut tmp = DVector::zeros(n2);
        let mut xp = DVector::zeros(n2);
        let mut buf = [DVector::zeros(n2), DVector::zeros(n2)];
        let w = input.wheels.len();
        // Segment k covers [segments[k].0, segments[k+1].0); before segment 0 the car rests.
        let mut seg: Option<(usize, Particular)> = None;
        let mut t_cur = 0.0;
        for i in 0..count {
            let t = i as f64 * sample;
            loop {
                let next = match &seg {
                    None => 0,
                    Some((k, _)) => k + 1,
                };
                if next < segments.len() && segments[next].0 <= t + 1e-12 {
                    // Carry the state to the event, then switch particular solutions.
                    let te = segments[next].0;
                    if let Some((k, p)) = &seg {
                        self.propagate(&mut e, te - t_cur, sample, &phi, &mut tmp, &mut buf);
                        self.xp(p, te - segments[*k].0, omega, &mut xp);
                        x.copy_from(&e);
                        x += &xp;
                    }
                    let p = self.particular(&segments[next].1, omega);
                    self.xp(&p, 0.0, omega, &mut xp);
                    e.copy_from(&x);
                    e -= &xp;
                    t_cur = te;
                    seg = Some((next, p));
                } else {
                    break;
                }
            }
            if let Some((k, p)) = &seg {
                self.propagate(&mut e, t - t_cur, sample, &phi, &mut tmp, &mut buf);
                t_cur = t;
                self.xp(p, t - segments[*k].0, omega, &mut xp);
                x.copy_from(&e);
                x += &xp;
            }
            let (r, rd): (Vec<f64>, Vec<f64>) = (0..w).map(|wi| input.eval(wi, t)).unzip();
            hist.time.push(t);
            hist.outputs.push(self.outputs.iter().map(|o| o.eval(&x, &r, &rd)).collect());
            hist.states.push(x.iter().copied().collect());
            hist.road.push(r);
            hist.road_rate.push(rd);
        }
        Ok(hist)
    }

    /// `Φ = e^{A dt}`, computed on the balanced matrix `D A D⁻¹` (positions scaled by the
    /// frequency bound), whose norm is close to its spectral radius: fewer squarings, and
    /// the same result `D⁻¹ e^{D A D⁻¹ dt} D`.
    #[inline(always)]
    pub fn transition(&self, dt: f64) -> DMatrix<f64> {
        let n2 = self.states();
        let n = n2 / 2;
        let s = self.omega_bound.max(1e-300);
        let scale = |i: usize| if i < n { s } else { 1.0 };
        let balanced =
            DMatrix::from_fn(n2, n2, |i, j| self.ss.a[(i, j)] * scale(i) / scale(j) * dt);
        let e = expm(&balanced);
        DMatrix::from_fn(n2, n2, |i, j| e[(i, j)] * scale(j) / scale(i))
    }

    /// `2E = qᵀKq + q̇ᵀMq̇` of a homogeneous state.
    #[inline(always)]
    fn energy2(&self, e: &[f64], n: usize) -> f64 {
        let (q, v) = e.split_at(n);
        let k = self.k.as_slice();
        let mut s = 0.0;
        for j in 0..n {
            let col = &k[j * n..(j + 1) * n];
            let kq: f64 = col.iter().zip(q).map(|(a, b)| a * b).sum();
            s += kq * q[j] + self.m_diag[j] * v[j] * v[j];
        }
        s
    }

    fn propagate(
        &self,
        e: &mut DVector<f64>,
        mut tau: f64,
        sample: f64,
        phi: &DMatrix<f64>,
        tmp: &mut DVector<f64>,
        buf: &mut [DVector<f64>; 2],
    ) {
        while tau >= sample * (1.0 - 1e-9) {
            matvec(phi.as_slice(), e.as_slice(), tmp.as_mut_slice());
            std::mem::swap(e, tmp);
            tau -= sample;
        }
        if tau > 0.0 {
            self.advance_taylor(e, tau, buf);
        }
    }
}

/// 5 % above the largest undamped natural frequency √λ_max(M^{-½}KM^{-½}), rad/s, by power
/// iteration (the Rayleigh quotient converges from below; the margin covers the rest).
fn frequency_scale(k: &DMatrix<f64>, m: &DVector<f64>) -> f64 {
    let n = m.len();
    let kt = DMatrix::from_fn(n, n, |i, j| k[(i, j)] / (m[i] * m[j]).sqrt());
    let mut v = DVector::from_fn(n, |i, _| 1.0 + 0.01 * i as f64);
    let mut lambda = 0.0;
    let mut w = DVector::zeros(n);
    for _ in 0..40 {
        matvec(kt.as_slice(), v.as_slice(), w.as_mut_slice());
        let next = v.dot(&w) / v.dot(&v);
        v.copy_from(&w);
        v /= w.norm();
        if (next - lambda).abs() <= 1e-3 * next {
            lambda = next;
            break;
        }
        lambda = next;
    }
    1.05 * lambda.max(0.0).sqrt()
}

/// Output evaluation on one segment: homogeneous part from the state, analytic part from the
/// particular solution.
struct Scan<'a> {
    sim: &'a Simulator,
    p: &'a Particular,
    omega: f64,
    t0: f64,
}

impl Scan<'_> {
    /// All outputs y at segment time τ.
    #[inline(always)]
    fn outputs(&self, e: &DVector<f64>, tau: f64, y: &mut [f64]) {
        let p = self.p;
        matvec(self.sim.c_dense.as_slice(), e.as_slice(), y);
        if p.constant {
            for (yj, g) in y.iter_mut().zip(&p.g0) {
                *yj += g;
            }
        } else {
            let (s, c) = (self.omega * tau).sin_cos();
            for j in 0..y.len() {
                y[j] += p.g0[j] + p.g1[j] * tau + p.gc[j] * c + p.gs[j] * s;
            }
        }
    }

    /// ẏ of output j at τ.
    #[inline]
    fn rate(&self, j: usize, e: &DVector<f64>, tau: f64) -> f64 {
        let p = self.p;
        let mut d = column_dot(&self.sim.ca_t, j, e);
        if !p.constant {
            d += p.g1[j];
            let (s, c) = (self.omega * tau).sin_cos();
            d += self.omega * (p.gs[j] * c - p.gc[j] * s);
        }
        d
    }

    /// y and its first three time derivatives for output j at τ, exactly, the k-th
    /// derivative scaled by h^k.
    fn derivatives(&self, j: usize, e: &DVector<f64>, tau: f64, h: f64) -> [f64; 4] {
        let p = self.p;
        let sim = self.sim;
        let col = |m: &DMatrix<f64>| column_dot(m, j, e);
        let mut d = [col(&sim.c_t) + p.g0[j], col(&sim.ca_t), col(&sim.ca2_t), col(&sim.ca3_t)];
        if !p.constant {
            d[0] += p.g1[j] * tau;
            d[1] += p.g1[j];
            let w = self.omega;
            let (s, c) = (w * tau).sin_cos();
            let (cos_part, sin_part) = (p.gc[j] * c + p.gs[j] * s, p.gs[j] * c - p.gc[j] * s);
            d[0] += cos_part;
            d[1] += w * sin_part;
            d[2] -= w * w * cos_part;
            d[3] -= w * w * w * sin_part;
        }
        [d[0], h * d[1], h * h * d[2], h * h * h * d[3]]
    }

    /// Searches the step between two samples for an interior peak of |y_j|.
    fn refine(&self, j: usize, a: (&DVector<f64>, f64), b: (&DVector<f64>, f64), peak: &mut Peak) {
        // Only a sign change of ẏ can hide an interior extremum: test it first, cheaply.
        if self.rate(j, a.0, a.1) * self.rate(j, b.0, b.1) >= 0.0 {
            return;
        }
        let h = b.1 - a.1;
        let da = self.derivatives(j, a.0, a.1, h);
        let db = self.derivatives(j, b.0, b.1, h);
        {
            let (v, s) = hermite_peak(da, db);
            update(peak, v, self.t0 + a.1 + s * h);
        }
    }
}

/// `m[:, j] · e` on the contiguous column (no bounds checks per element).
#[inline(always)]
fn column_dot(m: &DMatrix<f64>, j: usize, e: &DVector<f64>) -> f64 {
    let n = m.nrows();
    m.as_slice()[j * n..(j + 1) * n].iter().zip(e.as_slice()).map(|(a, b)| a * b).sum()
}

/// A sample below this fraction of the running maximum cannot hide a new maximum in the
/// steps beside it: with at most 1.8 rad of the fastest component per step a sample is at
/// least cos(0.9) = 0.62 of the peak it is next to.
const REFINE_FRACTION: f64 = 0.5;

#[inline]
fn update(p: &mut Peak, y: f64, t: f64) {
    if y.abs() > p.value {
        p.value = y.abs();
        p.time = t;
    }
}

/// Largest |p(s)| on s ∈ [0, 1] of the degree-7 Hermite interpolant of p and its first three
/// derivatives at 0 and 1 (the k-th derivative already scaled by h^k), and where; p' changes
/// sign on the interval.
fn hermite_peak(a: [f64; 4], b: [f64; 4]) -> (f64, f64) {
    let (c0, c1, c2, c3) = (a[0], a[1], a[2] / 2.0, a[3] / 6.0);
    let r0 = b[0] - (c0 + c1 + c2 + c3);
    let r1 = b[1] - (c1 + 2.0 * c2 + 3.0 * c3);
    let r2 = b[2] - (2.0 * c2 + 6.0 * c3);
    let r3 = b[3] - 6.0 * c3;
    // The inverse of the end conditions on c4..c7: rows p, p', p'', p''' at s = 1.
    let c4 = 35.0 * r0 - 15.0 * r1 + 2.5 * r2 - r3 / 6.0;
    let c5 = -84.0 * r0 + 39.0 * r1 - 7.0 * r2 + r3 / 2.0;
    let c6 = 70.0 * r0 - 34.0 * r1 + 6.5 * r2 - r3 / 2.0;
    let c7 = -20.0 * r0 + 10.0 * r1 - 2.0 * r2 + r3 / 6.0;
    let c = [c0, c1, c2, c3, c4, c5, c6, c7];
    let p = |s: f64| c.iter().rev().fold(0.0, |acc, ck| acc * s + ck);
    let dp = |s: f64| (1..8).rev().fold(0.0, |acc, k| acc * s + k as f64 * c[k]);
    let ddp = |s: f64| (2..8).rev().fold(0.0, |acc, k| acc * s + (k * (k - 1)) as f64 * c[k]);
    // Safeguarded Newton on p' = 0 inside the bracket [0, 1] where p' changes sign.
    let (mut lo, mut hi) = (0.0, 1.0);
    let up = dp(lo) > 0.0;
    let (d0, d1) = (a[1], b[1]);
    let mut s = d0 / (d0 - d1);
    for _ in 0..50 {
        let d = dp(s);
        if (d > 0.0) == up {
            lo = s;
        } else {
            hi = s;
        }
        let dd = ddp(s);
        let newton = s - d / dd;
        let next = if dd != 0.0 && newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
        if (next - s).abs() <= 1e-12 {
            s = next;
            break;
        }
        s = next;
    }
    (p(s).abs(), s)
}

/// Sampled time histories from [`Simulator::history`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    /// Sample times, s.
    pub time: Vec<f64>,
    /// The state x = [q; q̇] at each time.
    pub states: Vec<Vec<f64>>,
    /// Road displacement per wheel, m.
    pub road: Vec<Vec<f64>>,
    /// Road velocity per wheel, m/s.
    pub road_rate: Vec<Vec<f64>>,
    /// Every output at each time.
    pub outputs: Vec<Vec<f64>>,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// p(s) = 1 − (s − 0.3)² + 0.5 (s − 0.3)⁴ s³ in powers of s, peak 1 at s = 0.3.
    fn test_poly() -> [f64; 8] {
        let mut c = [0.91, 0.6, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        // (s − 0.3)⁴ = s⁴ − 1.2 s³ + 0.54 s² − 0.108 s + 0.0081, times 0.5 s³.
        for (i, b) in [0.0081, -0.108, 0.54, -1.2, 1.0].iter().enumerate() {
            c[i + 3] += 0.5 * b;
        }
        c
    }

    fn derivative(c: &[f64; 8], s: f64, k: usize) -> f64 {
        (k..8)
            .map(|i| {
                c[i] * ((i - k + 1)..=i).map(|x| x as f64).product::<f64>() * s.powi((i - k) as i32)
            })
            .sum()
    }

    #[test]
    fn hermite_peak_is_exact_for_polynomials_up_to_degree_7() {
        let c = test_poly();
        let f = |s: f64| 1.0 - (s - 0.3f64).powi(2) + 0.5 * (s - 0.3f64).powi(4) * s.powi(3);
        assert!((derivative(&c, 0.7, 0) - f(0.7)).abs() < 1e-14);
        let at = |s: f64| std::array::from_fn(|k| derivative(&c, s, k));
        let (v, s) = hermite_peak(at(0.0), at(1.0));
        assert!((v - 1.0).abs() < 1e-13 && (s - 0.3).abs() < 1e-9, "{v} at {s}");
    }
}
