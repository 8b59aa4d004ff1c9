#include "dem/study/study_plots.hpp"

#include <algorithm>
#include <cmath>

namespace dem::study {

plot::Figure pareto_figure(const EffectsAnalysis& a, const std::string& title)
{
    plot::Figure f;
    f.title = title;
    f.y_axis.label = "|t| of the effect";
    std::vector<std::size_t> o(a.effects.size());
    for (std::size_t i = 0; i < o.size(); ++i) o[i] = i;
    std::stable_sort(o.begin(), o.end(), [&](auto x, auto y) { return std::abs(a.effects[x].t) > std::abs(a.effects[y].t); });
    for (auto i : o)
        f.bars.push_back({a.effects[i].factor, std::abs(a.effects[i].t), a.effects[i].effect >= 0 ? "#1f77b4" : "#ff7f0e"});
    char b[64];
    std::snprintf(b, sizeof b, "t crit %.3f (%.0f df, %g%%)", a.t_crit, a.df_error, 100 * (1 - a.alpha));
    f.ref_lines.push_back(plot::RefLine::horizontal(a.t_crit, b, "#d62728"));
    f.x_axis.label = "factor (blue: positive effect, orange: negative)";
    return f;
}

plot::Figure residual_figure(const ModelFit& m, const std::string& response)
{
    plot::Figure f;
    f.title = "Studentised residuals";
    f.x_axis.label = "predicted " + response;
    f.y_axis.label = "studentised residual";
    plot::Series s;
    s.x = m.fitted;
    s.y = m.studentized;
    s.style = plot::Style::markers;
    f.series.push_back(s);
    f.ref_lines.push_back(plot::RefLine::horizontal(0, "", "#444444"));
    f.ref_lines.push_back(plot::RefLine::horizontal(3, "+-3", "#d62728"));
    f.ref_lines.push_back(plot::RefLine::horizontal(-3, "", "#d62728"));
    return f;
}

plot::Figure predicted_vs_actual_figure(const ModelFit& m, const std::string& response)
{
    plot::Figure f;
    f.title = "Predicted vs actual";
    f.x_axis.label = "actual " + response;
    f.y_axis.label = "predicted " + response;
    const double lo = std::min(*std::min_element(m.y.begin(), m.y.end()), *std::min_element(m.fitted.begin(), m.fitted.end()));
    const double hi = std::max(*std::max_element(m.y.begin(), m.y.end()), *std::max_element(m.fitted.begin(), m.fitted.end()));
    plot::Series line;
    line.x = {lo, hi};
    line.y = {lo, hi};
    line.label = "y = x";
    line.colour = "#7f7f7f";
    line.dashed = true;
    plot::Series s;
    s.x = m.y;
    s.y = m.fitted;
    s.style = plot::Style::markers;
    s.label = "runs";
    f.series = {line, s};
    return f;
}

plot::Figure contour_figure(const ModelFit& m, const std::vector<Factor>& fac, std::size_t i, std::size_t j,
                            const std::string& response, double target)
{
    plot::Figure f;
    f.title = response + ": " + fac[i].name + " vs " + fac[j].name + " (others at centre)";
    f.x_axis.label = fac[i].name + (fac[i].unit.empty() ? "" : " (" + fac[i].unit + ")");
    f.y_axis.label = fac[j].name + (fac[j].unit.empty() ? "" : " (" + fac[j].unit + ")");
    f.x_axis.log = fac[i].coding == Coding::log;
    f.y_axis.log = fac[j].coding == Coding::log;
    plot::Contour c;
    const int n = 41;
    const std::size_t k = fac.size();
    for (int a = 0; a < n; ++a) {
        const double t = -1 + 2.0 * a / (n - 1);
        c.x.push_back(fac[i].to_actual(t));
        c.y.push_back(fac[j].to_actual(t));
    }
    for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a) {
            std::vector<double> x(k, 0.0);
            x[i] = -1 + 2.0 * a / (n - 1);
            x[j] = -1 + 2.0 * b / (n - 1);
            c.z.push_back(m.predict(x));
        }
    c.z_label = response;
    if (std::isfinite(target)) {
        // Nice levels plus the target itself, so its contour is drawn.
        const auto mm = std::minmax_element(c.z.begin(), c.z.end());
        auto lv = plot::nice_ticks(*mm.first, *mm.second, 9);
        std::vector<double> keep;
        for (double l : lv)
            if (l > *mm.first && l < *mm.second && std::abs(l - target) > 1e-9 * std::abs(target)) keep.push_back(l);
        if (target > *mm.first && target < *mm.second) keep.push_back(target);
        std::sort(keep.begin(), keep.end());
        c.levels = keep;
    }
    f.contour = c;
    plot::Series pts;
    pts.style = plot::Style::markers;
    pts.label = "design points";
    pts.colour = "#d62728";
    for (const auto& r : m.coded) {
        pts.x.push_back(fac[i].to_actual(r[i]));
        pts.y.push_back(fac[j].to_actual(r[j]));
    }
    f.series.push_back(pts);
    return f;
}

}  // namespace dem::study
