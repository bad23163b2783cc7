//! The ten stochastic metrics of SPEC §7: their codes, units and names (the paper's car's,
//! as the crate has always named them; every family's are [`crate::model::RmsMetric`]).

use serde::{Deserialize, Serialize};

use crate::outputs::RideOutput;
use crate::weighting::Weighting;

/// The ISO 2631-1 weighting SPEC §7 applies to an output's PSD, if any: Wk on the seat's
/// acceleration, We on pitch and roll.
pub fn iso_weighting(o: RideOutput) -> Option<Weighting> {
    match o {
        RideOutput::SeatAcc => Some(Weighting::Wk),
        RideOutput::PitchAcc | RideOutput::RollAcc => Some(Weighting::We),
        _ => None,
    }
}

/// The codes of the ten stochastic metrics, in the order of [`StochasticMetrics::to_array`].
pub const STOCHASTIC_CODES: [&str; 10] =
    ["aw_SA", "aw_PA", "aw_RA", "av", "rms_SA", "rms_PA", "rms_RA", "rms_TF", "rms_TV", "rms_SD"];

/// The units of the ten stochastic metrics, in the same order.
pub const STOCHASTIC_UNITS: [&str; 10] =
    ["m/s²", "rad/s²", "rad/s²", "m/s²", "m/s²", "rad/s²", "rad/s²", "N", "m/s", "m"];

/// One of the ten stochastic metrics of SPEC §7, by its code.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct StochasticMetric(u8);

impl StochasticMetric {
    /// All ten, in the order of [`STOCHASTIC_CODES`].
    pub const ALL: [StochasticMetric; 10] = {
        let mut out = [StochasticMetric(0); 10];
        let mut k = 0;
        while k < 10 {
            out[k] = StochasticMetric(k as u8);
            k += 1;
        }
        out
    };

    /// Its code, e.g. `aw_SA`.
    pub fn code(self) -> &'static str {
        STOCHASTIC_CODES[self.0 as usize]
    }

    /// Its unit.
    pub fn unit(self) -> &'static str {
        STOCHASTIC_UNITS[self.0 as usize]
    }

    /// The metric of a code (exactly as written, e.g. `rms_TF`).
    pub fn from_code(code: &str) -> Option<Self> {
        STOCHASTIC_CODES.iter().position(|c| *c == code).map(|k| Self(k as u8))
    }

    /// A readable name.
    pub fn name(self) -> &'static str {
        [
            "Wk-weighted RMS seat acceleration",
            "We-weighted RMS pitch acceleration",
            "We-weighted RMS roll acceleration",
            "ISO 2631 comfort total",
            "RMS seat acceleration",
            "RMS pitch acceleration",
            "RMS roll acceleration",
            "RMS dynamic tyre force, worst wheel",
            "RMS wheel velocity, worst wheel",
            "RMS suspension deflection, worst wheel",
        ][self.0 as usize]
    }

    /// Whether it belongs to ride comfort (the accelerations and `av`).
    pub fn is_comfort(self) -> bool {
        self.0 < 7
    }
}

/// ISO 2631-1 factors of pitch (ry) and roll (rx) acceleration in the comfort total `av`.
pub const AV_FACTORS: (f64, f64) = (0.40, 0.63);

/// The ten metrics of SPEC §7 of one design on one random road.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[allow(non_snake_case, missing_docs)]
pub struct StochasticMetrics {
    /// Wk-weighted RMS seat acceleration, m/s².
    pub aw_SA: f64,
    /// We-weighted RMS pitch acceleration, rad/s².
    pub aw_PA: f64,
    /// We-weighted RMS roll acceleration, rad/s².
    pub aw_RA: f64,
    /// Comfort total `√(aw_SA² + (0.40 aw_PA)² + (0.63 aw_RA)²)`, m/s².
    pub av: f64,
    pub rms_SA: f64,
    pub rms_PA: f64,
    pub rms_RA: f64,
    /// RMS dynamic tyre force of the worst wheel, N.
    pub rms_TF: f64,
    /// RMS wheel velocity of the worst wheel, m/s.
    pub rms_TV: f64,
    /// RMS suspension deflection of the worst wheel, m.
    pub rms_SD: f64,
}

impl StochasticMetrics {
    /// The values in the order of [`STOCHASTIC_CODES`].
    pub fn to_array(&self) -> [f64; 10] {
        [
            self.aw_SA,
            self.aw_PA,
            self.aw_RA,
            self.av,
            self.rms_SA,
            self.rms_PA,
            self.rms_RA,
            self.rms_TF,
            self.rms_TV,
            self.rms_SD,
        ]
    }

    /// The value of one metric.
    pub fn get(&self, m: StochasticMetric) -> f64 {
        self.to_array()[m.0 as usize]
    }

    /// The metrics from values in the order of [`STOCHASTIC_CODES`].
    pub fn from_array(v: [f64; 10]) -> Self {
        Self {
            aw_SA: v[0],
            aw_PA: v[1],
            aw_RA: v[2],
            av: v[3],
            rms_SA: v[4],
            rms_PA: v[5],
            rms_RA: v[6],
            rms_TF: v[7],
            rms_TV: v[8],
            rms_SD: v[9],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::layouts::{Layout, PaperLayout, Weight};

    #[test]
    fn the_papers_integrands_weight_each_output_as_iso_weighting_says() {
        // Each output once unweighted, and once more weighted where iso_weighting says.
        for (o, output) in RideOutput::ALL.into_iter().enumerate() {
            let of: Vec<Weight> = PaperLayout::INTEGRANDS
                .iter()
                .filter(|i| i.output == o && !i.rate)
                .map(|i| i.weight)
                .collect();
            let expected = match iso_weighting(output) {
                Some(Weighting::Wk) => vec![Weight::Plain, Weight::Wk],
                Some(Weighting::We) => vec![Weight::Plain, Weight::We],
                None => vec![Weight::Plain],
            };
            assert_eq!(of, expected, "{output}");
        }
    }
}
