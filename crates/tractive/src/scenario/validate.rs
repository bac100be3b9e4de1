//! Physical plausibility checks of a deserialised scenario; all broken rules are collected.

use super::{ControlMode, Scenario, ScenarioIssue};

/// Most coaches a drawbar train may have.
const MAX_COACHES: usize = 100;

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
            self.non_negative(&format!("{path}[{i}]"), v);
        }
    }
}

/// Every rule a scenario must satisfy beyond its types.
pub(super) fn check(s: &Scenario) -> Vec<ScenarioIssue> {
    let mut c = Checker { issues: Vec::new() };

    let sim = &s.simulation;
    c.positive("simulation.duration_s", sim.duration_s);
    c.positive("simulation.output_interval_s", sim.output_interval_s);
    c.positive("simulation.max_step_s", sim.max_step_s);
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

    c.positive("line.voltage_v", s.line.voltage_v);
    c.non_negative("line.supply_resistance_ohm", s.line.supply_resistance_ohm);

    let m = &s.motor;
    c.non_negative("motor.armature_resistance_ohm", m.armature_resistance_ohm);
    c.non_negative("motor.field_resistance_ohm", m.field_resistance_ohm);
    c.positive("motor.armature_inductance_h", m.armature_inductance_h);
    c.positive("motor.field_inductance_h", m.field_inductance_h);
    c.positive("motor.rotor_inertia_kgm2", m.rotor_inertia_kgm2);
    check_magnetisation(
        &mut c,
        &m.magnetisation.current_a,
        &m.magnetisation.k_vs_per_rad,
    );

    let circuit = &s.circuit;
    c.non_negative("circuit.fixed_resistance_ohm", circuit.fixed_resistance_ohm);
    c.resistances(
        "circuit.series_resistance_ohm",
        &circuit.series_resistance_ohm,
    );
    c.resistances(
        "circuit.series_parallel_resistance_ohm",
        &circuit.series_parallel_resistance_ohm,
    );
    for (i, &v) in circuit.field_shunt_ohm.iter().enumerate() {
        c.positive(&format!("circuit.field_shunt_ohm[{i}]"), v);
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

    let d = &s.drive;
    c.positive("drive.gear_ratio", d.gear_ratio);
    c.fraction("drive.gear_efficiency", d.gear_efficiency);
    c.positive("drive.wheelset_inertia_kgm2", d.wheelset_inertia_kgm2);
    if d.flexible {
        c.positive(
            "drive.torsional_stiffness_nm_per_rad",
            d.torsional_stiffness_nm_per_rad,
        );
        c.non_negative("drive.damping_ratio", d.damping_ratio);
    }

    c.positive("locomotive.mass_t", s.locomotive.mass_t);
    let wheelsets = s.locomotive.wheelsets;
    if !(2..=12).contains(&wheelsets) || wheelsets % 2 != 0 {
        c.fail(
            "locomotive.wheelsets",
            "must be an even number from 2 to 12 (two equal groups of motors)",
            wheelsets,
        );
    }
    c.positive("locomotive.wheel_diameter_m", s.locomotive.wheel_diameter_m);

    let a = &s.adhesion;
    // Checked whatever the model, so that switching to `polach` later cannot expose nonsense.
    if let Err(e) = a.polach().validate() {
        c.fail(&format!("adhesion.{}", e.field), &e.rule, e.value);
    }
    c.positive(
        "adhesion.regularisation_speed_m_s",
        a.regularisation_speed_m_s,
    );
    c.positive("adhesion.rail_crown_radius_m", a.rail_crown_radius_m);

    let t = &s.train;
    c.non_negative("train.mass_t", t.mass_t);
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
        c.positive(
            "train.drawbar_stiffness_n_per_m",
            t.drawbar_stiffness_n_per_m,
        );
        c.non_negative(
            "train.drawbar_damping_n_s_per_m",
            t.drawbar_damping_n_s_per_m,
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
    c.issues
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
    c.positive("control.overload_current_a", ctl.overload_current_a);
    let auto = &ctl.automatic;
    c.positive(
        "control.automatic.notching_current_a",
        auto.notching_current_a,
    );
    if c.finite("control.automatic.min_dwell_s", auto.min_dwell_s) && auto.min_dwell_s <= 0.0 {
        c.fail(
            "control.automatic.min_dwell_s",
            "must be > 0: the start-up relay notches only after the current had time to rise",
            auto.min_dwell_s,
        );
    }
    c.positive("control.automatic.target_speed_kmh", auto.target_speed_kmh);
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

#[cfg(test)]
mod tests {
    use crate::scenario::{Scenario, ScenarioError};

    fn issues_of(toml_text: &str) -> String {
        match Scenario::from_sources(Some(("test.toml".into(), toml_text)), &[]) {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn default_scenario_is_valid() {
        assert!(Scenario::eu07_default().is_ok());
    }

    #[test]
    fn negative_mass_is_named_with_its_path() {
        let msg = issues_of("[locomotive]\nmass_t = -5");
        assert_eq!(msg, "locomotive.mass_t: must be > 0, got -5");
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
    fn odd_or_out_of_range_wheelset_counts_are_rejected() {
        let rule = "must be an even number from 2 to 12 (two equal groups of motors)";
        for n in [0, 3, 14] {
            let msg = issues_of(&format!("[locomotive]\nwheelsets = {n}"));
            assert_eq!(msg, format!("locomotive.wheelsets: {rule}, got {n}"));
        }
        for n in [2, 6, 12] {
            assert_eq!(issues_of(&format!("[locomotive]\nwheelsets = {n}")), "");
        }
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
        let msg = issues_of("[locomotive]\nmass_t = -1\nwheel_diameter_m = 0");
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
    fn toml_syntax_error_names_the_file() {
        let e = Scenario::from_sources(Some(("my.toml".into(), "[train\n")), &[]).unwrap_err();
        assert!(matches!(e, ScenarioError::Syntax { .. }));
        assert!(e.to_string().starts_with("my.toml: not valid TOML"), "{e}");
    }
}
