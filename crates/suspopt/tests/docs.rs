//! The docs stay true: every example of README.md and docs/**/*.md is run and its output
//! compared with what the doc shows, and every generated table is made again from the runs
//! of those examples and compared with the doc's text.
//!
//! How a doc is read (`docs/markdown.rs` has the details):
//! - ```console blocks are run: `$ COMMAND` lines, each followed by its expected output up
//!   to the next `$ ` line; `[exit N]` as the last line expects that exit status. Other
//!   blocks (```text, ```toml, ```python, ```sh) are not run, and may not hold `$ ` lines.
//! - The expected output matches with snapbox's wildcards: `[..]` for any text within a
//!   line (a wall time), `...` on a line of its own for any number of lines; `[ROOT]` stands
//!   for the sandbox's path. Everything else must match to the byte, every digit.
//! - `<!-- doc_tables ARGS -->` … `<!-- end doc_tables -->`: the Markdown between must be
//!   exactly what `cargo run --release -p suspopt --example doc_tables -- ARGS` prints in the
//!   sandbox at that point of the doc (same code: `examples/doc_tables/tables.rs`).
//!
//! Each file runs in its own sandbox, a temporary directory holding a copy of
//! `docs/examples/` (so `--config docs/examples/robust.toml` works as from the repository's
//! root), its blocks in order, so a file written by one example is there for the next.
//! `<!-- docs-test: sandbox of README.md -->` makes a doc continue README.md's sandbox
//! instead (the README's `suspopt reproduce` is the one run of the paper's study). Each
//! command runs as `sh -c COMMAND` with the `suspopt` under test first on `PATH`
//! (`$SUSPOPT_TEST_BIN` or cargo's build), `LC_ALL=C`, no standard input, and stdout and
//! stderr into one stream, as a terminal shows them (progress goes to stderr as plain lines
//! when it is not a terminal).
//!
//! `SNAPSHOTS=overwrite cargo test --release -p suspopt --test docs` writes what was seen
//! back into the docs instead of failing (wildcards that matched are kept): review the diff.

#[path = "docs/markdown.rs"]
mod markdown;
#[path = "../examples/doc_tables/tables.rs"]
mod tables;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use markdown::{Doc, Example, Step, Table};

/// The longest any one command may take before the test gives up on it.
const COMMAND_TIMEOUT: Duration = Duration::from_secs(600);

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

/// README.md, then every Markdown file under docs/, in path order (relative paths).
fn docs() -> Vec<PathBuf> {
    let root = repository();
    let mut found = Vec::new();
    let mut stack = vec![root.join("docs")];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "md") {
                found.push(p.strip_prefix(&root).unwrap().to_path_buf());
            }
        }
    }
    found.sort();
    found.insert(0, PathBuf::from("README.md"));
    found
}

/// The `suspopt` under test.
fn suspopt() -> PathBuf {
    match std::env::var_os("SUSPOPT_TEST_BIN") {
        Some(p) => PathBuf::from(p),
        None => PathBuf::from(env!("CARGO_BIN_EXE_suspopt")),
    }
}

/// A temporary directory: `bin/suspopt` (a link to the binary under test) and `work/`, the
/// commands' working directory, holding a copy of docs/examples/.
struct Sandbox {
    _dir: tempfile::TempDir,
    bin: PathBuf,
    work: PathBuf,
}

impl Sandbox {
    fn new() -> Self {
        let dir = tempfile::tempdir().unwrap();
        let bin = dir.path().join("bin");
        let work = dir.path().join("work");
        std::fs::create_dir_all(&bin).unwrap();
        std::os::unix::fs::symlink(suspopt(), bin.join("suspopt")).unwrap();
        copy_tree(&repository().join("docs/examples"), &work.join("docs/examples"));
        Self { _dir: dir, bin, work }
    }

    /// Runs `command` with `sh -c`: its exit status (None if killed by a signal or the
    /// timeout) and its stdout and stderr in the order written.
    fn run(&self, command: &str) -> (Option<i32>, String) {
        let output = self.work.parent().unwrap().join("output");
        let file = std::fs::File::create(&output).unwrap();
        let path = std::env::var_os("PATH").unwrap_or_default();
        let mut paths = vec![self.bin.clone()];
        paths.extend(std::env::split_paths(&path));
        let mut child = Command::new("sh")
            .arg("-c")
            .arg(command)
            .current_dir(&self.work)
            .env("PATH", std::env::join_paths(paths).unwrap())
            .env("LC_ALL", "C")
            .env_remove("SNAPSHOTS")
            .stdin(Stdio::null())
            .stdout(file.try_clone().unwrap())
            .stderr(file)
            .spawn()
            .expect("sh runs");
        let start = Instant::now();
        let status = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break s.code();
            }
            if start.elapsed() > COMMAND_TIMEOUT {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        let bytes = std::fs::read(&output).unwrap();
        (status, String::from_utf8_lossy(&bytes).into_owned())
    }
}

fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let target = to.join(p.file_name().unwrap());
        if p.is_dir() {
            copy_tree(&p, &target);
        } else {
            std::fs::copy(&p, &target).unwrap();
        }
    }
}

/// Lines as one text, each ended by a newline.
fn text(lines: &[String]) -> String {
    lines.iter().map(|l| format!("{l}\n")).collect()
}

/// What the test saw that the doc does not show, and what the doc should show instead.
struct Finding {
    message: String,
    /// The lines of the doc to replace and their replacement (for `SNAPSHOTS=overwrite`).
    fix: Option<(std::ops::Range<usize>, Vec<String>)>,
}

/// Runs one example: nothing if it printed what the doc shows and exited as it says.
fn check_example(file: &Path, sandbox: &Sandbox, ex: &Example) -> Option<Finding> {
    let (status, output) = sandbox.run(&ex.command);
    let output = if output.is_empty() || output.ends_with('\n') { output } else { output + "\n" };
    let mut redactions = snapbox::Redactions::new();
    redactions.insert("[ROOT]", sandbox.work.display().to_string()).unwrap();
    let assert = snapbox::Assert::new().normalize_paths(false).redact_with(redactions);
    let expected = snapbox::Data::text(text(&ex.expected));
    let (seen, _) = assert.normalize(snapbox::Data::text(output.clone()), expected.clone());
    let seen = seen.render().unwrap_or_default();
    let compared = assert.try_eq(Some(&"what it printed"), snapbox::Data::text(output), expected);
    let mut message = String::new();
    if status != Some(ex.status) {
        let _ = writeln!(
            message,
            "exit status {} where the doc shows {}",
            status.map_or("none (killed or timed out)".to_string(), |s| s.to_string()),
            ex.status
        );
    }
    if let Err(diff) = compared {
        let _ = write!(message, "{}", diff.to_string().trim_end());
    }
    if message.is_empty() {
        return None;
    }
    let mut fix: Vec<String> = seen.lines().map(String::from).collect();
    if let Some(s) = status.filter(|&s| s != 0) {
        fix.push(format!("[exit {s}]"));
    }
    let span = ex.span.start..ex.span.end + usize::from(ex.status != 0);
    Some(Finding {
        message: format!("{}:{}: $ {}\n{message}", file.display(), ex.line, ex.command),
        fix: Some((span, fix)),
    })
}

/// Makes one table again: nothing if the doc shows exactly that.
fn check_table(file: &Path, sandbox: &Sandbox, t: &Table) -> Option<Finding> {
    let at = format!("{}:{}: doc_tables {}", file.display(), t.line, t.args.join(" "));
    match tables::generate(&sandbox.work, &t.args) {
        Err(e) => Some(Finding { message: format!("{at}\nthe generator failed: {e}"), fix: None }),
        Ok(made) => {
            let made_lines: Vec<String> = made.lines().map(String::from).collect();
            if made_lines == t.text {
                return None;
            }
            let diff = snapbox::Assert::new()
                .normalize_paths(false)
                .try_eq(
                    Some(&"the table made again"),
                    snapbox::Data::text(made),
                    snapbox::Data::text(text(&t.text)).raw(),
                )
                .err()
                .map(|e| e.to_string().trim_end().to_string())
                .unwrap_or_else(|| "the lines differ".into());
            Some(Finding {
                message: format!("{at}\n{diff}"),
                fix: Some((t.span.clone(), made_lines)),
            })
        }
    }
}

/// Runs every step of a doc in `sandbox`.
fn check_doc(file: &Path, doc: &Doc, sandbox: &Sandbox) -> Vec<Finding> {
    let mut findings: Vec<Finding> = doc
        .errors
        .iter()
        .map(|(line, e)| Finding { message: format!("{}:{line}: {e}", file.display()), fix: None })
        .collect();
    for step in &doc.steps {
        let start = Instant::now();
        let (what, finding) = match step {
            Step::Command(ex) => (ex.command.clone(), check_example(file, sandbox, ex)),
            Step::Table(t) => {
                (format!("doc_tables {}", t.args.join(" ")), check_table(file, sandbox, t))
            }
        };
        let took = start.elapsed().as_secs_f64();
        if took > 1.0 {
            eprintln!("  {}: {what} ({took:.1} s)", file.display());
        }
        findings.extend(finding);
    }
    findings
}

/// Writes the fixes of `findings` into the doc at `path`.
fn overwrite(path: &Path, findings: &[Finding]) {
    let original = std::fs::read_to_string(path).unwrap();
    let mut lines: Vec<String> = original.lines().map(String::from).collect();
    let mut fixes: Vec<_> = findings.iter().filter_map(|f| f.fix.clone()).collect();
    fixes.sort_by_key(|(span, _)| std::cmp::Reverse(span.start));
    for (span, new) in fixes {
        lines.splice(span, new);
    }
    std::fs::write(path, lines.iter().map(|l| format!("{l}\n")).collect::<String>()).unwrap();
}

/// Runs every doc: the findings of each, with the sandboxes kept until all have run.
fn check_docs(files: &[PathBuf]) -> Vec<(PathBuf, Vec<Finding>)> {
    let root = repository();
    let mut sandboxes: Vec<(PathBuf, std::rc::Rc<Sandbox>)> = Vec::new();
    let mut out = Vec::new();
    for file in files {
        let doc = markdown::parse(&std::fs::read_to_string(root.join(file)).unwrap());
        let start = Instant::now();
        let sandbox = match &doc.sandbox_of {
            None => std::rc::Rc::new(Sandbox::new()),
            Some(of) => match sandboxes.iter().find(|(f, _)| f == Path::new(of)) {
                Some((_, s)) => s.clone(),
                None => {
                    let message = format!(
                        "{}: `sandbox of {of}` names no doc that runs before it (README.md runs first, then docs/ in path order)",
                        file.display()
                    );
                    out.push((file.clone(), vec![Finding { message, fix: None }]));
                    continue;
                }
            },
        };
        let findings = check_doc(file, &doc, &sandbox);
        eprintln!(
            "{}: {} examples and tables in {:.1} s, {} failing",
            file.display(),
            doc.steps.len(),
            start.elapsed().as_secs_f64(),
            findings.len()
        );
        sandboxes.push((file.clone(), sandbox));
        out.push((file.clone(), findings));
    }
    out
}

#[test]
fn every_example_and_table_in_the_docs_shows_what_it_does() {
    let root = repository();
    let results = check_docs(&docs());
    let bless = std::env::var("SNAPSHOTS").is_ok_and(|v| v == "overwrite");
    let mut report = String::new();
    for (file, findings) in &results {
        if findings.is_empty() {
            continue;
        }
        if bless {
            overwrite(&root.join(file), findings);
            eprintln!(
                "{}: {} findings written back (SNAPSHOTS=overwrite)",
                file.display(),
                findings.len()
            );
        }
        for f in findings {
            let _ = writeln!(report, "\n{}", f.message);
        }
    }
    let failing: usize = results.iter().map(|(_, f)| f.len()).sum();
    assert!(
        failing == 0 || bless,
        "{failing} of the docs' examples and tables differ from what they show:\n{report}\n\
         Fix the doc (or the code), or run `SNAPSHOTS=overwrite cargo test --release -p suspopt --test docs` and review the diff."
    );
}

/// Runs a doc written here, in a sandbox of its own: its findings.
fn check_text(doc: &str) -> Vec<Finding> {
    let sandbox = Sandbox::new();
    check_doc(Path::new("test.md"), &markdown::parse(doc), &sandbox)
}

#[test]
fn a_digit_moved_in_an_example_output_fails() {
    let shown = "```console\n$ suspopt evaluate --design w\non step h = 0.05 m, ideal, v = 20 m/s\ndesign  SA [m/s²]  PA [rad/s²]  RA [rad/s²]  TF [N]  TV [m/s]   SD [m]  BA [m/s²]\nW          5.2357       2.9651       5.4345   39250    6.4914  0.17598     2.5834\n```\n";
    assert!(check_text(shown).is_empty(), "the unchanged example must pass");
    let findings = check_text(&shown.replace("0.17598", "0.17599"));
    assert_eq!(findings.len(), 1);
    assert!(findings[0].message.contains("test.md:2: $ suspopt evaluate --design w"));
    let (span, fix) = findings[0].fix.clone().unwrap();
    assert_eq!(span, 2..5);
    assert!(fix[2].contains("0.17598 "), "the fix is what it printed: {fix:?}");
    // Wildcards: a wall time, and lines not shown.
    assert!(check_text("```console\n$ echo took 1.25 s; echo a; echo b\ntook [..] s\n...\n```\n")
        .is_empty());
    assert_eq!(check_text("```console\n$ exit 3\n[exit 3]\n```\n").len(), 0);
    assert_eq!(check_text("```console\n$ exit 3\n```\n").len(), 1);
}

#[test]
fn a_digit_moved_in_a_generated_table_fails() {
    let sandbox = Sandbox::new();
    let run = "```console\n$ suspopt optimize --objectives SA,TF --pop 8 --generations 4 --quiet --out out/t\n```\n";
    let check = |doc: &str| check_doc(Path::new("test.md"), &markdown::parse(doc), &sandbox);
    assert!(check(run).is_empty());
    let args = ["convergence".to_string(), "out/t".to_string()];
    let table = tables::generate(&sandbox.work, &args).unwrap();
    assert!(table.starts_with("| study | gen 0 | 1 | 2 | 3 | 4 | change 3→4 |\n"), "{table}");
    let doc = |t: &str| {
        format!("{run}\n<!-- doc_tables convergence out/t -->\n{t}<!-- end doc_tables -->\n")
    };
    assert!(check(&doc(&table)).is_empty(), "the table as made must pass");
    // One digit of the first row's hypervolume at generation 0, moved by one.
    let row = table.lines().nth(2).unwrap();
    let at = table.find(row).unwrap() + row.find(|c: char| c.is_ascii_digit()).unwrap();
    let mut moved = table.clone().into_bytes();
    moved[at] = if moved[at] == b'9' { b'1' } else { moved[at] + 1 };
    let findings = check(&doc(&String::from_utf8(moved).unwrap()));
    assert_eq!(findings.len(), 1, "{:?}", findings.iter().map(|f| &f.message).collect::<Vec<_>>());
    assert!(
        findings[0].message.contains("test.md:5: doc_tables convergence out/t"),
        "{}",
        findings[0].message
    );
}

/// `SPEC` as a word, `SPEC.md`, or `issue N` / `issues N`: what a doc may not cite.
fn outside_references(line: &str) -> Vec<String> {
    let mut found = Vec::new();
    let words: Vec<&str> = line.split(|c: char| !c.is_alphanumeric() && c != '.').collect();
    for (k, w) in words.iter().enumerate() {
        let w = w.trim_end_matches('.');
        if w == "SPEC" || w == "SPEC.md" {
            found.push("SPEC".to_string());
        }
        let next = words.get(k + 1).map(|n| n.trim_end_matches('.')).unwrap_or("");
        if (w.eq_ignore_ascii_case("issue") || w.eq_ignore_ascii_case("issues"))
            && next.chars().next().is_some_and(|c| c.is_ascii_digit())
        {
            found.push(format!("{w} {next}"));
        }
    }
    found
}

/// GitHub's anchor of a heading: lower case, spaces to hyphens, punctuation dropped.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            '-' | '_' => Some(c),
            c if c.is_alphanumeric() => Some(c),
            _ => None,
        })
        .collect()
}

#[test]
fn the_docs_stand_alone_citing_nothing_outside_the_repository() {
    let root = repository();
    let mut problems = Vec::new();
    for file in docs() {
        let content = std::fs::read_to_string(root.join(&file)).unwrap();
        for (n, line) in content.lines().enumerate() {
            for r in outside_references(line) {
                problems.push(format!("{}:{}: cites {r}", file.display(), n + 1));
            }
            // Relative links must reach a file of the repository (and a heading of it).
            for (k, _) in line.match_indices("](") {
                let rest = &line[k + 2..];
                let Some(end) = rest.find(')') else { continue };
                let target = &rest[..end];
                if target.contains("://") || target.starts_with("mailto:") {
                    problems.push(format!(
                        "{}:{}: links outside the repository: {target}",
                        file.display(),
                        n + 1
                    ));
                    continue;
                }
                let (path, fragment) = target.split_once('#').unwrap_or((target, ""));
                let linked = if path.is_empty() {
                    root.join(&file)
                } else {
                    root.join(&file).parent().unwrap().join(path)
                };
                if !linked.exists() {
                    problems.push(format!(
                        "{}:{}: links to a missing file {path}",
                        file.display(),
                        n + 1
                    ));
                } else if !fragment.is_empty() {
                    let text = std::fs::read_to_string(&linked).unwrap_or_default();
                    let found = text
                        .lines()
                        .filter_map(|l| l.strip_prefix('#').map(|h| h.trim_start_matches('#')))
                        .any(|h| anchor(h) == fragment);
                    if !found {
                        problems.push(format!(
                            "{}:{}: no heading #{fragment} in {path}",
                            file.display(),
                            n + 1
                        ));
                    }
                }
            }
        }
    }
    assert!(problems.is_empty(), "the docs must stand alone:\n{}", problems.join("\n"));
}

#[test]
fn outside_references_are_recognised() {
    assert_eq!(outside_references("see SPEC §7 and issue 10."), ["SPEC", "issue 10"]);
    assert!(outside_references("SPECTRUM, the issue is that 3 spectra").is_empty());
    assert_eq!(
        anchor(" The six-objective problem behind the five pairs"),
        "the-six-objective-problem-behind-the-five-pairs"
    );
    assert_eq!(
        anchor(" `suspopt evaluate` — the ride metrics"),
        "suspopt-evaluate--the-ride-metrics"
    );
}
