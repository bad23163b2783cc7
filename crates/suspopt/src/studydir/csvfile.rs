//! The one CSV reader of the study directory (and of `--designs` files): a header, then
//! rows of exactly as many fields; `#` lines are comments, blank lines are skipped. Every
//! error names the file, the line and the field.

use std::path::{Path, PathBuf};

use ride::error::csv_message;

use crate::error::{Error, Result};

/// Largest file the reader accepts, bytes (a study's largest file is a few MB).
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// A CSV file read whole: the header and its rows with their line numbers.
#[derive(Debug, Clone)]
pub struct CsvFile {
    path: PathBuf,
    header: Vec<String>,
    rows: Vec<(usize, Vec<String>)>,
}

/// One row of a [`CsvFile`], for reading its fields by column name.
#[derive(Clone, Copy)]
pub struct Row<'a> {
    file: &'a CsvFile,
    line: usize,
    cells: &'a [String],
}

impl CsvFile {
    /// Reads `path`. A missing file, a file over [`MAX_FILE_BYTES`], a missing header or a
    /// row with another number of fields than the header is an error naming the file (and
    /// line).
    pub fn read(path: &Path) -> Result<Self> {
        let mut rows = Vec::new();
        let mut file = Self::stream(path, |row| {
            rows.push((row.line, row.cells.to_vec()));
            Ok(())
        })?;
        file.rows = rows;
        Ok(file)
    }

    /// Reads `path` row by row without keeping the rows: `each` sees every row in file
    /// order (for files of a million designs). Checks and errors as [`CsvFile::read`]; the
    /// file returned holds the header alone.
    pub fn stream(path: &Path, mut each: impl FnMut(&Row<'_>) -> Result<()>) -> Result<Self> {
        Self::walk(path, |row| each(row).map(|()| true))
    }

    /// [`CsvFile::stream`], stopping after a row for which `each` gives `false`.
    fn walk(path: &Path, mut each: impl FnMut(&Row<'_>) -> Result<bool>) -> Result<Self> {
        let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => Error::damaged(path, "the file is missing"),
            _ => Error::io("read", path, e),
        })?;
        if !meta.is_file() {
            return Err(Error::damaged(path, "not a regular file"));
        }
        if meta.len() > MAX_FILE_BYTES {
            return Err(Error::damaged(
                path,
                format!("{} bytes, over the limit of {MAX_FILE_BYTES}", meta.len()),
            ));
        }
        let damaged = |m: String| Error::damaged(path, m);
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .comment(Some(b'#'))
            .flexible(false)
            .from_reader(crate::output::open_regular(path)?);
        let header: Vec<String> = reader
            .headers()
            .map_err(|e| damaged(csv_message(&e)))?
            .iter()
            .map(|h| h.trim().to_string())
            .collect();
        if header.iter().all(|h| h.is_empty()) {
            return Err(damaged("no header line".into()));
        }
        for (k, h) in header.iter().enumerate() {
            if let Some(j) = header[..k].iter().position(|o| o == h) {
                return Err(damaged(format!(
                    "the column {} appears twice in the header (columns {} and {}); each column once",
                    crate::output::excerpt(h),
                    j + 1,
                    k + 1
                )));
            }
        }
        if header.len() == 1 && header[0].contains(';') {
            return Err(damaged(format!(
                "the header {} has one column: the fields must be separated by commas, not semicolons",
                crate::output::excerpt(&header[0])
            )));
        }
        let file = Self { path: path.to_path_buf(), header, rows: Vec::new() };
        let mut record = csv::StringRecord::new();
        let mut cells: Vec<String> = Vec::new();
        loop {
            match reader.read_record(&mut record) {
                Ok(false) => break,
                Ok(true) => {}
                Err(e) => return Err(damaged(csv_message(&e))),
            }
            let line = record.position().map_or(0, |p| p.line() as usize);
            cells.clear();
            cells.extend(record.iter().map(|c| c.trim().to_string()));
            if !each(&Row { file: &file, line, cells: &cells })? {
                break;
            }
        }
        Ok(file)
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The column names.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// The rows, in file order.
    pub fn rows(&self) -> impl Iterator<Item = Row<'_>> {
        self.rows.iter().map(move |(line, cells)| Row { file: self, line: *line, cells })
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The index of column `name`, or an error naming the file and the column.
    pub fn column(&self, name: &str) -> Result<usize> {
        self.header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| Error::damaged(&self.path, format!("no column {name:?}")))
    }

    /// An error about this file.
    pub fn damaged(&self, message: impl Into<String>) -> Error {
        Error::damaged(&self.path, message)
    }

    /// Checks that the header is exactly `expected`.
    pub fn expect_header(&self, expected: &[String]) -> Result<()> {
        if self.header != expected {
            return Err(self.damaged(format!(
                "header {:?}, expected {:?}",
                self.header.join(","),
                expected.join(",")
            )));
        }
        Ok(())
    }
}

impl Row<'_> {
    /// The file's column names.
    pub fn header(&self) -> &[String] {
        &self.file.header
    }

    /// The line of the file this row is on.
    pub fn line(&self) -> usize {
        self.line
    }

    /// An error about this row.
    pub fn damaged(&self, message: impl std::fmt::Display) -> Error {
        self.file.damaged(format!("line {}: {message}", self.line))
    }

    /// The text in column `c`.
    pub fn text(&self, c: usize) -> &str {
        &self.cells[c]
    }

    /// The text of the named column.
    pub fn text_of(&self, name: &str) -> Result<&str> {
        Ok(self.text(self.file.column(name)?))
    }

    /// The finite number in column `c`.
    pub fn number(&self, c: usize) -> Result<f64> {
        let cell = self.text(c);
        let name = &self.file.header[c];
        match cell.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            Ok(v) => Err(self.damaged(format!("field {name} = {v} is not finite"))),
            Err(_) if cell.is_empty() => Err(self.damaged(format!("field {name} is missing"))),
            Err(_) => Err(self.damaged(format!(
                "field {name} = \"{}\" is not a number",
                crate::output::excerpt(cell)
            ))),
        }
    }

    /// The finite number in the named column.
    pub fn number_of(&self, name: &str) -> Result<f64> {
        self.number(self.file.column(name)?)
    }

    /// A non-negative whole number in the named column.
    pub fn count_of(&self, name: &str) -> Result<usize> {
        let cell = self.text_of(name)?;
        cell.parse().map_err(|_| {
            self.damaged(format!(
                "field {name} = \"{}\" is not a whole number >= 0",
                crate::output::excerpt(cell)
            ))
        })
    }

    /// The design variables `names`, by their column names, in that order.
    pub fn design(&self, names: &[&str]) -> Result<Vec<f64>> {
        names.iter().map(|name| self.number_of(name)).collect()
    }
}
