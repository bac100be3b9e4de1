//! `tractive`: run scenarios of an electric locomotive's start-up, compare runs, inspect models.

mod atomic;
mod commands;
mod csv_rows;
mod error;
mod interrupt;
mod measured_csv;
#[cfg(feature = "parquet")]
mod parquet_rows;
mod plot;
mod progress;
mod report;
mod stdout;
mod table;

use clap::{Parser, Subcommand};
use error::CliError;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// What each exit code means, for `--help`.
const EXIT_CODES: &str = "\
Exit codes:
  0  success (also when the reader of standard output stops early, as `| head` does)
  1  a run or I/O failure: the run failed its own checks (an energy balance that does not
     close; a wheelset pressed past its flange, the solver failing or simulation.max_steps
     used up, each of which stops the run there): its results so far are written, `problems`
     in summary.json says why. Or a result or standard output could not be written (an --out
     that cannot be created or written included); a previous result in --out is then left as
     it was
  2  bad input: an option, a scenario value or an input file (missing, unreadable or
     malformed) is unusable, or the multibody vehicle cannot stand at rest; nothing is run
     and nothing is written
  130, 143  stopped by SIGINT (Ctrl-C) or SIGTERM; no partial result is left behind (a
     sweep keeps the journal of its finished cases for --resume)";

/// Electromechanical simulation of an electric rail vehicle pulling its train.
#[derive(Parser, Debug)]
#[command(name = "tractive", version, about, after_help = EXIT_CODES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run a scenario (the embedded EU07 default when no file is given) and write its results.
    #[command(after_help = EXIT_CODES)]
    Run {
        /// Scenario file (TOML); keys left out take the default values.
        scenario: Option<PathBuf>,
        /// Directory for the results (created if needed).
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Override a scenario value, e.g. --set train.mass_t=300 (repeatable).
        ///
        /// PATH is a dotted scenario path, as in the file `tractive scenario default` prints
        /// (control.automatic.min_dwell_s). VALUE is read as TOML: a number (300, 2.5, 1e-3),
        /// true or false, an array ([0.5, 0.4]), an inline table ({ t_s = 1, position = 2 }) or
        /// a quoted string. Where the scenario holds text (name, adhesion.rail, control.mode)
        /// VALUE is that text, quotes optional: --set name=2024. Elsewhere, text that is not
        /// TOML is taken as text, and a number beyond ±1.8e308 is refused. Quote the whole
        /// argument for the shell when it holds spaces or brackets: --set 'name=EU07, 300 t'.
        #[arg(long = "set", value_name = "PATH=VALUE")]
        overrides: Vec<String>,
        /// File format of the time series: timeseries.csv, timeseries.parquet (the unit and
        /// meaning of each signal in its column's metadata; builds with `--features parquet`)
        /// or both.
        #[arg(long, value_enum, default_value = "csv")]
        format: commands::run::Format,
        /// No progress bar and no summary on the terminal.
        #[arg(long)]
        quiet: bool,
    },
    /// Run every case of a study (a scenario with values varied) and write the results table.
    #[command(
        after_help = EXIT_CODES,
        args_conflicts_with_subcommands = true,
        subcommand_negates_reqs = true
    )]
    Sweep {
        #[command(subcommand)]
        action: Option<SweepAction>,
        /// Study file (TOML): the base scenario, overrides for every case, what varies.
        #[arg(required = true)]
        study: Option<PathBuf>,
        /// Directory for the results (created if needed).
        #[arg(long, default_value = "sweep")]
        out: PathBuf,
        /// Worker threads; 0 uses every core.
        #[arg(long, default_value_t = 0)]
        jobs: usize,
        /// Run only share I of N of the cases (for a batch system's array job): the cases
        /// numbered I, I + N, I + 2N, …; `tractive sweep merge` joins the shares' results.
        #[arg(long, value_name = "I/N")]
        shard: Option<String>,
        /// Take the cases an earlier (interrupted) sweep into the same --out finished from its
        /// journal (--out/.sweep-journal/, by a hash of each case's resolved scenario) and run
        /// only the others.
        #[arg(long)]
        resume: bool,
        /// No progress bar and no table on the terminal.
        #[arg(long)]
        quiet: bool,
    },
    /// Minimise or maximise one summary metric over one to three scenario values, subject to
    /// constraints on other metrics; write the optimum and the path of the search.
    #[command(after_help = EXIT_CODES)]
    Optimise {
        /// Study file (TOML): base scenario, `set`, `[objective]`, `[[parameter]]`,
        /// `[[constraint]]`, `[search]` (see the README).
        study: PathBuf,
        /// Directory for optimum.json, search.csv and the optimum's scenario.toml.
        #[arg(long, default_value = "optimum")]
        out: PathBuf,
        /// No search table and no optimum on the terminal.
        #[arg(long)]
        quiet: bool,
    },
    /// Write one self-contained HTML page (readable offline) of a run or a study directory:
    /// the summary, every figure inline, the resolved scenario, and the events or the study
    /// table.
    #[command(after_help = EXIT_CODES)]
    Report {
        /// A run directory (`tractive run --out DIR`) or a study directory (`tractive sweep
        /// --out DIR`).
        dir: PathBuf,
        /// The HTML file to write [default: DIR/report.html].
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
    },
    /// Fit scenario values to a measured record by least squares (Levenberg–Marquardt); write
    /// the fitted values with standard errors and correlations, the residuals and the
    /// calibrated scenario.
    ///
    /// Residuals are simulated minus measured at the measured times (no time shift), each
    /// signal divided by the RMS of its measured samples.
    #[command(after_help = EXIT_CODES)]
    Calibrate {
        /// Study file (TOML): base scenario, `set`, `[[parameter]]` (path, bounds, start),
        /// `map`, `time_column`, `[fit]` (see the README).
        study: PathBuf,
        /// Measured record (CSV with a header row): a time column and the columns the maps name.
        #[arg(long)]
        measured: PathBuf,
        /// Pair a simulated signal with a measured column, e.g. --map I_t=current_A
        /// (repeatable); replaces the study file's `map`.
        #[arg(long = "map", value_name = "SIM=MEASURED",
              value_parser = commands::measured::parse_mapping)]
        maps: Vec<commands::measured::Mapping>,
        /// Time column of the measured record, in seconds [default: the study's
        /// `time_column`, else t_s].
        #[arg(long)]
        time_column: Option<String>,
        /// Directory for calibration.json, residuals.csv and calibrated.toml.
        #[arg(long, default_value = "calibration")]
        out: PathBuf,
        /// No table on the terminal.
        #[arg(long)]
        quiet: bool,
    },
    /// Scenario files.
    Scenario {
        #[command(subcommand)]
        action: ScenarioAction,
    },
    /// List every recorded signal with its unit and meaning.
    Signals {
        /// Scenario file (TOML); without it, the default scenario. The signals depend on the
        /// vehicle: `--set vehicle.model=multibody` lists the multibody vehicle's.
        scenario: Option<PathBuf>,
        /// Override a scenario value, as for `tractive run` (repeatable).
        #[arg(long = "set", value_name = "PATH=VALUE")]
        overrides: Vec<String>,
    },
    /// Overlay two (or more) runs on the same plots, or one run and a measured record.
    ///
    /// With --measured, the record is shifted in time onto the run and each --map pair gets
    /// its RMS error, largest error and normalised RMS (RMS over the measured range), printed
    /// and written to comparison.json beside the overlaid plots.
    #[command(after_help = EXIT_CODES)]
    Compare {
        /// Result directories of earlier runs (each with a timeseries.csv): two or more, or
        /// one with --measured.
        #[arg(required = true, num_args = 1..)]
        runs: Vec<PathBuf>,
        /// Directory for the comparison plots (and comparison.json).
        #[arg(long, default_value = "compare")]
        out: PathBuf,
        /// Measured record (CSV with a header row): a time column and the columns --map names.
        #[arg(long)]
        measured: Option<PathBuf>,
        /// Pair a simulated signal with a measured column, e.g. --map I_t=current_A
        /// (repeatable; the first pair sets the automatic shift).
        #[arg(long = "map", value_name = "SIM=MEASURED", requires = "measured",
              value_parser = commands::measured::parse_mapping)]
        maps: Vec<commands::measured::Mapping>,
        /// Time column of the measured record, in seconds.
        #[arg(long, default_value = "t_s", requires = "measured")]
        time_column: String,
        /// Seconds subtracted from the measured times, or `auto`: the shift within ±25 % of
        /// the overlap that best correlates the first --map pair (sub-sample by a parabola).
        #[arg(long, default_value = "auto", requires = "measured",
              value_parser = commands::measured::parse_shift, allow_negative_numbers = true)]
        shift: commands::measured::Shift,
    },
    /// Traction-motor tools.
    Motor {
        #[command(subcommand)]
        action: MotorAction,
    },
    /// Wheel–rail contact tools: contact patches, wheelset geometry, creep curves.
    Contact {
        #[command(subcommand)]
        action: commands::contact::ContactCommand,
    },
}

#[derive(Subcommand, Debug)]
enum SweepAction {
    /// Join the results of a study's shares (`tractive sweep STUDY --shard I/N`, each in its own
    /// directory) into the results one run of the whole study writes.
    #[command(after_help = EXIT_CODES)]
    Merge {
        /// The shares' result directories, each with its study.csv, study.toml and cases/.
        #[arg(required = true, num_args = 1..)]
        dirs: Vec<PathBuf>,
        /// Directory for the joined results (created if needed).
        #[arg(long, default_value = "sweep")]
        out: PathBuf,
        /// No table on the terminal.
        #[arg(long)]
        quiet: bool,
    },
}

#[derive(Subcommand, Debug)]
enum ScenarioAction {
    /// Print the default scenario as a commented TOML file to start from.
    Default,
}

#[derive(Subcommand, Debug)]
enum MotorAction {
    /// Derive the magnetisation k(I) from a motor's mechanical characteristic at full field.
    #[command(allow_negative_numbers = true)]
    FitMagnetisation {
        /// CSV with columns current_A, speed_rpm (speed against current at full field).
        characteristic: PathBuf,
        /// Voltage across one motor when the characteristic was taken, V.
        #[arg(long)]
        voltage: f64,
        /// Resistance of one motor's circuit (armature + field + any series resistance), Ω.
        #[arg(long)]
        resistance: f64,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Err(e) = interrupt::install() {
        let _ = writeln!(
            std::io::stderr(),
            "error: cannot handle SIGINT and SIGTERM: {e}"
        );
        return ExitCode::FAILURE;
    }
    let result = match cli.command {
        Command::Run {
            scenario,
            out,
            overrides,
            format,
            quiet,
        } => commands::run::run(scenario.as_deref(), &out, &overrides, format, quiet),
        Command::Sweep {
            action: Some(SweepAction::Merge { dirs, out, quiet }),
            ..
        } => commands::sweep_merge::merge(&dirs, &out, quiet),
        Command::Sweep {
            action: None,
            study,
            out,
            jobs,
            shard,
            resume,
            quiet,
        } => match study {
            Some(study) => {
                commands::sweep::sweep(&study, &out, jobs, shard.as_deref(), resume, quiet)
            }
            None => Err(CliError::Input("sweep: give a study file".into())),
        },
        Command::Optimise { study, out, quiet } => {
            commands::optimise::optimise(&study, &out, quiet)
        }
        Command::Report { dir, out } => commands::report::report(&dir, out.as_deref()),
        Command::Calibrate {
            study,
            measured,
            maps,
            time_column,
            out,
            quiet,
        } => commands::calibrate::calibrate(
            &study,
            &commands::calibrate::Options {
                measured: &measured,
                maps: &maps,
                time_column: time_column.as_deref(),
                out: &out,
                quiet,
            },
        ),
        Command::Scenario {
            action: ScenarioAction::Default,
        } => {
            stdout::out!("{}", tractive::scenario::DEFAULT_SCENARIO_TOML)
        }
        Command::Signals {
            scenario,
            overrides,
        } => commands::signals::print(scenario.as_deref(), &overrides),
        Command::Compare {
            runs,
            out,
            measured,
            maps,
            time_column,
            shift,
        } => match (measured, runs.as_slice()) {
            (Some(measured), [run]) => commands::measured::compare_measured(
                run,
                &measured,
                &maps,
                &time_column,
                shift,
                &out,
            ),
            (Some(_), _) => Err(CliError::Input(format!(
                "--measured compares one run with the record, not {}",
                runs.len()
            ))),
            (None, [_, _, ..]) => commands::compare::compare(&runs, &out),
            (None, _) => Err(CliError::Input(
                "compare needs two runs or more, or one run and --measured FILE".into(),
            )),
        },
        Command::Motor {
            action:
                MotorAction::FitMagnetisation {
                    characteristic,
                    voltage,
                    resistance,
                },
        } => commands::motor::fit_magnetisation(&characteristic, voltage, resistance),
        Command::Contact { action } => commands::contact::run(&action),
    };
    match result.and_then(|()| stdout::flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::StdoutClosed) => ExitCode::SUCCESS,
        Err(e) => {
            // Nothing is left to tell if even standard error cannot be written.
            let _ = writeln!(std::io::stderr(), "error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
