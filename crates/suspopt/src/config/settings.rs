//! The settings of studies: `[study]` (seed, budgets, scheme, knee, the paper's pairs and
//! weights) and `[optimize]` (objectives, constraints, scales).

use std::collections::BTreeMap;

use moea::decision::KneeMethod;
use ride::{Metric, RideMetrics};
use serde::{Deserialize, Deserializer, Serialize};

use crate::objectives::{Constraint, Objective};

/// The variation scheme, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Scheme {
    /// Tournament, SBX, polynomial mutation.
    SbxPm,
    /// The seed paper's: random parents, arithmetic crossover, Gaussian mutation.
    Paper,
}

/// Choices by the names used in flags, files and Python keywords: `ALL` in the order they
/// are listed, parsed by their exact name.
pub trait Named: Sized + Copy + 'static {
    /// Every choice.
    const ALL: &'static [Self];

    /// The name used in flags and files.
    fn name(self) -> &'static str;

    /// The choice of a name, or what was expected.
    fn from_name(text: &str) -> std::result::Result<Self, String> {
        Self::ALL.iter().copied().find(|c| c.name() == text.trim()).ok_or_else(|| {
            let names: Vec<&str> = Self::ALL.iter().map(|c| c.name()).collect();
            format!("one of {}", names.join(", "))
        })
    }
}

impl Named for Scheme {
    const ALL: &'static [Self] = &[Scheme::SbxPm, Scheme::Paper];
    fn name(self) -> &'static str {
        Scheme::name(self)
    }
}

impl Named for AlgorithmChoice {
    const ALL: &'static [Self] =
        &[AlgorithmChoice::Auto, AlgorithmChoice::Nsga2, AlgorithmChoice::Nsga3];
    fn name(self) -> &'static str {
        AlgorithmChoice::name(self)
    }
}

impl Named for Knee {
    const ALL: &'static [Self] = &[Knee::Distance, Knee::Utopia];
    fn name(self) -> &'static str {
        Knee::name(self)
    }
}

impl Scheme {
    /// The name used in flags and files.
    pub fn name(self) -> &'static str {
        match self {
            Scheme::SbxPm => "sbx-pm",
            Scheme::Paper => "paper",
        }
    }

    /// The optimizer's variation with the reference defaults (NSGA-III's SBX settings are
    /// Deb & Jain's: [`moea::SbxPm::nsga3`]).
    pub fn variation(self, nsga3: bool) -> moea::Variation {
        match self {
            Scheme::SbxPm if nsga3 => moea::Variation::SbxPm(moea::SbxPm::nsga3()),
            Scheme::SbxPm => moea::Variation::SbxPm(moea::SbxPm::default()),
            Scheme::Paper => {
                moea::Variation::ArithmeticGaussian(moea::ArithmeticGaussian::default())
            }
        }
    }
}

/// The optimizer, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum AlgorithmChoice {
    /// NSGA-II for two objectives, NSGA-III for three or more.
    #[default]
    Auto,
    /// NSGA-II (rank and crowding).
    Nsga2,
    /// NSGA-III (reference directions).
    Nsga3,
}

impl AlgorithmChoice {
    /// The algorithm a study of `m` objectives runs.
    pub fn resolve(self, m: usize) -> AlgorithmChoice {
        match self {
            AlgorithmChoice::Auto if m >= 3 => AlgorithmChoice::Nsga3,
            AlgorithmChoice::Auto => AlgorithmChoice::Nsga2,
            a => a,
        }
    }

    /// The name used in flags and files.
    pub fn name(self) -> &'static str {
        match self {
            AlgorithmChoice::Auto => "auto",
            AlgorithmChoice::Nsga2 => "nsga2",
            AlgorithmChoice::Nsga3 => "nsga3",
        }
    }
}

/// The knee method, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Knee {
    /// Farthest from the line through X and Y (normalised).
    Distance,
    /// Closest to the normalised utopia point.
    Utopia,
}

impl Knee {
    /// The name used in flags and files.
    pub fn name(self) -> &'static str {
        match self {
            Knee::Distance => "distance",
            Knee::Utopia => "utopia",
        }
    }

    /// The decision-making method.
    pub fn method(self) -> KneeMethod {
        match self {
            Knee::Distance => KneeMethod::Distance,
            Knee::Utopia => KneeMethod::Utopia,
        }
    }
}

/// Settings shared by `reproduce` and `optimize`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StudySettings {
    /// Base seed; study k of a run uses seed + k.
    pub seed: u64,
    /// Population size N.
    pub population: usize,
    /// Generations per study.
    pub generations: usize,
    /// Variation scheme.
    pub scheme: Scheme,
    /// How Z is picked.
    pub knee: Knee,
    /// The optimizer: `auto` (NSGA-II for two objectives, NSGA-III for more), `nsga2`,
    /// `nsga3`.
    pub algorithm: AlgorithmChoice,
    /// NSGA-III's Das–Dennis partitions (default: the most directions the population holds).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub partitions: Option<usize>,
    /// The double-objective studies of `reproduce`: (comfort metric, safety metric).
    #[serde(deserialize_with = "pairs_of_two")]
    pub pairs: Vec<[Metric; 2]>,
    /// Weights w_q of SNC and SNS; a metric not given weighs 1.
    #[serde(deserialize_with = "weights_or_one")]
    pub weights: RideMetrics,
}

/// The largest population a study accepts (memory grows with it; 10 000 × 10 000 designs
/// in a front would be hours of work).
pub const MAX_POPULATION: usize = 10_000;

/// The most generations a study accepts.
pub const MAX_GENERATIONS: usize = 100_000;

/// The largest base seed: 2^53 − 1, exact in every JSON reader; study k adds k.
pub const MAX_SEED: u64 = (1 << 53) - 1;

/// A population size, 4 to [`MAX_POPULATION`], or what was expected.
pub fn check_population(n: u64) -> std::result::Result<usize, String> {
    usize::try_from(n)
        .ok()
        .filter(|n| (4..=MAX_POPULATION).contains(n))
        .ok_or_else(|| format!("4 to {MAX_POPULATION} designs"))
}

/// A generation budget, 1 to [`MAX_GENERATIONS`], or what was expected.
pub fn check_generations(n: u64) -> std::result::Result<usize, String> {
    usize::try_from(n)
        .ok()
        .filter(|n| (1..=MAX_GENERATIONS).contains(n))
        .ok_or_else(|| format!("1 to {MAX_GENERATIONS} generations"))
}

/// A base seed, 0 to [`MAX_SEED`], or what was expected.
pub fn check_seed(n: u64) -> std::result::Result<u64, String> {
    (n <= MAX_SEED).then_some(n).ok_or_else(|| {
        format!("0 to {MAX_SEED} = 2^53 - 1 (study k uses seed + k; every JSON reader keeps such seeds exact)")
    })
}

/// NSGA-III's Das–Dennis partitions, 1 to [`MAX_PARTITIONS`], or what was expected.
pub fn check_partitions(n: u64) -> std::result::Result<usize, String> {
    usize::try_from(n)
        .ok()
        .filter(|n| (1..=MAX_PARTITIONS).contains(n))
        .ok_or_else(|| format!("1 to {MAX_PARTITIONS} partitions"))
}

/// The most Das–Dennis partitions a study accepts (with two objectives they are as many
/// directions as partitions plus one, which the population must hold).
pub const MAX_PARTITIONS: usize = MAX_POPULATION;

/// The default number of generations per study (converged: see docs/STUDY.md).
pub const DEFAULT_GENERATIONS: usize = 200;

/// The paper's five double-objective studies (SPEC §5 step 1).
pub const PAPER_PAIRS: [[Metric; 2]; 5] = {
    use Metric::*;
    [
        [SeatAcceleration, TyreForce],
        [SeatAcceleration, WheelVelocity],
        [SeatAcceleration, SuspensionDeflection],
        [PitchAcceleration, TyreForce],
        [RollAcceleration, TyreForce],
    ]
};

impl Default for StudySettings {
    fn default() -> Self {
        Self {
            seed: 1,
            population: 200,
            generations: DEFAULT_GENERATIONS,
            scheme: Scheme::SbxPm,
            knee: Knee::Distance,
            algorithm: AlgorithmChoice::Auto,
            partitions: None,
            pairs: PAPER_PAIRS.to_vec(),
            weights: RideMetrics::splat(1.0),
        }
    }
}

/// Objectives and constraints of `optimize`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OptimizeSettings {
    /// Two or more of SA PA RA TF TV SD SNC SNS.
    pub objectives: Vec<Objective>,
    /// Constraints such as `SD<=0.2`.
    pub constraints: Vec<Constraint>,
    /// Scales s_q, needed when SNC or SNS is an objective or constrained.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scales: Option<RideMetrics>,
}

impl Default for OptimizeSettings {
    fn default() -> Self {
        Self {
            objectives: vec![
                Objective::metric(Metric::SeatAcceleration),
                Objective::metric(Metric::TyreForce),
            ],
            constraints: Vec::new(),
            scales: None,
        }
    }
}

/// Weights by metric code; a metric not given weighs 1.
fn weights_or_one<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<RideMetrics, D::Error> {
    // By code as text, so that a value's error names its key (`study.weights.SA`).
    let given: BTreeMap<String, f64> = BTreeMap::deserialize(d)?;
    let mut w = RideMetrics::splat(1.0);
    for (code, v) in given {
        let m = Metric::ALL.into_iter().find(|m| m.code() == code).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "unknown metric {:?}: expected one of SA, PA, RA, TF, TV, SD",
                crate::output::excerpt(&code)
            ))
        })?;
        w.set(m, v);
    }
    Ok(w)
}

/// The pairs of `reproduce`, each exactly two metrics (a third is refused, not cut off).
fn pairs_of_two<'de, D: Deserializer<'de>>(
    d: D,
) -> std::result::Result<Vec<[Metric; 2]>, D::Error> {
    let given: Vec<Vec<Metric>> = Vec::deserialize(d)?;
    given
        .into_iter()
        .enumerate()
        .map(|(k, pair)| match pair[..] {
            [a, b] => Ok([a, b]),
            _ => {
                let codes: Vec<&str> = pair.iter().map(|m| m.code()).collect();
                Err(serde::de::Error::custom(format!(
                    "pair {k} is [{}], {} metrics: expected exactly two, e.g. [\"SA\", \"TF\"]",
                    codes.join(", "),
                    pair.len()
                )))
            }
        })
        .collect()
}
