//! The report of a run directory (`tractive run --out DIR`): the summary, the figures, the
//! events and the resolved scenario.

use super::figures;
use super::json::Json;
use super::metrics::{label, unit};
use super::numbers::number;
use super::page::{escape, preformatted, Page};
use super::read_text;
use super::table::Csv;
use crate::error::CliError;
use crate::plot::figure_title;
use std::path::Path;

/// The report page of the run in `dir`: it needs `summary.json`, `scenario.toml` and
/// `events.csv`; `plots/` may be empty.
pub fn page(dir: &Path) -> Result<String, CliError> {
    let summary_path = dir.join("summary.json");
    let not_summary = |why: &str| {
        CliError::Input(format!(
            "{}: not the summary of a run: {why}",
            summary_path.display()
        ))
    };
    let summary: Json = serde_json::from_str(&read_text(&summary_path)?)
        .map_err(|e| not_summary(&e.to_string()))?;
    let Json::Object(members) = summary else {
        return Err(not_summary("a JSON object is expected"));
    };
    let name = members.iter().find_map(|(key, value)| match value {
        Json::Text(name) if key == "scenario" => Some(name.as_str()),
        _ => None,
    });
    let Some(name) = name else {
        return Err(not_summary("it names no `scenario`"));
    };
    let scenario = read_text(&dir.join("scenario.toml"))?;
    let events = Csv::read(&dir.join("events.csv"))?;
    let figures = figures::gather(&dir.join("plots"))?;

    let mut page = Page::new(
        name,
        &format!(
            "Report of the run in {}, written by tractive {}.",
            dir.display(),
            env!("CARGO_PKG_VERSION")
        ),
    );
    page.section("summary", "Summary", summary_html(&members));
    page.section(
        "figures",
        &format!("Figures ({})", figures.len()),
        figures::section(&figures, caption),
    );
    page.section(
        "events",
        &format!("Events ({}, events.csv)", events.rows.len()),
        events.html(|_| None),
    );
    page.section(
        "scenario",
        "Resolved scenario (scenario.toml)",
        preformatted(&scenario),
    );
    Ok(page.finish())
}

/// Caption of the run figure `stem`: the plot's title, and for `figNN_…` the paper's figure
/// number.
fn caption(stem: &str) -> String {
    let title = figure_title(stem).map_or_else(|| label(stem), str::to_string);
    let paper = stem
        .strip_prefix("fig")
        .and_then(|rest| rest.split_once('_'))
        .and_then(|(digits, _)| digits.parse::<u32>().ok());
    match paper {
        Some(n) => format!("Fig. {n} of the paper: {title}"),
        None => title,
    }
}

/// The summary: its lists (problems, warnings) as notes, its numbers as a table, and each group
/// of numbers (energy balance, solver, time at each position) as a table of its own.
fn summary_html(members: &[(String, Json)]) -> String {
    let mut notes = String::new();
    let mut rows = String::new();
    let mut groups = String::new();
    for (key, value) in members {
        match value {
            Json::List(items) => notes.push_str(&note(key, items)),
            Json::Object(inner) => groups.push_str(&metric_table(key, inner)),
            Json::Text(_) if key == "scenario" => {}
            value => rows.push_str(&metric_row(key, key, "", value)),
        }
    }
    format!(
        "{notes}<div class=\"tables\">\n{}{groups}</div>\n",
        table("Metrics", &rows)
    )
}

/// The list `key` of the summary (e.g. `problems`) as a box of items, or a line saying it is
/// empty.
fn note(key: &str, items: &[Json]) -> String {
    if items.is_empty() {
        return format!("<p>{}: none.</p>\n", escape(&label(key)));
    }
    let mut html = format!(
        "<div class=\"{}\"><p><strong>{}</strong></p><ul>\n",
        escape(key),
        escape(&label(key))
    );
    for item in items {
        html.push_str(&format!("<li>{}</li>\n", value_text(item)));
    }
    html.push_str("</ul></div>\n");
    html
}

/// A table of the metrics `members` of the group `group`; a member whose name has no unit
/// takes the group's (`time_at_position_s` holds seconds).
fn metric_table(group: &str, members: &[(String, Json)]) -> String {
    let rows: String = members
        .iter()
        .map(|(key, value)| metric_row(key, &format!("{group}.{key}"), unit(group), value))
        .collect();
    table(&label(group), &rows)
}

/// A table captioned `caption` with the metric columns and `rows`.
fn table(caption: &str, rows: &str) -> String {
    format!(
        "<table>\n<caption>{}</caption>\n<thead><tr><th>Metric</th><th>Value</th>\
         <th>Unit</th><th>Name</th></tr></thead>\n<tbody>\n{rows}</tbody>\n</table>\n",
        escape(caption)
    )
}

/// One metric as a table row: its name `key` in words, value, unit (`group_unit` when the
/// name has none; none for a value that is none) and `path`, its name as a study table has it.
fn metric_row(key: &str, path: &str, group_unit: &str, value: &Json) -> String {
    let shown_unit = match (value, unit(key)) {
        (Json::Null, _) => "",
        (_, "") => group_unit,
        (_, own) => own,
    };
    let value_cell = match value {
        Json::Number(v) => format!("<td class=\"number\" title=\"{v}\">{}</td>", number(*v)),
        other => format!("<td>{}</td>", value_text(other)),
    };
    format!(
        "<tr><td>{}</td>{value_cell}<td>{}</td><td><code>{}</code></td></tr>\n",
        escape(&label(key)),
        escape(shown_unit),
        escape(path)
    )
}

/// A value that is not a number, as escaped text: `null` is "none" (not reached, not
/// happened).
fn value_text(value: &Json) -> String {
    match value {
        Json::Null => "none".into(),
        Json::Bool(b) => b.to_string(),
        Json::Number(v) => number(*v),
        Json::Text(text) => escape(text),
        Json::List(items) => items.iter().map(value_text).collect::<Vec<_>>().join("; "),
        Json::Object(members) => members
            .iter()
            .map(|(key, value)| format!("{}: {}", escape(key), value_text(value)))
            .collect::<Vec<_>>()
            .join("; "),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figures_are_captioned_by_their_plot_title_and_the_paper_s_number() {
        assert_eq!(
            caption("fig06_main_current"),
            "Fig. 6 of the paper: Main circuit current"
        );
        assert_eq!(
            caption("tractive_effort_speed"),
            "Tractive effort against speed"
        );
        assert_eq!(
            caption("fig99_new_view"),
            "Fig. 99 of the paper: Fig99 new view"
        );
    }

    #[test]
    fn the_summary_lists_problems_numbers_and_groups_with_units() {
        let summary: Json = serde_json::from_str(
            r#"{"scenario": "x", "problems": ["diverged <here>"], "warnings": [],
                "peak_main_current_a": 445.147, "time_to_100_kmh_s": null,
                "time_at_position_s": {"00": 0.0, "01": 0.5}}"#,
        )
        .unwrap();
        let Json::Object(members) = summary else {
            panic!("an object")
        };
        let html = summary_html(&members);
        assert!(html.contains("<li>diverged &lt;here&gt;</li>"), "{html}");
        assert!(html.contains("<p>Warnings: none.</p>"));
        assert!(html.contains(
            "<tr><td>Peak main current</td><td class=\"number\" title=\"445.147\">445.1</td>\
             <td>A</td><td><code>peak_main_current_a</code></td></tr>"
        ));
        assert!(html.contains("<td>Time to 100 km/h</td><td>none</td><td></td>"));
        assert!(html.contains("<caption>Time at position</caption>"));
        assert!(html.contains(
            "<td>01</td><td class=\"number\" title=\"0.5\">0.5</td><td>s</td>\
             <td><code>time_at_position_s.01</code></td>"
        ));
        assert!(!html.contains("<td>x</td>"));
    }
}
