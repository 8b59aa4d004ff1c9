// clamfoam test: the coupling's per-fluid-step calls of the DEM bridge
// (src/demCoupling/bridge/dem_bridge.hpp) make no heap allocation once the
// first fluid step has sized their buffers, as the DEM time loop makes none
// (dem/tests/sim/test_allocation.cpp).
//
// A bonded 5 x 5 x 5 block of shell particles, its outer layer the
// "surface", held by nothing and loaded by a fixed set of face forces on a
// sphere around it. Each fluid step is the surface coupling's sequence:
// assign (nearest surface particle of each face), accumulate, apply (the
// mapped loads onto the particles), advance (DEM sub-steps) and the holder
// reaction. The global operator new of this binary counts its calls in
// fluid steps 2 to 20. The faces move by 1 um a step, so the nearest-particle
// search runs every step. The history the coupling writes after each step
// (holder reaction, bond utilisation) is part of the step. Checks (exit
// status 1 on a failure): no allocation in steps 2 to 20; the mapped force equals the face total
// (relative 1e-12) every step; the centre of mass moves as the net load and
// gravity say (relative 1e-6); the bond utilisation is that of one
// shell-shell type, loaded but unbroken, at a bond centre inside the block; a step above the allowed one, given later,
// is still refused.
#include "count_allocations.hpp"
#include "dem_bridge.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <unistd.h>
#include <vector>

using count_allocations::allocations;
using count_allocations::counting;

namespace fs = std::filesystem;

int failures = 0;

void check(bool ok, const std::string& what)
{
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    if (!ok) ++failures;
}

int main()
{
    const fs::path dir = fs::temp_directory_path() / ("clamfoam_bridge_alloc_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    // The block: r = 0.6 mm, spacing 1.1998 mm (overlapping a little, bonded).
    const int n = 5;
    const double r = 0.6e-3, a = 1.1998e-3;
    {
        std::ofstream csv(dir / "particles.csv");
        csv << "id,material,x,y,z,radius,contact_radius,surface\n";
        int id = 0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                for (int k = 0; k < n; ++k) {
                    const bool outer = i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1;
                    csv << ++id << ",shell," << (i - 2) * a << ',' << (j - 2) * a << ',' << (k - 2) * a << ',' << r
                        << ',' << 1.1 * r << ',' << (outer ? 1 : 0) << '\n';
                }
        std::ofstream yaml(dir / "case.yaml");
        yaml << "materials:\n"
                "  shell: {density: 2600, shear_modulus: 1.5e9, poisson_ratio: 0.28}\n"
                "interactions:\n"
                "  - {pair: [shell, shell], restitution: 0.22, static_friction: 0.41, rolling_friction: 0.23}\n"
                "contact: {law: hertz_mindlin, damping: exact, rolling: constant_directional_torque}\n"
                "bonds:\n"
                "  formation_time: 0.0\n"
                "  types:\n"
                "    - {pair: [shell, shell], normal_stiffness: 4.55e12, shear_stiffness: 3.23e12,\n"
                "       normal_strength: 8.35e6, shear_strength: 4.55e7}\n"
                "particles:\n"
                "  file: particles.csv\n"
                "gravity: [0, 0, -9.81]\n"
                "time: {step: 5.0e-8, end: 1.0e-3}\n";
    }
    clamfoam::DemBridgeSettings s;
    s.case_file = (dir / "case.yaml").string();
    s.model_dir = (dir / "particles.csv").string();
    s.holder_type = "none";
    s.threads = 1;
    clamfoam::DemBridge dem(s);
    const std::size_t ns = dem.n_surface();
    check(ns == 98, "surface particles: " + std::to_string(ns) + " (5^3 - 3^3 = 98)");

    // Faces: 400 points on a sphere of 5 mm around the block, each pushed
    // towards the centre with 1e-3 N (plus a sideways part so that the total
    // is not zero).
    const std::size_t nf = 400;
    std::vector<double> centres(3 * nf), forces(3 * nf);
    for (std::size_t f = 0; f < nf; ++f) {
        const double z = 1 - 2 * (f + 0.5) / nf, phi = 2.399963229728653 * f, rho = std::sqrt(1 - z * z);
        const double u[3] = {rho * std::cos(phi), rho * std::sin(phi), z};
        for (int k = 0; k < 3; ++k) {
            centres[3 * f + k] = 5e-3 * u[k];
            forces[3 * f + k] = -1e-3 * u[k] + (k == 0 ? 2e-5 : 0.0);
        }
    }
    std::vector<std::size_t> nearest;
    std::vector<clamfoam::BondUtilisation> util;
    std::vector<double> force_acc(3 * ns), couple_acc(3 * ns);
    double scales[2];
    double target_force[3] = {0, 0, 0}, target_moment[3] = {0, 0, 0};
    for (std::size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) target_force[k] += forces[3 * f + k];
    for (std::size_t f = 0; f < nf; ++f) {
        const double* c = &centres[3 * f];
        const double* F = &forces[3 * f];
        target_moment[0] += c[1] * F[2] - c[2] * F[1];
        target_moment[1] += c[2] * F[0] - c[0] * F[2];
        target_moment[2] += c[0] * F[1] - c[1] * F[0];
    }
    // The centre of mass (equal masses: the mean position) before and after.
    std::vector<double> px, pv, pr;
    const auto centre_of_mass = [&](double* c) {
        dem.particle_state(px, pv, pr);
        c[0] = c[1] = c[2] = 0;
        for (std::size_t i = 0; i < pr.size(); ++i)
            for (int k = 0; k < 3; ++k) c[k] += px[3 * i + k] / pr.size();
    };
    double c0[3], c1[3];
    centre_of_mass(c0);
    const double dt = 0.5 * dem.allowed_time_step();
    double worst_defect = 0;
    long in_loop = 0;
    for (int step = 1; step <= 20; ++step) {
        if (step == 2) counting = true;
        for (std::size_t f = 0; f < nf; ++f) centres[3 * f] += 1e-6;  // the faces move: a new search
        nearest.clear();                                               // (same size: no reallocation)
        dem.assign(centres.data(), nf, nearest);
        std::fill(force_acc.begin(), force_acc.end(), 0.0);
        std::fill(couple_acc.begin(), couple_acc.end(), 0.0);
        scales[0] = scales[1] = 0;
        dem.accumulate(centres.data(), forces.data(), nf, nearest.data(), force_acc.data(), couple_acc.data(), scales);
        const clamfoam::AppliedLoad load = dem.apply(force_acc.data(), couple_acc.data(), target_force, target_moment, scales);
        const double tf = std::sqrt(target_force[0] * target_force[0] + target_force[1] * target_force[1] +
                                    target_force[2] * target_force[2]);
        double d2 = 0;
        for (int k = 0; k < 3; ++k) d2 += std::pow(load.force[k] - target_force[k], 2);
        worst_defect = std::max(worst_defect, std::sqrt(d2) / tf);
        dem.advance(20, dt);
        double hf[3], hm[3];
        dem.holder_reaction(hf, hm);
        dem.bond_utilisation(util);
    }
    counting = false;
    in_loop = allocations.load();
    check(in_loop == 0, "heap allocations in fluid steps 2 to 20: " + std::to_string(in_loop));
    {   // the counter itself counts (else the check above could not fail)
        counting = true;
        std::vector<double>* probe = new std::vector<double>(8);
        counting = false;
        delete probe;
        check(allocations.load() >= in_loop + 2, "the allocation counter counts a new vector (2 allocations)");
    }
    char line[160];
    check(util.size() == 1 && util[0].type == "shell-shell", "one bond type, shell-shell");
    if (util.size() == 1) {
        const clamfoam::BondUtilisation& u = util[0];
        std::snprintf(line, sizeof line, "shell-shell utilisation %.3e in (0, 1), %zu broken", u.utilisation, u.broken);
        check(u.utilisation > 0 && u.utilisation < 1 && u.broken == 0, line);
        // The outermost centres start 2a from the middle and move by ~1e-8 m.
        const double reach = 2 * a + 1e-6;
        bool inside = true;
        for (double c : u.position) inside = inside && std::abs(c) <= reach;
        std::snprintf(line, sizeof line, "its bond centre (%.3e, %.3e, %.3e) m lies inside the block (|c_k| <= %.4e m)",
                      u.position[0], u.position[1], u.position[2], reach);
        check(inside, line);
    }
    std::snprintf(line, sizeof line, "mapped force against the face total, worst relative defect %.3e (limit 1e-12)",
                  worst_defect);
    check(worst_defect < 1e-12, line);
    // The loads held constant from the first sub-step: the internal forces
    // cancel, so the centre of mass moves by (F/M + g) T^2 / 2, which
    // velocity Verlet integrates exactly.
    centre_of_mass(c1);
    const double T = 20 * 20 * dt, M = dem.clam_mass();
    for (int k = 0; k < 3; ++k) {
        const double expect = 0.5 * (target_force[k] / M + dem.gravity(k)) * T * T;
        const double got = c1[k] - c0[k];
        std::snprintf(line, sizeof line, "centre of mass, axis %d: moved %.9e m, (F/M + g) T^2/2 = %.9e m", k, got,
                      expect);
        check(std::abs(got - expect) <= 1e-6 * std::abs(expect) + 1e-15, line);
    }
    // The step is checked whenever it changes (not on every call).
    std::string refused;
    try {
        dem.advance(1, 3 * dem.allowed_time_step());
    } catch (const std::exception& e) {
        refused = e.what();
    }
    check(refused.find("exceeds the allowed") != std::string::npos,
          "a DEM step 3x the allowed one is refused: '" + refused + "'");
    fs::remove_all(dir);
    return failures == 0 ? 0 : 1;
}
