//! Scenario types of the vehicle model: longitudinal (the default) or multibody, with the
//! multibody vehicle's bodies and suspension as data.

use serde::{Deserialize, Serialize};

/// Which vehicle model a run uses (`vehicle.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VehicleModel {
    /// One body moving along the track, wheelsets turning on it.
    #[default]
    Longitudinal,
    /// Carbody, bogie frames and wheelsets in 3D on their suspensions, every wheel on its rail.
    Multibody,
}

/// The vehicle section.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vehicle {
    #[serde(default)]
    pub model: VehicleModel,
    /// The multibody vehicle's data, needed with `model = "multibody"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub multibody: Option<MultibodyVehicleData>,
    /// A vehicle without motors held at this speed from the start, whatever the forces on it
    /// (a coach in a dynamics benchmark): no circuit, drives, controller or train, the
    /// wheelsets rolling freely. Multibody model only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub held_speed_kmh: Option<f64>,
}

impl Vehicle {
    /// The held speed in m/s, for a vehicle without motors; `None` for a powered one.
    pub fn held_speed(&self) -> Option<f64> {
        self.held_speed_kmh.map(|v| v / 3.6)
    }
}

/// One rigid body: mass, principal inertias and height of its centre of gravity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyData {
    pub mass_t: f64,
    /// Roll, pitch and yaw inertia about the centre of gravity.
    pub inertia_kgm2: [f64; 3],
    /// Height of the centre of gravity above the rail.
    pub cog_height_m: f64,
}

/// A wheelset: mass and principal inertias (its centre is at its rolling radius).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelsetData {
    pub mass_t: f64,
    /// Roll, spin and yaw inertia about the centre.
    pub inertia_kgm2: [f64; 3],
}

/// A spring–damper acting in the three track directions (x, y, z).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringDamper {
    /// Half the lateral distance between the left and right elements.
    pub lateral_semi_spacing_m: f64,
    /// Height of the elements above the rail.
    pub height_m: f64,
    pub stiffness_n_per_m: [f64; 3],
    pub damping_n_s_per_m: [f64; 3],
}

/// The longitudinal link between carbody and bogie (pivot or traction rod).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TractionLink {
    pub height_m: f64,
    pub stiffness_n_per_m: f64,
}

/// The carbody–bogie turning restraint at the bogie centre: bogie yaw (rotational) stiffness,
/// anti-roll bar and yaw dampers, each per bogie as an equivalent rotational element.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BogieRestraint {
    /// Roll (anti-roll bar), pitch and yaw stiffness between carbody and bogie.
    #[serde(default)]
    pub stiffness_nm_per_rad: [f64; 3],
    /// Roll, pitch and yaw damping (yaw dampers: 2·c·b² for a pair of dampers of c at ±b).
    #[serde(default)]
    pub damping_nm_s_per_rad: [f64; 3],
}

/// The lateral bump stop between carbody and bogie: free play, then a force–deflection curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralBumpStop {
    pub height_m: f64,
    pub free_play_mm: f64,
    /// Points (deflection mm, force N) beyond the free play, both increasing.
    pub curve_mm_n: Vec<[f64; 2]>,
}

/// How each motor hangs in its bogie.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MountingChoice {
    /// Nose-suspended: the motor pivots on its axle's bearings and hangs on the frame by its
    /// nose.
    Nose,
    /// Frame-mounted with a flexible drive: the motor sits on mounts in the frame.
    Frame,
}

/// Each traction motor as a body of `motor_mass_t`, and its mounting's springs
/// (`vehicle.multibody.motor`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorBodyData {
    /// Principal inertias about its centre of gravity: roll, pitch (about the axle's
    /// direction), yaw.
    pub inertia_kgm2: [f64; 3],
    /// From the axle to the centre of gravity, along the track towards the bogie centre.
    pub cog_offset_m: f64,
    pub cog_height_m: f64,
    /// Half the lateral distance between its two bearings on the axle (nose) or its mounts
    /// on the frame (frame).
    pub mount_semi_spacing_m: f64,
    /// Stiffness of the bearings (nose) or mounts (frame) together, in each direction.
    pub mount_stiffness_n_per_m: f64,
    /// Damping of the bearings or mounts together, in each direction.
    pub mount_damping_n_s_per_m: f64,
    /// Vertical stiffness of the nose's hanger on the frame (nose mounting).
    pub nose_stiffness_n_per_m: f64,
    /// Vertical damping of the nose's hanger (nose mounting).
    pub nose_damping_n_s_per_m: f64,
}

/// How the wheel–rail contact points are found (`vehicle.multibody.contact_search`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactSearch {
    /// From a rigid-contact table over the lateral position, built once per run: one point per
    /// wheel, a tread-to-flange jump resolved to one table step.
    #[default]
    Table,
    /// Searched at each wheelset's pose (lateral, vertical, roll, yaw) at every evaluation:
    /// tread and flange at once where both touch; slower.
    Online,
}

/// A two-bogie vehicle: carbody on two bogies, each with `locomotive.wheelsets / 2` wheelsets
/// spread evenly over its wheelbase; primary springs at every axlebox, secondary springs on
/// each side of each bogie, one traction link per bogie, a motor body per wheelset (when
/// `motor_mass_t` is not zero) hung as `motor_mounting`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MultibodyVehicleData {
    pub carbody: BodyData,
    pub bogie_frame: BodyData,
    pub wheelset: WheelsetData,
    /// Mass of each traction motor; zero for a vehicle without motors.
    pub motor_mass_t: f64,
    pub motor_mounting: MountingChoice,
    /// Distance from the axle to the motor's nose (towards the bogie centre), nose mounting.
    pub nose_arm_m: f64,
    /// Each motor as a body.
    pub motor: MotorBodyData,
    pub pivot_distance_m: f64,
    pub bogie_wheelbase_m: f64,
    pub primary: SpringDamper,
    pub secondary: SpringDamper,
    pub traction_link: TractionLink,
    /// Turning restraint of each bogie against the carbody, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bogie_restraint: Option<BogieRestraint>,
    /// Lateral bump stop of each bogie against the carbody, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral_bump_stop: Option<LateralBumpStop>,
    pub coupler_height_m: f64,
    /// Half the length over the buffers, where the train pulls.
    pub coupler_distance_m: f64,
    /// Lateral range of the contact table, ± from the centred wheelset.
    pub contact_range_mm: f64,
    /// Step of the contact table.
    pub contact_step_mm: f64,
    /// Contact points from the table or searched online.
    #[serde(default)]
    pub contact_search: ContactSearch,
    /// Normal contact of the online search's points: a Hertz ellipse at each span's deepest
    /// point, or a semi-Hertzian patch over each span (online search only).
    #[serde(default)]
    pub contact_normal: crate::contact::normal::choice::NormalContactChoice,
    /// Yaw angles of a contact table over yaw as well as lateral position (increasing, at
    /// least two); empty: the table at zero yaw, yaw entering the creepages only.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub contact_table_yaws_mrad: Vec<f64>,
    /// Further suspension elements between named bodies (yaw dampers, extra springs).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub elements: Vec<ElementData>,
}

impl MultibodyVehicleData {
    /// Names of the bodies of this two-bogie vehicle with `wheelsets` wheelsets, in their
    /// order: "carbody", then "bogie 1", its wheelsets and their motors, then "bogie 2" and
    /// its; wheelsets and motors are numbered from 1 front to back, motor k driving wheelset k.
    pub fn body_names(&self, wheelsets: usize) -> Vec<String> {
        let per_bogie = wheelsets / 2;
        let mut names = vec!["carbody".to_string()];
        for b in 0..2 {
            names.push(format!("bogie {}", b + 1));
            let numbers = (1..=per_bogie).map(|k| b * per_bogie + k);
            names.extend(numbers.clone().map(|n| format!("wheelset {n}")));
            if self.has_motors() {
                names.extend(numbers.map(|n| format!("motor {n}")));
            }
        }
        names
    }

    /// Whether the vehicle has motor bodies (`motor_mass_t` above zero).
    pub fn has_motors(&self) -> bool {
        self.motor_mass_t > 0.0
    }
}

/// A suspension element between two named bodies, acting at one point: springs and dampers
/// along the track directions (x, y, z of the first body's frame) and about them. Its force
/// on the second body is −K d − C ḋ, d the second body's displacement at the point relative
/// to the first's; at rest it carries its share of the static load (a preload).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementData {
    /// Name, for messages.
    pub name: String,
    /// The two bodies it joins, by name (see [`MultibodyVehicleData::body_names`]).
    pub between: [String; 2],
    /// Attachment point, vehicle axes: x forward from the vehicle centre, y left, z above
    /// the rail.
    pub point_m: [f64; 3],
    #[serde(default)]
    pub stiffness_n_per_m: [f64; 3],
    #[serde(default)]
    pub damping_n_s_per_m: [f64; 3],
    /// About x (roll), y (pitch), z (yaw).
    #[serde(default)]
    pub rotational_stiffness_nm_per_rad: [f64; 3],
    #[serde(default)]
    pub rotational_damping_nm_s_per_rad: [f64; 3],
}
