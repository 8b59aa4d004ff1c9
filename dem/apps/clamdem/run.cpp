// clamdem run CASE.yaml: runs a DEM case and writes, under the case's
// output directory: resolved.yaml, series.csv (energies, wall forces,
// broken bonds), particles_*.vtp + particles.pvd and bonds_*.vtp +
// bonds.pvd (ParaView), breaks.csv, summary.json, and checkpoints.
#include "commands.hpp"
#include "output.hpp"

#include "dem/io/atomic_file.hpp"
#include "dem/io/breaks.hpp"
#include "dem/io/config.hpp"
#include "dem/io/csv.hpp"
#include "dem/io/errors.hpp"
#include "dem/io/json.hpp"
#include "dem/io/vtk.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <omp.h>
#include <sstream>

namespace clamdem {

namespace {

using namespace dem;

// --check: the time-step limits of the case as it starts (bonds formed at
// t = 0 included), without running it.
int check_time_step(Simulation& sim)
{
    // prepare(): the set-up without the guard, so that a too-large step is
    // reported rather than refused.
    sim.prepare();
    const double dt = sim.settings.time_step;
    const TimeStepReport r = sim.time_step_report();
    auto line = [](const char* name, const TimeStepLimit& l) {
        std::cout << "  " << name << l.value << " s";
        if (!l.set_by.empty()) std::cout << ", set by " << l.set_by;
        std::cout << "\n";
    };
    std::cout << "clamdem run --check: " << sim.particles.size() << " particles, " << sim.bonds.size()
              << " bonds at t = " << sim.time() << " s\n";
    line("Rayleigh time step        ", r.rayleigh);
    line("translational bond limit  ", r.bond_translational);
    line("rotational bond limit     ", r.bond_rotational);
    if (sim.settings.form_bonds && sim.bonds.size() == 0 && sim.settings.bond_formation_time > sim.time())
        std::cout << "  bonds form at t = " << sim.settings.bond_formation_time
                  << " s (bonds.formation_time): their limits are not in these figures; the run checks\n"
                     "  time.step again when they form and stops there if it is too large\n";
    std::cout << "  allowed = " << r.safety_factor << " x " << r.limiting << " = " << r.allowed << " s\n"
              << "  time.step = " << dt << " s: " << (dt <= r.allowed ? "allowed" : "REFUSED (too large)") << "\n";
    return dt <= r.allowed ? 0 : 3;
}

}  // namespace

int cmd_run(int argc, char** argv)
{
    if (argc < 2 || !std::strcmp(argv[1], "--help")) {
        std::cerr << "usage: clamdem run CASE.yaml [--restart CHECKPOINT] [--end T] [--output DIR] [--check]\n"
                     "Runs the case; results go to its output.directory (default: results/ beside it).\n"
                     "  --check         print the time-step limits (Rayleigh, bond translational and\n"
                     "                  rotational, what sets each) and the allowed step, then stop;\n"
                     "                  exit 0 if time.step is allowed, 3 if not\n"
                     "  --restart FILE  continue from a checkpoint (e.g. results/checkpoint.bin)\n"
                     "  --end T         stop at time T [s] instead of time.end (quick runs)\n"
                     "  --output DIR    write the results to DIR instead of output.directory\n"
                     "Keys of the case file: see dem/include/dem/io/config.hpp or dem/README.md.\n";
        return argc < 2 ? 2 : 0;
    }
    const std::filesystem::path case_file = argv[1];
    std::filesystem::path restart, output;
    double end_override = 0;
    bool check = false;
    for (int a = 2; a < argc; ++a) {
        if (!std::strcmp(argv[a], "--check")) check = true;
        else if (!std::strcmp(argv[a], "--restart")) restart = option_value("run", argc, argv, a);
        else if (!std::strcmp(argv[a], "--output")) output = option_value("run", argc, argv, a);
        else if (!std::strcmp(argv[a], "--end")) {
            char* endp = nullptr;
            end_override = std::strtod(option_value("run", argc, argv, a), &endp);
            if (*endp || !(end_override > 0)) {
                std::cerr << "clamdem run: --end needs a positive time in s, got '" << argv[a] << "'\n";
                return 2;
            }
        } else {
            std::cerr << "clamdem run: unknown option '" << argv[a] << "'\n";
            return 2;
        }
    }
    Simulation sim;
    io::RunSettings rs = io::load_case(case_file, sim);
    sim.settings.phase_timers = true;  // summary.json: phase_times_s
    if (end_override > 0) rs.end_time = end_override;
    if (!output.empty()) rs.output_dir = output;
    if (rs.threads > 0) omp_set_num_threads(rs.threads);
    if (check) return check_time_step(sim);
    const auto wall0 = std::chrono::steady_clock::now();
    sim.initialise();
    if (!restart.empty()) {
        sim.read_checkpoint(restart);
        if (!(rs.end_time > sim.time() + 0.5 * sim.settings.time_step)) {
            std::ostringstream m;
            m << (end_override > 0 ? std::string("--end") : case_file.string() + ": time.end") << ": " << rs.end_time
              << " s is not after the checkpoint's time " << sim.time() << " s (" << restart.string()
              << "): nothing to run; give a later end";
            throw InputError(m.str());
        }
    }
    const auto dir = rs.output_dir;
    {
        std::error_code ec;
        std::filesystem::create_directories(dir / "vtk", ec);
        if (ec)
            throw io::IoError("cannot create the output folder " + (dir / "vtk").string() + " (" + ec.message() + "; from " +
                          (output.empty() ? case_file.string() + ": output.directory" : std::string("--output")) + ")");
    }
    io::write_file_atomic(dir / "resolved.yaml", rs.resolved_yaml);
    const TimeStepReport tr = sim.time_step_report();
    std::cout << "clamdem run: " << sim.particles.size() << " particles, " << sim.bonds.size() << " bonds, dt = "
              << sim.settings.time_step << " s (allowed " << tr.allowed << " s, " << tr.limiting << ")\n";

    // The dissipation tally's columns only when it runs (output.dissipation_tally):
    // without it they would read 0, as if nothing were dissipated.
    const bool tally = sim.settings.dissipation_tally;
    std::vector<std::string> cols{"time_s", "kinetic_J", "rotational_J", "bond_elastic_J", "contact_elastic_J",
                                  "gravity_potential_J", "work_in_J", "dissipated_J", "broken_bonds", "contacts"};
    if (tally)
        for (const char* c : {"diss_normal_J", "diss_tangential_J", "diss_friction_J", "diss_rolling_J", "diss_bond_J",
                              "fracture_J"})
            cols.push_back(c);
    const auto walls = sim.wall_names();
    for (const auto& w : walls)
        for (const char* c : {"_Fx_N", "_Fy_N", "_Fz_N", "_Tx_Nm", "_Ty_Nm", "_Tz_Nm"}) cols.push_back(w + c);
    io::CsvSeries series(dir / "series.csv", cols, !restart.empty());
    if (restart.empty()) remove_frames(dir);  // an earlier run's frames (a restart keeps its own)
    io::PvdSeries pvd_p(dir / "particles.pvd", !restart.empty()), pvd_b(dir / "bonds.pvd", !restart.empty());
    if (!restart.empty()) {  // the rows and frames after the checkpoint come again
        series.drop_after(sim.time());
        pvd_p.drop_after(sim.time());
        pvd_b.drop_after(sim.time());
    }
    std::vector<double> row(cols.size());
    double peak_wall = 0, peak_time = 0;
    auto sample = [&] {
        const Energies e = sim.energies();
        std::size_t c = 0;
        row[c++] = sim.time();
        row[c++] = e.kinetic_translational;
        row[c++] = e.kinetic_rotational;
        row[c++] = e.bond_elastic;
        row[c++] = e.contact_elastic;
        row[c++] = e.gravity_potential;
        row[c++] = e.work_in;
        row[c++] = e.dissipated;
        row[c++] = static_cast<double>(sim.break_events().size());
        row[c++] = static_cast<double>(sim.contacts_in_touch());
        if (tally) {
            row[c++] = e.dissipated_normal;
            row[c++] = e.dissipated_tangential;
            row[c++] = e.dissipated_friction;
            row[c++] = e.dissipated_rolling;
            row[c++] = e.dissipated_bond;
            row[c++] = e.fracture;
        }
        for (const auto& L : sim.wall_loads()) {
            for (int k = 0; k < 3; ++k) row[c++] = L.force[k];
            for (int k = 0; k < 3; ++k) row[c++] = L.torque[k];
        }
        series.row(row);
    };
    const long total = steps_until(rs.end_time, sim.time(), sim.settings.time_step);
    const long every_vtk = std::max(1L, std::lround(rs.vtk_interval / sim.settings.time_step));
    const long every_csv = std::max(1L, std::lround(rs.csv_interval / sim.settings.time_step));
    const long every_chk = rs.checkpoint_interval > 0 ? std::max(1L, std::lround(rs.checkpoint_interval / sim.settings.time_step)) : 0;
    int frame = static_cast<int>(pvd_p.entries().size());
    if (restart.empty()) {
        sample();
        write_vtk(sim, dir, frame++, pvd_p, pvd_b);
    }
    const auto loop0 = std::chrono::steady_clock::now();
    auto last_print = loop0;
    // Runs of steps up to the next output (at most 100 steps, for the
    // progress line), with advance(): the same bits as step by step.
    if (restart.empty()) sim.reset_wall_peaks();  // a restart continues the checkpoint's peaks
    auto next_multiple = [](long s, long every) { return (s / every + 1) * every; };
    for (long k = 0; k < total;) {
        const long s0 = sim.step_index();
        long stop = std::min({s0 + (total - k), s0 + 100, next_multiple(s0, every_csv), next_multiple(s0, every_vtk)});
        if (every_chk) stop = std::min(stop, next_multiple(s0, every_chk));
        sim.advance(stop - s0);
        k += stop - s0;
        const long s = sim.step_index();
        if (s % every_csv == 0) {
            sim.check_finite();
            sample();
        }
        if (s % every_vtk == 0 || k == total) write_vtk(sim, dir, frame++, pvd_p, pvd_b);
        if (every_chk && s % every_chk == 0) {
            series.flush();
            sim.write_checkpoint(dir / "checkpoint.bin");
        }
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_print).count() > 2.0 || k == total) {
            last_print = now;
            const double el = std::chrono::duration<double>(now - loop0).count();
            std::printf("  t = %.4e s  step %ld/%ld (%.0f%%)  elapsed %s  remaining %s  broken bonds %zu\n",
                        sim.time(), k, total, 100.0 * k / total, hms(el).c_str(),
                        hms(el / k * (total - k)).c_str(), sim.break_events().size());
            std::fflush(stdout);
        }
    }
    for (const WallPeak& P : sim.wall_peaks())
        if (P.magnitude > peak_wall) {
            peak_wall = P.magnitude;
            peak_time = P.time;
        }
    sim.check_finite();
    series.flush();
    sim.write_checkpoint(dir / "checkpoint.bin");
    io::write_breaks(sim, dir / "breaks.csv");
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const Energies e = sim.energies();
    io::Json j = io::Json::object();
    j["case"] = std::filesystem::absolute(case_file).string();
    j["time_s"] = sim.time();
    j["steps"] = sim.step_index();
    j["time_step_s"] = sim.settings.time_step;
    j["time_step_allowed_s"] = tr.allowed;
    j["time_step_limited_by"] = tr.limiting;
    j["particles"] = static_cast<std::int64_t>(sim.particles.size());
    j["bonds"] = static_cast<std::int64_t>(sim.bonds.size());
    j["bonds_intact"] = static_cast<std::int64_t>(sim.intact_bonds());
    io::Json bt = io::Json::object();
    const auto by_type = sim.broken_by_type();
    for (std::size_t k = 0; k < by_type.size(); ++k) bt[sim.bond_types[k].name] = static_cast<std::int64_t>(by_type[k]);
    j["broken_bonds_by_type"] = bt;
    j["peak_wall_force_N"] = peak_wall;
    j["peak_wall_force_time_s"] = peak_time;
    io::Json en = io::Json::object();
    en["kinetic_J"] = e.kinetic_translational;
    en["rotational_J"] = e.kinetic_rotational;
    en["bond_elastic_J"] = e.bond_elastic;
    en["dissipated_J"] = e.dissipated;
    if (tally) {
        en["dissipated_tally_J"] = e.dissipated_tally();
        en["fracture_J"] = e.fracture;
    }
    j["energies_final"] = en;
    j["dissipation_tally"] = tally;
    j["wall_clock_s"] = wall_s;
    // Where the stepping time went (this invocation's steps; output is outside them).
    const PhaseTimes& ph = sim.phase_times();
    io::Json pt = io::Json::object();
    pt["first_pass"] = ph.first_pass;
    pt["rebuild"] = ph.rebuild;
    pt["pairs"] = ph.pairs;
    pt["bonds"] = ph.bonds;
    pt["walls"] = ph.walls;
    pt["tally"] = ph.tally;
    j["phase_times_s"] = pt;
    j["threads"] = omp_get_max_threads();
    io::write_json(dir / "summary.json", j);
    std::cout << "clamdem run: done in " << hms(wall_s) << "; peak wall force " << peak_wall << " N, "
              << sim.break_events().size() << " bonds broken\n"
              << "results: " << std::filesystem::absolute(dir).string() << "\n"
              << "  summary.json, series.csv, breaks.csv, particles.pvd + bonds.pvd (open in ParaView)\n";
    return 0;
}

}  // namespace clamdem
