//! A model's sampled time history on a road, as rows of named columns: `time`, the
//! family's coordinates, its road inputs `r1`…, and its outputs ([`crate::model::Family::outputs`]).

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::model::evaluate::{by_family, outputs_of};
use crate::model::{Family, Model, PeakMetric, Signal};
use crate::road::{Road, RoadInput};
use crate::sim::{SimOptions, Simulator};

/// A sampled history of a model: one row per sample of [`ModelHistory::columns`].
#[derive(Debug, Clone, PartialEq)]
pub struct ModelHistory {
    family: Family,
    width: usize,
    values: Vec<f64>,
}

impl ModelHistory {
    /// The family.
    pub fn family(&self) -> Family {
        self.family
    }

    /// The column names: `time`, the coordinates (`z`, `theta`, … of
    /// [`Family::coordinate_names`]), `r1`… per wheel, then the outputs' codes.
    pub fn columns(family: Family) -> Vec<String> {
        let mut c = vec!["time".to_string()];
        c.extend(family.coordinate_names().iter().map(|s| s.to_string()));
        c.extend((1..=family.wheels()).map(|w| format!("r{w}")));
        c.extend(family.outputs().iter().map(|o| o.code()));
        c
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.values.len() / self.width
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Sample `k` as one row of [`ModelHistory::columns`].
    pub fn row(&self, k: usize) -> &[f64] {
        &self.values[k * self.width..(k + 1) * self.width]
    }

    /// The time of sample `k`, s.
    pub fn time(&self, k: usize) -> f64 {
        self.row(k)[0]
    }

    /// Output `s` at sample `k`, if the family has it.
    pub fn output(&self, k: usize, s: Signal) -> Option<f64> {
        let j = self.family.outputs().iter().position(|o| *o == s)?;
        Some(self.row(k)[1 + self.family.dof() + self.family.wheels() + j])
    }

    /// The time-response quantity of metric `m` at sample `k` (SPEC §5 step 6): the
    /// acceleration itself, or `Σ_i |·|` over the wheels for TF, TV, SD; `None` if the
    /// family lacks the metric.
    pub fn quantity(&self, k: usize, m: PeakMetric) -> Option<f64> {
        if !self.family.peak_metrics().contains(&m) {
            return None;
        }
        let mut of = self.family.outputs().iter().filter(|o| o.metric() == Some(m));
        if m.is_comfort() {
            return of.next().and_then(|&s| self.output(k, s));
        }
        Some(of.map(|&s| self.output(k, s).expect("the family's").abs()).sum())
    }
}

impl Model {
    /// Samples every coordinate, road input and output at `t = 0, Δ, 2Δ, …, ≤ t_end` on a
    /// road (exact at every sample; [`crate::sim::MAX_SAMPLES`] at most).
    pub fn history(&self, road: &Road, sample: f64, t_end: f64) -> Result<ModelHistory, RideError> {
        self.validate()?;
        road.validate(self.v(crate::model::Parameter::TyreDamping))?;
        let input = self.road_input(road)?;
        fn run<const N: usize, const S: usize, const O: usize, const W: usize>(
            f: Family,
            mech: &Mechanism,
            input: &RoadInput,
            (sample, t_end): (f64, f64),
        ) -> Result<ModelHistory, RideError> {
            let sim =
                Simulator::<N, S, O, W>::new(mech, &outputs_of::<O>(f), SimOptions::default())?;
            let h = sim.history(input, sample, t_end)?;
            let width = 1 + N + W + O;
            let mut values = Vec::with_capacity(width * h.time.len());
            for k in 0..h.time.len() {
                values.push(h.time[k]);
                values.extend(&h.states[k][..N]);
                values.extend(&h.road[k]);
                values.extend(&h.outputs[k]);
            }
            Ok(ModelHistory { family: f, width, values })
        }
        let f = self.family;
        by_family!(f, run(f, &self.mechanism(), &input, (sample, t_end)))
    }
}
