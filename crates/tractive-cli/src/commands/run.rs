//! `tractive run`: run a scenario and write its results.

use crate::atomic::{write_file, write_text, ResultDir};
use crate::csv_rows::CsvRows;
use crate::error::CliError;
use crate::plot::Thinned;
use crate::progress::Progress;
use crate::stdout::outln;
use std::io::{self, Write};
use std::path::Path;
use std::time::Instant;
use tractive::scenario::{name_with_overrides, Scenario, VehicleModel};
use tractive::sim::summary::Summary;
use tractive::sim::{simulate_into, RowSink, Signal, Simulation};
use tractive::track::geometry::TrackGeometry;
use tractive::track::irregularity::csv as irregularity_csv;
use tractive::vehicle::multibody::build::{wheel_rail_profiles, wheelsets_per_bogie};

/// The file formats of the time series (`--format`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// `timeseries.csv`.
    Csv,
    /// `timeseries.parquet`, the unit and meaning of each signal in its column's metadata
    /// (in builds with `--features parquet`).
    Parquet,
    /// Both files.
    Both,
}

#[cfg(feature = "parquet")]
type ParquetSink = crate::parquet_rows::ParquetRows;

/// In a build without Parquet support no Parquet file is ever made.
#[cfg(not(feature = "parquet"))]
type ParquetSink = std::convert::Infallible;

/// Where a run's rows go: streamed to `timeseries.csv` and/or `timeseries.parquet`, and
/// thinned for the plots.
struct RunRows {
    csv: Option<CsvRows>,
    parquet: Option<ParquetSink>,
    plots: Thinned,
}

impl RowSink for RunRows {
    fn columns(&mut self, signals: &[Signal]) -> io::Result<()> {
        if let Some(csv) = &mut self.csv {
            csv.columns(signals)?;
        }
        #[cfg(feature = "parquet")]
        if let Some(parquet) = &mut self.parquet {
            parquet.columns(signals)?;
        }
        self.plots.columns(signals)
    }

    fn row(&mut self, values: &[f64]) -> io::Result<()> {
        if let Some(csv) = &mut self.csv {
            csv.row(values)?;
        }
        #[cfg(feature = "parquet")]
        if let Some(parquet) = &mut self.parquet {
            parquet.row(values)?;
        }
        self.plots.row(values)
    }
}

/// The Parquet file of the time series in `dir`, when `format` asks for one.
#[cfg(feature = "parquet")]
fn parquet_sink(format: Format, dir: &Path) -> Result<Option<ParquetSink>, CliError> {
    match format {
        Format::Csv => Ok(None),
        Format::Parquet | Format::Both => {
            crate::parquet_rows::ParquetRows::create(&dir.join("timeseries.parquet"))
                .map(Some)
                .map_err(|e| CliError::Failure(e.to_string()))
        }
    }
}

/// A build without Parquet support refuses a format that needs it.
#[cfg(not(feature = "parquet"))]
fn check_format(format: Format) -> Result<(), CliError> {
    match format {
        Format::Csv => Ok(()),
        Format::Parquet | Format::Both => Err(CliError::Input(
            "--format parquet|both: this tractive was built without Parquet support; install \
             it with `cargo install --path crates/tractive-cli --features parquet`"
                .into(),
        )),
    }
}

/// Load, run and write: timeseries.csv, summary.json, events.csv, scenario.toml and the plots.
pub fn run(
    scenario_path: Option<&Path>,
    out: &Path,
    overrides: &[String],
    format: Format,
    quiet: bool,
) -> Result<(), CliError> {
    #[cfg(not(feature = "parquet"))]
    check_format(format)?;
    let mut scenario =
        Scenario::load(scenario_path, overrides).map_err(|e| CliError::Input(e.to_string()))?;
    scenario.name = name_with_overrides(&scenario.name, overrides);
    // The irregularities are read or drawn before the run, so that a bad file stops it.
    let geometry = match scenario.track.irregularities {
        Some(_) => Some(
            TrackGeometry::from_scenario(&scenario.track)
                .map_err(|e| CliError::Input(e.to_string()))?,
        ),
        None => None,
    };
    let result_dir = ResultDir::create(out)?;
    let dir = result_dir.path();
    let fail = |what: &str, e: &dyn std::fmt::Display| CliError::Failure(format!("{what}: {e}"));
    let csv = match format {
        Format::Parquet => None,
        Format::Csv | Format::Both => Some(
            CsvRows::create(&dir.join("timeseries.csv"))
                .map_err(|e| CliError::Failure(e.to_string()))?,
        ),
    };
    #[cfg(feature = "parquet")]
    let parquet = parquet_sink(format, dir)?;
    #[cfg(not(feature = "parquet"))]
    let parquet = None;
    let rows = RunRows {
        csv,
        parquet,
        plots: Thinned::new(scenario.simulation.duration_s),
    };
    let mut progress = Progress::new(scenario.simulation.duration_s, quiet);
    let started = Instant::now();
    let result = simulate_into(&scenario, rows, &mut |t| {
        progress.update(t);
        crate::interrupt::checkpoint();
    });
    let sim = result.map_err(|e| {
        progress.finish();
        match e.is_bad_input() {
            true => CliError::Input(e.to_string()),
            false => CliError::Failure(e.to_string()),
        }
    })?;
    let wall = started.elapsed();
    let summary = Summary::of(&scenario.name, scenario.simulation.duration_s, &sim);
    let events = events_csv(&sim);
    let event_count = sim.events.len();
    let RunRows {
        csv,
        parquet,
        plots,
    } = sim.recording;

    if let Some(csv) = csv {
        progress.phase(&format!(
            "writing timeseries.csv ({:.1} MB) to disk",
            csv.bytes() as f64 / 1e6
        ));
        csv.finish().map_err(|e| CliError::Failure(e.to_string()))?;
    }
    #[cfg(feature = "parquet")]
    if let Some(parquet) = parquet {
        progress.phase("writing timeseries.parquet to disk");
        parquet
            .finish()
            .map_err(|e| CliError::Failure(e.to_string()))?;
    }
    #[cfg(not(feature = "parquet"))]
    if let Some(never) = parquet {
        match never {}
    }
    progress.phase("writing summary.json, scenario.toml and events.csv");
    let json = serde_json::to_string_pretty(&summary).map_err(|e| fail("summary.json", &e))?;
    write_text(&dir.join("summary.json"), &(json + "\n"))?;
    write_text(&dir.join("scenario.toml"), &scenario.to_toml())?;
    write_text(&dir.join("events.csv"), &events)?;
    let irregularities = geometry
        .as_ref()
        .and_then(|g| Some((g.irregularities()?, g.rail_centre_distance())));
    if let Some((samples, e)) = irregularities {
        write_file(&dir.join("irregularities.csv"), |w| {
            irregularity_csv::write(samples, e, w)
        })
        .map_err(|e| fail("irregularities.csv", &e))?;
    }
    progress.phase("drawing the plots");
    let label = scenario_label(scenario_path);
    let table = plots.into_table();
    let plots_dir = dir.join("plots");
    let mut figures = crate::plot::write_figures(&[(label.as_str(), &table)], &plots_dir)
        .map_err(|e| fail("plots", &e))?;
    if scenario.vehicle.model == VehicleModel::Multibody {
        let profiles = wheel_rail_profiles().map_err(|e| fail("plots", &e))?;
        let per_bogie = wheelsets_per_bogie(&scenario);
        figures.extend(
            crate::plot::write_contact_positions(&label, &table, &profiles, per_bogie, &plots_dir)
                .map_err(|e| fail("plots", &e))?,
        );
    }
    progress.phase("moving the results into place");
    result_dir.commit()?;
    progress.finish();

    if !quiet {
        print_summary(
            &summary,
            event_count,
            wall.as_secs_f64(),
            out,
            format,
            figures.len(),
        )?;
        if irregularities.is_some() {
            outln!(
                "Track irregularities in {}",
                out.join("irregularities.csv").display()
            )?;
        }
    }
    for warning in &summary.warnings {
        writeln!(io::stderr(), "warning: {warning}").ok();
    }
    if summary.problems.is_empty() {
        Ok(())
    } else {
        Err(CliError::Failure(format!(
            "the run failed its own checks (listed under `problems` in summary.json):\n  {}",
            summary.problems.join("\n  ")
        )))
    }
}

/// A label for plots: the scenario file's stem, or "default".
fn scenario_label(path: Option<&Path>) -> String {
    path.and_then(|p| p.file_stem()).map_or_else(
        || "default".to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
}

fn events_csv<S>(sim: &Simulation<S>) -> String {
    let mut text = String::from("t [s],event,position [-],field_step [-],I_t [A]\n");
    for e in &sim.events {
        text.push_str(&format!(
            "{},{},{},{},{}\n",
            e.t,
            e.kind.as_str(),
            e.controller.position,
            e.controller.field_step,
            e.current
        ));
    }
    text
}

/// The traction figures of a vehicle with motors (`top` the speed they allow, km/h).
fn print_traction(s: &Summary, top: f64) -> Result<(), CliError> {
    let opt = |v: Option<f64>| v.map_or("not reached".to_string(), |t| format!("{t:.1} s"));
    outln!("  peak main current       {:8.1} A", s.peak_main_current_a)?;
    outln!(
        "  peak tractive effort    {:8.1} kN",
        s.peak_tractive_effort_kn
    )?;
    outln!("  rms main current        {:8.1} A", s.rms_main_current_a)?;
    outln!(
        "  to 40 / 60 / 80 / 100 km/h  {} / {} / {} / {}",
        opt(s.time_to_40_kmh_s),
        opt(s.time_to_60_kmh_s),
        opt(s.time_to_80_kmh_s),
        opt(s.time_to_100_kmh_s)
    )?;
    let kmh = |v: Option<f64>| {
        v.map_or("none below 400 km/h".to_string(), |v| {
            format!("{v:.1} km/h")
        })
    };
    outln!(
        "  balancing speed         {} (last notch, ruling gradient); motors allow {top:.1} km/h",
        kmh(s.balancing_speed_kmh)
    )?;
    outln!(
        "  after {:.0} s             {:.1} km/h, {:.0} m",
        s.end_time_s,
        s.final_speed_kmh,
        s.final_distance_m
    )?;
    outln!(
        "  energy from the line    {:8.2} MJ ({:.2} MJ in starting resistors)",
        s.energy_from_line_mj,
        s.energy_in_starting_resistors_mj
    )?;
    if let Some(per_km) = s.energy_per_km_kwh {
        outln!(
            "  energy per km           {per_km:8.2} kWh/km ({:.1} Wh per tonne-km)",
            s.energy_per_tonne_km_wh.unwrap_or(f64::NAN)
        )?;
    }
    Ok(())
}

/// The figures of a vehicle without motors held at its speed: distance, the work that holds
/// it, the flange-climb margin.
fn print_held(s: &Summary) -> Result<(), CliError> {
    outln!(
        "  held at                 {:8.1} km/h for {:.0} s, {:.0} m",
        s.final_speed_kmh,
        s.end_time_s,
        s.final_distance_m
    )?;
    outln!(
        "  work holding the speed  {:8.3} MJ",
        s.energy_balance.holding_mj
    )?;
    if let Some(per_km) = s.energy_per_km_kwh {
        outln!("  per km                  {per_km:8.3} kWh/km")?;
    }
    match s.peak_flange_climb_ratio > 0.0 {
        true => print_flange_climb(s),
        false => outln!("  flange contact          none"),
    }
}

/// The largest Y/Q of a wheel on its flange over Nadal's limit.
fn print_flange_climb(s: &Summary) -> Result<(), CliError> {
    outln!(
        "  peak Y/Q over Nadal     {:8.3} (its flange may climb above 1)",
        s.peak_flange_climb_ratio
    )
}

fn print_summary(
    s: &Summary,
    events: usize,
    wall_s: f64,
    out: &Path,
    format: Format,
    figures: usize,
) -> Result<(), CliError> {
    let series = match format {
        Format::Csv => "timeseries.csv",
        Format::Parquet => "timeseries.parquet",
        Format::Both => "timeseries.csv, timeseries.parquet",
    };
    outln!("{}", s.scenario)?;
    match s.top_speed_kmh {
        Some(top) => print_traction(s, top)?,
        None => print_held(s)?,
    }
    if s.top_speed_kmh.is_some() && s.peak_flange_climb_ratio > 0.0 {
        print_flange_climb(s)?;
    }
    outln!(
        "  peak wheel creepage     {:8.4} ({:.1} s above {})",
        s.peak_wheel_creepage,
        s.slip_time_s,
        s.slip_creepage
    )?;
    if s.overload_trips > 0 {
        outln!(
            "  OVERLOAD RELAY TRIPPED at {:.2} s: the controller dropped to off",
            s.first_overload_trip_s.unwrap_or(0.0)
        )?;
    }
    outln!(
        "  solver: {} steps ({} rejected), {events} events (events.csv), {:.1} ms wall time",
        s.solver.steps,
        s.solver.rejected_steps,
        wall_s * 1000.0
    )?;
    if figures == 0 {
        return outln!(
            "Results in {}: summary.json, events.csv, scenario.toml; {series} and plots/ are \
             empty (simulation.signals = \"summary_only\")",
            out.display()
        );
    }
    outln!(
        "Results in {}: {series}, summary.json, events.csv, scenario.toml, {} plot files",
        out.display(),
        figures
    )
}
