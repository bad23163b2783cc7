//! A doc as the docs test reads it: its ```console examples and its generated tables, in
//! document order, with the line each starts on.
//!
//! - A block fenced ```console holds examples: a line `$ COMMAND` is a command (a line
//!   ending in ` \` continues on the next), the lines after it up to the next `$ ` line or
//!   the fence are its expected output. A last line `[exit N]` says the command exits with
//!   status N (otherwise it must succeed).
//! - Blocks of any other language (```text, ```toml, ```python, ```sh …) are not run; a
//!   line starting `$ ` in one is an error, so that no example hides from the test
//!   (except in a ```markdown block, which shows how a doc is written). A fence of more
//!   backticks (````markdown) holds blocks of fewer, as in CommonMark.
//! - `<!-- doc_tables ARGS -->` … `<!-- end doc_tables -->` around generated Markdown: the
//!   text between is what `doc_tables ARGS` prints for the directories of the file's
//!   sandbox at that point.
//! - `<!-- docs-test: sandbox of FILE -->` runs the file in the sandbox FILE (an earlier
//!   file, e.g. README.md) left behind, so that its examples can read that file's outputs.

/// One thing the docs test does, in document order.
#[derive(Debug, Clone, PartialEq)]
pub enum Step {
    /// A command of a ```console block and its expected output.
    Command(Example),
    /// A generated table.
    Table(Table),
}

/// A command and what it prints.
#[derive(Debug, Clone, PartialEq)]
pub struct Example {
    /// 1-based line of the `$ ` line.
    pub line: usize,
    /// The command line, continuation lines joined.
    pub command: String,
    /// The expected output (stdout and stderr as a terminal would show them), one string
    /// per line, without the `[exit N]` line.
    pub expected: Vec<String>,
    /// The expected exit status.
    pub status: i32,
    /// The lines of the doc the expected output occupies (0-based, end exclusive).
    pub span: std::ops::Range<usize>,
}

/// A generated table and its text in the doc.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// 1-based line of the opening marker.
    pub line: usize,
    /// The generator's arguments.
    pub args: Vec<String>,
    /// The lines between the markers.
    pub text: Vec<String>,
    /// Those lines' place in the doc (0-based, end exclusive).
    pub span: std::ops::Range<usize>,
}

/// A doc, parsed.
#[derive(Debug, Default)]
pub struct Doc {
    /// The file whose sandbox this one continues, if any.
    pub sandbox_of: Option<String>,
    /// Its steps in order.
    pub steps: Vec<Step>,
    /// What is wrong with its markup (line, message).
    pub errors: Vec<(usize, String)>,
}

const TABLE_OPEN: &str = "<!-- doc_tables ";
const TABLE_CLOSE: &str = "<!-- end doc_tables -->";
const SANDBOX: &str = "<!-- docs-test: sandbox of ";

/// Parses the text of a doc.
pub fn parse(text: &str) -> Doc {
    let lines: Vec<&str> = text.lines().collect();
    let mut doc = Doc::default();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let trimmed = line.trim_start();
        if let Some(fence) = fence(trimmed) {
            let lang = trimmed[fence.len()..].split_whitespace().next().unwrap_or("").to_string();
            let start = i + 1;
            let mut end = start;
            while end < lines.len() && !closes(lines[end], fence) {
                end += 1;
            }
            if end == lines.len() {
                doc.errors.push((i + 1, format!("a ```{lang} block that is never closed")));
            }
            if lang == "console" {
                console(&lines, start, end, &mut doc);
            } else if let Some(k) =
                (start..end).find(|&k| lines[k].starts_with("$ ") && lang != "markdown")
            {
                doc.errors.push((
                    k + 1,
                    format!(
                        "a `$ ` command in a ```{lang} block: fence it ```console so that the docs test runs it"
                    ),
                ));
            }
            i = end + 1;
            continue;
        }
        if let Some(rest) = trimmed.strip_prefix(SANDBOX) {
            match rest.strip_suffix("-->") {
                Some(file) => doc.sandbox_of = Some(file.trim().to_string()),
                None => {
                    doc.errors.push((i + 1, "a sandbox marker that does not end in -->".into()))
                }
            }
        } else if let Some(rest) = trimmed.strip_prefix(TABLE_OPEN) {
            let Some(args) = rest.strip_suffix("-->") else {
                doc.errors.push((i + 1, "a doc_tables marker that does not end in -->".into()));
                i += 1;
                continue;
            };
            let close = (i + 1..lines.len()).find(|&k| lines[k].trim() == TABLE_CLOSE);
            let Some(close) = close else {
                doc.errors.push((i + 1, format!("a doc_tables marker without its {TABLE_CLOSE}")));
                i += 1;
                continue;
            };
            doc.steps.push(Step::Table(Table {
                line: i + 1,
                args: args.split_whitespace().map(String::from).collect(),
                text: lines[i + 1..close].iter().map(|s| s.to_string()).collect(),
                span: i + 1..close,
            }));
            i = close + 1;
            continue;
        } else if trimmed.starts_with(TABLE_CLOSE) {
            doc.errors.push((i + 1, format!("{TABLE_CLOSE} without its opening marker")));
        }
        i += 1;
    }
    doc
}

/// The fence a line opens, if it opens one: three or more backticks or tildes.
fn fence(trimmed: &str) -> Option<&str> {
    let c = trimmed.chars().next().filter(|c| *c == '`' || *c == '~')?;
    let n = trimmed.chars().take_while(|x| *x == c).count();
    (n >= 3).then(|| &trimmed[..n])
}

/// Whether `line` closes a block opened by `fence`: at least as many of its character and
/// nothing after them.
fn closes(line: &str, fence: &str) -> bool {
    let t = line.trim();
    let c = fence.as_bytes()[0] as char;
    t.chars().all(|x| x == c) && t.len() >= fence.len()
}

/// The examples of the console block on lines `start..end`.
fn console(lines: &[&str], start: usize, end: usize, doc: &mut Doc) {
    let mut k = start;
    if k < end && !lines[k].starts_with("$ ") {
        doc.errors.push((k + 1, "a ```console block must start with a `$ ` command".into()));
    }
    while k < end {
        if !lines[k].starts_with("$ ") {
            k += 1;
            continue;
        }
        let line = k + 1;
        let mut command = lines[k][2..].to_string();
        while command.ends_with('\\') && k + 1 < end {
            command.pop();
            k += 1;
            command.push_str(lines[k].trim_start());
        }
        k += 1;
        let from = k;
        while k < end && !lines[k].starts_with("$ ") {
            k += 1;
        }
        let mut expected: Vec<String> = lines[from..k].iter().map(|s| s.to_string()).collect();
        let mut status = 0;
        if let Some(last) = expected.last() {
            if let Some(n) = last.strip_prefix("[exit ").and_then(|r| r.strip_suffix(']')) {
                match n.parse() {
                    Ok(n) => status = n,
                    Err(_) => doc.errors.push((k, format!("{last:?}: expected [exit N]"))),
                }
                expected.pop();
            }
        }
        let span = from..from + expected.len();
        doc.steps.push(Step::Command(Example { line, command, expected, status, span }));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn console_blocks_give_commands_with_their_outputs_and_other_blocks_nothing() {
        let doc = parse(
            "# A\n\n```console\n$ suspopt modes \\\n  --design w\nmodes of W\n...\n$ false\n[exit 1]\n```\n\n```toml\nspeed = 20\n```\n",
        );
        assert!(doc.errors.is_empty(), "{:?}", doc.errors);
        assert_eq!(
            doc.steps,
            vec![
                Step::Command(Example {
                    line: 4,
                    command: "suspopt modes --design w".into(),
                    expected: vec!["modes of W".into(), "...".into()],
                    status: 0,
                    span: 5..7,
                }),
                Step::Command(Example {
                    line: 8,
                    command: "false".into(),
                    expected: vec![],
                    status: 1,
                    span: 8..8,
                }),
            ]
        );
    }

    #[test]
    fn a_longer_fence_holds_a_console_block_that_is_not_run() {
        let doc = parse("````markdown\n```console\n$ suspopt modes --design w\n```\n````\n");
        assert!(doc.errors.is_empty(), "{:?}", doc.errors);
        assert!(doc.steps.is_empty());
    }

    #[test]
    fn a_command_outside_a_console_block_is_an_error() {
        let doc = parse("```text\n$ suspopt evaluate --design w\nW 5.2357\n```\n");
        assert_eq!(doc.errors.len(), 1);
        assert_eq!(doc.errors[0].0, 2);
    }

    #[test]
    fn tables_and_the_sandbox_marker_are_read() {
        let doc = parse(
            "<!-- docs-test: sandbox of README.md -->\n<!-- doc_tables convergence out/paper -->\n| a |\n|---|\n<!-- end doc_tables -->\n",
        );
        assert!(doc.errors.is_empty(), "{:?}", doc.errors);
        assert_eq!(doc.sandbox_of.as_deref(), Some("README.md"));
        assert_eq!(
            doc.steps,
            vec![Step::Table(Table {
                line: 2,
                args: vec!["convergence".into(), "out/paper".into()],
                text: vec!["| a |".into(), "|---|".into()],
                span: 2..4,
            })]
        );
    }
}
