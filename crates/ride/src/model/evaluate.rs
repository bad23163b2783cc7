//! A model on a road of a given shape: its peak metrics (SPEC §3, §8) and its time-domain
//! comfort (ISO 2631-1 §6), each family by its own fixed-size simulator.
//!
//! Road inputs: the quarter car's wheel meets the road at t = 0; the half car's front wheel
//! at 0 and its rear wheel `(a+b)/v` later, both on one track; the full cars' wheels as
//! SPEC §2 says (FR 0, FL d/v, RR (a+b)/v, RL (a+b+d)/v on a road of one track; on a
//! profile of two tracks each side on its own, the rear `(a+b)/v` later). A quarter or half
//! car drives one track: a two-track profile is an input error.

use crate::comfort::{TimeComfort, COMFORT_TAIL};
use crate::elements::Mechanism;
use crate::error::RideError;
use crate::model::{Family, Model, Parameter, PeakMetric, Signal};
use crate::outputs::Output;
use crate::road::{Road, RoadInput, Track};
use crate::sim::{Peak, PeakResult, SimOptions, Simulator};
use crate::weighting::Weighting;

/// Most outputs of any family (the paper's car: 15 and `BA`).
pub(crate) const MAX_OUTPUTS: usize = 16;

/// Runs `$body` with the family's simulator sizes as the const generics `N, S, O, W` of
/// the function `$f`: the one monomorphised evaluator per family.
macro_rules! by_family {
    ($family:expr, $f:ident($($arg:expr),*)) => {
        match $family {
            Family::Quarter => $f::<2, 4, 4, 1>($($arg),*),
            Family::Half => $f::<4, 8, 8, 2>($($arg),*),
            Family::Full => $f::<7, 14, 15, 4>($($arg),*),
            Family::FullSeat => $f::<8, 16, 16, 4>($($arg),*),
        }
    };
}
pub(crate) use by_family;

/// The family's outputs as the simulator's, in [`Family::outputs`]'s order.
#[inline(always)]
pub(crate) fn outputs_of<const O: usize>(family: Family) -> [Output; O] {
    let signals = family.outputs();
    debug_assert_eq!(signals.len(), O);
    let (first, wheels) = (family.first_wheel(), family.wheels());
    let seat = family.seat().unwrap_or(0);
    std::array::from_fn(|j| signals[j].output(first, wheels, seat))
}

/// The peaks of every output of a mechanism on a road input, by the simulator of `N`
/// coordinates, `O` outputs and `W` roads, compiled for AVX2 where the CPU has it (no FMA:
/// the same bits as the portable build).
#[inline(always)]
pub(crate) fn peaks_of<const N: usize, const S: usize, const O: usize, const W: usize>(
    mech: &Mechanism,
    outputs: &[Output; O],
    input: &RoadInput,
    opts: SimOptions,
) -> Result<PeakResult<O>, RideError> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2, checked just above.
        return unsafe { peaks_avx2::<N, S, O, W>(mech, outputs, input, opts) };
    }
    peaks_inline::<N, S, O, W>(mech, outputs, input, opts)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn peaks_avx2<const N: usize, const S: usize, const O: usize, const W: usize>(
    mech: &Mechanism,
    outputs: &[Output; O],
    input: &RoadInput,
    opts: SimOptions,
) -> Result<PeakResult<O>, RideError> {
    peaks_inline::<N, S, O, W>(mech, outputs, input, opts)
}

#[inline(always)]
fn peaks_inline<const N: usize, const S: usize, const O: usize, const W: usize>(
    mech: &Mechanism,
    outputs: &[Output; O],
    input: &RoadInput,
    opts: SimOptions,
) -> Result<PeakResult<O>, RideError> {
    // The simulator (up to 18 kB) is used where it was built: `?` would copy it out first.
    let built = Simulator::<N, S, O, W>::new(mech, outputs, opts);
    match &built {
        Ok(sim) => sim.peaks(input),
        Err(e) => Err(e.clone()),
    }
}

/// A model's peaks on a road: every output's and the family's metrics (SPEC §3: the
/// accelerations' own, the sums over the wheels of TF, TV, SD).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelPeaks {
    family: Family,
    peaks: [Peak; MAX_OUTPUTS],
    metrics: [f64; PeakMetric::ALL.len()],
    /// Time after which no metric can change, s.
    pub decay_time: f64,
    /// Grid step, s.
    pub step: f64,
    /// Grid steps taken.
    pub steps: usize,
}

impl ModelPeaks {
    pub(crate) fn new<const O: usize>(family: Family, r: &PeakResult<O>) -> Self {
        let mut peaks = [Peak { value: 0.0, time: 0.0 }; MAX_OUTPUTS];
        peaks[..O].copy_from_slice(&r.peaks);
        let mut metrics = [0.0; PeakMetric::ALL.len()];
        for (v, &m) in metrics.iter_mut().zip(family.peak_metrics()) {
            *v = family
                .outputs()
                .iter()
                .zip(&r.peaks)
                .filter(|(s, _)| s.metric() == Some(m))
                .map(|(_, p)| p.value)
                .sum();
        }
        Self { family, peaks, metrics, decay_time: r.decay_time, step: r.step, steps: r.steps }
    }

    /// The family.
    pub fn family(&self) -> Family {
        self.family
    }

    /// The value of a metric, if the family has it.
    pub fn metric(&self, m: PeakMetric) -> Option<f64> {
        let k = self.family.peak_metrics().iter().position(|x| *x == m)?;
        Some(self.metrics[k])
    }

    /// The family's metrics with their values, in file order.
    pub fn metrics(&self) -> impl Iterator<Item = (PeakMetric, f64)> + '_ {
        self.family.peak_metrics().iter().copied().zip(self.metrics)
    }

    /// The peak of one output, if the family has it.
    pub fn peak(&self, s: Signal) -> Option<Peak> {
        let k = self.family.outputs().iter().position(|x| *x == s)?;
        Some(self.peaks[k])
    }

    /// Every output with its peak, in [`Family::outputs`]'s order.
    pub fn peaks(&self) -> impl Iterator<Item = (Signal, Peak)> + '_ {
        self.family.outputs().iter().copied().zip(self.peaks)
    }
}

/// A model's time-domain comfort on a road: that of the Wk-weighted seat acceleration where
/// it has a seat, else of the body's heave acceleration (named so: `aw_BA`, `VDV_BA`, …).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelComfort {
    /// The acceleration weighted: SA or BA.
    pub signal: PeakMetric,
    /// aw, VDV, MTVV and the crest factor.
    pub values: TimeComfort,
}

impl ModelComfort {
    /// The codes of [`TimeComfort::to_array`]'s values for this signal: `aw_SA`, `VDV_SA`,
    /// `MTVV_SA`, `CF_SA` (or `_BA`).
    pub fn codes(&self) -> [String; 4] {
        Self::codes_of(self.signal)
    }

    /// The codes of a run's comfort values for the weighted acceleration `signal`.
    pub fn codes_of(signal: PeakMetric) -> [String; 4] {
        ["aw", "VDV", "MTVV", "CF"].map(|c| format!("{c}_{}", signal.code()))
    }
}

impl Model {
    /// The road inputs of this model's wheels (see the module's docs).
    pub fn road_input(&self, road: &Road) -> Result<RoadInput, RideError> {
        let v = road.speed;
        let f = self.family;
        if road.is_two_track() && f.tracks() == 1 {
            return Err(RideError::InvalidRoad(format!(
                "model {f} drives one track: give a profile of one track (distance,height), \
                 not of two (distance,left,right)"
            )));
        }
        Ok(match f {
            Family::Quarter => road.input_at(&[(0.0, Track::Right)]),
            Family::Half => {
                road.input_at(&[(0.0, Track::Right), (self.wheelbase() / v, Track::Right)])
            }
            _ => {
                let (d, l) = (self.v(Parameter::TrackWidth), self.wheelbase());
                let delays = if road.is_two_track() {
                    [0.0, 0.0, l / v, l / v]
                } else {
                    [0.0, d / v, l / v, (l + d) / v]
                };
                let sides = [Track::Right, Track::Left, Track::Right, Track::Left];
                road.input_at(&[0, 1, 2, 3].map(|w| (delays[w], sides[w])))
            }
        })
    }

    /// The model checked and its road checked and turned into wheel inputs.
    fn prepared(&self, road: &Road) -> Result<RoadInput, RideError> {
        self.validate()?;
        road.validate(self.v(Parameter::TyreDamping))?;
        self.road_input(road)
    }

    /// The peak of every output and the family's peak metrics on a road, exact in
    /// continuous time (SPEC §3).
    pub fn peaks(&self, road: &Road, opts: SimOptions) -> Result<ModelPeaks, RideError> {
        let input = self.prepared(road)?;
        let mech = self.mechanism();
        let f = self.family;
        fn run<const N: usize, const S: usize, const O: usize, const W: usize>(
            f: Family,
            mech: &Mechanism,
            input: &RoadInput,
            opts: SimOptions,
        ) -> Result<ModelPeaks, RideError> {
            Ok(ModelPeaks::new(f, &peaks_of::<N, S, O, W>(mech, &outputs_of::<O>(f), input, opts)?))
        }
        by_family!(f, run(f, &mech, &input, opts))
    }

    /// The weighted acceleration of [`ModelComfort`] sampled every `sample` seconds from 0
    /// to `t_end` (the Wk filter appended to the state: exact at every sample).
    pub fn weighted_acceleration(
        &self,
        road: &Road,
        sample: f64,
        t_end: f64,
    ) -> Result<Vec<f64>, RideError> {
        let input = self.prepared(road)?;
        self.weighted_on(&input, sample, t_end)
    }

    fn weighted_on(
        &self,
        input: &RoadInput,
        sample: f64,
        t_end: f64,
    ) -> Result<Vec<f64>, RideError> {
        let f = self.family;
        let signal = f.comfort_signal();
        let output = f.outputs().iter().position(|s| *s == signal).expect("every family has BA");
        fn run<const N: usize, const S: usize, const O: usize, const W: usize>(
            f: Family,
            mech: &Mechanism,
            input: &RoadInput,
            output: usize,
            (sample, t_end): (f64, f64),
        ) -> Result<Vec<f64>, RideError> {
            let sim =
                Simulator::<N, S, O, W>::new(mech, &outputs_of::<O>(f), SimOptions::default())?;
            let mut out = Vec::new();
            let filter = Weighting::Wk.state_space();
            sim.weighted_run(input, output, &filter, sample, t_end, |s| out.push(s.weighted))?;
            Ok(out)
        }
        by_family!(f, run(f, &self.mechanism(), input, output, (sample, t_end)))
    }

    /// The time-domain comfort of a run on a road (ISO 2631-1 §6): from rest until
    /// [`COMFORT_TAIL`] after the road's last event, sampled every `sample` seconds.
    pub fn comfort(&self, road: &Road, sample: f64) -> Result<ModelComfort, RideError> {
        let input = self.prepared(road)?;
        let a = self.weighted_on(&input, sample, input.last_event() + COMFORT_TAIL)?;
        let signal = self.family.comfort_signal().metric().expect("an acceleration's metric");
        Ok(ModelComfort { signal, values: TimeComfort::of_samples(&a, sample)? })
    }
}
