//! The file names of a study's files, from its name: only the characters `A–Z a–z 0–9 _ . -`
//! (every other character of the name becomes `_`), so that a name made of objective codes —
//! which may hold a road's file path, `SA@../roads/v.csv` — never names a path outside the
//! study directory or a directory inside it.

use crate::error::{Error, Result};

/// The longest file stem a study may have (its files add a prefix and an extension).
pub const MAX_STEM: usize = 120;

/// The file stem of study `name`: the name with every character outside `A–Z a–z 0–9 _ . -`
/// replaced by `_`.
///
/// ```
/// use suspopt::studydir::names::file_stem;
/// assert_eq!(file_stem("SA-TF"), "SA-TF");
/// assert_eq!(file_stem("SA@max-TF@max"), "SA_max-TF_max");
/// assert_eq!(file_stem("SA@../x.csv-TF"), "SA_.._x.csv-TF");
/// ```
pub fn file_stem(name: &str) -> String {
    name.chars()
        .map(|c| if c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '-') { c } else { '_' })
        .collect()
}

/// Checks that the studies of one run have file stems that are valid (not empty, not
/// starting with `.`, at most [`MAX_STEM`] characters) and distinct.
pub fn check_stems<'a>(names: impl IntoIterator<Item = &'a str>) -> Result<()> {
    let mut seen: Vec<(String, &str)> = Vec::new();
    for name in names {
        let stem = file_stem(name);
        if stem.is_empty() || stem.starts_with('.') || stem.chars().count() > MAX_STEM {
            return Err(Error::input(format!(
                "study {name:?}: its files would be named {stem:?}, which is empty, starts with '.' or is longer than {MAX_STEM} characters; name a road with a long path by a [[scenario]] table instead"
            )));
        }
        if let Some((_, other)) = seen.iter().find(|(s, _)| *s == stem) {
            return Err(Error::input(format!(
                "studies {other:?} and {name:?} would write the same files ({stem}.csv): give them objectives that differ by more than punctuation"
            )));
        }
        seen.push((stem, name));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stems_keep_only_safe_characters_and_collisions_are_refused() {
        let hostile = "SA@prof/../../../../some/dir/v.csv-TF";
        let stem = file_stem(hostile);
        assert!(!stem.contains('/') && !stem.contains('\\'), "{stem}");
        assert_eq!(stem, "SA_prof_.._.._.._.._some_dir_v.csv-TF");
        assert_eq!(file_stem("SA@/abs/path.csv-TF"), "SA__abs_path.csv-TF");
        assert!(check_stems(["SA-TF", "SA-TV"]).is_ok());
        let e = check_stems(["SA@a b-TF", "SA@a_b-TF"]).unwrap_err().to_string();
        assert!(e.contains("same files"), "{e}");
        let long = format!("SA@{}-TF", "x".repeat(200));
        assert!(check_stems([long.as_str()]).unwrap_err().to_string().contains("longer than"));
    }
}
