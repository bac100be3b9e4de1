//! `tractive contact geometry`: the wheelset's rigid-contact geometry functions over its
//! lateral displacement (contact points, Δr, contact angles, roll) and the equivalent conicity
//! against amplitude (EN 15302 harmonic linearisation), as CSV files and plots.

use std::path::{Path, PathBuf};

use clap::Args;
use tractive::contact::geometry::{
    ContactGeometry, ContactTable, GeometryError, WheelContacts, WheelsetPose,
};

use super::options::{finite, positive, ProfileArgs, Profiles};
use crate::error::CliError;
use crate::stdout::outln;
use crate::table::SignalTable;

/// Options of `tractive contact geometry`.
#[derive(Args, Debug)]
pub struct GeometryArgs {
    /// Smallest lateral displacement of the wheelset, mm (positive to the left).
    #[arg(long, value_name = "MM", default_value_t = -10.0, value_parser = finite)]
    pub y_min_mm: f64,
    /// Largest lateral displacement, mm.
    #[arg(long, value_name = "MM", default_value_t = 10.0, value_parser = finite)]
    pub y_max_mm: f64,
    /// Step of the lateral displacement, mm.
    #[arg(long, value_name = "MM", default_value_t = 0.1, value_parser = positive)]
    pub step_mm: f64,
    /// Amplitudes ŷ of the equivalent conicity, mm, comma-separated; each within the y range
    /// on both sides.
    #[arg(long, value_name = "MM,...", value_delimiter = ',', default_value = "1,2,3,4,5,6", value_parser = positive)]
    pub amplitudes_mm: Vec<f64>,
    /// A second contact point of a wheel whose gap is below this is flagged as two-point
    /// contact, mm (about the elastic approach under a wheel load) \[est\].
    #[arg(long, value_name = "MM", default_value_t = 0.1, value_parser = positive)]
    pub two_point_gap_mm: f64,
    #[command(flatten)]
    pub profiles: ProfileArgs,
    /// Output directory (geometry.csv, conicity.csv, profiles.csv and plots/).
    #[arg(long, value_name = "DIR", default_value = "contact_geometry")]
    pub out: PathBuf,
}

/// Most grid points of the lateral sweep.
const MAX_GRID_POINTS: f64 = 100_000.0;
/// Most amplitudes of the equivalent conicity.
const MAX_AMPLITUDES: usize = 1000;
/// Points along each profile curve in the profile figure.
const PROFILE_POINTS: usize = 600;

impl GeometryArgs {
    fn check(&self) -> Result<(), CliError> {
        if self.y_min_mm >= 0.0 || self.y_max_mm <= 0.0 {
            return Err(CliError::Input(format!(
                "--y-min-mm {} and --y-max-mm {} must enclose the centred position 0",
                self.y_min_mm, self.y_max_mm
            )));
        }
        let count = (self.y_max_mm - self.y_min_mm) / self.step_mm;
        if !(2.0..=MAX_GRID_POINTS).contains(&count) {
            return Err(CliError::Input(format!(
                "--step-mm {} gives {count:.0} steps over the y range; 2 to {MAX_GRID_POINTS} are allowed",
                self.step_mm
            )));
        }
        if self.amplitudes_mm.len() > MAX_AMPLITUDES {
            return Err(CliError::Input(format!(
                "--amplitudes-mm: {} amplitudes given; at most {MAX_AMPLITUDES} are allowed",
                self.amplitudes_mm.len()
            )));
        }
        if let Some(a) = self
            .amplitudes_mm
            .iter()
            .find(|&&a| a > self.y_max_mm || -a < self.y_min_mm)
        {
            return Err(CliError::Input(format!(
                "--amplitudes-mm {a}: outside the y range {} … {} mm",
                self.y_min_mm, self.y_max_mm
            )));
        }
        Ok(())
    }
}

/// Maps a contact-table failure to the option that caused it.
fn table_failure(e: GeometryError) -> CliError {
    match e {
        GeometryError::NoEquilibrium { lateral } => CliError::Input(format!(
            "--y-min-mm/--y-max-mm: no rigid contact position at y = {:.3} mm: the solver found no \
             height and roll at which both wheels touch their rails (the profiles do not meet there)",
            lateral * 1e3
        )),
        GeometryError::WheelOffRail { .. } | GeometryError::RollNotBracketed { .. } => {
            CliError::Input(format!("--y-min-mm/--y-max-mm: {e}"))
        }
        other => CliError::Input(other.to_string()),
    }
}

/// Gap of the second-closest contact point of a wheel (m), NaN if it has only one.
fn second_gap(wheel: &WheelContacts) -> f64 {
    let mut gaps: Vec<f64> = wheel.iter().map(|p| -p.penetration).collect();
    gaps.sort_by(f64::total_cmp);
    gaps.get(1).copied().unwrap_or(f64::NAN)
}

fn named(columns: Vec<(&str, &str, Vec<f64>)>) -> SignalTable {
    let mut table = SignalTable {
        names: Vec::new(),
        units: Vec::new(),
        columns: Vec::new(),
    };
    for (name, unit, values) in columns {
        table.names.push(name.to_string());
        table.units.push(unit.to_string());
        table.columns.push(values);
    }
    table
}

/// geometry.csv: one row per lateral displacement.
fn geometry_table(table: &ContactTable, two_point_gap: f64) -> SignalTable {
    let s = table.samples();
    let c = table.contacts();
    let col = |f: &dyn Fn(usize) -> f64| (0..s.len()).map(f).collect::<Vec<f64>>();
    let gap_left = col(&|i| second_gap(&c[i].left));
    let gap_right = col(&|i| second_gap(&c[i].right));
    let flag = |gaps: &[f64]| {
        gaps.iter()
            .map(|&g| if g <= two_point_gap { 1.0 } else { 0.0 })
            .collect::<Vec<f64>>()
    };
    named(vec![
        ("y", "m", col(&|i| s[i].lateral)),
        ("z", "m", col(&|i| s[i].vertical)),
        ("roll", "rad", col(&|i| s[i].roll)),
        ("r_left", "m", col(&|i| s[i].rolling_radius[0])),
        ("r_right", "m", col(&|i| s[i].rolling_radius[1])),
        ("delta_r", "m", col(&|i| s[i].rolling_radius_difference())),
        ("contact_angle_left", "rad", col(&|i| s[i].contact_angle[0])),
        (
            "contact_angle_right",
            "rad",
            col(&|i| s[i].contact_angle[1]),
        ),
        (
            "contact_angle_diff",
            "rad",
            col(&|i| s[i].contact_angle_difference()),
        ),
        ("wheel_y_left", "m", col(&|i| s[i].wheel_y[0])),
        ("rail_y_left", "m", col(&|i| s[i].rail_y[0])),
        ("wheel_y_right", "m", col(&|i| s[i].wheel_y[1])),
        ("rail_y_right", "m", col(&|i| s[i].rail_y[1])),
        ("contact_y_left", "m", col(&|i| s[i].contact_y[0])),
        ("contact_y_right", "m", col(&|i| s[i].contact_y[1])),
        ("second_gap_left", "m", gap_left.clone()),
        ("second_gap_right", "m", gap_right.clone()),
        ("two_point_left", "-", flag(&gap_left)),
        ("two_point_right", "-", flag(&gap_right)),
    ])
}

/// conicity.csv: equivalent conicity and kinematic wavelength per amplitude.
fn conicity_table(table: &ContactTable, amplitudes: &[f64]) -> Result<SignalTable, CliError> {
    let mut conicity = Vec::new();
    let mut wavelength = Vec::new();
    for &a in amplitudes {
        conicity.push(
            table
                .equivalent_conicity(a)
                .map_err(|e| CliError::Input(format!("--amplitudes-mm {}: {e}", a * 1e3)))?,
        );
        // Only defined for a positive conicity; NaN otherwise (documented in --help).
        wavelength.push(table.kinematic_wavelength(a).unwrap_or(f64::NAN));
    }
    Ok(named(vec![
        ("amplitude", "m", amplitudes.to_vec()),
        ("conicity", "-", conicity),
        ("wavelength", "m", wavelength),
    ]))
}

/// profiles.csv: left wheel (centred wheelset) and left rail in track axes, and the contact
/// point loci of the sweep on both; columns padded with NaN to equal length.
fn profile_table(
    geometry: &ContactGeometry<'_>,
    profiles: &Profiles,
    centred: &WheelsetPose,
    table: &ContactTable,
    two_point_gap: f64,
) -> SignalTable {
    let (sr, cr) = centred.roll.sin_cos();
    let r0 = geometry.nominal_radius();
    let e0 = geometry.half_tape_distance();
    // Left wheel surface point of profile y `s`: C + (e₀ + s)·axle − (r₀ + z_w(s))·up.
    let wheel_point = |s: f64| {
        let along = e0 + s;
        let radius = r0 + profiles.wheel.value(s);
        (
            centred.lateral + along * cr - radius * sr,
            r0 + centred.vertical + along * sr - radius * cr,
        )
    };
    let placement = geometry.placement();
    let rail_point = |u: f64| placement.to_track(u, profiles.rail.value(u));
    let sweep = |(lo, hi): (f64, f64), f: &dyn Fn(f64) -> (f64, f64)| {
        (0..PROFILE_POINTS)
            .map(|i| f(lo + (hi - lo) * i as f64 / (PROFILE_POINTS - 1) as f64))
            .unzip::<f64, f64, Vec<f64>, Vec<f64>>()
    };
    let (wheel_y, wheel_z) = sweep(profiles.wheel.y_range(), &wheel_point);
    let (rail_y, rail_z) = sweep(profiles.rail.y_range(), &rail_point);
    let mut locus = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    for contacts in table.contacts() {
        let nearest = contacts
            .left
            .iter()
            .map(|p| -p.penetration)
            .fold(f64::INFINITY, f64::min);
        for p in contacts
            .left
            .iter()
            .filter(|p| -p.penetration <= nearest + two_point_gap)
        {
            let (wy, wz) = wheel_point(p.wheel_y);
            let (ry, rz) = rail_point(p.rail_y);
            for (column, v) in locus.iter_mut().zip([wy, wz, ry, rz]) {
                column.push(v);
            }
        }
    }
    let [lwy, lwz, lry, lrz] = locus;
    let mut table = named(vec![
        ("wheel_track_y", "m", wheel_y),
        ("wheel_track_z", "m", wheel_z),
        ("rail_track_y", "m", rail_y),
        ("rail_track_z", "m", rail_z),
        ("locus_wheel_y", "m", lwy),
        ("locus_wheel_z", "m", lwz),
        ("locus_rail_y", "m", lry),
        ("locus_rail_z", "m", lrz),
    ]);
    let rows = table.columns.iter().map(Vec::len).max().unwrap_or(0);
    for column in &mut table.columns {
        column.resize(rows, f64::NAN);
    }
    table
}

/// Runs `tractive contact geometry`.
pub fn run(args: &GeometryArgs) -> Result<(), CliError> {
    args.check()?;
    let profiles = args.profiles.load()?;
    let geometry = profiles.geometry()?;
    let table = ContactTable::from_geometry(
        &geometry,
        args.y_min_mm * 1e-3,
        args.y_max_mm * 1e-3,
        args.step_mm * 1e-3,
    )
    .map_err(table_failure)?;
    let two_point_gap = args.two_point_gap_mm * 1e-3;
    let amplitudes: Vec<f64> = args.amplitudes_mm.iter().map(|a| a * 1e-3).collect();
    let conicity = conicity_table(&table, &amplitudes)?;
    let (centred, _) = geometry
        .rigid_contact(0.0, 0.0, None)
        .map_err(table_failure)?;
    let geometry_csv = geometry_table(&table, two_point_gap);
    let profile_csv = profile_table(&geometry, &profiles, &centred, &table, two_point_gap);

    super::write_results(
        &args.out,
        &[
            ("geometry.csv", &geometry_csv),
            ("conicity.csv", &conicity),
            ("profiles.csv", &profile_csv),
        ],
        &[&geometry_csv, &conicity, &profile_csv],
        crate::plot::CONTACT_GEOMETRY_FIGURES,
        "geometry",
    )?;
    print_summary(&geometry_csv, &conicity, &args.out)
}

fn print_summary(
    geometry: &SignalTable,
    conicity: &SignalTable,
    out: &Path,
) -> Result<(), CliError> {
    let get = |t: &SignalTable, name: &str| t.column(name).unwrap_or_default().to_vec();
    let y = get(geometry, "y");
    let two_point = |side: &str| {
        let flags = get(geometry, &format!("two_point_{side}"));
        let hits: Vec<f64> = y
            .iter()
            .zip(&flags)
            .filter(|(_, &f)| f > 0.5)
            .map(|(y, _)| y * 1e3)
            .collect();
        match (hits.first(), hits.last()) {
            (Some(a), Some(b)) => format!("{} points between {a:.2} and {b:.2} mm", hits.len()),
            _ => "none".to_string(),
        }
    };
    outln!(
        "two-point contact: left wheel {}, right wheel {}",
        two_point("left"),
        two_point("right")
    )?;
    for (a, g) in get(conicity, "amplitude")
        .iter()
        .zip(get(conicity, "conicity"))
    {
        outln!("  equivalent conicity at ŷ = {:.2} mm: {g:.4}", a * 1e3)?;
    }
    outln!(
        "geometry.csv, conicity.csv, profiles.csv and plots in {}",
        out.display()
    )
}
