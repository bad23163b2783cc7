//! The convergence figure: each study's hypervolume per generation over its final value.
//! Up to three objectives the hypervolume is exact; from four on the history holds a seeded
//! Monte Carlo estimate, drawn with a band of two standard errors so that its noise (which
//! takes it above its final value) is not read as progress.

use crate::error::Result;
use crate::report::plots::{self, Band, Line};
use crate::report::study::Study;
use crate::studydir::history::{is_estimated, MONTE_CARLO_SAMPLES};
use crate::studydir::Summary;

/// The relative standard error of a Monte Carlo hypervolume `hv` from `n` uniform samples
/// of a box of `volume`: √((1 − p)/(n p)) for the hit fraction p = hv/volume.
pub fn relative_standard_error(hv: f64, volume: f64, n: usize) -> f64 {
    let p = (hv / volume).clamp(0.0, 1.0);
    if p > 0.0 && n > 0 {
        ((1.0 - p) / (n as f64 * p)).sqrt()
    } else {
        f64::INFINITY
    }
}

/// A count with its digits in groups of three, `20 000`.
fn grouped(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (k, c) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// The box an estimate sampled: from each objective's best value to the reference point.
/// The estimator's box starts at the best values of the front's designs inside the
/// reference box, never below these: this volume is at least the sampled one, its hit
/// fraction at most the true one, and the error drawn from it at least the estimate's.
fn sampled_volume(best: &[f64], reference: &[f64]) -> f64 {
    best.iter().zip(reference).map(|(b, r)| (r - b).max(0.0)).product()
}

/// Hypervolume per generation of every study, divided by its final value; a band of ±2
/// standard errors for the Monte Carlo estimates.
pub fn convergence(studies: &[Study], summary: &Summary) -> Result<super::figures::Figure> {
    let mut series = Vec::new();
    let mut bands = Vec::new();
    for (k, st) in studies.iter().enumerate() {
        let last = st.history.last().map_or(1.0, |h| h.hypervolume);
        let scale = if last > 0.0 { last } else { 1.0 };
        let colour = plots::palette(k);
        series.push((
            st.name.clone(),
            st.history
                .iter()
                .map(|h| (h.generation as f64, h.hypervolume / scale))
                .collect::<Vec<_>>(),
            colour,
        ));
        let reference =
            summary.studies.iter().find(|s| s.study == st.name).map(|s| &s.reference_point);
        if let (true, Some(reference)) = (is_estimated(st.objectives.len()), reference) {
            let points = st
                .history
                .iter()
                .filter(|h| h.hypervolume > 0.0)
                .map(|h| {
                    let volume = sampled_volume(&h.best, reference);
                    let e = relative_standard_error(h.hypervolume, volume, MONTE_CARLO_SAMPLES);
                    let v = h.hypervolume / scale;
                    (h.generation as f64, v * (1.0 - 2.0 * e).max(0.0), v * (1.0 + 2.0 * e))
                })
                .collect();
            bands.push(Band { name: format!("{}: ±2 standard errors", st.name), points, colour });
        }
    }
    let lines: Vec<Line> =
        series.iter().map(|(n, p, c)| Line { name: n.clone(), points: p, colour: *c }).collect();
    let estimated: Vec<String> = studies
        .iter()
        .filter(|s| is_estimated(s.objectives.len()))
        .map(|s| s.name.clone())
        .collect();
    let exact = estimated.len() < studies.len();
    let mut caption = String::from("Hypervolume of each study's feasible first front per generation, divided by its final value (each study's reference point is in history/<study>.csv).");
    if exact {
        caption.push_str(if estimated.is_empty() {
            " The hypervolume is exact: a line that stays at 1 has stopped improving."
        } else {
            " Up to three objectives the hypervolume is exact."
        });
    }
    if !estimated.is_empty() {
        caption.push_str(&format!(
            " For {} (four or more objectives) it is a Monte Carlo estimate from {} seeded samples (the same seed every generation) of the box from the population's best values to the reference point, and its final value is an estimate too: the band is ±2 standard errors of each estimate (relative error √((1−p)/(n p)) for the hit fraction p of n samples; drawn from the box of the best values, which is at least the sampled one, so the band is no narrower than the estimate's), and a line within its band of 1 is as close to converged as the estimate can tell.",
            estimated.join(", "),
            grouped(MONTE_CARLO_SAMPLES)
        ));
    }
    let y_label = if estimated.is_empty() {
        "hypervolume / final hypervolume"
    } else {
        "hypervolume (estimate) / final value"
    };
    Ok(super::figures::Figure::plain(
        "convergence.svg",
        plots::lines_with_bands(
            "Convergence: hypervolume per generation",
            "generation",
            y_label,
            &lines,
            &bands,
        )?,
        caption,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_standard_error_of_a_hit_fraction() {
        // p = 1/4 of 20 000 samples: √(0.75/5000) = 1.22 %.
        let e = relative_standard_error(0.25, 1.0, 20_000);
        assert!((e - (0.75f64 / 5000.0).sqrt()).abs() < 1e-15);
        assert_eq!(relative_standard_error(1.0, 1.0, 20_000), 0.0);
        assert!(relative_standard_error(0.0, 1.0, 20_000).is_infinite());
        assert_eq!(sampled_volume(&[1.0, 2.0], &[3.0, 5.0]), 6.0);
        assert_eq!(
            [grouped(20_000), grouped(999), grouped(1_234_567)],
            ["20 000", "999", "1 234 567"]
        );
    }
}
