// The paper's Tables 4 and 6 (shared/reference): PB ranking, the Table 6 flaws,
// and the printed BBD coefficients from the corrected table. Response: the
// simulated peak force F_sim_N in newtons (the column the paper regressed).
#include "dem/io/csv.hpp"
#include "dem/study/design.hpp"
#include "dem/study/design_check.hpp"
#include "dem/study/effects.hpp"
#include "dem/study/model_fit.hpp"

#include "study_test_util.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dem::study;
using dem::study::test::reference;

namespace {
struct Table {
    Rows coded;
    std::vector<double> y;
    std::vector<int> runs;
};
Table read_table(const char* file, const std::vector<std::string>& cols)
{
    const auto t = dem::io::read_csv_numeric(reference(file));
    Table o;
    for (const auto& r : t.rows) {
        std::vector<double> x;
        for (const auto& c : cols) x.push_back(r[t.column_index(c)]);
        o.coded.push_back(x);
        o.y.push_back(r[t.column_index("F_sim_N")]);
        o.runs.push_back(static_cast<int>(r[t.column_index("run")]));
    }
    return o;
}
}  // namespace

TEST_CASE("PB analysis of Table 4 ranks X7, X3, X1, X6, X8, X5, X2, X4", "[study][paper]")
{
    const std::vector<std::string> names = {"X1", "X2", "X3", "X4", "X5", "X6", "X7", "X8"};
    const Table t = read_table("table4_plackett_burman.csv", names);
    CHECK(check_two_level(t.coded, t.runs, names).ok());
    const auto a = main_effects(t.coded, t.y, names);
    std::vector<std::string> order;
    for (auto j : a.by_size) order.push_back(names[j]);
    CHECK(order == std::vector<std::string>{"X7", "X3", "X1", "X6", "X8", "X5", "X2", "X4"});
    CHECK(a.df_error == 3);  // the three unused PB-12 columns
    CHECK(a.t_crit == Approx(3.182).margin(5e-4));
    // Effect of X7 from its definition: mean at +1 minus mean at -1.
    double hi = 0, lo = 0;
    for (std::size_t i = 0; i < t.y.size(); ++i) (t.coded[i][6] > 0 ? hi : lo) += t.y[i] / 6;
    CHECK(a.effects[6].effect == Approx(hi - lo).epsilon(1e-12));
    CHECK(a.effects[6].p < 0.05);
}

TEST_CASE("Table 6 as printed is flagged; the corrected table gives the printed coefficients", "[study][paper]")
{
    const std::vector<std::string> names = {"X1", "X3", "X6", "X7"};
    Table t = read_table("table6_box_behnken_as_printed.csv", names);
    const Design bbd = box_behnken(4, 3);
    const DesignCheck printed = check_against(t.coded, bbd, -1, t.runs, names);
    INFO(printed.report());
    CHECK(!printed.ok());
    const std::string rep = printed.report();
    CHECK_THAT(rep, Catch::Contains("runs 3 and 16 are all (0,-1,0,-1)"));
    CHECK_THAT(rep, Catch::Contains("runs 12 and 19 are all (0,0,+1,+1)"));
    CHECK_THAT(rep, Catch::Contains("missing design point (0,-1,0,+1)"));
    CHECK_THAT(rep, Catch::Contains("2 centre run(s) where 3 are expected"));

    // The corrections of the reference README: run 16 -> (0,-1,0,+1), run 19 -> centre.
    t.coded[15] = {0, -1, 0, 1};
    t.coded[18] = {0, 0, 0, 0};
    const DesignCheck fixed = check_against(t.coded, bbd, -1, t.runs, names);
    INFO(fixed.report());
    CHECK(fixed.ok());
    CHECK(fixed.issues.empty());

    const ModelFit m = fit_model(t.coded, t.y, quadratic_terms(4), names);
    const auto coef = [&](const std::string& n) {
        for (const auto& c : m.coef)
            if (c.term == n) return c.estimate;
        FAIL("no term " << n);
        return 0.0;
    };
    // Printed values and their precision (half a unit of the last printed digit).
    const std::vector<std::tuple<std::string, double, double>> printed_coef = {
        {"X1", 0.098, 5e-4},       {"X6", 0.31, 5e-3},       {"X7", 0.036, 5e-4},      {"X1X3", -0.033, 5e-4},
        {"X1X6", -0.085, 5e-4},    {"X3X6", -0.052, 5e-4},   {"X3X7", 0.17, 5e-3},     {"X6X7", -0.057, 5e-4},
        {"X1^2", -0.056, 5e-4},    {"X3^2", -0.091, 5e-4},   {"X6^2", -0.27, 5e-3},    {"X7^2", -0.044, 5e-4}};
    for (const auto& [n, v, tol] : printed_coef) {
        INFO(n << " = " << coef(n) << ", printed " << v);
        CHECK(std::abs(coef(n) - v) <= tol + 1e-12);
    }
    // Three centre points now give 2 df of pure error.
    CHECK(m.df_pure_error == 2);
}
