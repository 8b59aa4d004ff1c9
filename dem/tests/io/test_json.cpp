#include "dem/io/errors.hpp"
#include "dem/io/json.hpp"

#include "io_test_util.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

using namespace dem::io;

namespace {

std::uint64_t bits_of(double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    return u;
}

std::string parse_error(std::string_view text, std::string_view source = "cfg.json") {
    try {
        parse_json(text, source);
    } catch (const IoError& e) {
        return e.what();
    }
    return "no error";
}

std::string dump_error(const Json& j) {
    try {
        (void)j.dump(2);
    } catch (const IoError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("Json round trip keeps values, types and key order", "[io]") {
    const std::vector<double> doubles = {0.1, 1.0 / 3.0, 3.141592653589793, -0.0, 1.0, 1e20, 1e-300,
                                         std::numeric_limits<double>::denorm_min(),
                                         std::numeric_limits<double>::max(), -2.5e-8};
    Json j;
    j["zeta"] = 1;
    j["alpha"] = "text";
    j["mid"] = nullptr;
    j["flags"].push_back(true);
    j["flags"].push_back(false);
    j["ints"].push_back(std::numeric_limits<std::int64_t>::max());
    j["ints"].push_back(std::numeric_limits<std::int64_t>::min());
    j["ints"].push_back(std::uint32_t{7});
    for (const double d : doubles) j["doubles"].push_back(d);
    j["empty_array"] = Json::array();
    j["empty_object"] = Json::object();
    j["nested"]["deeper"]["x"] = 2.5;

    for (const int indent : {2, 0, 4}) {
        const std::string text = j.dump(indent);
        const Json back = parse_json(text, "roundtrip");
        CHECK(back == j);
        CHECK(back.dump(indent) == text);
        // Doubles must come back bit for bit (== would accept -0.0 for 0.0).
        const auto& arr = back.at("doubles").as_array();
        REQUIRE(arr.size() == doubles.size());
        for (std::size_t i = 0; i < doubles.size(); ++i) {
            REQUIRE(arr[i].type() == Json::Type::number);
            CHECK(bits_of(arr[i].as_double()) == bits_of(doubles[i]));
        }
        CHECK(back.at("ints").at(0).as_int() == std::numeric_limits<std::int64_t>::max());
        CHECK(back.at("ints").at(1).as_int() == std::numeric_limits<std::int64_t>::min());
        CHECK(back.at("zeta").is_integer());
    }
    // Insertion order, not alphabetical.
    const std::string text = j.dump(0);
    CHECK(text.find("\"zeta\"") < text.find("\"alpha\""));
    CHECK(text.find("\"alpha\"") < text.find("\"mid\""));
    CHECK(text.rfind("{\"zeta\":1,\"alpha\":\"text\",\"mid\":null,", 0) == 0);
}

TEST_CASE("Json number formatting", "[io]") {
    CHECK(Json(1.0).dump() == "1.0");
    CHECK(Json(-0.0).dump() == "-0.0");
    CHECK(Json(1).dump() == "1");
    // The shortest text that reads back as the same double.
    CHECK(Json(0.1).dump() == "0.1");
    CHECK(Json(1e300).dump() == "1e+300");
    CHECK(Json(1.0 / 3.0).dump() == "0.3333333333333333");
    CHECK(Json(0.1 + 0.2).dump() == "0.30000000000000004");
    CHECK(Json(1e5).dump() == "1e+05");  // the shorter of 1e+05 and 100000
    for (const double d : {0.1 + 0.2, 1.0 / 3.0, 1e-7 * 3, 6.02214076e23, -2.5e-300, 5e-324})
        CHECK(parse_json(Json(d).dump(), "t").as_double() == d);
    CHECK(parse_json("1.0", "t").is_integer() == false);
    CHECK(parse_json("-12", "t").as_int() == -12);
    // Beyond int64: kept as a double rather than failing.
    const Json big = parse_json("18446744073709551616", "t");
    CHECK(big.type() == Json::Type::number);
    CHECK(big.as_double() == 18446744073709551616.0);
    CHECK(parse_json("1e-400", "t").as_double() == 0.0);
    CHECK(parse_json("2E+3", "t").as_double() == 2000.0);
}

TEST_CASE("Json pretty layout", "[io]") {
    Json j;
    j["a"] = 1;
    j["b"].push_back(2);
    j["c"] = Json::object();
    CHECK(j.dump(2) == "{\n  \"a\": 1,\n  \"b\": [\n    2\n  ],\n  \"c\": {}\n}");
}

TEST_CASE("Json string escaping", "[io]") {
    const std::string s = std::string("q\"b\\s/n\nt\tr\rb\bf\f") + '\x01' + '\x1f' + "\xc3\xa9" + '\x7f';
    const std::string out = Json(s).dump();
    CHECK(out == "\"q\\\"b\\\\s/n\\nt\\tr\\rb\\bf\\f\\u0001\\u001f\xc3\xa9\x7f\"");
    CHECK(parse_json(out, "t").as_string() == s);
    // \u escapes, including a surrogate pair, decode to UTF-8.
    CHECK(parse_json(R"("\u00e9\u20ac\ud83d\ude00\/")", "t").as_string() ==
          "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80/");
    Json k;
    k["key \"with\" quotes\n"] = 1;
    CHECK(k.dump(0) == "{\"key \\\"with\\\" quotes\\n\":1}");
    CHECK(parse_json(k.dump(0), "t") == k);
}

TEST_CASE("Json dump rejects NaN and Inf with the key path", "[io]") {
    Json j;
    j["run"]["energy"].push_back(1.0);
    j["run"]["energy"].push_back(std::nan(""));
    CHECK_THAT(dump_error(j), Catch::Contains("$.run.energy[1]") && Catch::Contains("NaN"));

    Json k;
    k["results"]["max force"] = std::numeric_limits<double>::infinity();
    CHECK_THAT(dump_error(k), Catch::Contains("$.results[\"max force\"]") && Catch::Contains("Inf"));

    CHECK_THAT(dump_error(Json(-std::numeric_limits<double>::infinity())), Catch::Contains("at $"));
    CHECK_THROWS_AS(Json(std::nan("")).dump(0), IoError);
}

TEST_CASE("Json parse errors give source, line and column", "[io]") {
    CHECK_THAT(parse_error("{\n  \"a\": 1,\n  \"b\": tru\n}"), Catch::StartsWith("cfg.json:3:8:"));
    CHECK_THAT(parse_error("[1, 2,]"), Catch::StartsWith("cfg.json:1:7:"));
    CHECK_THAT(parse_error("{\"a\": 1 \"b\": 2}"), Catch::StartsWith("cfg.json:1:9:") &&
                                                      Catch::Contains("expected ',' or '}'"));
    CHECK_THAT(parse_error("{\"a\": 1,\n \"a\": 2}"), Catch::StartsWith("cfg.json:2:2:") &&
                                                        Catch::Contains("duplicate key"));
    CHECK_THAT(parse_error("\"abc"), Catch::StartsWith("cfg.json:1:1:") && Catch::Contains("unterminated"));
    CHECK_THAT(parse_error("[1] x"), Catch::StartsWith("cfg.json:1:5:") && Catch::Contains("after"));
    CHECK_THAT(parse_error("01"), Catch::StartsWith("cfg.json:1:2:"));
    CHECK_THAT(parse_error("\"a\nb\""), Catch::Contains("control character"));
    CHECK_THAT(parse_error("\"\\x\""), Catch::Contains("invalid escape"));
    CHECK_THAT(parse_error("\"\\ud800\""), Catch::Contains("surrogate"));
    CHECK_THAT(parse_error("1e999"), Catch::Contains("out of double range"));
    CHECK_THAT(parse_error("-"), Catch::Contains("invalid number"));
    CHECK_THAT(parse_error("1."), Catch::Contains("invalid number"));
    CHECK_THAT(parse_error("NaN"), Catch::Contains("unexpected character"));
    CHECK_THAT(parse_error(""), Catch::Contains("unexpected end"));
    CHECK_THAT(parse_error("{\"a\": [1, 2"), Catch::Contains("end of input"));
    CHECK_THAT(parse_error(std::string(600, '[') + std::string(600, ']')), Catch::Contains("nesting"));
}

TEST_CASE("Json typed access", "[io]") {
    const Json j = parse_json(R"({"n": 3, "x": 2.0, "h": 2.5, "s": "v", "a": [1]})", "t");
    CHECK(j.at("n").as_double() == 3.0);
    CHECK(j.at("x").as_int() == 2);
    CHECK_THROWS_AS(j.at("h").as_int(), IoError);
    CHECK_THROWS_AS(j.at("s").as_double(), IoError);
    CHECK_THROWS_WITH(j.at("missing"), Catch::Contains("missing"));
    CHECK_THROWS_AS(j.at("a").at(1), IoError);
    CHECK(j.find("s") != nullptr);
    CHECK_FALSE(j.contains("z"));
    CHECK(j.size() == 5);
    CHECK_THROWS_AS(Json(std::numeric_limits<std::uint64_t>::max()), IoError);
}

TEST_CASE("Json files round trip and name the file in errors", "[io]") {
    dem::io::test::TempDir dir("json");
    Json j;
    j["dt_s"] = 1e-6;
    write_json(dir / "out/run.json", j);
    CHECK(read_json(dir / "out/run.json") == j);
    CHECK(dem::io::test::slurp(dir / "out/run.json").back() == '\n');

    dem::io::test::spit(dir / "bad.json", "{\n\"a\": }");
    const std::string bad = (dir / "bad.json").string();
    CHECK_THROWS_WITH(read_json(dir / "bad.json"), Catch::StartsWith(bad + ":2:6:"));
    CHECK_THROWS_WITH(read_json(dir / "none.json"), Catch::Contains("none.json"));

    Json n;
    n["v"] = std::nan("");
    CHECK_THROWS_WITH(write_json(dir / "nan.json", n), Catch::Contains("nan.json") && Catch::Contains("$.v"));
    CHECK_FALSE(std::filesystem::exists(dir / "nan.json"));
}
