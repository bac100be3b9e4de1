//! The multibody vehicle of a scenario: a carbody on two bogies, each with its wheelsets, its
//! primary and secondary springs, traction link and motors, from `vehicle.multibody`.

use nalgebra::Vector3;

use super::body::{BodyKind, RigidBody};
use super::bump_stop::BumpStop;
use super::suspension::Suspension;
use super::vehicle::{MultibodyVehicle, VehicleError, WheelsetDrive};
use super::wheel_rail::WheelRail;
use crate::contact::geometry::{ContactGeometry, ContactTable, GeometryError, YawContactTable};
use crate::contact::normal::choice::{NormalContactChoice, DEFAULT_SEMI_HERTZ_STRIPS};
use crate::contact::normal::Material;
use crate::contact::profile::{
    s1002, uic60, Profile, ProfileError, S1002Params, TrackGauge, WheelsetDims,
};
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
    Profile(#[from] ProfileError),
    /// An element of `vehicle.multibody.elements` names a body the vehicle does not have.
    #[error(
        "vehicle.multibody.elements[{index}].between: \"{name}\" is not a body of this vehicle"
    )]
    UnknownBody {
        /// Index of the element in the list.
        index: usize,
        /// The name it gives.
        name: String,
    },
}

/// A body of `mass_t` and inertias at `centre` (vehicle axes).
fn rigid(
    name: String,
    kind: BodyKind,
    mass_t: f64,
    inertia: [f64; 3],
    centre: [f64; 3],
) -> RigidBody {
    RigidBody {
        name,
        kind,
        mass: mass_t * 1000.0,
        inertia: Vector3::from(inertia),
        centre: Vector3::from(centre),
    }
}

fn body(name: String, kind: BodyKind, data: &BodyData, x: f64) -> RigidBody {
    rigid(
        name,
        kind,
        data.mass_t,
        data.inertia_kgm2,
        [x, 0.0, data.cog_height_m],
    )
}

/// An element named `name` joining `a` to `b` at `point` (vehicle axes) with springs of
/// `stiffness` and dampers of `damping` along x, y, z, nothing else.
pub(super) fn element_at(
    name: String,
    a: usize,
    b: usize,
    point: [f64; 3],
    stiffness: [f64; 3],
    damping: [f64; 3],
) -> Suspension {
    Suspension {
        name,
        body_a: a,
        body_b: b,
        point: Vector3::from(point),
        stiffness: Vector3::from(stiffness),
        damping: Vector3::from(damping),
        rotational_stiffness: Vector3::zeros(),
        rotational_damping: Vector3::zeros(),
        bump_stop: None,
        preload: Vector3::zeros(),
        moment_preload: Vector3::zeros(),
    }
}

/// An element of `spring` named `name` joining `a` to `b` at the point (x, y, spring height).
fn element(name: String, a: usize, b: usize, x: f64, y: f64, spring: &SpringDamper) -> Suspension {
    element_at(
        name,
        a,
        b,
        [x, y, spring.height_m],
        spring.stiffness_n_per_m,
        spring.damping_n_s_per_m,
    )
}

/// A left and a right element of `spring` joining `a` to `b` at x.
fn pair(name: &str, a: usize, b: usize, x: f64, spring: &SpringDamper) -> [Suspension; 2] {
    [("left", 1.0), ("right", -1.0)].map(|(side, sign)| {
        let y = sign * spring.lateral_semi_spacing_m;
        element(format!("{name} {side}"), a, b, x, y, spring)
    })
}

/// Motor `number` driving the wheelset `w` at axle position x (its bogie's frame `frame`,
/// centred at `centre`), its body and the elements that hang it: nose-suspended, its bearings
/// on the axle (stiff in every direction and in roll and yaw, free in pitch) and its nose on
/// the frame `nose_arm_m` towards the bogie centre (vertical); frame-mounted, its mounts in
/// the frame (stiff in every direction and rotation). Rotational stiffness and damping are
/// those of the two bearings or mounts at ±`mount_semi_spacing_m`, k l² and c l².
fn motor(
    m: &MultibodyVehicleData,
    number: usize,
    (w, frame): (usize, usize),
    (x, centre): (f64, f64),
    radius: f64,
    housing: usize,
) -> (RigidBody, Vec<Suspension>) {
    let data = &m.motor;
    let towards_centre = if x > centre { -1.0 } else { 1.0 };
    let cog = [
        x + towards_centre * data.cog_offset_m,
        0.0,
        data.cog_height_m,
    ];
    let body = rigid(
        format!("motor {number}"),
        BodyKind::Motor,
        m.motor_mass_t,
        data.inertia_kgm2,
        cog,
    );
    let (k, c) = (data.mount_stiffness_n_per_m, data.mount_damping_n_s_per_m);
    let lever = data.mount_semi_spacing_m.powi(2);
    let mount = |name: String, a: usize, point: [f64; 3], pitch: f64| {
        let mut e = element_at(name, a, housing, point, [k; 3], [c; 3]);
        e.rotational_stiffness = Vector3::new(k * lever, pitch * k * lever, k * lever);
        e.rotational_damping = Vector3::new(c * lever, pitch * c * lever, c * lever);
        e
    };
    let elements = match m.motor_mounting {
        MountingChoice::Nose => {
            let bearings = mount(format!("motor bearings {number}"), w, [x, 0.0, radius], 0.0);
            let nose_point = [x + towards_centre * m.nose_arm_m, 0.0, data.cog_height_m];
            let nose = element_at(
                format!("motor nose {number}"),
                frame,
                housing,
                nose_point,
                [0.0, 0.0, data.nose_stiffness_n_per_m],
                [0.0, 0.0, data.nose_damping_n_s_per_m],
            );
            vec![bearings, nose]
        }
        MountingChoice::Frame => vec![mount(format!("motor mounts {number}"), frame, cog, 1.0)],
    };
    (body, elements)
}

/// The turning restraint of bogie `b` (frame body `frame`, centred at x) against the carbody.
fn bogie_restraint(m: &MultibodyVehicleData, b: usize, frame: usize, x: f64) -> Option<Suspension> {
    let r = m.bogie_restraint.as_ref()?;
    let point = [x, 0.0, m.secondary.height_m];
    let name = format!("bogie restraint {}", b + 1);
    let mut e = element_at(name, 0, frame, point, [0.0; 3], [0.0; 3]);
    e.rotational_stiffness = Vector3::from(r.stiffness_nm_per_rad);
    e.rotational_damping = Vector3::from(r.damping_nm_s_per_rad);
    Some(e)
}

/// The lateral bump stop of bogie `b` (frame body `frame`, centred at x) against the carbody.
fn bump_stop(m: &MultibodyVehicleData, b: usize, frame: usize, x: f64) -> Option<Suspension> {
    let stop = m.lateral_bump_stop.as_ref()?;
    let point = [x, 0.0, stop.height_m];
    let name = format!("lateral bump stop {}", b + 1);
    let mut e = element_at(name, 0, frame, point, [0.0; 3], [0.0; 3]);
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

/// The elements of `vehicle.multibody.elements`, their bodies found by name among `bodies`.
fn listed_elements(
    m: &MultibodyVehicleData,
    bodies: &[RigidBody],
) -> Result<Vec<Suspension>, MultibodyBuildError> {
    let index_of = |index: usize, name: &str| {
        bodies
            .iter()
            .position(|b| b.name == name)
            .ok_or_else(|| MultibodyBuildError::UnknownBody {
                index,
                name: name.to_string(),
            })
    };
    m.elements
        .iter()
        .enumerate()
        .map(|(index, e)| {
            let (a, b) = (
                index_of(index, &e.between[0])?,
                index_of(index, &e.between[1])?,
            );
            let name = e.name.clone();
            let (k, c) = (e.stiffness_n_per_m, e.damping_n_s_per_m);
            let mut element = element_at(name, a, b, e.point_m, k, c);
            element.rotational_stiffness = Vector3::from(e.rotational_stiffness_nm_per_rad);
            element.rotational_damping = Vector3::from(e.rotational_damping_nm_s_per_rad);
            Ok(element)
        })
        .collect()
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

/// The wheelsets of each of the multibody vehicle's two bogies, front to back.
pub fn wheelsets_per_bogie(s: &Scenario) -> usize {
    s.locomotive.wheelsets / 2
}

/// The wheel and the rail profile of every multibody vehicle, each in its own profile
/// coordinates (no scenario key chooses them).
#[derive(Debug, Clone)]
pub struct WheelRailProfiles {
    /// The wheels' profile: S1002 with its default parameters.
    pub wheel: Profile,
    /// The rails' profile: UIC60, upright (the contact inclines it at 1:40).
    pub rail: Profile,
}

/// The profiles the multibody vehicle's contact is built from.
pub fn wheel_rail_profiles() -> Result<WheelRailProfiles, ProfileError> {
    Ok(WheelRailProfiles {
        wheel: s1002::wheel(&S1002Params::default())?,
        rail: uic60::rail(),
    })
}

/// The contact of the scenario's wheelsets: S1002 on UIC60 1:40, standard gauge, the
/// locomotive's wheel radius, the adhesion section's Polach law, points from the table (over
/// yaw too, with `contact_table_yaws_mrad`; semi-Hertzian patches for a wheel pressed to its
/// flange past the table's fold) or searched online.
fn contact(s: &Scenario, m: &MultibodyVehicleData) -> Result<WheelRail, MultibodyBuildError> {
    let radius = s.locomotive.wheel_diameter_m / 2.0;
    let WheelRailProfiles { wheel, rail } = wheel_rail_profiles()?;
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
    // The table's own copy of the profiles for its flange patches (the online search owns
    // `geometry` itself).
    let flanges = || geometry.clone().into_owned();
    Ok(match m.contact_search {
        ContactSearch::Table if m.contact_table_yaws_mrad.is_empty() => {
            contact.with_semi_hertzian_flanges(flanges(), DEFAULT_SEMI_HERTZ_STRIPS)
        }
        ContactSearch::Table => {
            let yaws: Vec<f64> = m.contact_table_yaws_mrad.iter().map(|y| y * 1e-3).collect();
            let step = m.contact_step_mm * 1e-3;
            let tables = YawContactTable::from_geometry(&geometry, &yaws, -range, range, step)?;
            contact
                .with_yaw_table(tables)
                .with_semi_hertzian_flanges(flanges(), DEFAULT_SEMI_HERTZ_STRIPS)
        }
        ContactSearch::Online => {
            let contact = contact.with_online_search(geometry.into_owned());
            match m.contact_normal {
                NormalContactChoice::Hertz => contact,
                NormalContactChoice::SemiHertzian => {
                    contact.with_semi_hertzian_patches(DEFAULT_SEMI_HERTZ_STRIPS)
                }
            }
        }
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
    let per_bogie = wheelsets_per_bogie(s);
    let mut bodies = vec![body("carbody".into(), BodyKind::Carbody, &m.carbody, 0.0)];
    let mut elements = Vec::new();
    let mut drives = Vec::new();
    let mut wheelsets = 0;
    // A vehicle held at speed has no drives: its wheelsets roll freely.
    let powered = s.vehicle.held_speed_kmh.is_none();
    let half_pivot = 0.5 * m.pivot_distance_m;
    for (b, centre) in [half_pivot, -half_pivot].into_iter().enumerate() {
        let frame = bodies.len();
        bodies.push(body(
            format!("bogie {}", b + 1),
            BodyKind::Frame,
            &m.bogie_frame,
            centre,
        ));
        elements.extend(pair(
            &format!("secondary {}", b + 1),
            0,
            frame,
            centre,
            &m.secondary,
        ));
        let link = [m.traction_link.stiffness_n_per_m, 0.0, 0.0];
        let point = [centre, 0.0, m.traction_link.height_m];
        let name = format!("traction link {}", b + 1);
        elements.push(element_at(name, 0, frame, point, link, [0.0; 3]));
        elements.extend(bogie_restraint(m, b, frame, centre));
        elements.extend(bump_stop(m, b, frame, centre));
        let axles = axle_positions(centre, per_bogie, m.bogie_wheelbase_m);
        let first = bodies.len();
        for (k, &x) in axles.iter().enumerate() {
            let number = wheelsets + k + 1;
            bodies.push(rigid(
                format!("wheelset {number}"),
                BodyKind::Wheelset,
                m.wheelset.mass_t,
                m.wheelset.inertia_kgm2,
                [x, 0.0, radius],
            ));
            elements.extend(pair(
                &format!("primary {number}"),
                frame,
                first + k,
                x,
                &m.primary,
            ));
        }
        for (k, &x) in axles.iter().enumerate().filter(|_| m.has_motors()) {
            let (w, housing) = (first + k, bodies.len());
            let (motor, hanging) = motor(
                m,
                wheelsets + k + 1,
                (w, frame),
                (x, centre),
                radius,
                housing,
            );
            bodies.push(motor);
            elements.extend(hanging);
            if powered {
                drives.push(WheelsetDrive {
                    wheelset: w,
                    housing,
                });
            }
        }
        wheelsets += axles.len();
    }
    elements.extend(listed_elements(m, &bodies)?);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::ElementData;
    use crate::vehicle::multibody::{
        settle, StraightTrack, VehicleEvaluation, VehicleLoads, VehicleState,
    };

    fn multibody_scenario() -> Scenario {
        let text = "[vehicle]\nmodel = \"multibody\"\n";
        Scenario::from_sources(Some(("test".into(), text)), &[]).unwrap()
    }

    /// The secondary springs of both bogies as listed elements of `stiffness` per side.
    fn secondary_as_elements(m: &MultibodyVehicleData, stiffness: [f64; 3]) -> Vec<ElementData> {
        let mut listed = Vec::new();
        for (b, x) in [(1, 0.5), (2, -0.5)] {
            for side in [1.0, -1.0] {
                listed.push(ElementData {
                    name: format!("extra secondary {b} {side}"),
                    between: ["carbody".into(), format!("bogie {b}")],
                    point_m: [
                        x * m.pivot_distance_m,
                        side * m.secondary.lateral_semi_spacing_m,
                        m.secondary.height_m,
                    ],
                    stiffness_n_per_m: stiffness,
                    damping_n_s_per_m: [0.0; 3],
                    rotational_stiffness_nm_per_rad: [0.0; 3],
                    rotational_damping_nm_s_per_rad: [0.0; 3],
                })
            }
        }
        listed
    }

    /// The vehicle of `s` settled at rest, displaced by `shift` and evaluated there without
    /// drive torques.
    fn evaluated(
        s: &Scenario,
        shift: impl Fn(&mut VehicleState),
    ) -> (MultibodyVehicle, VehicleEvaluation) {
        let mut vehicle = from_scenario(s).unwrap();
        let mut state = settle(&mut vehicle, &StraightTrack, 0.0).unwrap();
        shift(&mut state);
        let zeros = vec![0.0; vehicle.drives().len()];
        let loads = VehicleLoads {
            drive_torque: &zeros,
            drive_inertia: &zeros,
            ..VehicleLoads::default()
        };
        let mut out = VehicleEvaluation::default();
        vehicle.evaluate(&StraightTrack, &state, &loads, &mut out);
        (vehicle, out)
    }

    /// Body accelerations of `vehicle` settled at rest, then displaced by `shift`.
    fn accelerations(s: &Scenario, shift: impl Fn(&mut VehicleState)) -> Vec<[f64; 6]> {
        evaluated(s, shift).1.rates.iter().map(|r| r.u).collect()
    }

    #[test]
    fn at_rest_each_nose_carries_the_share_of_its_motors_weight_its_centre_of_gravity_gives() {
        // About the axle: F_nose · arm = m g · cog_offset, the bearings carry the rest.
        let s = multibody_scenario();
        let m = s.vehicle.multibody.as_ref().unwrap();
        let (vehicle, out) = evaluated(&s, |_| {});
        let weight = 1000.0 * m.motor_mass_t * crate::track::GRAVITY;
        let share = m.motor.cog_offset_m / m.nose_arm_m;
        let lift = |name: String| {
            let e = vehicle.suspensions().iter().position(|e| e.name == name);
            out.elements[e.unwrap()].force.z
        };
        for j in 1..=4 {
            let (nose, bearings) = (
                lift(format!("motor nose {j}")),
                lift(format!("motor bearings {j}")),
            );
            assert!(
                (nose / (share * weight) - 1.0).abs() < 1e-6,
                "motor {j}: nose {nose:.1} N, expected {:.1} N",
                share * weight
            );
            assert!(((nose + bearings) / weight - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn the_bodies_carry_the_names_the_scenario_lists() {
        let s = multibody_scenario();
        let vehicle = from_scenario(&s).unwrap();
        let built: Vec<&str> = vehicle.bodies().iter().map(|b| b.name.as_str()).collect();
        assert_eq!(
            built,
            s.vehicle
                .multibody
                .as_ref()
                .unwrap()
                .body_names(s.locomotive.wheelsets)
        );
    }

    #[test]
    fn a_listed_element_is_a_spring_in_parallel_with_the_sections_own() {
        // Secondary springs of k per side plus listed elements of k at the same points are
        // the vehicle with secondary springs of 2k: at rest and displaced, the same forces.
        let mut listed = multibody_scenario();
        let m = listed.vehicle.multibody.as_mut().unwrap();
        let k = m.secondary.stiffness_n_per_m;
        m.elements = secondary_as_elements(m, k);
        let mut doubled = multibody_scenario();
        let d = doubled.vehicle.multibody.as_mut().unwrap();
        d.secondary.stiffness_n_per_m = k.map(|k| 2.0 * k);
        let shift = |state: &mut VehicleState| {
            state.bodies[0].q[1] += 4e-3;
            state.bodies[0].q[3] += 2e-3;
            state.bodies[1].q[5] += 1e-3;
        };
        let (a, b) = (
            accelerations(&listed, shift),
            accelerations(&doubled, shift),
        );
        let scale = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(scale > 1e-2, "the shift moves the bodies: {scale}");
        for (i, (x, y)) in a.iter().zip(&b).enumerate() {
            for k in 0..6 {
                assert!(
                    (x[k] - y[k]).abs() <= 1e-9 * scale,
                    "body {i} coordinate {k}: {} and {}",
                    x[k],
                    y[k]
                );
            }
        }
    }

    #[test]
    fn an_element_naming_a_missing_body_is_an_error_not_a_panic() {
        let mut s = multibody_scenario();
        let m = s.vehicle.multibody.as_mut().unwrap();
        let mut listed = secondary_as_elements(m, [0.0, 0.0, 1.0e5]);
        listed[2].between[1] = "bogie 3".into();
        m.elements = listed;
        let message = from_scenario(&s).unwrap_err().to_string();
        assert_eq!(
            message,
            "vehicle.multibody.elements[2].between: \"bogie 3\" is not a body of this vehicle"
        );
    }
}
