// SVG plots: well-formed standalone XML, expected element counts, NaN
// handling and clear errors on bad input.
#include "dem/io/svg_plot.hpp"

#include "io_test_util.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

using namespace dem::plot;

namespace {

const double nan_v = std::numeric_limits<double>::quiet_NaN();

// Minimal well-formedness check: every tag is closed in order, attribute
// quotes balance, there is one root <svg> and no stray '&'.
// Returns the element counts by name.
std::map<std::string, int> check_xml(const std::string& s)
{
    std::map<std::string, int> count;
    std::vector<std::string> stack;
    int roots = 0;
    std::size_t i = 0;
    while ((i = s.find('<', i)) != std::string::npos) {
        const std::size_t j = s.find('>', i);
        REQUIRE(j != std::string::npos);
        std::string tag = s.substr(i + 1, j - i - 1);
        i = j + 1;
        if (tag[0] == '?') continue;
        REQUIRE(std::count(tag.begin(), tag.end(), '"') % 2 == 0);
        if (tag[0] == '/') {
            REQUIRE(!stack.empty());
            REQUIRE(stack.back() == tag.substr(1));
            stack.pop_back();
            continue;
        }
        const bool self = tag.back() == '/';
        const std::string name = tag.substr(0, tag.find_first_of(" /"));
        if (stack.empty()) ++roots;
        ++count[name];
        if (!self) stack.push_back(name);
    }
    REQUIRE(stack.empty());
    REQUIRE(roots == 1);
    REQUIRE(count["svg"] == 1);
    for (std::size_t k = s.find('&'); k != std::string::npos; k = s.find('&', k + 1)) {
        const std::string e = s.substr(k, 6);
        REQUIRE((e.rfind("&amp;", 0) == 0 || e.rfind("&lt;", 0) == 0 || e.rfind("&gt;", 0) == 0 ||
                 e.rfind("&quot;", 0) == 0));
    }
    return count;
}

int count_class(const std::string& s, const std::string& cls)
{
    int n = 0;
    const std::string key = "class=\"" + cls + "\"";
    for (std::size_t k = s.find(key); k != std::string::npos; k = s.find(key, k + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("Nice ticks and tick labels", "[io][plot]")
{
    CHECK(nice_ticks(0, 1, 6) == std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1});
    const auto t = nice_ticks(-3.7, 12.2, 6);
    REQUIRE(t.size() >= 4);
    CHECK(t.front() >= -3.7);
    CHECK(t.back() <= 12.2);
    CHECK(t[1] - t[0] == Approx(2.5).epsilon(1e-12));
    CHECK(log_ticks(1e11, 1e13) == std::vector<double>{1e11, 1e12, 1e13});
    CHECK(log_ticks(1e11, 2e12) == std::vector<double>{1e11, 2e11, 5e11, 1e12, 2e12});
    CHECK(log_ticks(1e6, 1e9).size() == 4);
    CHECK(format_tick(0.6000000000000001, 0.2) == "0.6");
    CHECK(format_tick(2.5e11, 5e10) == "2.5e11");
    CHECK(format_tick(1e-5, 1e-6) == "1e-5");
    CHECK(format_tick(1e-17, 0.5) == "0");
    CHECK(format_tick(12.5, 2.5) == "12.5");
    CHECK(format_tick(-40, 20) == "-40");
}

TEST_CASE("SVG line plot: well formed, counted elements, NaN skipped", "[io][plot]")
{
    Figure f;
    f.title = "Force & <time>";
    f.x_axis.label = "t (s)";
    f.y_axis.label = "F (N)";
    Series a;
    a.label = "line+markers";
    a.x = {0, 1, 2, 3, 4};
    a.y = {1, 2, nan_v, 4, 5};
    a.style = Style::line_markers;
    Series b;
    b.label = "with errors";
    b.x = {0.5, 1.5, 2.5};
    b.y = {3, 1, 2};
    b.y_err = {0.2, nan_v, 0.1};
    b.style = Style::markers;
    b.colour = "black";
    f.series = {a, b};
    f.ref_lines = {RefLine::horizontal(4.67, "target"), RefLine::vertical(2.0)};
    const std::string s = render_svg(f);
    const auto n = check_xml(s);
    CHECK(count_class(s, "series") == 1);
    CHECK(count_class(s, "marker") == 4 + 3);  // NaN point of a skipped
    CHECK(count_class(s, "errorbar") == 2);   // NaN error bar skipped
    CHECK(count_class(s, "refline") == 2);
    CHECK(count_class(s, "legend-entry") == 3);  // two series + labelled ref line
    CHECK(s.find("Force &amp; &lt;time&gt;") != std::string::npos);
    // The line is split at the NaN: two subpaths.
    const auto p = s.find("class=\"series\"");
    const auto d = s.find(" d=\"", p);
    const std::string path = s.substr(d + 4, s.find('"', d + 4) - d - 4);
    CHECK(std::count(path.begin(), path.end(), 'M') == 2);
    CHECK(std::count(path.begin(), path.end(), 'L') == 2);
    CHECK(s.find("nan") == std::string::npos);
    CHECK(n.at("svg") == 1);

    dem::io::test::TempDir dir("svg");
    write_svg(dir / "sub/plot.svg", f);
    CHECK(dem::io::test::slurp(dir / "sub/plot.svg") == s);
}

TEST_CASE("SVG log axes", "[io][plot]")
{
    Figure f;
    f.x_axis.log = true;
    f.y_axis.log = true;
    Series a;
    a.x = {1e11, 1e12, 1e13};
    a.y = {1e6, 1e7, 9e7};
    a.y_err = {2e6, 1e6, 1e7};  // the first lower end is negative: clipped, not an error
    a.style = Style::line_markers;
    f.series = {a};
    const std::string s = render_svg(f);
    check_xml(s);
    CHECK(s.find(">1e12<") != std::string::npos);
    CHECK(count_class(s, "errorbar") == 3);

    f.series[0].y[1] = 0;
    CHECK_THROWS_WITH(render_svg(f), Catch::Contains("log axis") && Catch::Contains("y[1]"));
    f.series[0].y[1] = 1e7;
    f.ref_lines = {RefLine::vertical(-1, "bad")};
    CHECK_THROWS_WITH(render_svg(f), Catch::Contains("reference line 'bad'") && Catch::Contains("log axis"));
}

TEST_CASE("SVG bad input throws with a clear message", "[io][plot]")
{
    Figure f;
    f.title = "T";
    Series a;
    a.label = "F";
    a.x = {1, 2, 3};
    a.y = {1, 2};
    f.series = {a};
    CHECK_THROWS_AS(render_svg(f), PlotError);
    CHECK_THROWS_WITH(render_svg(f), Catch::Contains("plot 'T'") && Catch::Contains("series 0 'F'") &&
                                         Catch::Contains("x has 3 values but y has 2"));
    f.series[0].y = {1, 2, 3};
    f.series[0].y_err = {1};
    CHECK_THROWS_WITH(render_svg(f), Catch::Contains("y_err has 1 values"));
    f.series[0].y_err.clear();
    f.bars = {{"A", 1, ""}};
    CHECK_THROWS_WITH(render_svg(f), Catch::Contains("bar chart cannot also have series"));
    Figure c;
    c.contour = Contour{};
    c.contour->x = {0, 1};
    c.contour->y = {0, 1};
    c.contour->z = {1, 2, 3};
    CHECK_THROWS_WITH(render_svg(c), Catch::Contains("z has 3 values but the grid is 2 x 2"));
    c.contour->z = {1, 2, 3, 4};
    c.contour->x = {1, 0};
    CHECK_THROWS_WITH(render_svg(c), Catch::Contains("strictly increasing"));
    // Nothing is written when the figure is invalid.
    dem::io::test::TempDir dir("svgbad");
    CHECK_THROWS(write_svg(dir / "bad.svg", c));
    CHECK(!std::filesystem::exists(dir / "bad.svg"));
}

TEST_CASE("SVG bar chart (Pareto) with a reference line", "[io][plot]")
{
    for (bool horizontal : {false, true}) {
        Figure f;
        f.title = "Pareto chart of |t|";
        f.horizontal_bars = horizontal;
        for (const char* nm : {"X7", "X3", "X1", "X6", "X8"}) f.bars.push_back({nm, 10.0 - f.bars.size(), ""});
        f.bars[2].colour = "#d62728";
        f.bars.push_back({"X2", nan_v, ""});  // skipped
        const double tcrit = 4.303;
        f.ref_lines = {horizontal ? RefLine::vertical(tcrit, "t crit") : RefLine::horizontal(tcrit, "t crit")};
        const std::string s = render_svg(f);
        check_xml(s);
        CHECK(count_class(s, "bar") == 5);
        CHECK(count_class(s, "refline") == 1);
        CHECK(s.find(">X7<") != std::string::npos);
        // A line along the categorical axis makes no sense.
        f.ref_lines = {horizontal ? RefLine::horizontal(1) : RefLine::vertical(1)};
        CHECK_THROWS_WITH(render_svg(f), Catch::Contains("categorical axis"));
    }
}

TEST_CASE("SVG filled contour with labelled levels and points", "[io][plot]")
{
    Figure f;
    f.title = "z = x^2 + y^2";
    Contour c;
    const int n = 21;
    for (int i = 0; i < n; ++i) {
        c.x.push_back(-1 + 2.0 * i / (n - 1));
        c.y.push_back(-1 + 2.0 * i / (n - 1));
    }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) c.z.push_back(c.x[i] * c.x[i] + c.y[j] * c.y[j]);
    c.z[0] = nan_v;  // a blank corner cell
    c.levels = {0.25, 0.5, 1.0, 1.5};
    c.z_label = "z";
    f.contour = c;
    Series pts;
    pts.x = {0, 0.5, -0.5};
    pts.y = {0, 0.5, 0.2};
    pts.style = Style::markers;
    pts.label = "runs";
    f.series = {pts};
    const std::string s = render_svg(f);
    check_xml(s);
    CHECK(count_class(s, "band") == 5);         // 4 levels -> 5 bands, all present
    CHECK(count_class(s, "level") == 4);
    CHECK(count_class(s, "level-label") == 4);
    CHECK(count_class(s, "marker") == 3);
    CHECK(s.find(">0.25<") != std::string::npos);
    CHECK(s.find(">1.5<") != std::string::npos);

    // Automatic levels.
    f.contour->levels.clear();
    f.contour->n_levels = 5;
    const std::string t = render_svg(f);
    check_xml(t);
    CHECK(count_class(t, "level") >= 3);
    CHECK(count_class(t, "band") == count_class(t, "level") + 1);
}
