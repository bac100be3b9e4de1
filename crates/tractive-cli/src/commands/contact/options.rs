//! Command-line options shared by the contact commands, their value parsers and the setup they
//! describe: profiles placed in the track, material, creep-force law.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use tractive::contact::geometry::{ContactGeometry, GeometryError};
use tractive::contact::limits::{self, Limit};
use tractive::contact::normal::Material;
use tractive::contact::profile::import::{self, TextOptions};
use tractive::contact::profile::{
    s1002, smoothing, uic60, Inclination, Profile, ProfileError, ProfileKind, S1002Params,
    TrackGauge, WheelsetDims,
};
use tractive::contact::tangential::choice::{CreepLawChoice, FASTSIM_MAX_GRID};
use tractive::contact::tangential::fastsim::TractionBound;
use tractive::contact::tangential::CreepForceLaw;

use crate::error::CliError;

/// A finite number.
pub fn finite(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("`{text}` is not a finite number")),
    }
}

/// A finite number > 0.
pub fn positive(text: &str) -> Result<f64, String> {
    let v = finite(text)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("must be positive, got {v}"))
    }
}

/// A finite number ≥ 0.
pub fn non_negative(text: &str) -> Result<f64, String> {
    let v = finite(text)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("must not be negative, got {v}"))
    }
}

/// A finite number within `limit`, given in the limit's display unit.
pub fn within(text: &str, limit: &Limit) -> Result<f64, String> {
    let v = finite(text)?;
    limit
        .check(v / limit.display_unit.1)
        .map(|_| v)
        .map_err(|e| format!("{e}, got {v}"))
}

/// A friction coefficient within [`limits::FRICTION_COEFFICIENT`].
fn friction(text: &str) -> Result<f64, String> {
    within(text, &limits::FRICTION_COEFFICIENT)
}

/// Smallest and largest half-window of the profile smoothing (points each side).
const SMOOTHING_HALF_WINDOW: (usize, usize) = (1, 1000);

/// Smoothing half-window, a whole number of points within [`SMOOTHING_HALF_WINDOW`].
fn half_window(text: &str) -> Result<usize, String> {
    let (lo, hi) = SMOOTHING_HALF_WINDOW;
    match text.trim().parse::<usize>() {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(format!(
            "smoothing half-window {text} must be a whole number of points from {lo} to {hi}"
        )),
    }
}

/// Poisson ratio in [0, 0.5), the range of Kalker's coefficients.
fn poisson(text: &str) -> Result<f64, String> {
    let v = finite(text)?;
    if (0.0..0.5).contains(&v) {
        Ok(v)
    } else {
        Err(format!("must lie in [0, 0.5), got {v}"))
    }
}

/// Rail inclination `1:40`, `1:20` or `none`.
fn inclination(text: &str) -> Result<Inclination, String> {
    match text.trim().to_ascii_lowercase().as_str() {
        "1:40" => Ok(Inclination::OneIn40),
        "1:20" => Ok(Inclination::OneIn20),
        "none" | "0" => Ok(Inclination::None),
        _ => Err(format!("`{text}` is not one of 1:40, 1:20, none")),
    }
}

/// A profile named by the built-in key or by a file path.
#[derive(Debug, Clone, PartialEq)]
pub enum ProfileSource {
    /// The generated profile (`s1002` for wheels, `uic60` for rails).
    Builtin,
    /// A profile file.
    File(PathBuf),
}

fn profile_source(text: &str, builtin: &str) -> Result<ProfileSource, String> {
    if text.trim().is_empty() {
        return Err(format!("expected `{builtin}` or a file name"));
    }
    if text.eq_ignore_ascii_case(builtin) {
        Ok(ProfileSource::Builtin)
    } else {
        Ok(ProfileSource::File(PathBuf::from(text)))
    }
}

fn wheel_source(text: &str) -> Result<ProfileSource, String> {
    profile_source(text, "s1002")
}

fn rail_source(text: &str) -> Result<ProfileSource, String> {
    profile_source(text, "uic60")
}

/// Wheel and rail profiles and the track and wheelset dimensions that place them.
#[derive(Args, Debug, Clone)]
pub struct ProfileArgs {
    /// Wheel profile: `s1002` (EN 13715, generated exactly) or a file: SIMPACK `.prw`, or text
    /// with two columns `y z` in mm (y from the tape circle towards the field side, z the
    /// radius increase, flange at y < 0).
    #[arg(long, default_value = "s1002", value_name = "s1002|FILE", value_parser = wheel_source)]
    pub wheel: ProfileSource,
    /// Rail profile: `uic60` (60E1 head, generated) or a file: SIMPACK `.prr`, or text with two
    /// columns `y z` in mm (upright rail, y towards the field side, z up, crown at z = 0).
    #[arg(long, default_value = "uic60", value_name = "uic60|FILE", value_parser = rail_source)]
    pub rail: ProfileSource,
    /// Rail inclination applied to the rail profile: 1:40, 1:20 or none (use none for a rail
    /// file that is already inclined).
    #[arg(long, default_value = "1:40", value_name = "1:40|1:20|none", value_parser = inclination)]
    pub inclination: Inclination,
    /// Track gauge between the gauge faces, mm (500 to 2000).
    #[arg(long, value_name = "MM", default_value_t = TrackGauge::default().gauge * 1e3, value_parser = |s: &str| within(s, &limits::TRACK_GAUGE))]
    pub gauge_mm: f64,
    /// Depth below the top of rail at which the gauge is measured, mm (0.5 to 30).
    #[arg(long, value_name = "MM", default_value_t = TrackGauge::default().measuring_depth * 1e3, value_parser = |s: &str| within(s, &limits::GAUGE_DEPTH))]
    pub gauge_depth_mm: f64,
    /// Wheelset back-to-back distance (between the flange backs), mm; less than the gauge.
    #[arg(long, value_name = "MM", default_value_t = WheelsetDims::default().back_to_back * 1e3, value_parser = positive)]
    pub back_to_back_mm: f64,
    /// Nominal rolling radius at the tape circle, mm (150 to 1000).
    #[arg(long, value_name = "MM", default_value_t = WheelsetDims::default().nominal_rolling_radius * 1e3, value_parser = |s: &str| within(s, &limits::WHEEL_RADIUS))]
    pub wheel_radius_mm: f64,
    /// Lateral distance of the tape circle from the flange back, mm (20 to 150).
    #[arg(long, value_name = "MM", default_value_t = WheelsetDims::default().tape_circle_from_flange_back * 1e3, value_parser = |s: &str| within(s, &limits::TAPE_CIRCLE_OFFSET))]
    pub tape_offset_mm: f64,
    /// Resample profile files to this uniform spacing before use, mm (e.g. 0.5 for a measured
    /// profile with uneven point spacing).
    #[arg(long, value_name = "MM", value_parser = positive)]
    pub resample_mm: Option<f64>,
    /// Smooth profile files by a local quadratic least-squares fit over N points on each side
    /// (Savitzky–Golay, degree 2), after any resampling; for noisy measured profiles.
    #[arg(long, value_name = "N", value_parser = half_window)]
    pub smooth_points: Option<usize>,
}

/// Profiles and dimensions ready for a contact geometry.
pub struct Profiles {
    /// Wheel profile.
    pub wheel: Profile,
    /// Rail profile (upright unless the file is inclined and `--inclination none` is given).
    pub rail: Profile,
    /// Gauge and inclination.
    pub track: TrackGauge,
    /// Wheelset dimensions.
    pub dims: WheelsetDims,
}

impl Profiles {
    /// The contact geometry of these profiles and dimensions.
    pub fn geometry(&self) -> Result<ContactGeometry<'_>, CliError> {
        ContactGeometry::new(&self.wheel, &self.rail, &self.track, &self.dims).map_err(|e| {
            CliError::Input(match e {
                GeometryError::FlangesDoNotFit { .. } => {
                    format!("--back-to-back-mm/--gauge-mm/--tape-offset-mm: {e}")
                }
                GeometryError::RailTooShallow { .. } => format!("--gauge-depth-mm: {e}"),
                other => other.to_string(),
            })
        })
    }
}

fn read_profile(path: &Path, kind: ProfileKind) -> Result<Profile, CliError> {
    import::read(path, TextOptions::mm(kind))
        .map_err(|e| CliError::Input(format!("{kind} profile {e}")))
}

impl ProfileArgs {
    /// The options that place the profiles, with their values, for messages.
    pub fn placement(&self) -> String {
        format!(
            "--gauge-mm {} --back-to-back-mm {} --tape-offset-mm {} --wheel-radius-mm {}",
            self.gauge_mm, self.back_to_back_mm, self.tape_offset_mm, self.wheel_radius_mm
        )
    }

    /// Read a profile file, then resample and smooth it as the options ask.
    fn prepare(&self, path: &Path, kind: ProfileKind) -> Result<Profile, CliError> {
        let mut profile = read_profile(path, kind)?;
        let fail = |option: String| {
            move |e: ProfileError| {
                CliError::Input(format!("{option}: {kind} profile {}: {e}", path.display()))
            }
        };
        if let Some(spacing_mm) = self.resample_mm {
            profile = smoothing::resample(&profile, spacing_mm * 1e-3)
                .map_err(fail(format!("--resample-mm {spacing_mm}")))?;
        }
        if let Some(half_window) = self.smooth_points {
            profile = smoothing::smooth(&profile, half_window)
                .map_err(fail(format!("--smooth-points {half_window}")))?;
        }
        Ok(profile)
    }

    /// Generates or reads the profiles; file errors name the file and line.
    pub fn load(&self) -> Result<Profiles, CliError> {
        if self.back_to_back_mm >= self.gauge_mm {
            return Err(CliError::Input(format!(
                "--back-to-back-mm {}: the flange backs must lie between the rails, less than --gauge-mm {}",
                self.back_to_back_mm, self.gauge_mm
            )));
        }
        let wheel = match &self.wheel {
            ProfileSource::Builtin => s1002::wheel(&S1002Params::default())
                .map_err(|e| CliError::Failure(format!("S1002 wheel profile: {e}")))?,
            ProfileSource::File(path) => self.prepare(path, ProfileKind::Wheel)?,
        };
        let rail = match &self.rail {
            ProfileSource::Builtin => uic60::rail(),
            ProfileSource::File(path) => self.prepare(path, ProfileKind::Rail)?,
        };
        Ok(Profiles {
            wheel,
            rail,
            track: TrackGauge {
                gauge: self.gauge_mm * 1e-3,
                measuring_depth: self.gauge_depth_mm * 1e-3,
                inclination: self.inclination,
            },
            dims: WheelsetDims {
                back_to_back: self.back_to_back_mm * 1e-3,
                nominal_rolling_radius: self.wheel_radius_mm * 1e-3,
                tape_circle_from_flange_back: self.tape_offset_mm * 1e-3,
            },
        })
    }
}

/// Elastic constants of wheel and rail (taken identical).
#[derive(Args, Debug, Clone)]
pub struct MaterialArgs {
    /// Shear modulus G of wheel and rail steel, GPa (10 to 500).
    #[arg(long, value_name = "GPA", default_value_t = Material::steel().shear_modulus * 1e-9, value_parser = |s: &str| within(s, &limits::SHEAR_MODULUS))]
    pub shear_modulus_gpa: f64,
    /// Poisson ratio ν of wheel and rail steel, in [0, 0.5).
    #[arg(long, value_name = "NU", default_value_t = Material::steel().poisson_ratio, value_parser = poisson)]
    pub poisson: f64,
}

impl MaterialArgs {
    /// The material.
    pub fn material(&self) -> Material {
        Material {
            shear_modulus: self.shear_modulus_gpa * 1e9,
            poisson_ratio: self.poisson,
        }
    }
}

/// A creep-force law by name. The figures against the exact solution are |F| deviations from
/// Kalker's complete theory (`tangential::exact`, 20 × 20 grid, Hertz ellipse, a/b 0.2–5,
/// constant μ) at υ = G ab C11|ξ|/(3μN): linear limit υ ≤ 0.05, partial slip 0.2–0.7, full slip ≥ 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CreepModel {
    /// Polach with the dry-rail parameters (k_A 1.00, k_S 0.40, μ0 0.55, A 0.40, B 0.60 s/m).
    /// Softer than the elastic theory by design (fit to measured adhesion): 30 % below the exact
    /// solution in the linear limit and partial slip, 13 % at υ = 3.
    PolachDry,
    /// Polach with the commonly quoted wet-rail parameters (k_A 0.30, k_S 0.75, μ0 0.30, A 0.40, B 0.16 s/m).
    /// 47 % below the exact solution in the linear limit, 18–33 % in partial slip, exact at full slip.
    PolachWet,
    /// Polach with the wet linear fits in μ0 (k_A = 2.8μ0 − 0.54, k_S = 1.2μ0 − 0.26, B = 1.6μ0 − 0.28).
    PolachWetFit,
    /// Kalker's linear theory (no saturation: valid for small creepages only). Closest in the
    /// linear limit (it is the exact theory's limit), 17 % high at υ = 0.2, 3 × μN at υ = 1.
    Kalker,
    /// Kalker's FASTSIM strip method with Coulomb friction μ, three flexibilities in adhesion.
    /// Longitudinal, lateral or combined creepage: within +3.3/−6.4 % of the exact solution at
    /// every υ (0.0 % at full slip), as close as Polach with k_A = k_S = 1; lateral creepage
    /// with spin: within ±4.2 %, where Polach is up to 2.3 times too large.
    Fastsim,
}

impl CreepModel {
    /// Name as written on the command line.
    pub fn name(self) -> &'static str {
        match self {
            CreepModel::PolachDry => "polach-dry",
            CreepModel::PolachWet => "polach-wet",
            CreepModel::PolachWetFit => "polach-wet-fit",
            CreepModel::Kalker => "kalker",
            CreepModel::Fastsim => "fastsim",
        }
    }

    /// Column-name form of the name (no hyphens).
    pub fn ident(self) -> String {
        self.name().replace('-', "_")
    }
}

/// FASTSIM grid `NXxNY`.
fn grid(text: &str) -> Result<(usize, usize), String> {
    let bad =
        || format!("`{text}` is not a grid NXxNY with 1 ≤ NX, NY ≤ {FASTSIM_MAX_GRID}, e.g. 25x25");
    let (nx, ny) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let nx: usize = nx.trim().parse().map_err(|_| bad())?;
    let ny: usize = ny.trim().parse().map_err(|_| bad())?;
    let allowed = 1..=FASTSIM_MAX_GRID;
    if allowed.contains(&nx) && allowed.contains(&ny) {
        Ok((nx, ny))
    } else {
        Err(bad())
    }
}

/// Traction bound of FASTSIM.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BoundChoice {
    /// Hertz's elliptic pressure (the usual advice).
    Elliptic,
    /// Parabolic pressure (Kalker's original; overestimates partial-slip forces).
    Parabolic,
}

impl BoundChoice {
    /// The library's bound of this choice.
    pub fn bound(self) -> TractionBound {
        match self {
            BoundChoice::Elliptic => TractionBound::Elliptic,
            BoundChoice::Parabolic => TractionBound::Parabolic,
        }
    }
}

/// Parameters of the creep-force laws.
#[derive(Args, Debug, Clone)]
pub struct LawArgs {
    /// Friction coefficient μ (static μ0 for Polach). Default: the parameter set's own μ0 for
    /// polach-dry (0.55) and polach-wet (0.30); 0.30 for polach-wet-fit and fastsim. Not used by kalker.
    #[arg(long, value_name = "MU", value_parser = friction)]
    pub mu: Option<f64>,
    /// FASTSIM grid: elements per strip x strips.
    #[arg(long, value_name = "NXxNY", default_value = "25x25", value_parser = grid)]
    pub fastsim_grid: (usize, usize),
    /// FASTSIM traction bound.
    #[arg(long, value_enum, default_value = "elliptic")]
    pub fastsim_bound: BoundChoice,
}

/// A creep-force law ready to use, with its friction coefficient.
pub struct Law {
    /// Which law.
    pub model: CreepModel,
    /// The law.
    pub law: Box<dyn CreepForceLaw>,
    /// Static friction coefficient μ0 (`None` for Kalker's linear law).
    pub mu: Option<f64>,
}

impl LawArgs {
    /// Builds `model` with these parameters and `material` through the library's
    /// [`CreepLawChoice::validate`], naming the option whose value breaks a rule.
    pub fn law(&self, model: CreepModel, material: Material) -> Result<Law, CliError> {
        let bound = self.fastsim_bound.bound();
        let choice = CreepLawChoice::named(model.name(), self.mu, self.fastsim_grid, bound)
            .ok_or_else(|| CliError::Input(format!("--creep {}: no such law", model.name())))?;
        let (law, mu) = choice.validate(material).map_err(|e| {
            let option = match e.field {
                "friction_coefficient" => "--mu",
                _ => "--fastsim-grid",
            };
            CliError::Input(format!("{option} {}: {}", e.value, e.rule))
        })?;
        Ok(Law { model, law, mu })
    }
}
