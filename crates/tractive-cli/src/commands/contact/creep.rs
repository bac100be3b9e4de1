//! `tractive contact creep`: creep force against creepage for several creep-force laws, on the
//! Hertz patch of the wheel's contact at the given lateral position carrying the wheel load.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use tractive::contact::limits;
use tractive::contact::normal::{HertzEllipse, Material};
use tractive::contact::tangential::choice::FASTSIM_DEFAULT_MU;
use tractive::contact::tangential::exact::ExactTangential;
use tractive::contact::tangential::{ContactPatch, Creepage};

use super::options::{
    finite, positive, within, CreepModel, Law, LawArgs, MaterialArgs, ProfileArgs,
};
use crate::error::CliError;
use crate::stdout::outln;
use crate::table::SignalTable;

/// Which creepage is swept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Direction {
    /// ξ along the rolling direction (η = 0).
    Longitudinal,
    /// η lateral (ξ = 0).
    Lateral,
}

fn points(text: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(n) if (2..=100_000).contains(&n) => Ok(n),
        _ => Err(format!("`{text}` is not a whole number from 2 to 100000")),
    }
}

fn exact_grid(text: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(n) if (4..=MAX_EXACT_GRID).contains(&n) => Ok(n),
        _ => Err(format!(
            "`{text}` is not a whole number from 4 to {MAX_EXACT_GRID}"
        )),
    }
}

fn max_creepage(text: &str) -> Result<f64, String> {
    let v = positive(text)?;
    if v <= 1.0 {
        Ok(v)
    } else {
        Err(format!("must not exceed 1, got {v}"))
    }
}

/// Options of `tractive contact creep`.
#[derive(Args, Debug)]
pub struct CreepArgs {
    /// Creep-force laws to compare, comma-separated. How close each is to the exact solution
    /// (Kalker's complete theory, 20 × 20 grid) is listed with the values (`--help`).
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "polach-dry,polach-wet,kalker,fastsim"
    )]
    pub models: Vec<CreepModel>,
    /// Creepage swept: longitudinal ξ or lateral η.
    #[arg(long, value_enum, default_value = "longitudinal")]
    pub direction: Direction,
    /// Largest creepage of the sweep (from 0), -.
    #[arg(long, value_name = "S", default_value_t = 0.05, value_parser = max_creepage)]
    pub max_creepage: f64,
    /// Number of creepage values from 0 to the maximum (2 to 100000; with fastsim, points times
    /// grid cells at most 100000000).
    #[arg(long, value_name = "N", default_value_t = 200, value_parser = points)]
    pub points: usize,
    /// Vertical wheel load, kN (at most 500); the normal force is Q/cos δ at the contact angle δ.
    #[arg(long, value_name = "KN", default_value_t = 98.0, value_parser = |s: &str| within(s, &limits::WHEEL_LOAD))]
    pub load_kn: f64,
    /// Forward speed, km/h; the slip velocity is creepage × speed (falling friction of Polach).
    #[arg(long, value_name = "KMH", default_value_t = 50.0, value_parser = positive)]
    pub speed_kmh: f64,
    /// Spin creepage held during the sweep, 1/m.
    #[arg(long, value_name = "PER_M", default_value_t = 0.0, value_parser = finite)]
    pub spin_per_m: f64,
    /// Lateral wheelset displacement at which the contact patch is taken (rigid contact,
    /// deepest point of the left wheel), mm.
    #[arg(long, value_name = "MM", default_value_t = 0.0, value_parser = finite)]
    pub y_mm: f64,
    /// Add the exact solution as the reference the laws are judged by: Kalker's complete theory
    /// of steady rolling on the Hertz ellipse (CONTACT's principle), Coulomb friction --mu
    /// (else 0.30), columns F_exact and f_exact. Each creepage point is a full solve of about a
    /// second on the default grid, so use --points 60 or fewer.
    #[arg(long)]
    pub exact: bool,
    /// Elements of the exact solution's grid along each axis of the ellipse (4 to 40; its own
    /// error is about 1 % of the force on 20, half that on 40 at four times the work).
    #[arg(long, value_name = "N", default_value_t = 20, value_parser = exact_grid)]
    pub exact_grid: usize,
    #[command(flatten)]
    pub law: LawArgs,
    #[command(flatten)]
    pub material: MaterialArgs,
    #[command(flatten)]
    pub profiles: ProfileArgs,
    /// Output directory (creep.csv and plots/).
    #[arg(long, value_name = "DIR", default_value = "contact_creep")]
    pub out: PathBuf,
}

/// Most FASTSIM grid cells of one sweep (points × NX × NY): about a second of work. Each of
/// `--points` and `--fastsim-grid` is bounded alone, but their largest values together would
/// take a quarter of an hour.
const MAX_FASTSIM_CELLS: usize = 100_000_000;

/// Largest grid of the exact solution along each axis.
const MAX_EXACT_GRID: usize = 40;

/// Most elements of all exact solves of one sweep (points × N²): 60 points on 20 × 20, a
/// minute or so of work.
const MAX_EXACT_CELLS: usize = 24_000;

/// Kalker's unsaturated line is drawn up to this multiple of the largest μN of the other laws.
const KALKER_PLOT_LIMIT: f64 = 1.25;

/// Runs `tractive contact creep`.
pub fn run(args: &CreepArgs) -> Result<(), CliError> {
    let mut models: Vec<CreepModel> = Vec::new();
    for &m in &args.models {
        if !models.contains(&m) {
            models.push(m);
        }
    }
    if models.is_empty() {
        return Err(CliError::Input("--models: give at least one model".into()));
    }
    let exact_cells = args.points * args.exact_grid * args.exact_grid;
    if args.exact && exact_cells > MAX_EXACT_CELLS {
        let most = MAX_EXACT_CELLS / (args.exact_grid * args.exact_grid);
        return Err(CliError::Input(format!(
            "--exact with --points {} on a {g}×{g} grid: {} exact solves of about {:.0} s each; \
             use --points {most} or fewer, or a coarser --exact-grid",
            args.points,
            args.points,
            (args.exact_grid * args.exact_grid) as f64 / 400.0,
            g = args.exact_grid
        )));
    }
    let (nx, ny) = args.law.fastsim_grid;
    let cells = args.points * nx * ny;
    if models.contains(&CreepModel::Fastsim) && cells > MAX_FASTSIM_CELLS {
        return Err(CliError::Input(format!(
            "--points {} with --fastsim-grid {nx}x{ny}: {cells} FASTSIM cells in the sweep, more \
             than {MAX_FASTSIM_CELLS}; use fewer points or a coarser grid",
            args.points
        )));
    }
    let profiles = args.profiles.load()?;
    let material = args.material.material();
    let laws = models
        .iter()
        .map(|&m| args.law.law(m, material))
        .collect::<Result<Vec<Law>, CliError>>()?;
    let geometry = profiles.geometry()?;
    let (_, contacts) = geometry
        .rigid_contact(args.y_mm * 1e-3, 0.0, None)
        .map_err(|e| {
            CliError::Input(format!(
                "--y-mm {}: {e} (profiles placed by {})",
                args.y_mm,
                args.profiles.placement()
            ))
        })?;
    let point = contacts.left.deepest().ok_or_else(|| {
        CliError::Input(format!(
            "--y-mm {}: the left wheel has no contact",
            args.y_mm
        ))
    })?;
    let normal_force = args.load_kn * 1e3 / point.contact_angle.cos();
    let (curv_a, curv_b) = point.curvatures.relative();
    let ellipse =
        HertzEllipse::from_curvatures(curv_a, curv_b, normal_force, &material).map_err(|e| {
            CliError::Input(format!(
                "the contact at wheel y = {:.3} mm, rail y = {:.3} mm is not usable: {e}",
                point.wheel_y * 1e3,
                point.rail_y * 1e3
            ))
        })?;
    let patch = ContactPatch::from_ellipse(&ellipse, normal_force);
    let speed = args.speed_kmh / 3.6;

    let mut table = sweep(args, &laws, &patch, speed);
    if args.exact {
        add_exact(args, &mut table, &patch, material)?;
    }
    let plot_table = clip_kalker(&table, &laws, normal_force);
    super::write_results(
        &args.out,
        &[("creep.csv", &table)],
        &[&plot_table],
        crate::plot::CREEP_FIGURES,
        "creep",
    )?;
    outln!(
        "patch at wheel y {:.3} mm, rail y {:.3} mm, contact angle {:.4} rad: a = {:.3} mm, b = {:.3} mm, N = {:.3} kN, p_max = {:.0} MPa",
        point.wheel_y * 1e3,
        point.rail_y * 1e3,
        point.contact_angle,
        ellipse.a * 1e3,
        ellipse.b * 1e3,
        normal_force * 1e-3,
        ellipse.max_pressure * 1e-6
    )?;
    for law in &laws {
        let column = table.column(&format!("f_{}", law.model.ident()));
        let (at, peak) = column.map_or((0, f64::NAN), |f| {
            f.iter()
                .enumerate()
                .fold((0, f64::NEG_INFINITY), |best, (i, &v)| {
                    if v > best.1 {
                        (i, v)
                    } else {
                        best
                    }
                })
        });
        let s = table.columns[0][at];
        match law.mu {
            Some(mu) => outln!(
                "  {:15} μ0 {mu:.3}: largest F/N {peak:.4} at creepage {s:.5}",
                law.model.name()
            )?,
            None => outln!(
                "  {:15} linear, no saturation (plot clipped at {KALKER_PLOT_LIMIT}·max μN; creep.csv has every value)",
                law.model.name()
            )?,
        }
    }
    if args.exact {
        let peak = table.column("f_exact").map_or(f64::NAN, |f| {
            f.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        });
        outln!(
            "  {:15} μ {:.3}: largest F/N {peak:.4} (Kalker's complete theory, {g}×{g} grid)",
            "exact",
            args.law.mu.unwrap_or(FASTSIM_DEFAULT_MU),
            g = args.exact_grid
        )?;
    }
    outln!("creep.csv and plots in {}", args.out.display())?;
    Ok(())
}

/// The creepage at sweep value c: c along the swept direction, the held spin.
fn creepage_at(args: &CreepArgs, c: f64) -> Creepage {
    match args.direction {
        Direction::Longitudinal => Creepage {
            longitudinal: c,
            lateral: 0.0,
            spin: args.spin_per_m,
        },
        Direction::Lateral => Creepage {
            longitudinal: 0.0,
            lateral: c,
            spin: args.spin_per_m,
        },
    }
}

/// The force opposing the swept creepage, 0 − F (N; +0, not −0, at zero creepage).
fn opposing(args: &CreepArgs, f: &tractive::contact::tangential::CreepForces) -> f64 {
    0.0 - match args.direction {
        Direction::Longitudinal => f.fx,
        Direction::Lateral => f.fy,
    }
}

/// Appends the columns F_exact (N) and f_exact (-) of the exact solution at every creepage of
/// `table`'s first column.
fn add_exact(
    args: &CreepArgs,
    table: &mut SignalTable,
    patch: &ContactPatch,
    material: Material,
) -> Result<(), CliError> {
    let mu = args.law.mu.unwrap_or(FASTSIM_DEFAULT_MU);
    let solver = ExactTangential::new(material, mu, args.exact_grid, args.exact_grid);
    let mut forces = Vec::with_capacity(table.columns[0].len());
    for &c in &table.columns[0] {
        let solution = solver.solve(patch, &creepage_at(args, c)).map_err(|e| {
            CliError::Failure(format!("the exact solution at creepage {c:.5}: {e}"))
        })?;
        forces.push(opposing(args, &solution.forces));
    }
    let coefficients = forces.iter().map(|f| f / patch.normal_force).collect();
    for (name, unit, column) in [("F_exact", "N", forces), ("f_exact", "-", coefficients)] {
        table.names.push(name.into());
        table.units.push(unit.into());
        table.columns.push(column);
    }
    Ok(())
}

/// The sweep: creepage, slip velocity and, per law, −F along the creepage (N) and −F/N.
fn sweep(args: &CreepArgs, laws: &[Law], patch: &ContactPatch, speed: f64) -> SignalTable {
    let n = args.points;
    let s: Vec<f64> = (0..n)
        .map(|i| args.max_creepage * i as f64 / (n - 1) as f64)
        .collect();
    let x_name = match args.direction {
        Direction::Longitudinal => "xi",
        Direction::Lateral => "eta",
    };
    let mut names = vec![x_name.to_string(), "slip_velocity".to_string()];
    let mut units = vec!["-".to_string(), "m/s".to_string()];
    let mut columns = vec![s.clone(), s.iter().map(|v| v * speed).collect()];
    for law in laws {
        let forces: Vec<f64> = s
            .iter()
            .map(|&c| opposing(args, &law.law.forces(patch, &creepage_at(args, c), speed)))
            .collect();
        let ident = law.model.ident();
        names.push(format!("F_{ident}"));
        units.push("N".into());
        names.push(format!("f_{ident}"));
        units.push("-".into());
        columns.push(forces.iter().map(|f| f / patch.normal_force).collect());
        columns.insert(columns.len() - 1, forces);
    }
    SignalTable {
        names,
        units,
        columns,
    }
}

/// A copy of `table` for plotting, in which Kalker's linear force stops once it exceeds
/// [`KALKER_PLOT_LIMIT`] times the largest μN of the saturating laws (if there are any).
fn clip_kalker(table: &SignalTable, laws: &[Law], normal_force: f64) -> SignalTable {
    let mut plot = table.clone();
    let Some(mu) = laws.iter().filter_map(|l| l.mu).reduce(f64::max) else {
        return plot;
    };
    let limit = KALKER_PLOT_LIMIT * mu;
    for (name, column) in plot.names.iter().zip(plot.columns.iter_mut()) {
        let scale = match name.as_str() {
            "F_kalker" => normal_force,
            "f_kalker" => 1.0,
            _ => continue,
        };
        for v in column.iter_mut() {
            if v.abs() > limit * scale {
                *v = f64::NAN;
            }
        }
    }
    plot
}
