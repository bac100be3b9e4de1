//! The `tractive` binary end to end: outputs of a run, bad input, the helper commands.

use std::path::Path;
use std::process::{Command, Output};

fn tractive(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .output()
        .expect("the binary starts")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn short_run(out: &Path, extra: &[&str]) -> Output {
    let out = out.to_str().expect("utf-8 path");
    let mut args = vec![
        "run",
        "--quiet",
        "--out",
        out,
        "--set",
        "simulation.duration_s=8",
    ];
    args.extend_from_slice(extra);
    tractive(&args)
}

#[test]
fn a_run_writes_every_output() {
    let dir = tempfile::tempdir().unwrap();
    let o = short_run(dir.path(), &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with(
            "t [s],position [-],field_step [-],grouping [-],R_D [Ω],I_line [A],I_t [A]"
        ),
        "{header}"
    );
    // 8 s at 0.05 s: 161 samples.
    assert_eq!(csv.lines().count(), 1 + 161);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    for key in [
        "peak_main_current_a",
        "time_to_40_kmh_s",
        "energy_from_line_mj",
        "energy_in_starting_resistors_mj",
        "peak_tractive_effort_kn",
        "peak_wheel_creepage",
        "final_speed_kmh",
        "final_distance_m",
        "solver",
    ] {
        assert!(summary.get(key).is_some(), "summary has {key}");
    }
    assert!(summary["solver"]["steps"].as_u64().unwrap() > 0);
    for file in [
        "scenario.toml",
        "events.csv",
        "plots/fig06_main_current.svg",
        "plots/fig06_main_current.png",
        "plots/tractive_effort_speed.svg",
        // The default vehicle is the multibody one: the run draws its lateral contact force.
        "plots/fig13_lateral_contact_force.svg",
    ] {
        assert!(dir.path().join(file).is_file(), "{file} written");
    }
}

#[test]
fn the_resolved_scenario_reproduces_the_run_bit_for_bit() {
    let first = tempfile::tempdir().unwrap();
    assert!(short_run(first.path(), &["--set", "train.mass_t=300"])
        .status
        .success());
    let second = tempfile::tempdir().unwrap();
    let resolved = first.path().join("scenario.toml");
    let o = tractive(&[
        "run",
        resolved.to_str().unwrap(),
        "--quiet",
        "--out",
        second.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let read = |d: &Path| std::fs::read(d.join("timeseries.csv")).unwrap();
    assert_eq!(read(first.path()), read(second.path()));
}

/// Each bad input: exit code 2, one clear message naming path, rule and value, earlier results kept.
#[test]
fn bad_input_is_reported_with_its_path_and_leaves_earlier_results_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let earlier = dir.path().join("timeseries.csv");
    std::fs::write(&earlier, "earlier results\n").unwrap();
    let scenario = dir.path().join("bad.toml");
    let cases: [(&str, &[&str], &str); 8] = [
        ("[train]\nmasss_t = 5\n", &[], "train.masss_t: unknown field `masss_t`"),
        ("[train]\nmass_t = \"heavy\"\n", &[], "train.mass_t: invalid type: string \"heavy\""),
        ("", &["--set", "locomotive.mass_t=-80"], "locomotive.mass_t: must be > 0, got -80"),
        ("[motor]\nfield_inductance_h = -0.008\n", &[], "motor.field_inductance_h: must be > 0, got -0.008"),
        ("[circuit]\nfixed_resistance_ohm = -0.5\n", &[], "circuit.fixed_resistance_ohm: must be >= 0, got -0.5"),
        (
            "[motor.magnetisation]\ncurrent_a = [0, 100, 200]\nk_vs_per_rad = [0, 9, 8]\n",
            &[],
            "motor.magnetisation.k_vs_per_rad[2]: magnetisation must not decrease (previous 9), got 8",
        ),
        (
            "[control]\nmode = \"schedule\"\nschedule = [{ t_s = 2, position = 1 }, { t_s = 1, position = 2 }]\n",
            &[],
            "control.schedule[1].t_s: the schedule must go forward in time (previous entry at 2 s), got 1",
        ),
        ("[track]\nsegments = []\n", &[], "track.segments: the track needs at least one segment, got []"),
    ];
    for (text, extra, expected) in cases {
        std::fs::write(&scenario, text).unwrap();
        let mut args = vec![
            "run",
            scenario.to_str().unwrap(),
            "--out",
            dir.path().to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let o = tractive(&args);
        assert_eq!(o.status.code(), Some(2), "{text}: {}", stderr(&o));
        let message = stderr(&o);
        assert!(
            message.contains(expected),
            "expected `{expected}` in `{message}`"
        );
        assert!(!message.contains("panicked"), "{message}");
        assert_eq!(
            std::fs::read_to_string(&earlier).unwrap(),
            "earlier results\n"
        );
        assert!(!dir.path().join("summary.json").exists());
    }
}

#[test]
fn missing_scenario_file_and_malformed_override_exit_with_code_2_an_unusable_out_with_1() {
    let o = tractive(&["run", "/nonexistent/scenario.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("cannot read scenario file /nonexistent/scenario.toml"),
        "{}",
        stderr(&o)
    );
    let file = tempfile::NamedTempFile::new().unwrap();
    let o = tractive(&["run", "--quiet", "--out", file.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("cannot write the results there: it is not a directory"),
        "{}",
        stderr(&o)
    );
    let o = tractive(&["run", "--set", "train.mass_t"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--set train.mass_t: expected path=value"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_printed_default_scenario_is_a_valid_starting_point() {
    let o = tractive(&["scenario", "default"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("[pub]") && text.contains("[est]"),
        "source labels are printed"
    );
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("mine.toml");
    std::fs::write(
        &file,
        text.replace("duration_s = 120.0", "duration_s = 2.0"),
    )
    .unwrap();
    let o = tractive(&[
        "run",
        file.to_str().unwrap(),
        "--quiet",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn signals_lists_every_column_of_the_default_time_series_with_its_unit() {
    let o = tractive(&["signals"]);
    let text = String::from_utf8(o.stdout).unwrap();
    let dir = tempfile::tempdir().unwrap();
    assert!(short_run(dir.path(), &[]).status.success());
    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for column in header.split(',') {
        let (name, unit) = column.split_once(' ').unwrap();
        let listed = text
            .lines()
            .any(|l| l.split_whitespace().next() == Some(name) && l.contains(unit));
        assert!(listed, "{column} is not listed by `tractive signals`");
    }
}

#[test]
fn compare_overlays_two_runs() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    assert!(short_run(a.path(), &[]).status.success());
    assert!(short_run(b.path(), &["--set", "train.mass_t=400"])
        .status
        .success());
    let out = tempfile::tempdir().unwrap();
    let o = tractive(&[
        "compare",
        a.path().to_str().unwrap(),
        b.path().to_str().unwrap(),
        "--out",
        out.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(out.path().join("speed_time.svg")).unwrap();
    let label = |d: &Path| d.file_name().unwrap().to_string_lossy().into_owned();
    assert!(svg.contains(&label(a.path())) && svg.contains(&label(b.path())));
    let o = tractive(&[
        "compare",
        a.path().to_str().unwrap(),
        "/nonexistent",
        "--out",
        out.path().to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn fit_magnetisation_recovers_k_from_a_generated_characteristic() {
    // Speed against current at 1500 V per motor and 0.14 Ω, from the EU07 table: n = (U − IR)/k.
    let points = [
        (100.0, 8.472),
        (200.0, 12.238),
        (400.0, 15.296),
        (600.0, 16.618),
    ];
    let mut csv = String::from("current_A,speed_rpm\n");
    for (i, k) in points {
        let omega = (1500.0 - i * 0.14) / k;
        csv.push_str(&format!("{i},{}\n", omega * 60.0 / std::f64::consts::TAU));
    }
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("characteristic.csv");
    std::fs::write(&file, csv).unwrap();
    let o = tractive(&[
        "motor",
        "fit-magnetisation",
        file.to_str().unwrap(),
        "--voltage",
        "1500",
        "--resistance",
        "0.14",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("k_vs_per_rad = [0.0000, 8.4720, 12.2380, 15.2960, 16.6180]"),
        "{text}"
    );
    std::fs::write(&file, "current_A,speed_rpm\n100,abc\n").unwrap();
    let o = tractive(&[
        "motor",
        "fit-magnetisation",
        file.to_str().unwrap(),
        "--voltage",
        "1500",
        "--resistance",
        "0.14",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("line 2"), "{}", stderr(&o));
}

fn ready_scenario(name: &str) -> String {
    format!("{}/../../scenarios/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn the_summary_names_the_overrides_and_counts_the_events_of_events_csv() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = ready_scenario("paper_slow_control.toml");
    let o = tractive(&[
        "run",
        &scenario,
        "--out",
        dir.path().to_str().unwrap(),
        "--set",
        "simulation.duration_s=30",
        "--set",
        "train.mass_t=400",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let printed = String::from_utf8(o.stdout).unwrap();
    let title = printed.lines().next().unwrap();
    assert!(
        title.ends_with("(--set simulation.duration_s=30 --set train.mass_t=400)"),
        "{title}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["scenario"].as_str(), Some(title));
    let events = std::fs::read_to_string(dir.path().join("events.csv")).unwrap();
    let logged = events.lines().count() - 1;
    assert!(logged > 0, "the schedule notches: {events}");
    assert!(
        printed.contains(&format!(" {logged} events (events.csv)")),
        "{printed}"
    );
}

#[test]
fn set_reads_text_unquoted_where_the_scenario_has_text_and_refuses_numbers_beyond_f64() {
    let dir = tempfile::tempdir().unwrap();
    let o = short_run(dir.path(), &["--set", "name=2024"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary = std::fs::read_to_string(dir.path().join("summary.json")).unwrap();
    assert!(
        summary.contains("\"scenario\": \"2024 (--set simulation.duration_s=8)\""),
        "{summary}"
    );
    let earlier = std::fs::read(dir.path().join("timeseries.csv")).unwrap();
    let o = short_run(dir.path(), &["--set", "simulation.duration_s=1e400"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains(
            "--set simulation.duration_s=1e400: simulation.duration_s: the number is out of range"
        ),
        "{}",
        stderr(&o)
    );
    assert_eq!(
        std::fs::read(dir.path().join("timeseries.csv")).unwrap(),
        earlier
    );
}

#[test]
fn compare_labels_runs_by_the_shortest_path_end_that_tells_them_apart() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("A/run"), dir.path().join("B/run"));
    assert!(short_run(&a, &[]).status.success());
    assert!(short_run(&b, &["--set", "train.mass_t=400"])
        .status
        .success());
    let out = dir.path().join("compare");
    let o = tractive(&[
        "compare",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o), "", "two whole runs: no warning");
    let svg = std::fs::read_to_string(out.join("speed_time.svg")).unwrap();
    assert!(
        svg.contains("\nA/run\n") && svg.contains("\nB/run\n"),
        "{svg}"
    );
}

#[test]
fn compare_refuses_a_time_series_without_samples_and_warns_of_missing_signals() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole");
    assert!(short_run(&whole, &[]).status.success());
    let series = std::fs::read_to_string(whole.join("timeseries.csv")).unwrap();
    let (header, _) = series.split_once('\n').unwrap();
    let compare = |run: &Path| {
        let out = dir.path().join("compare");
        tractive(&[
            "compare",
            whole.to_str().unwrap(),
            run.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
    };

    let titles_only = dir.path().join("titles_only");
    std::fs::create_dir(&titles_only).unwrap();
    std::fs::write(titles_only.join("timeseries.csv"), format!("{header}\n")).unwrap();
    let o = compare(&titles_only);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("titles_only/timeseries.csv: no samples, only the title row"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.path().join("compare").exists(), "nothing written");

    // The first ten columns of every row.
    let narrow = dir.path().join("narrow");
    std::fs::create_dir(&narrow).unwrap();
    let cut: String = series
        .lines()
        .map(|line| line.split(',').take(10).collect::<Vec<_>>().join(",") + "\n")
        .collect();
    std::fs::write(narrow.join("timeseries.csv"), cut).unwrap();
    let o = compare(&narrow);
    assert!(o.status.success(), "{}", stderr(&o));
    let columns = header.split(',').count();
    let expected = format!("narrow/timeseries.csv has 10 of the {columns} signals");
    assert!(stderr(&o).contains(&expected), "{}", stderr(&o));
}

#[test]
fn a_negative_voltage_is_refused_by_its_rule_with_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("characteristic.csv");
    std::fs::write(&file, "current_A,speed_rpm\n100,1000\n200,700\n").unwrap();
    let o = tractive(&[
        "motor",
        "fit-magnetisation",
        file.to_str().unwrap(),
        "--voltage",
        "-1500",
        "--resistance",
        "0.14",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--voltage: motor voltage must be finite and > 0 V, got -1500"),
        "{}",
        stderr(&o)
    );
    assert!(o.stdout.is_empty());
}

#[test]
fn help_states_the_exit_codes_and_the_set_value_syntax() {
    for args in [&["--help"][..], &["run", "--help"]] {
        let o = tractive(args);
        let help = String::from_utf8(o.stdout).unwrap();
        for code in ["0  success", "1  a run or I/O failure", "2  bad input"] {
            assert!(help.contains(code), "{args:?}: {help}");
        }
    }
    let o = tractive(&["run", "--help"]);
    let help = String::from_utf8(o.stdout).unwrap();
    assert!(help.contains("quotes optional: --set name=2024"), "{help}");
}

/// A line of `--help` that starts an option's entry (`--out <OUT>`, `-h, --help`).
fn is_option_line(line: &str) -> bool {
    let line = line.trim_start();
    line.starts_with("--") || (line.starts_with('-') && line.chars().nth(2) == Some(','))
}

/// The `[default: …]` that `tractive ARGS --help` gives `option`, if any.
fn help_default(command: &[&str], option: &str) -> Option<String> {
    let mut args = command.to_vec();
    args.push("--help");
    let help = String::from_utf8(tractive(&args).stdout).unwrap();
    let lines: Vec<&str> = help.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.trim_start().starts_with(&format!("{option} ")))?;
    let own = std::iter::once(lines[start]).chain(
        lines[start + 1..]
            .iter()
            .copied()
            .take_while(|l| !is_option_line(l)),
    );
    own.filter_map(|l| l.split_once("[default: "))
        .map(|(_, rest)| rest.trim_end().trim_end_matches(']').to_string())
        .next()
}

#[test]
fn the_defaults_in_the_readme_command_tables_are_those_of_help() {
    let readme =
        std::fs::read_to_string(format!("{}/../../README.md", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let mut checked = 0;
    for row in readme.lines().filter(|l| l.starts_with("| `tractive ")) {
        let usage = row.split('`').nth(1).unwrap().replace("\\|", "|");
        let tokens: Vec<&str> = usage
            .split_whitespace()
            .map(|t| t.trim_matches(|c| c == '[' || c == ']'))
            .collect();
        let command: Vec<&str> = tokens[1..]
            .iter()
            .copied()
            .take_while(|t| t.chars().all(|c| c.is_ascii_lowercase() || c == '-'))
            .filter(|t| !t.starts_with('-'))
            .collect();
        for pair in tokens.windows(2) {
            let (option, value) = (pair[0], pair[1]);
            let placeholder = value
                .chars()
                .all(|c| c.is_ascii_uppercase() || c == '_' || c == '.');
            if !option.starts_with("--") || value.starts_with("--") || placeholder {
                continue;
            }
            let stated = value.split('|').next().unwrap();
            if let Some(default) = help_default(&command, option) {
                assert_eq!(stated, default, "{command:?} {option} in the README");
                checked += 1;
            }
        }
    }
    assert!(checked >= 15, "only {checked} defaults found in the README");
}

#[test]
fn the_curve_transition_scenario_runs_without_track_events() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = ready_scenario("curve_transition.toml");
    let out = dir.path().to_str().unwrap();
    let o = tractive(&["run", &scenario, "--quiet", "--out", out]);
    assert!(o.status.success(), "{}", stderr(&o));
    let events = std::fs::read_to_string(dir.path().join("events.csv")).unwrap();
    assert!(!events.contains("track_segment"), "{events}");
    let resolved = std::fs::read_to_string(dir.path().join("scenario.toml")).unwrap();
    assert!(resolved.contains("transition = \"clothoid\""), "{resolved}");
}

#[test]
fn drawn_irregularities_are_written_and_read_back_as_a_file_beside_the_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let drawn = dir.path().join("drawn.toml");
    std::fs::write(
        &drawn,
        "[simulation]\nduration_s = 2.0\n[track.irregularities]\nspectrum = \"fra_4\"\nseed = 11\n",
    )
    .unwrap();
    let first = dir.path().join("first");
    let o = tractive(&[
        "run",
        drawn.to_str().unwrap(),
        "--quiet",
        "--out",
        first.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let written = std::fs::read_to_string(first.join("irregularities.csv")).unwrap();
    assert!(written.starts_with("chainage_m,alignment_mm,level_mm,cross_level_mm,gauge_mm\n"));
    // A scenario reading that file by a path relative to its own directory writes it again.
    let read = dir.path().join("read.toml");
    std::fs::write(
        &read,
        "[simulation]\nduration_s = 2.0\n[track.irregularities]\nfile = \"first/irregularities.csv\"\n",
    )
    .unwrap();
    let second = dir.path().join("second");
    let o = tractive(&[
        "run",
        read.to_str().unwrap(),
        "--quiet",
        "--out",
        second.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let again = std::fs::read_to_string(second.join("irregularities.csv")).unwrap();
    assert!(again == written, "the file reads back to the same text");
}

#[test]
fn a_bad_irregularity_file_is_refused_naming_its_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("irr.csv");
    std::fs::write(
        &csv,
        "chainage_m,alignment_mm,level_mm,cross_level_mm,gauge_mm\n0,0,0,0,0\n1,0,0,nan,0\n",
    )
    .unwrap();
    let scenario = dir.path().join("s.toml");
    std::fs::write(&scenario, "[track.irregularities]\nfile = \"irr.csv\"\n").unwrap();
    let out = dir.path().join("out");
    let o = tractive(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let expected = format!(
        "track.irregularities.file: irregularity file {}, line 3, column 4 (cross_level_mm): nan is not finite",
        csv.display()
    );
    assert!(stderr(&o).contains(&expected), "{}", stderr(&o));
    assert!(!out.exists(), "nothing written");
}

#[test]
fn a_multibody_run_writes_the_3d_vehicles_plots() {
    let dir = tempfile::tempdir().unwrap();
    let o = short_run(dir.path(), &["--set", "vehicle.model=multibody"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for stem in [
        "fig13_lateral_contact_force",
        "axle_loads",
        "wheelset_lateral",
        "derailment_quotient",
    ] {
        for ext in ["svg", "png"] {
            let file = dir.path().join("plots").join(format!("{stem}.{ext}"));
            let size = std::fs::metadata(&file).map(|m| m.len()).unwrap_or(0);
            assert!(size > 1000, "{} has {size} bytes", file.display());
        }
    }
}

#[test]
fn a_multibody_run_draws_its_contact_positions_on_the_profiles_and_a_longitudinal_one_does_not() {
    let multibody = tempfile::tempdir().unwrap();
    let o = tractive(&[
        "run",
        "--quiet",
        "--out",
        multibody.path().to_str().unwrap(),
        "--set",
        "vehicle.model=multibody",
        "--set",
        "simulation.duration_s=3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let plots = multibody.path().join("plots");
    let svg = std::fs::read_to_string(plots.join("contact_positions.svg")).unwrap();
    for label in [
        "Contact positions on the wheel and rail profiles",
        "Left wheels, profile z [mm]",
        "Right rail, profile z [mm]",
        "each bogie&apos;s leading wheelset",
        "under other wheelsets",
    ] {
        assert!(svg.contains(label), "no {label} in the figure");
    }
    assert!(
        svg.matches("<circle").count() > 8,
        "no contact points marked"
    );
    let png = std::fs::read(plots.join("contact_positions.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");

    let longitudinal = tempfile::tempdir().unwrap();
    let o = tractive(&[
        "run",
        "--quiet",
        "--out",
        longitudinal.path().to_str().unwrap(),
        "--set",
        "vehicle.model=longitudinal",
        "--set",
        "simulation.duration_s=1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let plots = longitudinal.path().join("plots");
    assert!(plots.join("fig06_main_current.svg").is_file());
    assert!(!plots.join("contact_positions.svg").exists());
    assert!(!plots.join("contact_positions.png").exists());
}
