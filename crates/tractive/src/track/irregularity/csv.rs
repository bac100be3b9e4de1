//! Irregularity files: comma-separated, one row per chainage, a header naming the columns.
//!
//! Two layouts are read (columns in any order; lines starting with `#` and blank lines are
//! skipped):
//! - centre line: `chainage_m,alignment_mm,level_mm,cross_level_mm,gauge_mm`: alignment of the
//!   centre line (+ left), its level (+ up), the cross-level z_left − z_right (+ lifts the left
//!   rail) and the gauge deviation (+ wider);
//! - per rail: `chainage_m,left_lateral_mm,left_vertical_mm,right_lateral_mm,right_vertical_mm`
//!   (+ left, + up), turned into the centre-line channels: alignment (y_l + y_r)/2, gauge
//!   y_l − y_r, level (z_l + z_r)/2, cross-level z_l − z_r.
//!
//! The chainage must increase from row to row; every value must be a finite number. The
//! writer writes the centre-line layout with 6 decimals (µm of chainage, nm of irregularity).

use std::io::Write;

use super::{Channel, Irregularities};

/// Columns of the centre-line layout after the chainage, in channel order.
const CENTRE_COLUMNS: [&str; 4] = ["alignment_mm", "level_mm", "cross_level_mm", "gauge_mm"];
/// Columns of the per-rail layout after the chainage.
const RAIL_COLUMNS: [&str; 4] = [
    "left_lateral_mm",
    "left_vertical_mm",
    "right_lateral_mm",
    "right_vertical_mm",
];
/// The chainage column.
const CHAINAGE: &str = "chainage_m";
/// Largest irregularity a file may hold, mm: measured track faults are tens of millimetres
/// (a gauge widened by 35 mm is a severe defect) [est].
const MAX_IRREGULARITY_MM: f64 = 100.0;

/// Why an irregularity file cannot be used; each names the file and, where there is one, the
/// line and column (both from 1).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IrregularityFileError {
    /// The file cannot be read.
    #[error("irregularity file {file}: cannot read it: {reason}")]
    Read { file: String, reason: String },
    /// No header line before the end of the file.
    #[error("irregularity file {file}: no header line (expected {CHAINAGE},{})", CENTRE_COLUMNS.join(","))]
    NoHeader { file: String },
    /// A header column that neither layout has, or one of the other layout.
    #[error("irregularity file {file}, line {line}, column {column}: unknown column `{name}` (the columns are {CHAINAGE} and either {} or {})", CENTRE_COLUMNS.join(", "), RAIL_COLUMNS.join(", "))]
    UnknownColumn {
        file: String,
        line: usize,
        column: usize,
        name: String,
    },
    /// A column named twice.
    #[error(
        "irregularity file {file}, line {line}, column {column}: column `{name}` appears twice"
    )]
    DuplicateColumn {
        file: String,
        line: usize,
        column: usize,
        name: String,
    },
    /// A column the layout needs is not in the header.
    #[error("irregularity file {file}, line {line}: missing column `{name}`")]
    MissingColumn {
        file: String,
        line: usize,
        name: String,
    },
    /// A row with more or fewer fields than the header.
    #[error("irregularity file {file}, line {line}: {got} fields, the header has {expected}")]
    RowLength {
        file: String,
        line: usize,
        expected: usize,
        got: usize,
    },
    /// A field that is not a number.
    #[error(
        "irregularity file {file}, line {line}, column {column} ({name}): `{text}` is not a number"
    )]
    NotANumber {
        file: String,
        line: usize,
        column: usize,
        name: String,
        text: String,
    },
    /// A field that is NaN or infinite.
    #[error(
        "irregularity file {file}, line {line}, column {column} ({name}): {text} is not finite"
    )]
    NotFinite {
        file: String,
        line: usize,
        column: usize,
        name: String,
        text: String,
    },
    /// An irregularity beyond ±100 mm.
    #[error(
        "irregularity file {file}, line {line}, column {column} ({name}): {text} mm is beyond \
         ±{MAX_IRREGULARITY_MM} mm (track faults are tens of millimetres at most [est]; the \
         values are in mm)"
    )]
    Implausible {
        file: String,
        line: usize,
        column: usize,
        name: String,
        text: String,
    },
    /// A chainage not beyond the one of the row before.
    #[error("irregularity file {file}, line {line}, column {column} ({CHAINAGE}): {chainage} m does not increase (the row before has {previous} m)")]
    NotIncreasing {
        file: String,
        line: usize,
        column: usize,
        chainage: f64,
        previous: f64,
    },
    /// Fewer than two rows of data.
    #[error("irregularity file {file}: {rows} rows of data, at least 2 are needed")]
    TooFewRows { file: String, rows: usize },
}

/// Which layout a header has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Layout {
    CentreLine,
    PerRail,
}

impl Layout {
    fn columns(self) -> [&'static str; 4] {
        match self {
            Layout::CentreLine => CENTRE_COLUMNS,
            Layout::PerRail => RAIL_COLUMNS,
        }
    }
}

/// Field positions (from 0) of the chainage and the layout's four columns.
fn read_header(
    file: &str,
    line: usize,
    text: &str,
) -> Result<(Layout, [usize; 5], usize), IrregularityFileError> {
    let names: Vec<&str> = text.split(',').map(str::trim).collect();
    let layout = if names.iter().any(|n| RAIL_COLUMNS.contains(n))
        && !names.iter().any(|n| CENTRE_COLUMNS.contains(n))
    {
        Layout::PerRail
    } else {
        Layout::CentreLine
    };
    let wanted: Vec<&str> = std::iter::once(CHAINAGE).chain(layout.columns()).collect();
    let mut at = [usize::MAX; 5];
    for (k, name) in names.iter().enumerate() {
        let fail = |duplicate: bool| {
            let (file, name, column) = (file.to_string(), name.to_string(), k + 1);
            match duplicate {
                true => IrregularityFileError::DuplicateColumn {
                    file,
                    line,
                    column,
                    name,
                },
                false => IrregularityFileError::UnknownColumn {
                    file,
                    line,
                    column,
                    name,
                },
            }
        };
        let slot = wanted
            .iter()
            .position(|w| w == name)
            .ok_or_else(|| fail(false))?;
        if at[slot] != usize::MAX {
            return Err(fail(true));
        }
        at[slot] = k;
    }
    if let Some(slot) = at.iter().position(|&k| k == usize::MAX) {
        return Err(IrregularityFileError::MissingColumn {
            file: file.to_string(),
            line,
            name: wanted[slot].to_string(),
        });
    }
    Ok((layout, at, names.len()))
}

/// The five numbers of one row: the chainage (m), then the layout's columns (mm) in the order
/// of [`CENTRE_COLUMNS`] or [`RAIL_COLUMNS`], whatever their order in the file.
fn read_row(
    file: &str,
    line: usize,
    text: &str,
    at: &[usize; 5],
    width: usize,
    names: &[&str],
) -> Result<[f64; 5], IrregularityFileError> {
    let fields: Vec<&str> = text.split(',').map(str::trim).collect();
    if fields.len() != width {
        return Err(IrregularityFileError::RowLength {
            file: file.to_string(),
            line,
            expected: width,
            got: fields.len(),
        });
    }
    let mut row = [0.0; 5];
    for (slot, &k) in at.iter().enumerate() {
        let field = fields[k];
        // The strings of an error are made only when the field is refused.
        let place = || {
            (
                file.to_string(),
                k + 1,
                names[slot].to_string(),
                field.to_string(),
            )
        };
        let v: f64 = field.parse().map_err(|_| {
            let (file, column, name, text) = place();
            IrregularityFileError::NotANumber {
                file,
                line,
                column,
                name,
                text,
            }
        })?;
        if !v.is_finite() {
            let (file, column, name, text) = place();
            return Err(IrregularityFileError::NotFinite {
                file,
                line,
                column,
                name,
                text,
            });
        }
        if slot > 0 && v.abs() > MAX_IRREGULARITY_MM {
            let (file, column, name, text) = place();
            return Err(IrregularityFileError::Implausible {
                file,
                line,
                column,
                name,
                text,
            });
        }
        row[slot] = v;
    }
    Ok(row)
}

/// Parse irregularity CSV text (`file` names it in errors); the cross-level becomes a roll
/// angle over the rail-centre distance `e` (m): roll = Δz/e.
pub fn parse(file: &str, text: &str, e: f64) -> Result<Irregularities, IrregularityFileError> {
    // A spreadsheet's UTF-8 byte-order mark is not part of the first column's name.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(k, l)| (k + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (header_line, header) = lines
        .next()
        .ok_or_else(|| IrregularityFileError::NoHeader {
            file: file.to_string(),
        })?;
    let (layout, at, width) = read_header(file, header_line, header)?;
    let names: Vec<&str> = std::iter::once(CHAINAGE).chain(layout.columns()).collect();
    let mut chainage = Vec::new();
    let mut channels: [Vec<f64>; 4] = Default::default();
    for (line, text) in lines {
        let [s, a, b, c, d] = read_row(file, line, text, &at, width, &names)?;
        if let Some(&previous) = chainage.last() {
            if s <= previous {
                return Err(IrregularityFileError::NotIncreasing {
                    file: file.to_string(),
                    line,
                    column: at[0] + 1,
                    chainage: s,
                    previous,
                });
            }
        }
        let mm = 1.0e-3;
        let (lateral, vertical, cross, gauge) = match layout {
            Layout::CentreLine => (a * mm, b * mm, c * mm, d * mm),
            Layout::PerRail => (
                0.5 * (a + c) * mm,
                0.5 * (b + d) * mm,
                (b - d) * mm,
                (a - c) * mm,
            ),
        };
        chainage.push(s);
        for (ch, v) in channels
            .iter_mut()
            .zip([lateral, vertical, cross / e, gauge])
        {
            ch.push(v);
        }
    }
    if chainage.len() < 2 {
        return Err(IrregularityFileError::TooFewRows {
            file: file.to_string(),
            rows: chainage.len(),
        });
    }
    Ok(Irregularities::from_samples(chainage, channels))
}

/// Read an irregularity file (see the module's formats), the roll over rail-centre distance `e` (m).
pub fn read(path: &std::path::Path, e: f64) -> Result<Irregularities, IrregularityFileError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|err| IrregularityFileError::Read {
        file: file.clone(),
        reason: err.to_string(),
    })?;
    parse(&file, &text, e)
}

/// Write the samples in the centre-line layout, 6 decimals, the cross-level as roll·e (m).
pub fn write(irregularities: &Irregularities, e: f64, out: &mut dyn Write) -> std::io::Result<()> {
    writeln!(out, "{CHAINAGE},{}", CENTRE_COLUMNS.join(","))?;
    let to_mm = |channel: Channel, v: f64| match channel {
        Channel::Roll => v * e * 1.0e3,
        _ => v * 1.0e3,
    };
    for (j, s) in irregularities.chainage().iter().enumerate() {
        write!(out, "{s:.6}")?;
        for channel in Channel::ALL {
            write!(
                out,
                ",{:.6}",
                to_mm(channel, irregularities.samples(channel)[j])
            )?;
        }
        writeln!(out)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error_of(text: &str) -> String {
        parse("irr.csv", text, 1.5).unwrap_err().to_string()
    }

    #[test]
    fn both_layouts_give_the_same_centre_line_channels() {
        let centre =
            "chainage_m,alignment_mm,level_mm,cross_level_mm,gauge_mm\n0,1,2,3,4\n1,-1,0.5,0,2\n";
        // Columns in another order, per rail: y_l = a + g/2, y_r = a − g/2, z_l = z + c/2, z_r = z − c/2.
        let rails = "# measured\nchainage_m,right_vertical_mm,left_lateral_mm,left_vertical_mm,right_lateral_mm\n0,0.5,3,3.5,-1\n\n1,0.5,0,0.5,-2\n";
        let (a, b) = (
            parse("c", centre, 1.5).unwrap(),
            parse("r", rails, 1.5).unwrap(),
        );
        assert_eq!(a.chainage(), b.chainage());
        for ch in Channel::ALL {
            for (x, y) in a.samples(ch).iter().zip(b.samples(ch)) {
                assert!((x - y).abs() < 1e-15, "{ch:?}: {x} {y}");
            }
        }
        assert!((a.samples(Channel::Roll)[0] - 0.003 / 1.5).abs() < 1e-15);
        // Back to each rail at the first row: left (3, 3.5) mm, right (−1, 0.5) mm.
        let [left, right] = b.at(0.0).rails(1.5);
        for (got, mm) in [
            (left[0], 3.0),
            (left[1], 3.5),
            (right[0], -1.0),
            (right[1], 0.5),
        ] {
            assert!((got - mm * 1e-3).abs() < 1e-15, "{got} against {mm} mm");
        }
        assert!((a.samples(Channel::Gauge)[0] - 0.004).abs() < 1e-15);
    }

    #[test]
    fn generated_irregularities_round_trip_to_the_written_precision() {
        use super::super::spectrum::{ErriLevelName, Spectrum};
        use super::super::Synthesis;
        let e = 1.5;
        let irr = Synthesis {
            spectrum: Spectrum::Erri(ErriLevelName::High),
            seed: 9,
            wavelength_min: 0.5,
            wavelength_max: 80.0,
            step: 0.1,
        }
        .generate(100.0, 400.0)
        .unwrap();
        let mut text = Vec::new();
        write(&irr, e, &mut text).unwrap();
        let text = String::from_utf8(text).unwrap();
        let back = parse("written", &text, e).unwrap();
        // 6 decimals: chainage within 0.5 µm, values within 0.5 nm (roll within 0.5 nm / e).
        for (a, b) in irr.chainage().iter().zip(back.chainage()) {
            assert!((a - b).abs() <= 0.5e-6 * (1.0 + 1e-9), "{a} {b}");
        }
        for ch in Channel::ALL {
            let bound = if ch == Channel::Roll {
                0.5e-9 / e
            } else {
                0.5e-9
            };
            for (a, b) in irr.samples(ch).iter().zip(back.samples(ch)) {
                assert!((a - b).abs() <= bound * (1.0 + 1e-6), "{ch:?}: {a} {b}");
            }
        }
        // Written again, the text is the same to the byte.
        let mut again = Vec::new();
        write(&back, e, &mut again).unwrap();
        assert_eq!(String::from_utf8(again).unwrap(), text);
    }

    #[test]
    fn bad_files_are_named_with_line_and_column() {
        let head = "chainage_m,alignment_mm,level_mm,cross_level_mm,gauge_mm\n";
        let e = error_of(&format!("{head}0,0,0,0,0\n1,0,x,0,0\n"));
        assert!(
            e.contains("irr.csv, line 3, column 3 (level_mm): `x` is not a number"),
            "{e}"
        );
        let e = error_of(&format!("{head}0,0,0,0,0\n1,0,NaN,0,0\n"));
        assert!(
            e.contains("line 3, column 3 (level_mm): NaN is not finite"),
            "{e}"
        );
        let e = error_of(&format!("{head}0,0,0,0,0\n1,0,inf,0,0\n"));
        assert!(e.contains("inf is not finite"), "{e}");
        assert!(parse(
            "irr.csv",
            &format!("\u{feff}{head}0,0,0,0,0\n1,0,0,0,0\n"),
            1.5
        )
        .is_ok());
        let e = error_of(&format!("{head}0,0,0,0,0\n1,0,0,0,-150\n"));
        assert!(
            e.contains("line 3, column 5 (gauge_mm): -150 mm is beyond ±100 mm"),
            "{e}"
        );
        let e = error_of(&format!("{head}0,0,0,0,0\n0,0,0,0,0\n"));
        assert!(
            e.contains("line 3, column 1 (chainage_m): 0 m does not increase"),
            "{e}"
        );
        let e = error_of("chainage_m,alignment_mm,level_mm,gauge_mm\n0,0,0,0\n1,0,0,0\n");
        assert!(
            e.contains("irr.csv, line 1: missing column `cross_level_mm`"),
            "{e}"
        );
        let e = error_of("chainage_m,alignment_mm,level_mm,cross_level_mm,gauge,x\n");
        assert!(
            e.contains("line 1, column 5: unknown column `gauge`"),
            "{e}"
        );
        let e = error_of(&format!("{head}0,0,0,0\n"));
        assert!(e.contains("line 2: 4 fields, the header has 5"), "{e}");
        let e = error_of(&format!("{head}0,0,0,0,0\n"));
        assert!(e.contains("1 rows of data, at least 2"), "{e}");
        assert!(error_of("# nothing\n").contains("no header line"));
        let e = read(std::path::Path::new("/nonexistent/irr.csv"), 1.5)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("irregularity file /nonexistent/irr.csv: cannot read it"),
            "{e}"
        );
    }
}
