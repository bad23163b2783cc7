//! The paper's Tables 3–5 (and Table 6, time-domain comfort on the bump roads) as cells, rendered as Markdown (`table3.md` …) or as HTML (the
//! report) from the same content.

use ride::comfort::{COMFORT_CODES, COMFORT_UNITS};
use ride::{Metric, RideMetrics, DESIGN_UNITS, DESIGN_VARIABLES, PAPER_TABLE_4};

use crate::objectives::Objective;
use crate::output::{html_escape, sig};
use crate::studydir::summary::BumpRoads;
use crate::studydir::Point;

/// A table of text cells; the first column is a row label.
pub struct Cells {
    /// Column headers.
    pub header: Vec<String>,
    /// Rows of cells.
    pub rows: Vec<Vec<String>>,
}

impl Cells {
    /// A Markdown table (`|` in cells escaped).
    pub fn markdown(&self) -> String {
        let line = |cells: &[String]| {
            format!(
                "| {} |\n",
                cells.iter().map(|c| c.replace('|', "\\|")).collect::<Vec<_>>().join(" | ")
            )
        };
        let mut s = line(&self.header);
        s.push_str(&format!("|{}\n", "---|".repeat(self.header.len())));
        for r in &self.rows {
            s.push_str(&line(r));
        }
        s
    }

    /// An HTML table, cells escaped.
    pub fn html(&self) -> String {
        let mut s = String::from("<table><tr>");
        for h in &self.header {
            s.push_str(&format!("<th>{}</th>", html_escape(h)));
        }
        s.push_str("</tr>");
        for r in &self.rows {
            s.push_str("<tr>");
            for c in r {
                s.push_str(&format!("<td>{}</td>", html_escape(c)));
            }
            s.push_str("</tr>");
        }
        s.push_str("</table>");
        s
    }
}

fn metric_headers() -> impl Iterator<Item = String> {
    Metric::ALL.into_iter().map(|m| format!("{} [{}]", m.code(), m.unit()))
}

/// Table 3: F1..Fm, the design (whole N/m and N·s/m) and the measured `columns` of every
/// point.
pub fn table3(points: &[Point], columns: &[Objective]) -> Cells {
    let m = points.iter().map(|p| p.f.len()).max().unwrap_or(2);
    let mut header: Vec<String> = vec!["study".into(), "point".into()];
    header.extend((1..=m).map(|k| format!("F{k}")));
    header.extend(DESIGN_VARIABLES.iter().zip(DESIGN_UNITS).map(|(n, u)| format!("{n} [{u}]")));
    header.extend(columns.iter().map(|c| format!("{} [{}]", c.code(), c.quantity.unit())));
    let rows = points
        .iter()
        .map(|p| {
            let mut r = vec![p.study.clone(), p.label.to_string()];
            r.extend((0..m).map(|k| p.f.get(k).map_or(String::new(), |&v| sig(v, 5))));
            r.extend(p.design.to_array().iter().map(|v| format!("{v:.0}")));
            r.extend(p.values.iter().map(|&v| sig(v, 5)));
            r
        })
        .collect();
    Cells { header, rows }
}

/// Table 4: W's metrics; beside the paper's, and the difference, when the study is on the
/// paper's car and step road (`compare`).
pub fn table4(w: &RideMetrics, compare: bool) -> Cells {
    let mut header = vec![String::new()];
    header.extend(metric_headers());
    let row = |label: &str, cells: Vec<String>| {
        let mut r = vec![label.to_string()];
        r.extend(cells);
        r
    };
    let mut rows = vec![row("W (suspopt)", w.to_array().iter().map(|&v| sig(v, 5)).collect())];
    if compare {
        let paper = PAPER_TABLE_4.to_array();
        rows.push(row("W (paper)", paper.iter().map(|&v| sig(v, 5)).collect()));
        rows.push(row(
            "difference",
            w.to_array()
                .iter()
                .zip(paper)
                .map(|(v, p)| format!("{:+.2} %", 100.0 * (v / p - 1.0)))
                .collect(),
        ));
    }
    Cells { header, rows }
}

/// Table 5: the maximum seat acceleration of W and of every trade-off point (with its
/// `sa`), and the improvement.
pub fn table5(w: &RideMetrics, points: &[(&Point, f64)]) -> Cells {
    let mut rows = vec![vec!["W".to_string(), sig(w.SA, 5), String::new()]];
    for (p, sa) in points.iter().filter(|p| p.0.label.is_tradeoff()) {
        rows.push(vec![
            p.label.to_string(),
            sig(*sa, 5),
            format!("{:.1} %", 100.0 * (w.SA - sa) / w.SA),
        ]);
    }
    let header =
        ["point", "max |z̈p| [m/s²]", "improvement over W"].iter().map(|s| s.to_string()).collect();
    Cells { header, rows }
}

/// Table 6: the time-domain comfort (ISO 2631-1 §6) of the response point and W on the
/// paper's bump roads, if the summary has it.
pub fn comfort_table(label: &str, bumps: &BumpRoads) -> Option<Cells> {
    let mut rows = Vec::new();
    for (road, b) in [("bumps-low (1 Hz)", &bumps.low), ("bumps-high (50 Hz)", &bumps.high)] {
        for (who, c) in [(label, b.point_comfort?), ("W", b.w_comfort?)] {
            let mut r = vec![road.to_string(), who.to_string()];
            r.extend(c.iter().map(|v| sig(*v, 4)));
            rows.push(r);
        }
    }
    let mut header = vec!["road".to_string(), "point".to_string()];
    header.extend(COMFORT_CODES.iter().zip(COMFORT_UNITS).map(|(c, u)| format!("{c} [{u}]")));
    Some(Cells { header, rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table4_of_the_paper_values_shows_no_difference() {
        let t = table4(&PAPER_TABLE_4, true);
        assert_eq!(t.rows[2][1..], ["+0.00 %"; 6].map(String::from));
        assert!(t.markdown().starts_with("|  | SA [m/s²] |"));
        assert!(t.html().contains("<td>39246</td>"));
        // Off the paper's conditions there is nothing to compare with.
        assert_eq!(table4(&PAPER_TABLE_4, false).rows.len(), 1);
    }

    #[test]
    fn pipes_are_escaped_in_markdown() {
        let t = table5(&PAPER_TABLE_4, &[]);
        assert!(t.markdown().contains("max \\|z̈p\\| [m/s²]"));
        assert!(t.html().contains("max |z̈p| [m/s²]"));
    }
}
