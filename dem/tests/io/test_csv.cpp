#include "dem/io/csv.hpp"
#include "dem/io/errors.hpp"

#include "io_test_util.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

using namespace dem::io;
using dem::io::test::slurp;
using dem::io::test::spit;
using dem::io::test::TempDir;

namespace {
std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const IoError& e) {
        return e.what();
    }
    return "no error";
}
} // namespace

TEST_CASE("CsvSeries writes a header and exact rows", "[io]") {
    TempDir dir("csv");
    const auto p = dir / "out/series.csv";
    const double third = 1.0 / 3.0;
    {
        CsvSeries s(p, {"time_s", "energy_J", "count"});
        s.row({0.0, 0.1, 3});
        const double v[] = {1e-7, third, -2.5};
        s.row(v);
        s.row(std::vector<double>{2.0, std::nan(""), std::numeric_limits<double>::infinity()});
    }
    CHECK(slurp(p) == "time_s,energy_J,count\n"
                      "0,0.1,3\n"
                      "1e-07,0.3333333333333333,-2.5\n"
                      "2,nan,inf\n");
    const CsvTable t = read_csv_numeric(p);
    CHECK(t.header == std::vector<std::string>{"time_s", "energy_J", "count"});
    REQUIRE(t.rows.size() == 3);
    CHECK(t.rows[1][1] == third); // the shortest round-trip text: bit-exact
    CHECK(t.rows[0][1] == 0.1);
    CHECK(std::isnan(t.rows[2][1]));
    CHECK(t.column("time_s") == std::vector<double>{0.0, 1e-7, 2.0});
    CHECK_THROWS_WITH(t.column("mass_kg"), Catch::Contains("time_s, energy_J, count"));
}

TEST_CASE("CsvSeries buffers until flush", "[io]") {
    TempDir dir("csv");
    const auto p = dir / "s.csv";
    CsvSeries s(p, {"time_s", "x_m"});
    // The header is on disk at once, before any row.
    CHECK(slurp(p) == "time_s,x_m\n");
    s.row({1, 2});
    CHECK(slurp(p) == "time_s,x_m\n");
    s.flush();
    CHECK(slurp(p) == "time_s,x_m\n1,2\n");
    s.flush(); // nothing buffered: no change
    CHECK(slurp(p) == "time_s,x_m\n1,2\n");

    // A tiny buffer flushes on every row.
    CsvSeries small(dir / "small.csv", {"a"}, false, 1);
    small.row({5});
    CHECK(slurp(dir / "small.csv") == "a\n5\n");
}

TEST_CASE("CsvSeries continues a matching file on restart", "[io]") {
    TempDir dir("csv");
    const auto p = dir / "s.csv";
    {
        CsvSeries s(p, {"time_s", "x_m"});
        s.row({0, 1});
    }
    {
        CsvSeries s(p, {"time_s", "x_m"}, true);
        CHECK(s.continued());
        s.row({1, 2});
    }
    CHECK(slurp(p) == "time_s,x_m\n0,1\n1,2\n");

    // A torn last row from a crash is cut before continuing.
    spit(p, "time_s,x_m\n0,1\n1,2");
    {
        CsvSeries s(p, {"time_s", "x_m"}, true);
        s.row({2, 3});
    }
    CHECK(slurp(p) == "time_s,x_m\n0,1\n2,3\n");

    // Only a header without newline.
    spit(p, "time_s,x_m");
    {
        CsvSeries s(p, {"time_s", "x_m"}, true);
        s.row({4, 5});
    }
    CHECK(slurp(p) == "time_s,x_m\n4,5\n");

    // An empty file gets a header.
    spit(p, "");
    {
        CsvSeries s(p, {"time_s", "x_m"}, true);
        CHECK_FALSE(s.continued());
    }
    CHECK(slurp(p) == "time_s,x_m\n");

    // Without append the file starts over.
    {
        CsvSeries s(p, {"time_s", "y_m"});
        s.row({7, 8});
    }
    CHECK(slurp(p) == "time_s,y_m\n7,8\n");

    // A new file with append=true is simply created.
    {
        CsvSeries s(dir / "new.csv", {"t_s"}, true);
        CHECK_FALSE(s.continued());
    }
    CHECK(slurp(dir / "new.csv") == "t_s\n");
}

TEST_CASE("CsvSeries drops the rows after a restart's time, atomically", "[io]") {
    TempDir dir("csv");
    const auto p = dir / "s.csv";
    // A run wrote rows up to t = 3 s; it restarts from a checkpoint at 1.5 s.
    spit(p, "time_s,x_m\n0,1\n1,2\n1.5,2.5\n2,3\n3,4\n");
    {
        CsvSeries s(p, {"time_s", "x_m"}, true);
        s.drop_after(1.5);
        CHECK(slurp(p) == "time_s,x_m\n0,1\n1,2\n1.5,2.5\n");
        s.row({2.5, 3.5});  // appended to the rewritten file
    }
    CHECK(slurp(p) == "time_s,x_m\n0,1\n1,2\n1.5,2.5\n2.5,3.5\n");
    // 17 significant digits read back to the same double: a row at exactly
    // the restart time is kept, the next double up is not.
    const double t = 2.5000000000000188e-05;
    {
        CsvSeries s(p, {"time_s", "x_m"});
        s.row({t, 1});
        s.row({std::nextafter(t, 1.0), 2});
    }
    {
        CsvSeries s(p, {"time_s", "x_m"}, true);
        s.drop_after(t);
    }
    CHECK(slurp(p) == "time_s,x_m\n2.5000000000000188e-05,1\n");
    // No temporary file is left beside it.
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
    CHECK(files == 1);
}

TEST_CASE("CsvSeries refuses to continue a different header", "[io]") {
    TempDir dir("csv");
    const auto p = dir / "s.csv";
    spit(p, "time_s,x_m\n0,1\n");
    const std::string msg = error_of([&] { CsvSeries s(p, {"time_s", "y_m"}, true); });
    CHECK_THAT(msg, Catch::Contains(p.string()) && Catch::Contains("time_s,x_m") && Catch::Contains("time_s,y_m"));
    CHECK(slurp(p) == "time_s,x_m\n0,1\n"); // untouched
}

TEST_CASE("CsvSeries validates columns and row sizes", "[io]") {
    TempDir dir("csv");
    CHECK_THROWS_AS(CsvSeries(dir / "a.csv", {}), IoError);
    CHECK_THROWS_AS(CsvSeries(dir / "a.csv", {"a,b"}), IoError);
    CHECK_THROWS_AS(CsvSeries(dir / "a.csv", {"a", ""}), IoError);
    CHECK_THROWS_AS(CsvSeries(dir / "a.csv", {"a", "a"}), IoError);
    CsvSeries s(dir / "b.csv", {"a", "b"});
    CHECK_THROWS_WITH(s.row({1.0}), Catch::Contains("1 values") && Catch::Contains("2 columns"));
    CHECK_THROWS_AS(s.row(std::vector<double>{1, 2, 3}), IoError);
}

TEST_CASE("read_csv handles comments, quotes and ragged rows", "[io]") {
    TempDir dir("csv");
    const auto p = dir / "in.csv";
    spit(p, "# produced by a test\r\n"
            "name, value ,note\r\n"
            "\r\n"
            "  # indented comment\n"
            "a, 1 ,\"x, y\"\n"
            "\"b \"\"q\"\"\",2,\n");
    const auto rows = read_csv(p);
    REQUIRE(rows.size() == 3);
    CHECK(rows[0] == std::vector<std::string>{"name", "value", "note"});
    CHECK(rows[1] == std::vector<std::string>{"a", "1", "x, y"});
    CHECK(rows[2] == std::vector<std::string>{"b \"q\"", "2", ""});

    spit(p, "a,b\n# comment\n1,2\n\n3\n");
    CHECK_THAT(error_of([&] { read_csv(p); }),
               Catch::StartsWith(p.string() + ":5:") && Catch::Contains("1 fields") && Catch::Contains("header has 2"));
    CHECK_THAT(error_of([&] { read_csv_numeric(p); }), Catch::StartsWith(p.string() + ":5:"));

    spit(p, "a,b\n1,\"open\n");
    CHECK_THAT(error_of([&] { read_csv(p); }), Catch::StartsWith(p.string() + ":2:") && Catch::Contains("unterminated"));

    spit(p, "a,b\n1,2\n3,x4\n");
    CHECK_THAT(error_of([&] { read_csv_numeric(p); }),
               Catch::StartsWith(p.string() + ":3:") && Catch::Contains("column 'b'") && Catch::Contains("x4"));

    spit(p, "# only a comment\n");
    CHECK(read_csv(p).empty());
    CHECK_THROWS_WITH(read_csv_numeric(p), Catch::Contains("no header"));
    CHECK_THROWS_WITH(read_csv(dir / "missing.csv"), Catch::Contains("missing.csv"));
}

TEST_CASE("CsvRecords reads named columns and names file, line and column in errors", "[io]") {
    TempDir dir("csv");
    const auto p = dir / "particles.csv";
    spit(p, "# a particle file\n"
            "id,material,x,radius\n"
            "\n"
            "1,shell,+1.5e-3,6e-4\n"
            "# a comment between rows\n"
            "2,flesh,nan,bad\n");
    const CsvRecords r(p);
    REQUIRE(r.size() == 2);
    CHECK(r.has("material"));
    CHECK_FALSE(r.has("vx"));
    CHECK(r.text(0, "material") == "shell");
    CHECK(r.number(0, "id") == 1.0);
    CHECK(r.number(0, "x") == 1.5e-3);
    CHECK(std::isnan(r.number(1, "x")));
    // Line numbers count the comments and blank lines.
    CHECK(r.where(0) == p.string() + ":4");
    CHECK(r.where(1) == p.string() + ":6");
    CHECK_THAT(error_of([&] { r.number(1, "radius"); }),
               Catch::StartsWith(p.string() + ":6:") && Catch::Contains("column 'radius'") && Catch::Contains("'bad'"));
    CHECK_THAT(error_of([&] { r.require({"id", "y"}); }),
               Catch::Contains("no column 'y'") && Catch::Contains("id, material, x, radius"));
    CHECK_NOTHROW(r.require({"id", "material"}));
    spit(p, "# nothing\n");
    CHECK_THROWS_WITH(CsvRecords(p), Catch::Contains("no header"));
}
