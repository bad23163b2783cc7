//! The paper's Tables 3–5 (and Table 6, time-domain comfort on the bump roads) as cells, rendered as Markdown (`table3.md` …) or as HTML (the
//! report) from the same content.

use ride::comfort::{COMFORT_CODES, COMFORT_UNITS};
use ride::{Metric, RideMetrics, PAPER_TABLE_4};

use crate::objectives::Objective;
use crate::output::{html_escape, sig};
use crate::studydir::summary::BumpRoads;
use crate::studydir::Point;

/// A table of text cells; the first `labels` columns label the rows. A header's ` [unit]`
/// and a cell's text after a line break are a second, smaller line in HTML.
pub struct Cells {
    /// Column headers.
    pub header: Vec<String>,
    /// Rows of cells.
    pub rows: Vec<Vec<String>>,
    /// How many leading columns label the rows (repeated in every part of a split table).
    pub labels: usize,
    /// Where groups of columns start (a split table breaks between groups where it can).
    pub groups: Vec<usize>,
}

/// The widest an HTML table may be, in characters of its text plus two per cell for its
/// padding: about 760 px on screen and 640 px in print (8.5 pt), within the page either
/// way.
pub const MAX_TABLE_CH: usize = 100;

/// An HTML cell's content: the first line, then the rest as a smaller second line.
fn html_cell(text: &str) -> String {
    match text.split_once('\n') {
        Some((a, b)) => {
            format!("{}<br><span class=\"z\">{}</span>", html_escape(a), html_escape(b))
        }
        None => html_escape(text),
    }
}

/// A header cell's content: ` [unit]` on a second line.
fn html_header(text: &str) -> String {
    match text.split_once(" [") {
        Some((a, b)) => {
            format!("{}<br><span class=\"z\">[{}</span>", html_escape(a), html_escape(b))
        }
        None => html_escape(text),
    }
}

/// Characters of a cell's widest line (a header wraps between words), and two for the
/// padding.
fn width(text: &str, header: bool) -> usize {
    let pieces: Vec<&str> =
        if header { text.split(' ').collect() } else { text.split('\n').collect() };
    pieces.iter().map(|l| l.chars().count()).max().unwrap_or(0) + 2
}

impl Cells {
    /// A table of `header` and `rows` whose first column labels the rows.
    pub fn new(header: Vec<String>, rows: Vec<Vec<String>>) -> Self {
        Self { header, rows, labels: 1, groups: Vec::new() }
    }

    /// The same table with groups of columns starting at `starts`.
    pub fn with_groups(self, starts: Vec<usize>) -> Self {
        Self { groups: starts, ..self }
    }

    /// The same table with `labels` leading label columns.
    pub fn with_labels(self, labels: usize) -> Self {
        Self { labels, ..self }
    }

    /// The data columns of each part of the HTML table: as many as fit in
    /// [`MAX_TABLE_CH`] beside the label columns, at least one; a group of columns that fits
    /// in a part is not broken, and a table without groups is cut into parts of about equal
    /// width (no column left alone at the end).
    pub fn parts(&self) -> Vec<std::ops::Range<usize>> {
        let labels = self.labels.min(self.header.len());
        let widest = MAX_TABLE_CH.saturating_sub(self.widths(0..labels).iter().sum());
        let parts = self.parts_within(widest);
        if !self.groups.is_empty() || parts.len() < 2 {
            return parts;
        }
        // As many parts, their cuts where the running width is nearest each equal share.
        let widths = self.widths(labels..self.header.len());
        let total: usize = widths.iter().sum();
        let k = parts.len();
        let mut running = vec![0];
        running.extend(widths.iter().scan(0, |sum, w| {
            *sum += w;
            Some(*sum)
        }));
        let mut cuts = vec![0];
        for j in 1..k {
            let share = (j * total) as f64 / k as f64;
            let from = cuts[j - 1] + 1;
            let best = (from..widths.len())
                .min_by(|&a, &b| {
                    let d = |c: usize| (running[c] as f64 - share).abs();
                    d(a).total_cmp(&d(b))
                })
                .unwrap_or(from);
            cuts.push(best);
        }
        cuts.push(widths.len());
        let even: Vec<std::ops::Range<usize>> =
            cuts.windows(2).map(|w| labels + w[0]..labels + w[1]).collect();
        let fits = even.iter().all(|p| {
            !p.is_empty() && running[p.end - labels] - running[p.start - labels] <= widest
        });
        if fits {
            even
        } else {
            parts
        }
    }

    /// The widths of columns `range`, characters.
    fn widths(&self, range: std::ops::Range<usize>) -> Vec<usize> {
        range
            .map(|c| {
                let cells = self.rows.iter().filter_map(|r| r.get(c)).map(|t| width(t, false));
                cells.chain([width(&self.header[c], true)]).max().unwrap_or(0)
            })
            .collect()
    }

    /// [`Cells::parts`] with `room` characters beside the label columns.
    fn parts_within(&self, room: usize) -> Vec<std::ops::Range<usize>> {
        let (labels, n) = (self.labels.min(self.header.len()), self.header.len());
        let widths = self.widths(0..n);
        let col = |c: usize| widths[c];
        let mut starts: Vec<usize> =
            self.groups.iter().copied().filter(|&g| g > labels && g < n).collect();
        starts.sort_unstable();
        starts.dedup();
        let ends = starts.iter().copied().chain([n]);
        let groups = std::iter::once(labels).chain(starts.iter().copied()).zip(ends);
        let mut parts: Vec<std::ops::Range<usize>> = Vec::new();
        let (mut start, mut used) = (labels, 0);
        for (a, b) in groups {
            let w: usize = (a..b).map(col).sum();
            // A group that does not fit in this part starts the next (one too wide for any
            // part is then cut column by column).
            if used + w > room && a > start {
                parts.push(start..a);
                (start, used) = (a, 0);
            }
            for c in a..b {
                let w = col(c);
                if c > start && used + w > room {
                    parts.push(start..c);
                    (start, used) = (c, 0);
                }
                used += w;
            }
        }
        if start < n || parts.is_empty() {
            parts.push(start..n);
        }
        parts
    }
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

    /// The HTML table, cells escaped; split into parts of at most [`MAX_TABLE_CH`] wide,
    /// each repeating the label columns, so that every column is on the page (screen and
    /// print alike).
    pub fn html(&self) -> String {
        let labels = 0..self.labels.min(self.header.len());
        let parts = self.parts();
        let mut s = String::new();
        for (k, part) in parts.iter().enumerate() {
            let columns: Vec<usize> = labels.clone().chain(part.clone()).collect();
            s.push_str("<table>");
            if parts.len() > 1 {
                let name =
                    |c: usize| html_escape(self.header[c].split(" [").next().unwrap_or_default());
                let columns = if part.len() == 1 {
                    name(part.start)
                } else {
                    format!("{} … {}", name(part.start), name(part.end - 1))
                };
                s.push_str(&format!(
                    "<caption>part {} of {}: {columns}</caption>",
                    k + 1,
                    parts.len()
                ));
            }
            s.push_str("<tr>");
            for &c in &columns {
                s.push_str(&format!("<th>{}</th>", html_header(&self.header[c])));
            }
            s.push_str("</tr>");
            for r in &self.rows {
                s.push_str("<tr>");
                for &c in &columns {
                    s.push_str(&format!("<td>{}</td>", html_cell(r.get(c).map_or("", |t| t))));
                }
                s.push_str("</tr>");
            }
            s.push_str("</table>");
        }
        s
    }
}

fn metric_headers() -> impl Iterator<Item = String> {
    Metric::ALL.into_iter().map(|m| format!("{} [{}]", m.code(), m.unit()))
}

/// Table 3: F1..Fm, the design (whole N/m and N·s/m) and the measured `columns` of every
/// point.
pub fn table3(points: &[Point], car: &crate::config::Car, columns: &[Objective]) -> Cells {
    let family = car.model.family();
    let variables: Vec<(&str, &str)> =
        car.names().iter().map(|n| (*n, family.spec(n).map_or("", |p| p.unit))).collect();
    let m = points.iter().map(|p| p.f.len()).max().unwrap_or(2);
    let mut header: Vec<String> = vec!["study".into(), "point".into()];
    header.extend((1..=m).map(|k| format!("F{k}")));
    header.extend(variables.iter().map(|(n, u)| format!("{n} [{u}]")));
    header.extend(columns.iter().map(|c| format!("{} [{}]", c.code(), c.quantity.unit())));
    let rows = points
        .iter()
        .map(|p| {
            let mut r = vec![p.study.clone(), p.label.to_string()];
            r.extend((0..m).map(|k| p.f.get(k).map_or(String::new(), |&v| sig(v, 5))));
            r.extend(p.design.iter().map(|&v| {
                if v.abs() >= 100.0 {
                    format!("{v:.0}")
                } else {
                    sig(v, 5)
                }
            }));
            r.extend(p.values.iter().map(|&v| sig(v, 5)));
            r
        })
        .collect();
    // Groups: the objectives, the design, then the values of each scenario.
    let mut groups = vec![2, 2 + m, 2 + m + variables.len()];
    for (k, pair) in columns.windows(2).enumerate() {
        if pair[0].at != pair[1].at {
            groups.push(2 + m + 6 + k + 1);
        }
    }
    Cells::new(header, rows).with_labels(2).with_groups(groups)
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
    Cells::new(header, rows)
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
    Cells::new(header, rows)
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
    Some(Cells::new(header, rows).with_labels(2))
}

/// Table 8: the road holding of the chosen points against W on the run's random roads —
/// every `P_LO`, `N_SD` and `P_D` column of the summary — if it has any.
pub fn holding(points: &[Point], s: &crate::studydir::Summary) -> Option<Cells> {
    use crate::objectives::Quantity;
    use ride::model::RmsMetric::{DamperPower, LiftOffProbability, RattleExceedanceRate};
    let columns: Vec<usize> = (0..s.columns.len())
        .filter(|&k| {
            matches!(
                s.columns[k].quantity,
                Quantity::Stochastic(LiftOffProbability | RattleExceedanceRate | DamperPower)
            )
        })
        .collect();
    if columns.is_empty() {
        return None;
    }
    let mut header = vec!["study".to_string(), "point".to_string()];
    header.extend(
        columns
            .iter()
            .map(|&k| format!("{} [{}]", s.columns[k].code(), s.columns[k].quantity.unit())),
    );
    let cell = |v: Option<f64>| v.map_or(String::new(), |v| sig(v, 4));
    let mut rows: Vec<Vec<String>> = points
        .iter()
        .map(|p| {
            let mut r = vec![p.study.clone(), p.label.to_string()];
            r.extend(columns.iter().map(|&k| cell(p.values.get(k).copied())));
            r
        })
        .collect();
    let mut w = vec![String::new(), "W".to_string()];
    w.extend(columns.iter().map(|&k| cell(s.w.get(k).copied())));
    rows.push(w);
    Some(Cells::new(header, rows).with_labels(2))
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
        assert!(t.html().contains("max |z̈p|<br><span class=\"z\">[m/s²]</span>"));
    }

    #[test]
    fn a_wide_table_is_split_into_parts_that_repeat_the_labels() {
        let header: Vec<String> = (0..30).map(|k| format!("column{k} [unit]")).collect();
        let rows = vec![(0..30).map(|k| format!("{k}.12345")).collect::<Vec<_>>()];
        let t = Cells::new(header, rows).with_labels(2);
        let parts = t.parts();
        assert!(parts.len() > 1);
        assert_eq!(parts[0].start, 2);
        assert_eq!(parts.last().unwrap().end, 30);
        assert!(parts.windows(2).all(|w| w[0].end == w[1].start));
        let html = t.html();
        assert_eq!(html.matches("<table>").count(), parts.len());
        assert_eq!(html.matches("<th>column0<br>").count(), parts.len());
        // Groups that fit in a part stay whole.
        let header: Vec<String> = (0..12).map(|k| format!("c{k}")).collect();
        let rows = vec![(0..12).map(|_| "x".repeat(20)).collect::<Vec<_>>()];
        let t = Cells::new(header, rows).with_labels(1);
        // 22 characters a column, 78 a part beside the 22 of the label: three columns a part,
        // and seven columns as 2, 3, 2 rather than 3, 3, 1.
        assert_eq!(t.parts_within(78), vec![1..4, 4..7, 7..10, 10..12]);
        assert_eq!(t.parts().len(), 4);
        let seven = Cells::new(t.header[..8].to_vec(), vec![t.rows[0][..8].to_vec()]);
        assert_eq!(seven.parts_within(78), vec![1..4, 4..7, 7..8]);
        assert_eq!(seven.parts(), vec![1..3, 3..6, 6..8]);
        let t = t.with_groups(vec![1, 3, 6, 9]);
        assert_eq!(t.parts(), vec![1..3, 3..6, 6..9, 9..12]);
        // A narrow one stays whole.
        let small = table5(&PAPER_TABLE_4, &[]);
        assert_eq!(small.parts(), vec![1..3]);
    }
}
