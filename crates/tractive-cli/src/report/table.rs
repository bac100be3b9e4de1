//! CSV files of a result (events, the study table) read and shown as HTML tables.

use super::numbers::cell;
use super::page::escape;
use crate::error::CliError;
use std::path::Path;

/// A CSV file with a header row.
pub struct Csv {
    /// The column titles.
    pub header: Vec<String>,
    /// The rows, each as long as the header.
    pub rows: Vec<Vec<String>>,
}

impl Csv {
    /// Reads `path`; a missing, unreadable or malformed file is bad input named by its path.
    pub fn read(path: &Path) -> Result<Csv, CliError> {
        let bad = |e: &dyn std::fmt::Display| {
            CliError::Input(format!("{}: not a readable CSV table: {e}", path.display()))
        };
        let mut reader = csv::Reader::from_path(path).map_err(|e| bad(&e))?;
        let header = reader
            .headers()
            .map_err(|e| bad(&e))?
            .iter()
            .map(str::to_string)
            .collect();
        let rows = reader
            .records()
            .map(|record| {
                record
                    .map(|r| r.iter().map(str::to_string).collect())
                    .map_err(|e| bad(&e))
            })
            .collect::<Result<_, _>>()?;
        Ok(Csv { header, rows })
    }

    /// The index of the column titled `title`.
    pub fn column(&self, title: &str) -> Option<usize> {
        self.header.iter().position(|h| h == title)
    }

    /// The table as HTML (numbers rounded for reading, everything escaped), in a box that
    /// scrolls sideways when it is wide; `class` gives a row's class (e.g. `failed`), if any.
    pub fn html(&self, class: impl Fn(&[String]) -> Option<&'static str>) -> String {
        let mut html = String::from("<div class=\"scroll\"><table>\n<thead><tr>");
        for title in &self.header {
            html.push_str(&format!("<th>{}</th>", escape(title)));
        }
        html.push_str("</tr></thead>\n<tbody>\n");
        for row in &self.rows {
            match class(row) {
                Some(class) => html.push_str(&format!("<tr class=\"{class}\">")),
                None => html.push_str("<tr>"),
            }
            for text in row {
                html.push_str(&cell(text));
            }
            html.push_str("</tr>\n");
        }
        html.push_str("</tbody>\n</table></div>\n");
        html
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_csv_file_becomes_a_table_with_escaped_titles_and_the_rows_classed() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        std::fs::write(&path, "t [s],event\n0.5,notch\n1,<trip>\n").unwrap();
        let csv = Csv::read(&path).unwrap();
        assert_eq!(csv.column("event"), Some(1));
        let html = csv.html(|row| (row[1] == "<trip>").then_some("failed"));
        assert!(html.contains("<th>t [s]</th><th>event</th>"));
        assert!(html.contains("<tr><td class=\"number\" title=\"0.5\">0.5</td><td>notch</td></tr>"));
        assert!(html.contains("<tr class=\"failed\"><td class=\"number\" title=\"1\">1</td>"));
        assert!(html.contains("<td>&lt;trip&gt;</td>"));
    }

    #[test]
    fn a_missing_or_ragged_file_is_bad_input_named_by_its_path() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("ragged.csv");
        let missing = Csv::read(&path).err().unwrap();
        assert_eq!(missing.exit_code(), 2);
        std::fs::write(&path, "a,b\n1,2,3\n").unwrap();
        let ragged = Csv::read(&path).err().unwrap().to_string();
        assert!(ragged.contains("ragged.csv"), "{ragged}");
    }
}
