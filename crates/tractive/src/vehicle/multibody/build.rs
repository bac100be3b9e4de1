//! The multibody vehicle of a scenario: a carbody on two bogies, each with its wheelsets, its
//! primary and secondary springs, traction link and motors, from `vehicle.multibody`.

use nalgebra::Vector3;

use super::body::{BodyKind, RigidBody};
use super::bump_stop::BumpStop;
use super::suspension::Suspension;
use super::vehicle::{MotorMounting, MultibodyVehicle, VehicleError, WheelsetDrive};
use super::wheel_rail::WheelRail;
use crate::contact::geometry::{ContactGeometry, ContactTable, GeometryError};
use crate::contact::normal::Material;
use crate::contact::profile::{s1002, uic60, S1002Params, TrackGauge, WheelsetDims};
use crate::contact::tangential::choice::{CreepLawChoice, CreepLawError};
use crate::scenario::{
    BodyData, ContactSearch, MountingChoice, MultibodyVehicleData, Scenario, SpringDamper,
};

/// Why the scenario's multibody vehicle cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum MultibodyBuildError {
    /// No `vehicle.multibody` section.
    #[error("vehicle.multibody: the multibody model needs this section")]
    Missing,
    /// The contact table could not be built.
    #[error("vehicle.multibody: the contact table cannot be built: {0}")]
    Contact(#[from] GeometryError),
    /// The creep law is not valid.
    #[error("adhesion.{0}")]
    CreepLaw(#[from] CreepLawError),
    /// The bodies and elements do not fit together.
    #[error("vehicle.multibody: {0}")]
    Vehicle(#[from] VehicleError),
    /// A profile could not be made.
    #[error("vehicle.multibody: the wheel profile cannot be made: {0}")]
    Profile(#[from] crate::contact::profile::ProfileError),
}

/// A body of `mass_t` (plus `extra_kg`) and inertias at `centre` (vehicle axes).
fn rigid(
    name: String,
    kind: BodyKind,
    mass_t: f64,
    inertia: [f64; 3],
    extra_kg: f64,
    centre: [f64; 3],
) -> RigidBody {
    RigidBody {
        name,
        kind,
        mass: mass_t * 1000.0 + extra_kg,
        inertia: Vector3::from(inertia),
        centre: Vector3::from(centre),
    }
}

fn body(name: String, kind: BodyKind, data: &BodyData, extra_kg: f64, x: f64) -> RigidBody {
    rigid(
        name,
        kind,
        data.mass_t,
        data.inertia_kgm2,
        extra_kg,
        [x, 0.0, data.cog_height_m],
    )
}

/// An element of `spring` named `name` joining `a` to `b` at the point (x, y, spring height).
fn element(name: String, a: usize, b: usize, x: f64, y: f64, spring: &SpringDamper) -> Suspension {
    Suspension {
        name,
        body_a: a,
        body_b: b,
        point: Vector3::new(x, y, spring.height_m),
        stiffness: Vector3::from(spring.stiffness_n_per_m),
        damping: Vector3::from(spring.damping_n_s_per_m),
        rotational_stiffness: Vector3::zeros(),
        rotational_damping: Vector3::zeros(),
        bump_stop: None,
        preload: Vector3::zeros(),
        moment_preload: Vector3::zeros(),
    }
}

/// A left and a right element of `spring` joining `a` to `b` at x.
fn pair(name: &str, a: usize, b: usize, x: f64, spring: &SpringDamper) -> [Suspension; 2] {
    [("left", 1.0), ("right", -1.0)].map(|(side, sign)| {
        let y = sign * spring.lateral_semi_spacing_m;
        element(format!("{name} {side}"), a, b, x, y, spring)
    })
}

/// The turning restraint of bogie `b` (frame body `frame`, centred at x) against the carbody.
fn bogie_restraint(m: &MultibodyVehicleData, b: usize, frame: usize, x: f64) -> Option<Suspension> {
    let r = m.bogie_restraint.as_ref()?;
    let none = SpringDamper {
        lateral_semi_spacing_m: 0.0,
        height_m: m.secondary.height_m,
        stiffness_n_per_m: [0.0; 3],
        damping_n_s_per_m: [0.0; 3],
    };
    let mut e = element(
        format!("bogie restraint {}", b + 1),
        0,
        frame,
        x,
        0.0,
        &none,
    );
    e.rotational_stiffness = Vector3::from(r.stiffness_nm_per_rad);
    e.rotational_damping = Vector3::from(r.damping_nm_s_per_rad);
    Some(e)
}

/// The lateral bump stop of bogie `b` (frame body `frame`, centred at x) against the carbody.
fn bump_stop(m: &MultibodyVehicleData, b: usize, frame: usize, x: f64) -> Option<Suspension> {
    let stop = m.lateral_bump_stop.as_ref()?;
    let none = SpringDamper {
        lateral_semi_spacing_m: 0.0,
        height_m: stop.height_m,
        stiffness_n_per_m: [0.0; 3],
        damping_n_s_per_m: [0.0; 3],
    };
    let mut e = element(
        format!("lateral bump stop {}", b + 1),
        0,
        frame,
        x,
        0.0,
        &none,
    );
    e.bump_stop = Some(BumpStop {
        clearance: stop.free_play_mm * 1e-3,
        curve: stop
            .curve_mm_n
            .iter()
            .map(|&[d, f]| (d * 1e-3, f))
            .collect(),
    });
    Some(e)
}

/// Longitudinal positions of the wheelsets of a bogie centred at `centre` (m), front first.
fn axle_positions(centre: f64, per_bogie: usize, wheelbase: f64) -> Vec<f64> {
    if per_bogie == 1 {
        return vec![centre];
    }
    let pitch = wheelbase / (per_bogie - 1) as f64;
    (0..per_bogie)
        .map(|k| centre + 0.5 * wheelbase - k as f64 * pitch)
        .collect()
}

/// The contact of the scenario's wheelsets: S1002 on UIC60 1:40, standard gauge, the
/// locomotive's wheel radius, the adhesion section's Polach law, points from the table or
/// searched online.
fn contact(s: &Scenario, m: &MultibodyVehicleData) -> Result<WheelRail, MultibodyBuildError> {
    let radius = s.locomotive.wheel_diameter_m / 2.0;
    let wheel = s1002::wheel(&S1002Params::default())?;
    let rail = uic60::rail();
    let dims = WheelsetDims {
        nominal_rolling_radius: radius,
        ..WheelsetDims::default()
    };
    let range = m.contact_range_mm * 1e-3;
    let geometry = ContactGeometry::new(&wheel, &rail, &TrackGauge::default(), &dims)?;
    let table = ContactTable::from_geometry(&geometry, -range, range, m.contact_step_mm * 1e-3)?;
    let law = CreepLawChoice::Polach(s.adhesion.polach());
    let contact = WheelRail::new(
        table,
        radius,
        Material::steel(),
        law,
        s.adhesion.regularisation_speed_m_s,
    )?;
    Ok(match m.contact_search {
        ContactSearch::Table => contact,
        ContactSearch::Online => contact.with_online_search(geometry.into_owned()),
    })
}

/// Builds the multibody vehicle of a validated scenario; the wheelsets come front to back
/// in the order of the longitudinal model's wheelsets (wheelset 1 leads). A vehicle held at
/// speed (`vehicle.held_speed_kmh`) gets no drives and a prescribed speed.
pub fn from_scenario(s: &Scenario) -> Result<MultibodyVehicle, MultibodyBuildError> {
    let m = s
        .vehicle
        .multibody
        .as_ref()
        .ok_or(MultibodyBuildError::Missing)?;
    let radius = s.locomotive.wheel_diameter_m / 2.0;
    let per_bogie = s.locomotive.wheelsets / 2;
    let motor = m.motor_mass_t * 1000.0;
    let (on_axle, on_frame) = match m.motor_mounting {
        MountingChoice::Nose => (0.5 * motor, 0.5 * motor),
        MountingChoice::Frame => (0.0, motor),
    };
    let mut bodies = vec![body(
        "carbody".into(),
        BodyKind::Carbody,
        &m.carbody,
        0.0,
        0.0,
    )];
    let mut elements = Vec::new();
    let mut drives = Vec::new();
    let mut wheelsets = 0;
    // A vehicle held at speed has no motors: its wheelsets roll freely.
    let powered = s.vehicle.held_speed_kmh.is_none();
    let half_pivot = 0.5 * m.pivot_distance_m;
    for (b, centre) in [half_pivot, -half_pivot].into_iter().enumerate() {
        let frame = bodies.len();
        bodies.push(body(
            format!("bogie {}", b + 1),
            BodyKind::Frame,
            &m.bogie_frame,
            on_frame * per_bogie as f64,
            centre,
        ));
        elements.extend(pair(
            &format!("secondary {}", b + 1),
            0,
            frame,
            centre,
            &m.secondary,
        ));
        let link = SpringDamper {
            lateral_semi_spacing_m: 0.0,
            height_m: m.traction_link.height_m,
            stiffness_n_per_m: [m.traction_link.stiffness_n_per_m, 0.0, 0.0],
            damping_n_s_per_m: [0.0; 3],
        };
        let name = format!("traction link {}", b + 1);
        elements.push(element(name, 0, frame, centre, 0.0, &link));
        elements.extend(bogie_restraint(m, b, frame, centre));
        elements.extend(bump_stop(m, b, frame, centre));
        for x in axle_positions(centre, per_bogie, m.bogie_wheelbase_m) {
            let w = bodies.len();
            let number = wheelsets + 1;
            bodies.push(rigid(
                format!("wheelset {number}"),
                BodyKind::Wheelset,
                m.wheelset.mass_t,
                m.wheelset.inertia_kgm2,
                on_axle,
                [x, 0.0, radius],
            ));
            elements.extend(pair(&format!("primary {number}"), frame, w, x, &m.primary));
            wheelsets += 1;
            if !powered {
                continue;
            }
            let towards_centre = if x > centre { -1.0 } else { 1.0 };
            drives.push(WheelsetDrive {
                wheelset: w,
                frame,
                mounting: match m.motor_mounting {
                    MountingChoice::Nose => MotorMounting::Nose {
                        arm: towards_centre * m.nose_arm_m,
                    },
                    MountingChoice::Frame => MotorMounting::Frame,
                },
            });
        }
    }
    let coupler = Vector3::new(-m.coupler_distance_m, 0.0, m.coupler_height_m);
    Ok(MultibodyVehicle::new(
        bodies,
        elements,
        contact(s, m)?,
        drives,
        coupler,
        !powered,
    )?)
}
