//! Figures of a run (or a comparison of runs) as SVG and PNG files.
//!
//! What is drawn is described by the table in [`spec`]; [`figure`] matches it against the runs'
//! tables, [`draw`] renders it and [`output`] writes the files.

mod contact_positions;
mod contact_spec;
mod decimate;
mod draw;
mod figure;
mod heatmap;
mod legend;
mod output;
mod patch;
mod range;
mod spec;
mod stroke;
mod study;
mod sweep;
mod thinned;

use std::io;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::style::{register_font, FontStyle};

pub use self::contact_positions::write_contact_positions;
use self::contact_positions::CONTACT_POSITION_FIGURES;
pub use self::contact_spec::{CONTACT_GEOMETRY_FIGURES, CREEP_FIGURES};
use self::figure::Figure;
pub use self::heatmap::{heat_map_title, write_heat_maps};
use self::output::{Drawing, Format, OutputFailure};
pub use self::patch::{
    write_patch_figures, Cell, PatchMark, PatchPlot, PlanMap, ProfileView, StickSlipMap,
    StripTraction,
};
pub use self::spec::FigureSpec;
use self::spec::FIGURES;
pub use self::sweep::{sweep_title, write_sweep_figures};
pub use self::thinned::Thinned;
use crate::table::SignalTable;

/// Failure to produce the figures; names the file concerned.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The embedded font could not be loaded (a build defect, not a user error).
    #[error("cannot load the embedded DejaVu Sans font")]
    Font,
    /// The output directory could not be created.
    #[error("{}: cannot create the output directory: {source}", path.display())]
    OutputDir { path: PathBuf, source: io::Error },
    /// Rendering a figure failed.
    #[error("{}: cannot draw the figure: {message}", path.display())]
    Draw { path: PathBuf, message: String },
    /// Writing a figure file failed.
    #[error("{}: cannot write the figure: {source}", path.display())]
    Write { path: PathBuf, source: io::Error },
}

/// Title of the run figure written as `<stem>.svg` and `.png`, if `stem` is one of them.
pub fn figure_title(stem: &str) -> Option<&'static str> {
    FIGURES
        .iter()
        .chain(CONTACT_POSITION_FIGURES)
        .find(|spec| spec.stem == stem)
        .map(|spec| spec.title)
}

/// Registers the embedded DejaVu Sans (regular and bold) as the `sans-serif` family used for
/// all text; done once per process.
fn register_fonts() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        register_font(
            draw::FONT_FAMILY,
            FontStyle::Normal,
            dejavu::sans::regular(),
        )
        .is_ok()
            && register_font(draw::FONT_FAMILY, FontStyle::Bold, dejavu::sans::bold()).is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(PlotError::Font)
    }
}

/// Writes every figure for which at least one run has the signals, as `<stem>.svg` and
/// `<stem>.png` in `out_dir` (created if needed), and returns the written paths in order.
///
/// `runs` pairs a label (e.g. the run directory name) with the run's table. With one run the
/// curves are plain; with several, each figure has one curve per run, distinct colours and a
/// legend with the labels. Figures whose signals no run has are skipped without error.
pub fn write_figures(
    runs: &[(&str, &SignalTable)],
    out_dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    write_figure_set(FIGURES, runs, out_dir)
}

/// Like [`write_figures`], for the figures of another spec set (e.g. the contact tools').
pub fn write_figure_set(
    specs: &'static [FigureSpec],
    runs: &[(&str, &SignalTable)],
    out_dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    prepare(out_dir)?;
    let figures: Vec<(&str, Figure)> = specs
        .iter()
        .filter_map(|spec| Some((spec.stem, Figure::gather(spec, runs)?)))
        .collect();
    // The figures are independent: each of the machine's cores draws every k-th of them.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads = cores.clamp(1, figures.len().max(1));
    let mut drawn: Vec<(usize, Result<Vec<PathBuf>, PlotError>)> = std::thread::scope(|scope| {
        let figures = &figures;
        let workers: Vec<_> = (0..threads)
            .map(|first| {
                scope.spawn(move || {
                    let mine = figures.iter().enumerate().skip(first).step_by(threads);
                    mine.map(|(i, (stem, figure))| (i, write_drawing(figure, out_dir, stem)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| {
                w.join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
            })
            .collect()
    });
    drawn.sort_by_key(|(i, _)| *i);
    let mut written = Vec::new();
    for (_, paths) in drawn {
        written.extend(paths?);
    }
    Ok(written)
}

/// Registers the fonts and creates `out_dir` if needed, before any figure is written into it.
fn prepare(out_dir: &Path) -> Result<(), PlotError> {
    register_fonts()?;
    std::fs::create_dir_all(out_dir).map_err(|source| PlotError::OutputDir {
        path: out_dir.to_path_buf(),
        source,
    })
}

/// Writes `drawing` as `<stem>.svg` and `<stem>.png` in `out_dir` and returns the paths.
fn write_drawing<D: Drawing>(
    drawing: &D,
    out_dir: &Path,
    stem: &str,
) -> Result<Vec<PathBuf>, PlotError> {
    let mut written = Vec::new();
    for format in Format::ALL {
        let path = out_dir.join(format!("{stem}.{}", format.extension()));
        format
            .write(drawing, &path)
            .map_err(|failure| match failure {
                OutputFailure::Draw(message) => PlotError::Draw {
                    path: path.clone(),
                    message,
                },
                OutputFailure::Write(source) => PlotError::Write {
                    path: path.clone(),
                    source,
                },
            })?;
        written.push(path);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// RGB of the first palette colour, used by a single-signal figure.
    const PALETTE_FIRST: [u8; 3] = [31, 119, 180];

    /// Name, unit and course over time of a synthetic signal.
    type Signal = (&'static str, &'static str, fn(f64) -> f64);

    /// A start-up-like run: every signal the figures use, `n` samples over 40 s.
    fn synthetic_run(n: usize, gain: f64) -> SignalTable {
        let signals: [Signal; 35] = [
            ("t", "s", |t| t),
            ("I_t", "A", |t| {
                600.0 + 150.0 * (t * 1.3).sin() * (-t / 20.0).exp()
            }),
            ("I_line", "A", |t| 590.0 + 140.0 * (t * 1.3).sin()),
            ("position", "-", |t| (t / 2.5).floor().min(14.0)),
            ("R_D", "Ω", |t| (3.5 - 0.25 * (t / 2.5).floor()).max(0.0)),
            ("I_sz12", "A", |t| 300.0 + 60.0 * (t * 0.7).cos()),
            ("I_sz34", "A", |t| 295.0 + 55.0 * (t * 0.7).cos()),
            ("M_e1", "N·m", |t| 9000.0 + 2000.0 * (t * 1.3).sin()),
            ("x_w1", "m", |t| 0.1 * t * t),
            ("v_w1", "m/s", |t| 0.2 * t),
            ("F_x1L", "N", |t| 40_000.0 + 5000.0 * (t * 2.0).sin()),
            ("M_t1L", "N·m", |t| 25_000.0 + 3000.0 * (t * 2.0).sin()),
            ("speed", "km/h", |t| 0.72 * t),
            ("F_t", "N", |t| 250_000.0 - 2000.0 * t),
            ("s_1", "-", |t| -0.002 - 0.001 * (t * 0.5).sin()),
            ("s_2", "-", |t| -0.002 - 0.001 * (t * 0.6).sin()),
            ("s_3", "-", |t| -0.002 - 0.001 * (t * 0.7).sin()),
            ("s_4", "-", |t| -0.002 - 0.001 * (t * 0.8).sin()),
            ("F_y1L", "N", |t| -2400.0 + 300.0 * (t * 0.9).sin()),
            ("Q_1L", "N", |t| 98e3 - 80.0 * t),
            ("Q_2L", "N", |t| 98e3 + 30.0 * t),
            ("Q_3L", "N", |t| 98e3 - 40.0 * t),
            ("Q_4L", "N", |t| 98e3 + 90.0 * t),
            ("y_w1", "mm", |t| 2.0 * (t * 0.5).sin()),
            ("y_w2", "mm", |t| 1.5 * (t * 0.5).sin()),
            ("y_w3", "mm", |t| 1.0 * (t * 0.5).sin()),
            ("y_w4", "mm", |t| 0.5 * (t * 0.5).sin()),
            ("yaw_w1", "mrad", |t| (t * 0.5).cos()),
            ("yaw_w2", "mrad", |t| 0.8 * (t * 0.5).cos()),
            ("yaw_w3", "mrad", |t| 0.6 * (t * 0.5).cos()),
            ("yaw_w4", "mrad", |t| 0.4 * (t * 0.5).cos()),
            ("YQ_1L", "-", |t| 0.1 + 0.05 * (t * 0.5).sin()),
            ("YQ_1R", "-", |t| 0.08 - 0.04 * (t * 0.5).sin()),
            ("YQ_3L", "-", |t| 0.09 + 0.04 * (t * 0.5).sin()),
            ("YQ_3R", "-", |t| 0.07 - 0.03 * (t * 0.5).sin()),
        ];
        let time: Vec<f64> = (0..n).map(|i| 40.0 * i as f64 / (n - 1) as f64).collect();
        SignalTable {
            names: signals.iter().map(|s| s.0.to_string()).collect(),
            units: signals.iter().map(|s| s.1.to_string()).collect(),
            columns: signals
                .iter()
                .map(|s| {
                    time.iter()
                        .map(|&t| if s.0 == "t" { t } else { gain * s.2(t) })
                        .collect()
                })
                .collect(),
        }
    }

    fn without(table: &SignalTable, dropped: &[&str]) -> SignalTable {
        let keep: Vec<usize> = (0..table.names.len())
            .filter(|&i| !dropped.contains(&table.names[i].as_str()))
            .collect();
        SignalTable {
            names: keep.iter().map(|&i| table.names[i].clone()).collect(),
            units: keep.iter().map(|&i| table.units[i].clone()).collect(),
            columns: keep.iter().map(|&i| table.columns[i].clone()).collect(),
        }
    }

    fn stems(paths: &[PathBuf]) -> Vec<String> {
        paths
            .iter()
            .filter(|p| p.extension().is_some_and(|e| e == "svg"))
            .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
            .collect()
    }

    fn svg_text(dir: &Path, stem: &str) -> String {
        std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap()
    }

    /// The trimmed contents of every `<text>` element of a figure's SVG.
    fn svg_labels(dir: &Path, stem: &str) -> Vec<String> {
        svg_text(dir, stem)
            .split("<text")
            .skip(1)
            .filter_map(|element| {
                let start = element.find('>')? + 1;
                let end = element.find("</text>")?;
                Some(element[start..end].trim().to_string())
            })
            .collect()
    }

    fn has_label(labels: &[String], text: &str) -> bool {
        labels.iter().any(|l| l == text)
    }

    #[test]
    fn single_run_writes_every_figure_in_both_formats() {
        let dir = tempfile::tempdir().unwrap();
        let table = synthetic_run(2001, 1.0);
        let written = write_figures(&[("run", &table)], dir.path()).unwrap();
        assert_eq!(written.len(), 2 * FIGURES.len());
        for spec in FIGURES {
            assert!(
                svg_text(dir.path(), spec.stem).starts_with("<svg"),
                "{}",
                spec.stem
            );
            let labels = svg_labels(dir.path(), spec.stem);
            assert!(
                has_label(&labels, spec.title),
                "{} lacks its title",
                spec.stem
            );
            assert!(
                has_label(&labels, &spec.x.caption()),
                "{}: no x caption",
                spec.stem
            );
            for panel in spec.panels {
                assert!(
                    has_label(&labels, &panel.y.caption()),
                    "{}: no y caption",
                    spec.stem
                );
            }

            let png_path = dir.path().join(format!("{}.png", spec.stem));
            let bytes = std::fs::read(&png_path).unwrap();
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
            let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
            let mut reader = decoder.read_info().unwrap();
            let mut pixels = vec![0; reader.output_buffer_size()];
            let frame = reader.next_frame(&mut pixels).unwrap();
            let expected_height = if spec.panels.len() == 2 { 940 } else { 640 };
            assert_eq!((frame.width, frame.height), (1000, expected_height));
            // Something other than the white background was drawn.
            let dark = pixels[..frame.buffer_size()]
                .chunks(3)
                .filter(|p| p.iter().all(|&c| c < 100))
                .count();
            assert!(dark > 1000, "{}: only {dark} dark pixels", spec.stem);
        }
        // A single run with one signal per panel has no legend; units appear scaled.
        let torque = svg_labels(dir.path(), "fig09_motor_torque");
        assert!(has_label(&torque, "Torque M_e1 [kN·m]"));
        assert!(!has_label(&torque, "run") && !has_label(&torque, "M_e1"));
        // Two signals in one panel are told apart by a legend.
        let current = svg_labels(dir.path(), "fig06_main_current");
        assert!(has_label(&current, "I_t") && has_label(&current, "I_line"));
    }

    #[test]
    fn missing_signals_skip_only_their_figures() {
        let dir = tempfile::tempdir().unwrap();
        let table = without(&synthetic_run(500, 1.0), &["M_e1", "F_t", "position"]);
        let written = write_figures(&[("run", &table)], dir.path()).unwrap();
        let stems = stems(&written);
        assert!(!stems.iter().any(|s| s == "fig09_motor_torque"));
        assert!(!stems.iter().any(|s| s == "tractive_effort_speed"));
        assert!(!dir.path().join("fig09_motor_torque.png").exists());
        assert_eq!(stems.len(), FIGURES.len() - 2);
        // The resistance figure keeps its remaining panel.
        let resistance = svg_labels(dir.path(), "fig07_resistance_control");
        assert!(has_label(&resistance, "Starting resistance R_D [Ω]"));
        assert!(!has_label(&resistance, "Controller position [-]"));

        let time_only = without(
            &table,
            &table.names[1..]
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>(),
        );
        let empty_dir = dir.path().join("none");
        assert!(write_figures(&[("run", &time_only)], &empty_dir)
            .unwrap()
            .is_empty());
    }

    #[test]
    fn comparison_has_a_legend_with_every_label() {
        let dir = tempfile::tempdir().unwrap();
        let a = synthetic_run(800, 1.0);
        let b = without(&synthetic_run(600, 1.2), &["F_t"]);
        let written = write_figures(&[("baseline", &a), ("fast-start", &b)], dir.path()).unwrap();
        assert_eq!(stems(&written).len(), FIGURES.len());
        let velocity = svg_labels(dir.path(), "fig11_velocity");
        assert!(has_label(&velocity, "baseline") && has_label(&velocity, "fast-start"));
        let field = svg_labels(dir.path(), "fig08_field_currents");
        for entry in [
            "baseline: I_sz12",
            "baseline: I_sz34",
            "fast-start: I_sz12",
            "fast-start: I_sz34",
        ] {
            assert!(has_label(&field, entry), "missing legend entry {entry}");
        }
        // Only the first run has F_t: its curve alone, still labelled.
        let effort = svg_labels(dir.path(), "tractive_effort_speed");
        assert!(has_label(&effort, "baseline") && !has_label(&effort, "fast-start"));
    }

    #[test]
    fn constant_and_empty_signals_are_drawn_without_error() {
        let dir = tempfile::tempdir().unwrap();
        let mut constant = synthetic_run(100, 1.0);
        for column in constant.columns.iter_mut().skip(1) {
            column.iter_mut().for_each(|v| *v = 0.0);
        }
        let empty = SignalTable {
            names: constant.names.clone(),
            units: constant.units.clone(),
            columns: vec![Vec::new(); constant.names.len()],
        };
        assert_eq!(
            write_figures(&[("flat", &constant)], dir.path())
                .unwrap()
                .len(),
            2 * FIGURES.len()
        );
        assert_eq!(
            write_figures(&[("empty", &empty)], dir.path())
                .unwrap()
                .len(),
            2 * FIGURES.len()
        );
    }

    /// Decodes a PNG into its RGB pixels and size.
    fn decode_png(path: &Path) -> (Vec<u8>, u32, u32) {
        let decoder =
            png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
        let mut reader = decoder.read_info().unwrap();
        let mut pixels = vec![0; reader.output_buffer_size()];
        let frame = reader.next_frame(&mut pixels).unwrap();
        pixels.truncate(frame.buffer_size());
        (pixels, frame.width, frame.height)
    }

    #[test]
    fn noisy_signal_stays_inside_the_axes_in_png() {
        // A sine under strong pseudo-random noise: after decimation a dense zig-zag of
        // varying fold angles, the case in which plotters' thick-polyline joins shoot far
        // out of the plot.
        let n = 200_000;
        let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut uniform = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let t: Vec<f64> = (0..n).map(|i| i as f64 * 2e-4).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&t| 40.0 + 5.0 * (2.0 * t).sin() + 4.0 * (uniform() + uniform() + uniform()))
            .collect();
        let table = SignalTable {
            names: vec!["t".into(), "x_w1".into()],
            units: vec!["s".into(), "m".into()],
            columns: vec![t, x],
        };
        let dir = tempfile::tempdir().unwrap();
        write_figures(&[("run", &table)], dir.path()).unwrap();
        let (pixels, width, height) = decode_png(&dir.path().join("fig10_displacement.png"));
        let curve = PALETTE_FIRST;
        let row_has_curve = |row: u32| {
            let start = (row * width * 3) as usize;
            pixels[start..start + (width * 3) as usize]
                .chunks(3)
                .any(|p| p == curve)
        };
        // The plot area of a one-panel figure spans roughly rows 40–574.
        assert!((50..560).any(row_has_curve), "curve not drawn at all");
        let outside: Vec<u32> = (0..36)
            .chain(585..height)
            .filter(|&r| row_has_curve(r))
            .collect();
        assert!(outside.is_empty(), "curve colour in rows {outside:?}");
    }

    #[test]
    fn unwritable_output_directory_error_names_it() {
        let dir = tempfile::tempdir().unwrap();
        let blocker = dir.path().join("file");
        std::fs::write(&blocker, "not a directory").unwrap();
        let out = blocker.join("figures");
        let table = synthetic_run(10, 1.0);
        let err = write_figures(&[("run", &table)], &out).unwrap_err();
        assert!(matches!(err, PlotError::OutputDir { .. }));
        assert!(err.to_string().contains("figures"), "{err}");
    }
}
