// The clam builder: closure of the shell layer, density and overlap
// targets, determinism, and the model and STL round trips.
#include "clam_fixture.hpp"

#include "dem/clam/geometry.hpp"
#include "dem/clam/model.hpp"
#include "dem/io/stl.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace dem;

TEST_CASE("Parametric shell surface is closed, outward and has the requested size", "[clam]")
{
    clam::ShellShape s;
    const auto m = clam::parametric_surface(s, 4);
    REQUIRE(io::mesh_is_closed(m));
    const Vec3 lo = io::mesh_bbox_min(m), hi = io::mesh_bbox_max(m);
    // The shear moves the outline a little; length, height and width hold to 2%.
    CHECK((hi - lo).x() == Approx(s.length).epsilon(0.02));
    CHECK((hi - lo).z() == Approx(s.height).epsilon(0.02));
    CHECK((hi - lo).y() == Approx(s.width).epsilon(0.02));
    // Volume: positive (outward normals) and inside the superellipsoid bounds.
    const double V = io::mesh_volume(m);
    CHECK(V > 0.45 * s.length * s.height * s.width);
    CHECK(V < 0.75 * s.length * s.height * s.width);
    // Signed depth: the centre is inside at about the half width; far points are outside.
    const clam::SurfaceDepth d(m);
    CHECK(d.inside(Vec3(0, 0, 0)));
    CHECK_FALSE(d.inside(Vec3(0, 0, s.height)));
    CHECK(d.depth(Vec3(0, 0, 0)) == Approx(0.5 * s.width).epsilon(0.03));
    CHECK(d.depth(Vec3(0, s.width, 0)) < 0);
}

TEST_CASE("Clam build reaches the density and overlap targets", "[clam]")
{
    const auto& c = test::small_clam();
    const auto& r = c.report;
    const auto s = test::small_clam_settings();
    REQUIRE(r.converged);
    CHECK(r.shell > 100);
    CHECK(r.flesh > 100);
    CHECK(r.shell + r.flesh == c.model.size());
    CHECK(std::abs(r.bulk_density - s.target_bulk_density) <= 0.02 * s.target_bulk_density);
    CHECK(r.overlap_ratio < 0.005);
    // Bonds of all three types exist (the layers touch).
    CHECK(r.bonds_shell_shell > 0);
    CHECK(r.bonds_shell_flesh > 0);
    CHECK(r.bonds_flesh_flesh > 0);
    // Every shell particle has one of the three regions; flesh has none.
    CHECK(r.region_count[0] + r.region_count[1] + r.region_count[2] == r.shell);
    for (std::size_t i = 0; i < c.model.size(); ++i) CHECK((c.model.material[i] == 0) == (c.model.region[i] >= 0));
    // Mass = sum of the particle masses.
    double m = 0;
    for (std::size_t i = 0; i < c.model.size(); ++i)
        m += (c.model.material[i] == 0 ? s.shell_density : s.flesh_density) * 4.0 / 3.0 * pi * std::pow(c.model.radius[i], 3);
    CHECK(r.mass == Approx(m).epsilon(1e-12));
}

TEST_CASE("No flesh particle can be reached from outside without crossing the shell", "[clam]")
{
    const auto& c = test::small_clam();
    const clam::SurfaceDepth outer(c.outer);
    const double probe = test::small_clam_settings().contact_radius_factor * test::small_clam_settings().flesh_radius;
    const std::vector<Vec3> dirs = clam::lattice_directions();
    REQUIRE(dirs.size() == 26);
    // Closure: no flesh particle's contact sphere can leave along its
    // shortest way out or any of the 26 lattice directions without meeting a
    // shell contact sphere; the builder's report says the same.
    const auto shortest = clam::unshielded_flesh(c.model, outer, {}, probe);
    const auto oblique = clam::unshielded_flesh(c.model, outer, dirs, probe);
    INFO(shortest.size() << " and " << oblique.size() << " of " << c.report.flesh << " flesh particles reachable");
    CHECK(shortest.empty());
    CHECK(oblique.empty());
    CHECK(c.report.closed);
    CHECK(c.report.reachable_any == 0);
    CHECK(c.report.closure_probe == Approx(probe).epsilon(1e-12));
    // Point rays (probe 0) are stricter; a random two-layer shell lets a
    // few through (dem/README.md, "Closure of the shell"). Measured, so a
    // regression shows: the report agrees with a direct count.
    const auto point_shortest = clam::unshielded_flesh(c.model, outer, {}, 0.0);
    const auto point_oblique = clam::unshielded_flesh(c.model, outer, dirs, 0.0);
    INFO(point_shortest.size() << " and " << point_oblique.size() << " flesh particles reachable by point rays");
    CHECK(point_shortest.size() == c.report.reachable_point_shortest);
    CHECK(point_shortest.size() <= c.report.flesh / 20);
    CHECK(point_oblique.size() < c.report.flesh / 10);
    // A larger probe is blocked at least as often: the counts fall with it.
    CHECK(clam::unshielded_flesh(c.model, outer, dirs, 0.5 * probe).size() <= point_oblique.size());
    // The test can fail: without the outer half of the shell, flesh
    // particles get out even with their contact sphere as the probe.
    clam::ClamModel thin = c.model;
    for (std::size_t i = 0; i < thin.size(); ++i)
        if (thin.material[i] == 0 && outer.depth(thin.x[i]) < 0.5 * test::small_clam_settings().shell_thickness)
            thin.x[i] = Vec3(1, 1, 1);  // moved far away
    CHECK(!clam::unshielded_flesh(thin, outer, {}, probe).empty());
    // A shell sphere directly in the way blocks a ray; one beside it by more
    // than r_c + probe does not.
    clam::ClamModel two;
    two.material_names = {"shell", "flesh"};
    two.id = {1, 2};
    two.material = {1, 0};
    two.region = {clam::flesh_region, 0};
    two.surface = {0, 0};
    two.x = {Vec3(0, 0, 0), Vec3(0, 0, 4e-3)};
    two.radius = {0.4e-3, 0.6e-3};
    two.contact_radius = {0.44e-3, 0.66e-3};
    CHECK(clam::unshielded_flesh(two, outer, {Vec3(0, 0, 1)}, 0.0).empty());
    two.x[1] = Vec3(0.70e-3, 0, 4e-3);  // 0.70 mm beside the ray: open to a point, shut to a 0.05 mm probe
    CHECK(clam::unshielded_flesh(two, outer, {Vec3(0, 0, 1)}, 0.0).size() == 1);
    CHECK(clam::unshielded_flesh(two, outer, {Vec3(0, 0, 1)}, 0.05e-3).empty());
    CHECK_THROWS_AS(clam::unshielded_flesh(two, outer, {Vec3(0, 0, 1)}, -1.0), InputError);
}

TEST_CASE("The same seed gives the same clam; another seed another", "[clam]")
{
    const auto& a = test::small_clam();
    clam::BuildReport r;
    io::TriangleMesh outer;
    const auto b = clam::build_clam(test::small_clam_settings(), r, outer);
    REQUIRE(b.size() == a.model.size());
    for (std::size_t i = 0; i < b.size(); ++i) REQUIRE(b.x[i] == a.model.x[i]);
    const auto c = clam::build_clam(test::small_clam_settings(8), r, outer);
    bool differs = c.size() != a.model.size();
    for (std::size_t i = 0; !differs && i < c.size(); ++i) differs = c.x[i] != a.model.x[i];
    CHECK(differs);
}

TEST_CASE("Clam model and outer surface survive a write and read", "[clam]")
{
    const auto& c = test::small_clam();
    const auto dir = std::filesystem::temp_directory_path() / "clamdem_test_model";
    std::filesystem::remove_all(dir);
    clam::write_model(dir, c.model);
    io::write_stl_ascii(dir / c.model.outer_surface_file, c.outer);
    const auto m = clam::read_model(dir);
    REQUIRE(m.size() == c.model.size());
    for (std::size_t i = 0; i < m.size(); ++i) {
        REQUIRE(m.x[i] == c.model.x[i]);
        REQUIRE(m.radius[i] == c.model.radius[i]);
        REQUIRE(m.region[i] == c.model.region[i]);
        REQUIRE(m.surface[i] == c.model.surface[i]);
        REQUIRE(m.material_names[m.material[i]] == c.model.material_names[c.model.material[i]]);
    }
    CHECK(m.mass == c.model.mass);
    const auto stl = io::read_stl(dir / c.model.outer_surface_file);
    CHECK(io::mesh_is_closed(stl));
    CHECK(io::mesh_volume(stl) == Approx(io::mesh_volume(c.outer)).epsilon(1e-12));
    // A model file with a wrong count is refused, naming the file.
    {
        std::string text;
        {
            std::ifstream in(dir / "model.yaml");
            std::stringstream ss;
            ss << in.rdbuf();
            text = ss.str();
        }
        const auto pos = text.find("count: ");
        REQUIRE(pos != std::string::npos);
        text.replace(pos, text.find('\n', pos) - pos, "count: 3");
        std::ofstream(dir / "model.yaml") << text;
        CHECK_THROWS_WITH(clam::read_model(dir), Catch::Contains("model.yaml") && Catch::Contains("count"));
    }
    {
        // A torn row of particles.csv: bad input (InputError, exit 3), named
        // by file and line.
        std::ofstream(dir / "particles.csv", std::ios::app) << "1,shell,0\n";
        CHECK_THROWS_AS(clam::read_model(dir), InputError);
        CHECK_THROWS_WITH(clam::read_model(dir), Catch::Contains("particles.csv:") && Catch::Contains("row has 3 fields"));
    }
    std::filesystem::remove_all(dir);
}
