//! One colour per named design across every figure (and the explorer) of a report, and the
//! chosen points of a study as they are drawn: a design chosen twice (say best TV and best
//! SD of a six-objective study) is one mark labelled with both names.
//!
//! W red, Z blue, U purple; X — the best of a study's first objective, "best F1" when it has
//! more than two — green, Y (the best of its second) orange, the best of its third to
//! seventh objective brown, pink, olive, cyan and dark grey; the front's designs light grey.

use plotters::style::RGBColor;

use crate::objectives::Objective;
use crate::studydir::{Point, PointLabel};

/// The reference design W.
pub const W: RGBColor = RGBColor(214, 39, 40);
/// The trade-off (knee) point Z.
pub const Z: RGBColor = RGBColor(31, 119, 180);
/// U, nearest the normalised utopia point.
pub const U: RGBColor = RGBColor(148, 103, 189);
/// The designs of a front.
pub const FRONT: RGBColor = RGBColor(150, 150, 150);
/// The best design of a study's k-th objective (X and Y are the first two).
const BEST: [RGBColor; 7] = [
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(80, 80, 80),
];

/// The colour of a chosen point of a study with `objectives`.
pub fn of(label: &PointLabel, objectives: &[Objective]) -> RGBColor {
    match label {
        PointLabel::X(_) => BEST[0],
        PointLabel::Y(_) => BEST[1],
        PointLabel::Z(_) => Z,
        PointLabel::U(_) => U,
        PointLabel::Best(o) => {
            let k = objectives.iter().position(|x| x == o).unwrap_or(BEST.len() - 1);
            BEST[k.min(BEST.len() - 1)]
        }
    }
}

/// The colour of a design named as in the spectra's columns (`X`, `Z1`, `best_aw_SA`, `W`)
/// or in a table row (`SA-TF X`): the last word is the label.
pub fn of_name(name: &str, objectives: &[Objective]) -> RGBColor {
    if name == "W" {
        return W;
    }
    let label = match name.strip_prefix("best_") {
        Some(code) => format!("best {code}"),
        None => name.to_string(),
    };
    let label = match label.find("best ") {
        Some(k) => label[k..].to_string(),
        None => label.rsplit(' ').next().unwrap_or_default().to_string(),
    };
    label.parse::<PointLabel>().map_or(BEST[BEST.len() - 1], |l| of(&l, objectives))
}

/// `#rrggbb`.
pub fn hex(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// A chosen design of a study as drawn: every label it was chosen under, its colour (the
/// first label's) and the point (the first of them).
pub struct Chosen<'a> {
    /// The labels joined, e.g. `best TV, best SD`.
    pub label: String,
    /// Its colour.
    pub colour: RGBColor,
    /// The first point chosen as this design.
    pub point: &'a Point,
}

/// The chosen points of `study` (with `objectives`), identical designs merged, in the order
/// of their first label.
pub fn chosen<'a>(points: &'a [Point], study: &str, objectives: &[Objective]) -> Vec<Chosen<'a>> {
    let mut out: Vec<(&'a [f64], Chosen<'a>)> = Vec::new();
    for p in points.iter().filter(|p| p.study == study) {
        match out.iter_mut().find(|(d, _)| *d == p.design.as_slice()) {
            Some((_, c)) => {
                c.label.push_str(", ");
                c.label.push_str(&p.label.to_string());
            }
            None => out.push((
                p.design.as_slice(),
                Chosen { label: p.label.to_string(), colour: of(&p.label, objectives), point: p },
            )),
        }
    }
    out.into_iter().map(|(_, c)| c).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_label_has_one_colour_whatever_names_it() {
        let objectives: Vec<Objective> =
            ["aw_SA", "rms_TF", "SA"].iter().map(|c| c.parse().unwrap()).collect();
        let best_first = of(&PointLabel::Best(objectives[0].clone()), &objectives);
        assert_eq!(best_first, of(&PointLabel::X(None), &objectives));
        assert_eq!(of_name("best_aw_SA", &objectives), best_first);
        assert_eq!(of_name("aw_SA-rms_TF-SA best rms_TF", &objectives), BEST[1]);
        assert_eq!(of_name("SA-TF Z3", &objectives), Z);
        assert_eq!(of_name("W", &objectives), W);
        assert_eq!(hex(W), "#d62728");
    }
}
