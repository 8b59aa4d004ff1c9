// clamdem bench: the standard throughput benchmark of the DEM engine.
//
// The case: a 20 x 20 x 50 simple-cubic block of 20,000 spheres (d = 1 mm,
// lattice spacing 0.9999 d, rho = 2600 kg/m^3), the bottom layer's centres
// 0.55 mm above the plane z = 0, moving at 5 m/s onto it. Hertz-Mindlin,
// E = 3.8e9 Pa, nu = 0.28 (particles and wall), mu_s = 0.4, e = 0.22, no
// rolling friction, gravity on, dt = 1e-7 s, 2000 steps.
//   (a) contacts only;
//   (b) every lattice pair (the 6 nearest neighbours) bonded, R_B = r,
//       S_n = S_t = 1.9e12 N/m^3, strengths 1e30 (nothing breaks).
// Only the stepping loop is timed (steady clock), per case and thread count.
// The last lines are key=value, one per (case, threads), for scripts.
#include "commands.hpp"

#include "dem/sim/simulation.hpp"
#include "dem/study/hash.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace clamdem {
namespace {

constexpr int kNx = 20, kNy = 20, kNz = 50;
constexpr double kDiameter = 1e-3;               // m
constexpr double kRadius = 0.5 * kDiameter;      // m
constexpr double kSpacing = 0.9999 * kDiameter;  // m
constexpr double kBottom = 0.55e-3;              // m, bottom layer's centres
constexpr double kDensity = 2600.0;              // kg/m^3
constexpr double kYoungs = 3.8e9;                // Pa
constexpr double kPoisson = 0.28;
constexpr double kFriction = 0.4;
constexpr double kRestitution = 0.22;
constexpr double kSpeed = 5.0;                   // m/s, towards -z
constexpr double kBondStiffness = 1.9e12;        // N/m^3, S_n = S_t
constexpr double kContactRadius = 1.01 * kRadius;  // > half the spacing, < sqrt(2)/2 spacing

struct Options {
    long steps = 2000;
    std::vector<int> threads{1, 2};
    bool case_a = true, case_b = true;
    double dt = 1e-7;
};

void usage(std::ostream& o)
{
    o << "usage: clamdem bench [--steps N] [--threads LIST] [--case a|b|ab] [--quick] [--dt S]\n"
         "  The standard benchmark: a 20x20x50 simple-cubic block of 20,000 spheres (d = 1 mm)\n"
         "  hitting a plane at 5 m/s, Hertz-Mindlin, dt = 1e-7 s.\n"
         "  case a: contacts only; case b: all 6 nearest lattice neighbours bonded.\n"
         "  --steps N       steps to time (default 2000)\n"
         "  --threads LIST  comma-separated OpenMP thread counts (default 1,2)\n"
         "  --case C        a, b or ab (default ab)\n"
         "  --quick         200 steps\n"
         "  --dt S          time step, s (default 1e-7; a step above the stability limit is refused)\n"
         "Only the stepping loop is timed. The last lines are key=value, one per case and thread count.\n";
}

[[noreturn]] void bad_option(const std::string& msg)
{
    std::cerr << "clamdem bench: " << msg << "\n";
    usage(std::cerr);
    std::exit(2);
}

long parse_long(const std::string& s, const std::string& what)
{
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno != 0) bad_option(what + ": '" + s + "' is not an integer");
    return v;
}

Options parse(int argc, char** argv)
{
    Options o;
    bool steps_given = false, quick = false;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        auto value = [&]() -> std::string {
            if (k + 1 >= argc) bad_option("option " + a + " needs a value");
            return argv[++k];
        };
        if (a == "-h" || a == "--help") {
            usage(std::cout);
            std::exit(0);
        } else if (a == "--quick") {
            quick = true;
        } else if (a == "--steps") {
            o.steps = parse_long(value(), "--steps");
            if (o.steps <= 0) bad_option("--steps must be a positive integer");
            steps_given = true;
        } else if (a == "--threads") {
            const std::string list = value();
            o.threads.clear();
            std::stringstream ss(list);
            std::string item;
            while (std::getline(ss, item, ',')) {
                const long t = parse_long(item, "--threads");
                if (t <= 0 || t > 4096) bad_option("--threads: thread count " + item + " is outside 1..4096");
                o.threads.push_back(static_cast<int>(t));
            }
            if (o.threads.empty() || list.back() == ',')
                bad_option("--threads: '" + list + "' is not a comma-separated list of thread counts");
        } else if (a == "--case") {
            const std::string c = value();
            if (c == "a") o.case_a = true, o.case_b = false;
            else if (c == "b") o.case_a = false, o.case_b = true;
            else if (c == "ab" || c == "ba") o.case_a = o.case_b = true;
            else bad_option("--case: '" + c + "' is not one of a, b, ab");
        } else if (a == "--dt") {
            const std::string s = value();
            char* end = nullptr;
            o.dt = std::strtod(s.c_str(), &end);
            if (s.empty() || *end != '\0' || !(o.dt > 0.0)) bad_option("--dt: '" + s + "' is not a positive number");
        } else {
            bad_option("unknown option '" + a + "'");
        }
    }
    if (quick && !steps_given) o.steps = 200;
    if (quick && steps_given) bad_option("--quick and --steps exclude each other");
    return o;
}

/// Builds the benchmark case (not initialised).
void build(dem::Simulation& sim, bool bonded, double dt)
{
    const double G = kYoungs / (2.0 * (1.0 + kPoisson));
    const int mp = sim.materials.add(dem::Material{"glass", kDensity, G, kPoisson});
    const int mw = sim.materials.add(dem::Material{"wall", kDensity, G, kPoisson});
    const dem::Interaction in{kRestitution, kFriction, 0.0};
    sim.materials.set_interaction(mp, mp, in);
    sim.materials.set_interaction(mp, mw, in);
    sim.materials.set_interaction(mw, mw, in);

    sim.particles.reserve(static_cast<std::size_t>(kNx) * kNy * kNz);
    const double rc = bonded ? kContactRadius : kRadius;
    for (int iz = 0; iz < kNz; ++iz)
        for (int iy = 0; iy < kNy; ++iy)
            for (int ix = 0; ix < kNx; ++ix) {
                const dem::Id id = static_cast<dem::Id>(ix + kNx * (iy + kNy * iz));
                sim.particles.add(id, mp, dem::Vec3(ix * kSpacing, iy * kSpacing, kBottom + iz * kSpacing),
                                  kRadius, rc);
            }
    for (auto& v : sim.particles.v) v = dem::Vec3(0, 0, -kSpeed);

    dem::PlaneWall floor;
    floor.name = "floor";
    floor.material = mw;
    floor.point0 = dem::Vec3(0, 0, 0);
    floor.normal = dem::Vec3(0, 0, 1);
    sim.planes.push_back(floor);

    if (bonded) {
        dem::BondType bt;
        bt.name = "glass-glass";
        bt.material_a = mp;
        bt.material_b = mp;
        bt.normal_stiffness = kBondStiffness;
        bt.shear_stiffness = kBondStiffness;
        bt.normal_strength = 1e30;
        bt.shear_strength = 1e30;
        bt.radius_factor = 1.0;
        sim.bond_types.push_back(bt);
        sim.settings.form_bonds = true;
        sim.settings.bond_formation_time = 0.0;
    }
    sim.settings.time_step = dt;
    sim.settings.time_step_source = "--dt";  // the guard's message names the option
    sim.settings.gravity = dem::Vec3(0, 0, -9.81);
    sim.settings.skin = 0.0;  // engine default: 0.1 of the largest radius
    sim.settings.rolling_law = "none";
}

struct Result {
    char name = 'a';
    int threads = 1;
    long steps = 0;
    std::size_t particles = 0, bonds = 0;
    double wall_s = 0;
};

std::string sci(double v, int prec = 3)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*e", prec - 1, v);
    return buf;
}

std::string fix(double v, int prec = 3)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", prec, v);
    return buf;
}

}  // namespace

int cmd_bench(int argc, char** argv)
{
    const Options opt = parse(argc, argv);
#ifndef _OPENMP
    if (std::any_of(opt.threads.begin(), opt.threads.end(), [](int t) { return t != 1; }))
        std::cerr << "clamdem bench: warning: built without OpenMP, every run uses 1 thread\n";
#endif
    std::vector<char> cases;
    if (opt.case_a) cases.push_back('a');
    if (opt.case_b) cases.push_back('b');

    std::cout << "clamdem bench: " << kNx << "x" << kNy << "x" << kNz << " simple-cubic block, d = 1 mm, "
              << "spacing 0.9999 d, v = 5 m/s onto z = 0, Hertz-Mindlin E = 3.8e9 Pa nu = 0.28 "
              << "mu_s = 0.4 e = 0.22, dt = " << sci(opt.dt) << " s, " << opt.steps << " steps\n";

    std::vector<Result> results;
    for (char c : cases) {
        for (int nt : opt.threads) {
#ifdef _OPENMP
            omp_set_num_threads(nt);
#endif
            dem::Simulation sim;
            build(sim, c == 'b', opt.dt);
            sim.settings.phase_timers = true;  // a few clock reads a step (PhaseTimes)
            const auto t_setup = std::chrono::steady_clock::now();
            try {
                sim.initialise();
            } catch (const dem::InputError& e) {
                std::cerr << "clamdem bench: case " << c << ": the simulation refused the set-up: " << e.what()
                          << "\n";
                return 3;
            }
            const double setup_s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t_setup).count();
            const std::size_t bonds0 = sim.intact_bonds();
            const std::size_t touch0 = sim.contacts_in_touch();

            sim.reset_wall_peaks();
            const std::size_t builds0 = sim.list_builds();
            const auto t0 = std::chrono::steady_clock::now();
            sim.advance(opt.steps);  // as n calls of step(), to the bit
            const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            sim.check_finite();

            Result r;
            r.name = c;
            r.threads = nt;
            r.steps = opt.steps;
            r.particles = sim.particles.size();
            r.bonds = sim.intact_bonds();
            r.wall_s = wall_s;
            results.push_back(r);

            const double ps = double(r.particles) * r.steps / wall_s;
            double zmin = 1e300;
            for (const auto& x : sim.particles.x) zmin = std::min(zmin, x.z());
            std::cout << "\ncase " << c << (c == 'a' ? " (contacts only)" : " (bonded)") << ", " << nt
                      << " thread" << (nt == 1 ? "" : "s") << ": set-up " << fix(setup_s, 2) << " s (not timed)\n";
            const dem::TimeStepReport ts = sim.time_step_report();
            std::cout << "  time step: " << sci(opt.dt) << " s, allowed " << sci(ts.allowed) << " s (" << ts.safety_factor
                      << " x the " << ts.limiting << ")\n";
            std::cout << "  stepping: " << fix(wall_s, 3) << " s for " << r.steps << " steps of " << r.particles
                      << " particles = " << sci(ps) << " particle-steps/s, " << fix(1e6 * wall_s / r.steps, 1)
                      << " us/step\n";
            if (c == 'b')
                std::cout << "  bonds: " << sci(double(r.bonds) * r.steps / wall_s) << " bond-updates/s ("
                          << r.bonds << " bonds)\n";
            const dem::PhaseTimes& ph = sim.phase_times();
            std::cout << "  phases, s: first pass " << fix(ph.first_pass, 3) << ", rebuilds " << fix(ph.rebuild, 3)
                      << " (" << sim.list_builds() - builds0 << "), pairs " << fix(ph.pairs, 3) << ", bonds "
                      << fix(ph.bonds, 3) << ", walls and kick " << fix(ph.walls, 3) << ", tally " << fix(ph.tally, 3)
                      << ", outside them " << fix(wall_s - ph.total(), 3) << "\n";
            std::cout << "  sanity: t = " << sci(sim.time()) << " s, contacts in touch " << touch0 << " -> "
                      << sim.contacts_in_touch() << ", max wall force " << sci(sim.wall_peaks().empty() ? 0.0 : sim.wall_peaks()[0].magnitude)
                      << " N (last step " << sci(sim.wall_loads().empty() ? 0.0 : sim.wall_loads()[0].force.norm())
                      << " N), lowest centre z = " << sci(zmin) << " m, translational KE "
                      << sci(sim.energies().kinetic_translational, 5) << " J, intact bonds " << bonds0 << " -> "
                      << r.bonds << "\n";
            // The bits of the final state: equal digests mean an identical
            // trajectory (any thread count gives the same).
            std::string bits;
            for (const auto* v : {&sim.particles.x, &sim.particles.v, &sim.particles.omega})
                bits.append(reinterpret_cast<const char*>(v->data()), v->size() * sizeof((*v)[0]));
            std::cout << "  state: sha256 of x, v, omega = " << dem::study::sha256_hex(bits).substr(0, 16) << "\n";
        }
    }

    std::cout << "\n";
    for (const Result& r : results) {
        std::cout << "case=" << r.name << " threads=" << r.threads << " steps=" << r.steps
                  << " particles=" << r.particles << " wall_s=" << fix(r.wall_s, 3)
                  << " particle_steps_per_s=" << sci(double(r.particles) * r.steps / r.wall_s);
        if (r.name == 'b')
            std::cout << " bonds=" << r.bonds
                      << " bond_updates_per_s=" << sci(double(r.bonds) * r.steps / r.wall_s);
        std::cout << "\n";
    }
    return 0;
}

}  // namespace clamdem
