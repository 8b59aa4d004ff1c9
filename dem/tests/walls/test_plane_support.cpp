// A plane on a spring-dashpot support: static deflection, the free
// oscillation (energy and period) and stability at large steps.
#include "dem/walls/plane_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dem;

namespace {

// Runs the Strang-split update of plane_support.hpp with a constant wall force.
struct Driver {
    PlaneWall wall;
    SupportedPlane sp;
    double t = 0, dt;
    Driver(const PlaneSupport& s, double dt_) : wall{"plate", 0, Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()}, sp(s, wall, dt_), dt(dt_) {}
    void step(const Vec3& F)
    {
        sp.kick(F, 0.5 * dt);
        sp.drift(wall, t + dt);
        t += dt;
        sp.kick(F, 0.5 * dt);
    }
};

}  // namespace

TEST_CASE("Plane support: static deflection F/k, free oscillation, unconditional stability", "[effects-hooks][walls]")
{
    const double k = 1e6, m = 0.1, w = std::sqrt(k / m);
    SECTION("critically damped under a constant load settles at u = F.n / k")
    {
        Driver d(PlaneSupport{k, m, 1.0}, 1e-5);
        for (int i = 0; i < 20000; ++i) d.step(Vec3(3, 1, -50));
        CHECK(d.sp.displacement() == Approx(-50 / k).epsilon(1e-9));
        CHECK(d.wall.point(d.t).z() == Approx(-50 / k).epsilon(1e-9));
        CHECK(d.sp.min_displacement() <= d.sp.displacement());
        // Momentum: contact impulse + support impulse = plate momentum.
        INFO("p " << d.sp.momentum() << " J_s " << d.sp.support_impulse() << " t " << d.t);
        CHECK(d.sp.momentum() == Approx(-50 * (20000 * 1e-5) + d.sp.support_impulse()).margin(1e-12));
    }
    SECTION("undamped: energy kept, period 2 pi / omega")
    {
        const double dt = 2 * pi / w / 200;
        Driver d(PlaneSupport{k, m, 0.0}, dt);
        d.step(Vec3(0, 0, -1e3));  // an impulse of 1e3 dt N s
        const double E0 = 0.5 * m * d.sp.velocity() * d.sp.velocity() + 0.5 * k * d.sp.displacement() * d.sp.displacement();
        double last = d.sp.displacement(), t_cross = -1, t_prev_cross = -1;
        for (int i = 0; i < 1000; ++i) {
            d.step(Vec3::Zero());
            const double u = d.sp.displacement();
            if (last < 0 && u >= 0) {
                t_prev_cross = t_cross;
                t_cross = d.t - dt * u / (u - last);
            }
            last = u;
        }
        const double E = 0.5 * m * d.sp.velocity() * d.sp.velocity() + 0.5 * k * d.sp.displacement() * d.sp.displacement();
        CHECK(E == Approx(E0).epsilon(1e-10));
        REQUIRE(t_prev_cross > 0);
        CHECK(t_cross - t_prev_cross == Approx(2 * pi / w).epsilon(1e-3));
    }
    SECTION("a step far above 2/omega stays bounded")
    {
        Driver d(PlaneSupport{k, m, 0.2}, 100 / w);
        d.step(Vec3(0, 0, -1e3));
        const double a0 = std::abs(d.sp.displacement());
        for (int i = 0; i < 1000; ++i) d.step(Vec3::Zero());
        CHECK(std::abs(d.sp.displacement()) <= a0);
    }
    CHECK_THROWS_WITH(SupportedPlane(PlaneSupport{k, 0.0, 0}, PlaneWall{}, 1e-6), Catch::Contains("plate.support.mass"));
    CHECK_THROWS_WITH(SupportedPlane(PlaneSupport{k, m, 3}, PlaneWall{}, 1e-6), Catch::Contains("plate.support.damping_ratio"));
}
