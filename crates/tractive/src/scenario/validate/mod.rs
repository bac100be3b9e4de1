//! Physical plausibility checks of a deserialised scenario; all broken rules are collected.
//!
//! Beyond its sign, every magnitude a user sets lies within a [`Limit`]: the range a real
//! electric locomotive and its train can have, with the reason. The limits are in SI units; a
//! value the scenario holds in another unit (t, km/h) is converted before the check and reported
//! as written. Where the contact models have a limit of the same quantity, it is theirs
//! ([`crate::contact::limits`]).

mod multibody;

use super::{ControlMode, Scenario, ScenarioIssue};
use crate::contact::limits::{Limit, WHEEL_LOAD, WHEEL_RADIUS};

/// Most coaches a drawbar train may have.
const MAX_COACHES: usize = 100;

/// Standard gravity, m/s², for the static wheel load.
const GRAVITY: f64 = 9.81;

/// Most solver steps a run may be given: a hundred million steps take hours.
const MAX_STEPS_LIMIT: usize = 100_000_000;

/// Simulated time: (0, 10⁶] s.
const DURATION: Limit = Limit {
    quantity: "simulated time",
    min: 0.0,
    min_allowed: false,
    max: 1.0e6,
    display_unit: ("s", 1.0),
    reason: "11.6 days, longer than any train journey (the Trans-Siberian takes 7)",
};

/// Output interval: [1 µs, 10⁶ s].
const OUTPUT_INTERVAL: Limit = Limit {
    quantity: "output interval",
    min: 1.0e-6,
    min_allowed: true,
    max: 1.0e6,
    display_unit: ("s", 1.0),
    reason: "the fastest signals of the model, the motor currents, change over milliseconds",
};

/// Shortest time on a notch of the automatic start: (0, 60] s.
const DWELL: Limit = Limit {
    quantity: "dwell time",
    min: 0.0,
    min_allowed: false,
    max: 60.0,
    display_unit: ("s", 1.0),
    reason: "a start-up relay holds a notch for a fraction of a second to a few seconds",
};

/// Line voltage: [400, 3900] V.
const LINE_VOLTAGE: Limit = Limit {
    quantity: "line voltage",
    min: 400.0,
    min_allowed: true,
    max: 3900.0,
    display_unit: ("V", 1.0),
    reason: "EN 50163: DC traction supplies of 600 V to 3 kV range from 400 V to 3.9 kV",
};

/// Resistance of the supply (substation and catenary): [0, 10] Ω.
const SUPPLY_RESISTANCE: Limit = Limit {
    quantity: "supply resistance",
    min: 0.0,
    min_allowed: true,
    max: 10.0,
    display_unit: ("Ω", 1.0),
    reason: "a substation and its catenary feed a train through well under 1 Ω",
};

/// Resistance of one motor winding: [0, 10] Ω.
const WINDING_RESISTANCE: Limit = Limit {
    quantity: "winding resistance",
    min: 0.0,
    min_allowed: true,
    max: 10.0,
    display_unit: ("Ω", 1.0),
    reason: "traction-motor windings have hundredths to tenths of an ohm",
};

/// Inductance of one motor winding: [10 µH, 1 H].
const WINDING_INDUCTANCE: Limit = Limit {
    quantity: "winding inductance",
    min: 1.0e-5,
    min_allowed: true,
    max: 1.0,
    display_unit: ("mH", 1.0e3),
    reason: "traction-motor windings have milli-henries to tenths of a henry",
};

/// A resistor of the traction circuit (fixed, starting or field shunt): [0, 100] Ω.
const CIRCUIT_RESISTANCE: Limit = Limit {
    quantity: "circuit resistance",
    min: 0.0,
    min_allowed: true,
    max: 100.0,
    display_unit: ("Ω", 1.0),
    reason: "the starting resistors of a 3 kV locomotive have at most a few tens of ohms \
             (EU07: 25 Ω)",
};

/// A relay's current setting: (0, 5000] A.
const RELAY_CURRENT: Limit = Limit {
    quantity: "relay current",
    min: 0.0,
    min_allowed: false,
    max: 5000.0,
    display_unit: ("A", 1.0),
    reason: "DC traction motors carry at most about 2 kA",
};

/// Rotor inertia of one motor: (0, 500] kg·m².
const ROTOR_INERTIA: Limit = Limit {
    quantity: "rotor inertia",
    min: 0.0,
    min_allowed: false,
    max: 500.0,
    display_unit: ("kg·m²", 1.0),
    reason: "traction-motor armatures have 10 to 100 kg·m²",
};

/// Maximum speed of one motor: (0, 10 000] rpm, held in rad/s.
const MOTOR_MAX_SPEED: Limit = Limit {
    quantity: "motor maximum speed",
    min: 0.0,
    min_allowed: false,
    max: 10_000.0 * RPM,
    display_unit: ("rpm", 1.0 / RPM),
    reason: "DC traction motors run at most about 1000 to 4500 rpm",
};

/// One revolution per minute in rad/s.
const RPM: f64 = std::f64::consts::TAU / 60.0;

/// Inertia of one wheelset with its gear wheel: (0, 2000] kg·m².
const WHEELSET_INERTIA: Limit = Limit {
    quantity: "wheelset inertia",
    min: 0.0,
    min_allowed: false,
    max: 2000.0,
    display_unit: ("kg·m²", 1.0),
    reason: "a locomotive wheelset with its gear wheel has 100 to 500 kg·m²",
};

/// Gear ratio, motor speed over wheelset speed: [1, 10].
const GEAR_RATIO: Limit = Limit {
    quantity: "gear ratio",
    min: 1.0,
    min_allowed: true,
    max: 10.0,
    display_unit: ("", 1.0),
    reason: "traction gears reduce from about 2 (high-speed trains) to 7 (shunters, trams)",
};

/// Torsional stiffness of a flexible drive, referred to the wheelset: [10⁴, 10⁹] N·m/rad.
const TORSIONAL_STIFFNESS: Limit = Limit {
    quantity: "torsional stiffness",
    min: 1.0e4,
    min_allowed: true,
    max: 1.0e9,
    display_unit: ("N·m/rad", 1.0),
    reason: "quill drives and axles are 10⁵ to 10⁸ N·m/rad; stiffer is a rigid drive (`drive.flexible = false`)",
};

/// Damping ratio of a flexible drive: [0, 2].
const DRIVE_DAMPING_RATIO: Limit = Limit {
    quantity: "damping ratio",
    min: 0.0,
    min_allowed: true,
    max: 2.0,
    display_unit: ("", 1.0),
    reason: "drive dampers give a few per cent of critical damping; far beyond critical the \
             drive is a stiff dashpot the solver cannot resolve (4e9 gave negative gear losses)",
};

/// Drawbar stiffness: (0, 10⁹] N/m.
const DRAWBAR_STIFFNESS: Limit = Limit {
    quantity: "drawbar stiffness",
    min: 0.0,
    min_allowed: false,
    max: 1.0e9,
    display_unit: ("N/m", 1.0),
    reason: "draw gear springs are 10⁶ to 10⁸ N/m",
};

/// Drawbar damping: [0, 10⁸] N·s/m.
const DRAWBAR_DAMPING: Limit = Limit {
    quantity: "drawbar damping",
    min: 0.0,
    min_allowed: true,
    max: 1.0e8,
    display_unit: ("N·s/m", 1.0),
    reason: "draw gear dampers are 10⁴ to 10⁶ N·s/m",
};

/// Locomotive mass: [10, 400] t.
const LOCOMOTIVE_MASS: Limit = Limit {
    quantity: "locomotive mass",
    min: 10.0e3,
    min_allowed: true,
    max: 400.0e3,
    display_unit: ("t", 1.0e-3),
    reason: "a light shunter has about 20 t, the heaviest multi-section locomotives about 360 t",
};

/// Mass of the trailing load: [0, 100 000] t.
const TRAILING_MASS: Limit = Limit {
    quantity: "trailing mass",
    min: 0.0,
    min_allowed: true,
    max: 100.0e6,
    display_unit: ("t", 1.0e-3),
    reason: "the heaviest trains ever run had about 100 000 t",
};

/// Wheel diameter: twice the contact models' wheel radius limit.
const WHEEL_DIAMETER: Limit = Limit {
    quantity: "wheel diameter",
    min: 2.0 * WHEEL_RADIUS.min,
    min_allowed: WHEEL_RADIUS.min_allowed,
    max: 2.0 * WHEEL_RADIUS.max,
    display_unit: ("m", 1.0),
    reason: WHEEL_RADIUS.reason,
};

/// Target speed of the automatic start: (0, 400] km/h.
const TARGET_SPEED: Limit = Limit {
    quantity: "target speed",
    min: 0.0,
    min_allowed: false,
    max: 400.0 / 3.6,
    display_unit: ("km/h", 3.6),
    reason: "the fastest trains in service run 350 km/h",
};

/// Speed below which the creepage is regularised: (0, 1] m/s.
const REGULARISATION_SPEED: Limit = Limit {
    quantity: "regularisation speed",
    min: 0.0,
    min_allowed: false,
    max: 1.0,
    display_unit: ("m/s", 1.0),
    reason: "it smooths the creepage near standstill only; above 1 m/s it distorts slip at speed",
};

/// Crown radius of the rail head: [0.08, 1] m.
const RAIL_CROWN_RADIUS: Limit = Limit {
    quantity: "rail crown radius",
    min: 0.08,
    min_allowed: true,
    max: 1.0,
    display_unit: ("m", 1.0),
    reason: "rail heads are crowned with radii of 0.08 to 0.6 m (UIC60: 0.3 m)",
};

/// Cant (superelevation of the outer rail): [0, 200] mm.
const CANT: Limit = Limit {
    quantity: "cant",
    min: 0.0,
    min_allowed: true,
    max: 0.2,
    display_unit: ("mm", 1.0e3),
    reason: "main lines are canted by at most about 160 to 180 mm [est]; more tips a train \
             standing in the curve towards the inner rail",
};

/// Steepest cant ramp along a transition: 2.5 mm/m (1:400).
const CANT_GRADIENT: Limit = Limit {
    quantity: "cant gradient",
    min: 0.0,
    min_allowed: true,
    max: 2.5e-3,
    display_unit: ("mm/m", 1.0e3),
    reason: "steeper ramps twist the track under a bogie until a wheel unloads [est]",
};

/// Length of a transition: (0, 2000] m.
const TRANSITION_LENGTH: Limit = Limit {
    quantity: "transition length",
    min: 0.0,
    min_allowed: false,
    max: 2000.0,
    display_unit: ("m", 1.0),
    reason: "transition curves are tens to a few hundred metres long [est]",
};

/// Track gauge: [600, 1700] mm.
const GAUGE: Limit = Limit {
    quantity: "track gauge",
    min: 0.6,
    min_allowed: true,
    max: 1.7,
    display_unit: ("mm", 1.0e3),
    reason: "railways run on gauges from 600 mm (narrow) to 1668 mm (Iberian) and 1676 mm \
             (Indian broad gauge)",
};

/// Largest distance of the rail centres beyond the gauge, mm (the rail centres lie about 65 to
/// 80 mm outside the gauge faces [est]).
const MAX_RAIL_CENTRES_BEYOND_GAUGE_MM: f64 = 150.0;

/// Wavelength of track irregularities: [0.1, 1000] m.
const IRREGULARITY_WAVELENGTH: Limit = Limit {
    quantity: "irregularity wavelength",
    min: 0.1,
    min_allowed: true,
    max: 1000.0,
    display_unit: ("m", 1.0),
    reason: "shorter waves are rail roughness, longer ones the layout itself [est]",
};

/// Largest absolute tolerance of the solver. Beyond it the error control stops resolving the
/// small states; at 1e18 a two-second run booked 1e20 J of damping losses.
const MAX_ABSOLUTE_TOLERANCE: f64 = 1e-3;

/// Largest rotating-mass factor of the trailing load; 1.04–1.10 is usual. Near f64::MAX the
/// train's effective mass overflowed and a run ended with a NaN energy account.
const MAX_ROTATING_MASS_FACTOR: f64 = 2.0;

/// Collects broken rules with their scenario paths.
struct Checker {
    issues: Vec<ScenarioIssue>,
}

impl Checker {
    fn fail(&mut self, path: &str, rule: &str, value: impl ToString) {
        self.issues.push(ScenarioIssue {
            path: path.to_string(),
            rule: rule.to_string(),
            value: value.to_string(),
        });
    }

    fn finite(&mut self, path: &str, v: f64) -> bool {
        if v.is_finite() {
            true
        } else {
            self.fail(path, "must be a finite number", v);
            false
        }
    }

    fn positive(&mut self, path: &str, v: f64) {
        if self.finite(path, v) && v <= 0.0 {
            self.fail(path, "must be > 0", v);
        }
    }

    fn non_negative(&mut self, path: &str, v: f64) {
        if self.finite(path, v) && v < 0.0 {
            self.fail(path, "must be >= 0", v);
        }
    }

    /// `v` (SI times `to_si`, in the unit the scenario holds it) within `limit`.
    fn within(&mut self, path: &str, v: f64, to_si: f64, limit: &Limit) {
        if let Err(e) = limit.check(v * to_si) {
            self.fail(path, &e.rule, v);
        }
    }

    /// `v` finite and > 0, then within `limit` (`to_si` as for [`Checker::within`]).
    fn positive_within(&mut self, path: &str, v: f64, to_si: f64, limit: &Limit) {
        if self.finite(path, v) {
            if v <= 0.0 {
                self.fail(path, "must be > 0", v);
            } else {
                self.within(path, v, to_si, limit);
            }
        }
    }

    /// `v` finite and >= 0, then within `limit` (`to_si` as for [`Checker::within`]).
    fn non_negative_within(&mut self, path: &str, v: f64, to_si: f64, limit: &Limit) {
        if self.finite(path, v) {
            if v < 0.0 {
                self.fail(path, "must be >= 0", v);
            } else {
                self.within(path, v, to_si, limit);
            }
        }
    }

    fn fraction(&mut self, path: &str, v: f64) {
        if self.finite(path, v) && !(v > 0.0 && v <= 1.0) {
            self.fail(path, "must be in (0, 1]", v);
        }
    }

    fn resistances(&mut self, path: &str, values: &[f64]) {
        if values.is_empty() {
            self.fail(path, "must list at least one resistance", "[]");
        }
        for (i, &v) in values.iter().enumerate() {
            self.non_negative_within(&format!("{path}[{i}]"), v, 1.0, &CIRCUIT_RESISTANCE);
        }
    }
}

/// Every rule a scenario must satisfy beyond its types.
pub(super) fn check(s: &Scenario) -> Vec<ScenarioIssue> {
    let mut c = Checker { issues: Vec::new() };

    let sim = &s.simulation;
    if sim.solver == super::SolverChoice::Bdf && !cfg!(feature = "diffsol") {
        c.fail(
            "simulation.solver",
            "this build has no BDF solver (build tractive with --features diffsol)",
            "bdf",
        );
    }
    c.positive_within("simulation.duration_s", sim.duration_s, 1.0, &DURATION);
    c.positive_within(
        "simulation.output_interval_s",
        sim.output_interval_s,
        1.0,
        &OUTPUT_INTERVAL,
    );
    c.positive("simulation.max_step_s", sim.max_step_s);
    check_step_cap(&mut c, sim);
    let atol = sim.absolute_tolerance;
    if c.finite("simulation.absolute_tolerance", atol)
        && !(atol > 0.0 && atol <= MAX_ABSOLUTE_TOLERANCE)
    {
        c.fail(
            "simulation.absolute_tolerance",
            &format!(
                "must be in (0, {MAX_ABSOLUTE_TOLERANCE}]: in SI units it must resolve the \
                 smallest states, a drive's twist of about 0.01 rad"
            ),
            atol,
        );
    }
    if c.finite("simulation.relative_tolerance", sim.relative_tolerance)
        && !(sim.relative_tolerance > 0.0 && sim.relative_tolerance < 0.1)
    {
        c.fail(
            "simulation.relative_tolerance",
            "must be in (0, 0.1)",
            sim.relative_tolerance,
        );
    }
    if sim.output_interval_s.is_finite()
        && sim.duration_s.is_finite()
        && sim.output_interval_s > 0.0
        && sim.duration_s / sim.output_interval_s > 5.0e6
    {
        c.fail(
            "simulation.output_interval_s",
            "gives more than 5 million output rows; use a longer interval",
            sim.output_interval_s,
        );
    }

    c.positive_within("line.voltage_v", s.line.voltage_v, 1.0, &LINE_VOLTAGE);
    c.non_negative_within(
        "line.supply_resistance_ohm",
        s.line.supply_resistance_ohm,
        1.0,
        &SUPPLY_RESISTANCE,
    );

    let m = &s.motor;
    for (path, r) in [
        ("motor.armature_resistance_ohm", m.armature_resistance_ohm),
        ("motor.field_resistance_ohm", m.field_resistance_ohm),
    ] {
        c.non_negative_within(path, r, 1.0, &WINDING_RESISTANCE);
    }
    for (path, l) in [
        ("motor.armature_inductance_h", m.armature_inductance_h),
        ("motor.field_inductance_h", m.field_inductance_h),
    ] {
        c.positive_within(path, l, 1.0, &WINDING_INDUCTANCE);
    }
    c.positive_within(
        "motor.rotor_inertia_kgm2",
        m.rotor_inertia_kgm2,
        1.0,
        &ROTOR_INERTIA,
    );
    c.positive_within(
        "motor.max_speed_rpm",
        m.max_speed_rpm,
        RPM,
        &MOTOR_MAX_SPEED,
    );
    check_magnetisation(
        &mut c,
        &m.magnetisation.current_a,
        &m.magnetisation.k_vs_per_rad,
    );

    let circuit = &s.circuit;
    c.non_negative_within(
        "circuit.fixed_resistance_ohm",
        circuit.fixed_resistance_ohm,
        1.0,
        &CIRCUIT_RESISTANCE,
    );
    c.resistances(
        "circuit.series_resistance_ohm",
        &circuit.series_resistance_ohm,
    );
    c.resistances(
        "circuit.series_parallel_resistance_ohm",
        &circuit.series_parallel_resistance_ohm,
    );
    for (i, &v) in circuit.field_shunt_ohm.iter().enumerate() {
        c.positive_within(
            &format!("circuit.field_shunt_ohm[{i}]"),
            v,
            1.0,
            &CIRCUIT_RESISTANCE,
        );
    }
    let motors = s.locomotive.wheelsets as f64;
    let loop_resistance = motors * (m.armature_resistance_ohm + m.field_resistance_ohm)
        + circuit.fixed_resistance_ohm
        + s.line.supply_resistance_ohm;
    if loop_resistance.is_finite() && loop_resistance <= 0.0 {
        c.fail(
            "circuit.fixed_resistance_ohm",
            "the circuit needs some resistance (motor windings, fixed or supply resistance)",
            loop_resistance,
        );
    }

    check_control(&mut c, s);
    multibody::check(&mut c, s);

    let d = &s.drive;
    c.positive_within("drive.gear_ratio", d.gear_ratio, 1.0, &GEAR_RATIO);
    c.fraction("drive.gear_efficiency", d.gear_efficiency);
    c.positive_within(
        "drive.wheelset_inertia_kgm2",
        d.wheelset_inertia_kgm2,
        1.0,
        &WHEELSET_INERTIA,
    );
    if d.flexible {
        c.positive_within(
            "drive.torsional_stiffness_nm_per_rad",
            d.torsional_stiffness_nm_per_rad,
            1.0,
            &TORSIONAL_STIFFNESS,
        );
        c.non_negative_within(
            "drive.damping_ratio",
            d.damping_ratio,
            1.0,
            &DRIVE_DAMPING_RATIO,
        );
    }

    let mass_t = s.locomotive.mass_t;
    c.positive_within("locomotive.mass_t", mass_t, 1.0e3, &LOCOMOTIVE_MASS);
    let wheelsets = s.locomotive.wheelsets;
    if !wheelsets_allowed(wheelsets) {
        c.fail(
            "locomotive.wheelsets",
            "must be an even number from 2 to 12 (two equal groups of motors)",
            wheelsets,
        );
    } else if LOCOMOTIVE_MASS.check(mass_t * 1.0e3).is_ok() {
        let wheel_load = mass_t * 1.0e3 * GRAVITY / (2 * wheelsets) as f64;
        if let Err(e) = WHEEL_LOAD.check(wheel_load) {
            c.fail(
                "locomotive.mass_t",
                &format!(
                    "its static wheel load over {wheelsets} wheelsets is {:.0} kN: {}",
                    wheel_load / 1.0e3,
                    e.rule
                ),
                mass_t,
            );
        }
    }
    c.positive_within(
        "locomotive.wheel_diameter_m",
        s.locomotive.wheel_diameter_m,
        1.0,
        &WHEEL_DIAMETER,
    );

    let a = &s.adhesion;
    // Checked whatever the model, so that switching to `polach` later cannot expose nonsense.
    if let Err(e) = a.polach().validate() {
        c.fail(&format!("adhesion.{}", e.field), &e.rule, e.value);
    }
    c.positive_within(
        "adhesion.regularisation_speed_m_s",
        a.regularisation_speed_m_s,
        1.0,
        &REGULARISATION_SPEED,
    );
    c.positive_within(
        "adhesion.rail_crown_radius_m",
        a.rail_crown_radius_m,
        1.0,
        &RAIL_CROWN_RADIUS,
    );

    let t = &s.train;
    c.non_negative_within("train.mass_t", t.mass_t, 1.0e3, &TRAILING_MASS);
    let factor = t.rotating_mass_factor;
    if c.finite("train.rotating_mass_factor", factor)
        && !(1.0..=MAX_ROTATING_MASS_FACTOR).contains(&factor)
    {
        c.fail(
            "train.rotating_mass_factor",
            &format!(
                "must be from 1 to {MAX_ROTATING_MASS_FACTOR} (the rotating parts of coaches \
                 add a few per cent to their mass)"
            ),
            factor,
        );
    }
    if t.coupling == super::Coupling::Drawbar {
        c.positive("train.mass_t", t.mass_t);
        if !(1..=MAX_COACHES).contains(&t.coaches) {
            c.fail(
                "train.coaches",
                &format!("must be from 1 to {MAX_COACHES}"),
                t.coaches,
            );
        }
        c.positive_within(
            "train.drawbar_stiffness_n_per_m",
            t.drawbar_stiffness_n_per_m,
            1.0,
            &DRAWBAR_STIFFNESS,
        );
        c.non_negative_within(
            "train.drawbar_damping_n_s_per_m",
            t.drawbar_damping_n_s_per_m,
            1.0,
            &DRAWBAR_DAMPING,
        );
    }
    c.non_negative("train.resistance.a_n_per_t", t.resistance.a_n_per_t);
    c.non_negative(
        "train.resistance.b_n_per_t_per_kmh",
        t.resistance.b_n_per_t_per_kmh,
    );
    c.non_negative(
        "train.resistance.c_n_per_t_per_kmh2",
        t.resistance.c_n_per_t_per_kmh2,
    );

    c.finite("track.start_m", s.track.start_m);
    if s.track.segments.is_empty() {
        c.fail(
            "track.segments",
            "the track needs at least one segment",
            "[]",
        );
    }
    for (i, seg) in s.track.segments.iter().enumerate() {
        c.positive(&format!("track.segments[{i}].length_m"), seg.length_m);
        let g = seg.gradient_permille;
        if c.finite(&format!("track.segments[{i}].gradient_permille"), g) && g.abs() > 100.0 {
            c.fail(
                &format!("track.segments[{i}].gradient_permille"),
                "must be within ±100 ‰ for an adhesion railway",
                g,
            );
        }
        if let Some(r) = seg.curve_radius_m {
            if c.finite(&format!("track.segments[{i}].curve_radius_m"), r) && r < 100.0 {
                c.fail(
                    &format!("track.segments[{i}].curve_radius_m"),
                    "must be >= 100 m (omit it for straight track)",
                    r,
                );
            }
        }
    }
    check_layout(&mut c, &s.track);
    check_irregularities(&mut c, &s.track);
    c.issues
}

/// Signed superelevation of a segment that is not a transition, mm (+ lifts the left rail).
fn superelevation_mm(seg: &super::TrackSegment) -> f64 {
    match seg.curve_radius_m {
        Some(_) => -seg.curve_hand.sign() * seg.cant_mm,
        None => 0.0,
    }
}

/// Cant, hand and transitions of the segments; gauge and rail-centre distance.
fn check_layout(c: &mut Checker, track: &super::Track) {
    let segments = &track.segments;
    for (i, seg) in segments.iter().enumerate() {
        let path = |key: &str| format!("track.segments[{i}].{key}");
        let right = seg.curve_hand == super::CurveHand::Right;
        if seg.transition.is_some() {
            let before = i.checked_sub(1).map(|k| &segments[k]);
            let after = segments.get(i + 1);
            if before.is_none() || after.is_none() {
                c.fail(
                    &path("transition"),
                    "a transition needs a segment on both sides to run between",
                    "clothoid",
                );
            }
            if before.is_some_and(|b| b.transition.is_some()) {
                c.fail(
                    &path("transition"),
                    "a transition must not follow another transition (make them one)",
                    "clothoid",
                );
            }
            if seg.length_m > 0.0 {
                c.within(&path("length_m"), seg.length_m, 1.0, &TRANSITION_LENGTH);
            }
            let from_neighbours = "a transition runs between its neighbours' values; leave it out";
            if let Some(r) = seg.curve_radius_m {
                c.fail(&path("curve_radius_m"), from_neighbours, r);
            }
            if seg.cant_mm != 0.0 {
                c.fail(&path("cant_mm"), from_neighbours, seg.cant_mm);
            }
            if right {
                c.fail(&path("curve_hand"), from_neighbours, "right");
            }
            let ends = before.zip(after).filter(|(b, a)| {
                b.transition.is_none() && a.transition.is_none() && seg.length_m > 0.0
            });
            if let Some((b, a)) = ends {
                let change = (superelevation_mm(a) - superelevation_mm(b)).abs();
                let shortest = change * 1.0e-3 / CANT_GRADIENT.max;
                if change.is_finite() && seg.length_m < shortest {
                    c.fail(
                        &path("length_m"),
                        &format!(
                            "the cant changes by {change} mm along the transition: it needs at \
                             least {shortest} m ({})",
                            CANT_GRADIENT.rule()
                        ),
                        seg.length_m,
                    );
                }
            }
            continue;
        }
        if c.finite(&path("cant_mm"), seg.cant_mm) {
            if seg.cant_mm < 0.0 {
                c.fail(
                    &path("cant_mm"),
                    "must be >= 0 (the outer rail is raised; curve_hand says which)",
                    seg.cant_mm,
                );
            } else {
                c.within(&path("cant_mm"), seg.cant_mm, 1.0e-3, &CANT);
            }
        }
        if seg.curve_radius_m.is_none() && seg.cant_mm != 0.0 {
            c.fail(
                &path("cant_mm"),
                "cant needs a curve (curve_radius_m)",
                seg.cant_mm,
            );
        }
        if seg.curve_radius_m.is_none() && right {
            c.fail(
                &path("curve_hand"),
                "a hand needs a curve (curve_radius_m)",
                "right",
            );
        }
        let previous = i.checked_sub(1).map(|k| &segments[k]);
        let canted = |s: &super::TrackSegment| s.cant_mm >= 0.0;
        if let Some(b) = previous.filter(|b| b.transition.is_none() && canted(b) && canted(seg)) {
            let change = superelevation_mm(seg) - superelevation_mm(b);
            if change.is_finite() && change != 0.0 {
                c.fail(
                    &path("cant_mm"),
                    &format!(
                        "the cant changes by {} mm from the segment before without a transition \
                         (put a transition between them)",
                        change.abs()
                    ),
                    seg.cant_mm,
                );
            }
        }
    }
    c.positive_within("track.gauge_mm", track.gauge_mm, 1.0e-3, &GAUGE);
    let (e, g) = (track.rail_centre_distance_mm, track.gauge_mm);
    if c.finite("track.rail_centre_distance_mm", e)
        && g.is_finite()
        && !(e > g && e <= g + MAX_RAIL_CENTRES_BEYOND_GAUGE_MM)
    {
        c.fail(
            "track.rail_centre_distance_mm",
            &format!(
                "must be in ({g}, {}] mm: beyond the gauge by at most \
                 {MAX_RAIL_CENTRES_BEYOND_GAUGE_MM} mm (the rail centres lie 65 to 80 mm outside \
                 the gauge faces [est])",
                g + MAX_RAIL_CENTRES_BEYOND_GAUGE_MM
            ),
            e,
        );
    }
}

/// The irregularity file (read and checked) or the spectrum's band, step and size.
fn check_irregularities(c: &mut Checker, track: &super::Track) {
    use crate::track::irregularity::{csv, Synthesis, SynthesisError};
    let Some(source) = &track.irregularities else {
        return;
    };
    let root = "track.irregularities";
    match (&source.file, source.spectrum) {
        (None, None) => c.fail(root, "needs `file` or `spectrum`", ""),
        (Some(_), Some(_)) => c.fail(
            &format!("{root}.spectrum"),
            "give either `file` or `spectrum`, not both",
            "",
        ),
        (Some(file), None) => {
            let given = [
                ("seed", source.seed.map(|v| v.to_string())),
                (
                    "wavelength_min_m",
                    source.wavelength_min_m.map(|v| v.to_string()),
                ),
                (
                    "wavelength_max_m",
                    source.wavelength_max_m.map(|v| v.to_string()),
                ),
                ("step_m", source.step_m.map(|v| v.to_string())),
            ];
            for (key, value) in given {
                if let Some(v) = value {
                    c.fail(
                        &format!("{root}.{key}"),
                        "applies to a spectrum only (the file gives the irregularities)",
                        v,
                    );
                }
            }
            let e = track.rail_centre_distance_mm / 1000.0;
            if let Err(err) = csv::read(std::path::Path::new(file), e) {
                c.fail(&format!("{root}.file"), &err.to_string(), "");
            }
        }
        (None, Some(_)) => {
            let Some(synthesis) = Synthesis::from_source(source) else {
                return;
            };
            let min_path = format!("{root}.wavelength_min_m");
            let max_path = format!("{root}.wavelength_max_m");
            let (min, max) = (synthesis.wavelength_min, synthesis.wavelength_max);
            c.positive_within(&min_path, min, 1.0, &IRREGULARITY_WAVELENGTH);
            c.positive_within(&max_path, max, 1.0, &IRREGULARITY_WAVELENGTH);
            c.finite(&format!("{root}.step_m"), synthesis.step);
            let lengths: f64 = track.segments.iter().map(|s| s.length_m).sum();
            let end = track.start_m + lengths;
            if !(end.is_finite() && synthesis.step.is_finite() && min > 0.0 && max > 0.0) {
                return;
            }
            match synthesis.intervals(track.start_m, end) {
                Err(SynthesisError::Band { .. }) if min.is_finite() && max.is_finite() => c.fail(
                    &min_path,
                    &format!("must be below wavelength_max_m ({max} m)"),
                    min,
                ),
                Err(e @ (SynthesisError::Step { .. } | SynthesisError::TooLong { .. })) => {
                    c.fail(&format!("{root}.step_m"), &e.to_string(), "")
                }
                _ => {}
            }
        }
    }
}

/// The step budget: within its limit, and enough for the run at its largest step.
fn check_step_cap(c: &mut Checker, sim: &super::Simulation) {
    if !(1..=MAX_STEPS_LIMIT).contains(&sim.max_steps) {
        c.fail(
            "simulation.max_steps",
            &format!("must be from 1 to {MAX_STEPS_LIMIT} (a hundred million steps take hours)"),
            sim.max_steps,
        );
        return;
    }
    let (duration, h) = (sim.duration_s, sim.max_step_s);
    if !(duration.is_finite() && h.is_finite() && duration > 0.0 && h > 0.0) {
        return;
    }
    // No step is longer than max_step_s: fewer steps cannot reach the end.
    let fewest = (duration / h).ceil();
    if fewest > sim.max_steps as f64 {
        c.fail(
            "simulation.max_steps",
            &format!(
                "the run needs at least simulation.duration_s / simulation.max_step_s = \
                 {duration} s / {h} s = {fewest} solver steps; raise simulation.max_steps or \
                 simulation.max_step_s, or shorten the run"
            ),
            sim.max_steps,
        );
    }
}

/// The magnetisation table, checked by the library's own rules, reported at its scenario path.
fn check_magnetisation(c: &mut Checker, current: &[f64], k: &[f64]) {
    use crate::electric::magnetisation::{Magnetisation, MagnetisationError as E};
    let Err(error) = Magnetisation::from_table(current, k) else {
        return;
    };
    let base = "motor.magnetisation";
    let (path, rule, value) = match error {
        E::TooFewPoints { len } => (
            format!("{base}.current_a"),
            "needs at least 2 points".to_string(),
            len.to_string(),
        ),
        E::LengthMismatch { currents, values } => (
            format!("{base}.k_vs_per_rad"),
            format!("must have as many values as current_a ({currents})"),
            values.to_string(),
        ),
        E::NotFinite {
            column,
            index,
            value,
        } => {
            let key = if column == "current" {
                "current_a"
            } else {
                "k_vs_per_rad"
            };
            (
                format!("{base}.{key}[{index}]"),
                "must be a finite number".to_string(),
                value.to_string(),
            )
        }
        E::NotThroughOrigin { current, k } => (
            format!("{base}.current_a[0]"),
            "the table must start at I = 0 A with k = 0 (no flux without current)".to_string(),
            format!("I = {current}, k = {k}"),
        ),
        E::CurrentNotIncreasing {
            index,
            previous,
            value,
        } => (
            format!("{base}.current_a[{index}]"),
            format!("currents must increase (previous {previous})"),
            value.to_string(),
        ),
        E::KDecreasing {
            index,
            previous,
            value,
        } => (
            format!("{base}.k_vs_per_rad[{index}]"),
            format!("magnetisation must not decrease (previous {previous})"),
            value.to_string(),
        ),
    };
    c.fail(&path, &rule, value);
}

/// Relays, automatic settings and the schedule (time-ordered, positions that exist).
fn check_control(c: &mut Checker, s: &Scenario) {
    let ctl = &s.control;
    c.positive_within(
        "control.overload_current_a",
        ctl.overload_current_a,
        1.0,
        &RELAY_CURRENT,
    );
    let auto = &ctl.automatic;
    c.positive_within(
        "control.automatic.notching_current_a",
        auto.notching_current_a,
        1.0,
        &RELAY_CURRENT,
    );
    if c.finite("control.automatic.min_dwell_s", auto.min_dwell_s) {
        if auto.min_dwell_s <= 0.0 {
            c.fail(
                "control.automatic.min_dwell_s",
                "must be > 0: the start-up relay notches only after the current had time to rise",
                auto.min_dwell_s,
            );
        } else {
            c.within(
                "control.automatic.min_dwell_s",
                auto.min_dwell_s,
                1.0,
                &DWELL,
            );
        }
    }
    c.positive_within(
        "control.automatic.target_speed_kmh",
        auto.target_speed_kmh,
        1.0 / 3.6,
        &TARGET_SPEED,
    );
    if auto.notching_current_a.is_finite()
        && ctl.overload_current_a.is_finite()
        && auto.notching_current_a >= ctl.overload_current_a
    {
        c.fail(
            "control.automatic.notching_current_a",
            &format!(
                "must be below control.overload_current_a ({})",
                ctl.overload_current_a
            ),
            auto.notching_current_a,
        );
    }
    let positions =
        s.circuit.series_resistance_ohm.len() + s.circuit.series_parallel_resistance_ohm.len();
    let field_steps = s.circuit.field_shunt_ohm.len();
    if ctl.mode == ControlMode::Schedule && ctl.schedule.is_empty() {
        c.fail(
            "control.schedule",
            "mode = \"schedule\" needs at least one [[control.schedule]] entry",
            "[]",
        );
    }
    let mut previous_t = f64::NEG_INFINITY;
    for (i, e) in ctl.schedule.iter().enumerate() {
        let path = format!("control.schedule[{i}]");
        if c.finite(&format!("{path}.t_s"), e.t_s) {
            if e.t_s < 0.0 {
                c.fail(&format!("{path}.t_s"), "must be >= 0", e.t_s);
            } else if e.t_s <= previous_t {
                c.fail(
                    &format!("{path}.t_s"),
                    &format!(
                        "the schedule must go forward in time (previous entry at {previous_t} s)"
                    ),
                    e.t_s,
                );
            }
            previous_t = e.t_s;
        }
        if e.position as usize > positions {
            c.fail(
                &format!("{path}.position"),
                &format!("must be 0 (off) to {positions}"),
                e.position,
            );
        }
        if e.field_step as usize > field_steps {
            c.fail(
                &format!("{path}.field_step"),
                &format!("must be 0 (full field) to {field_steps}"),
                e.field_step,
            );
        }
    }
}

/// Whether a locomotive may have `wheelsets` wheelsets: an even number from 2 to 12, two
/// equal groups of motors.
pub(super) fn wheelsets_allowed(wheelsets: usize) -> bool {
    (2..=12).contains(&wheelsets) && wheelsets % 2 == 0
}

#[cfg(test)]
mod tests {
    use crate::scenario::{Scenario, ScenarioError};

    fn issues_of(toml_text: &str) -> String {
        issues_with(toml_text, &[])
    }

    /// The issues of `toml_text` on the longitudinal vehicle, for the rules of the scenario
    /// alone: the default multibody vehicle adds its own (its mass must be `locomotive.mass_t`).
    fn longitudinal_issues_of(toml_text: &str) -> String {
        issues_with(toml_text, &["vehicle.model=longitudinal".to_string()])
    }

    fn issues_with(toml_text: &str, overrides: &[String]) -> String {
        match Scenario::from_sources(Some(("test.toml".into(), toml_text)), overrides) {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn a_held_speed_needs_the_multibody_vehicle_and_a_plausible_value() {
        let longitudinal =
            issues_of("[vehicle]\nmodel = \"longitudinal\"\nheld_speed_kmh = 100.0\n");
        assert!(
            longitudinal.contains("vehicle.held_speed_kmh: needs vehicle.model = \"multibody\""),
            "{longitudinal}"
        );
        let reversed = issues_of("[vehicle]\nmodel = \"multibody\"\nheld_speed_kmh = -5.0\n");
        assert!(
            reversed.contains("vehicle.held_speed_kmh: must be > 0 and at most 500 km/h"),
            "{reversed}"
        );
        assert_eq!(
            issues_of("[vehicle]\nmodel = \"multibody\"\nheld_speed_kmh = 120.0\n"),
            ""
        );
    }

    #[test]
    fn a_listed_element_must_join_two_bodies_of_the_vehicle_with_something() {
        let issues = issues_of(
            "[vehicle]\nmodel = \"multibody\"\n\
             [[vehicle.multibody.elements]]\nname = \"yaw damper\"\n\
             between = [\"carbody\", \"bogie 3\"]\npoint_m = [4.3, 1.2, 0.8]\n\
             damping_n_s_per_m = [-1.0, 0.0, 0.0]\n\
             [[vehicle.multibody.elements]]\nname = \"nothing\"\n\
             between = [\"bogie 1\", \"bogie 1\"]\npoint_m = [0.0, 0.0, 0.5]\n\
             [[vehicle.multibody.elements]]\nname = \"axle pitch\"\n\
             between = [\"bogie 1\", \"wheelset 2\"]\npoint_m = [0.0, 0.0, 0.5]\n\
             rotational_stiffness_nm_per_rad = [0.0, 1.0e5, 0.0]\n",
        );
        for expected in [
            "vehicle.multibody.elements[0].between[1]: must name a body of the vehicle \
             (carbody, bogie 1, wheelset 1, wheelset 2, motor 1, motor 2, bogie 2, wheelset 3, \
             wheelset 4, motor 3, motor 4), \
             got \"bogie 3\"",
            "vehicle.multibody.elements[0].damping_n_s_per_m[0]: must be >= 0, got -1",
            "vehicle.multibody.elements[1].between: must name two different bodies",
            "vehicle.multibody.elements[1]: must have a stiffness or a damping",
            "vehicle.multibody.elements[2].rotational_stiffness_nm_per_rad[1]: must be 0 on a \
             wheelset",
        ] {
            assert!(issues.contains(expected), "{expected}\nnot in\n{issues}");
        }
    }

    #[test]
    fn negative_or_nan_masses_inertias_and_suspension_values_name_their_path() {
        let issues = issues_of(
            "[vehicle]\nmodel = \"multibody\"\n[vehicle.multibody]\nmotor_mass_t = -1.0\n\
             [vehicle.multibody.carbody]\nmass_t = -5.0\n\
             [vehicle.multibody.bogie_frame]\ninertia_kgm2 = [4000.0, nan, 14000.0]\n\
             [vehicle.multibody.wheelset]\nmass_t = 0.0\n\
             [vehicle.multibody.primary]\nstiffness_n_per_m = [10.0e6, -5.0e6, 1.2e6]\n\
             [vehicle.multibody.secondary]\ndamping_n_s_per_m = [0.0, nan, -40.0e3]\n\
             [vehicle.multibody.bogie_restraint]\nstiffness_nm_per_rad = [-1.0, 0.0, 0.0]\n\
             [vehicle.multibody.lateral_bump_stop]\nheight_m = 0.65\nfree_play_mm = nan\n\
             curve_mm_n = [[30.0, 600.0]]\n",
        );
        let p = "vehicle.multibody";
        for expected in [
            format!("{p}.motor_mass_t: must be > 0, got -1"),
            format!("{p}.carbody.mass_t: must be > 0, got -5"),
            format!("{p}.bogie_frame.inertia_kgm2[1]: must be a finite number, got NaN"),
            format!("{p}.wheelset.mass_t: must be > 0, got 0"),
            format!("{p}.primary.stiffness_n_per_m[1]: must be >= 0, got -5000000"),
            format!("{p}.secondary.damping_n_s_per_m[1]: must be a finite number, got NaN"),
            format!("{p}.secondary.damping_n_s_per_m[2]: must be >= 0, got -40000"),
            format!("{p}.bogie_restraint.stiffness_nm_per_rad[0]: must be >= 0, got -1"),
            format!("{p}.lateral_bump_stop.free_play_mm: must be a finite number, got NaN"),
        ] {
            assert!(issues.contains(&expected), "{expected}\nnot in\n{issues}");
        }
    }

    #[test]
    fn contact_table_yaws_and_the_semi_hertzian_normal_keep_their_rules() {
        let issues = issues_of(
            "[vehicle]\nmodel = \"multibody\"\n[vehicle.multibody]\n\
             contact_search = \"online\"\ncontact_table_yaws_mrad = [0.0, -4.0, 80.0]\n",
        );
        for expected in [
            "vehicle.multibody.contact_table_yaws_mrad: is used with contact_search = \"table\" only",
            "vehicle.multibody.contact_table_yaws_mrad[1]: must exceed the angle before it",
            "vehicle.multibody.contact_table_yaws_mrad[2]: must be within ±50 mrad, got 80",
        ] {
            assert!(issues.contains(expected), "{expected}\nnot in\n{issues}");
        }
        let table_semi = issues_of(
            "[vehicle]\nmodel = \"multibody\"\n[vehicle.multibody]\ncontact_normal = \"semi_hertzian\"\n",
        );
        assert!(
            table_semi.contains(
                "vehicle.multibody.contact_normal: \"semi_hertzian\" needs contact_search = \"online\""
            ),
            "{table_semi}"
        );
        let single = issues_of(
            "[vehicle]\nmodel = \"multibody\"\n[vehicle.multibody]\ncontact_table_yaws_mrad = [2.0]\n",
        );
        assert!(single.contains("needs at least two yaw angles"), "{single}");
    }

    #[test]
    fn a_bogie_held_by_neither_traction_link_nor_secondary_springs_is_refused() {
        let loose = "[vehicle]\nmodel = \"multibody\"\n\
                     [vehicle.multibody.traction_link]\nstiffness_n_per_m = 0.0\n";
        assert!(
            issues_of(loose).contains(
                "vehicle.multibody.traction_link.stiffness_n_per_m: must be > 0, or 0 when"
            ),
            "{}",
            issues_of(loose)
        );
        let sprung = format!(
            "{loose}[vehicle.multibody.secondary]\nstiffness_n_per_m = [160.0e3, 0.25e6, 0.9e6]\n"
        );
        assert_eq!(issues_of(&sprung), "");
    }

    #[test]
    fn default_scenario_is_valid() {
        assert!(Scenario::eu07_default().is_ok());
    }

    #[test]
    fn negative_mass_is_named_with_its_path() {
        let msg = longitudinal_issues_of("[locomotive]\nmass_t = -5");
        assert_eq!(msg, "locomotive.mass_t: must be > 0, got -5");
        // The multibody vehicle also names its own mass, which `mass_t` must equal.
        let msg = issues_of("[locomotive]\nmass_t = -5");
        assert!(
            msg.contains("locomotive.mass_t: must equal the multibody vehicle's mass"),
            "{msg}"
        );
        assert!(
            msg.contains("locomotive.mass_t: must be > 0, got -5"),
            "{msg}"
        );
    }

    #[test]
    fn negative_resistance_and_inductance_are_rejected() {
        let msg = issues_of("[motor]\narmature_resistance_ohm = -0.1\nfield_inductance_h = -1e-3");
        assert!(
            msg.contains("motor.armature_resistance_ohm: must be >= 0, got -0.1"),
            "{msg}"
        );
        assert!(
            msg.contains("motor.field_inductance_h: must be > 0, got -0.001"),
            "{msg}"
        );
    }

    #[test]
    fn non_monotone_magnetisation_is_rejected() {
        let msg = issues_of(
            "[motor.magnetisation]\ncurrent_a = [0, 100, 200, 300]\nk_vs_per_rad = [0, 8, 7, 9]",
        );
        assert!(
            msg.contains("motor.magnetisation.k_vs_per_rad[2]: magnetisation must not decrease (previous 8), got 7"),
            "{msg}"
        );
    }

    #[test]
    fn schedule_going_backwards_is_rejected() {
        let msg = issues_of(
            "[control]\nmode = \"schedule\"\n[[control.schedule]]\nt_s = 5\nposition = 1\n[[control.schedule]]\nt_s = 3\nposition = 2",
        );
        assert!(
            msg.contains("control.schedule[1].t_s: the schedule must go forward in time (previous entry at 5 s), got 3"),
            "{msg}"
        );
    }

    #[test]
    fn multibody_values_far_beyond_any_vehicle_are_refused_with_their_paths() {
        // Fuzz cases: each ran to its end with an energy imbalance.
        let msg = issues_of(
            "[vehicle.multibody.wheelset]\ninertia_kgm2 = [1.0e135, 230.0, 1200.0]\n\
             [vehicle.multibody.primary]\nlateral_semi_spacing_m = 852.0\n\
             [vehicle.multibody.secondary]\ndamping_n_s_per_m = [0.0, 30.0e3, 4.0e16]\n",
        );
        for expected in [
            "vehicle.multibody.wheelset.inertia_kgm2[0]: moment of inertia must be in (0, \
             100000000] kg·m²",
            "vehicle.multibody.primary.lateral_semi_spacing_m: half spacing must be in (0, 2] m",
            "vehicle.multibody.secondary.damping_n_s_per_m[2]: damping must be in [0, \
             100000000] N·s/m",
        ] {
            assert!(msg.contains(expected), "{expected}\nnot in\n{msg}");
        }
    }

    #[test]
    fn a_coupler_far_above_the_rail_is_refused() {
        // At 16 m the drawbar's pull lifts the front of the vehicle off its rails (a fuzz case).
        let msg = issues_of("[vehicle.multibody]\ncoupler_height_m = 16.0");
        assert_eq!(
            msg,
            "vehicle.multibody.coupler_height_m: coupler height must be in (0, 3] m (buffers and \
             couplers stand about 1.06 m above the rail), got 16"
        );
    }

    #[test]
    fn odd_or_out_of_range_wheelset_counts_are_rejected() {
        let rule = "must be an even number from 2 to 12 (two equal groups of motors)";
        for n in [0, 3, 14] {
            let msg = longitudinal_issues_of(&format!("[locomotive]\nwheelsets = {n}"));
            assert_eq!(msg, format!("locomotive.wheelsets: {rule}, got {n}"));
        }
        for n in [2, 6, 12] {
            assert_eq!(
                longitudinal_issues_of(&format!("[locomotive]\nwheelsets = {n}")),
                ""
            );
        }
        // The multibody vehicle's bodies are not listed for a count that is refused (listing
        // them overflowed, a fuzz case).
        let huge = i64::MAX;
        let msg = issues_of(&format!("[locomotive]\nwheelsets = {huge}"));
        assert!(
            msg.contains(&format!("locomotive.wheelsets: {rule}, got {huge}")),
            "{msg}"
        );
    }

    #[test]
    fn empty_track_is_rejected() {
        let msg = issues_of("[track]\nsegments = []");
        assert_eq!(
            msg,
            "track.segments: the track needs at least one segment, got []"
        );
    }

    #[test]
    fn unknown_key_and_wrong_type_name_their_path() {
        let msg = issues_of("[train]\nmasss_t = 5");
        assert!(
            msg.starts_with("train.masss_t: unknown field `masss_t`"),
            "{msg}"
        );
        let msg = issues_of("[train]\nmass_t = \"heavy\"");
        assert!(
            msg.starts_with("train.mass_t: invalid type: string \"heavy\""),
            "{msg}"
        );
    }

    #[test]
    fn a_key_that_is_not_bare_is_named_quoted() {
        // Found by fuzzing: `'' = 1` was reported at an empty path, "(top level)".
        let msg = issues_of("'' = 1");
        assert!(msg.starts_with("\"\": unknown field ``"), "{msg}");
        let msg = issues_of("[train]\n\"mass t\" = 1");
        assert!(
            msg.starts_with("train.\"mass t\": unknown field `mass t`"),
            "{msg}"
        );
        let msg = issues_of("[[track.segments]]\nlength_m = 1\ngradient_permille = \"x\"");
        assert!(
            msg.starts_with("track.segments[0].gradient_permille: "),
            "{msg}"
        );
    }

    #[test]
    fn an_absolute_tolerance_too_loose_to_control_the_states_is_rejected() {
        // Found by fuzzing: 5e18 was accepted and a 2 s run reported −5e17 J of gear losses.
        let rule = "must be in (0, 0.001]: in SI units it must resolve the smallest states, \
                    a drive's twist of about 0.01 rad";
        for v in ["5039768327993814657", "1.0", "0.0011", "0", "-1e-6"] {
            let msg = issues_of(&format!("[simulation]\nabsolute_tolerance = {v}"));
            assert!(
                msg.starts_with(&format!("simulation.absolute_tolerance: {rule}, got ")),
                "{msg}"
            );
        }
        for v in ["1e-3", "1e-6", "1e-12"] {
            assert_eq!(
                issues_of(&format!("[simulation]\nabsolute_tolerance = {v}")),
                ""
            );
        }
    }

    #[test]
    fn a_rotating_mass_factor_beyond_2_is_rejected() {
        // Found by fuzzing: 1.7976931348623157e308 ran and ended with a NaN stored energy.
        let rule = "must be from 1 to 2 (the rotating parts of coaches add a few per cent to \
                    their mass)";
        for v in ["1.7976931348623157e308", "2.01", "0.99"] {
            let msg = issues_of(&format!("[train]\nrotating_mass_factor = {v}"));
            let shown: f64 = v.parse().unwrap();
            assert_eq!(
                msg,
                format!("train.rotating_mass_factor: {rule}, got {shown}")
            );
        }
        for v in ["1", "1.04", "2"] {
            assert_eq!(
                issues_of(&format!("[train]\nrotating_mass_factor = {v}")),
                ""
            );
        }
    }

    #[test]
    fn every_broken_rule_is_reported_not_only_the_first() {
        let msg = longitudinal_issues_of("[locomotive]\nmass_t = -1\nwheel_diameter_m = 0");
        assert_eq!(msg.lines().count(), 2, "{msg}");
    }

    #[test]
    fn polach_parameters_that_push_the_wheel_forward_when_it_slips_are_rejected() {
        // Issue 7: μ0 = 0.2 in the wet linear fit gives k_S = −0.02 and a locomotive that ends
        // up rolling backwards; every other set accepts it.
        let overrides = [
            "adhesion.rail=wet_linear_fit".to_string(),
            "adhesion.friction_coefficient=0.2".to_string(),
        ];
        let msg = Scenario::from_sources(None, &overrides)
            .unwrap_err()
            .to_string();
        assert!(
            msg.starts_with("adhesion.friction_coefficient: the wet linear fit needs μ0 > 0.2167"),
            "{msg}"
        );
        assert!(msg.ends_with("got 0.2"), "{msg}");
        assert!(issues_of("[adhesion]\nrail = \"wet\"\nfriction_coefficient = 0.2").is_empty());
        let msg = issues_of("[adhesion]\nfriction_coefficient = 1.5");
        assert!(
            msg.starts_with(
                "adhesion.friction_coefficient: friction coefficient must be in (0, 1]"
            ),
            "{msg}"
        );
    }

    #[test]
    fn the_model_gets_the_validated_parameters_of_its_set() {
        use crate::contact::tangential::polach::PolachParams;
        let mut s = Scenario::eu07_default().unwrap();
        assert_eq!(s.adhesion.creep_law(), Ok(Some(PolachParams::dry())));
        s.adhesion.friction_coefficient = Some(5.0);
        assert!(s.adhesion.creep_law().is_err());
        s.adhesion.model = crate::scenario::AdhesionModel::Ideal;
        assert_eq!(s.adhesion.creep_law(), Ok(None));
    }

    #[test]
    fn implausible_magnitudes_name_their_rule_and_value_as_written() {
        let msg = longitudinal_issues_of("[locomotive]\nmass_t = 1e-9");
        assert_eq!(
            msg,
            "locomotive.mass_t: locomotive mass must be in [10, 400] t (a light shunter has \
             about 20 t, the heaviest multi-section locomotives about 360 t), got 0.000000001"
        );
        let cases = [
            (
                "[locomotive]\nwheel_diameter_m = 12",
                "locomotive.wheel_diameter_m: wheel diameter must be in [0.3, 2] m",
            ),
            (
                "[drive]\ngear_ratio = 0.01",
                "drive.gear_ratio: gear ratio must be in [1, 10]",
            ),
            (
                "[line]\nvoltage_v = 25000",
                "line.voltage_v: line voltage must be in [400, 3900] V",
            ),
            (
                "[motor]\nfield_inductance_h = 1e-9",
                "motor.field_inductance_h: winding inductance must be in [0.01, 1000] mH",
            ),
            (
                "[motor]\nmax_speed_rpm = 20000",
                "motor.max_speed_rpm: motor maximum speed must be in (0, 10000] rpm",
            ),
            (
                "[motor]\narmature_resistance_ohm = 50",
                "motor.armature_resistance_ohm: winding resistance must be in [0, 10] Ω",
            ),
            (
                "[circuit]\nseries_resistance_ohm = [1e4, 0]",
                "circuit.series_resistance_ohm[0]: circuit resistance must be in [0, 100] Ω",
            ),
            (
                "[control]\noverload_current_a = 1e6",
                "control.overload_current_a: relay current must be in (0, 5000] A",
            ),
            (
                "[control.automatic]\ntarget_speed_kmh = 1000",
                "control.automatic.target_speed_kmh: target speed must be in (0, 400] km/h",
            ),
            (
                "[control.automatic]\nmin_dwell_s = 3600",
                "control.automatic.min_dwell_s: dwell time must be in (0, 60] s",
            ),
            (
                "[train]\nmass_t = 1e6",
                "train.mass_t: trailing mass must be in [0, 100000] t",
            ),
            (
                "[adhesion]\nregularisation_speed_m_s = 30",
                "adhesion.regularisation_speed_m_s: regularisation speed must be in (0, 1] m/s",
            ),
            (
                "[simulation]\noutput_interval_s = 1e-9",
                "simulation.output_interval_s: output interval must be in [0.000001, 1000000] s",
            ),
        ];
        for (text, start) in cases {
            let msg = issues_of(text);
            assert!(msg.starts_with(start), "{text}: {msg}");
        }
        // A sign error keeps its own rule.
        assert_eq!(
            issues_of("[drive]\ngear_ratio = -4"),
            "drive.gear_ratio: must be > 0, got -4"
        );
    }

    #[test]
    fn the_wheel_load_uses_the_contact_models_limit() {
        let msg = longitudinal_issues_of("[locomotive]\nmass_t = 250\nwheelsets = 2");
        assert!(
            msg.starts_with(
                "locomotive.mass_t: its static wheel load over 2 wheelsets is 613 kN: wheel load \
                 must be in (0, 500] kN"
            ),
            "{msg}"
        );
        assert!(longitudinal_issues_of("[locomotive]\nmass_t = 250\nwheelsets = 4").is_empty());
    }

    #[test]
    fn a_run_that_cannot_fit_in_its_step_cap_is_refused_naming_both_values() {
        let msg = issues_of("[simulation]\nduration_s = 1e6\noutput_interval_s = 1");
        assert_eq!(
            msg,
            "simulation.max_steps: the run needs at least simulation.duration_s / \
             simulation.max_step_s = 1000000 s / 1 s = 1000000 solver steps; raise \
             simulation.max_steps or simulation.max_step_s, or shorten the run, got 100000"
        );
        assert!(issues_of(
            "[simulation]\nduration_s = 1e6\noutput_interval_s = 1\nmax_steps = 1000000"
        )
        .is_empty());
        let msg = issues_of("[simulation]\nmax_steps = 0");
        assert!(
            msg.starts_with("simulation.max_steps: must be from 1 to 100000000"),
            "{msg}"
        );
    }

    #[test]
    fn toml_syntax_error_names_the_file() {
        let e = Scenario::from_sources(Some(("my.toml".into(), "[train\n")), &[]).unwrap_err();
        assert!(matches!(e, ScenarioError::Syntax { .. }));
        assert!(e.to_string().starts_with("my.toml: not valid TOML"), "{e}");
    }

    #[test]
    fn a_drive_damper_far_beyond_critical_is_refused() {
        // Found by fuzzing: damping_ratio = 4294967295 ran and booked negative gear losses.
        for (key, value) in [
            ("drive]\ndamping_ratio", "4294967295"),
            ("drive]\ntorsional_stiffness_nm_per_rad", "1e12"),
        ] {
            let text = format!("[{key} = {value}");
            let s = Scenario::from_sources(Some(("fuzz".into(), &text)), &[]);
            let e = s.expect_err("refused").to_string();
            assert!(e.contains(key.split('\n').next_back().unwrap()), "{e}");
        }
    }
}
