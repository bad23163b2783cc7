//! Command-line arguments (clap derive). Parsing only: validation happens in the commands.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::config::{AlgorithmChoice, Knee, Scheme};

/// Designs passive car suspensions: simulate the 8-DOF full car, score ride comfort and
/// safety, find Pareto fronts with NSGA-II.
#[derive(Debug, Parser)]
#[command(name = "suspopt", version, about, propagate_version = true)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Evaluate the ride metrics of one design or of many (in parallel, in input order): the
    /// six peak metrics, or the ten stochastic ones on a random road.
    Evaluate(EvaluateArgs),
    /// Write the time history of one design on one road as CSV.
    Simulate(SimulateArgs),
    /// Print the natural frequencies, damping ratios and mode labels of a design.
    Modes(ModesArgs),
    /// Write a seeded synthetic ISO 8608 road (two tracks) as a profile CSV.
    Road(RoadCommandArgs),
    /// Write the frequency response of every ride output to every wheel (and, on a random
    /// road, the output PSDs) as CSV.
    Frf(FrfArgs),
    /// Run the paper's whole study: five Pareto fronts, the weighted-sum front, tables,
    /// responses and a summary.
    Reproduce(ReproduceArgs),
    /// Run a custom Pareto study: any two or more objectives, optional constraints.
    Optimize(OptimizeArgs),
    /// Write report.html and figures/ for an existing study directory.
    Report(ReportArgs),
    /// Print a configuration file.
    Config(ConfigArgs),
}

/// `suspopt report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// A directory written by `suspopt reproduce` or `suspopt optimize`.
    pub dir: PathBuf,
}

/// Settings shared by `reproduce` and `optimize` (override the config's `[study]`).
#[derive(Debug, Args)]
pub struct StudyArgs {
    #[command(flatten)]
    /// The configuration file.
    pub config: ConfigFile,
    /// Base seed, 0 to 2^53 - 1 (study k uses seed + k).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Population size, 4 to 10 000.
    #[arg(long)]
    pub pop: Option<usize>,
    /// Generations per study, 1 to 100 000.
    #[arg(long)]
    pub generations: Option<usize>,
    /// Variation scheme.
    #[arg(long, value_enum)]
    pub scheme: Option<Scheme>,
    /// How the trade-off point Z is picked.
    #[arg(long, value_enum)]
    pub knee: Option<Knee>,
    /// The optimizer (auto: NSGA-II for two objectives, NSGA-III for three or more).
    #[arg(long, value_enum)]
    pub algorithm: Option<AlgorithmChoice>,
    /// NSGA-III's Das–Dennis partitions (default: the most reference directions the
    /// population holds).
    #[arg(long)]
    pub partitions: Option<usize>,
    /// Worker threads, 1 to 256 (default: one per core); outputs do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Continue an interrupted run from its checkpoints.
    #[arg(long)]
    pub resume: bool,
    /// Write into a non-empty directory that suspopt did not create.
    #[arg(long)]
    pub force: bool,
    /// No progress output.
    #[arg(long)]
    pub quiet: bool,
}

/// `suspopt reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Output directory.
    #[arg(long, default_value = "out/paper")]
    pub out: PathBuf,
    #[command(flatten)]
    /// The study settings.
    pub study: StudyArgs,
}

/// `suspopt optimize`.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// Comma-separated objectives: two or more of SA PA RA TF TV SD SNC SNS, the ten §7
    /// codes on a random road, each optionally @SCENARIO, @max, @mean or @ROAD.
    #[arg(long)]
    pub objectives: Option<String>,
    /// A constraint such as 'SD<=0.2' (repeatable).
    #[arg(long)]
    pub constraint: Vec<String>,
    #[command(flatten)]
    /// The road.
    pub road: RoadArgs,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    #[command(flatten)]
    /// The study settings.
    pub study: StudyArgs,
}

/// Where the vehicle, bounds and road come from.
#[derive(Debug, Args)]
pub struct ConfigFile {
    /// TOML configuration (vehicle, bounds, road); `suspopt config --default` prints one.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
}

/// One design, by name or by its six variables.
#[derive(Debug, Args, Default)]
pub struct DesignArgs {
    /// A named design: `w` (Shirahatti et al. 2008, the paper's reference).
    #[arg(long, value_name = "NAME")]
    pub design: Option<String>,
    /// Front suspension stiffness k1 = k2, N/m.
    #[arg(long, value_name = "N/m", allow_negative_numbers = true)]
    pub k_front: Option<f64>,
    /// Rear suspension stiffness k3 = k4, N/m.
    #[arg(long, value_name = "N/m", allow_negative_numbers = true)]
    pub k_rear: Option<f64>,
    /// Front suspension damping c1 = c2, N·s/m.
    #[arg(long, value_name = "N*s/m", allow_negative_numbers = true)]
    pub c_front: Option<f64>,
    /// Rear suspension damping c3 = c4, N·s/m.
    #[arg(long, value_name = "N*s/m", allow_negative_numbers = true)]
    pub c_rear: Option<f64>,
    /// Seat stiffness k_p, N/m.
    #[arg(long, value_name = "N/m", allow_negative_numbers = true)]
    pub k_seat: Option<f64>,
    /// Seat damping c_p, N·s/m.
    #[arg(long, value_name = "N*s/m", allow_negative_numbers = true)]
    pub c_seat: Option<f64>,
}

/// The road to drive.
#[derive(Debug, Args)]
pub struct RoadArgs {
    /// `step`, `bumps-low`, `bumps-high` (the paper's roads), `iso8608:C` (a random road of
    /// ISO 8608 class A–H, or `iso8608:256e-6` for G_d(n0) in m³) or a CSV profile FILE
    /// (`distance,height` or `distance,left,right`, m); default: the config's road.
    #[arg(long, value_name = "ROAD")]
    pub road: Option<String>,
    /// Speed, m/s (default: the config's, 20 m/s).
    #[arg(long, value_name = "m/s", allow_negative_numbers = true)]
    pub speed: Option<f64>,
    #[command(flatten)]
    /// The spectrum of a random road.
    pub spectrum: SpectrumArgs,
}

/// The spectrum flags of a random road (`--road iso8608:…`, `suspopt road`).
#[derive(Debug, Args, Default, Clone)]
pub struct SpectrumArgs {
    /// Coherence of a random road's two tracks: isotropic (default), independent or
    /// identical.
    #[arg(long, value_name = "KIND")]
    pub coherence: Option<String>,
    /// Band of a random road, cycles/m: NMIN,NMAX (default 0.01,10).
    #[arg(long, value_name = "NMIN,NMAX", allow_negative_numbers = true)]
    pub band: Option<String>,
    /// Waviness w of a random road (default 2).
    #[arg(long, value_name = "W", allow_negative_numbers = true)]
    pub waviness: Option<f64>,
}

/// Output formats of tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned text.
    Table,
    /// JSON.
    Json,
    /// CSV with the SPEC §6 header.
    Csv,
}

/// `suspopt evaluate`.
#[derive(Debug, Args)]
pub struct EvaluateArgs {
    #[command(flatten)]
    /// The design.
    pub design: DesignArgs,
    /// Evaluate every design of a CSV file (header: the six design-variable names).
    #[arg(long, value_name = "FILE", conflicts_with = "design")]
    pub designs: Option<PathBuf>,
    #[command(flatten)]
    /// The road.
    pub road: RoadArgs,
    #[command(flatten)]
    /// The configuration file.
    pub config: ConfigFile,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Also the time-domain comfort of the run (ISO 2631-1 §6): aw_SA VDV_SA MTVV_SA CF_SA
    /// of the Wk-weighted seat acceleration (roads of a given shape only).
    #[arg(long)]
    pub comfort: bool,
    /// Worker threads, 1 to 256 (default: one per core); results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
}

/// `suspopt simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    /// The design.
    pub design: DesignArgs,
    #[command(flatten)]
    /// The road.
    pub road: RoadArgs,
    #[command(flatten)]
    /// The configuration file.
    pub config: ConfigFile,
    /// Output CSV file.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Sample step, s.
    #[arg(long, default_value_t = 0.001, allow_negative_numbers = true)]
    pub sample: f64,
    /// Simulated duration, s (default: until every metric is final, plus 1 s).
    #[arg(long, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Add the Wk-weighted seat acceleration `SA_Wk` (ISO 2631-1), the filter's state
    /// appended to the car's: exact at every sample.
    #[arg(long)]
    pub comfort: bool,
}

/// `suspopt road`.
#[derive(Debug, Args)]
pub struct RoadCommandArgs {
    /// ISO 8608 class A–H (default C unless --gd0 is given).
    #[arg(long, value_name = "A-H", conflicts_with = "gd0")]
    pub class: Option<String>,
    /// G_d(n0) in m³ instead of a class, e.g. 256e-6.
    #[arg(long, value_name = "m^3", allow_negative_numbers = true)]
    pub gd0: Option<f64>,
    #[command(flatten)]
    /// Waviness, band and coherence.
    pub spectrum: SpectrumArgs,
    /// Length of the profile, m.
    #[arg(long, default_value_t = 1000.0, allow_negative_numbers = true)]
    pub length: f64,
    /// Distance between points, m (at most 1/(2 NMAX)).
    #[arg(long, default_value_t = 0.05, allow_negative_numbers = true)]
    pub spacing: f64,
    /// Seed of the phases, 0 to 2^53 - 1.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Sinusoids per decade of spatial frequency, 1 to 100 000.
    #[arg(long, default_value_t = 500)]
    pub per_decade: usize,
    #[command(flatten)]
    /// The configuration file (its track width sets the isotropic coherence).
    pub config: ConfigFile,
    /// Output CSV file (`distance,left,right`, m).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

/// `suspopt frf`.
#[derive(Debug, Args)]
pub struct FrfArgs {
    #[command(flatten)]
    /// The design.
    pub design: DesignArgs,
    #[command(flatten)]
    /// The road: a random one adds the output PSDs.
    pub road: RoadArgs,
    #[command(flatten)]
    /// The configuration file.
    pub config: ConfigFile,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    pub fmin: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    pub fmax: f64,
    /// Frequencies, evenly spaced in log f.
    #[arg(long, default_value_t = 301)]
    pub points: usize,
    /// Output CSV file.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

/// `suspopt modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    /// The design.
    pub design: DesignArgs,
    #[command(flatten)]
    /// The configuration file.
    pub config: ConfigFile,
    /// Output format (`csv` prints label,natural_hz,damped_hz,damping_ratio).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `suspopt config`.
#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct ConfigArgs {
    /// Print the built-in configuration (the paper's car, bounds and road), commented.
    #[arg(long)]
    pub default: bool,
    /// Print a study configuration: the above plus the `[study]` and `[optimize]` tables.
    #[arg(long)]
    pub default_study: bool,
}
