//! A random-road study's chosen points against W in the frequency domain: the seat's heave
//! transmissibility and the Wk-weighted seat PSD (`responses/spectra.csv`), and their
//! `aw_SA` and `av` over the ISO 2631-1 comfort bands. Designs with the same spectra (one
//! design chosen twice) are one line with both names.

use crate::error::{Error, Result};
use crate::objectives::Objective;
use crate::output::sig;
use crate::report::figures::Figure;
use crate::report::palette;
use crate::report::plots::Line;
use crate::report::spectrum_plots::{self, ComfortMark};
use crate::studydir::comfort::comfort_reaction;
use crate::studydir::spectra::design_columns;
use crate::studydir::summary::RandomRoadResponses;
use crate::studydir::Series;

/// Decades shown below the highest transmissibility.
const T_DECADES: f64 = 6.0;
/// Decades shown below the highest weighted PSD.
const PSD_DECADES: f64 = 5.0;

/// One design of the spectra as drawn: its names, colour, spectra and comfort values.
struct Drawn {
    name: String,
    colour: plotters::style::RGBColor,
    t: Vec<(f64, f64)>,
    wpsd: Vec<(f64, f64)>,
    aw: f64,
    av: f64,
}

/// The share of ∫ PSD df (trapezoids over the grid) on the intervals where the PSD lies
/// below `floor`.
fn share_below(psd: &[(f64, f64)], floor: f64) -> f64 {
    let (mut below, mut total) = (0.0, 0.0);
    for w in psd.windows(2) {
        let area = 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0);
        total += area;
        if w[0].1 < floor && w[1].1 < floor {
            below += area;
        }
    }
    if total > 0.0 {
        below / total
    } else {
        0.0
    }
}

/// The figures of a random-road study whose chosen points are of a study with `objectives`.
pub fn random_road(
    spectra: &Series,
    rr: &RandomRoadResponses,
    objectives: &[Objective],
) -> Result<Vec<Figure>> {
    let column = |name: &str| {
        spectra
            .points(name)
            .ok_or_else(|| Error::Failed(format!("responses/spectra.csv lacks {name}")))
    };
    let mut drawn: Vec<Drawn> = Vec::new();
    for (k, n) in rr.designs.iter().enumerate() {
        let [t_name, wpsd_name] = design_columns(n);
        let (t, wpsd) = (column(&t_name)?, column(&wpsd_name)?);
        let name = n.replace("best_", "best ");
        match drawn.iter_mut().find(|d| d.t == t && d.wpsd == wpsd && n != "W") {
            Some(d) => {
                d.name.push_str(", ");
                d.name.push_str(&name);
            }
            None => drawn.push(Drawn {
                name,
                colour: palette::of_name(n, objectives),
                t,
                wpsd,
                aw: rr.aw_sa[k],
                av: rr.av[k],
            }),
        }
    }
    let lines = |f: fn(&Drawn) -> &Vec<(f64, f64)>| -> Vec<Line<'_>> {
        drawn
            .iter()
            .map(|d| Line { name: d.name.clone(), points: f(d), colour: d.colour })
            .collect()
    };
    let aw: Vec<String> = drawn.iter().map(|d| format!("{} {}", d.name, sig(d.aw, 4))).collect();
    let top = drawn.iter().flat_map(|d| d.wpsd.iter().map(|p| p.1)).fold(0.0, f64::max);
    let floor = top * 10f64.powf(-PSD_DECADES);
    let cut = drawn.iter().map(|d| share_below(&d.wpsd, floor)).fold(0.0, f64::max);
    let seat = rr.output == "SA";
    let (who, accel) = if seat { ("Seat", "z̈p") } else { ("Body", "z̈") };
    let aw_code = format!("aw_{}", rr.output);
    let mut out = vec![
        Figure::plain(
            if seat { "seat-transmissibility.svg" } else { "body-transmissibility.svg" },
            spectrum_plots::log_lines(
                &format!("{who} heave transmissibility"),
                "frequency [Hz]",
                &format!("|{accel} / z̈road|"),
                &lines(|d| &d.t),
                true,
                Some(T_DECADES),
            )?,
            format!("{who} heave transmissibility |{accel}/z̈_road| of the chosen points and W, all wheels moving together (log–log; the axis ends {T_DECADES} decades below the highest value)."),
        ),
        Figure::plain(
            if seat { "weighted-seat-psd.svg" } else { "weighted-body-psd.svg" },
            spectrum_plots::log_lines(
                &format!("Wk-weighted {} acceleration PSD", who.to_lowercase()),
                "frequency [Hz]",
                "PSD [(m/s²)²/Hz]",
                &lines(|d| &d.wpsd),
                true,
                Some(PSD_DECADES),
            )?,
            format!(
                "Wk-weighted {}-acceleration PSD on {} (log–log); its integral over the band is {aw_code}²: {} m/s². The axis ends {PSD_DECADES} decades below the highest value ({} (m/s²)²/Hz): the parts of the spectra below it hold at most {} % of a design's {aw_code}².",
                who.to_lowercase(),
                rr.road,
                aw.join(", "),
                sig(floor, 2),
                sig(100.0 * cut, 2)
            ),
        ),
    ];
    let marks: Vec<ComfortMark> = drawn
        .iter()
        .map(|d| ComfortMark { name: d.name.clone(), aw: d.aw, av: d.av, colour: d.colour })
        .collect();
    let reactions: Vec<String> = marks
        .iter()
        .map(|m| format!("{}: av {} m/s², {}", m.name, sig(m.av, 3), comfort_reaction(m.av)))
        .collect();
    out.push(Figure::plain(
        "comfort-bands.svg",
        spectrum_plots::comfort_bands(
            "Comfort on the study's random road (ISO 2631-1)",
            &marks,
            seat,
        )?,
        format!(
            "{aw_code} and av of the chosen points and W on {} against the reaction bands of ISO 2631-1 Annex C, shaded behind the designs where they overlap as in the standard, each band's range a bar of its colour beside its name. {}.",
            rr.road,
            reactions.join("; ")
        ),
    ));
    Ok(out)
}

/// Decades of P_LO shown below the highest value.
const P_LO_DECADES: f64 = 12.0;

/// The lift-off probability of Z and W against speed on the study's random road
/// (`responses/lift_off.csv`).
pub fn lift_off(
    series: &Series,
    rr: &RandomRoadResponses,
    objectives: &[Objective],
) -> Result<Figure> {
    let columns = rr
        .lift_off
        .iter()
        .map(|n| {
            series
                .points(&crate::studydir::spectra::lift_off_column(n))
                .map(|p| (n, p))
                .ok_or_else(|| Error::Failed(format!("responses/lift_off.csv lacks {n}")))
        })
        .collect::<Result<Vec<_>>>()?;
    let lines: Vec<Line<'_>> = columns
        .iter()
        .map(|(n, p)| Line {
            name: n.to_string(),
            points: p,
            colour: palette::of_name(n, objectives),
        })
        .collect();
    let at = |v: f64| {
        columns
            .iter()
            .filter_map(|(n, p)| {
                p.iter().find(|q| q.0 == v).map(|q| format!("{n} {}", sig(q.1, 3)))
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    Ok(Figure::plain(
        "lift-off.svg",
        spectrum_plots::log_lines(
            "Probability of lift-off against speed",
            "speed [m/s]",
            "P_LO",
            &lines,
            true,
            Some(P_LO_DECADES),
        )?,
        format!(
            "P_LO, the probability that the worst wheel's tyre leaves the road (its dynamic load below minus its static load), of Z and W on the study's road spectrum ({}) driven at 10 to 40 m/s (log–log; the axis ends {P_LO_DECADES} decades below the highest value). At 20 m/s: {}; at 40 m/s: {}.",
            rr.road,
            at(20.0),
            at(40.0)
        ),
    ))
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_share_below_a_floor() {
        let psd = [(0.0, 1.0), (1.0, 1.0), (2.0, 0.001), (3.0, 0.001)];
        // Areas 1, 0.5005, 0.001: only the last interval lies wholly below 0.01.
        let s = super::share_below(&psd, 0.01);
        assert!((s - 0.001 / 1.5015).abs() < 1e-12);
    }
}
