//! The ISO 2631-1 Annex C reactions to a comfort value, by which the report reads the
//! `aw_SA` and `av` that a random-road study records for its chosen points and W.

/// The ISO 2631-1 Annex C reactions to a comfort value `av` (m/s²), in order: lower and
/// upper end (m/s²) and name; the ranges overlap as the standard's do.
pub const COMFORT_BANDS: [(f64, f64, &str); 6] = [
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, f64::INFINITY, "extremely uncomfortable"),
];

/// The reactions of ISO 2631-1 Annex C whose range holds `av`, joined with " / ".
///
/// ```
/// use suspopt::studydir::comfort::comfort_reaction;
/// assert_eq!(comfort_reaction(0.2), "not uncomfortable");
/// assert_eq!(comfort_reaction(0.9), "fairly uncomfortable / uncomfortable");
/// ```
pub fn comfort_reaction(av: f64) -> String {
    let names: Vec<&str> =
        COMFORT_BANDS.iter().filter(|(lo, hi, _)| av >= *lo && av < *hi).map(|b| b.2).collect();
    names.join(" / ")
}
