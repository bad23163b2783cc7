//! A converged reference for the stochastic metrics, by a path independent of the fast one:
//! the scalar complex solve ([`FrequencyResponse::combined`]), the library's sine, cosine and
//! Bessel function, the weightings' magnitudes, a rate's PSD from `jω·H`, on 600 fixed panels
//! refined to 10⁻¹¹ of every integrand (passengers included; one below 10⁻¹⁰ of the largest
//! to 10⁻¹¹ of that). For tests and accuracy studies
//! (`cargo run --release -p ride --example stochastic_accuracy`); about a hundred times the
//! cost of [`stochastic_on`]. [`accuracy_over`] and [`family_accuracy`] measure the one
//! against the other over random designs and roads.

use num_complex::Complex64;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::model::statics::static_tyre_loads;
use crate::model::{DesignVariables, Family, Model, ParamKind, Parameter};
use crate::models::FullCar;
use crate::outputs::RideOutput;
use crate::road::spectrum::{Coherence, RandomRoad, RoadClass, RoadSpectrum};
use crate::spectral::frf::FrequencyResponse;
use crate::spectral::layouts::{
    scalar_inputs, FullLayout, FullSeatLayout, HalfLayout, Integrand, Layout, QuarterLayout, Weight,
};
use crate::spectral::metrics::STOCHASTIC_CODES;
use crate::spectral::outcome::ModelStochastic;
use crate::spectral::quadrature::{integrate_each, Integral};
use crate::spectral::stochastic::{
    by_layout, integrals_of, layout_outputs, stochastic_on, PreparedRoad, StochasticEvaluation,
};
use crate::vehicle::{DesignBounds, Vehicle};
use crate::weighting::Weighting;

/// Panels, evenly spaced in `ln f` over the band, before refinement.
const PANELS: usize = 600;

/// The converged integrals of a layout's integrands for a mechanism on a prepared road.
fn reference_integrals<
    Lay: Layout<N, O, W, P, K>,
    const N: usize,
    const O: usize,
    const W: usize,
    const P: usize,
    const K: usize,
>(
    road: &PreparedRoad,
    mech: &Mechanism,
) -> Result<Integral<K>, RideError> {
    let frf = FrequencyResponse::<N, O, W>::new(mech, &layout_outputs::<Lay, N, O, W, P, K>())?;
    let (lo, hi) = road.band();
    let (lo, hi) = (lo.ln(), hi.ln());
    let breaks: Vec<f64> =
        (0..=PANELS).map(|i| lo + (hi - lo) * i as f64 / PANELS as f64).collect();
    Ok(integrate_each(
        |u| {
            let f = u.exp();
            let omega = 2.0 * std::f64::consts::PI * f;
            let h =
                frf.combined(omega, &scalar_inputs::<Lay, N, O, W, P, K>(road.delay_phasor(omega)));
            let jw = Complex64::new(0.0, omega);
            let (g, rate) = (road.psd_of(&h, f), road.psd_of(&h.map(|p| p.map(|c| c * jw)), f));
            let (wk, we) = (Weighting::Wk.magnitude(f).powi(2), Weighting::We.magnitude(f).powi(2));
            Lay::INTEGRANDS.map(|Integrand { output, weight, rate: r }| {
                let g = if r { rate[output] } else { g[output] };
                let w = match weight {
                    Weight::Plain => 1.0,
                    Weight::Wk => wk,
                    Weight::We => we,
                };
                g * w * f
            })
        },
        &breaks,
        1e-11,
        // Components below 10⁻¹⁰ of the largest (roll on identical tracks under a symmetric
        // car: rounding noise) are converged to 10⁻¹¹ of that, not of themselves; the
        // smallest of the others, a deflection's variance in m² beside a tyre force's in N²,
        // is ~10⁻¹⁰ of the largest.
        1e-10,
        20 * PANELS,
    ))
}

/// The ten metrics of a car on a prepared road, converged to 10⁻¹¹ of every variance.
pub fn stochastic_reference(
    road: &PreparedRoad,
    car: &FullCar,
) -> Result<StochasticEvaluation, RideError> {
    let r = reference_integrals::<FullSeatLayout, 8, 17, 4, 2, 25>(road, &car.mechanism)?;
    Ok(super::stochastic::paper_evaluation(&r))
}

impl Model {
    /// [`Model::stochastic_on`] by the converged reference: for tests and accuracy studies.
    pub fn stochastic_reference(&self, road: &PreparedRoad) -> Result<ModelStochastic, RideError> {
        self.validate()?;
        let road = road.at_geometry(self.wheelbase(), self.track_width().unwrap_or(0.0));
        fn run<
            Lay: Layout<N, O, W, P, K>,
            const N: usize,
            const O: usize,
            const W: usize,
            const P: usize,
            const K: usize,
        >(
            road: &PreparedRoad,
            mech: &Mechanism,
            rattle: f64,
        ) -> Result<ModelStochastic, RideError> {
            let r = reference_integrals::<Lay, N, O, W, P, K>(road, mech)?;
            let loads = static_tyre_loads::<N>(mech, Lay::FAMILY, None)?;
            Ok(ModelStochastic::from_integral::<Lay, N, O, W, P, K>(&r)
                .with_holding(&loads, rattle, mech))
        }
        let rattle = self.value(Parameter::RattleSpace).expect("every family has it");
        by_layout!(self.family(), run(&road, &self.mechanism(), rattle))
    }
}

/// The worst error of the fast path against [`stochastic_reference`] over random cases.
#[derive(Debug, Clone, PartialEq)]
pub struct Accuracy {
    /// The worst relative error of an RMS value (the ten metrics and every output's).
    pub worst: f64,
    /// Where it occurred: the value, the case and its road.
    pub at: String,
    /// Frequencies the fast path evaluated per design, on average.
    pub frequencies: f64,
}

/// [`stochastic_on`] against [`stochastic_reference`] for the default
/// vehicle over `cases` designs drawn uniformly within the default bounds, on class-C roads
/// of the three coherences in turn, at the speed and waviness `road(case, rng)` draws.
pub fn accuracy_over(
    cases: usize,
    seed: u64,
    mut road: impl FnMut(usize, &mut ChaCha8Rng) -> (f64, f64),
) -> Result<Accuracy, RideError> {
    let v = Vehicle::default();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Accuracy { worst: 0.0, at: String::new(), frequencies: 0.0 };
    for case in 0..cases {
        let design = DesignBounds::default().sample(&mut rng);
        let (speed, waviness) = road(case, &mut rng);
        let coherence =
            [Coherence::Isotropic, Coherence::Independent, Coherence::Identical][case % 3];
        let spectrum = RoadSpectrum { coherence, waviness, ..RoadSpectrum::class(RoadClass::C) };
        let prepared = PreparedRoad::new(&v, &RandomRoad { speed, spectrum })?;
        let car = FullCar::new(&v, &design)?;
        let (ours, reference) =
            (stochastic_on(&prepared, &car)?, stochastic_reference(&prepared, &car)?);
        if reference.relative_error > 1e-11 {
            return Err(RideError::InvalidModel(format!(
                "the reference of case {case} did not converge"
            )));
        }
        out.frequencies += ours.frequencies as f64 / cases as f64;
        let values = ours.metrics.to_array().into_iter().chain(ours.rms);
        let references = reference.metrics.to_array().into_iter().chain(reference.rms);
        for (k, (a, b)) in values.zip(references).enumerate() {
            let e = (a / b - 1.0).abs();
            if e > out.worst || e.is_nan() {
                let name = match STOCHASTIC_CODES.get(k) {
                    Some(code) => code.to_string(),
                    None => {
                        format!("RMS of {}", RideOutput::ALL[k - STOCHASTIC_CODES.len()].code())
                    }
                };
                out.worst = e;
                out.at = format!(
                    "{name}, case {case}, {speed:.1} m/s, waviness {waviness:.2}, {coherence:?}"
                );
            }
        }
    }
    Ok(out)
}

/// The fast path's accuracy on one family against the reference, integrand by integrand.
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyAccuracy {
    /// The family.
    pub family: Family,
    /// The worst relative error of the RMS value of a driving integrand, and where.
    pub driving: (f64, String),
    /// Per passenger integrand (by name, e.g. `rms_SD1'` for the first strut's deflection
    /// velocity), the worst relative error of its RMS value, and where.
    pub passengers: Vec<(String, f64, String)>,
    /// Frequencies the fast path evaluated per design, on average.
    pub frequencies: f64,
}

/// An integrand's name: `rms_<output>` (unweighted), `aw_<output>` (weighted), `rms_<output>'`
/// (its rate's).
fn integrand_name(outputs: &[crate::model::Signal], i: &Integrand) -> String {
    let code = outputs[i.output].code();
    match (i.weight, i.rate) {
        (Weight::Plain, false) => format!("rms_{code}"),
        (Weight::Plain, true) => format!("rms_{code}'"),
        (_, _) => format!("aw_{code}"),
    }
}

/// The fast path against the reference for `family` over `cases` designs: its default
/// design variables drawn within their default bounds, and with `extras` also its inerters
/// and anti-roll bars within theirs; on class-C roads (of the three coherences in turn, for
/// two tracks) at the speed and waviness `road(case, rng)` draws. The passengers are those
/// of the family's policy without inerters and bars.
pub fn family_accuracy(
    family: Family,
    cases: usize,
    seed: u64,
    extras: bool,
    mut road: impl FnMut(usize, &mut ChaCha8Rng) -> (f64, f64),
) -> Result<FamilyAccuracy, RideError> {
    fn run<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        family: Family,
        (cases, seed, with_extras): (usize, u64, bool),
        road: &mut dyn FnMut(usize, &mut ChaCha8Rng) -> (f64, f64),
    ) -> Result<FamilyAccuracy, RideError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let vars = DesignVariables::default_for(family);
        let extras: Vec<&str> = family
            .parameters()
            .iter()
            .filter(|p| p.kind == ParamKind::Suspension && p.default == 0.0)
            .map(|p| p.name)
            .collect();
        let extras = DesignVariables::new(family, &extras, |_| None)?;
        let names: Vec<String> =
            Lay::INTEGRANDS.iter().map(|i| integrand_name(&Lay::OUTPUTS, i)).collect();
        let mut worst = vec![(0.0f64, String::new()); K];
        let mut frequencies = 0.0;
        for case in 0..cases {
            let mut model = vars.with(&Model::new(family), &vars.sample(&mut rng))?;
            if with_extras {
                extras.apply(&mut model, &extras.sample(&mut rng))?;
            }
            let (speed, waviness) = road(case, &mut rng);
            let coherence =
                [Coherence::Isotropic, Coherence::Independent, Coherence::Identical][case % 3];
            let spectrum =
                RoadSpectrum { coherence, waviness, ..RoadSpectrum::class(RoadClass::C) };
            let prepared = PreparedRoad::for_model(&model, &RandomRoad { speed, spectrum })?;
            let mech = model.mechanism();
            let ours = integrals_of::<Lay, N, O, W, P, K>(&prepared, &mech)?;
            let reference = reference_integrals::<Lay, N, O, W, P, K>(&prepared, &mech)?;
            if reference.relative_error > 1e-11 {
                return Err(RideError::InvalidModel(format!(
                    "the reference of {family} case {case} did not converge: {:e} after {} evaluations; {:?} vs {:?}",
                    reference.relative_error, reference.evaluations, reference.value, ours.value
                )));
            }
            frequencies += ours.evaluations as f64 / cases as f64;
            let largest = reference.value.iter().fold(0.0f64, |m, v| m.max(*v));
            for (k, w) in worst.iter_mut().enumerate() {
                // (A variance that vanishes, as roll on identical tracks under a symmetric
                // car, has no relative error.)
                if reference.value[k] <= 1e-16 * largest {
                    continue;
                }
                let e = ((ours.value[k] / reference.value[k]).sqrt() - 1.0).abs();
                if e > w.0 || e.is_nan() {
                    let x = vars
                        .values(&model)
                        .iter()
                        .chain(&extras.values(&model))
                        .map(|v| format!("{v:.4}"))
                        .collect::<Vec<_>>()
                        .join(",");
                    *w = (e, format!("case {case} [{x}], {speed:.1} m/s, waviness {waviness:.2}, {coherence:?}"));
                }
            }
        }
        let (d, at) = worst[..Lay::PLAIN.driving]
            .iter()
            .zip(&names)
            .map(|((e, at), n)| (*e, format!("{n}, {at}")))
            .fold((0.0, String::new()), |m, x| if x.0 > m.0 || x.0.is_nan() { x } else { m });
        let passengers = names[Lay::PLAIN.driving..]
            .iter()
            .zip(&worst[Lay::PLAIN.driving..])
            .map(|(n, (e, at))| (n.clone(), *e, at.clone()))
            .collect();
        Ok(FamilyAccuracy { family, driving: (d, at), passengers, frequencies })
    }
    by_layout!(family, run(family, (cases, seed, extras), &mut road))
}
