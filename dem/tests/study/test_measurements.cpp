// The measurement format, on the shipped paper data: Table 3 and the
// 130 cm peak-force statistics.
#include "dem/study/measurements.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace dem;

namespace {
const std::filesystem::path data = CLAMDEM_MEASUREMENTS_DIR;
}

TEST_CASE("The paper's drop-test measurements read back as published", "[study][measurements]")
{
    const auto set = study::read_measurements(data / "xu2025_drop.yaml");
    CHECK(set.experiment == "drop_test");
    CHECK(set.specimen.at("mass") == Approx(15.2e-3));
    REQUIRE(set.records.size() == 10);
    // Table 3: 9 heights, 10 specimens each, 54 fractured in all.
    double fractured = 0;
    int n = 0;
    for (int k = 0; k < 9; ++k) {
        const auto& m = set.records[k];
        CHECK(m.observable == "fracture_rate");
        CHECK(m.n_specimens == 10);
        CHECK(m.conditions.at("height") == Approx(0.95 + 0.05 * k));
        CHECK(m.value == Approx(m.count / m.n_specimens));
        fractured += m.count;
        n += m.n_specimens;
    }
    CHECK(fractured == 54);
    CHECK(n == 90);
    const auto& f = set.records[9];
    CHECK(f.observable == "peak_force_measured");
    CHECK(f.unit == "N");
    CHECK(f.value == Approx(4.67));
    CHECK(f.has_range);
    CHECK(f.minimum == Approx(3.5));
    CHECK(f.maximum == Approx(6.1));
    CHECK(f.conditions.at("height") == Approx(1.30));
}

TEST_CASE("Bad measurement files are refused with the file, line and column", "[study][measurements]")
{
    const auto dir = std::filesystem::temp_directory_path() / "clamdem_test_measurements";
    std::filesystem::create_directories(dir);
    // m.yaml: one fracture-rate table of t.csv, with `extra` keys and the
    // height column's unit.
    auto rate_table = [&](const std::string& extra, const std::string& height_unit) {
        std::ofstream(dir / "m.yaml") << "format: clamfoam-measurements\nversion: 1\nexperiment: drop_test\n"
                                         "tables:\n  - {file: t.csv, observable: fracture_rate, unit: \"1\", value: rate, "
                                         "n_specimens: n"
                                      << extra << ", conditions: {height: {column: h, unit: " << height_unit << "}}}\n";
    };
    rate_table("", "m");
    std::ofstream(dir / "t.csv") << "h,n,rate\n1.0,10,0.5\n1.1,10,1.5\n";
    CHECK_THROWS_WITH(study::read_measurements(dir / "m.yaml"), Catch::Contains("t.csv:3") && Catch::Contains("[0, 1]"));
    std::ofstream(dir / "t.csv") << "h,n,rate\n1.0,ten,0.5\n";
    CHECK_THROWS_WITH(study::read_measurements(dir / "m.yaml"), Catch::Contains("t.csv:2") && Catch::Contains("'n'"));
    std::ofstream(dir / "t.csv") << "height,n,rate\n1.0,10,0.5\n";
    CHECK_THROWS_WITH(study::read_measurements(dir / "m.yaml"), Catch::Contains("column 'h'") && Catch::Contains("m.yaml"));
    // A rate with its count: the count is a whole number of the specimens,
    // and the rate is the count over them (to a printed table's rounding).
    rate_table(", count: k", "m");
    std::ofstream(dir / "t.csv") << "# a comment line: rows are named by their file line\nh,n,k,rate\n1.0,3,2,0.67\n1.1,10,6,0.90\n";
    CHECK_THROWS_WITH(study::read_measurements(dir / "m.yaml"),
                      Catch::Contains("t.csv:4: the rate 0.9 in column 'rate' is not the count 6 of 10 specimens (0.6)"));
    // Rounded to its printed decimal: 3 of 20 as 0.2 (one decimal) holds, as 0.20 not.
    std::ofstream(dir / "t.csv") << "h,n,k,rate\n1.0,20,3,0.2\n";
    CHECK(study::read_measurements(dir / "m.yaml").records.size() == 1);
    std::ofstream(dir / "t.csv") << "h,n,k,rate\n1.0,20,3,0.20\n";
    CHECK_THROWS_WITH(study::read_measurements(dir / "m.yaml"), Catch::Contains("is not the count 3 of 20 specimens (0.15)"));
    std::ofstream(dir / "t.csv") << "h,n,k,rate\n1.0,10,11,1.0\n";
    CHECK_THROWS_WITH(study::read_measurements(dir / "m.yaml"),
                      Catch::Contains("t.csv:2: column 'k' must be a whole number in [0, 10] (the specimens)"));
    std::ofstream(dir / "t.csv") << "h,n,k,rate\n1.0,3,2,0.67\n1.1,10,6,0.60\n";
    CHECK(study::read_measurements(dir / "m.yaml").records.size() == 2);
    // A condition the drop test has no input for, named at its line.
    std::ofstream(dir / "m.yaml") << "format: clamfoam-measurements\nversion: 1\nexperiment: drop_test\n"
                                     "tables:\n  - file: t.csv\n    observable: fracture_rate\n    unit: \"1\"\n"
                                     "    value: rate\n    n_specimens: n\n    conditions:\n      hieght: {column: h, unit: m}\n";
    CHECK_THROWS_WITH(study::read_measurements(dir / "m.yaml"),
                      Catch::Contains("m.yaml:11: tables[0].conditions.hieght: condition 'hieght' is not a drop-test input"));
    // A height column in cm given as mm: named at the row.
    rate_table("", "mm");
    std::ofstream(dir / "t.csv") << "h,n,rate\n130,10,0.5\n9.5,10,0.5\n";
    CHECK_THROWS_WITH(study::read_measurements(dir / "m.yaml"),
                      Catch::Contains("t.csv:3: column 'h': the height 0.0095 m is outside the drop test's [0.01, 10] m (check its unit)"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("Measurement units are converted to SI, and a wrong or unknown unit is refused", "[study][measurements]")
{
    const auto dir = std::filesystem::temp_directory_path() / "clamdem_test_measurement_units";
    std::filesystem::create_directories(dir);
    auto file = [&](const std::string& unit, const std::string& height_unit) {
        std::ofstream(dir / "m.yaml") << "format: clamfoam-measurements\nversion: 1\nexperiment: drop_test\n"
                                         "tables:\n  - {file: t.csv, observable: peak_force_measured, unit: \""
                                      << unit << "\", value: F, uncertainty: u, minimum: lo, maximum: hi, n_specimens: n,\n"
                                      << "     conditions: {height: {column: h, unit: " << height_unit << "}}}\n";
        return dir / "m.yaml";
    };
    std::ofstream(dir / "t.csv") << "h,n,F,u,lo,hi\n130,10,4.67,0.8,3.5,6.1\n";
    // mN and cm: the values come back in N and m.
    const auto set = study::read_measurements(file("mN", "cm"));
    REQUIRE(set.records.size() == 1);
    const auto& m = set.records[0];
    CHECK(m.unit == "N");
    CHECK(m.value == Approx(4.67e-3));
    CHECK(m.uncertainty == Approx(0.8e-3));
    CHECK(m.minimum == Approx(3.5e-3));
    CHECK(m.maximum == Approx(6.1e-3));
    CHECK(m.conditions.at("height") == Approx(1.30));
    CHECK(study::read_measurements(file("kN", "mm")).records[0].value == Approx(4670.0));
    // A unit of another quantity, and one that is not known.
    CHECK_THROWS_WITH(study::read_measurements(file("ms", "m")),
                      Catch::Contains("m.yaml:5") && Catch::Contains("unit 'ms' is a time; 'peak_force_measured' is a force")
                          && Catch::Contains("N, kN, mN"));
    CHECK_THROWS_WITH(study::read_measurements(file("N", "furlong")),
                      Catch::Contains("m.yaml:6") && Catch::Contains("unit 'furlong' is not accepted for 'height' (a length)")
                          && Catch::Contains("m, cm, mm"));
    std::filesystem::remove_all(dir);
}
