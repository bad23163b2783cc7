//! Lines of a configuration's keys, for messages: from the parser's spans, never by
//! scanning the text for what a message names.

use serde::Deserialize;

/// Line (1-based) of a byte offset.
pub fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The line (1-based) of configuration key `key` (dotted, `road.count` or
/// `road.profile.count`) in `text`, from the parser's spans: the road's table is read as a
/// value, which keeps none, so its keys are looked up here when one is at fault.
pub fn line_of_key(text: &str, key: &str) -> Option<usize> {
    use std::collections::BTreeMap;
    use toml::Spanned;
    #[derive(Deserialize, Default)]
    struct Profile {
        #[serde(default)]
        profile: BTreeMap<String, Spanned<toml::Value>>,
    }
    #[derive(Deserialize)]
    struct Top<T> {
        road: T,
    }
    #[derive(Deserialize, Default)]
    #[serde(default)]
    struct Sections {
        road: BTreeMap<String, Spanned<toml::Value>>,
        vehicle: BTreeMap<String, Spanned<toml::Value>>,
        suspension: BTreeMap<String, Spanned<toml::Value>>,
        design: BTreeMap<String, Spanned<toml::Value>>,
        bounds: BTreeMap<String, Spanned<toml::Value>>,
    }
    let parts: Vec<&str> = key.split('.').collect();
    let span = match parts[..] {
        ["road", "profile", k, ..] => {
            let t: Top<Profile> = toml::from_str(text).ok()?;
            t.road.profile.get(k.split('[').next()?)?.span()
        }
        [section, k, ..] => {
            let t: Sections = toml::from_str(text).ok()?;
            let table = match section {
                "road" => &t.road,
                "vehicle" => &t.vehicle,
                "suspension" => &t.suspension,
                "design" => &t.design,
                "bounds" => &t.bounds,
                _ => return None,
            };
            table.get(k.split('[').next()?)?.span()
        }
        _ => return None,
    };
    Some(line_of(text, span.start))
}
