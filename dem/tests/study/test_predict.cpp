// study::predict: the runs it makes per variant and condition, with a stand-in
// for `clamdem drop` (a shell script whose observables are the drop height,
// so each prediction names the run it came from).
#include "dem/study/comparison.hpp"

#include "study_test_util.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>

using namespace dem::study;
using dem::study::test::slurp;
using dem::study::test::spit;
using dem::study::test::TempDir;
namespace fs = std::filesystem;

namespace {

// A model whose "drop" writes a force history and a summary with the peak
// force equal to the height, and appends the height to calls.txt.
ComparisonModel stand_in_model(const TempDir& tmp)
{
    fs::create_directories(tmp / "model");
    spit(tmp / "model/model.yaml", "name: stand-in\n");
    spit(tmp / "model/particles.csv", "id\n");
    const fs::path exe = tmp / "fake_clamdem";
    spit(exe, "#!/bin/sh\n"
              "h=$(sed -n 's/^height: *//p' \"$2\")\n"
              "echo \"$h\" >> \"$(dirname \"$0\")/calls.txt\"\n"
              "mkdir -p \"$4\"\n"
              "printf 'time_s,plate_force_N\\n0,0\\n1e-4,%s\\n2e-4,0\\n' \"$h\" > \"$4/force.csv\"\n"
              "printf '{\"peak_force\": {\"raw_N\": %s}, \"impulse_N_s\": 1, \"contact\": {\"duration_s\": 1e-4}, "
              "\"rebound_height_m\": 0.1, \"restitution_effective\": 0.5, \"broken_bonds\": {\"shell-shell\": 0}, "
              "\"fractured\": false}\\n' \"$h\" > \"$4/summary.json\"\n");
    fs::permissions(exe, fs::perms::owner_all);
    ComparisonModel m;
    m.model_dir = tmp / "model";
    m.drop = YAML::Load("height: 1.0\n");
    m.ideal_gauge = true;
    m.exe = exe;
    m.run.cache_dir = tmp / "cache";
    return m;
}

std::vector<Condition> heights(std::initializer_list<double> hs)
{
    std::vector<Condition> c;
    for (double h : hs) c.push_back({{{"height", h}}, {}});
    return c;
}

}  // namespace

TEST_CASE("predict simulates a variant at its conditions only", "[study][predict]")
{
    TempDir tmp("predict_at");
    const ComparisonModel m = stand_in_model(tmp);
    const auto conds = heights({1.5, 2.5, 3.5});

    SECTION("all conditions by default, the observables of each run")
    {
        const auto p = predict(m, conds, {{"all", {}, {}, {}}}, nullptr);
        REQUIRE(p.size() == 1);
        REQUIRE(p[0].size() == 3);
        CHECK(p[0][0].at("peak_force_raw") == 1.5);
        CHECK(p[0][1].at("peak_force_raw") == 2.5);
        CHECK(p[0][2].at("peak_force_measured") == 3.5);  // ideal gauge: the peak of force.csv
        CHECK(slurp(tmp / "calls.txt") == "1.5\n2.5\n3.5\n");
    }
    SECTION("a mask leaves the other conditions unsimulated and empty")
    {
        const auto p = predict(m, conds, {{"some", {}, {}, {true, false, true}}}, nullptr);
        REQUIRE(p[0].size() == 3);
        CHECK(p[0][0].at("peak_force_raw") == 1.5);
        CHECK(p[0][1].empty());
        CHECK(p[0][2].at("peak_force_raw") == 3.5);
        CHECK(slurp(tmp / "calls.txt") == "1.5\n3.5\n");
        // The missing one later: only it runs, the others come from the cache.
        const auto q = predict(m, conds, {{"rest", {}, {}, {false, true, false}}, {"all", {}, {}, {}}}, nullptr);
        CHECK(q[0][1].at("peak_force_raw") == 2.5);
        CHECK(q[0][0].empty());
        CHECK(q[1][0].at("peak_force_raw") == 1.5);
        CHECK(slurp(tmp / "calls.txt") == "1.5\n3.5\n2.5\n");
    }
    SECTION("a mask of the wrong length is refused")
    {
        CHECK_THROWS_AS(predict(m, conds, {{"bad", {}, {}, {true, false}}}, nullptr), std::invalid_argument);
    }
}
