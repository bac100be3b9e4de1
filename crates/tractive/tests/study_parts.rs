//! A study cut into shares or sent away case by case and joined again gives the table of one
//! run of the whole study, cell for cell; parts that do not fit are refused with the reason.

use std::path::Path;
use tractive::study::{Cell, ColumnKind, Shard, Study, StudyTable, TablePart};

/// Six cases, one of them failing (a negative gear ratio), short runs.
const STUDY: &str = "set = [\"simulation.duration_s=20\"]\n\
    [[vary]]\npath = \"adhesion.rail\"\nvalues = [\"dry\", \"wet\"]\n\
    [[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0, -1.0, 5.5]\n";

fn study() -> Study {
    Study::from_text("test.toml", STUDY, Path::new(".")).expect("a valid study")
}

fn full_table(study: &Study) -> StudyTable {
    StudyTable::of(study, &study.run(1, &|_| {}).expect("workers start"))
}

/// The table of one share, as text, as `tractive sweep --shard` writes it.
fn share(study: &Study, spec: &str) -> TablePart {
    let share = study.shard(spec.parse::<Shard>().expect("a valid shard"));
    let table = StudyTable::of(&share, &share.run(1, &|_| {}).expect("workers start"));
    TablePart::of(spec, &table)
}

#[test]
fn three_shares_merged_equal_the_whole_study() {
    let study = study();
    let full = full_table(&study);
    assert!(full
        .rows
        .iter()
        .any(|row| row.contains(&Cell::Text("failed".into()))));
    let parts: Vec<TablePart> = ["3/3", "1/3", "2/3"]
        .iter()
        .map(|s| share(&study, s))
        .collect();
    assert_eq!(parts[1].rows.len(), 2);
    assert_eq!(
        StudyTable::merge(&study, &parts).expect("the shares join"),
        full
    );
}

#[test]
fn shipped_cases_run_from_their_text_and_merged_equal_the_whole_study() {
    let study = study();
    let parts: Vec<TablePart> = study.shipped_cases().iter().map(|c| c.run()).collect();
    assert_eq!(parts[0].columns[..3], ["case", "status", "error"]);
    assert_eq!(
        StudyTable::merge(&study, &parts).expect("the cases join"),
        full_table(&study)
    );
}

#[test]
fn a_study_of_given_scenarios_runs_them_in_order() {
    let scenarios = study()
        .cases
        .into_iter()
        .map(|c| c.scenario)
        .collect::<Vec<_>>();
    let ok: Vec<_> = scenarios.into_iter().filter_map(Result::ok).collect();
    let listed = Study::of_scenarios("list", ok);
    let table = full_table(&listed);
    assert_eq!(table.columns[..3], ["case", "status", "error"]);
    assert_eq!(table.rows.len(), 4);
    let whole = full_table(&study());
    let energy = |t: &StudyTable| t.numbers("energy_from_line_mj").expect("a metric column");
    let whole_ok: Vec<_> = energy(&whole).into_iter().flatten().collect();
    assert_eq!(
        energy(&table).into_iter().flatten().collect::<Vec<_>>(),
        whole_ok
    );
}

#[test]
fn parts_that_do_not_fit_are_refused_with_the_reason() {
    let study = study();
    let parts = [share(&study, "1/2"), share(&study, "2/2")];
    let message = |parts: &[TablePart]| StudyTable::merge(&study, parts).unwrap_err().to_string();
    assert_eq!(
        message(&parts[..1]),
        "test.toml: 3 of 6 cases are in no part: 2, 4, 6"
    );
    assert_eq!(
        message(&[parts[0].clone(), parts[0].clone(), parts[1].clone()]),
        "1/2: case 1 is also in another part"
    );
    let mut renamed = parts[1].clone();
    renamed.columns[1] = "train.mass_t".into();
    assert!(message(&[parts[0].clone(), renamed]).starts_with("2/2: its columns do not begin"));
    let mut garbled = parts[1].clone();
    let last = garbled.columns.len() - 1;
    garbled.rows[0][last] = "fast".into();
    let column = &garbled.columns[last];
    assert_eq!(
        message(&[parts[0].clone(), garbled.clone()]),
        format!("2/2: case 2, {column}: must be a number or empty, got `fast`")
    );
}

#[test]
fn text_inputs_status_and_error_are_text_columns_the_rest_numbers() {
    let table = full_table(&study());
    let kinds = table.column_kinds();
    let kind = |name: &str| kinds[table.columns.iter().position(|c| c == name).unwrap()];
    assert_eq!(kind("adhesion.rail"), ColumnKind::Text);
    assert_eq!(kind("drive.gear_ratio"), ColumnKind::Number);
    assert_eq!(kind("status"), ColumnKind::Text);
    assert_eq!(kind("error"), ColumnKind::Text);
    assert_eq!(kind("final_speed_kmh"), ColumnKind::Number);
}
