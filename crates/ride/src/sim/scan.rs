//! The scan for continuous-time maxima over one segment's grid.
//!
//! Each output is sampled on the grid; where a sample is a discrete local maximum of |y|
//! (segment ends count, with their one neighbour), the steps beside it are searched on the
//! degree-7 Hermite interpolant of the exact y and its first three derivatives
//! ([`crate::sim::hermite`]). A [`Window`] holds the last three samples of the grid.

use crate::linear::{mul, Mat};
use crate::sim::hermite::hermite_peak;
use crate::sim::particular::Particular;

/// The largest absolute value of one output and when it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// max |y(t)| over t ≥ 0.
    pub value: f64,
    /// A time at which it is reached, s.
    pub time: f64,
}

impl Peak {
    /// Keeps the larger of the peak and |y| at time `t`.
    #[inline(always)]
    pub fn update(&mut self, y: f64, t: f64) {
        if y.abs() > self.value {
            self.value = y.abs();
            self.time = t;
        }
    }
}

/// A sample below this fraction of the running maximum cannot hide a new maximum in the
/// steps beside it: with at most 1.8 rad of the fastest component per step a sample is at
/// least cos(0.9) = 0.62 of the peak it is next to.
pub const REFINE_FRACTION: f64 = 0.5;

/// One grid sample: the homogeneous state, every output, the time into the segment.
#[derive(Debug, Clone, Copy)]
pub struct Sample<const S: usize, const O: usize> {
    /// Homogeneous state e.
    pub e: [f64; S],
    /// Every output y.
    pub y: [f64; O],
    /// Time since the segment's start τ, s.
    pub tau: f64,
    /// `(sin ωτ, cos ωτ)` of the segment's road frequency ω, formed once per sample.
    pub trig: (f64, f64),
}

/// The last three samples of a segment's grid: the one before the middle, the middle (the
/// candidate peak), and the newest. A sample is written once, into the oldest slot.
pub struct Window<const S: usize, const O: usize> {
    slots: [Sample<S, O>; 3],
    newest: usize,
    len: usize,
}

impl<const S: usize, const O: usize> Window<S, O> {
    /// A window holding the segment's first sample.
    #[inline(always)]
    pub fn new(first: Sample<S, O>) -> Self {
        Self { slots: [first; 3], newest: 0, len: 1 }
    }

    /// The newest sample.
    pub fn newest(&self) -> &Sample<S, O> {
        &self.slots[self.newest]
    }

    /// The sample before the newest (there is one after the first push).
    pub fn middle(&self) -> &Sample<S, O> {
        &self.slots[(self.newest + 2) % 3]
    }

    /// The sample before the middle, once the window holds three.
    pub fn previous(&self) -> Option<&Sample<S, O>> {
        (self.len >= 3).then(|| &self.slots[(self.newest + 1) % 3])
    }

    /// The newest sample and the slot of the oldest, which the next sample overwrites;
    /// [`Self::commit`] then makes that slot the newest.
    #[inline(always)]
    pub fn next_slot(&mut self) -> (&Sample<S, O>, &mut Sample<S, O>) {
        let target = (self.newest + 1) % 3;
        if target > self.newest {
            let (a, b) = self.slots.split_at_mut(target);
            (&a[self.newest], &mut b[0])
        } else {
            let (a, b) = self.slots.split_at_mut(self.newest);
            (&b[0], &mut a[target])
        }
    }

    /// Makes the slot written through [`Self::next_slot`] the newest sample.
    #[inline(always)]
    pub fn commit(&mut self) {
        self.newest = (self.newest + 1) % 3;
        self.len = (self.len + 1).min(3);
    }
}

/// The outputs and their exact derivatives on one segment: the homogeneous part from the
/// state through the rows `c, cA, cA², cA³` of each output, the analytic part from the
/// particular solution.
pub struct Scan<'a, const S: usize, const O: usize> {
    /// Per output, the rows c, cA, cA², cA³ side by side.
    pub deriv: &'a [Mat<4, S>; O],
    /// The output matrix C, column-major (for all outputs at once).
    pub c: &'a Mat<O, S>,
    /// The segment's particular solution.
    pub p: &'a Particular<S, O>,
    /// The road frequency ω, rad/s.
    pub omega: f64,
    /// The segment's start time, s.
    pub t0: f64,
}

impl<const S: usize, const O: usize> Scan<'_, S, O> {
    /// The sample at segment time τ of the homogeneous state `e`: all outputs.
    #[inline(always)]
    pub fn sample(&self, e: &[f64; S], tau: f64) -> Sample<S, O> {
        let mut s = Sample { e: *e, y: [0.0; O], tau, trig: (0.0, 1.0) };
        self.fill(&mut s);
        s
    }

    /// Fills the outputs and the phase of a sample whose `e` and `tau` are set.
    #[inline(always)]
    pub fn fill(&self, sample: &mut Sample<S, O>) {
        let p = self.p;
        let mut y = mul(self.c, &sample.e);
        if p.constant {
            for (yj, g) in y.iter_mut().zip(&p.g0) {
                *yj += g;
            }
        } else {
            let tau = sample.tau;
            let (s, c) = (self.omega * tau).sin_cos();
            sample.trig = (s, c);
            for j in 0..O {
                y[j] += p.g0[j] + p.g1[j] * tau + p.gc[j] * c + p.gs[j] * s;
            }
        }
        sample.y = y;
    }

    /// `(c·e, cA·e, cA²·e, cA³·e)` of output j: the homogeneous part of y and its first three
    /// derivatives.
    #[inline(always)]
    fn homogeneous(&self, j: usize, e: &[f64; S]) -> [f64; 4] {
        mul(&self.deriv[j], e)
    }

    /// ẏ of output j at a sample (only the cA row is formed).
    #[inline(always)]
    fn rate(&self, j: usize, a: &Sample<S, O>) -> f64 {
        let p = self.p;
        let mut rate = self.homogeneous(j, &a.e)[1];
        if !p.constant {
            rate += p.g1[j];
            let (s, c) = a.trig;
            rate += self.omega * (p.gs[j] * c - p.gc[j] * s);
        }
        rate
    }

    /// y and its first three time derivatives for output j at a sample, exactly, the k-th
    /// derivative scaled by h^k.
    #[inline(always)]
    fn derivatives(&self, j: usize, a: &Sample<S, O>, h: f64) -> [f64; 4] {
        let p = self.p;
        let mut d = self.homogeneous(j, &a.e);
        d[0] += p.g0[j];
        if !p.constant {
            d[0] += p.g1[j] * a.tau;
            d[1] += p.g1[j];
            let w = self.omega;
            let (s, c) = a.trig;
            let (cos_part, sin_part) = (p.gc[j] * c + p.gs[j] * s, p.gs[j] * c - p.gc[j] * s);
            d[0] += cos_part;
            d[1] += w * sin_part;
            d[2] -= w * w * cos_part;
            d[3] -= w * w * w * sin_part;
        }
        [d[0], h * d[1], h * h * d[2], h * h * h * d[3]]
    }

    /// Searches the step between samples `a` and `b` for an interior peak of |y_j|.
    #[inline(always)]
    pub fn refine(&self, j: usize, a: &Sample<S, O>, b: &Sample<S, O>, peak: &mut Peak) {
        // Only a sign change of ẏ can hide an interior extremum: test it first, cheaply.
        if self.rate(j, a) * self.rate(j, b) >= 0.0 {
            return;
        }
        let h = b.tau - a.tau;
        let (v, s) = hermite_peak(self.derivatives(j, a, h), self.derivatives(j, b, h));
        peak.update(v, self.t0 + a.tau + s * h);
    }

    /// The outputs not in `skip` at segment time τ of the homogeneous state `e`, one dot
    /// product each, into `y` (the skipped entries are left as they are). For a constant
    /// segment only.
    #[inline(always)]
    pub fn outputs_of(&self, e: &[f64; S], skip: &[bool; O], y: &mut [f64; O]) {
        debug_assert!(self.p.constant);
        for j in (0..O).filter(|&j| !skip[j]) {
            let d = &self.deriv[j];
            let mut v = 0.0;
            for k in 0..S {
                v += d[k][0] * e[k];
            }
            y[j] = v + self.p.g0[j];
        }
    }

    /// Refines around the middle sample of `w` wherever it is a discrete local maximum of
    /// |y_j| not below [`REFINE_FRACTION`] of the running maximum; outputs in `skip` are
    /// left alone.
    #[inline(always)]
    pub fn refine_middle(&self, w: &Window<S, O>, peaks: &mut [Peak; O], skip: &[bool; O]) {
        let (mid, new) = (w.middle(), w.newest());
        let prev = w.previous();
        for j in 0..O {
            if skip[j] {
                continue;
            }
            let ym = mid.y[j].abs();
            if ym < REFINE_FRACTION * peaks[j].value || ym < new.y[j].abs() {
                continue;
            }
            if let Some(prev) = prev {
                if ym < prev.y[j].abs() {
                    continue;
                }
                self.refine(j, prev, mid, &mut peaks[j]);
            }
            self.refine(j, mid, new, &mut peaks[j]);
        }
    }

    /// At a segment's end the newest sample has one neighbour: it may end a rise that
    /// peaked inside the last step. Outputs in `skip` are left alone.
    #[inline(always)]
    pub fn refine_end(&self, w: &Window<S, O>, peaks: &mut [Peak; O], skip: &[bool; O]) {
        let (mid, new) = (w.middle(), w.newest());
        for j in 0..O {
            if !skip[j]
                && new.y[j].abs() >= mid.y[j].abs()
                && new.y[j].abs() >= REFINE_FRACTION * peaks[j].value
            {
                self.refine(j, mid, new, &mut peaks[j]);
            }
        }
    }
}
