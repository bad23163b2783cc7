//! Sampled time histories: every state, road input and output at `t = 0, Δ, 2Δ, …`,
//! stepped exactly like the peak search (Φ for whole sample steps, the Taylor series for the
//! remainders at input events).

use crate::error::{shown, RideError};
use crate::linear::{add, mul, sub};
use crate::road::RoadInput;
use crate::sim::segments::segments;
use crate::sim::Simulator;

/// Most samples a history may hold (a million rows of a 28-column CSV are about 300 MB).
pub const MAX_SAMPLES: usize = 1_000_000;

/// Sampled time histories from [`Simulator::history`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History<const S: usize, const O: usize, const W: usize> {
    /// Sample times, s.
    pub time: Vec<f64>,
    /// The state x = [q; q̇] at each time.
    pub states: Vec<[f64; S]>,
    /// Road displacement per input, m.
    pub road: Vec<[f64; W]>,
    /// Road velocity per input, m/s.
    pub road_rate: Vec<[f64; W]>,
    /// Every output at each time.
    pub outputs: Vec<[f64; O]>,
}

impl<const N: usize, const S: usize, const O: usize, const W: usize> Simulator<N, S, O, W> {
    /// The number of samples of a history at `sample` steps up to `t_end`, or an error
    /// naming the limit.
    pub fn samples(sample: f64, t_end: f64) -> Result<usize, RideError> {
        crate::error::positive("sample step", sample)?;
        crate::error::positive("duration", t_end)?;
        let count = (t_end / sample + 1e-9).floor() + 1.0;
        if count.is_nan() || count > MAX_SAMPLES as f64 {
            return Err(RideError::WorkBudget {
                what: "samples",
                limit: MAX_SAMPLES,
                cause: format!(
                    "a duration of {} s at a sample step of {} s gives {} samples",
                    shown(t_end),
                    shown(sample),
                    shown(count)
                ),
            });
        }
        Ok(count as usize)
    }

    /// `e ← e^{Aτ} e` in whole steps of `sample` by Φ, the rest by the Taylor series.
    fn propagate(&self, e: &mut [f64; S], mut tau: f64, sample: f64, phi: &[[f64; S]; S]) {
        while tau >= sample * (1.0 - 1e-9) {
            *e = mul(phi, e);
            tau -= sample;
        }
        if tau > 0.0 {
            *e = self.advance_taylor(e, tau);
        }
    }

    /// Samples every state, road input and output at `t = 0, Δ, 2Δ, …, ≤ t_end`.
    pub fn history(
        &self,
        input: &RoadInput,
        sample: f64,
        t_end: f64,
    ) -> Result<History<S, O, W>, RideError> {
        let count = Self::samples(sample, t_end)?;
        let omega = input.omega;
        let segments = segments::<W>(input);
        let harmonic = self.harmonic(input)?;
        let phi = self.transition(sample);
        let mut hist = History {
            time: Vec::with_capacity(count),
            states: Vec::with_capacity(count),
            road: Vec::with_capacity(count),
            road_rate: Vec::with_capacity(count),
            outputs: Vec::with_capacity(count),
        };
        let mut x = self.initial_state(input);
        let mut e = [0.0; S];
        // Segment k covers [start_k, start_{k+1}); before segment 0 the car rests.
        let mut seg: Option<(usize, crate::sim::particular::Particular<S, O>)> = None;
        let mut t_cur = 0.0;
        for i in 0..count {
            let t = i as f64 * sample;
            loop {
                let next = seg.as_ref().map_or(0, |(k, _)| k + 1);
                if next >= segments.len() || segments[next].start > t + 1e-12 {
                    break;
                }
                // Carry the state to the event, then switch particular solutions.
                let te = segments[next].start;
                if let Some((k, p)) = &seg {
                    self.propagate(&mut e, te - t_cur, sample, &phi);
                    let xp = p.state(te - segments[*k].start, omega);
                    x = add(&e, &xp);
                }
                let p = self.gains.particular(&segments[next].pieces, harmonic.as_ref());
                let xp = p.state(0.0, omega);
                e = sub(&x, &xp);
                t_cur = te;
                seg = Some((next, p));
            }
            if let Some((k, p)) = &seg {
                self.propagate(&mut e, t - t_cur, sample, &phi);
                t_cur = t;
                let xp = p.state(t - segments[*k].start, omega);
                x = add(&e, &xp);
            }
            let mut r = [0.0; W];
            let mut rd = [0.0; W];
            for w in 0..W {
                (r[w], rd[w]) = input.eval(w, t);
            }
            hist.time.push(t);
            hist.outputs.push(self.outputs_at(&x, &r, &rd));
            hist.states.push(x);
            hist.road.push(r);
            hist.road_rate.push(rd);
        }
        Ok(hist)
    }
}
