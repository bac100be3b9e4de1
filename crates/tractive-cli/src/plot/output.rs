//! Rendering a drawing (a figure or a study plot) to SVG text or PNG bytes and writing it.

use std::io::{self, Write};
use std::path::Path;

use plotters::coord::Shift;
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

/// Something that draws itself on any plotters backend, in the manner fit for each format.
pub trait Drawing {
    /// Size of the rendered drawing in pixels.
    fn size(&self) -> (u32, u32);

    /// Draws onto `root`, which is to be written as `format`.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        format: Format,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>;
}

impl Drawing for Figure<'_> {
    /// Size of the rendered figure in pixels.
    fn size(&self) -> (u32, u32) {
        Figure::size(self)
    }

    /// Draws the figure, its curves joined in SVG and in separate pieces in PNG.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        format: Format,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let joins = match format {
            Format::Svg => Joins::Joined,
            Format::Png => Joins::Separate,
        };
        draw_figure(root, self, joins)
    }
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

    /// Renders `drawing` and writes it to `path`.
    pub fn write<D: Drawing>(self, drawing: &D, path: &Path) -> Result<(), OutputFailure> {
        match self {
            Format::Svg => {
                let text = render_svg(drawing).map_err(OutputFailure::Draw)?;
                write_file(path, |w| w.write_all(text.as_bytes()))
            }
            Format::Png => {
                let rgb = render_rgb(drawing).map_err(OutputFailure::Draw)?;
                write_png(path, drawing.size(), &rgb)
            }
        }
        .map_err(OutputFailure::Write)
    }
}

fn render_svg<D: Drawing>(drawing: &D) -> Result<String, String> {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, drawing.size()).into_drawing_area();
        drawing
            .draw(&root, Format::Svg)
            .map_err(|e| e.to_string())?;
    }
    Ok(text)
}

fn render_rgb<D: Drawing>(drawing: &D) -> Result<Vec<u8>, String> {
    let (width, height) = drawing.size();
    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    {
        // The buffer has exactly width × height RGB pixels, as the backend requires.
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        drawing
            .draw(&root, Format::Png)
            .map_err(|e| e.to_string())?;
    }
    Ok(rgb)
}

/// Write an RGB image of `size` pixels as a PNG file.
fn write_png(path: &Path, size: (u32, u32), rgb: &[u8]) -> io::Result<()> {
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
