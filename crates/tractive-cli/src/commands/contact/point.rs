//! `tractive contact point`: every contact patch of one wheelset state, as JSON or a table.

use std::path::{Path, PathBuf};

use clap::Args;
use clap::ValueEnum;
use tractive::contact::geometry::{GeometryError, WheelLoads};
use tractive::contact::kinematics::WheelsetVelocity;
use tractive::contact::limits;
use tractive::contact::normal::choice::{
    NormalContact, NormalContactChoice, DEFAULT_SEMI_HERTZ_STRIPS,
};
use tractive::contact::point::{
    point_report, ModelReport, PointError, PointQuery, PointReport, SemiHertzPatches, Support,
    SupportRequest,
};
use tractive::contact::report::{PatchReport, SemiHertzReport, Status};
use tractive::contact::tangential::choice::FASTSIM_DEFAULT_MU;
use tractive::contact::tangential::fastsim::Fastsim;

use super::options::{
    finite, non_negative, positive, within, CreepModel, LawArgs, MaterialArgs, ProfileArgs,
};
use super::patch_plot::PlotInputs;
use crate::atomic::ResultDir;
use crate::error::CliError;
use crate::stdout::{out, outln};

/// Wheel loads `Q` (both wheels) or `QL,QR`, kN, within [`limits::WHEEL_LOAD`].
fn wheel_loads(text: &str) -> Result<(f64, f64), String> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() > 2 {
        return Err(format!("`{text}` is not one load or two loads LEFT,RIGHT"));
    }
    let values = parts
        .iter()
        .map(|p| within(p, &limits::WHEEL_LOAD))
        .collect::<Result<Vec<f64>, String>>()?;
    match values[..] {
        [q] => Ok((q, q)),
        [l, r] => Ok((l, r)),
        _ => Err(format!("`{text}` is not one load or two loads LEFT,RIGHT")),
    }
}

/// The normal-contact model by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum NormalModel {
    /// Hertz's ellipse at each contact point (fast; exact for Hertzian profiles).
    Hertz,
    /// Semi-Hertzian patches by virtual penetration (Kik–Piotrowski, fitted to Hertz): close
    /// contact regions combined into one non-elliptic patch, for conformal and two-point contact.
    SemiHertzian,
}

impl NormalModel {
    /// Name as written on the command line.
    pub fn name(self) -> &'static str {
        match self {
            NormalModel::Hertz => "hertz",
            NormalModel::SemiHertzian => "semi-hertzian",
        }
    }

    fn choice(self) -> NormalContactChoice {
        match self {
            NormalModel::Hertz => NormalContactChoice::Hertz,
            NormalModel::SemiHertzian => NormalContactChoice::SemiHertzian,
        }
    }
}

/// A yaw angle in mrad whose magnitude is within [`limits::YAW_ANGLE`].
fn yaw(text: &str) -> Result<f64, String> {
    let v = finite(text)?;
    within(&v.abs().to_string(), &limits::YAW_ANGLE).map(|_| v)
}

/// The JSON fields of `contact point --json`, printed after `--help`.
pub const FIELDS: &str = "\
JSON output (SI units, named in the field; vectors [x, y, z] in track axes: x forward, y left, z up,
origin on the track centre line in the top-of-rail plane):
  wheelset: lateral_m, vertical_m (axle height above r0 over the top-of-rail plane), roll_rad
    (+ lifts the left wheel), yaw_rad (+ front to the left), speed_m_s, angular_velocity_rad_s
    (+ rolling forward), lateral_velocity_m_s, nominal_radius_m
  support: mode = wheel-loads (left_n, right_n: vertical force, normal and creep forces
    together, --load-kn) | normal-loads (left_n, right_n: normal forces' vertical part,
    --normal-load-kn) | penetration (penetration_m) | pose
  model: normal_contact (hertz | semi-hertzian), creep_law, friction_coefficient (null for
    kalker), shear_modulus_pa, poisson_ratio
  left, right: the wheel's contact patches, increasing wheel profile y, each with
    side, kind (tread | flange: contact angle >= 30 deg), status (contact | gap | non-hertzian)
    wheel_profile_y_m   wheel profile y, from the tape circle, + towards the field side
    rail_profile_y_m    upright rail profile y, from the head centre, + towards the field side
    position_m          contact point on the rail surface (x from the axle centre)
    contact_angle_rad   normal from the vertical, + leaning towards the track centre
    rolling_radius_m    distance from the axle to the wheel's contact point
    penetration_m       overlap along the normal, + penetration, - gap
    curvature_a_per_m, curvature_b_per_m   Hertz relative curvatures A (rolling), B (lateral)
    semi_axis_a_m, semi_axis_b_m, max_pressure_pa   Hertz ellipse (null unless status contact)
    normal_force_n      normal force
    reference_speed_m_s V_ref of the creepages
    creepage: longitudinal (xi, -), lateral (eta, -), spin_per_m (phi, 1/m)
    contact_plane: fx_n, fy_n, mz_nm   creep forces of the rail on the wheel along the contact
                        frame x (rolling direction), y = n x x, and the spin moment about n
    track: creep_force_n, force_n (creep + normal force), moment_nm (spin moment), track axes
    contact_frame: x, y, n   the contact frame's unit vectors in track axes
    message             why a patch has no forces (non-Hertzian)
  semi_hertzian (with --normal semi-hertzian; then these patches carry the forces and the
    points above show Hertz's at the same pose): left, right, each patch with
    side, kind (of its reference point, the contact point nearest its deepest strip)
    wheel_profile_y_from_m, wheel_profile_y_to_m   the patch's edges on the wheel profile
    width_m, max_half_length_m, area_m2   lateral width, longest half-length along x, area
    equivalent_semi_axis_a_m, equivalent_semi_axis_b_m   ellipse of the same area and width
    max_pressure_pa, approach_m (largest undeformed interpenetration), normal_force_n
    rolling_radius_m    the strips' radii weighted with their normal forces
    strips              strips carrying pressure
    reference_wheel_profile_y_m, contact_angle_rad, creepage   at the reference point
    contact_plane, track   creep forces and the whole force, as for a point
  total_force_n: sum of the contact forces on the wheelset, track axes.
  flange_climbed: the wheels touching their rail past the steepest point of their flange
    (side, wheel_profile_y_m, crest_wheel_profile_y_m, crest_angle_rad): derailed; empty
    while the wheelset is on its rails.
A non-Hertzian patch (a relative curvature <= 0) gets no ellipse and no forces, never an
approximation; with --load-kn the vertical equilibrium then fails with a message.";

/// Options of `tractive contact point`.
#[derive(Args, Debug)]
pub struct PointArgs {
    /// Lateral displacement of the wheelset centre, mm, positive to the left.
    #[arg(long, value_name = "MM", default_value_t = 0.0, value_parser = finite)]
    pub y_mm: f64,
    /// Yaw angle, mrad, positive turning the wheelset's front to the left (at most ±100).
    #[arg(long, value_name = "MRAD", default_value_t = 0.0, value_parser = yaw)]
    pub yaw_mrad: f64,
    /// Vertical force of each wheel on its rail `Q`, or `QL,QR` for left and right, kN (at most
    /// 500): the vertical parts of the normal and the creep forces together, as exact solvers
    /// prescribe it; the height and roll of the wheelset follow from the vertical equilibrium
    /// with the chosen normal contact. (Up to issue 8 this was the normal forces' vertical part
    /// alone, now --normal-load-kn.)
    #[arg(long, value_name = "Q|QL,QR", default_value = "98", value_parser = wheel_loads,
          conflicts_with_all = ["penetration_mm", "vertical_mm", "normal_load_kn"])]
    pub load_kn: (f64, f64),
    /// Instead of --load-kn: the vertical part of the normal forces alone, Σ N·cos δ, on each
    /// wheel `Q` or `QL,QR`, kN (at most 500).
    #[arg(long, value_name = "Q|QL,QR", value_parser = wheel_loads,
          conflicts_with_all = ["penetration_mm", "vertical_mm"])]
    pub normal_load_kn: Option<(f64, f64)>,
    /// Instead of loads: lower the wheelset by this much below the position where both wheels
    /// just touch (rigid contact), mm (at most 1); each patch's normal force is then Hertz's
    /// K_H·δ^1.5.
    #[arg(long, value_name = "MM", value_parser = |s: &str| within(s, &limits::PENETRATION), conflicts_with = "vertical_mm")]
    pub penetration_mm: Option<f64>,
    /// Instead of loads: height of the axle centre above its nominal height r₀ over the
    /// top-of-rail plane, mm (give --roll-mrad too).
    #[arg(long, value_name = "MM", value_parser = finite, requires = "roll_mrad")]
    pub vertical_mm: Option<f64>,
    /// Roll angle, mrad, positive lifting the left wheel (with --vertical-mm).
    #[arg(long, value_name = "MRAD", value_parser = finite, requires = "vertical_mm")]
    pub roll_mrad: Option<f64>,
    /// Forward speed, km/h.
    #[arg(long, value_name = "KMH", default_value_t = 50.0, value_parser = non_negative)]
    pub speed_kmh: f64,
    /// Angular velocity of the wheelset about its axle, rad/s, positive rolling forward.
    /// Default: pure rolling at the nominal radius, V/r₀.
    #[arg(long, value_name = "RAD_S", value_parser = finite)]
    pub omega_rad_s: Option<f64>,
    /// Lateral velocity of the wheelset centre, m/s, positive to the left.
    #[arg(long, value_name = "M_S", default_value_t = 0.0, value_parser = finite)]
    pub lateral_velocity_m_s: f64,
    /// Regularisation speed v_reg of the creepage reference speed √(((V + ωr)/2)² + v_reg²), m/s.
    #[arg(long, value_name = "M_S", default_value_t = 0.1, value_parser = positive)]
    pub regularisation_speed_m_s: f64,
    /// Creep-force law. Closest to the exact solution (Kalker's complete theory on a 20 × 20 grid,
    /// Hertz ellipse, constant μ, normalised creepage υ = G ab C11|ξ|/(3μN), full slip from
    /// υ ≈ 1): kalker in the linear limit only; fastsim everywhere (within 6.4 % at any
    /// creepage, longitudinal, lateral, combined or lateral with spin); Polach's spin part is up
    /// to 2.3 times too large in partial and full slip; the polach sets are softer by design
    /// (30 % dry, 47 % wet below it at small creepage). The
    /// figures per law are listed with the values (`--help`) and in the README.
    #[arg(long, value_enum, default_value = "polach-dry")]
    pub creep: CreepModel,
    /// Normal contact. FASTSIM then works strip by strip on a semi-Hertzian patch; Polach and
    /// kalker see its equivalent ellipse (same area and width) at the load-weighted creepage.
    #[arg(long, value_enum, default_value = "hertz")]
    pub normal: NormalModel,
    /// Strips across one rigid-overlap span of a semi-Hertzian patch (20 to 1000).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SEMI_HERTZ_STRIPS)]
    pub strips: usize,
    #[command(flatten)]
    pub law: LawArgs,
    #[command(flatten)]
    pub material: MaterialArgs,
    #[command(flatten)]
    pub profiles: ProfileArgs,
    /// Print JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Also write figures of every loaded patch into DIR (created if needed; existing files of
    /// the same names are replaced, all at once), as SVG and PNG: per wheel `<side>_contact`
    /// (wheel and rail in the track cross-section, lateral vs vertical mm, the contact points and
    /// each patch's lateral extent marked), and per patch `<side>_<kind>[_<k>]_pressure` (plan
    /// view x rolling direction, y lateral, mm, of p in MPa: Hertz's p₀√(1 − x²/a² − y²/b²) or
    /// the semi-Hertzian strips', p_max marked), `_traction` (FASTSIM's |q| in MPa) and
    /// `_stick_slip` (stick and slip elements, and |q| with its bound μp along the strip
    /// through p_max). The traction is FASTSIM's whatever --creep is, with --mu (else the
    /// law's μ0, 0.3 for kalker), --fastsim-grid and --fastsim-bound, strip by strip on
    /// semi-Hertzian patches. DIR a file or not writable: exit 2 before any work.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

/// Converts a geometry failure for the state asked for into a command error naming the options
/// that set that state.
fn geometry_failure(e: GeometryError, args: &PointArgs) -> CliError {
    let state = format!("--y-mm {} --yaw-mrad {}", args.y_mm, args.yaw_mrad);
    match e {
        GeometryError::Hertz(h) => CliError::Failure(format!(
            "the vertical equilibrium needs Hertz contacts, but at {state} a contact is not Hertzian ({h}); \
             give --penetration-mm instead of loads to see the patches"
        )),
        GeometryError::RollNotBracketed { max_roll, .. } => CliError::Input(format!(
            "{state}: the rigid contact solver failed: it found no roll up to {} mrad at which \
             both wheels touch their rails (profiles placed by {})",
            max_roll * 1e3,
            args.profiles.placement()
        )),
        GeometryError::WheelOffRail { roll, side, .. } => CliError::Input(format!(
            "{state}: no rigid contact: at roll {:.3} mrad, tried by the rigid contact solver, \
             the {side} wheel has no point above its rail, the wheelset is off its rails there \
             (profiles placed by {})",
            roll * 1e3,
            args.profiles.placement()
        )),
        GeometryError::LoadsNotCarried { .. } => {
            let (option, (l, r)) = match args.normal_load_kn {
                Some(loads) => ("--normal-load-kn", loads),
                None => ("--load-kn", args.load_kn),
            };
            CliError::Input(format!(
                "{option} {l},{r} at {state}: the vertical equilibrium solver found no height and \
                 roll carrying these loads"
            ))
        }
        other => CliError::Input(other.to_string()),
    }
}

/// The directory of `--plot DIR` made ready to be written, before any work: an existing path
/// that is not a directory, or one that cannot be written, is an input error naming it.
fn plot_dir(dir: &Path) -> Result<ResultDir, CliError> {
    if dir.exists() && !dir.is_dir() {
        return Err(CliError::Input(format!(
            "--plot {}: it is not a directory",
            dir.display()
        )));
    }
    ResultDir::create_for("--plot", dir).map_err(|e| CliError::Input(e.to_string()))
}

/// Runs `tractive contact point`.
pub fn run(args: &PointArgs) -> Result<(), CliError> {
    let plot = match args.plot.as_deref() {
        Some(dir) => Some((plot_dir(dir)?, dir)),
        None => None,
    };
    let profiles = args.profiles.load()?;
    let material = args.material.material();
    let law = args.law.law(args.creep, material)?;
    let geometry = profiles.geometry()?;
    let normal = args
        .normal
        .choice()
        .validate(args.strips)
        .map_err(|e| CliError::Input(format!("--strips {}: {}", e.value, e.rule)))?;
    let speed = args.speed_kmh / 3.6;
    let r0 = profiles.dims.nominal_rolling_radius;
    let velocity = WheelsetVelocity {
        forward: speed,
        lateral: args.lateral_velocity_m_s,
        rolling: args.omega_rad_s.unwrap_or(speed / r0),
        ..WheelsetVelocity::default()
    };
    let support = if let (Some(z), Some(roll)) = (args.vertical_mm, args.roll_mrad) {
        SupportRequest::Pose {
            vertical: z * 1e-3,
            roll: roll * 1e-3,
        }
    } else if let Some(depth) = args.penetration_mm {
        SupportRequest::Penetration(depth * 1e-3)
    } else {
        let (l, r) = args.normal_load_kn.unwrap_or(args.load_kn);
        let loads = WheelLoads {
            left: l * 1e3,
            right: r * 1e3,
        };
        match args.normal_load_kn {
            Some(_) => SupportRequest::NormalLoads(loads),
            None => SupportRequest::WheelLoads(loads),
        }
    };
    let query = PointQuery {
        geometry: &geometry,
        nominal_radius: r0,
        lateral: args.y_mm * 1e-3,
        yaw: args.yaw_mrad * 1e-3,
        support,
        velocity,
        regularisation_speed: args.regularisation_speed_m_s,
        material,
        law: law.law.as_ref(),
        normal,
        model: ModelReport {
            normal_contact: args.normal.name(),
            creep_law: law.model.name(),
            friction_coefficient: law.mu,
            shear_modulus_pa: material.shear_modulus,
            poisson_ratio: material.poisson_ratio,
        },
    };
    let report = point_report(&query).map_err(|e| match e {
        PointError::Geometry(g) => geometry_failure(g, args),
        PointError::CreepLoadsNotCarried => {
            let (l, r) = args.load_kn;
            CliError::Input(format!(
                "--load-kn {l},{r} at --y-mm {} --yaw-mrad {}: no height and roll \
                 carry these loads with the vertical parts of the creep forces of \
                 --creep {} at --speed-kmh {} --omega-rad-s {} \
                 --lateral-velocity-m-s {}; --normal-load-kn balances the normal \
                 forces alone",
                args.y_mm,
                args.yaw_mrad,
                args.creep.name(),
                args.speed_kmh,
                velocity.rolling,
                args.lateral_velocity_m_s
            ))
        }
        PointError::SemiHertz(h) => CliError::Failure(format!("semi-Hertzian patch: {h}")),
    })?;
    let written = match plot {
        Some((result_dir, dir)) => {
            let inputs = PlotInputs {
                geometry: &geometry,
                profiles: &profiles,
                report: &report,
                semi_hertz_strips: match normal {
                    NormalContact::Hertz => None,
                    NormalContact::SemiHertzian { strips } => Some(strips),
                },
                material,
                velocity,
                regularisation_speed: args.regularisation_speed_m_s,
                fastsim: Fastsim {
                    material,
                    friction_coefficient: law.mu.or(args.law.mu).unwrap_or(FASTSIM_DEFAULT_MU),
                    grid_x: args.law.fastsim_grid.0,
                    grid_y: args.law.fastsim_grid.1,
                    bound: args.law.fastsim_bound.bound(),
                },
            };
            let files = super::patch_plot::write(&inputs, result_dir.path())?;
            result_dir.commit()?;
            files
                .iter()
                .filter_map(|f| f.file_name().map(|name| dir.join(name)))
                .collect()
        }
        None => Vec::new(),
    };
    if args.json {
        let text = serde_json::to_string_pretty(&report)
            .map_err(|e| CliError::Failure(format!("JSON output: {e}")))?;
        outln!("{text}")?;
    } else {
        out!("{}", table(&report))?;
    }
    if let Some(dir) = &args.plot {
        let mut text = if written.is_empty() {
            format!("no loaded patch, so no figures in {}\n", dir.display())
        } else {
            format!("figures written in {}:\n", dir.display())
        };
        for path in &written {
            text.push_str(&format!("  {}\n", path.display()));
        }
        // Beside JSON on standard output, the list goes to standard error.
        if args.json {
            eprint!("{text}");
        } else {
            out!("{text}")?;
        }
    }
    Ok(())
}

/// One row of the readable table: label with unit, and the value of a patch as text.
type Row = (&'static str, fn(&PatchReport) -> String);

fn fixed(value: f64, digits: usize) -> String {
    format!("{value:.digits$}")
}

fn opt(value: Option<f64>, scale: f64, digits: usize) -> String {
    value.map_or_else(|| "-".to_string(), |v| fixed(v * scale, digits))
}

const ROWS: &[Row] = &[
    ("kind", |p| p.kind.to_string()),
    ("status", |p| match p.status {
        Status::Contact => "contact".to_string(),
        Status::Gap => "gap".to_string(),
        Status::NonHertzian => "NON-HERTZIAN".to_string(),
    }),
    ("wheel profile y [mm]", |p| {
        fixed(p.wheel_profile_y_m * 1e3, 3)
    }),
    ("rail profile y [mm]", |p| {
        fixed(p.rail_profile_y_m * 1e3, 3)
    }),
    ("track x [mm]", |p| fixed(p.position_m[0] * 1e3, 3)),
    ("track y [mm]", |p| fixed(p.position_m[1] * 1e3, 3)),
    ("track z [mm]", |p| fixed(p.position_m[2] * 1e3, 4)),
    ("contact angle [rad]", |p| fixed(p.contact_angle_rad, 5)),
    ("rolling radius [mm]", |p| {
        fixed(p.rolling_radius_m * 1e3, 4)
    }),
    ("penetration [mm]", |p| fixed(p.penetration_m * 1e3, 5)),
    ("curvature A [1/m]", |p| fixed(p.curvature_a_per_m, 3)),
    ("curvature B [1/m]", |p| fixed(p.curvature_b_per_m, 3)),
    ("semi-axis a [mm]", |p| opt(p.semi_axis_a_m, 1e3, 3)),
    ("semi-axis b [mm]", |p| opt(p.semi_axis_b_m, 1e3, 3)),
    ("p_max [MPa]", |p| opt(p.max_pressure_pa, 1e-6, 1)),
    ("normal force N [kN]", |p| fixed(p.normal_force_n * 1e-3, 3)),
    ("creepage xi [-]", |p| {
        format!("{:.4e}", p.creepage.longitudinal)
    }),
    ("creepage eta [-]", |p| {
        format!("{:.4e}", p.creepage.lateral)
    }),
    ("spin phi [1/m]", |p| {
        format!("{:.4e}", p.creepage.spin_per_m)
    }),
    ("plane Fx [kN]", |p| {
        opt(p.contact_plane.map(|f| f.fx_n), 1e-3, 3)
    }),
    ("plane Fy [kN]", |p| {
        opt(p.contact_plane.map(|f| f.fy_n), 1e-3, 3)
    }),
    ("plane Mz [N·m]", |p| {
        opt(p.contact_plane.map(|f| f.mz_nm), 1.0, 2)
    }),
    ("track Fx [kN]", |p| {
        opt(p.track.map(|t| t.force_n[0]), 1e-3, 3)
    }),
    ("track Fy [kN]", |p| {
        opt(p.track.map(|t| t.force_n[1]), 1e-3, 3)
    }),
    ("track Fz [kN]", |p| {
        opt(p.track.map(|t| t.force_n[2]), 1e-3, 3)
    }),
    ("track Mx [N·m]", |p| {
        opt(p.track.map(|t| t.moment_nm[0]), 1.0, 2)
    }),
    ("track My [N·m]", |p| {
        opt(p.track.map(|t| t.moment_nm[1]), 1.0, 2)
    }),
    ("track Mz [N·m]", |p| {
        opt(p.track.map(|t| t.moment_nm[2]), 1.0, 2)
    }),
];

/// The readable table: one column per patch (L1, L2, …, R1, …), one row per quantity.
fn table(r: &PointReport) -> String {
    let w = &r.wheelset;
    let mut out = String::new();
    out.push_str(&format!(
        "wheelset: y {:.3} mm, z {:.4} mm, roll {:.4} mrad, yaw {:.3} mrad; V {:.3} m/s, ω {:.4} rad/s, ẏ {:.3} m/s\n",
        w.lateral_m * 1e3,
        w.vertical_m * 1e3,
        w.roll_rad * 1e3,
        w.yaw_rad * 1e3,
        w.speed_m_s,
        w.angular_velocity_rad_s,
        w.lateral_velocity_m_s
    ));
    out.push_str(&match r.support {
        Support::WheelLoads { left_n, right_n } => format!(
            "support: wheel loads {:.3} kN left, {:.3} kN right, normal and creep forces \
             (vertical equilibrium)\n",
            left_n * 1e-3,
            right_n * 1e-3
        ),
        Support::NormalLoads { left_n, right_n } => format!(
            "support: normal loads {:.3} kN left, {:.3} kN right (vertical equilibrium)\n",
            left_n * 1e-3,
            right_n * 1e-3
        ),
        Support::Penetration { penetration_m } => format!(
            "support: lowered {:.4} mm below rigid contact\n",
            penetration_m * 1e3
        ),
        Support::Pose => "support: height and roll as given\n".to_string(),
    });
    out.push_str(&format!(
        "normal contact: {}; creep law: {}{}; G {:.1} GPa, ν {}\n",
        r.model.normal_contact,
        r.model.creep_law,
        r.model
            .friction_coefficient
            .map_or_else(String::new, |mu| format!(", μ {mu}")),
        r.model.shear_modulus_pa * 1e-9,
        r.model.poisson_ratio
    ));
    let patches: Vec<(String, &PatchReport)> = r
        .left
        .iter()
        .enumerate()
        .map(|(i, p)| (format!("L{}", i + 1), p))
        .chain(
            r.right
                .iter()
                .enumerate()
                .map(|(i, p)| (format!("R{}", i + 1), p)),
        )
        .collect();
    if patches.is_empty() {
        out.push_str("no contact point within reach\n");
        return out;
    }
    let label_width = ROWS.iter().map(|r| r.0.chars().count()).max().unwrap_or(0);
    let cells: Vec<Vec<String>> = ROWS
        .iter()
        .map(|row| patches.iter().map(|(_, p)| (row.1)(p)).collect())
        .collect();
    let width = cells
        .iter()
        .flatten()
        .map(|c| c.chars().count())
        .max()
        .unwrap_or(0)
        .max(4);
    out.push_str(&format!("{:label_width$}", ""));
    for (name, _) in &patches {
        out.push_str(&format!("  {name:>width$}"));
    }
    out.push('\n');
    for (row, values) in ROWS.iter().zip(&cells) {
        let pad = label_width - row.0.chars().count();
        out.push_str(row.0);
        out.push_str(&" ".repeat(pad));
        for v in values {
            let pad = width.saturating_sub(v.chars().count());
            out.push_str("  ");
            out.push_str(&" ".repeat(pad));
            out.push_str(v);
        }
        out.push('\n');
    }
    for (name, p) in &patches {
        if let Some(m) = &p.message {
            out.push_str(&format!("{name}: {m}\n"));
        }
    }
    if let Some(semi) = &r.semi_hertzian {
        out.push_str(&semi_table(semi));
    }
    let t = r.total_force_n;
    out.push_str(&format!(
        "wheelset total force (track axes): Fx {:.3} kN, Fy {:.3} kN, Fz {:.3} kN\n",
        t[0] * 1e-3,
        t[1] * 1e-3,
        t[2] * 1e-3
    ));
    for climb in &r.flange_climbed {
        out.push_str(&format!(
            "FLANGE CLIMBED: the {} wheel touches its rail at wheel profile y {:.3} mm, past \
             the steepest point of its flange ({:.3} mm, {:.1}°): there the contact angle falls \
             again, the flange rides up the rail and the wheelset derails\n",
            climb.side,
            climb.wheel_profile_y_m * 1e3,
            climb.crest_wheel_profile_y_m * 1e3,
            climb.crest_angle_rad.to_degrees()
        ));
    }
    out
}

/// One row of the semi-Hertzian table.
type SemiRow = (&'static str, fn(&SemiHertzReport) -> String);

const SEMI_ROWS: &[SemiRow] = &[
    ("kind", |p| p.kind.to_string()),
    ("wheel profile y from [mm]", |p| {
        fixed(p.wheel_profile_y_from_m * 1e3, 3)
    }),
    ("wheel profile y to [mm]", |p| {
        fixed(p.wheel_profile_y_to_m * 1e3, 3)
    }),
    ("width [mm]", |p| fixed(p.width_m * 1e3, 3)),
    ("max half-length [mm]", |p| {
        fixed(p.max_half_length_m * 1e3, 3)
    }),
    ("equivalent a [mm]", |p| {
        fixed(p.equivalent_semi_axis_a_m * 1e3, 3)
    }),
    ("equivalent b [mm]", |p| {
        fixed(p.equivalent_semi_axis_b_m * 1e3, 3)
    }),
    ("p_max [MPa]", |p| fixed(p.max_pressure_pa * 1e-6, 1)),
    ("approach [mm]", |p| fixed(p.approach_m * 1e3, 5)),
    ("normal force N [kN]", |p| fixed(p.normal_force_n * 1e-3, 3)),
    ("rolling radius [mm]", |p| {
        fixed(p.rolling_radius_m * 1e3, 4)
    }),
    ("strips", |p| p.strips.to_string()),
    ("plane Fx [kN]", |p| fixed(p.contact_plane.fx_n * 1e-3, 3)),
    ("plane Fy [kN]", |p| fixed(p.contact_plane.fy_n * 1e-3, 3)),
    ("plane Mz [N·m]", |p| fixed(p.contact_plane.mz_nm, 2)),
    ("track Fx [kN]", |p| fixed(p.track.force_n[0] * 1e-3, 3)),
    ("track Fy [kN]", |p| fixed(p.track.force_n[1] * 1e-3, 3)),
    ("track Fz [kN]", |p| fixed(p.track.force_n[2] * 1e-3, 3)),
];

/// The semi-Hertzian patches as a table: one column per patch (SL1, …, SR1, …).
fn semi_table(semi: &SemiHertzPatches) -> String {
    let patches: Vec<(String, &SemiHertzReport)> = semi
        .left
        .iter()
        .enumerate()
        .map(|(i, p)| (format!("SL{}", i + 1), p))
        .chain(
            semi.right
                .iter()
                .enumerate()
                .map(|(i, p)| (format!("SR{}", i + 1), p)),
        )
        .collect();
    let mut out = String::from("semi-Hertzian patches (they carry the forces):\n");
    if patches.is_empty() {
        out.push_str("no penetrating patch\n");
        return out;
    }
    let label_width = SEMI_ROWS
        .iter()
        .map(|r| r.0.chars().count())
        .max()
        .unwrap_or(0);
    let cells: Vec<Vec<String>> = SEMI_ROWS
        .iter()
        .map(|row| patches.iter().map(|(_, p)| (row.1)(p)).collect())
        .collect();
    let width = cells
        .iter()
        .flatten()
        .map(|c| c.chars().count())
        .max()
        .unwrap_or(0)
        .max(4);
    out.push_str(&" ".repeat(label_width));
    for (name, _) in &patches {
        out.push_str(&format!("  {name:>width$}"));
    }
    out.push('\n');
    for (row, values) in SEMI_ROWS.iter().zip(&cells) {
        out.push_str(row.0);
        out.push_str(&" ".repeat(label_width - row.0.chars().count()));
        for v in values {
            out.push_str("  ");
            out.push_str(&" ".repeat(width.saturating_sub(v.chars().count())));
            out.push_str(v);
        }
        out.push('\n');
    }
    out
}
