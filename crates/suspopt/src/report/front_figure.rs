//! The Pareto-front figure (the paper's Figs. 3–8): the front in grey, X, Y, Z and W
//! marked and labelled where the labels cover nothing, the legend in a corner that hides
//! no marked point.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::Result;
use crate::report::plots::{
    axes, err, legend_at, range, SIZE, W_COLOUR, X_COLOUR, Y_COLOUR, Z_COLOUR,
};

const FRONT_COLOUR: RGBColor = RGBColor(140, 140, 140);
const OTHER_COLOUR: RGBColor = RGBColor(148, 103, 189);

/// Marks sharing one label: (label, pixel position, data position).
type LabelGroup = (String, (i32, i32), (f64, f64));

/// A labelled marker on a front figure.
pub struct Marked {
    /// Label drawn beside it, e.g. `Z1`.
    pub label: String,
    /// Coordinates.
    pub at: (f64, f64),
    /// Which design class it is (sets colour and shape).
    pub kind: MarkKind,
}

/// Marker classes.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum MarkKind {
    /// Best first objective.
    X,
    /// Best second objective.
    Y,
    /// Trade-off point.
    Z,
    /// The reference design W.
    W,
    /// A point of another study (on the SNC-SNS figure).
    Other,
}

/// A Pareto front with its marked points.
pub fn front(
    title: &str,
    x_label: &str,
    y_label: &str,
    points: &[(f64, f64)],
    marks: &[Marked],
) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let all = points.iter().copied().chain(marks.iter().map(|m| m.at));
        let xr = range(all.clone().map(|p| p.0));
        let yr = range(all.map(|p| p.1));
        let mut chart = axes(&root, title, x_label, y_label, xr, yr)?;
        chart
            .draw_series(points.iter().map(|&p| Circle::new(p, 3, FRONT_COLOUR.filled())))
            .map_err(err)?
            .label("front")
            .legend(|(x, y)| Circle::new((x + 10, y), 3, FRONT_COLOUR.filled()));
        let style = |k: MarkKind| match k {
            MarkKind::X => X_COLOUR,
            MarkKind::Y => Y_COLOUR,
            MarkKind::Z => Z_COLOUR,
            MarkKind::W => W_COLOUR,
            MarkKind::Other => OTHER_COLOUR,
        };
        let mut legend_done = Vec::new();
        for m in marks {
            let c = style(m.kind);
            let series = if m.kind == MarkKind::Other {
                chart
                    .draw_series(std::iter::once(TriangleMarker::new(m.at, 6, c.filled())))
                    .map_err(err)?
            } else {
                chart.draw_series(std::iter::once(Circle::new(m.at, 6, c.filled()))).map_err(err)?
            };
            if !legend_done.contains(&(m.kind as u8)) {
                legend_done.push(m.kind as u8);
                let name = legend_name(m.kind);
                if m.kind == MarkKind::Other {
                    series
                        .label(name)
                        .legend(move |(x, y)| TriangleMarker::new((x + 10, y), 5, c.filled()));
                } else {
                    series
                        .label(name)
                        .legend(move |(x, y)| Circle::new((x + 10, y), 5, c.filled()));
                }
            }
        }
        // Labels: marks that coincide on screen share one label ("X1, X2, X3"); each label
        // takes the first of eight positions around its marker that overlaps no label
        // already placed, no other marker and, if it can, no front point.
        let px = |p: (f64, f64)| chart.backend_coord(&p);
        // (label, pixel position, data position)
        let mut groups: Vec<LabelGroup> = Vec::new();
        for m in marks {
            let at = px(m.at);
            match groups
                .iter_mut()
                .find(|g| (g.1 .0 - at.0).abs() <= 6 && (g.1 .1 - at.1).abs() <= 6)
            {
                Some(g) => {
                    g.0.push_str(", ");
                    g.0.push_str(&m.label);
                }
                None => groups.push((m.label.clone(), at, m.at)),
            }
        }
        let font = ("sans-serif", 15).into_font();
        let markers: Vec<(i32, i32)> = groups.iter().map(|g| g.1).collect();
        let front_px: Vec<(i32, i32)> = points.iter().map(|&p| px(p)).collect();
        let mut placed: Vec<(i32, i32, i32, i32)> = Vec::new();
        let overlaps = |a: (i32, i32, i32, i32), b: (i32, i32, i32, i32)| {
            a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
        };
        for (label, at, data) in &groups {
            let (w, h) = (8 * label.chars().count() as i32, 16);
            let candidates = [
                (9, 3),
                (9, -h - 3),
                (-w - 9, -h - 3),
                (-w - 9, 3),
                (-w / 2, -h - 9),
                (-w / 2, 9),
                (14, -h / 2),
                (-w - 14, -h / 2),
            ];
            let boxes =
                candidates.map(|(dx, dy)| (at.0 + dx, at.1 + dy, at.0 + dx + w, at.1 + dy + h));
            let free = |b: &(i32, i32, i32, i32)| {
                !placed.iter().any(|p| overlaps(*p, *b))
                    && !markers
                        .iter()
                        .any(|m| m != at && overlaps((m.0 - 6, m.1 - 6, m.0 + 6, m.1 + 6), *b))
            };
            let clear = |b: &(i32, i32, i32, i32)| {
                !front_px.iter().any(|q| overlaps((q.0 - 3, q.1 - 3, q.0 + 3, q.1 + 3), *b))
            };
            let k = (0..boxes.len())
                .find(|&k| free(&boxes[k]) && clear(&boxes[k]))
                .or_else(|| (0..boxes.len()).find(|&k| free(&boxes[k])))
                .unwrap_or(0);
            placed.push(boxes[k]);
            let (dx, dy) = (candidates[k].0, candidates[k].1);
            let style = font.color(&BLACK).pos(Pos::new(HPos::Left, VPos::Top));
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at(*data) + Text::new(label.clone(), (dx, dy), style),
                ))
                .map_err(err)?;
        }
        // The legend in the corner where it hides no marked point (W is often upper right).
        let entries = 1 + legend_done.len();
        let widest = marks.iter().map(|m| legend_name(m.kind).chars().count()).max().unwrap_or(5);
        let corner = free_corner(
            chart.plotting_area().get_pixel_range(),
            (7 * widest as i32 + 35, 20 * entries as i32 + 2),
            &markers,
            &front_px,
        );
        legend_at(&mut chart, corner, 14)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// A mark's legend entry.
fn legend_name(kind: MarkKind) -> &'static str {
    match kind {
        MarkKind::X => "X: best first objective",
        MarkKind::Y => "Y: best second objective",
        MarkKind::Z => "Z: trade-off (knee)",
        MarkKind::W => "W: Shirahatti et al. 2008",
        MarkKind::Other => "points of the two-objective studies",
    }
}

/// The corner of the plotting area (pixel ranges) for a legend box of `size` px that
/// covers none of the `marked` points and, of those, the fewest `crowd` points; the upper
/// right when every corner covers a marked point.
fn free_corner(
    area: (std::ops::Range<i32>, std::ops::Range<i32>),
    size: (i32, i32),
    marked: &[(i32, i32)],
    crowd: &[(i32, i32)],
) -> SeriesLabelPosition {
    let ((xr, yr), (w, h), margin) = (area, size, 10);
    let (left, right) = (xr.start + margin, xr.end - margin - w);
    let (top, bottom) = (yr.start + margin, yr.end - margin - h);
    let corners = [(0, right, top), (1, left, top), (2, right, bottom), (3, left, bottom)];
    let covers = |x0: i32, y0: i32, p: &(i32, i32), r: i32| {
        p.0 + r > x0 && p.0 - r < x0 + w && p.1 + r > y0 && p.1 - r < y0 + h
    };
    let best = corners
        .iter()
        .filter(|&&(_, x0, y0)| !marked.iter().any(|p| covers(x0, y0, p, 7)))
        .min_by_key(|&&(_, x0, y0)| crowd.iter().filter(|p| covers(x0, y0, p, 3)).count())
        .map_or(0, |c| c.0);
    match best {
        1 => SeriesLabelPosition::UpperLeft,
        2 => SeriesLabelPosition::LowerRight,
        3 => SeriesLabelPosition::LowerLeft,
        _ => SeriesLabelPosition::UpperRight,
    }
}

#[cfg(test)]
mod tests {
    use super::free_corner;
    use plotters::chart::SeriesLabelPosition;

    #[test]
    fn the_legend_goes_to_a_corner_that_hides_no_marked_point() {
        // A 600 × 400 plotting area and a 200 × 100 legend: corners at x 10 or 390, y 10 or
        // 290 (px), each box 200 × 100.
        let area = (0..600, 0..400);
        let size = (200, 100);
        let name = |p: SeriesLabelPosition| format!("{p:?}");
        // Nothing marked: upper right.
        assert_eq!(name(free_corner(area.clone(), size, &[], &[])), "UpperRight");
        // W in the upper right: the upper left, where no front point is either.
        let w = [(550, 50)];
        let front: Vec<(i32, i32)> = (0..30).map(|k| (20 * k, 380 - 10 * k)).collect();
        let to = free_corner(area.clone(), size, &w, &front);
        assert_eq!(name(to), "UpperLeft");
        // Marked points in three corners: the fourth.
        let marks = [(550, 50), (50, 50), (550, 350)];
        assert_eq!(name(free_corner(area.clone(), size, &marks, &[])), "LowerLeft");
        // In all four: upper right after all.
        let all = [(550, 50), (50, 50), (550, 350), (50, 350)];
        assert_eq!(name(free_corner(area, size, &all, &[])), "UpperRight");
    }
}
