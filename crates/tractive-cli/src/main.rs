//! `tractive`: run scenarios of an electric locomotive's start-up, compare runs, inspect models.

mod atomic;
mod commands;
mod error;
mod interrupt;
mod plot;
mod progress;
mod stdout;
mod table;

use clap::{Parser, Subcommand};
use error::CliError;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Electromechanical simulation of an electric rail vehicle pulling its train.
#[derive(Parser, Debug)]
#[command(name = "tractive", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run a scenario (the embedded EU07 default when no file is given) and write its results.
    Run {
        /// Scenario file (TOML); keys left out take the default values.
        scenario: Option<PathBuf>,
        /// Directory for the results (created if needed).
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Override a scenario value, e.g. --set train.mass_t=300 (repeatable).
        #[arg(long = "set", value_name = "PATH=VALUE")]
        overrides: Vec<String>,
        /// No progress bar and no summary on the terminal.
        #[arg(long)]
        quiet: bool,
    },
    /// Scenario files.
    Scenario {
        #[command(subcommand)]
        action: ScenarioAction,
    },
    /// List every recorded signal with its unit and meaning.
    Signals,
    /// Overlay two (or more) runs on the same plots.
    Compare {
        /// Result directories of earlier runs (each with a timeseries.csv).
        #[arg(required = true, num_args = 2..)]
        runs: Vec<PathBuf>,
        /// Directory for the comparison plots.
        #[arg(long, default_value = "compare")]
        out: PathBuf,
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
enum ScenarioAction {
    /// Print the default scenario as a commented TOML file to start from.
    Default,
}

#[derive(Subcommand, Debug)]
enum MotorAction {
    /// Derive the magnetisation k(I) from a motor's mechanical characteristic at full field.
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
            quiet,
        } => commands::run::run(scenario.as_deref(), &out, &overrides, quiet),
        Command::Scenario {
            action: ScenarioAction::Default,
        } => {
            stdout::out!("{}", tractive::scenario::DEFAULT_SCENARIO_TOML)
        }
        Command::Signals => commands::signals::print(),
        Command::Compare { runs, out } => commands::compare::compare(&runs, &out),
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
