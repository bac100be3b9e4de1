//! The long fuzzing run of the library (ignored in the normal test run): scenario text, `--set`
//! assignments, scenarios built in code and profile files, many more cases than the property
//! tests and with harsher inputs. See `fuzzing/mod.rs` for the budget and replaying a seed:
//!
//! `TRACTIVE_FUZZ_SECONDS=400 cargo test --release -p tractive --test fuzz -- --ignored --test-threads=1 --nocapture`

mod fuzzing;

use std::path::Path;

use fuzzing::{fuzz, mutated_profile, mutated_scenario, set_assignment, Case, Rng};
use tractive::contact::profile::import::{parse_text, TextOptions};
use tractive::contact::profile::{simpack, smoothing, Profile, ProfileKind};
use tractive::scenario::{Scenario, ScenarioError, DEFAULT_SCENARIO_TOML};
use tractive::sim::solver::SolverError;
use tractive::sim::{simulate, SimError};

/// The default and every ready scenario, as starting points of the mutations.
const SCENARIOS: [&str; 6] = [
    DEFAULT_SCENARIO_TOML,
    include_str!("../../../scenarios/paper_slow_control.toml"),
    include_str!("../../../scenarios/paper_fast_control.toml"),
    include_str!("../../../scenarios/wet_rail_wheel_slip.toml"),
    include_str!("../../../scenarios/drawbar_gradient_curve.toml"),
    include_str!("../../../scenarios/curve_transition.toml"),
];

/// Longest simulated time of a case that runs, s.
const SHORT_S: f64 = 2.0;

/// Most output rows of a case that runs.
const MAX_ROWS: f64 = 1e5;

/// A refusal says where: the file, the `--set` argument, or the scenario path of each value.
fn names_where(error: &ScenarioError, origin: &str) -> Result<(), String> {
    let fine = match error {
        ScenarioError::Read { path, .. } => !path.is_empty(),
        ScenarioError::Syntax { origin: o, .. } => o == origin,
        // Shown as `--set ASSIGNMENT: …`, which names the option even when it is empty.
        ScenarioError::Override { .. } => true,
        ScenarioError::Invalid(issues) => {
            !issues.is_empty()
                && issues
                    .iter()
                    .all(|i| !i.path.is_empty() && i.path != "." && !i.rule.is_empty())
        }
    };
    if fine {
        Ok(())
    } else {
        Err(format!("refused without saying where: {error:?}"))
    }
}

/// Shortens a loaded scenario so that a case stays cheap, keeping every other value.
fn shorten(scenario: &mut Scenario) {
    let sim = &mut scenario.simulation;
    sim.duration_s = sim.duration_s.min(SHORT_S);
    if sim.output_interval_s > 0.0 && sim.duration_s / sim.output_interval_s > MAX_ROWS {
        sim.duration_s = sim.output_interval_s * MAX_ROWS;
    }
}

/// Runs `scenario`: a refusal must name a scenario path, a solver failure is an answer, and a
/// finished run must hold finite results, losses that are not negative and a balanced energy
/// account.
fn run_checked(case: &mut Case, scenario: &Scenario) -> Result<(), String> {
    let sim = match simulate(scenario, &mut |_| {}) {
        Ok(sim) => sim,
        Err(SimError::Invalid(e)) => {
            case.outcome("refused");
            return names_where(&e, "");
        }
        Err(SimError::Build(_)) => {
            case.outcome("build failed");
            return Ok(());
        }
        Err(SimError::Solver(_)) => {
            case.outcome("solver refused");
            return Ok(());
        }
        Err(SimError::Output(e)) => {
            return Err(format!("the in-memory recording cannot fail, yet: {e}"));
        }
    };
    if let Some(stop) = &sim.solver_stop {
        case.outcome(match stop {
            SolverError::TooManySteps { .. } => "step cap",
            _ => "solver failed",
        });
        return match sim.findings.problems.is_empty() {
            true => Err(format!(
                "the solver stopped the run ({stop}), yet no problem says so"
            )),
            false => Ok(()),
        };
    }
    case.outcome("ran");
    let e = &sim.energy;
    let losses = [
        ("circuit_losses", e.circuit_losses),
        ("starting_resistor_losses", e.starting_resistor_losses),
        ("switching_losses", e.switching_losses),
        ("creep_losses", e.creep_losses),
        ("gear_losses", e.gear_losses),
        ("damping_losses", e.damping_losses),
        ("running_resistance_work", e.running_resistance_work),
        ("curve_resistance_work", e.curve_resistance_work),
    ];
    let others = [
        ("from_line", e.from_line),
        ("gradient_work", e.gradient_work),
        ("stored", e.stored),
        ("end speed", sim.end.speed),
        ("end position", sim.end.position),
        ("peak main current", sim.tracked.peak_main_current_a),
    ];
    for (name, v) in losses.iter().chain(&others) {
        if !v.is_finite() {
            return Err(format!("{name} is {v} after a finished run"));
        }
    }
    let scale = losses
        .iter()
        .chain(&others[..3])
        .map(|(_, v)| v.abs())
        .fold(1.0, f64::max);
    // A loss is integrated as a state, so it is as exact as the error control allows.
    let noise = 10.0 * scenario.simulation.relative_tolerance * scale;
    for (name, v) in losses {
        if v < -noise {
            return Err(format!(
                "{name} is negative: {v} J (largest term {scale} J)"
            ));
        }
    }
    // The quadratures of the energy are as exact as the solver's error control.
    let tolerance = (50.0 * scenario.simulation.relative_tolerance).max(1e-2);
    let spent = losses.iter().map(|(_, v)| v).sum::<f64>() - e.starting_resistor_losses
        + e.gradient_work
        + e.stored;
    if (e.from_line - spent).abs() > tolerance * scale {
        return Err(format!(
            "the energy account does not balance: {} J from the line, {spent} J spent ({e:?})",
            e.from_line
        ));
    }
    for i in 0..sim.recording.len() {
        if let Some(bad) = sim.recording.row(i).iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "timeseries row {i}: {} is {}",
                sim.recording.signals()[bad].name,
                sim.recording.row(i)[bad]
            ));
        }
    }
    Ok(())
}

/// Loads from text and overrides; a refusal must say where, a scenario that loads must run
/// (shortened) without nonsense.
fn load_and_run(case: &mut Case, text: Option<&str>, overrides: &[String]) -> Result<(), String> {
    let origin = "fuzz.toml";
    match Scenario::from_sources(text.map(|t| (origin.to_string(), t)), overrides) {
        Err(e) => {
            case.outcome("refused");
            names_where(&e, origin)
        }
        Ok(mut scenario) => {
            shorten(&mut scenario);
            run_checked(case, &scenario)
        }
    }
}

/// Every value path of the default scenario, as `--set` takes them.
fn scenario_paths() -> Vec<String> {
    fn walk(prefix: &str, table: &toml::Table, paths: &mut Vec<String>) {
        for (key, value) in table {
            let path = if prefix.is_empty() {
                key.clone()
            } else {
                format!("{prefix}.{key}")
            };
            match value {
                toml::Value::Table(inner) => walk(&path, inner, paths),
                _ => paths.push(path),
            }
        }
    }
    let table: toml::Table = DEFAULT_SCENARIO_TOML.parse().expect("the default is TOML");
    let mut paths = Vec::new();
    walk("", &table, &mut paths);
    paths.extend(
        [
            "adhesion.friction_coefficient",
            "control.schedule",
            "train.coaches",
            "simulation.signals",
            "track.gauge_mm",
            "track.rail_centre_distance_mm",
            "track.rail_inclination",
            "track.irregularities.spectrum",
            "track.irregularities.step_m",
            "track.irregularities.wavelength_max_m",
        ]
        .map(String::from),
    );
    paths
}

#[test]
#[ignore = "long fuzzing run: TRACTIVE_FUZZ_SECONDS=… cargo test --release -- --ignored fuzz"]
fn fuzz_scenario_text() {
    fuzz(
        "tractive",
        "fuzz",
        "fuzz_scenario_text",
        |case: &mut Case| {
            let text = if case.rng.chance(0.05) {
                fuzzing::unicode_text(&mut case.rng, 400)
            } else {
                let base = *case.rng.pick(&SCENARIOS);
                mutated_scenario(&mut case.rng, base)
            };
            case.input(text.clone());
            load_and_run(case, Some(&text), &[])
        },
    );
}

#[test]
#[ignore = "long fuzzing run: TRACTIVE_FUZZ_SECONDS=… cargo test --release -- --ignored fuzz"]
fn fuzz_set() {
    let paths = scenario_paths();
    fuzz("tractive", "fuzz", "fuzz_set", |case: &mut Case| {
        let base = case.rng.chance(0.3).then(|| *case.rng.pick(&SCENARIOS));
        let overrides: Vec<String> = (0..1 + case.rng.below(5))
            .map(|_| set_assignment(&mut case.rng, &paths))
            .collect();
        case.input(format!(
            "file: {:?}, --set {overrides:?}",
            base.and_then(|b| b.lines().next())
        ));
        load_and_run(case, base, &overrides)
    });
}

/// Any value of the TOML type of `old`: floats arbitrary or the old one scaled, integers from
/// 0 to huge, arrays resized, and a string that is one of the scenario's words another of its
/// words.
fn same_type(rng: &mut Rng, old: &toml::Value) -> toml::Value {
    use toml::Value;
    const WORDS: &[&[&str]] = &[
        &["automatic", "schedule"],
        &["dry", "wet", "wet_linear_fit"],
        &["polach", "ideal"],
        &["lumped", "drawbar"],
        &["all", "figures", "summary_only"],
        &["left", "right"],
        &["1:40", "1:20", "none"],
        &["erri_low", "erri_high", "fra_1", "fra_6"],
    ];
    match old {
        Value::Float(v) if rng.chance(0.5) => Value::Float(rng.scaled(*v)),
        Value::Float(_) => Value::Float(rng.any_f64()),
        Value::Integer(i) => Value::Integer(match rng.below(4) {
            0 => rng.below(20) as i64,
            1 => *rng.pick(&[0, 1, 2, 3, 4, 8, 12, 13, 100, 101, u32::MAX as i64]),
            2 => (rng.next_u64() >> 1) as i64,
            _ => (*i).saturating_add(rng.below(5) as i64 - 2).max(0),
        }),
        Value::Boolean(b) => Value::Boolean(!b),
        Value::String(s) => {
            let words = WORDS
                .iter()
                .find(|w| w.contains(&s.as_str()))
                .copied()
                .unwrap_or(&[]);
            if words.is_empty() || rng.chance(0.02) {
                Value::String(fuzzing::unicode_text(rng, 30))
            } else {
                Value::String(rng.pick(words).to_string())
            }
        }
        Value::Array(items) => {
            let template = items.first().cloned().unwrap_or(Value::Float(0.0));
            let len = match rng.below(6) {
                0 => 0,
                1 => 1,
                2 => 1 + rng.below(2000),
                _ => items.len().saturating_add(rng.below(5)).saturating_sub(2),
            };
            Value::Array(
                (0..len)
                    .map(|i| match items.get(i) {
                        Some(item) if rng.chance(0.7) => item.clone(),
                        _ => same_type(rng, &template),
                    })
                    .collect(),
            )
        }
        Value::Table(t) => {
            let mut t = t.clone();
            let keys: Vec<String> = t.keys().cloned().collect();
            if let Some(k) = keys.get(rng.below(keys.len().max(1))) {
                let v = same_type(rng, &t[k]);
                t.insert(k.clone(), v);
            }
            Value::Table(t)
        }
        Value::Datetime(_) => old.clone(),
    }
}

/// Every place in `tree` a value can change: its path as keys and array indices.
fn places(tree: &toml::Value, at: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    match tree {
        toml::Value::Table(t) => {
            for (k, v) in t {
                at.push(k.clone());
                places(v, at, out);
                at.pop();
            }
        }
        toml::Value::Array(items) => {
            out.push(at.clone());
            for (i, v) in items.iter().enumerate() {
                at.push(i.to_string());
                places(v, at, out);
                at.pop();
            }
        }
        _ => out.push(at.clone()),
    }
}

fn at_mut<'a>(tree: &'a mut toml::Value, path: &[String]) -> &'a mut toml::Value {
    path.iter().fold(tree, |node, key| match node {
        toml::Value::Table(t) => t.get_mut(key).expect("a place of the tree"),
        toml::Value::Array(items) => &mut items[key.parse::<usize>().expect("an index")],
        _ => unreachable!("places lead through tables and arrays"),
    })
}

/// A scenario built in code: the default with 1–10 fields of the struct set to arbitrary values
/// of their type (through its serialised tree, so every field can be reached), and some optional
/// fields filled in. Not validated: `simulate` must refuse what is wrong.
fn arbitrary_scenario(rng: &mut Rng, default: &toml::Value) -> Option<Scenario> {
    let mut tree = default.clone();
    {
        let table = tree.as_table_mut()?;
        if rng.chance(0.3) {
            let mu = toml::Value::Float(rng.any_f64());
            table["adhesion"]
                .as_table_mut()?
                .insert("friction_coefficient".into(), mu);
        }
        if rng.chance(0.3) {
            let entries = (0..rng.below(6))
                .map(|_| {
                    let mut e = toml::Table::new();
                    e.insert("t_s".into(), toml::Value::Float(rng.any_f64()));
                    e.insert(
                        "position".into(),
                        toml::Value::Integer(rng.below(60) as i64),
                    );
                    e.insert(
                        "field_step".into(),
                        toml::Value::Integer(rng.below(8) as i64),
                    );
                    toml::Value::Table(e)
                })
                .collect();
            let control = table["control"].as_table_mut()?;
            control.insert("schedule".into(), toml::Value::Array(entries));
        }
        if rng.chance(0.2) {
            let segments = table["track"].as_table_mut()?["segments"].as_array_mut()?;
            for s in segments.iter_mut() {
                let r = toml::Value::Float(rng.any_f64());
                s.as_table_mut()?.insert("curve_radius_m".into(), r);
            }
        }
    }
    for _ in 0..1 + rng.below(10) {
        let mut all = Vec::new();
        places(&tree, &mut Vec::new(), &mut all);
        let path = rng.pick(&all).clone();
        let node = at_mut(&mut tree, &path);
        *node = same_type(rng, node);
    }
    let mut scenario: Scenario = tree.try_into().ok()?;
    if rng.chance(0.95) {
        scenario.simulation.duration_s = rng.range(1e-3, SHORT_S);
    }
    shorten(&mut scenario);
    Some(scenario)
}

#[test]
#[ignore = "long fuzzing run: TRACTIVE_FUZZ_SECONDS=… cargo test --release -- --ignored fuzz"]
fn fuzz_simulate() {
    let default = toml::Value::try_from(Scenario::eu07_default().expect("the default loads"))
        .expect("a scenario serialises");
    fuzz("tractive", "fuzz", "fuzz_simulate", |case: &mut Case| {
        let Some(scenario) = arbitrary_scenario(&mut case.rng, &default) else {
            case.outcome("not a scenario");
            return Ok(());
        };
        case.input(scenario.to_toml());
        run_checked(case, &scenario)
    });
}

/// A profile that reads must be usable: finite over its range, and resampling and smoothing
/// give a profile or an error.
fn use_profile(rng: &mut Rng, profile: &Profile) -> Result<(), String> {
    let (lo, hi) = profile.y_range();
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(format!("a profile over [{lo}, {hi}] was accepted"));
    }
    for _ in 0..20 {
        let y = rng.range(lo, hi);
        let (z, slope) = (profile.value(y), profile.slope(y));
        if !(z.is_finite() && slope.is_finite()) {
            return Err(format!("z({y}) = {z}, slope {slope}"));
        }
    }
    let spacing = if rng.chance(0.5) {
        rng.any_f64().abs()
    } else {
        rng.range(1e-5, 5e-3)
    };
    if let Ok(resampled) = smoothing::resample(profile, spacing) {
        let _ = smoothing::smooth(&resampled, rng.below(30));
    }
    let _ = smoothing::smooth(profile, *rng.pick(&[0, 1, 3, 10, 100, 1000, usize::MAX]));
    Ok(())
}

/// The profile fixtures (SIMPACK and text) as starting points of the mutations.
const PROFILES: [(&str, &str); 3] = [
    (
        "s1002.prw",
        include_str!("data/profiles/s1002_generated.prw"),
    ),
    (
        "uic60.prr",
        include_str!("data/profiles/uic60_generated.prr"),
    ),
    ("s1002.csv", include_str!("data/profiles/s1002_tread.csv")),
];

#[test]
#[ignore = "long fuzzing run: TRACTIVE_FUZZ_SECONDS=… cargo test --release -- --ignored fuzz"]
fn fuzz_profiles() {
    fuzz("tractive", "fuzz", "fuzz_profiles", |case: &mut Case| {
        let (name, base) = *case.rng.pick(&PROFILES);
        let content = mutated_profile(&mut case.rng, base);
        case.input(format!("{name}: {content}"));
        for kind in [ProfileKind::Wheel, ProfileKind::Rail] {
            let path = Path::new(name);
            let read = [
                parse_text(path, &content, TextOptions::mm(kind)),
                simpack::parse(path, &content, Some(kind)),
                simpack::parse(path, &content, None),
            ];
            for profile in read.iter().flatten() {
                case.outcome("read");
                use_profile(&mut case.rng, profile)?;
            }
        }
        Ok(())
    });
}
