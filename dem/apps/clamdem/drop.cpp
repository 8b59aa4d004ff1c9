// clamdem drop DROP.yaml: the drop test of a clam model onto a steel plate.
//
// Keys (SI; physics in dem/include/dem/experiments/drop_test.hpp and
// measurement_chain.hpp; the resolved file is written as drop.yaml):
//   model: PATH                     [required] clam model directory (clamdem build)
//   height: 1.30                    m, [0.01, 10]
//   orientation: flat               flat|anterior|posterior|dorsal|ventral|random
//   seed: 1                         for orientation: random
//   gap: 0.2e-3                     m, clearance above the plate at t = 0
//   settle_time: 2e-4               s after separation
//   max_time: 3e-3                  s
//   time: {step: 0}                 s; 0: the largest step the guard allows; a larger one
//                                   is refused unless time.allow_unsafe: true (it warns)
//   force_interval: 1e-6            s, recording interval of the plate force
//   fracture: {crack_length: 3e-3}  m
//   plate: {material: stainless_steel,
//           support: {stiffness: 0, mass: 0.1, damping_ratio: 0}}
//                                   stiffness k N/m >= 0 (0: rigid fixed plate),
//                                   mass m_p kg (0, 100], damping_ratio zeta [0, 2]:
//                                   m_p u'' = F_w - k u - 2 zeta sqrt(k m_p) u'
//                                   (F_w: contact force on the plate, along z);
//                                   force.csv stays the contact force
//   air_drag: {drag_coefficient: 0, air_density: 1.204, frontal_area: 0}
//                                   C_d [0, 5], rho kg/m^3 [0, 10], A m^2 (0: pi/4 dx dy
//                                   of the placed clam's bounding box, radii included);
//                                   v0 = v_t sqrt(1 - exp(-2 g h / v_t^2)),
//                                   v_t = sqrt(2 m g / (rho C_d A)); C_d = 0: sqrt(2 g h)
//   specimen: {size_scale: 1, density_scale: 1}
//                                   each [0.5, 2]: positions about the centre of mass and
//                                   both radii x s; clam material densities x d
//                                   (mass s^3 d m_model); the plate's material unchanged
//   tilt: {angle: 0, azimuth: 0}    degrees, angle [0, 90], azimuth [0, 360): after the
//                                   orientation, a rotation by angle about the
//                                   horizontal axis (cos az, sin az, 0)
//   measurement: {load_cell: {enabled: true, natural_frequency: 500, damping_ratio: 0.1},
//                 gauge: {filter_order: 2, cutoff: 100, sample_rate: 1000, phase: 0, averaging: 1}}
//   physics: {...}                  merged over the model's physics, e.g.
//                                   {bonds: {shell-shell: {normal_strength: 8e6}}};
//                                   interactions by pair (either order), e.g.
//                                   {interactions: {shell-stainless_steel: {rolling_friction: 0.3}}};
//                                   an unknown pair is an error. Bond types also take
//                                   strength_weibull_modulus: m (0 off, else [1, 100]; w =
//                                   lambda (-ln U)^(1/m), mean 1, on sigma_c and tau_c) with
//                                   bonds.scatter_seed: 1, and rate_coefficient: C [0, 10] and
//                                   reference_rate: 1 (1/s): strengths x (1 + C ln(max(1,
//                                   |v_n|/L / reference_rate))); see bond/strength_scatter.hpp
//                                   and bond/rate_strength.hpp
//   output: {directory: results, vtk_interval: 5e-5 (0: off), dissipation_tally: true}
//                                   dissipation_tally false: no tally (energy_J.tally and
//                                   budget_error_relative left out of summary.json;
//                                   about 12 % faster, every other result the same)
//   threads: 0
// Command-line overrides: --output DIR --height H --orientation O --seed S.
// Writes: drop.yaml, case.yaml + particles.csv (the generated DEM case),
// force.csv (raw plate force), measured.csv (load cell, filter), gauge.csv
// (readings), breaks.csv, summary.json, force.svg, particles/bonds .pvd.
#include "commands.hpp"
#include "output.hpp"

#include "dem/experiments/drop_test.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/breaks.hpp"
#include "dem/io/config.hpp"
#include "dem/io/json.hpp"
#include "dem/io/svg_plot.hpp"
#include "dem/io/yaml_node.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <omp.h>
#include <unistd.h>

namespace clamdem {

namespace {

using namespace dem;

struct DropInput {
    std::filesystem::path model, out_dir;
    experiments::DropSettings s;
    double time_step = 0, vtk_interval = 0;
    std::string time_step_where;  // file:line: time.step, for the time-step guard
    std::string physics_where;    // file:line: physics, for errors of the generated case
    int threads = 0;
    std::string physics_override, resolved;
};

// The drop input `top`; relative paths are taken from `base`.
DropInput read_input(const io::YamlNode& top, const std::filesystem::path& base)
{
    top.keys({"model", "height", "orientation", "seed", "gap", "settle_time", "max_time", "time", "force_interval",
              "fracture", "plate", "air_drag", "specimen", "tilt", "measurement", "physics", "output", "threads"});
    DropInput in;
    auto& s = in.s;
    in.model = base / top.required("model").str();
    if (!std::filesystem::is_regular_file(in.model / "model.yaml"))
        top.child("model").fail("no clam model in " + in.model.string() + " (no model.yaml; build it with `clamdem build`)");
    s.height = top.get("height", s.height, experiments::min_drop_height, experiments::max_drop_height);
    s.orientation = top.get_choice("orientation", s.orientation, {"flat", "anterior", "posterior", "dorsal", "ventral", "random"});
    s.seed = static_cast<std::uint64_t>(top.get_int("seed", 1, 0, 1L << 53));
    s.gap = top.get("gap", s.gap, 0, 0.1);
    s.settle_time = top.get("settle_time", s.settle_time, 0, 10);
    s.max_time = top.get("max_time", s.max_time, 0, 100, true);
    {
        const io::YamlNode t = top.section("time");
        t.keys({"step", "allow_unsafe"});
        in.time_step = t.get("step", 0.0, 0, 1e-2);
        s.allow_unsafe_time_step = t.get_bool("allow_unsafe", false);
        if (t.has("step")) in.time_step_where = t.child("step").where();
    }
    s.force_interval = top.get("force_interval", s.force_interval, 0, 1e-2, true);
    {
        const io::YamlNode f = top.section("fracture");
        f.keys({"crack_length"});
        s.crack_length = f.get("crack_length", s.crack_length, 0, 1);
        const io::YamlNode pl = top.section("plate");
        pl.keys({"material", "support"});
        s.plate_material = pl.get_str("material", s.plate_material);
        const io::YamlNode su = pl.section("support");
        su.keys({"stiffness", "mass", "damping_ratio"});
        auto& S = s.plate_support;
        S.stiffness = su.get("stiffness", S.stiffness, 0, 1e15);
        S.mass = su.get("mass", S.mass, 0, 100, true);
        S.damping_ratio = su.get("damping_ratio", S.damping_ratio, 0, 2);
    }
    {
        const io::YamlNode a = top.section("air_drag");
        a.keys({"drag_coefficient", "air_density", "frontal_area"});
        auto& D = s.air_drag;
        D.drag_coefficient = a.get("drag_coefficient", D.drag_coefficient, 0, 5);
        D.air_density = a.get("air_density", D.air_density, 0, 10);
        D.frontal_area = a.get("frontal_area", D.frontal_area, 0, 1e3);
        const io::YamlNode sp = top.section("specimen");
        sp.keys({"size_scale", "density_scale"});
        s.size_scale = sp.get("size_scale", s.size_scale, 0.5, 2);
        s.density_scale = sp.get("density_scale", s.density_scale, 0.5, 2);
        const io::YamlNode t = top.section("tilt");
        t.keys({"angle", "azimuth"});
        s.tilt_angle = t.get("angle", s.tilt_angle, 0, 90);
        s.tilt_azimuth = t.get("azimuth", s.tilt_azimuth, 0, 360);
        if (s.tilt_azimuth == 360) t.child("azimuth").fail("360 degrees is outside the accepted range [0, 360)");
    }
    s.chain = experiments::read_chain(top.section("measurement"));
    if (top.has("physics")) {
        const io::YamlNode ph = top.child("physics");
        ph.keys({"materials", "interactions", "contact", "bonds"});
        YAML::Emitter em;
        em << ph.node();
        in.physics_override = em.c_str();
        in.physics_where = ph.where();
    }
    {
        const io::YamlNode o = top.section("output");
        o.keys({"directory", "vtk_interval", "dissipation_tally"});
        in.out_dir = base / o.get_str("directory", "results");
        in.vtk_interval = o.get("vtk_interval", 5e-5, 0, 10);
        s.dissipation_tally = o.get_bool("dissipation_tally", s.dissipation_tally);
    }
    in.threads = static_cast<int>(top.get_int("threads", 0, 0, 1024));
    in.resolved = top.emit();
    return in;
}

void write_series(const std::filesystem::path& dir, const experiments::DropResult& r)
{
    {
        std::string csv = "time_s,plate_force_N\n";
        char l[96];
        for (std::size_t i = 0; i < r.force.size(); ++i) {
            std::snprintf(l, sizeof l, "%.10g,%.10g\n", (i + 0.5) * r.force_dt, r.force[i]);
            csv += l;
        }
        io::write_file_atomic(dir / "force.csv", csv);
    }
    {
        const auto& m = r.measured;
        std::string csv = "time_s,raw_N,load_cell_N,filtered_N\n";
        char l[128];
        const std::size_t stride = std::max<std::size_t>(1, m.t.size() / 20000);
        for (std::size_t i = 0; i < m.t.size(); i += stride) {
            std::snprintf(l, sizeof l, "%.10g,%.10g,%.10g,%.10g\n", m.t[i], m.raw[i], m.cell[i], m.filtered[i]);
            csv += l;
        }
        io::write_file_atomic(dir / "measured.csv", csv);
        csv = "time_s,reading_N\n";
        for (std::size_t i = 0; i < m.sample_t.size(); ++i) {
            std::snprintf(l, sizeof l, "%.10g,%.10g\n", m.sample_t[i], m.sample_value[i]);
            csv += l;
        }
        io::write_file_atomic(dir / "gauge.csv", csv);
    }
    // Two panels as two files: the contact force, and what the gauge shows.
    plot::Figure f;
    f.title = "Drop test: plate contact force";
    f.x_axis.label = "time (ms)";
    f.y_axis.label = "force (N)";
    plot::Series raw;
    raw.label = "raw contact force";
    for (std::size_t i = 0; i < r.force.size(); ++i) {
        raw.x.push_back(1e3 * (i + 0.5) * r.force_dt);
        raw.y.push_back(r.force[i]);
    }
    f.series.push_back(raw);
    plot::write_svg(dir / "force.svg", f);
    plot::Figure g;
    g.title = "Drop test: measurement chain";
    g.x_axis.label = "time (ms)";
    g.y_axis.label = "force (N)";
    plot::Series cell, filt, read;
    cell.label = "load cell";
    filt.label = "gauge filter";
    read.label = "gauge readings";
    read.style = plot::Style::markers;
    const auto& m = r.measured;
    const std::size_t stride = std::max<std::size_t>(1, m.t.size() / 4000);
    for (std::size_t i = 0; i < m.t.size(); i += stride) {
        cell.x.push_back(1e3 * m.t[i]);
        cell.y.push_back(m.cell[i]);
        filt.x.push_back(1e3 * m.t[i]);
        filt.y.push_back(m.filtered[i]);
    }
    for (std::size_t i = 0; i < m.sample_t.size(); ++i) {
        read.x.push_back(1e3 * m.sample_t[i]);
        read.y.push_back(m.sample_value[i]);
    }
    g.series = {cell, filt, read};
    g.ref_lines.push_back(plot::RefLine::horizontal(m.peak_measured, "peak hold"));
    plot::write_svg(dir / "measured.svg", g);
}

DropInput read_input(const std::filesystem::path& file)
{
    return read_input(io::YamlNode::load(file), file.parent_path());
}

// Loads the DEM case of the drop, made in the folder `scratch` (removed
// after), into `sim` (not initialised). An error of the generated case (the
// model's physics merged with the drop file's `physics`) names its own
// lines, so it is given with the drop file's `physics` too, and the case is
// kept as `kept` for those lines (removed when the case loads; empty: not
// kept, the message then says the lines are the generated case's).
void load_checked_case(const DropInput& in, const clam::ClamModel& model, double dt, const std::filesystem::path& scratch,
                       const std::filesystem::path& kept, Simulation& sim)
{
    struct Remove {
        std::filesystem::path p;
        ~Remove() { std::error_code ec; std::filesystem::remove_all(p, ec); }
    } remove_scratch{scratch};
    std::filesystem::path made;
    try {
        made = experiments::write_drop_case(model, in.s, in.physics_override, dt, scratch);
        io::load_case(made, sim);
        std::error_code ec;
        std::filesystem::remove(kept, ec);  // an earlier refusal's
    } catch (const InputError& e) {
        if (in.physics_where.empty()) throw;
        std::string why = e.what();
        if (!made.empty()) {  // the case's lines: in a file that stays, or said to be the generated case's
            std::error_code ec;
            if (!kept.empty()) std::filesystem::copy_file(made, kept, std::filesystem::copy_options::overwrite_existing, ec);
            // "case.yaml:17: key" -> "kept.yaml:17: key", or "the generated case ..., line 17: key".
            const std::string from = made.string() + ":";
            const std::string to = kept.empty() || ec ? std::string("the generated case (clamdem drop keeps it as "
                                                                    "refused_case.yaml), line ")
                                                      : kept.string() + ":";
            for (std::size_t at = why.find(from); at != std::string::npos; at = why.find(from, at + to.size()))
                why.replace(at, from.size(), to);
        }
        throw InputError(in.physics_where + ": with this override, the drop case of model " + in.model.string()
                         + " is refused: " + why);
    }
}

}  // namespace

void check_drop_file(const std::filesystem::path& file)
{
    (void)read_input(file);
}

void check_drop_case(const std::string& yaml, const std::string& name, const std::filesystem::path& base)
{
    const DropInput in = read_input(io::YamlNode::parse(yaml, name), base);
    Simulation sim;
    load_checked_case(in, clam::read_model(in.model), 1e-12,
                      std::filesystem::temp_directory_path() / ("clamdem_check_" + std::to_string(::getpid())), {}, sim);
}

int cmd_drop(int argc, char** argv)
{
    std::filesystem::path file, out_override;
    std::string height_s, orient_s, seed_s;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--output")) out_override = option_value("drop", argc, argv, i);
        else if (!std::strcmp(argv[i], "--height")) height_s = option_value("drop", argc, argv, i);
        else if (!std::strcmp(argv[i], "--orientation")) orient_s = option_value("drop", argc, argv, i);
        else if (!std::strcmp(argv[i], "--seed")) seed_s = option_value("drop", argc, argv, i);
        else if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
            std::cout << "usage: clamdem drop DROP.yaml [--output DIR] [--height H] [--orientation O] [--seed S]\n"
                         "Drop test of a clam model (keys: dem/apps/clamdem/drop.cpp).\n";
            return 0;
        } else if (file.empty() && argv[i][0] != '-') file = argv[i];
        else throw UsageError(std::string("clamdem drop: unexpected argument '") + argv[i] + "' (see --help)");
    }
    if (file.empty()) throw UsageError("clamdem drop: give the drop YAML file (see --help)");
    // The options first (exit 2 before the file is read).
    const double height = height_s.empty() ? 0 : number_option("drop", "--height (m)", height_s.c_str(), experiments::min_drop_height,
                                                                    experiments::max_drop_height);
    if (!orient_s.empty()) {
        try {
            experiments::drop_orientation(orient_s, 1);  // validates
        } catch (const InputError& e) {
            throw UsageError(std::string("clamdem drop: --orientation: ") + e.what() + " (see --help)");
        }
    }
    const auto seed = seed_s.empty() ? 0 : static_cast<std::uint64_t>(whole_option("drop", "--seed", seed_s.c_str(), 0, max_seed));
    DropInput in = read_input(file);
    auto& s = in.s;
    if (!out_override.empty()) in.out_dir = out_override;
    // The command-line overrides, also into the resolved input (drop.yaml
    // then repeats the run).
    YAML::Node resolved = YAML::Load(in.resolved);
    if (!height_s.empty()) resolved["height"] = s.height = height;
    if (!orient_s.empty()) resolved["orientation"] = s.orientation = orient_s;
    if (!seed_s.empty()) resolved["seed"] = s.seed = seed;
    {
        YAML::Emitter em;
        em.SetDoublePrecision(17);
        em << resolved;
        in.resolved = std::string(em.c_str()) + "\n";
    }
    if (in.threads > 0) omp_set_num_threads(in.threads);
    const auto wall0 = std::chrono::steady_clock::now();
    const auto& dir = in.out_dir;
    const clam::ClamModel model = clam::read_model(in.model);
    // The case is made and checked in a scratch folder first, so that bad
    // input leaves an earlier result in `dir` as it was; its first pass, at
    // a tiny step, learns the allowed one (bonds decide it).
    double dt = in.time_step;
    const bool auto_dt = !(dt > 0);
    if (auto_dt) dt = 1e-12;
    Simulation sim;
    load_checked_case(in, model, dt, dir / ".check", dir / "refused_case.yaml", sim);
    if (!auto_dt) sim.settings.time_step_source = in.time_step_where;  // the step is the user's
    sim.initialise();
    const TimeStepReport tr = sim.time_step_report();
    if (auto_dt) {
        dt = tr.allowed;
        sim.settings.time_step = dt;
    }
    // The case with the step used, so `clamdem run case.yaml` repeats it.
    std::filesystem::create_directories(dir / "vtk");
    io::write_file_atomic(dir / "drop.yaml", in.resolved);
    experiments::write_drop_case(model, s, in.physics_override, dt, dir);
    const experiments::DropImpact impact = experiments::drop_impact(model, s, in.physics_override);
    std::cout << "clamdem drop: " << model.name << ", " << sim.particles.size() << " particles, " << sim.bonds.size()
              << " bonds, h = " << s.height << " m (v0 = " << impact.speed << " m/s), "
              << s.orientation << ", dt = " << dt << " s (allowed " << tr.allowed << " s, " << tr.limiting << ")\n";

    remove_frames(dir);  // an earlier run's frames (the .pvd series start afresh)
    io::PvdSeries pvd_p(dir / "particles.pvd"), pvd_b(dir / "bonds.pvd");
    int frame = 0;
    const long every_vtk = in.vtk_interval > 0 ? std::max(1L, std::lround(in.vtk_interval / dt)) : 0;
    long written_at = -1;  // step of the last frame (the final one is written once)
    if (every_vtk) {
        write_vtk(sim, dir, frame++, pvd_p, pvd_b);
        written_at = sim.step_index();
    }
    const long total = static_cast<long>(std::ceil(s.max_time / dt));
    auto last = std::chrono::steady_clock::now();
    const auto loop0 = last;
    const experiments::DropResult r = experiments::run_drop(sim, s, [&](const Simulation& sm) {
        if (every_vtk && sm.step_index() % every_vtk == 0) {
            write_vtk(sm, dir, frame++, pvd_p, pvd_b);
            written_at = sm.step_index();
        }
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last).count() > 2.0) {
            last = now;
            const double el = std::chrono::duration<double>(now - loop0).count();
            const long k = sm.step_index();
            std::printf("  t = %.4e s  step %ld/%ld (max)  elapsed %s  remaining <= %s  broken bonds %zu\n", sm.time(),
                        k, total, hms(el).c_str(), hms(el / k * (total - k)).c_str(), sm.break_events().size());
            std::fflush(stdout);
        }
    });
    if (every_vtk && written_at != sim.step_index()) write_vtk(sim, dir, frame++, pvd_p, pvd_b);
    io::write_breaks(sim, dir / "breaks.csv");
    write_series(dir, r);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

    io::Json j = io::Json::object();
    j["model"] = std::filesystem::absolute(in.model).string();
    j["height_m"] = s.height;
    j["orientation"] = s.orientation;
    j["seed"] = static_cast<std::int64_t>(s.seed);
    j["impact"]["speed_m_s"] = impact.speed;
    j["impact"]["free_fall_speed_m_s"] = impact.free_fall_speed;
    j["impact"]["air_drag"]["drag_coefficient"] = s.air_drag.drag_coefficient;
    j["impact"]["air_drag"]["air_density_kg_m3"] = s.air_drag.air_density;
    j["impact"]["air_drag"]["frontal_area_m2"] = impact.frontal_area;
    j["impact"]["air_drag"]["frontal_area_from"] = impact.area_from_clam ? "projected area of the placed clam" : "input";
    j["impact"]["air_drag"]["mass_kg"] = impact.mass;
    if (std::isfinite(impact.terminal_speed)) j["impact"]["air_drag"]["terminal_speed_m_s"] = impact.terminal_speed;
    else j["impact"]["air_drag"]["terminal_speed_m_s"] = nullptr;  // no drag
    j["specimen"]["size_scale"] = s.size_scale;
    j["specimen"]["density_scale"] = s.density_scale;
    j["tilt"]["angle_deg"] = s.tilt_angle;
    j["tilt"]["azimuth_deg"] = s.tilt_azimuth;
    j["plate"]["material"] = s.plate_material;
    j["plate"]["support"]["stiffness_N_m"] = s.plate_support.stiffness;
    if (!s.plate_support.rigid()) {
        j["plate"]["support"]["mass_kg"] = s.plate_support.mass;
        j["plate"]["support"]["damping_ratio"] = s.plate_support.damping_ratio;
        j["plate"]["support"]["min_displacement_m"] = r.plate_min_displacement;
        j["plate"]["support"]["final_velocity_m_s"] = r.plate_velocity;
        j["plate"]["support"]["support_impulse_N_s"] = r.support_impulse;
    }
    j["particles"] = sim.particles.size();
    j["bonds"] = sim.bonds.size();
    j["mass_kg"] = r.mass;
    j["time_step_s"] = dt;
    j["steps"] = r.steps;
    j["end_time_s"] = r.end_time;
    j["separated"] = r.separated;
    j["velocity_before_m_s"] = r.v_before;
    j["velocity_after_m_s"] = r.v_after;
    j["restitution_effective"] = r.e_eff;
    j["impulse_N_s"] = r.impulse;
    j["momentum_check_N_s"] = r.mass * (r.v_after - r.v_before) + r.mass * 9.81 * r.end_time;
    if (!s.plate_support.rigid())  // clam + plate + support: zero up to round-off
        j["momentum_balance_clam_plate_N_s"] = r.mass * (r.v_final - r.v_before) + s.plate_support.mass * r.plate_velocity
                                               + r.mass * 9.81 * r.end_time - r.support_impulse;
    j["contact"]["start_s"] = r.contact_start;
    j["contact"]["end_s"] = r.contact_end;
    j["contact"]["duration_s"] = r.contact_end >= 0 ? r.contact_end - r.contact_start : 0.0;
    j["rebound_height_m"] = r.rebound_height;
    j["peak_force"]["raw_N"] = r.measured.peak_raw;
    j["peak_force"]["measured_N"] = r.measured.peak_measured;
    j["peak_force"]["measured_time_s"] = r.measured.peak_measured_time;
    j["peak_force"]["chain"]["load_cell_natural_frequency_Hz"] = s.chain.load_cell.enabled ? s.chain.load_cell.natural_frequency : 0.0;
    j["peak_force"]["chain"]["load_cell_damping_ratio"] = s.chain.load_cell.damping_ratio;
    j["peak_force"]["chain"]["filter_order"] = s.chain.gauge.filter_order;
    j["peak_force"]["chain"]["cutoff_Hz"] = s.chain.gauge.cutoff;
    j["peak_force"]["chain"]["sample_rate_Hz"] = s.chain.gauge.sample_rate;
    for (std::size_t k = 0; k < r.broken_by_type.size(); ++k)
        j["broken_bonds"][sim.bond_types[k].name] = r.broken_by_type[k];
    for (int k = 0; k < clam::n_regions; ++k) j["crack_map"][clam::region_name(k)] = r.broken_shell_by_region[k];
    j["largest_crack_m"] = r.largest_crack;
    j["fractured"] = r.fractured;
    j["fracture_criterion"] = "largest cluster of broken shell-shell bonds spans >= crack_length";
    j["crack_length_m"] = s.crack_length;
    const auto& a = r.energy_after;
    const auto& b = r.energy_before;
    j["energy_J"]["kinetic_before"] = b.kinetic_translational + b.kinetic_rotational;
    j["energy_J"]["kinetic_after"] = a.kinetic_translational + a.kinetic_rotational;
    j["energy_J"]["bond_elastic_after"] = a.bond_elastic;
    j["energy_J"]["contact_elastic_after"] = a.contact_elastic;
    j["energy_J"]["gravity_work"] = b.gravity_potential - a.gravity_potential;
    j["energy_J"]["dissipated"] = a.dissipated;  // the balance residual
    j["energy_J"]["dissipation_tally"] = s.dissipation_tally;
    if (s.dissipation_tally) {  // the engine's independent tally (simulation.hpp), over the drop
        auto& t = j["energy_J"]["tally"];
        t["normal_damping"] = a.dissipated_normal - b.dissipated_normal;
        t["tangential_damping"] = a.dissipated_tangential - b.dissipated_tangential;
        t["friction"] = a.dissipated_friction - b.dissipated_friction;
        t["rolling"] = a.dissipated_rolling - b.dissipated_rolling;
        t["bond_damping"] = a.dissipated_bond - b.dissipated_bond;
        t["fracture"] = a.fracture - b.fracture;
        t["total"] = a.dissipated_tally() - b.dissipated_tally();
        const double e_in = b.kinetic_translational + b.kinetic_rotational + b.gravity_potential - a.gravity_potential;
        const double out = a.kinetic_translational + a.kinetic_rotational + a.bond_elastic + a.contact_elastic
                           - b.bond_elastic - b.contact_elastic + a.dissipated_tally() - b.dissipated_tally();
        j["energy_J"]["budget_error_relative"] = e_in != 0.0 ? (out - e_in) / e_in : 0.0;
    }
    j["wall_seconds"] = wall_s;
    io::write_json(dir / "summary.json", j);
    std::printf("clamdem drop: peak force raw %.4g N, measured %.4g N; impulse %.4g N s; contact %.3g ms; "
                "e_eff %.3f; broken bonds %zu; %s; %.1f s\n",
                r.measured.peak_raw, r.measured.peak_measured, r.impulse,
                1e3 * (r.contact_end >= 0 ? r.contact_end - r.contact_start : 0.0), r.e_eff,
                sim.break_events().size(), r.fractured ? "FRACTURED" : "intact", wall_s);
    if (!r.separated)
        std::fprintf(stderr,
                     "clamdem drop: warning: the clam had not rebounded by max_time = %g s (its centre of mass moves "
                     "at %.3g m/s): e_eff, the impulse, the contact duration and the rebound are those of an "
                     "unfinished impact (summary.json: \"separated\": false); give a longer max_time\n",
                     s.max_time, r.v_final);
    return 0;
}

}  // namespace clamdem
