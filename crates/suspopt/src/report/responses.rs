//! The time responses of the chosen design against W (the paper's Figs. 9–14 on the study
//! road, 16 and 18 on the bump roads), each labelled with the quantity it plots: a wheel
//! quantity's trace is Σ_i |TF_i(t)|, the sum over the wheels at each instant, whose peak is
//! not the tables' TF (the sum of each wheel's own peak, Σ_i max_t |TF_i(t)|).

use ride::Metric;

use crate::error::{Error, Result};
use crate::output::sig;
use crate::report::figures::{numbered, Figure};
use crate::report::palette;
use crate::report::plots::{self, Line};
use crate::studydir::responses::{bump_columns, study_road_column, BUMP_ROADS};
use crate::studydir::summary::BumpRoads;
use crate::studydir::Series;

/// The largest |value| of a sampled signal.
fn peak(s: &[(f64, f64)]) -> f64 {
    s.iter().map(|p| p.1.abs()).fold(0.0, f64::max)
}

/// The responses of the chosen design (`label`) against W on the study road; `exact` holds
/// each metric's exact value (of the tables) for the design and W, in [`Metric::ALL`]'s
/// order, where the directory has them.
pub fn study_road(
    series: &Series,
    label: &str,
    road: &str,
    paper: bool,
    exact: Option<[(f64, f64); 6]>,
) -> Result<Vec<Figure>> {
    let axes = [
        ("SA", "seat acceleration z̈p(t) [m/s²]"),
        ("PA", "body pitch acceleration θ̈(t) [rad/s²]"),
        ("RA", "body roll acceleration φ̈(t) [rad/s²]"),
        ("Σ|TF_i(t)|", "Σ_i |TF_i(t)|, dynamic tyre forces [N]"),
        ("Σ|TV_i(t)|", "Σ_i |TV_i(t)|, wheel velocities [m/s]"),
        ("Σ|SD_i(t)|", "Σ_i |SD_i(t)|, suspension deflections [m]"),
    ];
    let mut out = Vec::new();
    for (k, (m, (shown, axis))) in Metric::ALL.into_iter().zip(axes).enumerate() {
        let q = m.code();
        let column = |who: &str| {
            series
                .points(&study_road_column(who, q))
                .ok_or_else(|| Error::Failed(format!("the study-road responses lack {who}_{q}")))
        };
        let (z, wv) = (column(label)?, column("W")?);
        let (pz, pw) = (peak(&z), peak(&wv));
        let wheels = !m.is_comfort();
        let title = format!("{}{shown} of {label} and W, study road", numbered(paper, 9 + k));
        let what = if wheels {
            format!(
                "the sum over the four wheels of |{q}_i(t)| at each instant; the peak of that sum"
            )
        } else {
            format!("the peak of |{q}(t)|")
        };
        let tables = match exact {
            Some(e) if wheels => format!(
                " The tables' {q} is another quantity, the sum of each wheel's own peak Σ_i max_t |{q}_i(t)|: {label} {}, W {}.",
                sig(e[k].0, 5),
                sig(e[k].1, 5)
            ),
            Some(e) => format!(" The exact peaks of the tables: {label} {}, W {}.", sig(e[k].0, 5), sig(e[k].1, 5)),
            None => String::new(),
        };
        let caption = format!(
            "{title}: {road}. The trace is {what}, sampled at 1 ms: {label} {}, W {} ({:+.1} % for {label}).{tables}",
            sig(pz, 4),
            sig(pw, 4),
            100.0 * (pz / pw - 1.0)
        );
        let peak_name = if wheels { "peak of the sum" } else { "peak" };
        let lines = [
            Line {
                name: format!("{label}: {peak_name} {}", sig(pz, 4)),
                points: &z,
                colour: palette::Z,
            },
            Line {
                name: format!("W: {peak_name} {}", sig(pw, 4)),
                points: &wv,
                colour: palette::W,
            },
        ];
        out.push(Figure::plain(
            format!("study-road-{q}.svg"),
            plots::lines(&title, "time [s]", axis, &lines)?,
            caption,
        ));
    }
    Ok(out)
}

/// The seat acceleration of the chosen design against W on the paper's two bump roads.
pub fn bump_roads(
    low: &Series,
    high: &Series,
    peaks: &BumpRoads,
    label: &str,
    paper: bool,
) -> Result<Vec<Figure>> {
    let mut out = Vec::new();
    let [_, point_sa, w_sa] = bump_columns(label);
    for (road, series, peak, fig, what) in [
        (BUMP_ROADS[0], low, peaks.low, 16, "two bumps λ = 20 m at 20 m/s (1 Hz)"),
        (BUMP_ROADS[1], high, peaks.high, 18, "ten bumps λ = 0.4 m at 20 m/s (50 Hz)"),
    ] {
        let column = |c: &str| {
            series.points(c).ok_or_else(|| Error::Failed(format!("{road} responses lack {c}")))
        };
        let (z, wv) = (column(&point_sa)?, column(&w_sa)?);
        let title = format!("{}seat acceleration of {label} and W, {road}", numbered(paper, fig));
        let change = if peak.improvement_percent >= 0.0 { "lowers" } else { "raises" };
        let caption = format!(
            "{title}: {what}, h = 5 cm. {label} {change} W's peak seat acceleration by {:.1} % (exact maxima: {label} {}, W {} m/s²{}).",
            peak.improvement_percent.abs(),
            sig(peak.point_sa, 4),
            sig(peak.w_sa, 4),
            if paper { "; the paper reports about 10 %" } else { "" }
        );
        let lines = [
            Line {
                name: format!("{label}: peak {}", sig(peak.point_sa, 4)),
                points: &z,
                colour: palette::Z,
            },
            Line {
                name: format!("W: peak {}", sig(peak.w_sa, 4)),
                points: &wv,
                colour: palette::W,
            },
        ];
        out.push(Figure::plain(
            format!("{road}-SA.svg"),
            plots::lines(&title, "time [s]", "seat acceleration z̈p(t) [m/s²]", &lines)?,
            caption,
        ));
    }
    Ok(out)
}
