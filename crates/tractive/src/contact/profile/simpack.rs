//! SIMPACK profile files (`.prw` wheel, `.prr` rail), the subset needed for common files.
//!
//! Structure: `header.begin … header.end` (`version = 1`, `type = 0` rail / `1` wheel), then
//! `spline.begin … spline.end` holding processing entries and `point.begin … point.end` with
//! `y z [weight]` lines; `!` starts a comment. Processing entries applied, in SIMPACK's numbered
//! order: `shift.y`/`shift.z` (added, file units), `mirror.y`/`mirror.z` (negate), `inversion`
//! (reverse the point order), `units.len.f` (file length units per metre; `units.len` names
//! `mm`/`cm`/`m` are accepted too). Accepted only at their neutral value, otherwise rejected:
//! `approx.smooth` (smoothing approximation), `point.dist.min`, `rotate`, and active bounds
//! `bound.*` (min < max). Informational entries (`file`, `file.mtime`, `comment`, `type` inside
//! the spline block, `units.ang`, `units.ang.f`) are ignored, and so are point weights, which
//! only act with smoothing. Any other entry is an error.
//!
//! Frames: SIMPACK's z points down. For a wheel it is therefore the radius increase (the flange
//! hangs down), which is our z; for a rail it is the depth, so z is negated. y is taken as
//! written (after `mirror.y`); in the Manchester benchmark files this puts the flange and the
//! gauge corner at y < 0, as our convention wants.

use std::path::Path;

use super::curve::{Profile, ProfileKind};
use super::error::{Problem, ProfileError};
use super::import::{build, read_to_string, FilePoint};

/// Reads a SIMPACK profile file; `expected` (if given) must match the file's `type`.
pub fn read(path: &Path, expected: Option<ProfileKind>) -> Result<Profile, ProfileError> {
    let content = read_to_string(path)?;
    parse(path, &content, expected)
}

#[derive(Clone, Copy, PartialEq)]
enum Block {
    Top,
    Header,
    Spline,
    Points,
}

struct Settings {
    kind: Option<ProfileKind>,
    shift: [f64; 2],
    mirror: [bool; 2],
    inversion: bool,
    units_per_metre: Option<f64>,
    unit_name_factor: Option<f64>,
    bounds: [[f64; 2]; 2],
    bound_line: usize,
}

/// Parses SIMPACK profile `content`; `path` labels errors.
pub fn parse(
    path: &Path,
    content: &str,
    expected: Option<ProfileKind>,
) -> Result<Profile, ProfileError> {
    let at = |line: usize, problem: Problem| ProfileError::File {
        path: path.to_path_buf(),
        line,
        problem,
    };
    let mut s = Settings {
        kind: None,
        shift: [0.0; 2],
        mirror: [false; 2],
        inversion: false,
        units_per_metre: None,
        unit_name_factor: None,
        bounds: [[f64::INFINITY, f64::NEG_INFINITY]; 2],
        bound_line: 0,
    };
    let mut block = Block::Top;
    let mut points: Vec<FilePoint> = Vec::new();
    let mut saw_points = false;
    let mut last_line = 0;
    for (i, raw) in content.lines().enumerate() {
        let line = i + 1;
        last_line = line;
        let text = raw.split('!').next().unwrap_or("").trim();
        if text.is_empty() {
            continue;
        }
        let malformed = |what: &str| at(line, Problem::MalformedSimpack(what.to_string()));
        match (block, text) {
            (Block::Top, "header.begin") => block = Block::Header,
            (Block::Top, "spline.begin") => block = Block::Spline,
            (Block::Header, "header.end") | (Block::Spline, "spline.end") => block = Block::Top,
            (Block::Spline, "point.begin") => {
                block = Block::Points;
                saw_points = true;
            }
            (Block::Points, "point.end") => block = Block::Spline,
            (Block::Points, _) => points.push(point(text, line).map_err(|p| at(line, p))?),
            (Block::Header, _) | (Block::Spline, _) => {
                let (key, value) = text
                    .split_once('=')
                    .map(|(k, v)| (k.trim(), v.trim()))
                    .ok_or_else(|| malformed(&format!("expected `key = value`, found `{text}`")))?;
                if block == Block::Header {
                    header_entry(&mut s, key, value).map_err(|p| at(line, p))?;
                } else {
                    spline_entry(&mut s, key, value, line).map_err(|p| at(line, p))?;
                }
            }
            (Block::Top, _) => {
                return Err(malformed(&format!("unexpected `{text}` outside blocks")))
            }
        }
    }
    if block != Block::Top {
        return Err(at(
            last_line,
            Problem::MalformedSimpack("file ends inside a block".into()),
        ));
    }
    let kind = s.kind.ok_or_else(|| {
        at(
            last_line,
            Problem::MalformedSimpack("no `type` entry in the header block".into()),
        )
    })?;
    if !saw_points {
        return Err(at(
            last_line,
            Problem::MalformedSimpack("no `point.begin … point.end` block".into()),
        ));
    }
    if let Some(want) = expected {
        if want != kind {
            return Err(at(
                1,
                Problem::WrongKind {
                    expected: want.to_string(),
                    found: kind.to_string(),
                },
            ));
        }
    }
    if s.bounds[0][0] < s.bounds[0][1] || s.bounds[1][0] < s.bounds[1][1] {
        return Err(at(
            s.bound_line,
            Problem::UnsupportedSimpack {
                key: "bound.*".into(),
                value: "min < max".into(),
                reason: "active bounds (clipping) are not implemented".into(),
            },
        ));
    }
    let units = match (s.units_per_metre, s.unit_name_factor) {
        (Some(f), _) => f,
        (None, Some(f)) => f,
        (None, None) => 1.0,
    };
    for p in &mut points {
        p.y += s.shift[0];
        p.z += s.shift[1];
        if s.mirror[0] {
            p.y = -p.y;
        }
        if s.mirror[1] {
            p.z = -p.z;
        }
        if kind == ProfileKind::Rail {
            p.z = -p.z;
        }
    }
    if s.inversion {
        points.reverse();
    }
    build(path, &points, kind, 1.0 / units, last_line)
}

fn number(key: &str, value: &str) -> Result<f64, Problem> {
    let v: f64 = value.parse().map_err(|_| Problem::Unparsable {
        text: format!("{key} = {value}"),
    })?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Problem::NotFinite)
    }
}

fn flag(key: &str, value: &str) -> Result<bool, Problem> {
    match value {
        "0" => Ok(false),
        "1" => Ok(true),
        _ => Err(Problem::UnsupportedSimpack {
            key: key.into(),
            value: value.into(),
            reason: "expected 0 or 1".into(),
        }),
    }
}

fn unsupported(key: &str, value: &str, reason: &str) -> Problem {
    Problem::UnsupportedSimpack {
        key: key.into(),
        value: value.into(),
        reason: reason.into(),
    }
}

fn header_entry(s: &mut Settings, key: &str, value: &str) -> Result<(), Problem> {
    match key {
        "version" if value == "1" => Ok(()),
        "version" => Err(unsupported(key, value, "only version 1 is known")),
        "type" => {
            s.kind = Some(match value {
                "0" => ProfileKind::Rail,
                "1" => ProfileKind::Wheel,
                _ => return Err(unsupported(key, value, "expected 0 (rail) or 1 (wheel)")),
            });
            Ok(())
        }
        _ => Err(unsupported(key, value, "unknown header entry")),
    }
}

fn spline_entry(s: &mut Settings, key: &str, value: &str, line: usize) -> Result<(), Problem> {
    let neutral = |s_key: &str, v: &str, reason: &str| -> Result<(), Problem> {
        if number(s_key, v)? == 0.0 {
            Ok(())
        } else {
            Err(unsupported(s_key, v, reason))
        }
    };
    match key {
        "file" | "file.mtime" | "comment" | "type" | "units.ang" | "units.ang.f" => Ok(()),
        "approx.smooth" => neutral(
            key,
            value,
            "smoothing approximation is not implemented; use profile::smoothing",
        ),
        "point.dist.min" => neutral(key, value, "point thinning is not implemented"),
        "rotate" => neutral(
            key,
            value,
            "rotation is not implemented (its sense is not verified)",
        ),
        "shift.y" => {
            s.shift[0] = number(key, value)?;
            Ok(())
        }
        "shift.z" => {
            s.shift[1] = number(key, value)?;
            Ok(())
        }
        "mirror.y" => {
            s.mirror[0] = flag(key, value)?;
            Ok(())
        }
        "mirror.z" => {
            s.mirror[1] = flag(key, value)?;
            Ok(())
        }
        "inversion" => {
            s.inversion = flag(key, value)?;
            Ok(())
        }
        "units.len.f" => {
            let f = number(key, value)?;
            if f <= 0.0 {
                return Err(unsupported(key, value, "unit factor must be positive"));
            }
            s.units_per_metre = Some(f);
            Ok(())
        }
        "units.len" => {
            s.unit_name_factor = Some(match value.trim_matches('\'') {
                "mm" => 1000.0,
                "cm" => 100.0,
                "m" => 1.0,
                _ => return Err(unsupported(key, value, "expected 'mm', 'cm' or 'm'")),
            });
            Ok(())
        }
        "bound.y.min" | "bound.y.max" | "bound.z.min" | "bound.z.max" => {
            let v = number(key, value)?;
            let axis = usize::from(key.starts_with("bound.z"));
            let end = usize::from(key.ends_with("max"));
            s.bounds[axis][end] = v;
            s.bound_line = line;
            Ok(())
        }
        _ => Err(unsupported(key, value, "unknown spline entry")),
    }
}

fn point(text: &str, line: usize) -> Result<FilePoint, Problem> {
    let fields: Vec<&str> = text.split_whitespace().collect();
    if !(2..=3).contains(&fields.len()) {
        return Err(Problem::Columns {
            expected: 2,
            found: fields.len(),
        });
    }
    let mut v = [0.0; 2];
    for (slot, f) in v.iter_mut().zip(&fields) {
        *slot = f.parse().map_err(|_| Problem::Unparsable {
            text: (*f).to_string(),
        })?;
    }
    Ok(FilePoint {
        line,
        y: v[0],
        z: v[1],
    })
}
