//! The report's figures from the typed files: the fronts with their chosen points and W
//! (the paper's Figs. 3–8); the responses ([`super::responses`]), spectra
//! ([`super::spectra`]) and convergence ([`super::convergence`]) are drawn beside.

use moea::dominance::dominates;

use crate::error::{Error, Result};
use crate::objectives::{Objective, Weighting};
use crate::report::front_figure::{self, Marked};
use crate::report::palette::{self, chosen};
use crate::report::plots::{Key, PlotMap, Swatch};
use crate::report::study::Study;
use crate::studydir::values::column_value;
use crate::studydir::{Point, Summary};

/// One figure: its file under `figures/`, its SVG and its caption.
pub struct Figure {
    /// File name, e.g. `front-SA-TF.svg`.
    pub file: String,
    /// The SVG document.
    pub svg: String,
    /// The caption.
    pub caption: String,
    /// Where a front's designs lie in the SVG, for the explorer to draw on it.
    pub overlay: Option<Overlay>,
}

impl Figure {
    /// A figure the explorer does not draw on.
    pub fn plain(file: impl Into<String>, svg: String, caption: impl Into<String>) -> Self {
        Self { file: file.into(), svg, caption: caption.into(), overlay: None }
    }
}

/// A front figure's axes: which study, which columns of its front, and where they lie.
pub struct Overlay {
    /// The study.
    pub study: String,
    /// The x axis's column (an objective's code).
    pub x: String,
    /// The y axis's column.
    pub y: String,
    /// Data to pixels.
    pub map: PlotMap,
}

/// The figure-number prefix (`Fig. 3: `) when the study is the paper's, else nothing.
pub fn numbered(paper: bool, n: usize) -> String {
    if paper {
        format!("Fig. {n}: ")
    } else {
        String::new()
    }
}

/// The legend entry of W.
pub fn w_key() -> Key {
    Key::new("W: Shirahatti et al. 2008", Swatch::Dot(palette::W))
}

/// W's values of a study's first two objectives: its columns, or (aggregates over
/// scenarios, SA@max, …) the study's own record of W.
fn w_at(st: &Study, summary: &Summary, weighting: Option<&Weighting>) -> Option<(f64, f64)> {
    let (a, b) = (&st.objectives[0], &st.objectives[1]);
    let value = |o: &Objective| column_value(o, &summary.columns, &summary.w, weighting);
    let at = (value(a), value(b));
    if at.0.is_finite() && at.1.is_finite() {
        return Some(at);
    }
    let w = summary.studies.iter().find(|s| s.study == st.name)?.w_objectives.as_ref()?;
    (w.len() >= 2).then(|| (w[0], w[1]))
}

/// The fronts: one figure per study, in its first two objectives (a projection for three
/// or more).
pub fn fronts(
    studies: &[Study],
    points: &[Point],
    summary: &Summary,
    weighting: Option<&Weighting>,
    paper: bool,
) -> Result<Vec<Figure>> {
    let mut out = Vec::new();
    let columns = &summary.columns;
    for (k, st) in studies.iter().enumerate() {
        let (a, b) = (&st.objectives[0], &st.objectives[1]);
        let (ca, cb) = (st.front.column(a), st.front.column(b));
        let (Some(ca), Some(cb)) = (ca, cb) else {
            return Err(Error::Failed(format!("front {} lacks its objectives", st.name)));
        };
        let pts: Vec<(f64, f64)> =
            st.front.rows.iter().map(|r| (r.values[ca], r.values[cb])).collect();
        let many = st.objectives.len() > 2;
        let mut marks = Vec::new();
        let mut keys = vec![Key::new(
            if many { "front (projection)" } else { "front" },
            Swatch::Dot(palette::FRONT),
        )];
        for c in chosen(points, &st.name, &st.objectives) {
            let at = (c.point.f[0], c.point.f[1]);
            marks.push(Marked {
                label: c.label.clone(),
                at,
                colour: c.colour,
                triangle: false,
                fit: true,
            });
            keys.push(Key::new(c.label, Swatch::Dot(c.colour)));
        }
        let weighted = a.is_weighted() || b.is_weighted();
        if weighted {
            let value = |o: &Objective, v: &[f64]| column_value(o, columns, v, weighting);
            let mut kinds: Vec<(char, Vec<String>, plotters::style::RGBColor)> = Vec::new();
            for p in points.iter().filter(|p| p.study != st.name) {
                let objectives = &summary
                    .studies
                    .iter()
                    .find(|s| s.study == p.study)
                    .map_or(&[][..], |s| &s.objectives[..]);
                let colour = palette::of(&p.label, objectives);
                let at = (value(a, &p.values), value(b, &p.values));
                let label = p.label.to_string();
                let kind = label.chars().next().unwrap_or('?');
                match kinds.iter_mut().find(|g| g.0 == kind) {
                    Some(g) => g.1.push(label.clone()),
                    None => kinds.push((kind, vec![label.clone()], colour)),
                }
                marks.push(Marked { label, at, colour, triangle: true, fit: true });
            }
            for (_, labels, colour) in kinds {
                let name = match labels.as_slice() {
                    [one] => one.clone(),
                    [first, .., last] => format!("{first}…{last}"),
                    [] => continue,
                };
                keys.push(Key::new(name, Swatch::Triangle(colour)));
            }
        }
        let wat = w_at(st, summary, weighting);
        if let Some(at) = wat {
            marks.push(Marked {
                label: "W".into(),
                at,
                colour: palette::W,
                triangle: false,
                fit: false,
            });
            keys.push(w_key());
        }
        let title = if many {
            format!("{}Front {}: projection on {a} and {b}", numbered(paper, k + 3), st.name)
        } else {
            format!("{}Pareto front {a} vs {b}", numbered(paper, k + 3))
        };
        let (svg, map) = front_figure::front(&title, &a.label(), &b.label(), &pts, &marks, &keys)?;
        let off = wat
            .filter(|w| !(map.x.0..=map.x.1).contains(&w.0) || !(map.y.0..=map.y.1).contains(&w.1));
        let grey = if many {
            format!(
                "Grey: the {} designs of the front of all {} objectives, projected onto {a} and {b} (in these two alone they need not be non-dominated). Best of each objective, U nearest the normalised utopia point, Z the knee",
                pts.len(),
                st.objectives.len()
            )
        } else {
            format!(
                "Grey: the {} non-dominated designs of the final population. X is the best {a}, Y the best {b}, Z the trade-off point",
                pts.len()
            )
        };
        let w_text = match wat {
            None => String::new(),
            Some(w) => {
                let dominated = pts.iter().any(|&(x, y)| dominates(&[x, y], &[w.0, w.1]));
                format!(
                    "; W is the reference design of Shirahatti et al. (2008), {}{}",
                    match (many, dominated) {
                        (true, _) => "shown in the same projection",
                        (false, true) => "dominated by the front",
                        (false, false) => "not dominated by this front",
                    },
                    if off.is_some() {
                        "; it lies off these axes, which are fitted to the front: it is drawn at the edge, the arrow pointing to it, with its values"
                    } else {
                        ""
                    }
                )
            }
        };
        let caption = format!(
            "{title}. {grey}{}{w_text}.",
            if weighted { "; triangles: the points of the other studies" } else { "" },
        );
        out.push(Figure {
            file: format!("front-{}.svg", crate::studydir::names::file_stem(&st.name)),
            svg,
            caption,
            overlay: Some(Overlay { study: st.name.clone(), x: a.code(), y: b.code(), map }),
        });
    }
    Ok(out)
}
