#include "dem/io/errors.hpp"
#include "dem/io/vtk.hpp"

#include "io_test_util.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace dem::io;
using dem::io::test::slurp;
using dem::io::test::TempDir;

namespace {

// ---- a deliberately independent reader for what write_vtp produces ----------

std::vector<unsigned char> b64_decode(std::string_view s) {
    auto val = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::vector<unsigned char> out;
    unsigned acc = 0;
    int nbits = 0;
    for (const char c : s) {
        if (c == '=' || c == ' ' || c == '\n') continue;
        const int v = val(c);
        REQUIRE(v >= 0);
        acc = (acc << 6) | static_cast<unsigned>(v);
        nbits += 6;
        if (nbits >= 8) {
            nbits -= 8;
            out.push_back(static_cast<unsigned char>((acc >> nbits) & 0xFFu));
        }
    }
    return out;
}

struct XmlArray {
    std::map<std::string, std::string> attr;
    std::vector<unsigned char> bytes; // payload after the UInt32 header
};

std::map<std::string, std::string> attributes(std::string_view tag) {
    std::map<std::string, std::string> a;
    std::size_t i = 0;
    while ((i = tag.find('=', i)) != std::string_view::npos) {
        std::size_t k = i;
        while (k > 0 && tag[k - 1] != ' ') --k;
        const std::size_t q1 = tag.find('"', i), q2 = tag.find('"', q1 + 1);
        a[std::string(tag.substr(k, i - k))] = std::string(tag.substr(q1 + 1, q2 - q1 - 1));
        i = q2 + 1;
    }
    return a;
}

// The `<section>` element's opening tag attributes (first occurrence).
std::map<std::string, std::string> element(const std::string& xml, const std::string& name) {
    const std::size_t b = xml.find("<" + name + " ");
    REQUIRE(b != std::string::npos);
    return attributes(std::string_view(xml).substr(b, xml.find('>', b) - b));
}

// Arrays inside `<section>...</section>`, keyed by Name.
std::map<std::string, XmlArray> arrays_in(const std::string& xml, const std::string& section) {
    const std::size_t b = xml.find("<" + section + ">");
    const std::size_t e = xml.find("</" + section + ">", b);
    REQUIRE(b != std::string::npos);
    REQUIRE(e != std::string::npos);
    std::map<std::string, XmlArray> out;
    std::size_t at = b;
    while ((at = xml.find("<DataArray", at)) < e) {
        const std::size_t close = xml.find('>', at);
        const std::size_t end = xml.find("</DataArray>", close);
        XmlArray a;
        a.attr = attributes(std::string_view(xml).substr(at, close - at));
        std::vector<unsigned char> raw = b64_decode(std::string_view(xml).substr(close + 1, end - close - 1));
        REQUIRE(raw.size() >= 4);
        const std::uint32_t n = raw[0] | (raw[1] << 8) | (raw[2] << 16) | (std::uint32_t{raw[3]} << 24);
        REQUIRE(n == raw.size() - 4); // header = payload byte count
        a.bytes.assign(raw.begin() + 4, raw.end());
        out[a.attr["Name"]] = std::move(a);
        at = end;
    }
    return out;
}

template <class T>
std::vector<T> values(const XmlArray& a) {
    REQUIRE(a.bytes.size() % sizeof(T) == 0);
    std::vector<T> v(a.bytes.size() / sizeof(T));
    std::memcpy(v.data(), a.bytes.data(), a.bytes.size()); // test host is little endian
    return v;
}

std::uint64_t bits(double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    return u;
}

void check_bits(const std::vector<double>& got, const std::vector<double>& want) {
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        INFO("index " << i);
        CHECK(bits(got[i]) == bits(want[i]));
    }
}

VtpData sample() {
    VtpData d;
    d.points = {{0.1, -0.0, 1e-310}, {3.141592653589793, 2.0, -7.5},
                {std::numeric_limits<double>::max(), 1.0 / 3.0, 0.0}, {-1e-20, 5.0, 6.0}};
    d.lines = {{0, 1}, {2, 3}};
    d.time = 0.0123456789012345678;
    d.point_data.push_back(VtkArray::float64("radius", 1, {0.001, 0.002, 0.003, 1.0 / 7.0}));
    d.point_data.push_back(VtkArray::vectors("velocity", {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {0.1, 0.2, 0.3}}));
    d.point_data.push_back(VtkArray::int64("id", 1, {10, 11, std::numeric_limits<std::int64_t>::max(), -4}));
    d.point_data.push_back(VtkArray::int32("type", 1, {1, 2, 3, -2147483647 - 1}));
    d.point_data.push_back(VtkArray::uint8("flag", 2, {0, 1, 2, 3, 4, 5, 254, 255}));
    d.cell_data.push_back(VtkArray::float64("utilisation", 1, {0.25, 1.0 / 3.0}));
    d.cell_data.push_back(VtkArray::int32("bond_id", 1, {7, 8}));
    return d;
}

std::string error_of(const std::filesystem::path& p, const VtpData& d) {
    try {
        write_vtp(p, d);
    } catch (const IoError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("base64 matches RFC 4648 test vectors", "[io]") {
    const std::pair<const char*, const char*> cases[] = {
        {"", ""}, {"f", "Zg=="}, {"fo", "Zm8="}, {"foo", "Zm9v"}, {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="},
        {"foobar", "Zm9vYmFy"}};
    for (const auto& [in, out] : cases) CHECK(base64_encode(in, std::strlen(in)) == out);
    const unsigned char high[] = {0xFB, 0xFF, 0xBF};
    CHECK(base64_encode(high, 3) == "+/+/");
}

TEST_CASE("write_vtp round trips points, cells and arrays bit-exactly", "[io]") {
    TempDir dir("vtk");
    const auto p = dir / "vtk/particles_0.vtp";
    const VtpData d = sample();
    write_vtp(p, d);
    CHECK(dem::io::test::entries_in(p.parent_path()) == 1); // no temporary left
    const std::string xml = slurp(p);

    const auto file = element(xml, "VTKFile");
    CHECK(file.at("type") == "PolyData");
    CHECK(file.at("byte_order") == "LittleEndian");
    CHECK(file.at("header_type") == "UInt32");
    const auto piece = element(xml, "Piece");
    CHECK(piece.at("NumberOfPoints") == "4");
    CHECK(piece.at("NumberOfVerts") == "4");
    CHECK(piece.at("NumberOfLines") == "2");
    CHECK(piece.at("NumberOfPolys") == "0");

    const auto field = arrays_in(xml, "FieldData");
    REQUIRE(field.count("TimeValue") == 1);
    CHECK(field.at("TimeValue").attr.at("NumberOfTuples") == "1");
    check_bits(values<double>(field.at("TimeValue")), {d.time});

    const auto pts = arrays_in(xml, "Points");
    REQUIRE(pts.size() == 1);
    const XmlArray& pa = pts.begin()->second;
    CHECK(pa.attr.at("type") == "Float64");
    CHECK(pa.attr.at("NumberOfComponents") == "3");
    std::vector<double> flat;
    for (const auto& q : d.points) flat.insert(flat.end(), {q.x(), q.y(), q.z()});
    check_bits(values<double>(pa), flat);

    const auto pd = arrays_in(xml, "PointData");
    REQUIRE(pd.size() == 5);
    check_bits(values<double>(pd.at("radius")), d.point_data[0].f64);
    CHECK(pd.at("velocity").attr.at("NumberOfComponents") == "3");
    check_bits(values<double>(pd.at("velocity")), d.point_data[1].f64);
    CHECK(pd.at("id").attr.at("type") == "Int64");
    CHECK(values<std::int64_t>(pd.at("id")) == d.point_data[2].i64);
    CHECK(pd.at("type").attr.at("type") == "Int32");
    CHECK(values<std::int32_t>(pd.at("type")) == d.point_data[3].i32);
    CHECK(pd.at("flag").attr.at("type") == "UInt8");
    CHECK(pd.at("flag").attr.at("NumberOfComponents") == "2");
    CHECK(values<std::uint8_t>(pd.at("flag")) == d.point_data[4].u8);

    // Cell data: one padded tuple per vertex cell, then one per line.
    const auto cd = arrays_in(xml, "CellData");
    const auto util = values<double>(cd.at("utilisation"));
    REQUIRE(util.size() == 6);
    for (int i = 0; i < 4; ++i) CHECK(std::isnan(util[i]));
    CHECK(bits(util[4]) == bits(0.25));
    CHECK(bits(util[5]) == bits(1.0 / 3.0));
    CHECK(values<std::int32_t>(cd.at("bond_id")) == std::vector<std::int32_t>{0, 0, 0, 0, 7, 8});

    const auto verts = arrays_in(xml, "Verts");
    CHECK(values<std::int64_t>(verts.at("connectivity")) == std::vector<std::int64_t>{0, 1, 2, 3});
    CHECK(values<std::int64_t>(verts.at("offsets")) == std::vector<std::int64_t>{1, 2, 3, 4});
    const auto lines = arrays_in(xml, "Lines");
    CHECK(values<std::int64_t>(lines.at("connectivity")) == std::vector<std::int64_t>{0, 1, 2, 3});
    CHECK(values<std::int64_t>(lines.at("offsets")) == std::vector<std::int64_t>{2, 4});
}

TEST_CASE("write_vtp cell data without lines is per vertex", "[io]") {
    TempDir dir("vtk");
    VtpData d;
    d.points = {{0, 0, 0}, {1, 0, 0}};
    d.cell_data.push_back(VtkArray::float64("c", 1, {5, 6}));
    d.point_data.push_back(VtkArray::float64("odd <name> & \"q\"", 1, {1, 2}));
    write_vtp(dir / "a.vtp", d);
    const std::string xml = slurp(dir / "a.vtp");
    CHECK(xml.find("Name=\"odd &lt;name&gt; &amp; &quot;q&quot;\"") != std::string::npos);
    CHECK(values<double>(arrays_in(xml, "CellData").at("c")) == std::vector<double>{5, 6});
    CHECK(element(xml, "Piece").at("NumberOfLines") == "0");

    // No vertex cells and no lines: no cells at all.
    d.point_vertices = false;
    d.cell_data.clear();
    write_vtp(dir / "b.vtp", d);
    const std::string xml_b = slurp(dir / "b.vtp");
    CHECK(element(xml_b, "Piece").at("NumberOfVerts") == "0");
    CHECK(values<std::int64_t>(arrays_in(xml_b, "Verts").at("offsets")).empty());

    // Empty snapshot is still valid.
    write_vtp(dir / "empty.vtp", VtpData{});
    CHECK(element(slurp(dir / "empty.vtp"), "Piece").at("NumberOfPoints") == "0");
}

TEST_CASE("write_vtp validates arrays and names them in errors", "[io]") {
    TempDir dir("vtk");
    const auto p = dir / "bad.vtp";
    VtpData d = sample();
    d.point_data[0].f64.pop_back();
    CHECK_THAT(error_of(p, d), Catch::Contains(p.string()) && Catch::Contains("'radius'") &&
                                   Catch::Contains("3 values, expected 1 x 4 = 4"));
    d = sample();
    d.point_data[1].components = 2; // 12 values are not 2 x 4
    CHECK_THAT(error_of(p, d), Catch::Contains("'velocity'"));
    d = sample();
    d.cell_data[1].i32.push_back(9);
    CHECK_THAT(error_of(p, d), Catch::Contains("cell array 'bond_id'") && Catch::Contains("expected 1 x 2"));
    d = sample();
    d.point_data[2].f64 = {1, 2, 3, 4}; // both i64 and f64 filled
    CHECK_THAT(error_of(p, d), Catch::Contains("'id'") && Catch::Contains("more than one"));
    d = sample();
    d.point_data[3].name = "radius";
    CHECK_THAT(error_of(p, d), Catch::Contains("duplicate point array 'radius'"));
    d = sample();
    d.point_data[0].components = 0;
    CHECK_THAT(error_of(p, d), Catch::Contains("'radius'"));
    d = sample();
    d.lines.push_back({3, 4});
    CHECK_THAT(error_of(p, d), Catch::Contains("line 2") && Catch::Contains("point 4"));
    d = sample();
    d.lines.clear();
    d.point_vertices = false;
    CHECK_THAT(error_of(p, d), Catch::Contains("'utilisation'") && Catch::Contains("no cells"));
    d = sample();
    d.time = std::nan("");
    CHECK_THAT(error_of(p, d), Catch::Contains("time"));
    CHECK_FALSE(std::filesystem::exists(p));
}

TEST_CASE("PvdSeries lists datasets in order and resumes", "[io]") {
    TempDir dir("vtk");
    const auto pvd = dir / "out/particles.pvd";
    auto entries_of = [&] {
        const std::string xml = slurp(pvd);
        std::vector<std::pair<std::string, std::string>> e;
        for (std::size_t at = xml.find("<DataSet"); at != std::string::npos; at = xml.find("<DataSet", at + 1)) {
            auto a = attributes(std::string_view(xml).substr(at, xml.find("/>", at) - at));
            e.emplace_back(a.at("timestep"), a.at("file"));
        }
        return e;
    };
    {
        PvdSeries s(pvd);
        s.add(0.0, "vtk/p_0.vtp");
        s.add(0.5, std::filesystem::path("vtk") / "p_1.vtp");
        s.add(1e-3, "vtk/p&2.vtp"); // order of calls, not of times
    }
    const std::string xml = slurp(pvd);
    CHECK(xml.find("type=\"Collection\"") != std::string::npos);
    CHECK(xml.find("file=\"vtk/p&amp;2.vtp\"") != std::string::npos);
    using E = std::vector<std::pair<std::string, std::string>>;
    CHECK(entries_of() == E{{"0", "vtk/p_0.vtp"}, {"0.5", "vtk/p_1.vtp"}, {"0.001", "vtk/p&amp;2.vtp"}});
    CHECK(dem::io::test::entries_in(pvd.parent_path()) == 1);

    {
        PvdSeries s(pvd, true);
        REQUIRE(s.entries().size() == 3);
        CHECK(s.entries()[2].file == "vtk/p&2.vtp");
        CHECK(s.entries()[2].time == 1e-3);
        s.drop_after(0.1);
        CHECK(entries_of() == E{{"0", "vtk/p_0.vtp"}, {"0.001", "vtk/p&amp;2.vtp"}});
        s.add(0.2, "vtk/p_3.vtp");
    }
    CHECK(entries_of().size() == 3);
    CHECK(entries_of().back() == std::pair<std::string, std::string>{"0.2", "vtk/p_3.vtp"});

    {
        PvdSeries s(pvd); // a fresh run starts over
        CHECK(s.entries().empty());
        s.add(0.0, "a.vtp");
    }
    CHECK(entries_of() == E{{"0", "a.vtp"}});
    {   // A restart at a time read from an OpenFOAM folder name keeps the frame of
        // that time, stored as 3 x 1.1025e-05 (a few ulp above 3.3075e-05).
        PvdSeries s(pvd);
        const double dt = 1.1025e-05;
        for (int k = 1; k <= 4; ++k) s.add(k * dt, "f" + std::to_string(k) + ".vtp");
        REQUIRE(3 * dt != 3.3075e-05);
        s.drop_after(3.3075e-05);
        CHECK(s.entries().size() == 3);
        CHECK(s.entries().back().file == "f3.vtp");
    }
    PvdSeries s(pvd);
    CHECK_THROWS_AS(s.add(std::nan(""), "x.vtp"), IoError);
}

TEST_CASE("write_vtp writes named text lists as FieldData String arrays", "[io]") {
    TempDir dir("vtk_strings");
    const auto p = dir / "names.vtp";
    VtpData d = sample();
    d.field_strings.push_back({"material_names", {"shell", "flesh", "stainless_steel"}});
    d.field_strings.push_back({"empty", {}});
    write_vtp(p, d);
    const std::string xml = slurp(p);
    // As VTK writes text in ascii: each string's character codes, then 0.
    const std::string tag = "<DataArray type=\"String\" Name=\"material_names\" NumberOfTuples=\"3\" format=\"ascii\">";
    const std::size_t at = xml.find(tag);
    REQUIRE(at != std::string::npos);
    CHECK(at > xml.find("<FieldData>"));
    CHECK(at < xml.find("</FieldData>"));
    std::istringstream codes(xml.substr(at + tag.size(), xml.find("</DataArray>", at) - at - tag.size()));
    std::vector<std::string> got(1);
    for (int c; codes >> c;) {
        if (c == 0) got.emplace_back();
        else got.back() += static_cast<char>(c);
    }
    got.pop_back();  // after the last 0
    CHECK(got == std::vector<std::string>{"shell", "flesh", "stainless_steel"});
    CHECK(xml.find("Name=\"empty\" NumberOfTuples=\"0\"") != std::string::npos);
    // The binary arrays are unchanged by it.
    check_bits(values<double>(arrays_in(xml, "PointData").at("radius")), d.point_data[0].f64);

    VtpData bad = sample();
    bad.field_strings.push_back({"names", {std::string("a\0b", 3)}});
    CHECK_THAT(error_of(dir / "bad.vtp", bad), Catch::Contains("field 'names': a text value holds a NUL"));
}
