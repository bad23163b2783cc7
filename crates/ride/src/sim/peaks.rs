//! The peak search over a whole road: every segment between input events on its own grid,
//! then the free decay after the last event until the decay bound proves every maximum
//! final.
//!
//! Two savings keep the error contract. After the last event the road is constant, so the
//! grid step follows the fastest mode alone, not the road's frequency (a 50 Hz bump road is
//! scanned at 1.8 rad of that frequency only while its bumps last). And an output whose
//! decay bound already lies below its maximum can never change again (the bound cannot
//! grow): it is no longer computed or refined.

use crate::error::{shown, RideError};
use crate::linear::{add, mul, sub, Mat};
use crate::road::RoadInput;
use crate::sim::particular::Harmonic;
use crate::sim::scan::{Peak, Scan, Window};
use crate::sim::segments::Segment;
use crate::sim::{PeakResult, Simulator};

/// Outputs still in play at or below this count are computed one by one (a dot product
/// each) instead of by the dense product of all.
const FEW: usize = 4;

/// One peak search in progress.
pub(crate) struct PeakSearch<'a, const N: usize, const S: usize, const O: usize, const W: usize> {
    sim: &'a Simulator<N, S, O, W>,
    input: &'a RoadInput,
    harmonic: Option<Harmonic<S, O, W>>,
    /// The grid step while the road varies, and its transition matrix.
    dt: f64,
    phi: Mat<S, S>,
    peaks: [Peak; O],
    steps: usize,
}

impl<'a, const N: usize, const S: usize, const O: usize, const W: usize>
    PeakSearch<'a, N, S, O, W>
{
    /// The grid and the maxima at rest (before the first event the car rests in
    /// equilibrium: its outputs count too).
    #[inline(always)]
    pub fn new(sim: &'a Simulator<N, S, O, W>, input: &'a RoadInput) -> Result<Self, RideError> {
        let dt = sim.step_for(input.omega);
        let mut level = [0.0; W];
        level.copy_from_slice(&input.initial[..W]);
        let rest = sim.outputs_at(&sim.initial_state(input), &level, &[0.0; W]);
        Ok(Self {
            harmonic: sim.harmonic(input)?,
            phi: sim.transition(dt),
            dt,
            peaks: rest.map(|y| Peak { value: y.abs(), time: 0.0 }),
            steps: 0,
            sim,
            input,
        })
    }

    /// The error of a run over its work budget.
    pub fn budget(&self, what: &'static str) -> RideError {
        let last = self.input.last_event();
        let reached = self.steps as f64 * self.dt;
        let cause = if what == "road events" || reached <= last {
            format!(
                "the road's inputs last {} s and the grid step is {} s (1.8 rad of the fastest mode): a slower speed, a shorter road or softer, less damped suspension shortens the run",
                shown(last),
                shown(self.dt)
            )
        } else {
            format!(
                "at a grid step of {} s (1.8 rad of the fastest mode) the response had not decayed {} s after the road's last input: the design has both very fast and very slow modes (very stiff or very strongly damped elements)",
                shown(self.dt),
                shown(reached - last)
            )
        };
        RideError::WorkBudget { what, limit: self.sim.opts.max_steps, cause }
    }

    /// The result once the decay is proven at `decay_time`.
    pub fn result(self, decay_time: f64) -> PeakResult<O> {
        PeakResult { peaks: self.peaks, decay_time, steps: self.steps, step: self.dt }
    }

    /// Counts one grid step against the budget.
    #[inline(always)]
    fn count_step(&mut self) -> Result<(), RideError> {
        self.steps += 1;
        if self.steps > self.sim.opts.max_steps {
            return Err(self.budget("grid steps"));
        }
        Ok(())
    }

    /// The homogeneous state one step of `h` after `e`: Φ for a whole step `dt`, the Taylor
    /// series for a shorter one.
    #[inline(always)]
    fn advance(&self, e: &[f64; S], h: f64, dt: f64, phi: &Mat<S, S>) -> [f64; S] {
        if h == dt {
            mul(phi, e)
        } else {
            self.sim.advance_taylor(e, h)
        }
    }

    /// Scans the segment `seg` of `length` seconds from state `x`; returns the state at its
    /// end (the start of the next segment).
    #[inline(always)]
    pub fn segment(
        &mut self,
        x: [f64; S],
        seg: &Segment<W>,
        length: f64,
    ) -> Result<[f64; S], RideError> {
        let omega = self.input.omega;
        let p = self.sim.gains.particular(&seg.pieces, self.harmonic.as_ref());
        let xp = p.state(0.0, omega);
        let e0 = sub(&x, &xp);
        let scan = Scan { deriv: &self.sim.deriv, c: &self.sim.c, p: &p, omega, t0: seg.start };
        let first = scan.sample(&e0, 0.0);
        for (pk, &y) in self.peaks.iter_mut().zip(&first.y) {
            pk.update(y, seg.start);
        }
        let mut window = Window::new(first);
        let dt = self.dt;
        loop {
            let (from, to) = window.next_slot();
            let h = (length - from.tau).min(dt);
            to.e = self.advance(&from.e, h, dt, &self.phi);
            to.tau = from.tau + h;
            scan.fill(to);
            window.commit();
            self.count_step()?;
            let newest = window.newest();
            for (pk, &y) in self.peaks.iter_mut().zip(&newest.y) {
                pk.update(y, seg.start + newest.tau);
            }
            // The middle sample is now known with both neighbours.
            scan.refine_middle(&window, &mut self.peaks, &[false; O]);
            if window.newest().tau >= length {
                scan.refine_end(&window, &mut self.peaks, &[false; O]);
                let newest = window.newest();
                let xp = p.state(length, omega);
                return Ok(add(&newest.e, &xp));
            }
        }
    }

    /// Scans the last segment (a constant road) from state `x` until the decay bound proves
    /// every maximum final; returns that time.
    #[inline(always)]
    pub fn free_decay(&mut self, x: [f64; S], seg: &Segment<W>) -> Result<f64, RideError> {
        let sim = self.sim;
        let p = sim.gains.particular(&seg.pieces, None);
        debug_assert!(p.constant, "the last piece of every road is constant");
        let e0 = sub(&x, &p.p0);
        let scan = Scan { deriv: &sim.deriv, c: &sim.c, p: &p, omega: 0.0, t0: seg.start };
        // The road no longer varies: the step follows the fastest mode alone. (The grid's Φ
        // by reference: a copy of its 2 kB cost a call to memcpy per segment.)
        let own;
        let (dt, phi) = match sim.opts.step {
            None if self.input.omega > 0.0 => {
                let dt = sim.step_for(0.0);
                own = sim.transition(dt);
                (dt, &own)
            }
            _ => (self.dt, &self.phi),
        };
        let first = scan.sample(&e0, 0.0);
        for (pk, &y) in self.peaks.iter_mut().zip(&first.y) {
            pk.update(y, seg.start);
        }
        let mut window = Window::new(first);
        let mut settled = [false; O];
        let mut open = O;
        let mut m = 0usize;
        loop {
            let (from, to) = window.next_slot();
            to.e = mul(phi, &from.e);
            to.tau = from.tau + dt;
            if open > FEW {
                scan.fill(to);
            } else {
                scan.outputs_of(&to.e, &settled, &mut to.y);
            }
            window.commit();
            // (`count_step` by its fields: `phi` may borrow the grid's.)
            self.steps += 1;
            if self.steps > sim.opts.max_steps {
                return Err(self.budget("grid steps"));
            }
            m += 1;
            let newest = window.newest();
            for j in (0..O).filter(|&j| !settled[j]) {
                self.peaks[j].update(newest.y[j], seg.start + newest.tau);
            }
            scan.refine_middle(&window, &mut self.peaks, &settled);
            // The decay bound costs two quadratic forms: test every fourth sample.
            if m.is_multiple_of(4) {
                let newest = window.newest();
                let mut value = [0.0; O];
                for (v, pk) in value.iter_mut().zip(&self.peaks) {
                    *v = pk.value;
                }
                let before = settled;
                let done = sim.decay.settle(&sim.sys, &newest.e, &p.g0, &value, &mut settled);
                // The bound covers the time from now on; the last step of an output settled
                // just now may still hide a rise that peaked inside it.
                let mut not_new = [false; O];
                for j in 0..O {
                    not_new[j] = before[j] || !settled[j];
                }
                scan.refine_end(&window, &mut self.peaks, &not_new);
                open = settled.iter().filter(|s| !**s).count();
                if done {
                    return Ok(seg.start + window.newest().tau);
                }
                if newest.tau > sim.opts.max_time {
                    return Err(RideError::NotDecayed {
                        max_time: sim.opts.max_time,
                        last_input: seg.start,
                    });
                }
            }
        }
    }
}
