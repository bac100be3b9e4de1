//! `tractive.contact.point`: every contact patch of one wheelset state on the built-in S1002
//! wheel and UIC60 1:40 rail, as `tractive contact point --json` reports it (the library's
//! `contact::point`), with the command's options as keyword arguments.

use crate::errors::ContactError;
use crate::guard::detached;
use pyo3::prelude::*;
use tractive::contact::geometry::{ContactGeometry, WheelLoads};
use tractive::contact::kinematics::WheelsetVelocity;
use tractive::contact::limits::{self, Limit};
use tractive::contact::normal::choice::NormalContactChoice;
use tractive::contact::normal::Material;
use tractive::contact::point::{point_report, ModelReport, PointQuery, SupportRequest};
use tractive::contact::profile::{s1002, uic60, S1002Params, TrackGauge, WheelsetDims};
use tractive::contact::tangential::choice::{CreepLawChoice, CREEP_LAW_NAMES};
use tractive::contact::tangential::fastsim::TractionBound;

/// Wheel loads: one for both wheels or (left, right), kN.
#[derive(FromPyObject)]
pub enum Loads {
    Both(f64),
    Each(f64, f64),
}

impl Loads {
    /// Both loads in N, each within the plausible wheel load.
    fn checked(&self, argument: &str) -> PyResult<WheelLoads> {
        let (left, right) = match *self {
            Loads::Both(q) => (q, q),
            Loads::Each(l, r) => (l, r),
        };
        for q in [left, right] {
            within(argument, q, &limits::WHEEL_LOAD, 1e3)?;
        }
        Ok(WheelLoads {
            left: left * 1e3,
            right: right * 1e3,
        })
    }
}

/// `value` (in the argument's unit, `scale` to SI) within `limit`, or `ContactError`.
fn within(argument: &str, value: f64, limit: &Limit, scale: f64) -> PyResult<f64> {
    limit
        .check(value * scale)
        .map(|_| value)
        .map_err(|e| ContactError::new_err(format!("{argument}: {e}, got {value}")))
}

fn finite(argument: &str, value: f64, rule: fn(f64) -> bool, what: &str) -> PyResult<f64> {
    if value.is_finite() && rule(value) {
        Ok(value)
    } else {
        Err(ContactError::new_err(format!(
            "{argument}: must be {what}, got {value}"
        )))
    }
}

/// Every contact patch of one wheelset state, as the JSON of `tractive contact point --json`.
#[pyfunction]
#[pyo3(signature = (
    *, y_mm = 0.0, yaw_mrad = 0.0, load_kn = Loads::Both(98.0), normal_load_kn = None,
    penetration_mm = None, vertical_mm = None, roll_mrad = None, speed_kmh = 50.0,
    omega_rad_s = None, lateral_velocity_m_s = 0.0, regularisation_speed_m_s = 0.1,
    creep = "polach-dry", mu = None, normal = "hertz", strips = 100
))]
#[allow(clippy::too_many_arguments)]
pub fn contact_point(
    py: Python<'_>,
    y_mm: f64,
    yaw_mrad: f64,
    load_kn: Loads,
    normal_load_kn: Option<Loads>,
    penetration_mm: Option<f64>,
    vertical_mm: Option<f64>,
    roll_mrad: Option<f64>,
    speed_kmh: f64,
    omega_rad_s: Option<f64>,
    lateral_velocity_m_s: f64,
    regularisation_speed_m_s: f64,
    creep: &str,
    mu: Option<f64>,
    normal: &str,
    strips: usize,
) -> PyResult<String> {
    let any = |_: f64| true;
    finite("y_mm", y_mm, any, "a finite number")?;
    within("yaw_mrad", yaw_mrad.abs(), &limits::YAW_ANGLE, 1e-3)?;
    finite("speed_kmh", speed_kmh, |v| v >= 0.0, "a finite number >= 0")?;
    finite(
        "lateral_velocity_m_s",
        lateral_velocity_m_s,
        any,
        "a finite number",
    )?;
    let positive = |v: f64| v > 0.0;
    finite(
        "regularisation_speed_m_s",
        regularisation_speed_m_s,
        positive,
        "> 0",
    )?;
    let support = match (penetration_mm, vertical_mm, roll_mrad, &normal_load_kn) {
        (None, Some(z), Some(roll), None) => SupportRequest::Pose {
            vertical: finite("vertical_mm", z, any, "a finite number")? * 1e-3,
            roll: finite("roll_mrad", roll, any, "a finite number")? * 1e-3,
        },
        (Some(depth), None, None, None) => SupportRequest::Penetration(
            within("penetration_mm", depth, &limits::PENETRATION, 1e-3)? * 1e-3,
        ),
        (None, None, None, Some(loads)) => {
            SupportRequest::NormalLoads(loads.checked("normal_load_kn")?)
        }
        (None, None, None, None) => SupportRequest::WheelLoads(load_kn.checked("load_kn")?),
        _ => {
            return Err(ContactError::new_err(
                "give one of: load_kn (the default), normal_load_kn, penetration_mm, or \
                 vertical_mm with roll_mrad",
            ))
        }
    };
    let creep_law = CREEP_LAW_NAMES
        .into_iter()
        .find(|name| *name == creep)
        .ok_or_else(|| {
            ContactError::new_err(format!(
                "creep: must be one of {}, got {creep:?}",
                CREEP_LAW_NAMES.join(", ")
            ))
        })?;
    let (normal_contact, normal_choice) = match normal {
        "hertz" => ("hertz", NormalContactChoice::Hertz),
        "semi-hertzian" => ("semi-hertzian", NormalContactChoice::SemiHertzian),
        other => {
            return Err(ContactError::new_err(format!(
                "normal: must be hertz or semi-hertzian, got {other:?}"
            )))
        }
    };
    let normal_model = normal_choice
        .validate(strips)
        .map_err(|e| ContactError::new_err(format!("strips: {}, got {}", e.rule, e.value)))?;
    let material = Material::steel();
    let choice = CreepLawChoice::named(creep_law, mu, (25, 25), TractionBound::Elliptic)
        .ok_or_else(|| ContactError::new_err(format!("creep: no law {creep_law}")))?;
    let report = detached(py, move || {
        let (law, friction) = choice
            .validate(material)
            .map_err(|e| format!("mu: {}, got {}", e.rule, e.value))?;
        let wheel = s1002::wheel(&S1002Params::default()).map_err(|e| e.to_string())?;
        let rail = uic60::rail();
        let dims = WheelsetDims::default();
        let geometry = ContactGeometry::new(&wheel, &rail, &TrackGauge::default(), &dims)
            .map_err(|e| e.to_string())?;
        let speed = speed_kmh / 3.6;
        let r0 = dims.nominal_rolling_radius;
        let query = PointQuery {
            geometry: &geometry,
            nominal_radius: r0,
            lateral: y_mm * 1e-3,
            yaw: yaw_mrad * 1e-3,
            support,
            velocity: WheelsetVelocity {
                forward: speed,
                lateral: lateral_velocity_m_s,
                rolling: omega_rad_s.unwrap_or(speed / r0),
                ..WheelsetVelocity::default()
            },
            regularisation_speed: regularisation_speed_m_s,
            material,
            law: law.as_ref(),
            normal: normal_model,
            model: ModelReport {
                normal_contact,
                creep_law,
                friction_coefficient: friction,
                shear_modulus_pa: material.shear_modulus,
                poisson_ratio: material.poisson_ratio,
            },
        };
        let report =
            point_report(&query).map_err(|e| format!("y_mm {y_mm}, yaw_mrad {yaw_mrad}: {e}"))?;
        serde_json::to_string(&report).map_err(|e| e.to_string())
    })?;
    report.map_err(ContactError::new_err)
}
