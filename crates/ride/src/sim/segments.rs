//! The segments of a road input: between two input events (a piece of some wheel's road
//! starting) every input is one piece, `α + βτ + γ cos ωτ + η sin ωτ`. Events of different
//! wheels closer than 1e-12 relative are merged. Built by one merge of the per-wheel event
//! lists: linear in the number of pieces after sorting.

use crate::road::{Piece, RoadInput};

/// One segment: its start time and each road's piece, shifted to start there.
#[derive(Debug, Clone, Copy)]
pub struct Segment<const W: usize> {
    /// Start time, s.
    pub start: f64,
    /// The active piece of every road input, as a piece starting at `start`.
    pub pieces: [Piece; W],
}

fn tolerance(t: f64) -> f64 {
    1e-12 * t.abs().max(1.0)
}

/// The segments of `input` in time order (the road has `W` inputs).
#[inline(always)]
pub fn segments<const W: usize>(input: &RoadInput) -> Vec<Segment<W>> {
    let mut times: Vec<f64> = input.wheels.iter().flatten().map(|p| p.start).collect();
    times.sort_by(f64::total_cmp);
    times.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs().max(1.0));
    let mut cursor = [0usize; W];
    times
        .into_iter()
        .map(|t| {
            let pieces = std::array::from_fn(|w| {
                let ps = &input.wheels[w];
                while cursor[w] < ps.len() && ps[cursor[w]].start <= t + tolerance(t) {
                    cursor[w] += 1;
                }
                match cursor[w] {
                    0 => Piece::constant(t, input.initial[w]),
                    k => ps[k - 1].shifted(t - ps[k - 1].start, input.omega),
                }
            });
            Segment { start: t, pieces }
        })
        .collect()
}
