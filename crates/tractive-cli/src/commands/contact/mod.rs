//! `tractive contact`: wheel–rail contact tools — one wheelset state patch by patch, the
//! wheelset's geometry functions over its lateral displacement, and creep-force curves.

mod creep;
mod geometry;
mod options;
mod patch_plot;
mod point;

use clap::Subcommand;

use crate::atomic::ResultDir;
use crate::error::CliError;
use crate::plot::FigureSpec;
use crate::table::SignalTable;
use std::path::Path;

/// Write each `(file name, table)` of `csv_files` into `out`, and into `out/plots` the figures
/// of `specs` that each table of `plot_tables` feeds; all of it appears at once, or nothing.
fn write_results(
    out: &Path,
    csv_files: &[(&str, &SignalTable)],
    plot_tables: &[&SignalTable],
    specs: &'static [FigureSpec],
    label: &str,
) -> Result<(), CliError> {
    let result_dir = ResultDir::create(out)?;
    for (name, table) in csv_files {
        table
            .write_csv(&result_dir.path().join(name))
            .map_err(|e| CliError::Failure(e.to_string()))?;
    }
    let plots = result_dir.path().join("plots");
    for table in plot_tables {
        crate::plot::write_figure_set(specs, &[(label, table)], &plots)
            .map_err(|e| CliError::Failure(format!("plots: {e}")))?;
    }
    result_dir.commit()
}

/// The contact subcommands.
#[derive(Subcommand, Debug)]
pub enum ContactCommand {
    /// Every contact patch of one wheelset state: position on the wheel and rail profiles,
    /// contact angle, rolling radius, Hertz ellipse, normal force, creepages and creep forces.
    ///
    /// Axes: track x forward, y to the left, z up (origin on the track centre line in the
    /// top-of-rail plane). Contact frame: n the rail's surface normal into the wheel, x the
    /// wheel's rolling direction, y = n × x. Creepages are the wheel's slip velocity relative
    /// to the rail over V_ref = √(((V + ωr)/2)² + v_reg²): ξ = w·x/V_ref, η = w·y/V_ref,
    /// φ = ω·n/V_ref (1/m); forces are those of the rail on the wheel (they oppose the slip).
    /// JSON fields carry their SI unit in the name (m, N, Pa, rad, N·m); the table shows mm,
    /// kN, MPa. Non-Hertzian patches are reported with status non-hertzian and no forces.
    #[command(allow_negative_numbers = true, after_long_help = point::FIELDS)]
    Point(Box<point::PointArgs>),
    /// Rigid-contact geometry over the lateral displacement y and the equivalent conicity,
    /// written to DIR/geometry.csv, DIR/conicity.csv, DIR/profiles.csv and DIR/plots/.
    ///
    /// geometry.csv (SI, `name [unit]` headers), one row per y (zero yaw, both wheels just
    /// touching): y, axle height z and roll of the wheelset; per wheel the rolling radius
    /// r_left/r_right, contact angle, wheel and rail profile y of the active (deepest) contact
    /// and its track y; delta_r = r_left − r_right, contact_angle_diff = δ_left − δ_right;
    /// second_gap_* the gap of the wheel's next contact point (NaN if none) and two_point_*
    /// = 1 when that gap is below --two-point-gap-mm. conicity.csv: amplitude, equivalent
    /// conicity tan γe by EN 15302 harmonic linearisation of Δr(y), and the kinematic (Klingel)
    /// wavelength (NaN where the conicity is not positive). profiles.csv: the left wheel of the
    /// centred wheelset and the left rail in track axes, and the contact point loci on both
    /// (NaN-padded columns).
    #[command(allow_negative_numbers = true)]
    Geometry(Box<geometry::GeometryArgs>),
    /// Creep force against creepage for several creep-force laws, written to DIR/creep.csv
    /// with plots in DIR/plots/.
    ///
    /// The patch is the Hertz ellipse of the left wheel's contact at the given lateral position
    /// (rigid contact, deepest point) carrying N = Q/cos δ. Columns: `xi [-]` or `eta [-]` (the
    /// swept creepage), `slip_velocity [m/s]` (creepage × speed), and per model `F_<model> [N]`,
    /// the creep force of the rail on the wheel opposing the creepage (−F_x or −F_y), and
    /// `f_<model> [-]` = F/N. Model names in columns use `_` for `-`.
    #[command(allow_negative_numbers = true)]
    Creep(Box<creep::CreepArgs>),
}

/// Runs a contact subcommand.
pub fn run(command: &ContactCommand) -> Result<(), CliError> {
    match command {
        ContactCommand::Point(args) => point::run(args),
        ContactCommand::Geometry(args) => geometry::run(args),
        ContactCommand::Creep(args) => creep::run(args),
    }
}
