#pragma once
/// \file svg_plot.hpp
/// Small, dependency-free plots written as standalone SVG 1.1 files: line and
/// scatter plots (optional log axes, y error bars, legend), reference lines,
/// bar charts (Pareto charts of effects) and filled contour plots of a grid
/// z(x, y) with labelled levels and optional overlaid points.
///
/// A Figure is plain data; render_svg() turns it into text and write_svg()
/// writes that text atomically (io::write_file_atomic), so a reader never sees
/// a half-written plot. Invalid input throws PlotError naming the figure and
/// the series, e.g. `plot 'Pareto': series 'F': x has 5 values but y has 4`.
///
/// Rules:
///   - NaN or infinite points are skipped: a line is broken there, markers and
///     error bars are left out. They never make the plot fail.
///   - On a log axis every finite value (data, error-bar ends excepted, ref
///     lines, explicit limits) must be > 0, else PlotError. Error bars whose
///     lower end is <= 0 are clipped at the axis minimum.
///   - Axis limits default to the data range plus 5 % padding (contours: the
///     grid extent; bar charts: the value axis always includes 0 on a linear
///     axis). Ticks are "nice" numbers: 1, 2, 2.5 or 5 times a power of ten
///     (linear) or decades, with 2 and 5 added when there are few (log).
///   - Colours are any CSS colour; empty means the next colour of the
///     Tableau-10 palette. Contour bands use a viridis ramp.
///
/// Elements (stable, so tests and scripts can count them):
///   series line      -> one `<path class="series" ...>` (subpaths split at NaN)
///   series markers   -> one `<circle class="marker" ...>` per finite point
///   y error bar      -> one `<path class="errorbar" ...>` per finite point
///   reference line   -> one `<line class="refline" ...>`
///   bar              -> one `<rect class="bar" ...>`
///   contour band     -> one `<path class="band" ...>` per non-empty band
///   contour level    -> one `<path class="level" ...>` per level that crosses
///                       the grid, plus one `<text class="level-label">`
///   legend entry     -> one `<g class="legend-entry">` per labelled series/ref line
///
/// Example:
/// \code
///   dem::plot::Figure f;
///   f.title = "Predicted vs actual";
///   f.x_axis.label = "actual F (N)";  f.y_axis.label = "predicted F (N)";
///   f.series.push_back({"runs", x, y});            // default style: markers
///   f.series.back().style = dem::plot::Style::markers;
///   f.ref_lines.push_back(dem::plot::RefLine::horizontal(4.67, "target"));
///   dem::plot::write_svg("pred_vs_actual.svg", f);
/// \endcode

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem::plot {

/// Thrown for invalid figure data; the message names the figure and item.
class PlotError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

enum class Style { line, markers, line_markers };

/// One data series of an x-y plot.
struct Series {
    std::string label;          ///< legend text; empty: not in the legend
    std::vector<double> x, y;   ///< same length
    Style style = Style::line;
    std::vector<double> y_err;  ///< empty, or one symmetric half-width per point
    std::string colour;         ///< CSS colour; empty: palette
    double line_width = 1.5;    ///< px
    double marker_radius = 3.5; ///< px
    bool dashed = false;
};

/// A horizontal (y = value) or vertical (x = value) reference line across the
/// plot area, e.g. a target value, a t critical value or y = 0.
struct RefLine {
    enum class Orientation { horizontal, vertical };
    Orientation orientation = Orientation::horizontal;
    double value = 0;
    std::string label;          ///< legend text; empty: not in the legend
    std::string colour = "#444444";
    bool dashed = true;

    static RefLine horizontal(double y, std::string label = {}, std::string colour = "#444444");
    static RefLine vertical(double x, std::string label = {}, std::string colour = "#444444");
};

/// One bar of a bar chart (categorical axis).
struct Bar {
    std::string label;  ///< category name shown on the categorical axis
    double value = 0;
    std::string colour; ///< empty: first palette colour
};

/// A filled contour plot of z on a rectilinear grid: z(x[i], y[j]) is
/// z[j * x.size() + i]. NaN values leave their cells blank.
struct Contour {
    std::vector<double> x, y, z;
    /// Contour levels, strictly increasing; empty: about `n_levels` nice levels.
    std::vector<double> levels;
    int n_levels = 10;
    bool label_levels = true;    ///< numbers on the level lines
    bool colour_bar = true;      ///< bands with their bounds at the right
    std::string z_label;         ///< title of the colour bar
};

struct Axis {
    std::string label;
    bool log = false;
    std::optional<double> min, max;  ///< fixed limits; unset: from the data
};

/// A figure: either an x-y plot (series, optional contour underneath) or a
/// bar chart (bars; series must then be empty). Reference lines may go on
/// either, but on a bar chart only along the value axis.
struct Figure {
    std::string title;
    Axis x_axis, y_axis;
    std::vector<Series> series;
    std::vector<RefLine> ref_lines;
    std::optional<Contour> contour;
    std::vector<Bar> bars;
    /// Bar chart orientation: false = vertical bars (categories along x, the
    /// value on y); true = horizontal bars (categories down y, value on x).
    bool horizontal_bars = false;
    bool legend = true;
    double width = 640, height = 440;  ///< px
};

/// The SVG text of a figure. Throws PlotError on invalid data.
std::string render_svg(const Figure& fig);

/// Renders and writes atomically (parent folders are created). Throws
/// PlotError on invalid data, io::IoError if the file cannot be written.
void write_svg(const std::filesystem::path& path, const Figure& fig);

/// Nice ticks covering [lo, hi]: about `target` values k*step with step 1, 2,
/// 2.5 or 5 times a power of ten, all inside [lo, hi] (to 1e-9 of the step).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// Log-axis ticks inside [lo, hi] (lo > 0): the decades, plus 2 and 5 times
/// them when fewer than three decades fall inside.
std::vector<double> log_ticks(double lo, double hi);

/// A compact tick label: `v` rounded to the precision of `step`; scientific
/// form (`2.5e11`, `1e-5`) for very large or small magnitudes.
std::string format_tick(double v, double step);

}  // namespace dem::plot
