//! The report of a study directory (`tractive sweep --out DIR`): the cases counted, the range
//! of each key metric, the figures, the results table with failed cases marked, and the study
//! as resolved.

use super::figures;
use super::numbers::{cell, number};
use super::page::{escape, preformatted, Page};
use super::read_text;
use super::table::Csv;
use crate::commands::sweep::heading;
use crate::error::CliError;
use crate::plot::{heat_map_title, sweep_title};
use std::path::Path;
use tractive::study::CaseStatus;
use tractive::study::DEFAULT_METRICS;

/// The results table of a study and where its columns are.
struct Results {
    /// `study.csv`.
    csv: Csv,
    /// The index of the `status` column; the varied inputs stand between `case` and it.
    status: usize,
}

impl Results {
    /// The names of the varied inputs.
    fn varied(&self) -> &[String] {
        &self.csv.header[1..self.status]
    }

    /// Whether `row` is a failed case.
    fn failed(&self, row: &[String]) -> bool {
        row[self.status] != CaseStatus::Ok.as_str()
    }
}

/// The report page of the study in `dir`: it needs `study.csv` and `study.toml`; `plots/` may
/// be empty.
pub fn page(dir: &Path) -> Result<String, CliError> {
    let csv_path = dir.join("study.csv");
    let csv = Csv::read(&csv_path)?;
    let status = match (csv.column("case"), csv.column("status")) {
        (Some(0), Some(status)) => status,
        _ => {
            return Err(CliError::Input(format!(
                "{}: not the results table of a study: its first column is `case`, and it has \
                 a `status` column",
                csv_path.display()
            )))
        }
    };
    let results = Results { csv, status };
    let study_path = dir.join("study.toml");
    let study = read_text(&study_path)?;
    let resolved: toml::Table = toml::from_str(&study)
        .map_err(|e| CliError::Input(format!("{}: not a study file: {e}", study_path.display())))?;
    let base = resolved
        .get("base")
        .and_then(toml::Value::as_str)
        .unwrap_or("the embedded default scenario");
    let first_case = dir.join("cases").join("0001").join("scenario.toml");
    let figures = figures::gather(&dir.join("plots"))?;

    let varied = results.varied().join(" × ");
    let mut page = Page::new(
        &format!("Study over {varied}"),
        &format!(
            "Report of the study in {} (base scenario: {base}), written by tractive {}.",
            dir.display(),
            env!("CARGO_PKG_VERSION")
        ),
    );
    page.section("summary", "Summary", summary_html(&results, base));
    page.section(
        "figures",
        &format!("Figures ({})", figures.len()),
        figures::section(&figures, |stem| caption(stem, results.varied())),
    );
    page.section(
        "cases",
        &format!("Cases ({}, study.csv)", results.csv.rows.len()),
        results
            .csv
            .html(|row| results.failed(row).then_some("failed")),
    );
    let mut resolved_html = preformatted(&study);
    if first_case.is_file() {
        resolved_html.push_str(&format!(
            "<details><summary>The scenario of case 1 (cases/0001/scenario.toml)</summary>\n{}\
             </details>\n",
            preformatted(&read_text(&first_case)?)
        ));
    }
    page.section("study", "Resolved study (study.toml)", resolved_html);
    Ok(page.finish())
}

/// Caption of the study figure `stem` (`<metric>` or `heatmap_<metric>`): the plot's title,
/// over the `varied` inputs.
fn caption(stem: &str, varied: &[String]) -> String {
    let (heat_map, metric) = match stem.strip_prefix("heatmap_") {
        Some(metric) => (true, metric),
        None => (false, stem),
    };
    let heading = heading(metric);
    match varied {
        [x, y, ..] if heat_map => heat_map_title(heading, x, y),
        [x, ..] => sweep_title(heading, x),
        [] => heading.to_string(),
    }
}

/// The cases counted (the failed ones marked), what varies, and each key metric's lowest and
/// highest value over the cases that are ok, with the case giving it.
fn summary_html(results: &Results, base: &str) -> String {
    let rows = &results.csv.rows;
    let failed = rows.iter().filter(|row| results.failed(row)).count();
    let failed_class = if failed > 0 { " class=\"failed\"" } else { "" };
    let mut html = format!(
        "<table>\n<tbody>\n<tr><th>Cases</th><td class=\"number\">{}</td></tr>\n\
         <tr><th>Ok</th><td class=\"number\">{}</td></tr>\n\
         <tr{failed_class}><th>Failed</th><td class=\"number\">{failed}</td></tr>\n\
         <tr><th>Varied</th><td>{}</td></tr>\n<tr><th>Base scenario</th><td>{}</td></tr>\n\
         </tbody>\n</table>\n",
        rows.len(),
        rows.len() - failed,
        escape(&results.varied().join(", ")),
        escape(base)
    );
    html.push_str(
        "<table>\n<caption>Key metrics over the cases that are ok</caption>\n<thead><tr>\
         <th>Metric</th><th>Lowest</th><th>in case</th><th>Highest</th><th>in case</th>\
         </tr></thead>\n<tbody>\n",
    );
    for metric in DEFAULT_METRICS {
        let heading = heading(metric);
        let Some(column) = results.csv.column(metric) else {
            continue;
        };
        let values: Vec<(f64, &str)> = rows
            .iter()
            .filter(|row| !results.failed(row))
            .filter_map(|row| Some((row[column].parse::<f64>().ok()?, row[0].as_str())))
            .collect();
        let lowest = values.iter().min_by(|a, b| a.0.total_cmp(&b.0));
        let highest = values.iter().max_by(|a, b| a.0.total_cmp(&b.0));
        let (Some(lowest), Some(highest)) = (lowest, highest) else {
            continue;
        };
        html.push_str(&format!(
            "<tr><td>{}</td><td class=\"number\">{}</td>{}<td class=\"number\">{}</td>{}</tr>\n",
            escape(heading),
            number(lowest.0),
            cell(lowest.1),
            number(highest.0),
            cell(highest.1)
        ));
    }
    html.push_str("</tbody>\n</table>\n");
    html
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A study directory by hand: three cases, the second failed, one figure.
    fn study_dir() -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("study.csv"),
            "case,drive.gear_ratio,status,error,peak_main_current_a\n\
             1,4,ok,,445.2\n2,-2,failed,drive.gear_ratio: <must be positive>,\n3,5,ok,,441.7\n",
        )
        .unwrap();
        std::fs::write(dir.path().join("study.toml"), "set = [\"a=<b>\"]\n").unwrap();
        std::fs::create_dir(dir.path().join("plots")).unwrap();
        std::fs::write(dir.path().join("plots/peak_main_current_a.png"), "PNG").unwrap();
        dir
    }

    #[test]
    fn failed_cases_are_marked_and_counted_and_left_out_of_the_ranges() {
        let dir = study_dir();
        let html = page(dir.path()).unwrap();
        assert_eq!(html.matches("<tr class=\"failed\">").count(), 2, "{html}");
        assert!(html.contains("<td>drive.gear_ratio: &lt;must be positive&gt;</td>"));
        assert!(html.contains("<th>Failed</th><td class=\"number\">1</td>"));
        assert!(html.contains(
            "<tr><td>peak I [A]</td><td class=\"number\">441.7</td>\
             <td class=\"number\" title=\"3\">3</td><td class=\"number\">445.2</td>\
             <td class=\"number\" title=\"1\">1</td></tr>"
        ));
        assert!(html.contains("<pre>set = [&quot;a=&lt;b&gt;&quot;]\n</pre>"));
        assert!(html.contains("peak I [A] against drive.gear_ratio"));
        assert!(html.contains("<title>Study over drive.gear_ratio</title>"));
    }

    #[test]
    fn heat_maps_are_captioned_over_both_inputs() {
        let varied = ["a".to_string(), "b".to_string()];
        assert_eq!(
            caption("heatmap_final_speed_kmh", &varied),
            "v end [km/h] over a and b"
        );
        assert_eq!(caption("other", &varied[..1]), "other against a");
    }

    #[test]
    fn a_table_without_a_status_column_is_refused_by_its_path() {
        let dir = study_dir();
        std::fs::write(dir.path().join("study.csv"), "case,x\n1,2\n").unwrap();
        let message = page(dir.path()).err().unwrap().to_string();
        assert!(
            message.contains("study.csv: not the results table"),
            "{message}"
        );
    }
}
