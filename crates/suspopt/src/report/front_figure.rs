//! The Pareto-front figure (the paper's Figs. 3–8): the front in grey, the chosen points and
//! W marked and labelled where the labels cover nothing, the legend in a strip below the
//! plot. The axes are fitted to the front and the chosen points; W, far off them, is drawn
//! at the edge with an arrow and its values instead of squeezing the front into a corner.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::Result;
use crate::output::sig;
use crate::report::palette;
use crate::report::plots::{axes, err, range, with_strip, Key, PlotMap, SIZE};

/// A label's box in pixels: left, top, right, bottom.
type PixelBox = (i32, i32, i32, i32);

/// Marks sharing one label: (label, pixel position, data position).
type LabelGroup = (String, (i32, i32), (f64, f64));

/// A labelled marker on a front figure.
pub struct Marked {
    /// Label drawn beside it, e.g. `Z1` or `best TV, best SD`.
    pub label: String,
    /// Coordinates.
    pub at: (f64, f64),
    /// Its colour ([`palette`]).
    pub colour: RGBColor,
    /// A triangle (a point of another study) rather than a dot.
    pub triangle: bool,
    /// Whether the axes must hold it (the chosen points); if not (W), a mark far off the
    /// front is drawn at the edge with an arrow.
    pub fit: bool,
}

/// How much wider than the front's own span an axis may grow to hold a mark that need not
/// fit: beyond it the mark is drawn at the edge.
const STRETCH: f64 = 2.0;

/// The axis range of the `core` values, grown to hold each of the `loose` values that
/// keeps it within [`STRETCH`] times its span.
fn fitted(core: &[f64], loose: &[f64]) -> std::ops::Range<f64> {
    let r = range(core.iter().copied());
    let span = r.end - r.start;
    let held: Vec<f64> = loose
        .iter()
        .copied()
        .filter(|v| v.is_finite() && v.max(r.end) - v.min(r.start) <= STRETCH * span)
        .collect();
    if held.is_empty() {
        r
    } else {
        range(core.iter().chain(&held).copied())
    }
}

/// Where a mark is drawn: its place, clamped into the axes a little inside the edge, and
/// the direction it lies in when clamped (−1, 0, +1 per axis).
fn placed(
    at: (f64, f64),
    xr: &std::ops::Range<f64>,
    yr: &std::ops::Range<f64>,
) -> ((f64, f64), (i32, i32)) {
    let clamp = |v: f64, r: &std::ops::Range<f64>| {
        let inset = 0.05 * (r.end - r.start);
        if v > r.end {
            (r.end - inset, 1)
        } else if v < r.start {
            (r.start + inset, -1)
        } else {
            (v, 0)
        }
    };
    let ((x, dx), (y, dy)) = (clamp(at.0, xr), clamp(at.1, yr));
    ((x, y), (dx, dy))
}

/// A Pareto front with its marked points and the legend `keys`; the figure's mapping from
/// data to pixels with it.
pub fn front(
    title: &str,
    x_label: &str,
    y_label: &str,
    points: &[(f64, f64)],
    marks: &[Marked],
    keys: &[Key],
) -> Result<(String, PlotMap)> {
    let mut map = None;
    let svg = with_strip(SIZE, keys, |root| {
        let fit = marks.iter().filter(|m| m.fit).map(|m| m.at);
        let core: Vec<(f64, f64)> = points.iter().copied().chain(fit).collect();
        let loose: Vec<(f64, f64)> = marks.iter().filter(|m| !m.fit).map(|m| m.at).collect();
        let xr = fitted(
            &core.iter().map(|p| p.0).collect::<Vec<_>>(),
            &loose.iter().map(|p| p.0).collect::<Vec<_>>(),
        );
        let yr = fitted(
            &core.iter().map(|p| p.1).collect::<Vec<_>>(),
            &loose.iter().map(|p| p.1).collect::<Vec<_>>(),
        );
        let mut chart = axes(root, title, x_label, y_label, xr.clone(), yr.clone())?;
        map = Some(PlotMap::of(&chart, &xr, &yr));
        chart
            .draw_series(points.iter().map(|&p| Circle::new(p, 3, palette::FRONT.filled())))
            .map_err(err)?;
        // Each mark where it is drawn, and its label ("W (1.03, 1316)" when it is off the axes).
        let mut shown: Vec<(String, (f64, f64))> = Vec::new();
        for m in marks {
            let (at, off) = placed(m.at, &xr, &yr);
            let c = m.colour;
            if m.triangle {
                chart
                    .draw_series(std::iter::once(TriangleMarker::new(at, 6, c.filled())))
                    .map_err(err)?;
            } else {
                chart.draw_series(std::iter::once(Circle::new(at, 6, c.filled()))).map_err(err)?;
            }
            let label = if off == (0, 0) {
                m.label.clone()
            } else {
                let (x, y) = chart.backend_coord(&at);
                let (dx, dy) = (off.0 as f64, -off.1 as f64);
                let n = (dx * dx + dy * dy).sqrt();
                let (ux, uy) = (dx / n, dy / n);
                let p = |a: f64, b: f64| ((x as f64 + a) as i32, (y as f64 + b) as i32);
                root.draw(&Polygon::new(
                    vec![
                        p(20.0 * ux, 20.0 * uy),
                        p(9.0 * ux - 5.0 * uy, 9.0 * uy + 5.0 * ux),
                        p(9.0 * ux + 5.0 * uy, 9.0 * uy - 5.0 * ux),
                    ],
                    c.filled(),
                ))
                .map_err(err)?;
                format!("{} ({}, {})", m.label, sig(m.at.0, 4), sig(m.at.1, 4))
            };
            shown.push((label, at));
        }
        // Labels: marks that coincide on screen share one label ("X1, X2, X3"); each label
        // takes the first of eight positions around its marker that overlaps no label
        // already placed, no other marker and, if it can, no front point.
        let px = |p: (f64, f64)| chart.backend_coord(&p);
        // (label, pixel position, data position)
        let mut groups: Vec<LabelGroup> = Vec::new();
        for (label, data) in shown {
            let at = px(data);
            match groups
                .iter_mut()
                .find(|g| (g.1 .0 - at.0).abs() <= 6 && (g.1 .1 - at.1).abs() <= 6)
            {
                Some(g) => {
                    g.0.push_str(", ");
                    g.0.push_str(&label);
                }
                None => groups.push((label, at, data)),
            }
        }
        let font = ("sans-serif", 15).into_font();
        let area = chart.plotting_area().get_pixel_range();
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
            let inside = |b: &(i32, i32, i32, i32)| {
                b.0 >= area.0.start && b.2 <= area.0.end && b.1 >= area.1.start && b.3 <= area.1.end
            };
            let first = |ok: &dyn Fn(&PixelBox) -> bool| (0..boxes.len()).find(|&k| ok(&boxes[k]));
            let k = first(&|b| inside(b) && free(b) && clear(b))
                .or_else(|| first(&|b| inside(b) && free(b)))
                .or_else(|| first(&|b| inside(b)))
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
        Ok(())
    })?;
    Ok((svg, map.expect("the chart was drawn")))
}

#[cfg(test)]
mod tests {
    use super::{fitted, placed};

    #[test]
    fn a_far_mark_leaves_the_axes_to_the_front_and_is_drawn_at_the_edge() {
        let front = [1.0, 2.0];
        // Near the front: the axis grows to hold it.
        let r = fitted(&front, &[2.5]);
        assert!(r.end > 2.5);
        // Far off: the axis is the front's, and the mark sits at the edge pointing out.
        let r = fitted(&front, &[9.0]);
        assert_eq!(r, fitted(&front, &[]));
        let ((x, y), off) = placed((9.0, 1.5), &r, &r);
        assert!(x < r.end && x > 2.0 && y == 1.5);
        assert_eq!(off, (1, 0));
    }
}
