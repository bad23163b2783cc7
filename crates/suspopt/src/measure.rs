//! Measuring a design in every scenario of a study, and reading objectives, constraints and
//! file columns off the measurements.
//!
//! A design is the values of the study's design variables; in each scenario they are set on
//! the scenario's model. A scenario on a road of a given shape gives the model's peak
//! metrics (exact simulation); one on a random road gives its stochastic metrics. A design that fails in a scenario
//! (it does not decay, or needs too many steps) is a [`Failure`] naming the scenario and
//! the reason. Where a code is read is resolved once, into a [`Reading`], before any design
//! is measured.

use ride::model::{DesignVariables, Model, ModelPeaks};
use ride::spectral::{ModelStochastic, PreparedRoad};
use ride::{AnyRoad, RideError, SimOptions};

use crate::error::{Error, Result};
use crate::objectives::{At, Objective, Quantity, Weighting};
use crate::roads::describe;
use crate::scenarios::Scenario;

/// What one scenario measured of a design.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Values {
    /// The model's peak metrics.
    Peak(ModelPeaks),
    /// The model's stochastic metrics.
    Stochastic(ModelStochastic),
}

/// A design that could not be measured in a scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// The scenario.
    pub scenario: String,
    /// The model's reason.
    pub error: RideError,
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "scenario {}: {}", self.scenario, self.error)
    }
}

/// Where an objective's value comes from, resolved against the scenarios.
#[derive(Debug, Clone, PartialEq)]
enum Source {
    One(usize),
    Max(Vec<usize>),
    Mean(Vec<(usize, f64)>),
}

/// A code resolved against a study's scenarios: which scenarios it is read from, checked to
/// measure its quantity ([`Scenarios::resolve`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Reading {
    objective: Objective,
    source: Source,
}

impl Reading {
    /// The code it reads.
    pub fn objective(&self) -> &Objective {
        &self.objective
    }
}

/// The scenarios of a study, prepared for measuring designs.
#[derive(Debug, Clone)]
pub struct Scenarios {
    scenarios: Vec<Scenario>,
    prepared: Vec<Option<PreparedRoad>>,
    variables: DesignVariables,
}

impl Scenarios {
    /// Prepares the scenarios (random roads for their models) for designs of `variables`.
    pub fn new(scenarios: Vec<Scenario>, variables: DesignVariables) -> Result<Self> {
        let prepared = scenarios
            .iter()
            .map(|s| {
                if s.model.family() != variables.family() {
                    return Err(Error::input(format!(
                        "scenario {}: model {} has no design variables of model {}",
                        s.name,
                        s.model.family(),
                        variables.family()
                    )));
                }
                match &s.road {
                    AnyRoad::Random(r) => PreparedRoad::for_model(&s.model, r)
                        .map(Some)
                        .map_err(|e| Error::input(format!("scenario {}: {e}", s.name))),
                    AnyRoad::Time(_) => Ok(None),
                }
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self { scenarios, prepared, variables })
    }

    /// The one scenario of `suspopt evaluate`: `model` on `road`, plain column codes.
    pub fn on_road(model: Model, variables: DesignVariables, road: AnyRoad) -> Result<Self> {
        crate::scenarios::check_road(&model, &road)?;
        Self::new(
            vec![Scenario { name: "road".into(), model, road, weight: 1.0, declared: false }],
            variables,
        )
    }

    /// The design variables.
    pub fn variables(&self) -> &DesignVariables {
        &self.variables
    }

    /// A design's value of every column ([`Scenarios::columns`]), in order.
    pub fn column_values(&self, design: &[f64]) -> std::result::Result<Vec<f64>, Failure> {
        let m = self.measure(design)?;
        Ok(self.columns().iter().map(|c| self.read_column(c, &m)).collect())
    }

    /// The value of one of [`Scenarios::columns`] (a scenario's own metric).
    fn read_column(&self, c: &Objective, m: &[Values]) -> f64 {
        let i = match &c.at {
            At::Named(n) => self.scenarios.iter().position(|s| &s.name == n).unwrap_or(0),
            _ => 0,
        };
        quantity_value(c.quantity, &m[i], None)
    }

    /// The scenarios.
    pub fn list(&self) -> &[Scenario] {
        &self.scenarios
    }

    /// Whether the study has just its own scenario (bare codes, plain columns).
    pub fn is_single(&self) -> bool {
        self.scenarios.len() == 1 && !self.scenarios[0].declared
    }

    /// Measures a design in every scenario, in order.
    pub fn measure(&self, design: &[f64]) -> std::result::Result<Vec<Values>, Failure> {
        self.scenarios
            .iter()
            .zip(&self.prepared)
            .map(|(s, prepared)| {
                let fail = |error| Failure { scenario: s.name.clone(), error };
                let model = self.variables.with(&s.model, design).map_err(fail)?;
                match (&s.road, prepared) {
                    (AnyRoad::Time(road), _) => {
                        model.peaks(road, SimOptions::default()).map(Values::Peak).map_err(fail)
                    }
                    (AnyRoad::Random(_), Some(p)) => {
                        model.stochastic_on(p).map(Values::Stochastic).map_err(fail)
                    }
                    (AnyRoad::Random(_), None) => unreachable!("random roads are prepared"),
                }
            })
            .collect()
    }

    /// The columns a study's files carry: every metric of every scenario (peak or
    /// stochastic, by its road), plain codes for a study's own single scenario.
    pub fn columns(&self) -> Vec<Objective> {
        let mut out = Vec::new();
        for s in &self.scenarios {
            let family = s.model.family();
            let quantities: Vec<Quantity> = match s.road {
                AnyRoad::Time(_) => {
                    family.peak_metrics().iter().copied().map(Quantity::Peak).collect()
                }
                AnyRoad::Random(_) => {
                    family.rms_metrics().iter().copied().map(Quantity::Stochastic).collect()
                }
            };
            for q in quantities {
                out.push(if self.is_single() {
                    Objective::only(q)
                } else {
                    Objective::in_scenario(q, &s.name)
                });
            }
        }
        out
    }

    /// Where `o` is taken, checked: the scenario exists and measures its quantity, and an
    /// aggregate has scenarios to run over.
    pub fn resolve(&self, o: &Objective) -> Result<Reading> {
        Ok(Reading { objective: o.clone(), source: self.source(o)? })
    }

    fn source(&self, o: &Objective) -> Result<Source> {
        let index = |name: &str| self.scenarios.iter().position(|s| s.name == name);
        let measures = |i: usize| {
            let stochastic = matches!(self.scenarios[i].road, AnyRoad::Random(_));
            stochastic == o.quantity.is_stochastic()
        };
        let declared: Vec<usize> =
            (0..self.scenarios.len()).filter(|&i| self.scenarios[i].declared).collect();
        let check = |i: usize| -> Result<usize> {
            if measures(i) {
                return self.has(i, o).map(|_| i);
            }
            let s = &self.scenarios[i];
            Err(Error::input(format!(
                "{o}: scenario {} is on {}, which has no {}: {}",
                s.name,
                describe(&s.road),
                o.quantity.code(),
                if o.quantity.is_stochastic() {
                    format!(
                        "stochastic metrics need a random road: write {q}@iso8608:C to take it on class C, or give the study a random road (--road iso8608:C)",
                        q = o.quantity.code()
                    )
                } else {
                    format!(
                        "peak metrics need a step, bumps or profile road: write {q}@step to take it on the paper's step",
                        q = o.quantity.code()
                    )
                }
            )))
        };
        match &o.at {
            At::Only if self.is_single() => Ok(Source::One(check(0)?)),
            // No declared scenarios, only roads named by codes: a plain code is the study's
            // own road (`SA,aw_SA@iso8608:C` is SA on the study road).
            At::Only if !self.scenarios.iter().any(|s| s.declared) => Ok(Source::One(check(0)?)),
            At::Only => Err(Error::input(format!(
                "{o}: the study has several scenarios: say where, e.g. {q}@{}, {q}@max or {q}@mean",
                self.scenarios[0].name,
                q = o.quantity.code()
            ))),
            At::Named(n) => Ok(Source::One(check(
                index(n).ok_or_else(|| Error::input(format!("{o}: no scenario named {n:?}")))?,
            )?)),
            At::Max | At::Mean => {
                if declared.is_empty() {
                    return Err(Error::input(format!(
                        "{o}: no scenarios to aggregate over: declare them with [[scenario]] tables in the config (or write {} for the study's road)",
                        o.quantity.code()
                    )));
                }
                let ids = declared.iter().map(|&i| check(i)).collect::<Result<Vec<_>>>()?;
                Ok(if o.at == At::Max {
                    Source::Max(ids)
                } else {
                    Source::Mean(ids.into_iter().map(|i| (i, self.scenarios[i].weight)).collect())
                })
            }
        }
    }

    /// Checks that scenario `i`'s model has `o`'s quantity (SNC and SNS: the paper's six
    /// peak metrics).
    fn has(&self, i: usize, o: &Objective) -> Result<()> {
        let s = &self.scenarios[i];
        let f = s.model.family();
        let at = |e: ride::RideError| Error::input(format!("{o}: scenario {}: {e}", s.name));
        match o.quantity {
            Quantity::Peak(m) => f.peak_metric(m.code()).map(|_| ()).map_err(at),
            Quantity::Stochastic(m) => f.rms_metric(m.code()).map(|_| ()).map_err(at),
            Quantity::Snc | Quantity::Sns => {
                let all = ride::Metric::ALL.iter().all(|&m| f.peak_metrics().contains(&m.into()));
                if all {
                    Ok(())
                } else {
                    Err(Error::input(format!(
                        "{o}: scenario {}: SNC and SNS weigh the six peak metrics SA PA RA TF TV SD, which model {f} has not all of (its codes: {})",
                        s.name,
                        f.peak_metrics().iter().map(|m| m.code()).collect::<Vec<_>>().join(" ")
                    )))
                }
            }
        }
    }

    /// Whether two readings are the same value under two spellings (`SA@step` and `SA` on
    /// the step): the same quantity read the same way from scenarios of the same vehicle on
    /// the same road.
    pub fn equivalent(&self, a: &Reading, b: &Reading) -> bool {
        let same = |i: usize, j: usize| {
            let (x, y) = (&self.scenarios[i], &self.scenarios[j]);
            x.model == y.model && x.road == y.road
        };
        a.objective.quantity == b.objective.quantity
            && match (&a.source, &b.source) {
                (Source::One(i), Source::One(j)) => same(*i, *j),
                (Source::Max(x), Source::Max(y)) => {
                    x.len() == y.len() && x.iter().zip(y).all(|(i, j)| same(*i, *j))
                }
                (Source::Mean(x), Source::Mean(y)) => {
                    x.len() == y.len() && x.iter().zip(y).all(|(i, j)| same(i.0, j.0) && i.1 == j.1)
                }
                _ => false,
            }
    }

    /// The value of a resolved code in measurements `m` of these scenarios (`w`: the
    /// weighting of SNC and SNS, which the plan checks a weighted code has).
    pub fn read(&self, r: &Reading, m: &[Values], w: Option<&Weighting>) -> f64 {
        let one = |i: usize| quantity_value(r.objective.quantity, &m[i], w);
        match &r.source {
            Source::One(i) => one(*i),
            Source::Max(ids) => ids.iter().map(|&i| one(i)).fold(f64::NEG_INFINITY, f64::max),
            Source::Mean(ids) => {
                let total: f64 = ids.iter().map(|p| p.1).sum();
                ids.iter().map(|&(i, wt)| wt * one(i)).sum::<f64>() / total
            }
        }
    }
}

/// A quantity of one scenario's values; NaN where it does not apply (or a weighted sum
/// without a weighting: the optimizer refuses NaN, and studies check before they start).
fn quantity_value(q: Quantity, v: &Values, w: Option<&Weighting>) -> f64 {
    fn paper(r: &ModelPeaks) -> impl Fn(ride::Metric) -> f64 + '_ {
        move |m| r.metric(m.into()).unwrap_or(f64::NAN)
    }
    match (q, v) {
        (Quantity::Peak(m), Values::Peak(r)) => r.metric(m).unwrap_or(f64::NAN),
        (Quantity::Snc, Values::Peak(r)) => w.map_or(f64::NAN, |w| w.snc(paper(r))),
        (Quantity::Sns, Values::Peak(r)) => w.map_or(f64::NAN, |w| w.sns(paper(r))),
        (Quantity::Stochastic(m), Values::Stochastic(s)) => s.metric(m).unwrap_or(f64::NAN),
        _ => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ride::model::{Family, PeakMetric};
    use ride::spectral::{RandomRoad, RoadClass};
    use ride::Road;

    fn scenario(name: &str, road: AnyRoad, weight: f64) -> Scenario {
        Scenario { name: name.into(), model: Model::default(), road, weight, declared: true }
    }

    fn paper() -> DesignVariables {
        DesignVariables::default_for(Family::FullSeat)
    }

    fn w() -> [f64; 6] {
        ride::Design::W.to_array()
    }

    #[test]
    fn aggregates_take_the_max_and_the_weighted_mean_of_the_scenarios() {
        let slow = AnyRoad::Time(Road { speed: 10.0, ..Road::paper_step() });
        let s = Scenarios::new(
            vec![
                scenario("fast", AnyRoad::Time(Road::paper_step()), 1.0),
                scenario("slow", slow, 3.0),
                scenario("rough", AnyRoad::Random(RandomRoad::class(RoadClass::C, 20.0)), 1.0),
            ],
            paper(),
        )
        .unwrap();
        let m = s.measure(&w()).unwrap();
        let sd = PeakMetric::SuspensionDeflection;
        let (a, b) = match (m[0], m[1]) {
            (Values::Peak(a), Values::Peak(b)) => (a.metric(sd).unwrap(), b.metric(sd).unwrap()),
            _ => panic!("peak metrics expected"),
        };
        let sd_max: Objective = "SD@max".parse().unwrap();
        // @max over scenarios that measure SD: "rough" is random, so resolving refuses it.
        assert!(s.resolve(&sd_max).unwrap_err().to_string().contains("rough"));
        let two = Scenarios::new(s.list()[..2].to_vec(), paper()).unwrap();
        let m2 = two.measure(&w()).unwrap();
        assert_eq!(two.read(&two.resolve(&sd_max).unwrap(), &m2, None), a.max(b));
        let mean = two.resolve(&"SD@mean".parse().unwrap()).unwrap();
        assert!((two.read(&mean, &m2, None) - (a + 3.0 * b) / 4.0).abs() < 1e-15);
        let aw = s.resolve(&"aw_SA@rough".parse().unwrap()).unwrap();
        assert!(s.read(&aw, &m, None) > 0.0);
        let bare: Objective = "SA".parse().unwrap();
        assert!(s.resolve(&bare).unwrap_err().to_string().contains("SA@fast"));
        let cols: Vec<String> = s.columns().iter().map(|c| c.code()).collect();
        assert_eq!(cols[0], "SA@fast");
        assert_eq!(cols[6], "BA@fast");
        assert_eq!(cols[14], "aw_SA@rough");
        assert_eq!(cols.len(), 7 + 7 + 15);
    }
}
