//! Design variables: any parameter of a model (SPEC §8), found once by key, with its bounds
//! (SPEC §8's defaults for element parameters, explicit ones for a vehicle key), set from an
//! optimizer's `x` without looking anything up.

use crate::error::{in_range, RideError};
use crate::model::{Family, Model, Parameter};

/// An ordered list of a family's parameters that an optimizer varies, with their bounds.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignVariables {
    family: Family,
    parameters: Vec<Parameter>,
    names: Vec<&'static str>,
    bounds: Vec<(f64, f64)>,
}

impl DesignVariables {
    /// The variables `names` of `family`, each bounded by `bounds(name)` where it gives
    /// bounds and by the parameter's default bounds otherwise; a vehicle key without
    /// explicit bounds, a key the family lacks, a key listed twice or bounds outside the
    /// parameter's plausible range (or lower > upper) are errors.
    pub fn new(
        family: Family,
        names: &[&str],
        bounds: impl Fn(&str) -> Option<(f64, f64)>,
    ) -> Result<Self, RideError> {
        let model = Model::new(family);
        let mut out =
            Self { family, parameters: Vec::new(), names: Vec::new(), bounds: Vec::new() };
        for &name in names {
            let p = model.parameter(name)?;
            let spec = family.spec_of(p).expect("found by name");
            if out.parameters.contains(&p) {
                return Err(RideError::InvalidModel(format!(
                    "the design variable {name} is listed twice"
                )));
            }
            let (lower, upper) = match (bounds(name), spec.bounds) {
                (Some(b), _) | (None, Some(b)) => b,
                (None, None) => {
                    return Err(RideError::MissingBounds {
                        model: family.name(),
                        name: name.into(),
                    })
                }
            };
            let (lo, hi) = spec.range;
            let section = spec.kind.section();
            let at = |end: &str| format!("bounds.{name}.{end} ({section}.{name})");
            in_range(&at("lower"), lower, lo, hi, spec.unit)?;
            in_range(&at("upper"), upper, lo, hi, spec.unit)?;
            if lower > upper {
                return Err(RideError::InvalidParameter {
                    name: format!("bounds.{name}.lower"),
                    value: lower,
                    expected: format!("a value <= bounds.{name}.upper = {upper}"),
                });
            }
            out.parameters.push(p);
            out.names.push(spec.name);
            out.bounds.push((lower, upper));
        }
        Ok(out)
    }

    /// The family's default variables with their default bounds.
    pub fn default_for(family: Family) -> Self {
        Self::new(family, family.default_variables(), |_| None)
            .expect("every family's default variables have default bounds")
    }

    /// The family.
    pub fn family(&self) -> Family {
        self.family
    }

    /// How many variables.
    pub fn len(&self) -> usize {
        self.parameters.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.parameters.is_empty()
    }

    /// Their keys, in order.
    pub fn names(&self) -> &[&'static str] {
        &self.names
    }

    /// Their parameters, in order.
    pub fn parameters(&self) -> &[Parameter] {
        &self.parameters
    }

    /// `(lower, upper)` per variable, in order.
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    /// Sets the variables of `model` to `x` (one value per variable, in order). The values
    /// are checked when the model is evaluated ([`Model::validate`]); a wrong count or a
    /// model of another family is an error.
    #[inline]
    pub fn apply(&self, model: &mut Model, x: &[f64]) -> Result<(), RideError> {
        if x.len() != self.parameters.len() {
            return Err(RideError::VariableCount {
                model: self.family.name(),
                expected: self.parameters.len(),
                names: self.names.join(", "),
                got: x.len(),
            });
        }
        if model.family() != self.family {
            return Err(RideError::InvalidModel(format!(
                "design variables of model {} applied to a model {}",
                self.family,
                model.family()
            )));
        }
        for (&p, &v) in self.parameters.iter().zip(x) {
            model.put(p, v);
        }
        Ok(())
    }

    /// `model` with its variables set to `x` ([`DesignVariables::apply`]).
    pub fn with(&self, model: &Model, x: &[f64]) -> Result<Model, RideError> {
        let mut m = *model;
        self.apply(&mut m, x)?;
        Ok(m)
    }

    /// The variables' values in `model`: for a family's default model, its reference
    /// design W (and the vehicle value of a vehicle key).
    pub fn values(&self, model: &Model) -> Vec<f64> {
        self.parameters.iter().map(|&p| model.v(p)).collect()
    }

    /// A point drawn uniformly within the bounds, variable by variable (for sweeps, tests
    /// and benchmarks over the design space).
    pub fn sample(&self, rng: &mut impl rand::Rng) -> Vec<f64> {
        self.bounds
            .iter()
            .map(|&(lo, hi)| if lo < hi { rng.gen_range(lo..=hi) } else { lo })
            .collect()
    }

    /// Whether `x` lies within the bounds (inclusive).
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.len() && self.bounds.iter().zip(x).all(|(b, v)| b.0 <= *v && *v <= b.1)
    }
}
