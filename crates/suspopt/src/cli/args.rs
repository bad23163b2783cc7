//! Command-line arguments (clap derive). Parsing only: validation happens in the commands.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};
use ride::spectral::{Coherence, RoadClass};

use crate::cli::values;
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
    /// model's peak metrics, or its random-road metrics on a random road (the paper's car:
    /// SA PA RA TF TV SD BA; `suspopt models MODEL` lists a model's codes).
    ///
    /// Peak metrics, maxima over time on a road of a given shape: SA seat acceleration
    /// max|z̈p| (m/s²), PA body pitch and RA body roll acceleration (rad/s²); TF dynamic tyre
    /// force (N), TV wheel velocity (m/s) and SD suspension deflection (m), each the sum
    /// over the four wheels of each wheel's own peak. Random-road metrics, RMS values on an
    /// ISO 8608 road: aw_SA (ISO 2631-1 Wk-weighted seat acceleration, m/s²), aw_PA and
    /// aw_RA (We-weighted pitch and roll, rad/s²), av (comfort total √(aw_SA² + (0.40
    /// aw_PA)² + (0.63 aw_RA)²), m/s²), rms_SA rms_PA rms_RA (unweighted), and rms_TF
    /// rms_TV rms_SD of the worst wheel (the largest of the four wheels' RMS values).
    #[command(
        after_help = "Examples:\n  suspopt evaluate --design w\n  suspopt evaluate --designs d.csv --road iso8608:C --format csv"
    )]
    Evaluate(EvaluateArgs),
    /// Write the time history of one design on one road as CSV.
    #[command(
        after_help = "Examples:\n  suspopt simulate --design w --road bumps-low --out w-bumps.csv\n  suspopt simulate --design w --road road.csv --comfort --out w-road.csv"
    )]
    Simulate(SimulateArgs),
    /// Print the natural frequencies, damping ratios and mode labels of a design.
    #[command(
        after_help = "Examples:\n  suspopt modes --design w\n  suspopt modes --k-front 80000 --k-rear 40000 --c-front 1500 --c-rear 1500 --k-seat 100000 --c-seat 600 --format csv"
    )]
    Modes(ModesArgs),
    /// Write a seeded synthetic ISO 8608 road (two tracks) as a profile CSV.
    #[command(
        after_help = "Examples:\n  suspopt road --class C --length 1000 --spacing 0.05 --seed 1 --out road.csv\n  suspopt road --gd0 1e-4 --waviness 2.5 --band 0.02,5 --coherence independent --out rough.csv"
    )]
    Road(RoadCommandArgs),
    /// Write the frequency response of every ride output to every wheel (and, on a random
    /// road, the output PSDs) as CSV.
    #[command(
        after_help = "Examples:\n  suspopt frf --design w --out frf.csv\n  suspopt frf --design w --road iso8608:C --speed 20 --out frf.csv"
    )]
    Frf(FrfArgs),
    /// Print the International Roughness Index (ASTM E1926, m/km) of each track of a
    /// profile file, or its expectation on an ISO 8608 random road.
    #[command(
        after_help = "Examples:\n  suspopt iri --road road.csv\n  suspopt iri --road iso8608:C"
    )]
    Iri(IriArgs),
    /// Run the paper's whole study: five Pareto fronts, the weighted-sum front, tables,
    /// responses and a summary.
    #[command(
        after_help = "Examples:\n  suspopt reproduce\n  suspopt reproduce --out out/quick --pop 40 --generations 20"
    )]
    Reproduce(ReproduceArgs),
    /// Run a custom Pareto study: any two or more objectives, optional constraints.
    #[command(
        after_help = "Examples:\n  suspopt optimize --objectives SA,TF --constraint 'SD<=0.17' --out out/sa-tf-sd\n  suspopt optimize --objectives aw_SA,rms_TF --road iso8608:C --constraint 'rms_SD<=0.02' --out out/class-c"
    )]
    Optimize(OptimizeArgs),
    /// Write report.html and figures/ for an existing study directory.
    #[command(after_help = "Examples:\n  suspopt report out/paper")]
    Report(ReportArgs),
    /// List the model families, or one model's parameters (key, section, unit, default,
    /// range, default bounds), codes and default design variables.
    #[command(after_help = "Examples:\n  suspopt models\n  suspopt models quarter")]
    Models(ModelsArgs),
    /// Print a configuration file.
    #[command(
        after_help = "Examples:\n  suspopt config --default > car.toml\n  suspopt config --default-study > study.toml"
    )]
    Config(ConfigArgs),
}

/// `suspopt models`.
#[derive(Debug, Args)]
pub struct ModelsArgs {
    /// A model: quarter, half, full or full-seat.
    pub model: Option<String>,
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
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = values::seed)]
    pub seed: Option<u64>,
    /// Population size, 4 to 10 000.
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = values::population)]
    pub pop: Option<usize>,
    /// Generations per study, 1 to 100 000.
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = values::generations)]
    pub generations: Option<usize>,
    /// Variation scheme: sbx-pm (tournament, SBX, polynomial mutation) or paper.
    #[arg(long, value_name = "SCHEME", allow_hyphen_values = true, value_parser = values::choice::<Scheme>)]
    pub scheme: Option<Scheme>,
    /// How the trade-off point Z is picked: distance or utopia.
    #[arg(long, value_name = "KNEE", allow_hyphen_values = true, value_parser = values::choice::<Knee>)]
    pub knee: Option<Knee>,
    /// The optimizer: auto (NSGA-II for two objectives, NSGA-III for three or more), nsga2
    /// or nsga3.
    #[arg(long, value_name = "ALGORITHM", allow_hyphen_values = true, value_parser = values::choice::<AlgorithmChoice>)]
    pub algorithm: Option<AlgorithmChoice>,
    /// NSGA-III's Das–Dennis partitions (default: the most reference directions the
    /// population holds); NSGA-III only.
    #[arg(long, value_name = "P", allow_hyphen_values = true, value_parser = values::partitions)]
    pub partitions: Option<usize>,
    /// Worker threads, 1 to 256 (default: one per core); outputs do not depend on it.
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = values::threads)]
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
    /// Comma-separated objectives to minimise: two or more of SA PA RA TF TV SD BA SNC SNS
    /// (peaks), or on a random road aw_SA aw_PA aw_RA av rms_SA rms_PA rms_RA rms_TF rms_TV
    /// rms_SD aw_BA rms_BA P_LO N_SD P_D (each model has its own codes), each optionally @SCENARIO, @max, @mean or @ROAD (e.g. aw_SA@iso8608:C).
    ///
    /// Peak metrics, maxima over time on a road of a given shape: SA seat acceleration
    /// max|z̈p| (m/s²), PA body pitch and RA body roll acceleration (rad/s²); TF dynamic tyre
    /// force (N), TV wheel velocity (m/s) and SD suspension deflection (m), each the sum
    /// over the four wheels of each wheel's own peak; SNC = Σ w_q·q/s_q over SA PA RA and
    /// SNS over TF TV SD, with the scales s_q of `[optimize] scales` and the weights w_q.
    ///
    /// Random-road metrics, RMS values on an ISO 8608 road: aw_SA (ISO 2631-1 Wk-weighted
    /// seat acceleration, m/s²), aw_PA and aw_RA (We-weighted pitch and roll, rad/s²), av
    /// (comfort total √(aw_SA² + (0.40 aw_PA)² + (0.63 aw_RA)²), m/s²), rms_SA rms_PA rms_RA
    /// (unweighted), and rms_TF rms_TV rms_SD of the worst wheel (the largest of the four
    /// wheels' RMS values).
    ///
    /// @SCENARIO takes the metric in that `[[scenario]]`, @max the worst over the scenarios,
    /// @mean their weighted mean, @ROAD on that road (a --road spelling) at the study's
    /// speed.
    #[arg(long, allow_hyphen_values = true)]
    pub objectives: Option<String>,
    /// A constraint such as 'SD<=0.2' or 'rms_SD@laden<=0.02' (repeatable): any objective
    /// code, <= or >=, a value in the metric's unit (SD: the sum of the four wheels' peak
    /// deflections, m).
    #[arg(long, allow_hyphen_values = true)]
    pub constraint: Vec<String>,
    /// The design variables, comma-separated parameter names (default: the config's
    /// [design] variables, else the model's); e.g. k_front,c_front,b_front,k_arb_front.
    #[arg(long, value_name = "NAMES")]
    pub variables: Option<String>,
    #[command(flatten)]
    /// The road.
    pub road: RoadArgs,
    /// Output directory.
    #[arg(long, value_name = "DIR")]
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

/// One design: the model's reference design W (with `--set` changes), or the paper's car's
/// six variables.
#[derive(Debug, Args, Default)]
pub struct DesignArgs {
    /// A named design: `w`, the model's reference design (its [suspension] values; for the
    /// paper's car Shirahatti et al. 2008's).
    #[arg(long, value_name = "NAME")]
    pub design: Option<String>,
    /// The design variables, comma-separated parameter names (default: the config's
    /// [design] variables, else the model's); with --designs, the header must name them.
    #[arg(long, value_name = "NAMES")]
    pub variables: Option<String>,
    /// Set a parameter of the model for this design: KEY=VALUE, repeatable (any [vehicle]
    /// or [suspension] key, e.g. --set b_front=100 --set k_arb_front=20000).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Front suspension stiffness k1 = k2, N/m.
    #[arg(long, value_name = "N/m", allow_hyphen_values = true, value_parser = values::stiffness)]
    pub k_front: Option<f64>,
    /// Rear suspension stiffness k3 = k4, N/m.
    #[arg(long, value_name = "N/m", allow_hyphen_values = true, value_parser = values::stiffness)]
    pub k_rear: Option<f64>,
    /// Front suspension damping c1 = c2, N·s/m.
    #[arg(long, value_name = "N*s/m", allow_hyphen_values = true, value_parser = values::damping)]
    pub c_front: Option<f64>,
    /// Rear suspension damping c3 = c4, N·s/m.
    #[arg(long, value_name = "N*s/m", allow_hyphen_values = true, value_parser = values::damping)]
    pub c_rear: Option<f64>,
    /// Seat stiffness k_p, N/m.
    #[arg(long, value_name = "N/m", allow_hyphen_values = true, value_parser = values::stiffness)]
    pub k_seat: Option<f64>,
    /// Seat damping c_p, N·s/m.
    #[arg(long, value_name = "N*s/m", allow_hyphen_values = true, value_parser = values::damping)]
    pub c_seat: Option<f64>,
}

/// The road to drive.
#[derive(Debug, Args)]
pub struct RoadArgs {
    /// `step`, `bumps-low`, `bumps-high` (the paper's roads), `iso8608:C` (a random road of
    /// ISO 8608 class A–H, or `iso8608:256e-6` for G_d(n0) in m³) or a CSV profile FILE
    /// (`distance,height` or `distance,left,right`, m); default: the config's road.
    #[arg(long, value_name = "ROAD", allow_hyphen_values = true)]
    pub road: Option<String>,
    /// Speed, m/s (default: the config's, 20 m/s).
    #[arg(long, value_name = "m/s", allow_hyphen_values = true, value_parser = values::speed)]
    pub speed: Option<f64>,
    #[command(flatten)]
    /// The spectrum of a random road.
    pub spectrum: SpectrumArgs,
}

/// The spectrum flags of a random road (`--road iso8608:…`, `suspopt road`).
#[derive(Debug, Args, Default, Clone)]
pub struct SpectrumArgs {
    /// Coherence of a random road's two tracks: isotropic (default; an isotropic surface,
    /// γ = x·K₁(x) with x = 2π·n·track width), independent (γ = 0) or identical (γ = 1).
    #[arg(long, value_name = "KIND", allow_hyphen_values = true, value_parser = values::coherence)]
    pub coherence: Option<Coherence>,
    /// Band of a random road, cycles/m: NMIN,NMAX (default 0.01,10).
    #[arg(long, value_name = "NMIN,NMAX", allow_hyphen_values = true, value_parser = values::band)]
    pub band: Option<(f64, f64)>,
    /// Waviness w of a random road (default 2).
    #[arg(long, value_name = "W", allow_hyphen_values = true, value_parser = values::waviness)]
    pub waviness: Option<f64>,
}

/// Output formats of tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned text.
    Table,
    /// JSON.
    Json,
    /// CSV, every value at full precision (the command's description names its columns).
    Csv,
}

/// `suspopt evaluate`.
#[derive(Debug, Args)]
pub struct EvaluateArgs {
    #[command(flatten)]
    /// The design.
    pub design: DesignArgs,
    /// Evaluate every design of a CSV file whose header names the design variables (any
    /// order; other columns, such as a front's metrics, are ignored).
    #[arg(
        long,
        value_name = "FILE",
        conflicts_with_all = ["design", "k_front", "k_rear", "c_front", "c_rear", "k_seat", "c_seat"],
        allow_hyphen_values = true
    )]
    pub designs: Option<PathBuf>,
    #[command(flatten)]
    /// The road.
    pub road: RoadArgs,
    #[command(flatten)]
    /// The configuration file.
    pub config: ConfigFile,
    /// Output format (`csv`: the design variables, then the metrics; for the paper's car
    /// k_front,k_rear,c_front,c_rear,k_seat,c_seat,SA,PA,RA,TF,TV,SD,BA, or the random-road
    /// codes).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Also the time-domain comfort of the run (ISO 2631-1 §6), of the Wk-weighted seat
    /// acceleration a_w: aw_SA its RMS (m/s²), VDV_SA the vibration dose value (∫a_w⁴
    /// dt)^¼ (m/s^1.75), MTVV_SA the largest 1 s running RMS (m/s²), CF_SA the crest factor
    /// max|a_w|/aw_SA (roads of a given shape only).
    #[arg(long)]
    pub comfort: bool,
    /// Also the static equilibrium under gravity (g = 9.81 m/s²): per wheel the static tyre
    /// load F_s1… (N) and the static strut deflection delta_s1… (m, compression negative),
    /// measured from the unloaded springs.
    #[arg(long = "static")]
    pub statics: bool,
    /// Worker threads, 1 to 256 (default: one per core); results do not depend on it.
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = values::threads)]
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
    /// Sample step, s (at most the duration).
    #[arg(long, value_name = "s", default_value = "0.001", allow_hyphen_values = true, value_parser = values::seconds)]
    pub sample: f64,
    /// Simulated duration, s (default: until every metric is final, plus 1 s).
    #[arg(long, value_name = "s", allow_hyphen_values = true, value_parser = values::seconds)]
    pub duration: Option<f64>,
    /// Add the Wk-weighted seat acceleration `SA_Wk` (ISO 2631-1), the filter's state
    /// appended to the car's: exact at every sample.
    #[arg(long)]
    pub comfort: bool,
    /// Also the static equilibrium under gravity (g = 9.81 m/s²): per wheel the static tyre
    /// load F_s1… (N) and the static strut deflection delta_s1… (m, compression negative),
    /// measured from the unloaded springs.
    #[arg(long = "static")]
    pub statics: bool,
}

/// `suspopt road`.
#[derive(Debug, Args)]
pub struct RoadCommandArgs {
    /// ISO 8608 class A–H (default C unless --gd0 is given).
    #[arg(long, value_name = "A-H", conflicts_with = "gd0", allow_hyphen_values = true, value_parser = values::class)]
    pub class: Option<RoadClass>,
    /// G_d(n0) in m³ instead of a class, e.g. 256e-6.
    #[arg(long, value_name = "m^3", allow_hyphen_values = true, value_parser = values::gd0)]
    pub gd0: Option<f64>,
    #[command(flatten)]
    /// Waviness, band and coherence.
    pub spectrum: SpectrumArgs,
    /// Length of the profile, m (at least the spacing).
    #[arg(long, value_name = "m", default_value = "1000", allow_hyphen_values = true, value_parser = values::length)]
    pub length: f64,
    /// Distance between points, m (at most 1/(2 NMAX)).
    #[arg(long, value_name = "m", default_value = "0.05", allow_hyphen_values = true, value_parser = values::spacing)]
    pub spacing: f64,
    /// Seed of the phases, 0 to 2^53 - 1.
    #[arg(long, value_name = "N", default_value = "1", allow_hyphen_values = true, value_parser = values::seed)]
    pub seed: u64,
    /// Sinusoids per decade of spatial frequency, 1 to 100 000.
    #[arg(long, value_name = "N", default_value = "500", allow_hyphen_values = true, value_parser = values::per_decade)]
    pub per_decade: usize,
    #[command(flatten)]
    /// The configuration file (its track width sets the isotropic coherence).
    pub config: ConfigFile,
    /// Output CSV file (`distance,left,right`, m).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

/// `suspopt iri`.
#[derive(Debug, Args)]
pub struct IriArgs {
    /// A profile CSV file (`distance,height` or `distance,left,right`, m, at a uniform
    /// interval of at most 0.25 m) or a random road `iso8608:C` (class A–H or G_d(n0) in m³).
    /// The IRI is at 80 km/h by definition: there is no speed.
    #[arg(long, value_name = "ROAD", allow_hyphen_values = true)]
    pub road: String,
    /// Band of a random road, cycles/m: NMIN,NMAX (default 0.01,10).
    #[arg(long, value_name = "NMIN,NMAX", allow_hyphen_values = true, value_parser = values::band)]
    pub band: Option<(f64, f64)>,
    /// Waviness w of a random road (default 2).
    #[arg(long, value_name = "W", allow_hyphen_values = true, value_parser = values::waviness)]
    pub waviness: Option<f64>,
    /// Output format (`csv`: track,IRI).
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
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
    #[arg(long, value_name = "Hz", default_value = "0.1", allow_hyphen_values = true, value_parser = values::frequency)]
    pub fmin: f64,
    /// Highest frequency, Hz (at most 100 000).
    #[arg(long, value_name = "Hz", default_value = "100", allow_hyphen_values = true, value_parser = values::frequency)]
    pub fmax: f64,
    /// Frequencies, evenly spaced in log f, 2 to 100 000.
    #[arg(long, value_name = "N", default_value = "301", allow_hyphen_values = true, value_parser = values::points)]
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
    /// Output format (`csv` prints mode,natural_hz,damped_hz,damping_ratio).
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
