//! Figure files: the SVG as written, or a PNG rasterised from the same SVG by resvg. Text in the
//! PNG is set in the DejaVu Sans embedded in the binary (no system fonts are read), so a PNG looks
//! the same on every machine and matches the SVG's first-choice font.

use std::path::Path;
use std::sync::{Arc, OnceLock};

use resvg::usvg::fontdb;
use resvg::{tiny_skia, usvg};

/// Pixels per SVG unit in a PNG: twice the SVG's nominal size, sharp on slides and in print.
pub const PNG_SCALE: f32 = 2.0;

/// A figure file could not be written.
#[derive(Debug)]
pub enum PlotError {
    /// Writing the file failed.
    Io {
        path: String,
        source: std::io::Error,
    },
    /// The file name's extension names no figure format.
    Format { path: String },
    /// The SVG could not be rasterised (a defect of the figure code, not of the user's input).
    Render { path: String, detail: String },
}

impl std::fmt::Display for PlotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlotError::Io { path, source } => write!(f, "cannot write plot to '{path}': {source}"),
            PlotError::Format { path } => write!(
                f,
                "invalid plot file name '{path}': expected a file name ending in .svg or .png"
            ),
            PlotError::Render { path, detail } => {
                write!(f, "cannot render plot '{path}' as PNG: {detail}")
            }
        }
    }
}

impl std::error::Error for PlotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            PlotError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// The file formats a figure can be written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FigureFormat {
    Svg,
    Png,
}

impl FigureFormat {
    /// The format named by the extension of `path` (.svg or .png, any case). Check this before a
    /// long computation so that a mistyped name fails at once.
    pub fn from_path(path: &Path) -> Result<FigureFormat, PlotError> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext.eq_ignore_ascii_case("svg") {
            Ok(FigureFormat::Svg)
        } else if ext.eq_ignore_ascii_case("png") {
            Ok(FigureFormat::Png)
        } else {
            Err(PlotError::Format {
                path: path.display().to_string(),
            })
        }
    }
}

/// Write the SVG document `svg` to `path` as SVG or PNG, chosen by the extension.
pub fn write_figure(path: &Path, svg: &str) -> Result<(), PlotError> {
    let name = || path.display().to_string();
    let bytes = match FigureFormat::from_path(path)? {
        FigureFormat::Svg => svg.as_bytes().to_vec(),
        FigureFormat::Png => svg_to_png(svg, PNG_SCALE).map_err(|detail| PlotError::Render {
            path: name(),
            detail,
        })?,
    };
    std::fs::write(path, bytes).map_err(|source| PlotError::Io {
        path: name(),
        source,
    })
}

/// The SVG document rendered at `scale` pixels per SVG unit on its own (white) background,
/// encoded as PNG.
pub fn svg_to_png(svg: &str, scale: f32) -> Result<Vec<u8>, String> {
    let options = usvg::Options {
        fontdb: embedded_fonts(),
        font_family: SANS.to_string(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| e.to_string())?;
    let size = tree.size();
    let (w, h) = (
        (size.width() * scale).ceil() as u32,
        (size.height() * scale).ceil() as u32,
    );
    let mut pixmap = tiny_skia::Pixmap::new(w, h)
        .ok_or_else(|| format!("cannot make a {w} x {h} pixel image"))?;
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().map_err(|e| e.to_string())
}

const SANS: &str = "DejaVu Sans";

/// DejaVu Sans regular and bold, also answering the generic `sans-serif` (and the SVG's fallback
/// names, which are not loaded).
fn embedded_fonts() -> Arc<fontdb::Database> {
    static FONTS: OnceLock<Arc<fontdb::Database>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let mut db = fontdb::Database::new();
            for face in [dejavu::sans::regular(), dejavu::sans::bold()] {
                db.load_font_source(fontdb::Source::Binary(Arc::new(face)));
            }
            db.set_sans_serif_family(SANS);
            Arc::new(db)
        })
        .clone()
}
