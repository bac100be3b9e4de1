//! Rendering a figure to SVG text or PNG bytes and writing it.

use std::io::{self, Write};
use std::path::Path;

use plotters::prelude::*;

use super::draw::draw_figure;
use super::figure::Figure;
use super::stroke::Joins;
use crate::atomic::write_file;

/// An output file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Scalable vector graphics, text kept as text.
    Svg,
    /// 8-bit RGB raster image.
    Png,
}

/// Why a figure file could not be produced.
#[derive(Debug)]
pub enum OutputFailure {
    /// The drawing library failed.
    Draw(String),
    /// The file could not be written.
    Write(io::Error),
}

impl Format {
    /// Both formats, in output order.
    pub const ALL: [Format; 2] = [Format::Svg, Format::Png];

    /// File name extension.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
        }
    }

    /// Renders `figure` and writes it to `path`.
    pub fn write(self, figure: &Figure<'_>, path: &Path) -> Result<(), OutputFailure> {
        match self {
            Format::Svg => {
                let text = render_svg(figure).map_err(OutputFailure::Draw)?;
                write_file(path, |w| w.write_all(text.as_bytes()))
            }
            Format::Png => {
                let rgb = render_rgb(figure).map_err(OutputFailure::Draw)?;
                write_png(path, figure.size(), &rgb)
            }
        }
        .map_err(OutputFailure::Write)
    }
}

fn render_svg(figure: &Figure<'_>) -> Result<String, String> {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, figure.size()).into_drawing_area();
        draw_figure(&root, figure, Joins::Joined).map_err(|e| e.to_string())?;
    }
    Ok(text)
}

fn render_rgb(figure: &Figure<'_>) -> Result<Vec<u8>, String> {
    let (width, height) = figure.size();
    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    {
        // The buffer has exactly width × height RGB pixels, as the backend requires.
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        draw_figure(&root, figure, Joins::Separate).map_err(|e| e.to_string())?;
    }
    Ok(rgb)
}

/// Write an RGB image of `size` pixels as a PNG file.
pub fn write_png(path: &Path, size: (u32, u32), rgb: &[u8]) -> io::Result<()> {
    write_file(path, |w| encode_png(w, size, rgb))
}

fn encode_png<W: Write>(writer: W, (width, height): (u32, u32), rgb: &[u8]) -> io::Result<()> {
    let mut encoder = png::Encoder::new(writer, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    // Plots are mostly flat colour: per-row filter choice and default deflate keep them small.
    encoder.set_compression(png::Compression::Default);
    encoder.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    let mut png_writer = encoder.write_header().map_err(io::Error::other)?;
    png_writer.write_image_data(rgb).map_err(io::Error::other)?;
    png_writer.finish().map_err(io::Error::other)
}
