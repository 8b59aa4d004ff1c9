#include "dem/io/svg_plot.hpp"

#include "dem/io/atomic_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace dem::plot {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double char_w = 6.6;  // px per character at 11 px sans-serif (estimate for layout)

const std::array<const char*, 10> palette = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                             "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string px(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

std::string esc(const std::string& s)
{
    std::string o;
    o.reserve(s.size());
    for (char c : s) {
        switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        default: o += c;
        }
    }
    return o;
}

// Viridis, 9 stops, linearly interpolated.
std::string viridis(double t)
{
    static const double c[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},   {44, 113, 142}, {33, 144, 141},
                                   {39, 173, 129}, {92, 200, 99},  {170, 220, 50},  {253, 231, 37}};
    t = std::clamp(t, 0.0, 1.0) * 8.0;
    const int i = std::min(7, static_cast<int>(t));
    const double f = t - i;
    char b[16];
    std::snprintf(b, sizeof b, "#%02x%02x%02x", static_cast<int>(std::lround(c[i][0] + f * (c[i + 1][0] - c[i][0]))),
                  static_cast<int>(std::lround(c[i][1] + f * (c[i + 1][1] - c[i][1]))),
                  static_cast<int>(std::lround(c[i][2] + f * (c[i + 1][2] - c[i][2]))));
    return b;
}

struct Scale {
    double lo = 0, hi = 1;
    bool log = false;
    double p0 = 0, p1 = 1;  // pixel of lo and of hi
    double t(double v) const
    {
        return log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
    }
    double operator()(double v) const { return p0 + t(v) * (p1 - p0); }
};

struct Range {
    double lo = inf, hi = -inf;
    void add(double v)
    {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    bool empty() const { return lo > hi; }
};

class Checker {
public:
    explicit Checker(const Figure& f) : name_("plot '" + f.title + "'") {}
    [[noreturn]] void fail(const std::string& what) const { throw PlotError(name_ + ": " + what); }

private:
    std::string name_;
};

std::string series_name(const Series& s, std::size_t i)
{
    return "series " + std::to_string(i) + (s.label.empty() ? "" : " '" + s.label + "'");
}

void check_log(const Checker& ck, bool log, double v, const std::string& what)
{
    if (log && std::isfinite(v) && v <= 0) {
        std::ostringstream m;
        m << what << " = " << v << ", which a log axis cannot show (values must be > 0)";
        ck.fail(m.str());
    }
}

// Final limits: data range with 5 % padding, or the user's fixed limits.
void finish_range(const Checker& ck, const Axis& ax, Range r, bool pad, const char* name, double& lo, double& hi)
{
    if (r.empty()) {
        r.lo = ax.log ? 1 : 0;
        r.hi = ax.log ? 10 : 1;
    }
    if (r.lo == r.hi) {
        if (ax.log) {
            r.lo /= 2;
            r.hi *= 2;
        } else {
            const double d = r.lo == 0 ? 1 : 0.1 * std::abs(r.lo);
            r.lo -= d;
            r.hi += d;
        }
    }
    lo = r.lo;
    hi = r.hi;
    if (pad) {
        if (ax.log) {
            const double d = 0.05 * (std::log10(hi) - std::log10(lo));
            lo = std::pow(10.0, std::log10(lo) - d);
            hi = std::pow(10.0, std::log10(hi) + d);
        } else {
            const double d = 0.05 * (hi - lo);
            lo -= d;
            hi += d;
        }
    }
    if (ax.min) lo = *ax.min;
    if (ax.max) hi = *ax.max;
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
        ck.fail(std::string(name) + " axis limits must be finite with min < max");
    if (ax.log && lo <= 0) ck.fail(std::string(name) + " axis is logarithmic but its minimum is <= 0");
}

struct Ticks {
    std::vector<double> at;
    std::vector<std::string> label;
};

Ticks make_ticks(const Scale& s, int target)
{
    Ticks t;
    if (s.log) {
        t.at = log_ticks(s.lo, s.hi);
        if (t.at.size() < 2) t.at = nice_ticks(s.lo, s.hi, target);
        for (double v : t.at) t.label.push_back(format_tick(v, std::abs(v) / 10));
    } else {
        t.at = nice_ticks(s.lo, s.hi, target);
        const double step = t.at.size() > 1 ? t.at[1] - t.at[0] : std::abs(s.hi - s.lo);
        for (double v : t.at) t.label.push_back(format_tick(v, step));
    }
    return t;
}

std::size_t max_len(const std::vector<std::string>& v)
{
    std::size_t n = 0;
    for (const auto& s : v) n = std::max(n, s.size());
    return n;
}

// A polygon vertex in pixels with its z value (for band clipping).
struct PV {
    double x, y, z;
};

// Keeps the part of `poly` where sign*(z - level) >= 0 (Sutherland-Hodgman).
std::vector<PV> clip(const std::vector<PV>& poly, double level, double sign)
{
    std::vector<PV> out;
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const PV& a = poly[i];
        const PV& b = poly[(i + 1) % n];
        const double da = sign * (a.z - level), db = sign * (b.z - level);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) {
            const double f = da / (da - db);
            out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), level});
        }
    }
    return out;
}

void append_poly(std::string& d, const std::vector<PV>& p)
{
    if (p.size() < 3) return;
    d += "M" + px(p[0].x) + " " + px(p[0].y);
    for (std::size_t i = 1; i < p.size(); ++i) d += "L" + px(p[i].x) + " " + px(p[i].y);
    d += "Z";
}

struct LegendEntry {
    std::string label, colour;
    bool line, marker, dashed;
};

}  // namespace

RefLine RefLine::horizontal(double y, std::string label, std::string colour)
{
    RefLine r;
    r.orientation = Orientation::horizontal;
    r.value = y;
    r.label = std::move(label);
    r.colour = std::move(colour);
    return r;
}

RefLine RefLine::vertical(double x, std::string label, std::string colour)
{
    RefLine r = horizontal(x, std::move(label), std::move(colour));
    r.orientation = Orientation::vertical;
    return r;
}

std::vector<double> nice_ticks(double lo, double hi, int target)
{
    std::vector<double> t;
    if (!std::isfinite(lo) || !std::isfinite(hi)) return t;
    if (lo > hi) std::swap(lo, hi);
    if (lo == hi) return {lo};
    target = std::max(2, target);
    const double raw = (hi - lo) / (target - 1);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    // The nice step nearest to the raw one (in ratio).
    double step = mag, best = inf;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        const double r = std::abs(std::log(m * mag / raw));
        if (r < best - 1e-12) {
            best = r;
            step = m * mag;
        }
    }
    const double eps = 1e-9 * step;
    for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) {
        double v = k * step;
        if (std::abs(v) < eps) v = 0;
        t.push_back(v);
    }
    return t;
}

std::vector<double> log_ticks(double lo, double hi)
{
    std::vector<double> t;
    if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi)) return t;
    const int k0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    const int k1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    const auto inside = [&](double v) { return v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9); };
    for (int k = k0; k <= k1; ++k)
        if (inside(std::pow(10.0, k))) t.push_back(std::pow(10.0, k));
    if (t.size() < 3) {
        t.clear();
        for (int k = k0; k <= k1; ++k)
            for (double m : {1.0, 2.0, 5.0})
                if (inside(m * std::pow(10.0, k))) t.push_back(m * std::pow(10.0, k));
    }
    return t;
}

std::string format_tick(double v, double step)
{
    step = std::abs(step);
    if (!std::isfinite(v)) return v != v ? "nan" : (v > 0 ? "inf" : "-inf");
    if (!(step > 0)) step = std::abs(v) > 0 ? std::abs(v) * 1e-6 : 1;
    if (std::abs(v) < 1e-6 * step) return "0";
    const double a = std::abs(v);
    const bool sci = a >= 1e5 || a < 1e-3;
    char b[64];
    for (int p = 0; p <= 15; ++p) {
        std::snprintf(b, sizeof b, sci ? "%.*e" : "%.*f", p, v);
        if (std::abs(std::strtod(b, nullptr) - v) <= 1e-6 * step) break;
    }
    std::string s = b;
    if (sci) {
        const auto e = s.find('e');
        std::string mant = s.substr(0, e), ex = s.substr(e + 1);
        bool neg = ex[0] == '-';
        ex = ex.substr(1);
        while (ex.size() > 1 && ex[0] == '0') ex.erase(0, 1);
        s = mant + "e" + (neg ? "-" : "") + ex;
    }
    return s;
}

std::string render_svg(const Figure& fig)
{
    const Checker ck(fig);
    const bool bar_chart = !fig.bars.empty();
    if (bar_chart && !fig.series.empty()) ck.fail("a bar chart cannot also have series");
    if (bar_chart && fig.contour) ck.fail("a bar chart cannot also have a contour");
    if (!(fig.width >= 100 && fig.height >= 100)) ck.fail("width and height must be at least 100 px");

    // ---- validate data and collect ranges -------------------------------
    Range rx, ry;
    for (std::size_t i = 0; i < fig.series.size(); ++i) {
        const Series& s = fig.series[i];
        const std::string nm = series_name(s, i);
        if (s.x.size() != s.y.size())
            ck.fail(nm + ": x has " + std::to_string(s.x.size()) + " values but y has " + std::to_string(s.y.size()));
        if (!s.y_err.empty() && s.y_err.size() != s.y.size())
            ck.fail(nm + ": y_err has " + std::to_string(s.y_err.size()) + " values but y has " +
                    std::to_string(s.y.size()));
        for (std::size_t k = 0; k < s.x.size(); ++k) {
            if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
            check_log(ck, fig.x_axis.log, s.x[k], nm + ": x[" + std::to_string(k) + "]");
            check_log(ck, fig.y_axis.log, s.y[k], nm + ": y[" + std::to_string(k) + "]");
            rx.add(s.x[k]);
            ry.add(s.y[k]);
            if (!s.y_err.empty() && std::isfinite(s.y_err[k])) {
                if (s.y_err[k] < 0) ck.fail(nm + ": y_err[" + std::to_string(k) + "] is negative");
                ry.add(s.y[k] + s.y_err[k]);
                if (!fig.y_axis.log || s.y[k] - s.y_err[k] > 0) ry.add(s.y[k] - s.y_err[k]);
            }
        }
    }
    // Contour grid.
    std::vector<double> levels;
    double zmin = inf, zmax = -inf;
    if (fig.contour) {
        const Contour& c = *fig.contour;
        if (c.x.size() < 2 || c.y.size() < 2) ck.fail("contour: x and y need at least 2 grid values each");
        if (c.z.size() != c.x.size() * c.y.size())
            ck.fail("contour: z has " + std::to_string(c.z.size()) + " values but the grid is " +
                    std::to_string(c.x.size()) + " x " + std::to_string(c.y.size()));
        for (const auto* g : {&c.x, &c.y}) {
            const char* nm = g == &c.x ? "x" : "y";
            for (std::size_t k = 0; k < g->size(); ++k) {
                if (!std::isfinite((*g)[k])) ck.fail(std::string("contour: grid ") + nm + " has a non-finite value");
                if (k && !((*g)[k] > (*g)[k - 1]))
                    ck.fail(std::string("contour: grid ") + nm + " must be strictly increasing");
            }
            check_log(ck, g == &c.x ? fig.x_axis.log : fig.y_axis.log, g->front(), std::string("contour: ") + nm + "[0]");
        }
        rx.add(c.x.front());
        rx.add(c.x.back());
        ry.add(c.y.front());
        ry.add(c.y.back());
        for (double z : c.z)
            if (std::isfinite(z)) {
                zmin = std::min(zmin, z);
                zmax = std::max(zmax, z);
            }
        if (zmin > zmax) ck.fail("contour: z has no finite value");
        if (!c.levels.empty()) {
            for (std::size_t k = 0; k < c.levels.size(); ++k) {
                if (!std::isfinite(c.levels[k])) ck.fail("contour: levels must be finite");
                if (k && !(c.levels[k] > c.levels[k - 1])) ck.fail("contour: levels must be strictly increasing");
            }
            levels = c.levels;
        } else if (zmax > zmin) {
            for (double l : nice_ticks(zmin, zmax, std::max(2, c.n_levels)))
                if (l > zmin && l < zmax) levels.push_back(l);
        }
    }
    // Bars: the value axis.
    const bool value_on_x = bar_chart && fig.horizontal_bars;
    const Axis& vax = value_on_x ? fig.x_axis : fig.y_axis;
    if (bar_chart) {
        Range& rv = value_on_x ? rx : ry;
        for (std::size_t i = 0; i < fig.bars.size(); ++i) {
            check_log(ck, vax.log, fig.bars[i].value, "bar '" + fig.bars[i].label + "'");
            rv.add(fig.bars[i].value);
        }
        if (!vax.log) rv.add(0.0);
    }
    for (const RefLine& r : fig.ref_lines) {
        const bool horiz = r.orientation == RefLine::Orientation::horizontal;
        if (bar_chart && horiz == value_on_x)
            ck.fail("reference line '" + r.label + "' lies along the categorical axis of the bar chart");
        if (!std::isfinite(r.value)) ck.fail("reference line '" + r.label + "' has a non-finite value");
        check_log(ck, horiz ? fig.y_axis.log : fig.x_axis.log, r.value, "reference line '" + r.label + "'");
        (horiz ? ry : rx).add(r.value);
    }

    // ---- limits and ticks -------------------------------------------------
    Scale sx, sy;
    sx.log = fig.x_axis.log;
    sy.log = fig.y_axis.log;
    const bool have_contour = fig.contour.has_value();
    if (bar_chart) {
        // Categorical axis: slots 0..n in data units.
        Scale& sc = value_on_x ? sy : sx;
        Scale& sv = value_on_x ? sx : sy;
        if ((value_on_x ? fig.y_axis : fig.x_axis).log) ck.fail("the categorical axis of a bar chart cannot be log");
        sc.lo = 0;
        sc.hi = static_cast<double>(fig.bars.size());
        Range rv = value_on_x ? rx : ry;
        finish_range(ck, vax, rv, true, value_on_x ? "x" : "y", sv.lo, sv.hi);
        if (!vax.log && rv.lo >= 0 && !vax.min) sv.lo = 0;
        if (!vax.log && rv.hi <= 0 && !vax.max) sv.hi = 0;
    } else {
        finish_range(ck, fig.x_axis, rx, !have_contour, "x", sx.lo, sx.hi);
        finish_range(ck, fig.y_axis, ry, !have_contour, "y", sy.lo, sy.hi);
    }
    Ticks tx, ty;
    std::vector<std::string> cat_labels;
    for (const Bar& b : fig.bars) cat_labels.push_back(b.label);
    if (!bar_chart || !value_on_x) {
        if (!bar_chart) tx = make_ticks(sx, 7);
    }
    if (!bar_chart) ty = make_ticks(sy, 6);
    if (bar_chart) (value_on_x ? tx : ty) = make_ticks(value_on_x ? sx : sy, value_on_x ? 7 : 6);

    // ---- layout ------------------------------------------------------------
    const double W = fig.width, H = fig.height;
    const double top = fig.title.empty() ? 16 : 38;
    double left = 0, bottom = 0, right = 18;
    const bool rotate_cats = bar_chart && !value_on_x &&
                             max_len(cat_labels) * char_w > 0.95 * (W - 140) / std::max<std::size_t>(1, fig.bars.size());
    if (bar_chart && value_on_x)
        left = 16 + max_len(cat_labels) * char_w + (fig.y_axis.label.empty() ? 0 : 18);
    else
        left = 14 + max_len(ty.label) * char_w + (fig.y_axis.label.empty() ? 0 : 20);
    left = std::max(left, 44.0);
    if (rotate_cats)
        bottom = 22 + std::min(160.0, max_len(cat_labels) * char_w * 0.72) + (fig.x_axis.label.empty() ? 0 : 18);
    else
        bottom = 30 + (fig.x_axis.label.empty() ? 0 : 18);
    const bool colour_bar = have_contour && fig.contour->colour_bar;
    if (colour_bar) {
        std::vector<std::string> ll;
        const double st = levels.size() > 1 ? levels[1] - levels[0] : std::abs(zmax - zmin);
        for (double l : levels) ll.push_back(format_tick(l, st));
        for (double v : {zmin, zmax}) {
            char b[32];
            std::snprintf(b, sizeof b, "%.4g", v);
            ll.push_back(b);
        }
        right += 32 + max_len(ll) * char_w + (fig.contour->z_label.empty() ? 0 : 16);
    }
    const double X0 = left, X1 = W - right, Y0 = H - bottom, Y1 = top;  // Y0 bottom pixel
    if (X1 - X0 < 40 || Y0 - Y1 < 40) ck.fail("the figure is too small for its labels");
    sx.p0 = X0;
    sx.p1 = X1;
    sy.p0 = Y0;
    sy.p1 = Y1;

    std::ostringstream o;
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << px(W) << "\" height=\"" << px(H)
      << "\" viewBox=\"0 0 " << px(W) << " " << px(H) << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"11\">\n";
    if (!fig.title.empty()) o << "<title>" << esc(fig.title) << "</title>\n";
    o << "<defs><clipPath id=\"plot-area\"><rect x=\"" << px(X0) << "\" y=\"" << px(Y1) << "\" width=\"" << px(X1 - X0)
      << "\" height=\"" << px(Y0 - Y1) << "\"/></clipPath></defs>\n";
    o << "<rect x=\"0\" y=\"0\" width=\"" << px(W) << "\" height=\"" << px(H) << "\" fill=\"white\"/>\n";

    // ---- grid --------------------------------------------------------------
    if (!have_contour) {
        o << "<g class=\"grid\" stroke=\"#e6e6e6\" stroke-width=\"1\">\n";
        if (!(bar_chart && !value_on_x))
            for (double v : tx.at) o << "<line x1=\"" << px(sx(v)) << "\" y1=\"" << px(Y0) << "\" x2=\"" << px(sx(v)) << "\" y2=\"" << px(Y1) << "\"/>\n";
        if (!(bar_chart && value_on_x))
            for (double v : ty.at) o << "<line x1=\"" << px(X0) << "\" y1=\"" << px(sy(v)) << "\" x2=\"" << px(X1) << "\" y2=\"" << px(sy(v)) << "\"/>\n";
        o << "</g>\n";
    }

    o << "<g clip-path=\"url(#plot-area)\">\n";
    // ---- contour bands and level lines --------------------------------------
    std::vector<std::string> band_colour;
    if (have_contour) {
        const Contour& c = *fig.contour;
        const std::size_t nx = c.x.size(), ny = c.y.size(), nb = levels.size() + 1;
        for (std::size_t k = 0; k < nb; ++k) band_colour.push_back(viridis(nb > 1 ? double(k) / double(nb - 1) : 0.5));
        std::vector<std::string> band_d(nb), level_d(levels.size());
        std::vector<std::vector<std::pair<double, double>>> mids(levels.size());
        const auto band_of = [&](double z) {
            return static_cast<std::size_t>(std::upper_bound(levels.begin(), levels.end(), z) - levels.begin());
        };
        for (std::size_t j = 0; j + 1 < ny; ++j)
            for (std::size_t i = 0; i + 1 < nx; ++i) {
                const double z00 = c.z[j * nx + i], z10 = c.z[j * nx + i + 1], z01 = c.z[(j + 1) * nx + i],
                             z11 = c.z[(j + 1) * nx + i + 1];
                if (!std::isfinite(z00) || !std::isfinite(z10) || !std::isfinite(z01) || !std::isfinite(z11)) continue;
                const PV p00{sx(c.x[i]), sy(c.y[j]), z00}, p10{sx(c.x[i + 1]), sy(c.y[j]), z10},
                    p01{sx(c.x[i]), sy(c.y[j + 1]), z01}, p11{sx(c.x[i + 1]), sy(c.y[j + 1]), z11};
                const std::size_t b0 = band_of(z00);
                if (band_of(z10) == b0 && band_of(z01) == b0 && band_of(z11) == b0) {
                    append_poly(band_d[b0], {p00, p10, p11, p01});
                    continue;
                }
                for (const auto& tri : {std::vector<PV>{p00, p10, p11}, std::vector<PV>{p00, p11, p01}}) {
                    std::size_t bl = nb, bh = 0;
                    for (const PV& v : tri) {
                        bl = std::min(bl, band_of(v.z));
                        bh = std::max(bh, band_of(v.z));
                    }
                    for (std::size_t k = bl; k <= bh; ++k) {
                        std::vector<PV> poly = tri;
                        if (k > 0) poly = clip(poly, levels[k - 1], +1);
                        if (k + 1 < nb && poly.size() >= 3) poly = clip(poly, levels[k], -1);
                        append_poly(band_d[k], poly);
                    }
                    for (std::size_t l = bl; l < bh; ++l) {  // levels[l] separates bands l and l+1
                        std::vector<std::pair<double, double>> pts;
                        for (int e = 0; e < 3; ++e) {
                            const PV& a = tri[e];
                            const PV& b = tri[(e + 1) % 3];
                            if ((a.z >= levels[l]) != (b.z >= levels[l])) {
                                const double f = (levels[l] - a.z) / (b.z - a.z);
                                pts.emplace_back(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y));
                            }
                        }
                        if (pts.size() == 2) {
                            level_d[l] += "M" + px(pts[0].first) + " " + px(pts[0].second) + "L" + px(pts[1].first) +
                                          " " + px(pts[1].second);
                            mids[l].emplace_back(0.5 * (pts[0].first + pts[1].first),
                                                 0.5 * (pts[0].second + pts[1].second));
                        }
                    }
                }
            }
        for (std::size_t k = 0; k < nb; ++k)
            if (!band_d[k].empty())
                o << "<path class=\"band\" fill=\"" << band_colour[k] << "\" stroke=\"" << band_colour[k]
                  << "\" stroke-width=\"0.6\" d=\"" << band_d[k] << "\"/>\n";
        const double st = levels.size() > 1 ? levels[1] - levels[0] : std::abs(zmax - zmin);
        std::vector<std::pair<double, double>> placed;
        std::ostringstream labels;
        for (std::size_t l = 0; l < levels.size(); ++l) {
            if (level_d[l].empty()) continue;
            o << "<path class=\"level\" fill=\"none\" stroke=\"#222222\" stroke-width=\"0.8\" d=\"" << level_d[l]
              << "\"/>\n";
            if (!c.label_levels) continue;
            double best = -1;
            std::pair<double, double> at{0, 0};
            for (const auto& m : mids[l]) {
                double s = std::min({m.first - X0, X1 - m.first, Y0 - m.second, m.second - Y1});
                for (const auto& q : placed) s = std::min(s, std::hypot(m.first - q.first, m.second - q.second));
                if (s > best) {
                    best = s;
                    at = m;
                }
            }
            placed.push_back(at);
            labels << "<text class=\"level-label\" x=\"" << px(at.first) << "\" y=\"" << px(at.second + 3.5)
                   << "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#111111\" stroke=\"white\" stroke-width=\"3\" "
                      "paint-order=\"stroke\">"
                   << esc(format_tick(levels[l], st)) << "</text>\n";
        }
        o << labels.str();
    }

    // ---- bars ----------------------------------------------------------------
    if (bar_chart) {
        const Scale& sv = value_on_x ? sx : sy;
        const double base = sv.log ? sv.lo : std::clamp(0.0, sv.lo, sv.hi);
        for (std::size_t i = 0; i < fig.bars.size(); ++i) {
            const Bar& b = fig.bars[i];
            if (!std::isfinite(b.value)) continue;
            const std::string col = b.colour.empty() ? palette[0] : b.colour;
            const double v0 = sv(base), v1 = sv(std::clamp(b.value, sv.lo, sv.hi));
            const double lo = std::min(v0, v1), len = std::abs(v1 - v0);
            if (value_on_x) {
                const double slot = (Y0 - Y1) / fig.bars.size(), y = Y1 + slot * (i + 0.15);
                o << "<rect class=\"bar\" x=\"" << px(lo) << "\" y=\"" << px(y) << "\" width=\"" << px(len)
                  << "\" height=\"" << px(0.7 * slot) << "\" fill=\"" << esc(col) << "\"/>\n";
            } else {
                const double slot = (X1 - X0) / fig.bars.size(), x = X0 + slot * (i + 0.15);
                o << "<rect class=\"bar\" x=\"" << px(x) << "\" y=\"" << px(lo) << "\" width=\"" << px(0.7 * slot)
                  << "\" height=\"" << px(len) << "\" fill=\"" << esc(col) << "\"/>\n";
            }
        }
    }

    // ---- series ----------------------------------------------------------------
    std::vector<LegendEntry> legend;
    std::size_t auto_colour = 0;
    for (std::size_t i = 0; i < fig.series.size(); ++i) {
        const Series& s = fig.series[i];
        const std::string col = esc(s.colour.empty() ? palette[auto_colour++ % palette.size()] : s.colour);
        const bool line = s.style != Style::markers, mark = s.style != Style::line;
        if (!s.y_err.empty()) {
            for (std::size_t k = 0; k < s.x.size(); ++k) {
                if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k]) || !std::isfinite(s.y_err[k])) continue;
                const double x = sx(s.x[k]);
                const double lo = s.y[k] - s.y_err[k];
                const double ya = sy(sy.log && lo <= 0 ? sy.lo : lo), yb = sy(s.y[k] + s.y_err[k]);
                o << "<path class=\"errorbar\" fill=\"none\" stroke=\"" << col << "\" stroke-width=\"1\" d=\"M" << px(x)
                  << " " << px(ya) << "L" << px(x) << " " << px(yb) << "M" << px(x - 3) << " " << px(ya) << "L"
                  << px(x + 3) << " " << px(ya) << "M" << px(x - 3) << " " << px(yb) << "L" << px(x + 3) << " "
                  << px(yb) << "\"/>\n";
            }
        }
        if (line) {
            std::string d;
            bool pen = false;
            for (std::size_t k = 0; k < s.x.size(); ++k) {
                if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
                    pen = false;
                    continue;
                }
                d += (pen ? "L" : "M") + px(sx(s.x[k])) + " " + px(sy(s.y[k]));
                pen = true;
            }
            if (!d.empty())
                o << "<path class=\"series\" fill=\"none\" stroke=\"" << col << "\" stroke-width=\"" << px(s.line_width)
                  << "\"" << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << " stroke-linejoin=\"round\" d=\"" << d
                  << "\"/>\n";
        }
        if (mark)
            for (std::size_t k = 0; k < s.x.size(); ++k) {
                if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
                o << "<circle class=\"marker\" cx=\"" << px(sx(s.x[k])) << "\" cy=\"" << px(sy(s.y[k])) << "\" r=\""
                  << px(s.marker_radius) << "\" fill=\"" << col << "\" stroke=\"white\" stroke-width=\"0.8\"/>\n";
            }
        if (!s.label.empty()) legend.push_back({s.label, col, line, mark, s.dashed});
    }
    // ---- reference lines ---------------------------------------------------------
    for (const RefLine& r : fig.ref_lines) {
        const bool horiz = r.orientation == RefLine::Orientation::horizontal;
        const std::string col = esc(r.colour.empty() ? "#444444" : r.colour);
        const std::string dash = r.dashed ? " stroke-dasharray=\"5 3\"" : "";
        if (horiz)
            o << "<line class=\"refline\" x1=\"" << px(X0) << "\" y1=\"" << px(sy(r.value)) << "\" x2=\"" << px(X1)
              << "\" y2=\"" << px(sy(r.value)) << "\" stroke=\"" << col << "\" stroke-width=\"1.2\"" << dash << "/>\n";
        else
            o << "<line class=\"refline\" x1=\"" << px(sx(r.value)) << "\" y1=\"" << px(Y0) << "\" x2=\""
              << px(sx(r.value)) << "\" y2=\"" << px(Y1) << "\" stroke=\"" << col << "\" stroke-width=\"1.2\"" << dash
              << "/>\n";
        if (!r.label.empty()) legend.push_back({r.label, col, true, false, r.dashed});
    }
    o << "</g>\n";

    // ---- frame, ticks, labels ------------------------------------------------------
    o << "<rect x=\"" << px(X0) << "\" y=\"" << px(Y1) << "\" width=\"" << px(X1 - X0) << "\" height=\"" << px(Y0 - Y1)
      << "\" fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
    o << "<g class=\"ticks\" fill=\"#222222\">\n";
    if (bar_chart) {
        const std::size_t n = fig.bars.size();
        for (std::size_t i = 0; i < n; ++i) {
            const std::string lab = esc(fig.bars[i].label);
            if (value_on_x) {
                const double y = Y1 + (Y0 - Y1) * (i + 0.5) / n;
                o << "<text x=\"" << px(X0 - 6) << "\" y=\"" << px(y + 3.5) << "\" text-anchor=\"end\">" << lab << "</text>\n";
            } else {
                const double x = X0 + (X1 - X0) * (i + 0.5) / n;
                if (rotate_cats)
                    o << "<text x=\"" << px(x) << "\" y=\"" << px(Y0 + 12) << "\" text-anchor=\"end\" transform=\"rotate(-45 "
                      << px(x) << " " << px(Y0 + 12) << ")\">" << lab << "</text>\n";
                else
                    o << "<text x=\"" << px(x) << "\" y=\"" << px(Y0 + 15) << "\" text-anchor=\"middle\">" << lab << "</text>\n";
            }
        }
    }
    if (!(bar_chart && !value_on_x))
        for (std::size_t k = 0; k < tx.at.size(); ++k) {
            const double x = sx(tx.at[k]);
            o << "<line x1=\"" << px(x) << "\" y1=\"" << px(Y0) << "\" x2=\"" << px(x) << "\" y2=\"" << px(Y0 + 4)
              << "\" stroke=\"#333333\"/>\n<text x=\"" << px(x) << "\" y=\"" << px(Y0 + 15) << "\" text-anchor=\"middle\">"
              << esc(tx.label[k]) << "</text>\n";
        }
    if (!(bar_chart && value_on_x))
        for (std::size_t k = 0; k < ty.at.size(); ++k) {
            const double y = sy(ty.at[k]);
            o << "<line x1=\"" << px(X0 - 4) << "\" y1=\"" << px(y) << "\" x2=\"" << px(X0) << "\" y2=\"" << px(y)
              << "\" stroke=\"#333333\"/>\n<text x=\"" << px(X0 - 6) << "\" y=\"" << px(y + 3.5) << "\" text-anchor=\"end\">"
              << esc(ty.label[k]) << "</text>\n";
        }
    o << "</g>\n";
    if (!fig.x_axis.label.empty())
        o << "<text class=\"axis-label\" x=\"" << px(0.5 * (X0 + X1)) << "\" y=\"" << px(H - 8)
          << "\" text-anchor=\"middle\" font-size=\"12\">" << esc(fig.x_axis.label) << "</text>\n";
    if (!fig.y_axis.label.empty())
        o << "<text class=\"axis-label\" x=\"14\" y=\"" << px(0.5 * (Y0 + Y1)) << "\" text-anchor=\"middle\" font-size=\"12\" "
          << "transform=\"rotate(-90 14 " << px(0.5 * (Y0 + Y1)) << ")\">" << esc(fig.y_axis.label) << "</text>\n";
    if (!fig.title.empty())
        o << "<text class=\"title\" x=\"" << px(0.5 * W) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"14\" "
          << "font-weight=\"bold\">" << esc(fig.title) << "</text>\n";

    // ---- colour bar ----------------------------------------------------------------
    if (colour_bar) {
        const double cx = X1 + 14, cw = 14;
        const std::size_t nb = band_colour.size();
        const double hb = (Y0 - Y1) / nb;
        const double st = levels.size() > 1 ? levels[1] - levels[0] : std::abs(zmax - zmin);
        o << "<g class=\"colour-bar\">\n";
        for (std::size_t k = 0; k < nb; ++k)
            o << "<rect x=\"" << px(cx) << "\" y=\"" << px(Y0 - (k + 1) * hb) << "\" width=\"" << px(cw) << "\" height=\""
              << px(hb) << "\" fill=\"" << band_colour[k] << "\"/>\n";
        o << "<rect x=\"" << px(cx) << "\" y=\"" << px(Y1) << "\" width=\"" << px(cw) << "\" height=\"" << px(Y0 - Y1)
          << "\" fill=\"none\" stroke=\"#333333\"/>\n";
        std::vector<std::pair<double, std::string>> lab;
        const auto extreme = [](double v) {  // data extremes are not round numbers: 4 significant digits
            char b[32];
            std::snprintf(b, sizeof b, "%.4g", v);
            return std::string(b);
        };
        lab.emplace_back(Y0, extreme(zmin));
        for (std::size_t k = 0; k < levels.size(); ++k) lab.emplace_back(Y0 - (k + 1) * hb, format_tick(levels[k], st));
        lab.emplace_back(Y1, extreme(zmax));
        double last = inf;
        for (const auto& [y, t] : lab) {
            if (last - y < 11) continue;  // keep labels from overlapping
            o << "<text x=\"" << px(cx + cw + 4) << "\" y=\"" << px(y + 3.5) << "\">" << esc(t) << "</text>\n";
            last = y;
        }
        if (!fig.contour->z_label.empty()) {
            const double lx = W - 8, ly = 0.5 * (Y0 + Y1);
            o << "<text x=\"" << px(lx) << "\" y=\"" << px(ly) << "\" text-anchor=\"middle\" font-size=\"12\" transform=\"rotate(-90 "
              << px(lx) << " " << px(ly) << ")\">" << esc(fig.contour->z_label) << "</text>\n";
        }
        o << "</g>\n";
    }

    // ---- legend --------------------------------------------------------------------
    if (fig.legend && !legend.empty()) {
        std::size_t n = 0;
        for (const auto& e : legend) n = std::max(n, e.label.size());
        const double lw = 36 + n * char_w, lh = 8 + 16.0 * legend.size();
        const double lx = X1 - lw - 6, ly = Y1 + 6;
        o << "<g class=\"legend\">\n<rect x=\"" << px(lx) << "\" y=\"" << px(ly) << "\" width=\"" << px(lw) << "\" height=\""
          << px(lh) << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n";
        for (std::size_t k = 0; k < legend.size(); ++k) {
            const auto& e = legend[k];
            const double y = ly + 12 + 16.0 * k;
            o << "<g class=\"legend-entry\">";
            if (e.line)
                o << "<line x1=\"" << px(lx + 6) << "\" y1=\"" << px(y) << "\" x2=\"" << px(lx + 26) << "\" y2=\"" << px(y)
                  << "\" stroke=\"" << e.colour << "\" stroke-width=\"1.5\"" << (e.dashed ? " stroke-dasharray=\"5 3\"" : "")
                  << "/>";
            if (e.marker)
                o << "<circle cx=\"" << px(lx + 16) << "\" cy=\"" << px(y) << "\" r=\"3.5\" fill=\"" << e.colour << "\"/>";
            o << "<text x=\"" << px(lx + 31) << "\" y=\"" << px(y + 3.5) << "\">" << esc(e.label) << "</text></g>\n";
        }
        o << "</g>\n";
    }
    o << "</svg>\n";
    return o.str();
}

void write_svg(const std::filesystem::path& path, const Figure& fig)
{
    const std::string text = render_svg(fig);  // validate before touching the file
    io::write_file_atomic(path, text);
}

}  // namespace dem::plot
