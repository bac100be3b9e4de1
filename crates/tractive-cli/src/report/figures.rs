//! The figure files of a result (`plots/*.svg`, `plots/*.png`) embedded in the page as data
//! URIs, so that the page needs no other file.

use super::base64;
use super::page::escape;
use crate::error::CliError;
use std::collections::BTreeMap;
use std::io;
use std::path::{Path, PathBuf};

/// Image types by file extension, preferred first: SVG (sharp at any size), then PNG.
const KINDS: [(&str, &str); 2] = [("svg", "image/svg+xml"), ("png", "image/png")];

/// One figure: the file it comes from and its contents.
pub struct Figure {
    /// The file's name without its extension, e.g. `fig06_main_current`.
    pub stem: String,
    /// The file's name.
    file: String,
    /// The image's media type.
    media_type: &'static str,
    /// The file's contents.
    bytes: Vec<u8>,
}

/// Bad input naming `path`: it cannot be read.
fn unreadable(path: &Path, e: &io::Error) -> CliError {
    CliError::Input(format!("{}: cannot read: {e}", path.display()))
}

/// The figures in the directory `plots` (none when there is no such directory), one per file
/// stem in the order of the stems: its SVG file, or its PNG file when it has no SVG.
pub fn gather(plots: &Path) -> Result<Vec<Figure>, CliError> {
    let entries = match std::fs::read_dir(plots) {
        Ok(entries) => entries,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(unreadable(plots, &e)),
    };
    let mut chosen: BTreeMap<String, (usize, PathBuf)> = BTreeMap::new();
    for entry in entries {
        let path = entry.map_err(|e| unreadable(plots, &e))?.path();
        let (Some(stem), Some(extension)) = (
            path.file_stem().and_then(|s| s.to_str()),
            path.extension().and_then(|s| s.to_str()),
        ) else {
            continue;
        };
        let Some(rank) = KINDS.iter().position(|(ext, _)| *ext == extension) else {
            continue;
        };
        if chosen.get(stem).is_none_or(|(best, _)| rank < *best) {
            chosen.insert(stem.to_string(), (rank, path));
        }
    }
    chosen
        .into_iter()
        .map(|(stem, (rank, path))| {
            Ok(Figure {
                file: format!("{stem}.{}", KINDS[rank].0),
                stem,
                media_type: KINDS[rank].1,
                bytes: std::fs::read(&path).map_err(|e| unreadable(&path, &e))?,
            })
        })
        .collect()
}

/// The section body of `figures`, each captioned by `caption(stem)` (plain text) and its file
/// name; a sentence saying so when there are none.
pub fn section(figures: &[Figure], caption: impl Fn(&str) -> String) -> String {
    if figures.is_empty() {
        return "<p>No figures: the directory has no <code>plots/</code> files.</p>\n".into();
    }
    let mut html = String::new();
    for figure in figures {
        let caption = escape(&caption(&figure.stem));
        html.push_str(&format!(
            "<figure id=\"figure-{}\">\n<img src=\"data:{};base64,{}\" alt=\"{caption}\">\n\
             <figcaption>{caption} <small>(<code>plots/{}</code>)</small></figcaption>\n\
             </figure>\n",
            escape(&figure.stem),
            figure.media_type,
            base64::encode(&figure.bytes),
            escape(&figure.file)
        ));
    }
    html
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_figure_per_stem_svg_before_png_other_files_left_out() {
        let dir = tempfile::tempdir().unwrap();
        for (name, text) in [
            ("b.png", "PNG-b"),
            ("b.svg", "<svg/>"),
            ("a.png", "PNG-a"),
            ("notes.txt", "no figure"),
        ] {
            std::fs::write(dir.path().join(name), text).unwrap();
        }
        let figures = gather(dir.path()).unwrap();
        let files: Vec<&str> = figures.iter().map(|f| f.file.as_str()).collect();
        assert_eq!(files, ["a.png", "b.svg"]);
        let html = section(&figures, |stem| format!("Figure <{stem}>"));
        assert_eq!(html.matches("<img ").count(), 2);
        assert!(html.contains("src=\"data:image/png;base64,UE5HLWE=\""));
        assert!(html.contains("src=\"data:image/svg+xml;base64,PHN2Zy8+\""));
        assert!(html.contains("<figcaption>Figure &lt;b&gt; <small>(<code>plots/b.svg</code>)"));
    }

    #[test]
    fn no_plots_directory_means_no_figures() {
        let dir = tempfile::tempdir().unwrap();
        let figures = gather(&dir.path().join("plots")).unwrap();
        assert!(figures.is_empty());
        assert!(section(&figures, str::to_string).contains("No figures"));
    }
}
