//! Profile import: two-column text/CSV and SIMPACK `.prw`/`.prr` files (see [`super::simpack`]).
//!
//! Text format: one point per line, `y z` in the file's length unit (mm by default), separated
//! by commas, semicolons or whitespace; `#` starts a comment; one non-numeric header line before
//! the first point is skipped. Errors name the file and the 1-based line.

use std::path::{Path, PathBuf};

use super::curve::{validate, Profile, ProfileKind};
use super::error::{Problem, ProfileError};
use super::simpack;

/// How to read a two-column text profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextOptions {
    /// Wheel or rail (sets the meaning of z, see the module docs of [`super`]).
    pub kind: ProfileKind,
    /// File length units per metre: 1000 for mm (the default), 1 for metres.
    pub units_per_metre: f64,
}

impl TextOptions {
    /// Millimetre file of the given kind.
    pub fn mm(kind: ProfileKind) -> Self {
        Self {
            kind,
            units_per_metre: 1000.0,
        }
    }
}

/// A point read from a file, in file units, with its 1-based line number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FilePoint {
    pub(crate) line: usize,
    pub(crate) y: f64,
    pub(crate) z: f64,
}

/// Reads a profile file, choosing the format by extension (`.prw`, `.prr`: SIMPACK; anything
/// else: text with `options`).
pub fn read(path: &Path, options: TextOptions) -> Result<Profile, ProfileError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("prw") | Some("prr") => simpack::read(path, Some(options.kind)),
        _ => read_text(path, options),
    }
}

/// Reads a two-column text profile from a file.
pub fn read_text(path: &Path, options: TextOptions) -> Result<Profile, ProfileError> {
    let content = read_to_string(path)?;
    parse_text(path, &content, options)
}

/// Reads a whole file, naming it in the error.
pub(crate) fn read_to_string(path: &Path) -> Result<String, ProfileError> {
    std::fs::read_to_string(path).map_err(|source| ProfileError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Parses two-column text `content`; `path` labels errors.
pub fn parse_text(
    path: &Path,
    content: &str,
    options: TextOptions,
) -> Result<Profile, ProfileError> {
    let at = |line: usize, problem: Problem| ProfileError::File {
        path: path.to_path_buf(),
        line,
        problem,
    };
    if !(options.units_per_metre.is_finite() && options.units_per_metre > 0.0) {
        return Err(at(
            1,
            Problem::Parameter(format!("units per metre {}", options.units_per_metre)),
        ));
    }
    let mut points = Vec::new();
    let mut header_seen = false;
    let mut last_line = 0;
    for (i, raw) in content.lines().enumerate() {
        let line = i + 1;
        last_line = line;
        let text = raw.split('#').next().unwrap_or("").trim();
        if text.is_empty() {
            continue;
        }
        let fields: Vec<&str> = text
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .collect();
        let parsed: Vec<Result<f64, &str>> = fields
            .iter()
            .map(|f| f.parse::<f64>().map_err(|_| *f))
            .collect();
        if let Some(Err(bad)) = parsed.iter().find(|p| p.is_err()) {
            if points.is_empty() && !header_seen {
                header_seen = true;
                continue;
            }
            return Err(at(
                line,
                Problem::Unparsable {
                    text: (*bad).to_string(),
                },
            ));
        }
        if fields.len() != 2 {
            return Err(at(
                line,
                Problem::Columns {
                    expected: 2,
                    found: fields.len(),
                },
            ));
        }
        let v: Vec<f64> = parsed.into_iter().flatten().collect();
        points.push(FilePoint {
            line,
            y: v[0],
            z: v[1],
        });
    }
    build(
        path,
        &points,
        options.kind,
        1.0 / options.units_per_metre,
        last_line,
    )
}

/// Converts file points (times `to_metre`) into a spline profile, mapping point problems to the
/// file line (`end_line` when there are too few points).
pub(crate) fn build(
    path: &Path,
    points: &[FilePoint],
    kind: ProfileKind,
    to_metre: f64,
    end_line: usize,
) -> Result<Profile, ProfileError> {
    let metres: Vec<[f64; 2]> = points
        .iter()
        .map(|p| [p.y * to_metre, p.z * to_metre])
        .collect();
    match validate(&metres) {
        Ok(increasing) => Ok(Profile::spline_from_validated(kind, &metres, increasing)),
        Err((index, problem)) => {
            let line = match problem {
                Problem::TooFewPoints { .. } => end_line,
                _ => points.get(index).map_or(end_line, |p| p.line),
            };
            let problem = match problem {
                Problem::NonMonotone { .. } if index > 0 => Problem::NonMonotone {
                    previous: points[index - 1].y,
                    value: points[index].y,
                },
                other => other,
            };
            Err(ProfileError::File {
                path: PathBuf::from(path),
                line,
                problem,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::profile::{s1002, uic60, S1002Params};

    fn data(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/profiles")
            .join(name)
    }

    /// Reads a bad file and checks the error names the file and the line, returning the problem.
    fn bad(name: &str, kind: ProfileKind, line: usize) -> Problem {
        let path = data(&format!("bad/{name}"));
        let err = read(&path, TextOptions::mm(kind)).unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains(&format!("{name}:{line}:")), "message `{msg}`");
        match err {
            ProfileError::File {
                line: l, problem, ..
            } => {
                assert_eq!(l, line);
                problem
            }
            other => panic!("unexpected error {other}"),
        }
    }

    #[test]
    fn simpack_fixture_reads_back_to_the_s1002_points() {
        let p = read(
            &data("s1002_generated.prw"),
            TextOptions::mm(ProfileKind::Wheel),
        )
        .unwrap();
        let exact = s1002::wheel(&S1002Params::default()).unwrap();
        assert_eq!(p.kind(), ProfileKind::Wheel);
        let (lo, hi) = p.y_range();
        assert!((lo + 0.0695).abs() < 1e-12 && (hi - 0.060).abs() < 1e-12);
        let knots = p.points(1e-3);
        assert_eq!(knots.len(), 260);
        // Mirror, inversion and shift.z undone: the knots are the definition (9 digits written).
        // At the section joins −26 and −35 mm the fixture took the other section than the
        // profile does: the definition's own joins differ there by up to 1.2e−4 mm.
        let on_join = |y: f64| {
            s1002::SECTION_BOUNDS_MM
                .iter()
                .any(|b| (y - b * 1e-3).abs() < 1e-9)
        };
        for k in &knots {
            let tol = if on_join(k[0]) { 1.3e-7 } else { 1e-11 };
            assert!((k[1] - exact.value(k[0])).abs() < tol, "at y = {}", k[0]);
        }
        // Between knots the spline follows the definition on the tread and the flange flank.
        for y in [-0.0371, -0.0102, 0.0, 0.0257] {
            assert!(
                (p.value(y) - exact.value(y)).abs() < 1e-6,
                "between knots at {y}"
            );
        }
    }

    #[test]
    fn simpack_rail_fixture_gets_its_depth_turned_into_height() {
        let p = read(
            &data("uic60_generated.prr"),
            TextOptions::mm(ProfileKind::Rail),
        )
        .unwrap();
        let exact = uic60::rail();
        for k in p.points(1e-3) {
            assert!((k[1] - exact.value(k[0])).abs() < 1e-11, "at y = {}", k[0]);
        }
        assert!(p.value(0.0).abs() < 1e-12 && p.value(0.03) < -0.002);
    }

    #[test]
    fn simpack_type_must_match_the_requested_kind() {
        let err = read(
            &data("uic60_generated.prr"),
            TextOptions::mm(ProfileKind::Wheel),
        )
        .unwrap_err();
        assert!(
            matches!(
                err,
                ProfileError::File {
                    problem: Problem::WrongKind { .. },
                    ..
                }
            ),
            "{err}"
        );
    }

    #[test]
    fn text_with_header_comments_and_mixed_separators_reads() {
        let p = read(
            &data("s1002_tread.csv"),
            TextOptions::mm(ProfileKind::Wheel),
        )
        .unwrap();
        let exact = s1002::wheel(&S1002Params::default()).unwrap();
        let knots = p.points(1e-3);
        assert_eq!(knots.len(), 10);
        for k in &knots {
            assert!((k[1] - exact.value(k[0])).abs() < 1e-12, "at y = {}", k[0]);
        }
    }

    #[test]
    fn non_monotone_y_is_reported_at_its_line() {
        let p = bad("nonmonotone.csv", ProfileKind::Rail, 6);
        assert_eq!(
            p,
            Problem::NonMonotone {
                previous: 0.0,
                value: -2.0
            }
        );
    }

    #[test]
    fn too_few_points_are_reported_at_the_last_line() {
        let p = bad("too_few.txt", ProfileKind::Rail, 4);
        assert_eq!(
            p,
            Problem::TooFewPoints {
                count: 3,
                min: MIN_POINTS_FOR_TEST
            }
        );
    }

    const MIN_POINTS_FOR_TEST: usize = crate::contact::profile::MIN_POINTS;

    #[test]
    fn nan_is_reported_at_its_line() {
        assert_eq!(bad("nan.txt", ProfileKind::Wheel, 3), Problem::NotFinite);
    }

    #[test]
    fn metres_where_mm_are_expected_are_detected_by_span() {
        let p = bad("metres.txt", ProfileKind::Rail, 2);
        assert!(
            matches!(p, Problem::Units { span_m, .. } if (span_m - 60e-6).abs() < 1e-12),
            "{p}"
        );
    }

    #[test]
    fn unparsable_number_is_reported_at_its_line() {
        let p = bad("number.csv", ProfileKind::Rail, 5);
        assert_eq!(
            p,
            Problem::Unparsable {
                text: "0.5x".into()
            }
        );
    }

    #[test]
    fn extra_column_is_reported_at_its_line() {
        let p = bad("columns.txt", ProfileKind::Rail, 5);
        assert_eq!(
            p,
            Problem::Columns {
                expected: 2,
                found: 3
            }
        );
    }

    #[test]
    fn unsupported_simpack_rotation_is_rejected_at_its_line() {
        let p = bad("rotate.prr", ProfileKind::Rail, 6);
        assert!(
            matches!(p, Problem::UnsupportedSimpack { ref key, .. } if key == "rotate"),
            "{p}"
        );
    }

    #[test]
    fn unknown_simpack_entry_is_rejected_at_its_line() {
        let p = bad("unknown_key.prw", ProfileKind::Wheel, 7);
        assert!(
            matches!(p, Problem::UnsupportedSimpack { ref key, .. } if key == "spline.order"),
            "{p}"
        );
    }

    #[test]
    fn missing_file_names_the_path() {
        let err = read(
            &data("no_such_file.txt"),
            TextOptions::mm(ProfileKind::Rail),
        )
        .unwrap_err();
        assert!(err.to_string().contains("no_such_file.txt"), "{err}");
    }
}
