//! Report-quality plots: SVG written by hand (figures with linear or log10 axes, nice ticks,
//! grid, legend, line/marker series, colour-coded scatter with a colour bar (Campbell diagrams
//! coloured by log decrement, unstable values in red), reference lines, annotations, heat maps and
//! waterfalls (run-up spectra), mode-shape plots over the shaft outline), and PNG rasterised from
//! that SVG (`write_figure` picks the format by the file name).
//!
//! Presentation only: nothing here computes physics.

mod colour;
mod figure;
mod mode_shape;
mod output;
mod panels;
mod svg;
#[cfg(test)]
mod tests;
mod ticks;
#[cfg(test)]
mod xml_check;

pub use colour::{ColourMap, ColourNorm, ColourScale};
pub use figure::{
    Anchor, Annotation, Axis, ColourBar, ColourScatter, Dash, Figure, HeatMap, LegendPosition,
    LineSeries, Marker, Orientation, RefLine, Scale, Shape, Waterfall,
};
pub use mode_shape::{LengthUnit, ModeShape, ModeShapePlot, RotorOutline, SectionOutline};
pub use output::{svg_to_png, write_figure, FigureFormat, PlotError, PNG_SCALE};
pub use panels::panels_svg;
pub use svg::{escape, palette, Colour, PALETTE};
pub use ticks::{format_linear, log_ticks, loose_linear, nice_step, LinearTicks, LogTicks};
