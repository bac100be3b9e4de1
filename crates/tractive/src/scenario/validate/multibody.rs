//! The rules of the multibody vehicle's data (`vehicle.multibody`, `vehicle.held_speed_kmh`).

use super::{Checker, Limit};
use crate::scenario::{MultibodyVehicleData, Scenario};

/// Mass of a carbody, bogie frame or wheelset: (0, 200] t.
const BODY_MASS: Limit = Limit {
    quantity: "body mass",
    min: 0.0,
    min_allowed: false,
    max: 200.0e3,
    display_unit: ("t", 1.0e-3),
    reason: "the heaviest carbodies have about 120 t",
};

/// Principal inertia of a body: (0, 10⁸] kg·m².
const BODY_INERTIA: Limit = Limit {
    quantity: "moment of inertia",
    min: 0.0,
    min_allowed: false,
    max: 1.0e8,
    display_unit: ("kg·m²", 1.0),
    reason: "a 30 m carbody of 120 t has about 10⁷ kg·m² in pitch and yaw",
};

/// Height of a centre of gravity or a spring above the rail: [0, 5] m.
const HEIGHT: Limit = Limit {
    quantity: "height above the rail",
    min: 0.0,
    min_allowed: true,
    max: 5.0,
    display_unit: ("m", 1.0),
    reason: "no loading gauge reaches 5 m above the rail",
};

/// Half the lateral spacing of a pair of springs: (0, 2] m.
const SEMI_SPACING: Limit = Limit {
    quantity: "half spacing",
    min: 0.0,
    min_allowed: false,
    max: 2.0,
    display_unit: ("m", 1.0),
    reason: "half the widest loading gauge is about 1.7 m",
};

/// Stiffness of a suspension spring in one direction: [0, 10¹⁰] N/m.
const SPRING_STIFFNESS: Limit = Limit {
    quantity: "spring stiffness",
    min: 0.0,
    min_allowed: true,
    max: 1.0e10,
    display_unit: ("N/m", 1.0),
    reason: "suspension springs are 10⁵ to 10⁸ N/m",
};

/// Damping of a suspension damper in one direction: [0, 10⁸] N·s/m.
const DAMPING: Limit = Limit {
    quantity: "damping",
    min: 0.0,
    min_allowed: true,
    max: 1.0e8,
    display_unit: ("N·s/m", 1.0),
    reason: "suspension dampers are 10³ to 10⁶ N·s/m",
};

/// Height of the coupler above the rail: (0, 3] m.
const COUPLER_HEIGHT: Limit = Limit {
    quantity: "coupler height",
    min: 0.0,
    min_allowed: false,
    max: 3.0,
    display_unit: ("m", 1.0),
    reason: "buffers and couplers stand about 1.06 m above the rail",
};

/// The multibody vehicle's data, read only with `vehicle.model = "multibody"`.
pub(super) fn check(c: &mut Checker, s: &Scenario) {
    if s.vehicle.model != crate::scenario::VehicleModel::Multibody {
        if let Some(v) = s.vehicle.held_speed_kmh {
            c.fail(
                "vehicle.held_speed_kmh",
                "needs vehicle.model = \"multibody\" (the longitudinal model has its motors)",
                v,
            );
        }
        return;
    }
    if let Some(v) = s.vehicle.held_speed_kmh {
        if c.finite("vehicle.held_speed_kmh", v) && !(v > 0.0 && v <= 500.0) {
            c.fail(
                "vehicle.held_speed_kmh",
                "must be > 0 and at most 500 km/h",
                v,
            );
        }
    }
    let Some(m) = &s.vehicle.multibody else {
        c.fail(
            "vehicle.multibody",
            "is needed with vehicle.model = \"multibody\"",
            "none",
        );
        return;
    };
    if s.adhesion.model != crate::scenario::AdhesionModel::Polach {
        c.fail(
            "adhesion.model",
            "must be \"polach\" with the multibody vehicle (its wheels creep)",
            "ideal",
        );
    }
    let p = "vehicle.multibody";
    let bodies = [
        (
            "carbody",
            m.carbody.mass_t,
            m.carbody.inertia_kgm2,
            Some(m.carbody.cog_height_m),
        ),
        (
            "bogie_frame",
            m.bogie_frame.mass_t,
            m.bogie_frame.inertia_kgm2,
            Some(m.bogie_frame.cog_height_m),
        ),
        ("wheelset", m.wheelset.mass_t, m.wheelset.inertia_kgm2, None),
    ];
    for (name, mass, inertia, height) in bodies {
        c.positive_within(&format!("{p}.{name}.mass_t"), mass, 1e3, &BODY_MASS);
        for (i, v) in inertia.iter().enumerate() {
            c.positive_within(
                &format!("{p}.{name}.inertia_kgm2[{i}]"),
                *v,
                1.0,
                &BODY_INERTIA,
            );
        }
        if let Some(h) = height {
            c.positive_within(&format!("{p}.{name}.cog_height_m"), h, 1.0, &HEIGHT);
        }
    }
    check_motors(c, m, s.vehicle.held_speed_kmh.is_none());
    c.positive(&format!("{p}.bogie_wheelbase_m"), m.bogie_wheelbase_m);
    c.positive_within(
        &format!("{p}.coupler_height_m"),
        m.coupler_height_m,
        1.0,
        &COUPLER_HEIGHT,
    );
    c.non_negative(&format!("{p}.coupler_distance_m"), m.coupler_distance_m);
    if c.finite(&format!("{p}.pivot_distance_m"), m.pivot_distance_m)
        && m.pivot_distance_m <= m.bogie_wheelbase_m
    {
        c.fail(
            &format!("{p}.pivot_distance_m"),
            "must exceed the bogie wheelbase (the bogies would overlap)",
            m.pivot_distance_m,
        );
    }
    for (name, spring) in [("primary", &m.primary), ("secondary", &m.secondary)] {
        c.positive_within(
            &format!("{p}.{name}.lateral_semi_spacing_m"),
            spring.lateral_semi_spacing_m,
            1.0,
            &SEMI_SPACING,
        );
        c.non_negative_within(
            &format!("{p}.{name}.height_m"),
            spring.height_m,
            1.0,
            &HEIGHT,
        );
        for (i, v) in spring.stiffness_n_per_m.iter().enumerate() {
            let path = format!("{p}.{name}.stiffness_n_per_m[{i}]");
            c.non_negative_within(&path, *v, 1.0, &SPRING_STIFFNESS);
        }
        for (i, v) in spring.damping_n_s_per_m.iter().enumerate() {
            let path = format!("{p}.{name}.damping_n_s_per_m[{i}]");
            c.non_negative_within(&path, *v, 1.0, &DAMPING);
        }
    }
    c.non_negative(
        &format!("{p}.traction_link.height_m"),
        m.traction_link.height_m,
    );
    let link = m.traction_link.stiffness_n_per_m;
    if c.finite(&format!("{p}.traction_link.stiffness_n_per_m"), link)
        && !(link > 0.0 || (link == 0.0 && m.secondary.stiffness_n_per_m[0] > 0.0))
    {
        c.fail(
            &format!("{p}.traction_link.stiffness_n_per_m"),
            "must be > 0, or 0 when the secondary springs hold the bogie longitudinally \
             (secondary.stiffness_n_per_m[0] > 0)",
            link,
        );
    }
    if let Some(r) = &m.bogie_restraint {
        for (i, v) in r.stiffness_nm_per_rad.iter().enumerate() {
            c.non_negative(
                &format!("{p}.bogie_restraint.stiffness_nm_per_rad[{i}]"),
                *v,
            );
        }
        for (i, v) in r.damping_nm_s_per_rad.iter().enumerate() {
            c.non_negative(
                &format!("{p}.bogie_restraint.damping_nm_s_per_rad[{i}]"),
                *v,
            );
        }
    }
    if let Some(stop) = &m.lateral_bump_stop {
        let q = format!("{p}.lateral_bump_stop");
        c.non_negative(&format!("{q}.height_m"), stop.height_m);
        c.non_negative(&format!("{q}.free_play_mm"), stop.free_play_mm);
        if stop.curve_mm_n.is_empty() {
            c.fail(
                &format!("{q}.curve_mm_n"),
                "needs at least one (deflection mm, force N) point",
                0.0,
            );
        }
        let mut previous = [stop.free_play_mm, 0.0];
        for (i, point) in stop.curve_mm_n.iter().enumerate() {
            for (k, what) in [(0, "deflection"), (1, "force")] {
                if c.finite(&format!("{q}.curve_mm_n[{i}][{k}]"), point[k])
                    && point[k] <= previous[k]
                {
                    c.fail(
                        &format!("{q}.curve_mm_n[{i}][{k}]"),
                        &format!("the {what} must increase from point to point (and the first deflection exceed the free play)"),
                        point[k],
                    );
                }
            }
            previous = *point;
        }
    }
    check_elements(c, m, s.locomotive.wheelsets);
    check_table_yaws(c, m);
    if m.contact_normal != crate::contact::normal::choice::NormalContactChoice::Hertz
        && m.contact_search != crate::scenario::ContactSearch::Online
    {
        c.fail(
            "vehicle.multibody.contact_normal",
            "\"semi_hertzian\" needs contact_search = \"online\" (the table's points are Hertzian)",
            "\"semi_hertzian\"",
        );
    }
    c.positive(&format!("{p}.contact_range_mm"), m.contact_range_mm);
    if c.finite(&format!("{p}.contact_step_mm"), m.contact_step_mm)
        && !(m.contact_step_mm > 0.0 && m.contact_range_mm / m.contact_step_mm <= 2000.0)
    {
        c.fail(
            &format!("{p}.contact_step_mm"),
            "must be > 0 and give at most 2000 steps over the range",
            m.contact_step_mm,
        );
    }
    let wheelsets = s.locomotive.wheelsets as f64;
    let total = m.carbody.mass_t
        + 2.0 * m.bogie_frame.mass_t
        + wheelsets * (m.wheelset.mass_t + m.motor_mass_t);
    if total.is_finite() && (total / s.locomotive.mass_t - 1.0).abs() > 0.01 {
        c.fail(
            "locomotive.mass_t",
            &format!("must equal the multibody vehicle's mass within 1 % (carbody + 2 bogie frames + wheelsets and motors = {total:.2} t)"),
            s.locomotive.mass_t,
        );
    }
}

/// The motor bodies and their mountings; a powered vehicle needs motors with mass, whose
/// housings take their reactions.
fn check_motors(c: &mut Checker, m: &MultibodyVehicleData, powered: bool) {
    let p = "vehicle.multibody";
    if powered {
        c.positive(&format!("{p}.motor_mass_t"), m.motor_mass_t);
    } else {
        c.non_negative(&format!("{p}.motor_mass_t"), m.motor_mass_t);
    }
    if !m.has_motors() {
        return;
    }
    let motor = &m.motor;
    for (i, v) in motor.inertia_kgm2.iter().enumerate() {
        c.positive(&format!("{p}.motor.inertia_kgm2[{i}]"), *v);
    }
    c.finite(&format!("{p}.motor.cog_offset_m"), motor.cog_offset_m);
    c.positive(&format!("{p}.motor.cog_height_m"), motor.cog_height_m);
    c.positive(
        &format!("{p}.motor.mount_semi_spacing_m"),
        motor.mount_semi_spacing_m,
    );
    c.positive(
        &format!("{p}.motor.mount_stiffness_n_per_m"),
        motor.mount_stiffness_n_per_m,
    );
    c.non_negative(
        &format!("{p}.motor.mount_damping_n_s_per_m"),
        motor.mount_damping_n_s_per_m,
    );
    if m.motor_mounting == crate::scenario::MountingChoice::Nose {
        c.positive(&format!("{p}.nose_arm_m"), m.nose_arm_m);
        c.positive(
            &format!("{p}.motor.nose_stiffness_n_per_m"),
            motor.nose_stiffness_n_per_m,
        );
        c.non_negative(
            &format!("{p}.motor.nose_damping_n_s_per_m"),
            motor.nose_damping_n_s_per_m,
        );
    }
}

/// The listed elements: bodies that exist and differ, finite non-negative coefficients, and
/// something to act with.
fn check_elements(c: &mut Checker, m: &MultibodyVehicleData, wheelsets: usize) {
    // With a wheelset count that is refused the bodies are unknown: no names to check.
    let names = super::wheelsets_allowed(wheelsets).then(|| m.body_names(wheelsets));
    for (i, e) in m.elements.iter().enumerate() {
        let p = format!("vehicle.multibody.elements[{i}]");
        for (k, name) in e.between.iter().enumerate() {
            let Some(names) = &names else {
                break;
            };
            if !names.contains(name) {
                c.fail(
                    &format!("{p}.between[{k}]"),
                    &format!("must name a body of the vehicle ({})", names.join(", ")),
                    format!("\"{name}\""),
                );
            }
        }
        if e.between[0] == e.between[1] {
            c.fail(
                &format!("{p}.between"),
                "must name two different bodies",
                format!("\"{}\"", e.between[0]),
            );
        }
        for (k, v) in e.point_m.iter().enumerate() {
            c.finite(&format!("{p}.point_m[{k}]"), *v);
        }
        let terms = [
            ("stiffness_n_per_m", &e.stiffness_n_per_m),
            ("damping_n_s_per_m", &e.damping_n_s_per_m),
            (
                "rotational_stiffness_nm_per_rad",
                &e.rotational_stiffness_nm_per_rad,
            ),
            (
                "rotational_damping_nm_s_per_rad",
                &e.rotational_damping_nm_s_per_rad,
            ),
        ];
        for (key, values) in terms {
            for (k, v) in values.iter().enumerate() {
                c.non_negative(&format!("{p}.{key}[{k}]"), *v);
            }
        }
        if terms
            .iter()
            .all(|(_, values)| values.iter().all(|v| *v == 0.0))
        {
            c.fail(
                &p,
                "must have a stiffness or a damping that is not zero (it would act on nothing)",
                format!("\"{}\"", e.name),
            );
        }
        let on_a_wheelset = e.between.iter().any(|n| n.starts_with("wheelset"));
        for (key, values) in &terms[2..] {
            if on_a_wheelset && values[1] != 0.0 {
                c.fail(
                    &format!("{p}.{key}[1]"),
                    "must be 0 on a wheelset: its pitch is its spin, which no element holds",
                    values[1],
                );
            }
        }
    }
}

/// Largest yaw of a contact table (mrad): a wheelset in a 150 m curve yaws about 10 mrad.
const MAX_TABLE_YAW_MRAD: f64 = 50.0;

/// The yaw angles of a contact table over yaw: at least two, increasing, within ±50 mrad,
/// with the table (not the online search).
fn check_table_yaws(c: &mut Checker, m: &MultibodyVehicleData) {
    let yaws = &m.contact_table_yaws_mrad;
    if yaws.is_empty() {
        return;
    }
    let p = "vehicle.multibody.contact_table_yaws_mrad";
    if m.contact_search != crate::scenario::ContactSearch::Table {
        c.fail(
            p,
            "is used with contact_search = \"table\" only (the online search takes each pose's yaw itself)",
            format!("{} angles", yaws.len()),
        );
    }
    if yaws.len() < 2 {
        c.fail(p, "needs at least two yaw angles", format!("{yaws:?}"));
    }
    for (i, &yaw) in yaws.iter().enumerate() {
        let path = format!("{p}[{i}]");
        if c.finite(&path, yaw) && yaw.abs() > MAX_TABLE_YAW_MRAD {
            c.fail(&path, "must be within ±50 mrad", yaw);
        }
        if i > 0 && yaw <= yaws[i - 1] {
            c.fail(
                &path,
                "must exceed the angle before it (increasing yaw)",
                yaw,
            );
        }
    }
}
