#include "dem/io/errors.hpp"
#include "dem/io/stl.hpp"

#include "io_test_util.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace dem::io;
using dem::io::test::slurp;
using dem::io::test::spit;
using dem::io::test::TempDir;

namespace {

// Unit cube [0,1]^3, outward counter-clockwise facets.
TriangleMesh unit_cube() {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
}

// Icosahedron subdivided `levels` times and pushed onto the unit sphere.
TriangleMesh icosphere(int levels) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    TriangleMesh m;
    for (const auto& v : std::vector<Eigen::Vector3d>{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                                      {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                                      {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}})
        m.vertices.push_back(v.normalized());
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            const auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
            const int id = static_cast<int>(m.vertices.size()) - 1;
            mid[key] = id;
            return id;
        };
        std::vector<std::array<int, 3>> next;
        for (const auto& f : m.triangles) {
            const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
            next.push_back({f[0], a, c});
            next.push_back({f[1], b, a});
            next.push_back({f[2], c, b});
            next.push_back({a, b, c});
        }
        m.triangles = std::move(next);
    }
    return m;
}

std::string error_of(const std::filesystem::path& p) {
    try {
        read_stl(p);
    } catch (const IoError& e) {
        return e.what();
    }
    return "no error";
}

std::string facet(const char* a, const char* b, const char* c) {
    return std::string("facet normal 0 0 0\nouter loop\nvertex ") + a + "\nvertex " + b + "\nvertex " + c +
           "\nendloop\nendfacet\n";
}

} // namespace

TEST_CASE("STL unit cube round trip in both formats", "[io]") {
    TempDir dir("stl");
    const TriangleMesh cube = unit_cube();
    REQUIRE(mesh_is_closed(cube));
    REQUIRE(mesh_volume(cube) == Approx(1.0).margin(1e-15));
    write_stl_ascii(dir / "cube_a.stl", cube, "cube");
    write_stl_binary(dir / "cube_b.stl", cube, "cube");
    CHECK(std::filesystem::file_size(dir / "cube_b.stl") == 84 + 50 * 12);
    for (const char* name : {"cube_a.stl", "cube_b.stl"}) {
        INFO(name);
        StlReadInfo info;
        const TriangleMesh m = read_stl(dir / name, &info);
        CHECK(info.binary == (name[5] == 'b'));
        CHECK(info.name == "cube");
        CHECK(info.triangles_in_file == 12);
        CHECK(info.degenerate_dropped == 0);
        CHECK(info.vertices_welded == 36 - 8);
        CHECK(m.vertices.size() == 8);
        CHECK(m.triangles.size() == 12);
        CHECK(std::abs(mesh_volume(m) - 1.0) < 1e-12);
        CHECK(mesh_is_closed(m));
        CHECK(mesh_bbox_min(m) == Eigen::Vector3d::Zero());
        CHECK(mesh_bbox_max(m) == Eigen::Vector3d::Ones());
    }
}

TEST_CASE("STL icosphere round trip in both formats", "[io]") {
    TempDir dir("stl");
    const TriangleMesh s = icosphere(3);
    REQUIRE(s.triangles.size() == 1280);
    REQUIRE(mesh_is_closed(s));
    const double v0 = mesh_volume(s);
    REQUIRE(v0 > 0.95 * 4.0 / 3.0 * 3.141592653589793);
    REQUIRE(v0 < 4.0 / 3.0 * 3.141592653589793);

    write_stl_ascii(dir / "s.stl", s, "sphere");
    const TriangleMesh a = read_stl(dir / "s.stl");
    CHECK(a.vertices.size() == s.vertices.size());
    CHECK(a.triangles.size() == s.triangles.size());
    CHECK(mesh_is_closed(a));
    CHECK(std::abs(mesh_volume(a) - v0) < 1e-12 * v0); // 17 digits: exact
    // Same vertex positions (first-use order may differ from the original).
    CHECK(mesh_bbox_min(a) == mesh_bbox_min(s));

    write_stl_binary(dir / "s.stlb", s, "sphere");
    StlReadInfo info;
    const TriangleMesh b = read_stl(dir / "s.stlb", &info);
    CHECK(info.binary);
    CHECK(b.vertices.size() == s.vertices.size());
    CHECK(b.triangles.size() == s.triangles.size());
    CHECK(mesh_is_closed(b));
    CHECK(std::abs(mesh_volume(b) - v0) < 1e-6 * v0); // float32 coordinates
}

TEST_CASE("STL binary whose header starts with 'solid' is read as binary", "[io]") {
    TempDir dir("stl");
    const auto p = dir / "solidworks.stl";
    write_stl_binary(p, unit_cube(), "solid cube");
    std::string bytes = slurp(p);
    CHECK(bytes.rfind("solid", 0) != 0); // the writer avoids the trap itself
    // Force the trap, as some exporters do.
    bytes.replace(0, 12, "solid cube  ");
    spit(p, bytes);
    StlReadInfo info;
    const TriangleMesh m = read_stl(p, &info);
    CHECK(info.binary);
    CHECK(info.name.rfind("solid cube", 0) == 0);
    CHECK(m.triangles.size() == 12);
    CHECK(mesh_is_closed(m));
}

TEST_CASE("STL truncated binary names the file and the triangle", "[io]") {
    TempDir dir("stl");
    const auto p = dir / "cut.stl";
    write_stl_binary(p, unit_cube(), "solid cube");
    std::string bytes = slurp(p);
    bytes.resize(84 + 50 * 5 + 20);
    spit(p, bytes);
    const std::string msg = error_of(p);
    CHECK_THAT(msg, Catch::Contains(p.string()) && Catch::Contains("truncated in triangle 5") &&
                        Catch::Contains("12 triangles"));

    // Also when the header starts with "solid".
    bytes.replace(0, 5, "solid");
    spit(p, bytes);
    CHECK_THAT(error_of(p), Catch::Contains("truncated in triangle 5"));

    bytes = slurp(dir / "cut.stl");
    bytes.resize(40);
    spit(p, bytes);
    CHECK_THAT(error_of(p), Catch::Contains(p.string()) && Catch::Contains("not an STL"));
}

TEST_CASE("STL malformed ASCII names the file and the line", "[io]") {
    TempDir dir("stl");
    const auto p = dir / "bad.stl";
    spit(p, "solid bad part\n" + facet("0 0 0", "1 0 0", "0 1 0") +
                "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 zero\n");
    CHECK_THAT(error_of(p), Catch::StartsWith(p.string() + ":12:") && Catch::Contains("'zero'"));

    spit(p, "solid x\nfacet normal 0 0 1\n outer loop\n  vertx 0 0 0\n");
    CHECK_THAT(error_of(p), Catch::StartsWith(p.string() + ":4:") && Catch::Contains("expected 'vertex'"));

    spit(p, "solid x\n" + facet("0 0 0", "1 0 0", "0 1 0"));
    CHECK_THAT(error_of(p), Catch::StartsWith(p.string() + ":8:") && Catch::Contains("end of file"));

    spit(p, "solid x\n" + facet("0 0 0", "1 0 0", "0 1 inf") + "endsolid x\n");
    CHECK_THAT(error_of(p), Catch::StartsWith(p.string() + ":6:") && Catch::Contains("non-finite"));

    CHECK_THAT(error_of(dir / "missing.stl"), Catch::Contains("missing.stl"));
}

TEST_CASE("STL ASCII accepts case, several solids and nameless solids", "[io]") {
    TempDir dir("stl");
    const auto p = dir / "multi.stl";
    std::string s = "  SOLID first part\n" + facet("0 0 0", "1 0 0", "0 1 0") + "endsolid first part\nsolid\n" +
                    facet("1 0 0", "1 1 0", "0 1 0") + "ENDSOLID\n";
    spit(p, s);
    const TriangleMesh m = read_stl(p);
    CHECK(m.triangles.size() == 2);
    CHECK(m.vertices.size() == 4); // shared edge welded
    CHECK_FALSE(mesh_is_closed(m));
}

TEST_CASE("STL welding tolerance and degenerate facets", "[io]") {
    TempDir dir("stl");
    const auto p = dir / "w.stl";
    // Second facet's copy of the shared edge is off by 1e-12 (welded) ...
    spit(p, "solid w\n" + facet("0 0 0", "1 0 0", "0 1 0") + facet("1.000000000001 0 0", "1 1 0", "0 1 0") +
                "endsolid w\n");
    CHECK(read_stl(p).vertices.size() == 4);
    // ... or by 1e-6 (kept apart: above 1e-9 of the diagonal).
    spit(p, "solid w\n" + facet("0 0 0", "1 0 0", "0 1 0") + facet("1.000001 0 0", "1 1 0", "0 1 0") +
                "endsolid w\n");
    CHECK(read_stl(p).vertices.size() == 5);

    // A cube plus a facet collapsed by welding and a collinear one.
    const TriangleMesh cube = unit_cube();
    write_stl_ascii(p, cube, "c");
    std::string text = slurp(p);
    text.insert(text.rfind("endsolid"), facet("0 0 0", "1e-13 0 0", "0 0 1") + facet("0 0 0", "0.5 0.5 0.5", "1 1 1"));
    spit(p, text);
    StlReadInfo info;
    const TriangleMesh m = read_stl(p, &info);
    CHECK(info.triangles_in_file == 14);
    CHECK(info.degenerate_dropped == 2);
    CHECK(m.triangles.size() == 12);
    CHECK(m.vertices.size() == 8); // the collinear facet's midpoint is not kept
    CHECK(mesh_is_closed(m));
    CHECK(std::abs(mesh_volume(m) - 1.0) < 1e-12);
}

TEST_CASE("Mesh utilities detect open and misoriented meshes", "[io]") {
    TriangleMesh cube = unit_cube();
    TriangleMesh open = cube;
    open.triangles.pop_back();
    CHECK_FALSE(mesh_is_closed(open));

    TriangleMesh flipped_one = cube;
    std::swap(flipped_one.triangles[3][1], flipped_one.triangles[3][2]);
    CHECK_FALSE(mesh_is_closed(flipped_one));

    TriangleMesh inside_out = cube;
    for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
    CHECK(mesh_is_closed(inside_out));
    CHECK(mesh_volume(inside_out) == Approx(-1.0).margin(1e-15));

    TriangleMesh doubled = cube; // two cubes sharing every edge: not manifold
    doubled.triangles.insert(doubled.triangles.end(), cube.triangles.begin(), cube.triangles.end());
    CHECK_FALSE(mesh_is_closed(doubled));

    // Far from the origin the volume must not lose its digits.
    TriangleMesh far = cube;
    const Eigen::Vector3d offset(1e6 + 0.1, -2e6 + 0.3, 3e6 + 0.7);
    for (auto& v : far.vertices) v += offset;
    // Rounding the shifted corners changes the true volume by ~1e-10; the
    // formula about the origin would be off by ~1e2.
    CHECK(std::abs(mesh_volume(far) - 1.0) < 1e-8);
    CHECK(mesh_bbox_min(far) == offset);

    CHECK_FALSE(mesh_is_closed(TriangleMesh{}));
    CHECK(mesh_volume(TriangleMesh{}) == 0.0);
    CHECK_THROWS_AS(mesh_bbox_min(TriangleMesh{}), IoError);
    TriangleMesh bad = cube;
    bad.triangles[0][0] = 8;
    CHECK_THROWS_AS(mesh_is_closed(bad), IoError);
    TempDir dir("stl");
    CHECK_THROWS_WITH(write_stl_binary(dir / "bad.stl", bad), Catch::Contains("triangle 0"));
}
