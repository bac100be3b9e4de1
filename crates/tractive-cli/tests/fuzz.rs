//! The long fuzzing run of the `tractive` binary (ignored in the normal test run): `contact
//! point`, `contact geometry`, `contact creep` and `run` with generated options, profile files,
//! scenario files and `--set` assignments. Every outcome must be exit 0, 1 or 2 (never 101, a
//! signal or a hang), an exit 2 must name an option, file or scenario path it was given, and it
//! must leave no output and no temporary directory. See `tractive/tests/fuzzing/mod.rs` for the
//! budget and replaying a seed:
//!
//! `TRACTIVE_FUZZ_SECONDS=400 cargo test --release -p tractive-cli --test fuzz -- --ignored --test-threads=1 --nocapture`

#[path = "../../tractive/tests/fuzzing/mod.rs"]
mod fuzzing;

use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use fuzzing::{fuzz, mutated_profile, mutated_scenario, set_assignment, Case, Rng, HANG};

/// The default and every ready scenario, as starting points of the mutations.
const SCENARIOS: [&str; 6] = [
    tractive::scenario::DEFAULT_SCENARIO_TOML,
    include_str!("../../../scenarios/paper_slow_control.toml"),
    include_str!("../../../scenarios/paper_fast_control.toml"),
    include_str!("../../../scenarios/wet_rail_wheel_slip.toml"),
    include_str!("../../../scenarios/drawbar_gradient_curve.toml"),
    include_str!("../../../scenarios/curve_transition.toml"),
];

/// Profile fixtures as starting points: wheel or rail, and the text.
const PROFILES: [(&str, &str); 3] = [
    (
        "wheel",
        include_str!("../../tractive/tests/data/profiles/s1002_generated.prw"),
    ),
    (
        "rail",
        include_str!("../../tractive/tests/data/profiles/uic60_generated.prr"),
    ),
    (
        "wheel",
        include_str!("../../tractive/tests/data/profiles/s1002_tread.csv"),
    ),
];

/// A command line being built, with what an exit-2 message may name.
struct Line {
    args: Vec<String>,
    /// Options, file paths and positional arguments given.
    names: Vec<String>,
}

impl Line {
    fn new(command: &[&str]) -> Line {
        Line {
            args: command.iter().map(|s| s.to_string()).collect(),
            names: Vec::new(),
        }
    }

    fn flag(&mut self, option: &str) {
        self.args.push(option.to_string());
        self.names.push(option.to_string());
    }

    /// `--option=value` (the `=` keeps values such as `-1e5` or `` attached; an argument
    /// cannot hold NUL).
    fn option(&mut self, option: &str, value: &str) {
        self.args
            .push(format!("{option}={}", value.replace('\0', "")));
        self.names.push(option.to_string());
    }

    fn file(&mut self, option: &str, path: &Path) {
        self.option(option, &path.display().to_string());
        self.names.push(path.display().to_string());
    }
}

/// A value for an option: mostly within `plausible`, else any number or text at all.
fn value(rng: &mut Rng, plausible: (f64, f64)) -> String {
    match rng.below(10) {
        0..=5 => format!("{}", rng.range(plausible.0, plausible.1)),
        6..=8 => fuzzing::number_text(rng),
        _ => fuzzing::value_text(rng),
    }
}

/// Some of `options` (name, plausible range) with values.
fn numeric_options(rng: &mut Rng, line: &mut Line, options: &[(&str, (f64, f64))], p: f64) {
    for (option, plausible) in options {
        if rng.chance(p) {
            let v = value(rng, *plausible);
            line.option(option, &v);
        }
    }
}

/// The options shared by the contact commands: profiles (built in or mutated files),
/// inclination, resampling and smoothing, track and wheelset dimensions.
fn profile_options(rng: &mut Rng, line: &mut Line, dir: &Path) -> Result<String, String> {
    let mut files = String::new();
    for side in ["--wheel", "--rail"] {
        if rng.chance(0.3) {
            let (kind, base) = *rng.pick(&PROFILES);
            let ext = rng.pick(&["prw", "prr", "txt", "csv", ""]);
            let path = dir.join(format!("{kind}{side}.{ext}"));
            let content = mutated_profile(rng, base);
            std::fs::write(&path, &content).map_err(|e| format!("writing {path:?}: {e}"))?;
            files.push_str(&format!("{}:\n{content}\n", path.display()));
            line.file(side, &path);
        } else if rng.chance(0.1) {
            let builtin = *rng.pick(&["s1002", "uic60", "S1002", "", "missing.prw"]);
            line.file(side, Path::new(builtin));
        }
    }
    if rng.chance(0.2) {
        let inclination = *rng.pick(&["1:40", "1:20", "none", "0", "1:30", "x"]);
        line.option("--inclination", inclination);
    }
    if rng.chance(0.15) {
        let v = value(rng, (0.05, 2.0));
        line.option("--resample-mm", &v);
    }
    if rng.chance(0.15) {
        let n = match rng.below(3) {
            0 => rng.below(20).to_string(),
            1 => rng
                .pick(&["0", "1000", "1001", "-1", "1e3", "x"])
                .to_string(),
            _ => fuzzing::number_text(rng),
        };
        line.option("--smooth-points", &n);
    }
    numeric_options(
        rng,
        line,
        &[
            ("--gauge-mm", (1430.0, 1440.0)),
            ("--gauge-depth-mm", (10.0, 16.0)),
            ("--back-to-back-mm", (1355.0, 1365.0)),
            ("--tape-offset-mm", (65.0, 75.0)),
            ("--wheel-radius-mm", (400.0, 650.0)),
        ],
        0.1,
    );
    Ok(files)
}

/// Creep-law and material options of `contact point` and `contact creep`.
fn law_options(rng: &mut Rng, line: &mut Line) {
    numeric_options(
        rng,
        line,
        &[
            ("--mu", (0.1, 0.6)),
            ("--shear-modulus-gpa", (60.0, 100.0)),
            ("--poisson", (0.2, 0.35)),
        ],
        0.15,
    );
    if rng.chance(0.15) {
        let grid = match rng.below(3) {
            0 => format!("{}x{}", 1 + rng.below(40), 1 + rng.below(40)),
            1 => rng
                .pick(&["0x5", "1000x1000", "1001x1", "5", "x", "5X5", "-1x5"])
                .to_string(),
            _ => format!(
                "{}x{}",
                fuzzing::number_text(rng),
                fuzzing::number_text(rng)
            ),
        };
        line.option("--fastsim-grid", &grid);
    }
    if rng.chance(0.1) {
        let bound = *rng.pick(&["elliptic", "parabolic", "square"]);
        line.option("--fastsim-bound", bound);
    }
}

/// Now and then an option twice, an unknown one or a stray argument.
fn odd_arguments(rng: &mut Rng, line: &mut Line) {
    if rng.chance(0.03) {
        if let Some(first) = line.args.iter().skip(2).find(|a| a.starts_with("--")) {
            let again = first.clone();
            line.args.push(again);
        }
    }
    if rng.chance(0.03) {
        line.flag("--no-such-option");
    }
    if rng.chance(0.03) {
        let stray = format!("x{}", fuzzing::unicode_text(rng, 6).replace('\0', ""));
        line.args.push(stray.clone());
        line.names.push(stray);
    }
}

struct Outcome {
    code: Option<i32>,
    stderr: String,
    stdout: String,
}

/// Runs the binary on `line` in `dir`, killing it after [`HANG`].
fn spawn(line: &Line, dir: &Path) -> Result<Outcome, String> {
    let out_path = dir.join("stdout.txt");
    let err_path = dir.join("stderr.txt");
    let open = |p: &Path| File::create(p).map_err(|e| format!("{p:?}: {e}"));
    let mut child = Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(&line.args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(open(&out_path)?)
        .stderr(open(&err_path)?)
        .spawn()
        .map_err(|e| format!("the binary does not start: {e}"))?;
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            break status;
        }
        if started.elapsed() > HANG {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("a hang: killed after {HANG:?}"));
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let read =
        |p: &Path| String::from_utf8_lossy(&std::fs::read(p).unwrap_or_default()).into_owned();
    let outcome = Outcome {
        code: status.code(),
        stderr: read(&err_path),
        stdout: read(&out_path),
    };
    if outcome.code.is_none() {
        return Err(format!("ended by a signal ({status}): {}", outcome.stderr));
    }
    Ok(outcome)
}

/// What every outcome must satisfy: exit 0, 1 or 2 and no panic; an exit 2 names an option
/// (one given, or the one whose default does not fit the others), a file or argument of
/// `line.names`, or with `scenario_paths` a scenario path (`error: train.mass_t: …`); no
/// temporary result directory is left in `dir`.
fn check(line: &Line, dir: &Path, o: &Outcome, scenario_paths: bool) -> Result<(), String> {
    let message = o.stderr.trim();
    if o.stderr.contains("panicked") || !matches!(o.code, Some(0..=2)) {
        return Err(format!("exit {:?}: {message}", o.code));
    }
    if o.code == Some(2) {
        let named = line
            .names
            .iter()
            .any(|n| !n.is_empty() && message.contains(n.as_str()))
            || message
                .match_indices("--")
                .any(|(i, _)| message[i + 2..].starts_with(|c: char| c.is_ascii_lowercase()));
        let at_path = scenario_paths
            && message
                .strip_prefix("error: ")
                .and_then(|m| m.split_once(": "))
                .is_some_and(|(path, _)| !path.is_empty() && path != "(top level)");
        if !(named || at_path) {
            return Err(format!(
                "exit 2 without naming an option or path: {message}"
            ));
        }
    }
    let leftovers: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| e.to_string())?
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(".tractive-"))
        })
        .collect();
    if !leftovers.is_empty() {
        return Err(format!("temporary files left: {leftovers:?}"));
    }
    Ok(())
}

/// An exit 2 writes nothing; a success writes its result files.
fn check_out(o: &Outcome, out: &Path, files: &[&str]) -> Result<(), String> {
    match o.code {
        Some(2) if out.exists() => Err(format!("exit 2 but {out:?} was written")),
        Some(0) => match files.iter().find(|f| !out.join(f).is_file()) {
            Some(missing) => Err(format!("exit 0 without {missing}")),
            None => Ok(()),
        },
        _ => Ok(()),
    }
}

/// Builds a command line in a fresh directory, runs it and checks its outcome.
fn case_in_dir(
    case: &mut Case,
    build: impl FnOnce(&mut Rng, &Path) -> Result<(Line, String), String>,
    after: impl FnOnce(&Outcome, &Path) -> Result<(), String>,
    scenario_paths: bool,
) -> Result<(), String> {
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    let (line, files) = build(&mut case.rng, dir.path())?;
    case.input(format!("tractive {}\n{files}", shell_words(&line.args)));
    let outcome = spawn(&line, dir.path())?;
    case.outcome(match outcome.code {
        Some(0) => "exit 0",
        Some(1) => "exit 1",
        Some(2) => "exit 2",
        _ => "other",
    });
    check(&line, dir.path(), &outcome, scenario_paths)?;
    after(&outcome, dir.path())
}

/// Arguments quoted for a shell, to replay by hand.
fn shell_words(args: &[String]) -> String {
    args.iter()
        .map(|a| format!("'{}'", a.replace('\'', "'\\''")))
        .collect::<Vec<_>>()
        .join(" ")
}

#[test]
#[ignore = "long fuzzing run: TRACTIVE_FUZZ_SECONDS=… cargo test --release -- --ignored fuzz"]
fn fuzz_contact_point() {
    fuzz(
        "tractive-cli",
        "fuzz",
        "fuzz_contact_point",
        |case: &mut Case| {
            case_in_dir(
                case,
                |rng, dir| {
                    let mut line = Line::new(&["contact", "point"]);
                    numeric_options(
                        rng,
                        &mut line,
                        &[
                            ("--y-mm", (-10.0, 10.0)),
                            ("--yaw-mrad", (-10.0, 10.0)),
                            ("--speed-kmh", (0.0, 300.0)),
                            ("--omega-rad-s", (0.0, 140.0)),
                            ("--lateral-velocity-m-s", (-1.0, 1.0)),
                            ("--regularisation-speed-m-s", (0.01, 1.0)),
                        ],
                        0.4,
                    );
                    match rng.below(4) {
                        0 => {
                            let v = value(rng, (0.01, 0.3));
                            line.option("--penetration-mm", &v);
                        }
                        1 => {
                            let (z, roll) = (value(rng, (-1.0, 1.0)), value(rng, (-5.0, 5.0)));
                            line.option("--vertical-mm", &z);
                            line.option("--roll-mrad", &roll);
                        }
                        2 => {
                            let loads = if rng.chance(0.5) {
                                value(rng, (20.0, 200.0))
                            } else {
                                format!(
                                    "{},{}",
                                    value(rng, (20.0, 200.0)),
                                    value(rng, (20.0, 200.0))
                                )
                            };
                            line.option("--load-kn", &loads);
                        }
                        _ => {}
                    }
                    if rng.chance(0.7) {
                        let creep = *rng.pick(&[
                            "polach-dry",
                            "polach-wet",
                            "polach-wet-fit",
                            "kalker",
                            "fastsim",
                            "polach",
                        ]);
                        line.option("--creep", creep);
                    }
                    law_options(rng, &mut line);
                    let files = profile_options(rng, &mut line, dir)?;
                    if rng.chance(0.5) {
                        line.flag("--json");
                    }
                    odd_arguments(rng, &mut line);
                    Ok((line, files))
                },
                |o, _| {
                    let json = o.code == Some(0) && o.stdout.trim_start().starts_with('{');
                    match json.then(|| serde_json::from_str::<serde_json::Value>(&o.stdout)) {
                        Some(Err(e)) => Err(format!("--json printed no JSON ({e}): {}", o.stdout)),
                        _ => Ok(()),
                    }
                },
                false,
            )
        },
    );
}

#[test]
#[ignore = "long fuzzing run: TRACTIVE_FUZZ_SECONDS=… cargo test --release -- --ignored fuzz"]
fn fuzz_contact_geometry() {
    fuzz(
        "tractive-cli",
        "fuzz",
        "fuzz_contact_geometry",
        |case: &mut Case| {
            case_in_dir(
                case,
                |rng, dir| {
                    let mut line = Line::new(&["contact", "geometry"]);
                    // Small ranges and coarse steps mostly, so that a case stays cheap.
                    line.option("--y-min-mm", &value(rng, (-8.0, -6.0)));
                    line.option("--y-max-mm", &value(rng, (6.0, 8.0)));
                    line.option("--step-mm", &value(rng, (0.2, 2.0)));
                    if rng.chance(0.4) {
                        let amplitudes: Vec<String> = (0..1 + rng.below(4))
                            .map(|_| value(rng, (0.5, 6.0)))
                            .collect();
                        line.option("--amplitudes-mm", &amplitudes.join(","));
                    }
                    numeric_options(rng, &mut line, &[("--two-point-gap-mm", (0.01, 1.0))], 0.2);
                    let files = profile_options(rng, &mut line, dir)?;
                    line.option("--out", "geometry");
                    odd_arguments(rng, &mut line);
                    Ok((line, files))
                },
                |o, dir| {
                    let files = ["geometry.csv", "conicity.csv", "profiles.csv"];
                    check_out(o, &dir.join("geometry"), &files)
                },
                false,
            )
        },
    );
}

#[test]
#[ignore = "long fuzzing run: TRACTIVE_FUZZ_SECONDS=… cargo test --release -- --ignored fuzz"]
fn fuzz_contact_creep() {
    fuzz(
        "tractive-cli",
        "fuzz",
        "fuzz_contact_creep",
        |case: &mut Case| {
            case_in_dir(
                case,
                |rng, dir| {
                    let mut line = Line::new(&["contact", "creep"]);
                    if rng.chance(0.6) {
                        let all = [
                            "polach-dry",
                            "polach-wet",
                            "polach-wet-fit",
                            "kalker",
                            "fastsim",
                        ];
                        let models: Vec<&str> =
                            (0..rng.below(4)).map(|_| *rng.pick(&all)).collect();
                        line.option("--models", &models.join(","));
                    }
                    if rng.chance(0.3) {
                        let direction = *rng.pick(&["longitudinal", "lateral", "spin"]);
                        line.option("--direction", direction);
                    }
                    if rng.chance(0.5) {
                        let points = match rng.below(3) {
                            0 => (2 + rng.below(100)).to_string(),
                            1 => rng
                                .pick(&["0", "1", "100000", "100001", "-5", "1e3"])
                                .to_string(),
                            _ => fuzzing::number_text(rng),
                        };
                        line.option("--points", &points);
                    } else {
                        line.option("--points", "20");
                    }
                    numeric_options(
                        rng,
                        &mut line,
                        &[
                            ("--max-creepage", (0.001, 0.1)),
                            ("--load-kn", (20.0, 200.0)),
                            ("--speed-kmh", (1.0, 300.0)),
                            ("--spin-per-m", (-1.0, 1.0)),
                            ("--y-mm", (-8.0, 8.0)),
                        ],
                        0.3,
                    );
                    law_options(rng, &mut line);
                    let files = profile_options(rng, &mut line, dir)?;
                    line.option("--out", "creep");
                    odd_arguments(rng, &mut line);
                    Ok((line, files))
                },
                |o, dir| check_out(o, &dir.join("creep"), &["creep.csv"]),
                false,
            )
        },
    );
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
    let table: toml::Table = tractive::scenario::DEFAULT_SCENARIO_TOML
        .parse()
        .expect("the default is TOML");
    let mut paths = Vec::new();
    walk("", &table, &mut paths);
    paths
}

#[test]
#[ignore = "long fuzzing run: TRACTIVE_FUZZ_SECONDS=… cargo test --release -- --ignored fuzz"]
fn fuzz_run() {
    let paths = scenario_paths();
    fuzz("tractive-cli", "fuzz", "fuzz_run", |case: &mut Case| {
        case_in_dir(
            case,
            |rng, dir| {
                let mut line = Line::new(&["run"]);
                let mut files = String::new();
                match rng.below(10) {
                    0..=5 => {
                        let base = *rng.pick(&SCENARIOS);
                        let text = mutated_scenario(rng, base);
                        let path = dir.join("scenario.toml");
                        std::fs::write(&path, &text).map_err(|e| e.to_string())?;
                        files = format!("{}:\n{text}\n", path.display());
                        line.args.push(path.display().to_string());
                        line.names.push(path.display().to_string());
                    }
                    6 => {
                        let missing = if rng.chance(0.5) { "missing.toml" } else { "." };
                        line.args.push(missing.to_string());
                        line.names.push(missing.to_string());
                    }
                    _ => {}
                }
                for _ in 0..rng.below(4) {
                    let assignment = set_assignment(rng, &paths);
                    line.option("--set", &assignment);
                }
                if rng.chance(0.9) {
                    let duration = format!("simulation.duration_s={}", rng.range(1e-3, 2.0));
                    line.option("--set", &duration);
                }
                if rng.chance(0.9) {
                    line.flag("--quiet");
                }
                line.option("--out", "out");
                odd_arguments(rng, &mut line);
                Ok((line, files))
            },
            |o, dir| {
                let files = [
                    "timeseries.csv",
                    "summary.json",
                    "events.csv",
                    "scenario.toml",
                ];
                check_out(o, &dir.join("out"), &files)?;
                if o.code != Some(0) {
                    return Ok(());
                }
                summary_is_finite(&dir.join("out/summary.json"))
            },
            true,
        )
    });
}

/// The summary of a finished run holds numbers (JSON writes NaN and infinity as null).
fn summary_is_finite(path: &Path) -> Result<(), String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let summary: serde_json::Value = serde_json::from_str(&text).map_err(|e| e.to_string())?;
    let balance = &summary["energy_balance"];
    for (key, v) in [
        "peak_main_current_a",
        "final_speed_kmh",
        "final_distance_m",
        "energy_from_line_mj",
        "peak_tractive_effort_kn",
    ]
    .map(|key| (key, &summary[key]))
    .into_iter()
    .chain([(
        "energy_balance.relative_residual",
        &balance["relative_residual"],
    )]) {
        if !v.is_number() {
            return Err(format!("summary {key} is {v}: {text}"));
        }
    }
    Ok(())
}
