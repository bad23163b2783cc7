//! Prints a table of figures of docs/ as Markdown, from study directories:
//!
//! ```sh
//! cargo run --release -p suspopt --example doc_tables -- convergence out/paper
//! cargo run --release -p suspopt --example doc_tables -- extremes out/paper
//! cargo run --release -p suspopt --example doc_tables -- schemes out/paper out/paper-scheme
//! cargo run --release -p suspopt --example doc_tables -- projection out/paper out/six
//! ```
//!
//! A doc shows such a table between `<!-- doc_tables ARGS -->` and `<!-- end doc_tables -->`;
//! the docs test (`cargo test --release -p suspopt --test docs`) makes the same table from
//! the runs of that doc's examples and fails when the two differ. The tables themselves are
//! described in `tables.rs`.

mod tables;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match tables::generate(std::path::Path::new("."), &args) {
        Ok(markdown) => print!("{markdown}"),
        Err(e) => {
            eprintln!("doc_tables: {e}");
            std::process::exit(2);
        }
    }
}
