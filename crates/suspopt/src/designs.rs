//! Designs from the command line: by name, by the six flags, or from a CSV file.

use std::path::Path;

use anyhow::{bail, Context, Result};
use ride::{Design, DESIGN_VARIABLES};

/// Reads designs from a CSV file whose header names the six design variables (any order,
/// other columns ignored). Each row is validated; errors name the line and the field.
pub fn read_csv(path: &Path) -> Result<Vec<Design>> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_path(path)
        .with_context(|| format!("cannot read {}", path.display()))?;
    let header =
        reader.headers().with_context(|| format!("{}: no header", path.display()))?.clone();
    let mut columns = [0usize; 6];
    for (k, name) in DESIGN_VARIABLES.iter().enumerate() {
        columns[k] = header.iter().position(|h| h == *name).with_context(|| {
            format!(
                "{}: the header has no column {name:?} (expected the columns {})",
                path.display(),
                DESIGN_VARIABLES.join(",")
            )
        })?;
    }
    let mut out = Vec::new();
    for (i, rec) in reader.records().enumerate() {
        let line =
            rec.as_ref().ok().and_then(|r| r.position()).map_or(i + 2, |p| p.line() as usize);
        let rec = rec.with_context(|| format!("{}: line {line}", path.display()))?;
        let mut x = [0.0; 6];
        for k in 0..6 {
            let cell = rec.get(columns[k]).unwrap_or("");
            if cell.is_empty() {
                bail!("{}: line {line}: field {} is missing", path.display(), DESIGN_VARIABLES[k]);
            }
            x[k] = cell.parse().map_err(|_| {
                anyhow::anyhow!(
                    "{}: line {line}: field {} = {cell:?} is not a number",
                    path.display(),
                    DESIGN_VARIABLES[k]
                )
            })?;
        }
        let d = Design::from_array(x);
        d.validate().with_context(|| format!("{}: line {line}", path.display()))?;
        out.push(d);
    }
    if out.is_empty() {
        bail!("{}: no designs (the file has a header but no rows)", path.display());
    }
    Ok(out)
}
