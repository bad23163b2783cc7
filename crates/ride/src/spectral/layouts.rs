//! Each family's spectral layout: the outputs its frequency response computes, how its
//! wheels are driven by the road's tracks, and its table of integrands for the band
//! integral — the one place where integrands are addressed by position.
//!
//! Tracks: the quarter car's one wheel on one track (`G_y = G_t |H|²`); the half car's front
//! wheel and its rear wheel `τ = (a+b)/v` later on one track (`h = H_f + e^{−jωτ} H_r`); the
//! full cars' right wheels on the right track and left wheels on the left, each rear wheel τ
//! after its front one, the tracks of coherence γ (SPEC §7).
//!
//! Integrands: an output's PSD, weighted by Wk or We or not, or its *rate*'s (`ω²` times it:
//! the PSD of its time derivative — a strut's deflection velocity from its deflection).
//! The first [`Policy::driving`] drive the quadrature's refinement; the rest, *passengers*,
//! are integrated on the same panels (see [`super::quadrature::integrate_driving`]). The
//! paper's car keeps its eighteen driving integrands of SPEC §7 as they were, so that its ten
//! metrics are what they were to the bit; its body acceleration and the deflection
//! velocities ride along. In the families without a seat the body acceleration drives (its
//! weighted value makes `av`).

use num_complex::Complex64;

use crate::model::{Family, Signal};
use crate::spectral::lanes::Lanes;

/// The quadrature's stopping rule: the summed `|K − G|` of every variance at most this
/// fraction of it. That bounds the Gauss estimates (0.75 % of an RMS value); the Kronrod
/// estimate returned is of far higher order, and its error is what the tests
/// measure: at most 1.1·10⁻⁴ of an RMS value over 1000 random designs and roads (the
/// `stochastic_accuracy` example; SPEC §7 asks 10⁻³), the same at 1 % (which made 39 % of
/// the designs on a class-C front split the panel above the wheel hop for the roll
/// acceleration's 1.1–1.4 %: 177 instead of 165 frequencies per design).
pub const VARIANCE_TOLERANCE: f64 = 1.5e-2;

/// The ISO 2631-1 weighting of an integrand.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Weight {
    /// Unweighted.
    Plain,
    /// Wk (vertical acceleration).
    Wk,
    /// We (rotational acceleration).
    We,
}

/// One integrand: the PSD of output `output` (its index in [`Layout::OUTPUTS`]), weighted
/// by `weight`, times ω² if `rate`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Integrand {
    pub output: usize,
    pub weight: Weight,
    pub rate: bool,
}

/// A family's spectral layout: `N` coordinates, `O` outputs, `W` wheels, `P` tracks, `K`
/// integrands (its table's length).
pub(crate) trait Layout<
    const N: usize,
    const O: usize,
    const W: usize,
    const P: usize,
    const K: usize,
>
{
    /// The family.
    const FAMILY: Family;
    /// The outputs of the frequency response, in order.
    const OUTPUTS: [Signal; O];
    /// The integrands, the driving ones first.
    const INTEGRANDS: [Integrand; K];
    /// How the band integral runs for a model of the family without inerters and anti-roll
    /// bars.
    const PLAIN: Policy;
    /// How it runs for one with inerters or anti-roll bars (none of which existed when the
    /// paper's car's numbers were fixed: every integrand may drive).
    const EXTENDED: Policy;

    /// The wheels' complex amplitudes under a unit harmonic on each track, `delay` the
    /// phasor `e^{−jωτ}` of the rear wheels, per lane.
    fn inputs<const L: usize>(delay: Lanes<L>) -> [[Lanes<L>; W]; P];
}

/// The scalar form of [`Layout::inputs`] (one lane).
pub(crate) fn scalar_inputs<
    Lay: Layout<N, O, W, P, K>,
    const N: usize,
    const O: usize,
    const W: usize,
    const P: usize,
    const K: usize,
>(
    delay: Complex64,
) -> [[Complex64; W]; P] {
    Lay::inputs(Lanes::new([delay.re], [delay.im]))
        .map(|t| t.map(|c| Complex64::new(c.re[0], c.im[0])))
}

/// How a layout's band integral is run: how many integrands (the first) drive the
/// quadrature's refinement, to what tolerance (the summed `|K − G|` of every driving
/// variance at most this fraction of it), and whether its panels and rules go by the exact
/// undamped modes with their modal damping ([`crate::spectral::stochastic::resonances`])
/// rather than the frequency response's estimates
/// ([`crate::spectral::FrequencyResponse::peaks`], which take a core mode's damping with the
/// leaves held — about twice the quarter car's modal damping of its body mode, which made
/// the 7-point rule look safe where it was not).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Policy {
    pub driving: usize,
    pub tolerance: f64,
    pub exact_peaks: bool,
}

/// The stopping rule where the paper's car's does not bind: measured, over random designs
/// and roads, for the worst RMS value within 10⁻⁴ of the converged reference (docs/MODEL.md).
const TIGHT: f64 = 2e-3;

const fn same(a: Signal, b: Signal) -> bool {
    use Signal::*;
    match (a, b) {
        (TyreForce(i), TyreForce(j)) | (WheelVel(i), WheelVel(j)) | (SuspDefl(i), SuspDefl(j)) => {
            i == j
        }
        (SeatAcc, SeatAcc)
        | (PitchAcc, PitchAcc)
        | (RollAcc, RollAcc)
        | (BodyAcc, BodyAcc)
        | (SeatDefl, SeatDefl) => true,
        _ => false,
    }
}

/// The integrand of `signal` among `outputs`.
const fn of(outputs: &[Signal], signal: Signal, weight: Weight, rate: bool) -> Integrand {
    let mut k = 0;
    while k < outputs.len() {
        if same(outputs[k], signal) {
            return Integrand { output: k, weight, rate };
        }
        k += 1;
    }
    panic!("an integrand of an output the layout lacks");
}

/// `O` outputs: `base`, then `extra` if any.
const fn outputs<const O: usize>(base: &[Signal], extra: Option<Signal>) -> [Signal; O] {
    let mut out = [Signal::BodyAcc; O];
    let mut k = 0;
    while k < base.len() {
        out[k] = base[k];
        k += 1;
    }
    if let Some(e) = extra {
        out[k] = e;
    }
    out
}

/// `K` integrands from `(signal, weight, rate)` triples over `outputs`.
const fn table<const K: usize>(
    outputs: &[Signal],
    spec: [(Signal, Weight, bool); K],
) -> [Integrand; K] {
    let mut out = [Integrand { output: 0, weight: Weight::Plain, rate: false }; K];
    let mut k = 0;
    while k < K {
        out[k] = of(outputs, spec[k].0, spec[k].1, spec[k].2);
        k += 1;
    }
    out
}

use Signal::*;
use Weight::{Plain, We, Wk};

const fn wheel_quantities<const WHEELS: usize>() -> [(Signal, Weight, bool); 12] {
    let mut out = [(BodyAcc, Plain, false); 12];
    let mut i = 0;
    while i < WHEELS {
        out[i] = (TyreForce(i as u8), Plain, false);
        out[WHEELS + i] = (WheelVel(i as u8), Plain, false);
        out[2 * WHEELS + i] = (SuspDefl(i as u8), Plain, false);
        i += 1;
    }
    out
}

const fn concat<const A: usize, const B: usize, const C: usize>(
    a: &[(Signal, Weight, bool); A],
    b: &[(Signal, Weight, bool)],
) -> [(Signal, Weight, bool); C] {
    let mut out = [(BodyAcc, Plain, false); C];
    let mut k = 0;
    while k < A {
        out[k] = a[k];
        k += 1;
    }
    while k < C {
        out[k] = b[k - A];
        k += 1;
    }
    out
}

/// The quarter car: TF, TV, SD, BA; its deflection velocity rides along.
pub(crate) struct QuarterLayout;

impl Layout<2, 4, 1, 1, 6> for QuarterLayout {
    const FAMILY: Family = Family::Quarter;
    const OUTPUTS: [Signal; 4] = outputs(Family::Quarter.outputs(), None);
    const INTEGRANDS: [Integrand; 6] = table(
        &Self::OUTPUTS,
        [
            (TyreForce(0), Plain, false),
            (WheelVel(0), Plain, false),
            (SuspDefl(0), Plain, false),
            (BodyAcc, Plain, false),
            (BodyAcc, Wk, false),
            (SuspDefl(0), Plain, true),
        ],
    );
    const PLAIN: Policy = Policy { driving: 5, tolerance: TIGHT, exact_peaks: true };
    const EXTENDED: Policy = Policy { driving: 5, tolerance: TIGHT, exact_peaks: true };

    #[inline(always)]
    fn inputs<const L: usize>(_: Lanes<L>) -> [[Lanes<L>; 1]; 1] {
        [[Lanes::real(1.0)]]
    }
}

/// The half car: PA, the wheels' TF, TV, SD, BA; the deflection velocities ride along.
pub(crate) struct HalfLayout;

impl Layout<4, 8, 2, 1, 12> for HalfLayout {
    const FAMILY: Family = Family::Half;
    const OUTPUTS: [Signal; 8] = outputs(Family::Half.outputs(), None);
    const INTEGRANDS: [Integrand; 12] = table(
        &Self::OUTPUTS,
        [
            (PitchAcc, Plain, false),
            (PitchAcc, We, false),
            (TyreForce(0), Plain, false),
            (TyreForce(1), Plain, false),
            (WheelVel(0), Plain, false),
            (WheelVel(1), Plain, false),
            (SuspDefl(0), Plain, false),
            (SuspDefl(1), Plain, false),
            (BodyAcc, Plain, false),
            (BodyAcc, Wk, false),
            (SuspDefl(0), Plain, true),
            (SuspDefl(1), Plain, true),
        ],
    );
    const PLAIN: Policy = Policy { driving: 10, tolerance: TIGHT, exact_peaks: true };
    const EXTENDED: Policy = Policy { driving: 10, tolerance: TIGHT, exact_peaks: true };

    #[inline(always)]
    fn inputs<const L: usize>(delay: Lanes<L>) -> [[Lanes<L>; 2]; 1] {
        [[Lanes::real(1.0), delay]]
    }
}

/// The full cars' two tracks: FR and RR on the right, FL and RL on the left.
#[inline(always)]
fn two_tracks<const L: usize>(delay: Lanes<L>) -> [[Lanes<L>; 4]; 2] {
    let (zero, one) = (Lanes::ZERO, Lanes::real(1.0));
    [[one, zero, delay, zero], [zero, one, zero, delay]]
}

const FULL_DRIVING: [(Signal, Weight, bool); 18] = concat::<4, 14, 18>(
    &[
        (PitchAcc, Plain, false),
        (PitchAcc, We, false),
        (RollAcc, Plain, false),
        (RollAcc, We, false),
    ],
    &{
        let w = wheel_quantities::<4>();
        concat::<12, 2, 14>(&w, &[(BodyAcc, Plain, false), (BodyAcc, Wk, false)])
    },
);

/// The full car without the seat: PA, RA, the wheels' TF, TV, SD, BA; the deflection
/// velocities ride along.
pub(crate) struct FullLayout;

impl Layout<7, 15, 4, 2, 22> for FullLayout {
    const FAMILY: Family = Family::Full;
    const OUTPUTS: [Signal; 15] = outputs(Family::Full.outputs(), None);
    const INTEGRANDS: [Integrand; 22] = table(
        &Self::OUTPUTS,
        concat::<18, 4, 22>(
            &FULL_DRIVING,
            &[
                (SuspDefl(0), Plain, true),
                (SuspDefl(1), Plain, true),
                (SuspDefl(2), Plain, true),
                (SuspDefl(3), Plain, true),
            ],
        ),
    );
    const PLAIN: Policy = Policy { driving: 18, tolerance: TIGHT, exact_peaks: false };
    const EXTENDED: Policy = Policy { driving: 18, tolerance: TIGHT, exact_peaks: true };

    #[inline(always)]
    fn inputs<const L: usize>(delay: Lanes<L>) -> [[Lanes<L>; 4]; 2] {
        two_tracks(delay)
    }
}

/// SPEC §7's eighteen integrands of the paper's car: SA, aw SA, PA, aw PA, RA, aw RA,
/// TF1..4, TV1..4, SD1..4.
const PAPER_DRIVING: [(Signal, Weight, bool); 18] = concat::<6, 12, 18>(
    &[
        (SeatAcc, Plain, false),
        (SeatAcc, Wk, false),
        (PitchAcc, Plain, false),
        (PitchAcc, We, false),
        (RollAcc, Plain, false),
        (RollAcc, We, false),
    ],
    &wheel_quantities::<4>(),
);

/// The paper's car: its eighteen integrands drive; BA, aw BA, the struts' and the seat's
/// deflection velocities ride along.
pub(crate) struct FullSeatLayout;

impl Layout<8, 17, 4, 2, 25> for FullSeatLayout {
    const FAMILY: Family = Family::FullSeat;
    const OUTPUTS: [Signal; 17] = outputs(Family::FullSeat.outputs(), Some(SeatDefl));
    const INTEGRANDS: [Integrand; 25] = table(
        &Self::OUTPUTS,
        concat::<18, 7, 25>(
            &PAPER_DRIVING,
            &[
                (BodyAcc, Plain, false),
                (BodyAcc, Wk, false),
                (SuspDefl(0), Plain, true),
                (SuspDefl(1), Plain, true),
                (SuspDefl(2), Plain, true),
                (SuspDefl(3), Plain, true),
                (SeatDefl, Plain, true),
            ],
        ),
    );
    const PLAIN: Policy = Policy { driving: 18, tolerance: VARIANCE_TOLERANCE, exact_peaks: false };
    const EXTENDED: Policy = Policy { driving: 25, tolerance: TIGHT, exact_peaks: true };

    #[inline(always)]
    fn inputs<const L: usize>(delay: Lanes<L>) -> [[Lanes<L>; 4]; 2] {
        two_tracks(delay)
    }
}

/// The paper's car as SPEC §7 alone has it: the fifteen ride outputs of
/// [`crate::RideOutput::ALL`] and their eighteen integrands, no passengers (the frequency
/// response [`crate::spectral::FullCarResponse`] computes): for tests.
#[cfg(test)]
pub(crate) struct PaperLayout;

#[cfg(test)]
impl Layout<8, 15, 4, 2, 18> for PaperLayout {
    const FAMILY: Family = Family::FullSeat;
    const OUTPUTS: [Signal; 15] = outputs(Family::FullSeat.outputs().split_at(15).0, None);
    const INTEGRANDS: [Integrand; 18] = table(&Self::OUTPUTS, PAPER_DRIVING);
    const PLAIN: Policy = Policy { driving: 18, tolerance: VARIANCE_TOLERANCE, exact_peaks: false };
    const EXTENDED: Policy =
        Policy { driving: 18, tolerance: VARIANCE_TOLERANCE, exact_peaks: false };

    #[inline(always)]
    fn inputs<const L: usize>(delay: Lanes<L>) -> [[Lanes<L>; 4]; 2] {
        two_tracks(delay)
    }
}
