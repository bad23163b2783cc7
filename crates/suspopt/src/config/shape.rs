//! The shape of a configuration file before its values are read: every section and every
//! table-valued key is a table (`vehicle = [1, 2]` is not read as a vehicle of two fields),
//! `[[scenario]]` an array of tables, and a bound a table `{ lower = …, upper = … }`.

use crate::error::{Error, Result};
use crate::output::excerpt;

/// What a TOML value is, for messages.
fn kind(v: &toml::Value) -> &'static str {
    match v {
        toml::Value::String(_) => "a string",
        toml::Value::Integer(_) => "an integer",
        toml::Value::Float(_) => "a number",
        toml::Value::Boolean(_) => "a boolean",
        toml::Value::Datetime(_) => "a date",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
    }
}

/// `value` as a table, or an error naming `key` and what it is.
fn table<'a>(key: &str, value: &'a toml::Value) -> Result<&'a toml::Table> {
    value.as_table().ok_or_else(|| {
        Error::input(format!(
            "{key}: expected a table ([{key}] with its keys, or {{ key = value, … }}), found {}",
            kind(value)
        ))
    })
}

/// Checks that the sections and table-valued keys of a parsed file are tables.
pub fn check(doc: &toml::Table) -> Result<()> {
    for section in ["vehicle", "road", "study", "optimize", "bounds"] {
        if let Some(v) = doc.get(section) {
            table(section, v)?;
        }
    }
    for (key, inner) in [("study", "weights"), ("optimize", "scales"), ("road", "profile")] {
        if let Some(v) = doc.get(key).and_then(|t| t.get(inner)) {
            table(&format!("{key}.{inner}"), v)?;
        }
    }
    if let Some(bounds) = doc.get("bounds").and_then(toml::Value::as_table) {
        for (name, v) in bounds {
            table(&format!("bounds.{}", excerpt(name)), v)?;
        }
    }
    if let Some(v) = doc.get("scenario") {
        let list = v.as_array().ok_or_else(|| {
            Error::input(format!("scenario: expected [[scenario]] tables, found {}", kind(v)))
        })?;
        for (k, s) in list.iter().enumerate() {
            let s = table(&format!("scenario[{k}]"), s)?;
            if let Some(v) = s.get("vehicle") {
                table(&format!("scenario[{k}].vehicle"), v)?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        check(&text.parse::<toml::Table>().unwrap()).unwrap_err().to_string()
    }

    #[test]
    fn sections_and_table_keys_must_be_tables() {
        assert!(err("vehicle = [1, 2]\n").contains("vehicle: expected a table"));
        assert!(err("vehicle = []\n").contains("found an array"));
        assert!(err("study = 3\n").contains("study: expected a table"));
        assert!(err("[bounds]\nk_front = [1.0, 2.0, 3.0]\n").contains("bounds.k_front"));
        assert!(err("[study]\nweights = [1.0]\n").contains("study.weights"));
        assert!(err("scenario = 1\n").contains("[[scenario]]"));
        assert!(err("scenario = [1]\n").contains("scenario[0]"));
        assert!(err("[[scenario]]\nname = \"a\"\nvehicle = [2]\n").contains("scenario[0].vehicle"));
        let ok = "[vehicle]\nsprung_mass = 2000.0\n[bounds]\nk_front = { lower = 1e4 }\n";
        assert!(check(&ok.parse::<toml::Table>().unwrap()).is_ok());
    }
}
