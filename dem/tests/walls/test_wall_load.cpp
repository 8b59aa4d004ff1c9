// Wall load history: a sphere resting on a plane under gravity loads the
// wall with F = m g and, about the wall's reference point, T = (x_c - x_p) x F;
// `clamdem run` writes the same numbers into series.csv.
#include "../support.hpp"
#include "dem/io/csv.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>

using namespace dem;

namespace {

constexpr double r = 1e-3, rho = 2600, G = 1e8, nu = 0.3, g = 9.81;
const Vec3 plane_point(0.02, -0.01, 0.0);
const Vec3 centre_xy(3.3e-3, 1.7e-3, 0.0);

double mass() { return rho * 4.0 / 3.0 * pi * r * r * r; }

// Hertz equilibrium overlap on the plane: m g = 4/3 E* sqrt(r) delta^3/2.
double overlap_at_rest()
{
    const double E = 2 * G * (1 + nu);
    const double E_star = 1.0 / (2 * (1 - nu * nu) / E);
    return std::pow(mass() * g / (4.0 / 3.0 * E_star * std::sqrt(r)), 2.0 / 3.0);
}

Vec3 expected_force() { return Vec3(0, 0, -mass() * g); }  // on the wall
Vec3 expected_torque() { return (centre_xy - plane_point).cross(expected_force()); }

}  // namespace

TEST_CASE("A resting sphere loads its wall with m g and the torque r x F", "[walls]")
{
    Simulation s;
    test::one_material(s, rho, G, nu, 0.3, 0.5, 0.0);
    s.particles.add(1, 0, centre_xy + Vec3(0, 0, r - overlap_at_rest()), r, r);
    s.planes.push_back(PlaneWall{"floor", 1, plane_point, Vec3(0, 0, 1), Vec3::Zero()});
    s.settings.gravity = Vec3(0, 0, -g);
    s.settings.time_step = 1e-7;
    s.initialise();
    for (int k = 0; k < 5000; ++k) s.step();
    const WallLoad& L = s.wall_loads()[0];
    const Vec3 F = expected_force(), T = expected_torque();
    CHECK(L.force.z() == Approx(F.z()).epsilon(1e-9));
    CHECK(std::fabs(L.force.x()) + std::fabs(L.force.y()) < 1e-12 * std::fabs(F.z()));
    CHECK(L.torque.x() == Approx(T.x()).epsilon(1e-9));
    CHECK(L.torque.y() == Approx(T.y()).epsilon(1e-9));
    CHECK(std::fabs(L.torque.z()) < 1e-12 * T.norm());
    CHECK(s.particles.v[0].norm() < 1e-9);  // it is at rest
}

#ifdef CLAMDEM_EXE
TEST_CASE("clamdem run writes the wall force and torque into series.csv", "[walls][io]")
{
    const auto dir = std::filesystem::temp_directory_path() / "clamdem_test_wall_series";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    {
        std::ofstream p(dir / "sphere.csv");
        p << std::setprecision(17) << "id,material,x,y,z,radius,body\n1,m," << centre_xy.x() << ',' << centre_xy.y()
          << ',' << r - overlap_at_rest() << ',' << r << ",4\n";
    }
    std::ofstream(dir / "case.yaml") << R"(materials:
  m: {density: 2600, shear_modulus: 1e8, poisson_ratio: 0.3}
  steel: {density: 7800, shear_modulus: 1e8, poisson_ratio: 0.3}
interactions:
  - {pair: [m, m], restitution: 0.3, static_friction: 0.5, rolling_friction: 0}
  - {pair: [m, steel], restitution: 0.3, static_friction: 0.5, rolling_friction: 0}
particles: {file: sphere.csv}
walls:
  - {name: floor, type: plane, material: steel, point: [0.02, -0.01, 0], normal: [0, 0, 1]}
gravity: [0, 0, -9.81]
time: {step: 1e-7, end: 2e-4}
output: {directory: out, vtk_interval: 1e-4, csv_interval: 1e-5}
threads: 1
)";
    const std::string cmd = std::string("\"") + CLAMDEM_EXE + "\" run \"" + (dir / "case.yaml").string() + "\" > \""
                            + (dir / "log.txt").string() + "\" 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const auto rows = io::read_csv(dir / "out" / "series.csv");
    REQUIRE(rows.size() > 10);
    std::map<std::string, std::size_t> col;
    for (std::size_t k = 0; k < rows[0].size(); ++k) col[rows[0][k]] = k;
    for (const char* c : {"floor_Fx_N", "floor_Fy_N", "floor_Fz_N", "floor_Tx_Nm", "floor_Ty_Nm", "floor_Tz_Nm"})
        REQUIRE(col.count(c));
    const auto& last = rows.back();
    auto at = [&](const char* c) { return std::stod(last.at(col.at(c))); };
    const Vec3 F = expected_force(), T = expected_torque();
    CHECK(at("time_s") == Approx(2e-4));
    CHECK(at("floor_Fz_N") == Approx(F.z()).epsilon(1e-9));
    CHECK(std::fabs(at("floor_Fx_N")) + std::fabs(at("floor_Fy_N")) < 1e-12 * std::fabs(F.z()));
    CHECK(at("floor_Tx_Nm") == Approx(T.x()).epsilon(1e-9));
    CHECK(at("floor_Ty_Nm") == Approx(T.y()).epsilon(1e-9));
    CHECK(std::fabs(at("floor_Tz_Nm")) < 1e-12 * T.norm());
    // The particle output carries the body tag.
    bool found = false;
    for (const auto& e : std::filesystem::directory_iterator(dir / "out" / "vtk")) {
        if (e.path().filename().string().rfind("particles_", 0) != 0) continue;
        std::ifstream in(e.path());
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        found = found || text.find("Name=\"body\"") != std::string::npos;
    }
    CHECK(found);
    std::filesystem::remove_all(dir);
}
#endif
