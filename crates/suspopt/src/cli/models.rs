//! `suspopt models`: the model families, and one model's parameter table, codes and default
//! design variables — what `[vehicle]`, `[suspension]`, `[design]` and `[bounds]` accept.

use ride::model::{Family, ParamKind};

use crate::cli::args::ModelsArgs;
use crate::cli::emit;
use crate::config::family_names;
use crate::error::{Error, Result};
use crate::output::{shown, text_table};

/// Runs the command.
pub fn run(a: &ModelsArgs) -> Result<()> {
    let Some(name) = &a.model else {
        let header: Vec<String> =
            ["model", "coordinates", "wheels", "peak codes"].map(String::from).into();
        let rows: Vec<Vec<String>> = Family::ALL
            .iter()
            .map(|f| {
                vec![
                    f.name().to_string(),
                    f.coordinate_names().join(" "),
                    f.wheels().to_string(),
                    codes(f.peak_metrics().iter().map(|m| m.code())),
                ]
            })
            .collect();
        return emit(&format!(
            "{}\n`suspopt models MODEL` lists a model's parameters.\n",
            text_table(&header, &rows)
        ));
    };
    let f = Family::from_name(name).map_err(|_| {
        Error::input(format!(
            "model {:?}: unknown model (expected one of {})",
            crate::output::excerpt(name),
            family_names()
        ))
    })?;
    let header: Vec<String> =
        ["key", "section", "unit", "default", "range", "default bounds", "meaning"]
            .map(String::from)
            .into();
    let rows: Vec<Vec<String>> = f
        .parameters()
        .iter()
        .map(|p| {
            vec![
                p.name.to_string(),
                match p.kind {
                    ParamKind::Vehicle => "vehicle",
                    ParamKind::Suspension => "suspension",
                }
                .to_string(),
                p.unit.to_string(),
                shown(p.default),
                format!("{} to {}", shown(p.range.0), shown(p.range.1)),
                p.bounds.map_or("(give them)".to_string(), |b| {
                    format!("{} to {}", shown(b.0), shown(b.1))
                }),
                p.meaning.to_string(),
            ]
        })
        .collect();
    emit(&format!(
        "model {f}\n{}peak codes: {}\nrandom-road codes: {}\ndefault design variables: {}\n",
        text_table(&header, &rows),
        codes(f.peak_metrics().iter().map(|m| m.code())),
        codes(f.rms_metrics().iter().map(|m| m.code())),
        f.default_variables().join(", ")
    ))
}

fn codes<'a>(c: impl Iterator<Item = &'a str>) -> String {
    c.collect::<Vec<_>>().join(" ")
}
