// Triangle-mesh walls against planes and against Hertz theory: a flat
// two-triangle mesh gives the plane's force history (on a face, on the
// shared edge, on shared vertices, sliding across the edge); the same from
// ASCII and binary STL through the case file; a moving mesh transfers the
// right momentum; a sphere on a convex edge or corner of a box bounces as
// Hertz says for R* = r, with one contact, not two.
#include "../support.hpp"
#include "dem/io/config.hpp"
#include "dem/io/stl.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace dem;

namespace {

constexpr double r = 1e-3;

struct History {
    std::vector<Vec3> f, t, wf, wt;  // particle force and torque, wall force and torque
    Vec3 x, v, w;
};

History run(Simulation& s, int steps)
{
    History h;
    for (int k = 0; k < steps; ++k) {
        s.step();
        h.f.push_back(s.particles.f[0]);
        h.t.push_back(s.particles.torque[0]);
        h.wf.push_back(s.wall_loads()[0].force);
        h.wt.push_back(s.wall_loads()[0].torque);
    }
    h.x = s.particles.x[0];
    h.v = s.particles.v[0];
    h.w = s.particles.omega[0];
    return h;
}

// max_k |a_k - b_k| / scale, scale = max_k |b_k| unless given
double rel_diff(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double scale = 0)
{
    REQUIRE(a.size() == b.size());
    double d = 0, m = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        d = std::max(d, (a[k] - b[k]).norm());
        m = std::max(m, b[k].norm());
    }
    if (scale == 0) scale = m;
    REQUIRE(scale > 0);
    return d / scale;
}

// One sphere (material 0) over the wall z = zw, frictional, damped, with
// rolling friction, falling at 0.5 m/s.
Simulation sphere(const Vec3& x0, const Vec3& v0, const Vec3& w0)
{
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, 0.1);
    s.settings.rolling_law = "constant_directional_torque";
    s.particles.add(1, 0, x0, r, r);
    s.particles.v[0] = v0;
    s.particles.omega[0] = w0;
    s.settings.time_step = 1e-7;
    return s;
}

// The square [cx - L, cx + L] x [cy - L, cy + L] at height zw as two
// triangles sharing the diagonal v0-v2 (on the line x - cx = y - cy), or
// as a fan of four around its centre vertex.
MeshWall square(double cx, double cy, double zw, double L, bool fan = false)
{
    MeshWall m;
    m.name = "mesh";
    m.material = 1;
    m.vertices0 = {Vec3(cx - L, cy - L, zw), Vec3(cx + L, cy - L, zw), Vec3(cx + L, cy + L, zw),
                   Vec3(cx - L, cy + L, zw)};
    if (fan) {
        m.vertices0.push_back(Vec3(cx, cy, zw));
        m.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    } else {
        m.triangles = {{0, 1, 2}, {0, 2, 3}};
    }
    m.centre0 = Vec3(cx, cy, zw);
    return m;
}

// Drops the same sphere on a plane and on a mesh and compares the histories.
void compare_with_plane(const MeshWall& mesh, const Vec3& x0, const Vec3& v0, const Vec3& w0, int steps)
{
    Simulation a = sphere(x0, v0, w0);
    a.planes.push_back(PlaneWall{"plane", 1, mesh.centre0, Vec3(0, 0, 1), Vec3::Zero()});
    Simulation b = sphere(x0, v0, w0);
    b.meshes.push_back(mesh);
    a.initialise();
    b.initialise();
    const History ha = run(a, steps), hb = run(b, steps);
    double peak = 0;
    for (const auto& f : ha.wf) peak = std::max(peak, f.norm());
    REQUIRE(peak > 1e3 * a.particles.mass[0] * 9.81);  // a real impact, not gravity alone
    // Torques are compared on the scale peak force x radius (they vanish in
    // a vertical drop); the wall torque is about the same point for both.
    const double tscale = peak * r;
    CHECK(rel_diff(hb.f, ha.f) < 1e-12);
    CHECK(rel_diff(hb.t, ha.t, tscale) < 1e-12);
    CHECK(rel_diff(hb.wf, ha.wf) < 1e-12);
    CHECK(rel_diff(hb.wt, ha.wt, tscale) < 1e-12);
    CHECK((hb.v - ha.v).norm() < 1e-12 * ha.v.norm());
    CHECK((hb.w - ha.w).norm() < 1e-12 * (ha.w.norm() + ha.v.norm() / r));
    // It bounced: restitution 0.5 of the normal speed.
    CHECK(ha.v.z() == Approx(-0.5 * v0.z()).epsilon(0.02));
    // The contact energy is accounted in the same way.
    CHECK(b.energies().dissipated == Approx(a.energies().dissipated).epsilon(1e-10));
}

}  // namespace

TEST_CASE("A flat two-triangle mesh gives the plane's force history", "[walls][mesh]")
{
    const double cx = 1.1e-3, cy = -0.37e-3, zw = 0.1234e-3, L = 5e-3;
    const double z0 = zw + r + 1e-6;
    const Vec3 v0(0, 0, -0.5);
    SECTION("on a face") { compare_with_plane(square(cx, cy, zw, L), Vec3(cx + 1.7e-3, cy - 0.9e-3, z0), v0, Vec3::Zero(), 1200); }
    SECTION("exactly on the shared diagonal edge")
    {
        compare_with_plane(square(cx, cy, zw, L), Vec3(cx + 0.813e-3, cy + 0.813e-3, z0), v0, Vec3::Zero(), 1200);
    }
    SECTION("on the shared corner vertex of both triangles")
    {
        compare_with_plane(square(cx, cy, zw, L), Vec3(cx + L, cy + L, z0), v0, Vec3::Zero(), 1200);
    }
    SECTION("on the centre vertex shared by four triangles")
    {
        compare_with_plane(square(cx, cy, zw, L, true), Vec3(cx, cy, z0), v0, Vec3::Zero(), 1200);
    }
    SECTION("sliding and spinning across the diagonal: the history moves with the contact")
    {
        // It crosses the diagonal about half-way through the contact.
        compare_with_plane(square(cx, cy, zw, L), Vec3(cx - 10e-6, cy, z0), Vec3(0.3, 0, -0.5), Vec3(0, 0, 40), 1200);
        // and over the centre vertex of the fan, diagonally
        compare_with_plane(square(cx, cy, zw, L, true), Vec3(cx - 7e-6, cy - 7e-6, z0), Vec3(0.2, 0.2, -0.5),
                           Vec3(100, -50, 0), 1200);
    }
}

TEST_CASE("A mesh from ASCII or binary STL in a case file gives the plane's result", "[walls][mesh][io]")
{
    const auto dir = std::filesystem::temp_directory_path() / "clamdem_test_stl_wall";
    std::filesystem::create_directories(dir);
    // Coordinates that float32 (binary STL) holds exactly.
    const double L = 0.0078125, c = 0.0009765625;
    const MeshWall sq = square(0, 0, 0, L);
    io::TriangleMesh tm;
    tm.vertices = sq.vertices0;
    tm.triangles = sq.triangles;
    io::write_stl_ascii(dir / "floor_ascii.stl", tm);
    io::write_stl_binary(dir / "floor_binary.stl", tm);
    auto write_case = [&](const std::string& name, const std::string& wall) {
        std::ofstream(dir / name) << R"(materials:
  m: {density: 2600, shear_modulus: 1e8, poisson_ratio: 0.3}
  wall: {density: 7800, shear_modulus: 1e8, poisson_ratio: 0.3}
interactions:
  - {pair: [m, m], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.1}
  - {pair: [m, wall], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.1}
contact: {rolling: constant_directional_torque}
particles:
  file: one.csv
walls:
  - )" << wall << R"(
time: {step: 1e-7, end: 1e-4}
)";
    };
    std::ofstream(dir / "one.csv") << "id,material,x,y,z,radius,vx,vy,vz\n1,m,"
                                   << c - 10e-6 << "," << c << ",0.0012451171875,0.001,0.3,0,-0.5\n";
    // The plane and the meshes are all shifted up by 2^-12 m.
    write_case("plane.yaml", "{name: floor, type: plane, material: wall, point: [0, 0, 0.000244140625], normal: [0, 0, 1]}");
    write_case("ascii.yaml", "{name: floor, type: stl, material: wall, file: floor_ascii.stl, translate: [0, 0, 0.000244140625]}");
    write_case("binary.yaml", "{name: floor, type: stl, material: wall, file: floor_binary.stl, scale: 1, translate: [0, 0, 0.000244140625]}");
    Simulation plane, ascii, binary;
    io::load_case(dir / "plane.yaml", plane);
    io::load_case(dir / "ascii.yaml", ascii);
    io::load_case(dir / "binary.yaml", binary);
    REQUIRE(ascii.meshes.size() == 1);
    REQUIRE(ascii.meshes[0].triangles.size() == 2);
    REQUIRE(binary.meshes[0].triangles.size() == 2);
    plane.initialise();
    ascii.initialise();
    binary.initialise();
    const History hp = run(plane, 1200), ha = run(ascii, 1200), hb = run(binary, 1200);
    CHECK(rel_diff(ha.f, hp.f) < 1e-12);
    CHECK(rel_diff(hb.f, hp.f) < 1e-12);
    CHECK(rel_diff(ha.t, hp.t) < 1e-12);  // it slides: there is a friction torque
    CHECK(rel_diff(hb.t, hp.t) < 1e-12);
    CHECK(rel_diff(hb.wf, hp.wf) < 1e-12);
    CHECK(hp.v.z() == Approx(0.25).epsilon(0.02));
    std::filesystem::remove_all(dir);
}

TEST_CASE("A moving mesh transfers the right momentum", "[walls][mesh]")
{
    const double L = 5e-3;
    SECTION("a wall at V hits a free sphere: it leaves at (1 + e) V, the impulses balance")
    {
        const double V = 0.2, e = 0.5;
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, e, 0.0, 0.0);
        s.particles.add(1, 0, Vec3(r + 1e-6, 0.3e-3, -0.2e-3), r, r);
        s.settings.gravity = Vec3::Zero();
        s.settings.time_step = 1e-7;
        MeshWall m;
        m.name = "pusher";
        m.material = 1;
        m.vertices0 = {Vec3(0, -L, -L), Vec3(0, L, -L), Vec3(0, L, L), Vec3(0, -L, L)};
        m.triangles = {{0, 1, 2}, {0, 2, 3}};
        m.velocity = Vec3(V, 0, 0);
        s.meshes.push_back(m);
        s.initialise();
        Vec3 impulse_on_wall = Vec3::Zero();
        for (int k = 0; k < 4000; ++k) {
            s.step();
            impulse_on_wall += s.wall_loads()[0].force * s.settings.time_step;
        }
        const double mass = s.particles.mass[0];
        CHECK(s.particles.v[0].x() == Approx((1 + e) * V).epsilon(2e-3));
        CHECK(std::fabs(s.particles.v[0].y()) < 1e-12);
        CHECK((impulse_on_wall + mass * s.particles.v[0]).norm() < 1e-10 * mass * V);
        // In the wall's frame it came in at V and left at e V.
        CHECK(s.energies().dissipated == Approx(0.5 * mass * V * V * (1 - e * e)).epsilon(5e-3));
        CHECK(s.particles.x[0].x() > V * s.time() + r);  // it has left the wall
    }
    SECTION("a rising floor carries a resting sphere: v = V and the wall feels m g")
    {
        const double V = 0.05;
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, 0.3, 0.5, 0.0);
        s.particles.add(1, 0, Vec3(0.4e-3, 0.1e-3, 0), r, r);
        s.settings.time_step = 1e-7;
        s.meshes.push_back(square(0, 0, 0, L));
        s.meshes[0].velocity = Vec3(0, 0, V);
        s.materials.finalise(false);
        s.particles.finalise(s.materials);
        const double mass = s.particles.mass[0];
        const PairConstants& pc = s.materials.pair(0, 1);
        const double kn = 4.0 / 3.0 * pc.E_star * std::sqrt(r);
        const double d_eq = std::pow(mass * 9.81 / kn, 2.0 / 3.0);
        s.particles.x[0].z() = r - d_eq;
        s.particles.v[0] = Vec3(0, 0, V);
        s.initialise();
        for (int k = 0; k < 20000; ++k) s.step();
        CHECK(s.particles.v[0].z() == Approx(V).epsilon(1e-6));
        CHECK(s.wall_loads()[0].force.z() == Approx(-mass * 9.81).epsilon(1e-6));
        CHECK(s.particles.x[0].z() - V * s.time() == Approx(r - d_eq).epsilon(1e-9));
    }
    SECTION("a belt mesh moving at V under a sphere at rest: it rolls at 2/7 V after t = 2 V/(7 mu g)")
    {
        const double V = 0.1, mu = 0.3, g = 9.81;
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, 0.3, mu, 0.0);
        s.particles.add(1, 0, Vec3(0, 0, 0), r, r);
        s.settings.time_step = 2e-7;
        s.meshes.push_back(square(0, 0, 0, 20e-3));
        s.meshes[0].velocity = Vec3(V, 0, 0);
        s.materials.finalise(false);
        s.particles.finalise(s.materials);
        const PairConstants& pc = s.materials.pair(0, 1);
        s.particles.x[0].z() = r - std::pow(s.particles.mass[0] * g / (4.0 / 3.0 * pc.E_star * std::sqrt(r)), 2.0 / 3.0);
        s.initialise();
        const double t_roll = 2 * V / (7 * mu * g);
        while (s.time() < 0.5 * t_roll) s.step();
        CHECK(s.particles.v[0].x() == Approx(mu * g * s.time()).epsilon(0.01));  // sliding: a = mu g
        while (s.time() < 1.5 * t_roll) s.step();
        CHECK(s.particles.v[0].x() == Approx(2.0 / 7.0 * V).epsilon(0.01));
        CHECK(s.particles.v[0].x() - s.particles.omega[0].y() * r == Approx(V).epsilon(0.01));  // no slip
    }
}

namespace {

// The closed cube [0, a]^3 with outward facets (as in test_stl.cpp).
MeshWall cube(double a)
{
    MeshWall m;
    m.name = "box";
    m.material = 1;
    for (int i = 0; i < 8; ++i) m.vertices0.emplace_back(a * (i & 1), a * ((i >> 1) & 1), a * ((i >> 2) & 1));
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    m.centre0 = Vec3::Constant(0.5 * a);
    return m;
}

struct Bounce {
    double max_overlap = 0, duration = 0;
    Vec3 v_out;
    Vec3 impulse_on_wall = Vec3::Zero();
    double mass = 0;
};

// A sphere flies at speed v along -dir onto the point `target` of the box.
Bounce bounce_on_box(const Vec3& target, const Vec3& dir, double v, double e)
{
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, e, 0.0, 0.0);
    s.particles.add(1, 0, target + (r + 1e-7) * dir, r, r);
    s.particles.v[0] = -v * dir;
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 2e-8;
    s.meshes.push_back(cube(10e-3));
    s.initialise();
    Bounce b;
    b.mass = s.particles.mass[0];
    double t0 = -1;
    for (int k = 0; k < 20000; ++k) {
        s.step();
        const double d = r - (s.particles.x[0] - target).norm();
        if (d > 0 && t0 < 0) t0 = s.time();
        b.max_overlap = std::max(b.max_overlap, d);
        b.impulse_on_wall += s.wall_loads()[0].force * s.settings.time_step;
        if (t0 >= 0 && d <= 0 && b.duration == 0) b.duration = s.time() - t0;
    }
    b.v_out = s.particles.v[0];
    return b;
}

}  // namespace

TEST_CASE("A sphere on a convex edge or corner of a box mesh bounces as Hertz says", "[walls][mesh]")
{
    // The wall law treats an edge or a vertex as a rigid body of infinite
    // radius (R* = r, m* = m), so an impact along the bisector follows the
    // sphere-on-plane Hertz solution: delta_max = (15 m v^2 / (16 E* sqrt r))^(2/5),
    // t_c = 2.9432 delta_max / v (e = 1), rebound e v along the bisector.
    const double a = 10e-3, v = 0.5;
    const double E = 2 * 1e8 * 1.3, nu = 0.3;
    const double E_star = 1.0 / (2 * (1 - nu * nu) / E);
    const double m = 2600 * 4.0 / 3.0 * pi * r * r * r;
    const double dmax = std::pow(15 * m * v * v / (16 * E_star * std::sqrt(r)), 0.4);
    struct Where { const char* name; Vec3 target, dir; };
    for (const Where& w : {Where{"edge", Vec3(a, 0.437 * a, a), Vec3(1, 0, 1).normalized()},
                           Where{"corner", Vec3(a, a, a), Vec3(1, 1, 1).normalized()}}) {
        INFO(w.name);
        const Bounce el = bounce_on_box(w.target, w.dir, v, 1.0);
        CHECK(el.max_overlap == Approx(dmax).epsilon(0.002));  // a doubled contact would give 0.76 dmax
        CHECK(el.duration == Approx(2.9432 * dmax / v).epsilon(0.01));
        CHECK((el.v_out - v * w.dir).norm() < 1e-3 * v);
        CHECK((el.impulse_on_wall + el.mass * (el.v_out + v * w.dir)).norm() < 1e-10 * el.mass * v);
        const Bounce da = bounce_on_box(w.target, w.dir, v, 0.5);
        CHECK(da.v_out.dot(w.dir) == Approx(0.5 * v).epsilon(0.01));
        CHECK((da.v_out - da.v_out.dot(w.dir) * w.dir).norm() < 1e-9 * v);
        CHECK((da.impulse_on_wall + da.mass * (da.v_out + v * w.dir)).norm() < 1e-10 * da.mass * v);
    }
}

TEST_CASE("Rolling resistance on a rotating mesh acts on the spin relative to it", "[walls][mesh][rolling]")
{
    // A sphere resting on the axis of a turntable (a two-triangle mesh
    // spinning at W about z). Constant directional torque: |M| = mu_r F_n r
    // against the relative spin, F_n = m g, so the spin changes at
    // mu_r g r m / I = 2.5 mu_r g / r while it differs from the table's,
    // and not at all when the sphere turns with the table.
    auto spin_after = [](double W, double w0, int steps) {
        Simulation s;
        s.materials.add(Material{"m", 2600, 1e8, 0.3});
        s.materials.add(Material{"wall", 7800, 1e8, 0.3});
        const Interaction in{0.5, 0.5, 0.2};
        s.materials.set_interaction(0, 0, in);
        s.materials.set_interaction(0, 1, in);
        s.materials.set_interaction(1, 1, in);
        s.meshes.push_back(test::turntable(W));
        s.particles.add(1, 0, Vec3(0, 0, r - 1e-7), r, r);
        s.particles.omega[0] = Vec3(0, 0, w0);
        s.settings.time_step = 1e-7;
        s.settings.rolling_law = "constant_directional_torque";
        s.initialise();
        for (int k = 0; k < steps; ++k) s.step();
        return s.particles.omega[0].z();
    };
    const int steps = 20000;  // 2 ms: the spin changes by 9.81 rad/s
    const double dw = 2.5 * 0.2 * 9.81 / r * steps * 1e-7;
    CHECK(spin_after(20, 20, steps) == Approx(20).epsilon(1e-9));          // turns with the table
    CHECK(spin_after(0, 20, steps) == Approx(20 - dw).epsilon(0.02));      // a table at rest brakes it
    CHECK(spin_after(20, 0, steps) == Approx(dw).epsilon(0.02));           // a turning table drives it
}
