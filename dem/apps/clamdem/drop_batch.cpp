// clamdem drop-batch BATCH.yaml: many drop tests (heights x specimens) with
// specimen scatter, run as parallel, cached child processes (study::run_jobs),
// summarised as the fracture rate against height (beside the paper's Table 3)
// and the peak-force statistics at 130 cm (beside the paper's 3.5 / 4.67 / 6.1 N).
//
// Keys (SI; paths relative to the batch file):
//   base: drop_quick.yaml          [required] drop YAML (keys: drop.cpp); its
//                                  model, chain, physics ... are used as given
//   heights: [0.95, 1.00, ...]     m; or {from: 0.95, to: 1.35, step: 0.05} (the default)
//   specimens: 10                  per height
//   seed: 1                        specimen seed = seed*1000000 + 1000*height_index + specimen
//   orientation: random            per specimen; random is seeded by the specimen
//                                  seed, a fixed name (flat, dorsal ..) is used for all
//   scatter:
//     strength_cv: 0               coefficient of variation of a lognormal factor
//                                  (mean 1) on the shell-shell normal_strength, one
//                                  draw per specimen, applied through the drop
//                                  YAML's physics override; 0: off
//     size_cv: 0                   coefficient of variation of a lognormal
//                                  factor (mean 1) on the clam's linear size, one
//                                  draw per specimen, applied as the drop YAML's
//                                  specimen.size_scale (the model is scaled
//                                  geometrically, density kept: mass ~ scale^3);
//                                  clipped to [0.5, 2]; 0: off
//   vtk_interval: 0                s; VTK frames per specimen (0: none, the default)
//                                  (each specimen's dissipation tally is off unless the
//                                  base sets output.dissipation_tally: true)
//   parallel: 2                    child processes at a time
//   threads_per_job: 1             OMP_NUM_THREADS of each child
//   timeout: 0                     s per run; 0: none
//   output: DIR                    default <batch stem>_results next to the file
//   cache: cache                   run cache, relative to output
//
// Each specimen's resolved drop YAML (model as an absolute path, height,
// orientation, seed, physics) is a job `clamdem drop {input} --output {dir}`;
// its cache key includes that text, the model's model.yaml and particles.csv
// (Job::depends) and the content of this clamdem executable and the
// libclamdem it loads (study::program_fingerprint, hashed once, in
// Job::salt), so a rebuilt model or clamdem reruns the drops and an
// interrupted batch resumes.
// Writes into output: specimens.csv, fracture_rate.csv/.svg,
// peak_force.csv/.svg (the 130 cm specimens), batch_summary.json.
#include "commands.hpp"

#include "dem/core/splitmix.hpp"
#include "dem/core/types.hpp"
#include "dem/experiments/drop_test.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/json.hpp"
#include "dem/io/svg_plot.hpp"
#include "dem/io/yaml_node.hpp"
#include "dem/study/runner.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace clamdem {

namespace {

using namespace dem;
namespace fs = std::filesystem;

// The paper's Table 3 (shared/reference/table3_drop_fracture.csv): 10
// specimens per height.
struct PaperRate {
    int height_cm, fractured, n;
};
constexpr PaperRate table3[] = {{95, 1, 10},  {100, 5, 10}, {105, 7, 10}, {110, 6, 10}, {115, 2, 10},
                                {120, 4, 10}, {125, 9, 10}, {130, 10, 10}, {135, 10, 10}};
// shared/reference/drop_peak_force_130cm.csv: measured peak force of 10
// specimens at 130 cm, and the paper's simulated value.
constexpr double paper_force_min = 3.5, paper_force_mean = 4.67, paper_force_max = 6.1, paper_force_sim = 4.90;

const PaperRate* paper_rate(double h)
{
    const int cm = static_cast<int>(std::lround(100 * h));
    if (std::abs(100 * h - cm) > 1e-6) return nullptr;
    for (const auto& p : table3)
        if (p.height_cm == cm) return &p;
    return nullptr;
}

std::string g(double v, int prec = 10)
{
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", prec, v);
    return b;
}

using Rng = dem::SplitMix64;

fs::path self_exe()
{
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && !p.empty()) return p;
    return "clamdem";  // found on PATH
}

struct Specimen {
    int height_index = 0, index = 0;
    double height = 0;
    std::uint64_t seed = 0;
    std::string orientation;
    double strength_factor = 1, normal_strength = 0;
    double size_scale = 1;
};

struct Stats {
    std::size_t n = 0;
    double min = 0, mean = 0, max = 0, sd = 0;
};

Stats stats(const std::vector<double>& v)
{
    Stats s;
    s.n = v.size();
    if (v.empty()) return s;
    s.min = *std::min_element(v.begin(), v.end());
    s.max = *std::max_element(v.begin(), v.end());
    for (double x : v) s.mean += x / v.size();
    if (v.size() > 1) {
        double q = 0;
        for (double x : v) q += (x - s.mean) * (x - s.mean);
        s.sd = std::sqrt(q / (v.size() - 1));
    }
    return s;
}

// No runs: null figures (not zeros); one run: no sd.
io::Json stats_json(const Stats& s)
{
    io::Json j = io::Json::object();
    j["n"] = s.n;
    j["min"] = s.n ? io::Json(s.min) : io::Json();
    j["mean"] = s.n ? io::Json(s.mean) : io::Json();
    j["max"] = s.n ? io::Json(s.max) : io::Json();
    j["sd"] = s.n > 1 ? io::Json(s.sd) : io::Json();
    return j;
}

// A CSV field of the figure, empty without runs.
std::string field(std::size_t n, double v, int digits)
{
    return n ? g(v, digits) : std::string();
}

// The shell-shell normal strength the drop would use: the base drop YAML's
// physics override if it sets it, else the model's.
double base_shell_strength(const YAML::Node& drop, const fs::path& model_dir, const std::string& where)
{
    if (drop["physics"] && drop["physics"]["bonds"] && drop["physics"]["bonds"]["shell-shell"] &&
        drop["physics"]["bonds"]["shell-shell"]["normal_strength"]) {
        const YAML::Node v = drop["physics"]["bonds"]["shell-shell"]["normal_strength"];
        try {
            return v.as<double>();
        } catch (const YAML::Exception&) {
            throw InputError(where + ":" + std::to_string(v.Mark().line + 1)
                             + ": physics.bonds.shell-shell.normal_strength: expected a number");
        }
    }
    const YAML::Node m = YAML::LoadFile((model_dir / "model.yaml").string());
    const YAML::Node types = m["physics"]["bonds"]["types"];
    for (const auto& t : types)
        if (t["pair"] && t["pair"].size() == 2 && t["pair"][0].as<std::string>() == "shell" &&
            t["pair"][1].as<std::string>() == "shell" && t["normal_strength"])
            return t["normal_strength"].as<double>();
    throw InputError(where + ": scatter.strength_cv needs the shell-shell normal_strength, found neither in the base "
                             "drop file's physics nor in " + (model_dir / "model.yaml").string());
}

}  // namespace

int cmd_drop_batch(int argc, char** argv)
{
    fs::path file;
    int parallel_override = 0;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
            std::cout << "usage: clamdem drop-batch BATCH.yaml [--parallel N]\n"
                         "Drop tests over heights x specimens with scatter; fracture rate vs the paper's Table 3\n"
                         "and peak-force statistics at 130 cm (keys: dem/apps/clamdem/drop_batch.cpp).\n";
            return 0;
        } else if (!std::strcmp(argv[i], "--parallel")) {
            parallel_override = positive_int_option("drop-batch", "--parallel", option_value("drop-batch", argc, argv, i));
        } else if (file.empty()) file = argv[i];
        else throw UsageError(std::string("clamdem drop-batch: unexpected argument '") + argv[i] + "'");
    }
    if (file.empty()) throw UsageError("clamdem drop-batch: give the batch YAML file (see --help)");
    file = fs::absolute(file);
    const fs::path dir = file.parent_path();

    const io::YamlNode top = io::YamlNode::load(file);
    top.keys({"base", "heights", "specimens", "seed", "orientation", "scatter", "vtk_interval", "parallel",
              "threads_per_job", "timeout", "output", "cache"});
    const fs::path base_file = (dir / top.required("base").str()).lexically_normal();
    if (!fs::is_regular_file(base_file)) top.child("base").fail("no such drop file: " + base_file.string());
    std::vector<double> heights;
    if (top.has("heights") && top.child("heights").is_sequence()) {
        const io::YamlNode hs = top.child("heights");
        for (std::size_t i = 0; i < hs.size(); ++i) {
            const double h = hs.item(i).num(experiments::min_drop_height, experiments::max_drop_height);
            // A height twice would make two rows of half the specimens each.
            for (std::size_t k = 0; k < heights.size(); ++k)
                if (heights[k] == h)
                    hs.item(i).fail("the height " + hs.item(i).str() + " m is given twice (also heights[" + std::to_string(k)
                                    + "]); give more specimens instead");
            heights.push_back(h);
        }
        if (heights.empty()) hs.fail("no heights given");
    } else {
        const io::YamlNode hs = top.section("heights");
        if (!hs.is_map()) hs.fail("expected a list of heights [m], e.g. [0.95, 1.15, 1.30], or {from, to, step}");
        hs.keys({"from", "to", "step"});
        const double from = hs.get("from", 0.95, experiments::min_drop_height, experiments::max_drop_height),
                     to = hs.get("to", 1.35, experiments::min_drop_height, experiments::max_drop_height);
        const double step = hs.get("step", 0.05, 0, 10, true);
        if (to < from) {
            std::ostringstream m;
            m << "the range ends below its start (from " << from << " m, to " << to
              << " m; an end not given is its default, from 0.95 m, to 1.35 m)";
            hs.fail(m.str());
        }
        for (int i = 0; from + i * step <= to + 1e-9 * step; ++i) heights.push_back(std::round((from + i * step) * 1e9) / 1e9);
    }
    const int specimens = static_cast<int>(top.get_int("specimens", 10, 1, 100000));
    const long seed = top.get_int("seed", 1, 0, 1000000000L);
    const std::string orientation = top.get_choice("orientation", "random", {"flat", "anterior", "posterior", "dorsal", "ventral", "random"});
    const io::YamlNode sc = top.section("scatter");
    sc.keys({"strength_cv", "size_cv"});
    const double strength_cv = sc.get("strength_cv", 0.0, 0, 10);
    const double size_cv = sc.get("size_cv", 0.0, 0, 0.3);
    const double vtk_interval = top.get("vtk_interval", 0.0, 0, 10);
    study::RunnerOptions ro;
    ro.parallel = parallel_override > 0 ? parallel_override : static_cast<int>(top.get_int("parallel", 2, 1, 1024));
    ro.threads_per_job = static_cast<int>(top.get_int("threads_per_job", 1, 0, 1024));
    ro.timeout_s = top.get("timeout", 0.0, 0, 1e7);
    const fs::path out = dir / top.get_str("output", file.stem().string() + "_results");
    ro.cache_dir = out / top.get_str("cache", "cache");
    ro.progress = &std::cerr;
    ro.label = "drops";

    // The base drop file, with its model as an absolute path (the runs go to
    // the cache, so a relative path would no longer resolve).
    YAML::Node base;
    try {
        base = YAML::LoadFile(base_file.string());
    } catch (const std::exception& e) {
        throw InputError(file.string() + ": base " + base_file.string() + ": " + e.what());
    }
    if (!base.IsMap() || !base["model"]) throw InputError(base_file.string() + ": not a drop file (no model:)");
    check_drop_file(base_file);  // its mistakes once, with its own lines, not in every run
    const fs::path model_dir = fs::weakly_canonical(base_file.parent_path() / base["model"].as<std::string>());
    if (!fs::exists(model_dir / "model.yaml"))
        throw InputError(base_file.string() + ": model " + model_dir.string() +
                         " has no model.yaml (build it first: clamdem build, tutorials/clamdem/clamModel)");
    {   // the case the base makes of its model (a physics override the model refuses), once
        std::ifstream in(base_file);
        std::stringstream text;
        text << in.rdbuf();
        check_drop_case(text.str(), base_file.string(), base_file.parent_path());
    }
    base["model"] = model_dir.string();
    base["output"]["vtk_interval"] = g(vtk_interval);
    // The batch reports no energies: the tally is off unless the base asks for it.
    if (!base["output"]["dissipation_tally"]) base["output"]["dissipation_tally"] = false;
    const double strength0 = strength_cv > 0 ? base_shell_strength(base, model_dir, base_file.string()) : 0;
    const double sig = std::sqrt(std::log1p(strength_cv * strength_cv)), mu = -0.5 * sig * sig;
    const double sig_size = std::sqrt(std::log1p(size_cv * size_cv)), mu_size = -0.5 * sig_size * sig_size;

    std::vector<Specimen> spec;
    std::vector<study::Job> jobs;
    const std::string exe = self_exe().string();
    const std::string exe_salt = study::program_fingerprint(exe);  // once: the exe and libclamdem are MBs
    for (std::size_t ih = 0; ih < heights.size(); ++ih)
        for (int k = 0; k < specimens; ++k) {
            Specimen s;
            s.height_index = static_cast<int>(ih);
            s.index = k + 1;
            s.height = heights[ih];
            s.seed = static_cast<std::uint64_t>(seed) * 1000000u + 1000u * ih + k + 1;
            s.orientation = orientation;
            YAML::Node d = YAML::Clone(base);
            d["height"] = g(s.height);
            d["orientation"] = s.orientation;
            d["seed"] = s.seed;
            if (strength_cv > 0) {
                Rng r{s.seed ^ 0x5DEECE66Dull};
                s.strength_factor = std::exp(mu + sig * r.normal());
                s.normal_strength = strength0 * s.strength_factor;
                d["physics"]["bonds"]["shell-shell"]["normal_strength"] = g(s.normal_strength, 17);
            }
            if (size_cv > 0) {
                // Its own stream, so that switching size scatter on leaves
                // the strength draws as they were
                Rng r{s.seed ^ 0x9E3779B97F4A7C15ull};
                s.size_scale = std::clamp(std::exp(mu_size + sig_size * r.normal()), 0.5, 2.0);
                d["specimen"]["size_scale"] = g(s.size_scale, 17);
            }
            YAML::Emitter em;
            em << d;
            study::Job j;
            char name[64];
            std::snprintf(name, sizeof name, "h%.0fcm/specimen%02d", 100 * s.height, s.index);
            j.name = name;
            j.input_text = std::string("# generated by clamdem drop-batch from ") + base_file.string() + "\n" + em.c_str() + "\n";
            j.input_file = "drop.in.yaml";  // drop.cpp writes its resolved drop.yaml beside it
            j.command = {exe, "drop", "{input}", "--output", "{dir}"};
            j.depends = {model_dir / "model.yaml", model_dir / "particles.csv"};
            j.salt = exe_salt;
            jobs.push_back(j);
            spec.push_back(s);
        }
    std::cerr << "clamdem drop-batch: " << heights.size() << " heights x " << specimens << " specimens = " << jobs.size()
              << " drops, " << ro.parallel << " at a time, cache " << ro.cache_dir.string() << "\n";
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<study::RunResult> res = study::run_jobs(jobs, ro);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // Per specimen.
    auto num = [](const io::Json& j, const char* a, const char* b = nullptr) {
        const io::Json* p = j.find(a);
        if (p && b) p = p->find(b);
        return p ? p->as_double() : std::numeric_limits<double>::quiet_NaN();
    };
    std::string csv = "height_cm,specimen,seed,orientation,strength_factor,size_scale,status,fractured,broken_shell_shell,"
                      "largest_crack_mm,peak_raw_N,peak_measured_N,impulse_N_s,restitution,wall_s,run_dir\n";
    std::size_t n_failed = 0, n_cached = 0;
    double run_wall = 0;
    for (std::size_t i = 0; i < res.size(); ++i) {
        const auto& r = res[i];
        const auto& s = spec[i];
        if (!r.ok()) ++n_failed;
        if (r.status == study::RunStatus::cached) ++n_cached;
        run_wall += r.wall_s;
        const io::Json* fr = r.ok() ? r.summary.find("fractured") : nullptr;
        csv += g(100 * s.height, 6) + "," + std::to_string(s.index) + "," + std::to_string(s.seed) + "," + s.orientation +
               "," + g(s.strength_factor, 6) + "," + g(s.size_scale, 6) + "," + study::to_string(r.status) + "," +
               (fr ? (fr->as_bool() ? "1" : "0") : "") + ",";
        if (r.ok()) {
            csv += g(num(r.summary, "broken_bonds", "shell-shell"), 8) + "," + g(1e3 * num(r.summary, "largest_crack_m"), 6) +
                   "," + g(num(r.summary, "peak_force", "raw_N"), 8) + "," + g(num(r.summary, "peak_force", "measured_N"), 8) +
                   "," + g(num(r.summary, "impulse_N_s"), 8) + "," + g(num(r.summary, "restitution_effective"), 6);
        } else {
            csv += ",,,,,";
        }
        csv += "," + g(r.wall_s, 4) + "," + r.dir.string() + "\n";
    }
    fs::create_directories(out);
    io::write_file_atomic(out / "specimens.csv", csv);

    // Fracture rate per height.
    io::Json summary = io::Json::object();
    summary["batch"] = file.string();
    summary["base"] = base_file.string();
    summary["model"] = model_dir.string();
    summary["specimens_per_height"] = specimens;
    summary["orientation"] = orientation;
    summary["strength_cv"] = strength_cv;
    summary["runs"] = res.size();
    summary["cached"] = n_cached;
    summary["failed"] = n_failed;
    summary["wall_seconds"] = wall;
    summary["run_seconds_total"] = run_wall;
    summary["fracture_criterion"] = "largest cluster of broken shell-shell bonds spans >= crack_length (clamdem drop)";
    csv = "height_cm,n,fractured,rate,paper_n,paper_fractured,paper_rate\n";
    plot::Series sim_s, pap_s;
    sim_s.label = "model (" + std::to_string(specimens) + " specimens per height)";
    sim_s.style = plot::Style::line_markers;
    pap_s.label = "Xu et al. Table 3 (10 per height)";
    pap_s.style = plot::Style::line_markers;
    pap_s.dashed = true;
    io::Json rates = io::Json::array();
    double sq = 0;
    int n_cmp = 0;
    for (std::size_t ih = 0; ih < heights.size(); ++ih) {
        int n = 0, f = 0;
        for (std::size_t i = 0; i < res.size(); ++i)
            if (spec[i].height_index == static_cast<int>(ih) && res[i].ok()) {
                ++n;
                f += res[i].summary.at("fractured").as_bool() ? 1 : 0;
            }
        const double rate = n ? static_cast<double>(f) / n : std::numeric_limits<double>::quiet_NaN();
        const PaperRate* p = paper_rate(heights[ih]);
        csv += g(100 * heights[ih], 6) + "," + std::to_string(n) + "," + std::to_string(f) + "," + (n ? g(rate, 4) : "") + "," +
               (p ? std::to_string(p->n) + "," + std::to_string(p->fractured) + "," + g(double(p->fractured) / p->n, 4) : ",,") +
               "\n";
        io::Json r = io::Json::object();
        r["height_cm"] = std::stod(g(100 * heights[ih], 12));  // 115, not 114.99999999999999
        r["n"] = n;
        r["fractured"] = f;
        r["rate"] = n ? io::Json(rate) : io::Json();
        r["paper_rate"] = p ? io::Json(double(p->fractured) / p->n) : io::Json();
        rates.push_back(r);
        sim_s.x.push_back(100 * heights[ih]);
        sim_s.y.push_back(rate);
        if (p) {
            pap_s.x.push_back(100 * heights[ih]);
            pap_s.y.push_back(double(p->fractured) / p->n);
            if (n) {
                sq += (rate - double(p->fractured) / p->n) * (rate - double(p->fractured) / p->n);
                ++n_cmp;
            }
        }
    }
    io::write_file_atomic(out / "fracture_rate.csv", csv);
    summary["fracture_rate"] = rates;
    summary["fracture_rate_rms_difference_vs_table3"] = n_cmp ? io::Json(std::sqrt(sq / n_cmp)) : io::Json();
    {
        plot::Figure f;
        f.title = "Fracture rate against drop height";
        f.x_axis.label = "drop height (cm)";
        f.y_axis.label = "fracture rate";
        f.y_axis.min = -0.05;
        f.y_axis.max = 1.05;
        f.series = {sim_s};
        if (!pap_s.x.empty()) f.series.push_back(pap_s);
        plot::write_svg(out / "fracture_rate.svg", f);
    }

    // Peak force at 130 cm.
    std::vector<double> meas, raw, idx;
    for (std::size_t i = 0; i < res.size(); ++i)
        if (std::abs(spec[i].height - 1.30) < 1e-6 && res[i].ok()) {
            meas.push_back(num(res[i].summary, "peak_force", "measured_N"));
            raw.push_back(num(res[i].summary, "peak_force", "raw_N"));
            idx.push_back(spec[i].index);
        }
    const Stats sm = stats(meas), sr = stats(raw);
    csv = "quantity,n,min_N,mean_N,max_N,sd_N\n";
    for (const auto& [name, st] : {std::pair<const char*, const Stats&>{"model_measured", sm}, {"model_raw", sr}})
        csv += std::string(name) + "," + std::to_string(st.n) + "," + field(st.n, st.min, 6) + "," + field(st.n, st.mean, 6)
               + "," + field(st.n, st.max, 6) + "," + field(st.n > 1, st.sd, 4) + "\n";
    csv += "paper_measured,10," + g(paper_force_min) + "," + g(paper_force_mean) + "," + g(paper_force_max) + ",\n";
    csv += "paper_simulated,1,," + g(paper_force_sim) + ",,\n";
    io::write_file_atomic(out / "peak_force.csv", csv);
    {
        io::Json p = io::Json::object();
        p["height_cm"] = 130;
        p["measured_N"] = stats_json(sm);
        p["raw_N"] = stats_json(sr);
        p["paper_measured_N"]["min"] = paper_force_min;
        p["paper_measured_N"]["mean"] = paper_force_mean;
        p["paper_measured_N"]["max"] = paper_force_max;
        p["paper_simulated_N"] = paper_force_sim;
        if (sm.n) p["relative_error_measured_mean"] = std::abs(sm.mean - paper_force_mean) / paper_force_mean;
        summary["peak_force_130cm"] = p;
    }
    if (!meas.empty()) {
        // Log axis: the raw contact peaks are one to two orders above the readings.
        plot::Figure f;
        f.title = "Peak force at 130 cm";
        f.x_axis.label = "specimen";
        f.y_axis.label = "peak force (N)";
        f.y_axis.log = true;
        plot::Series a, b;
        a.label = "model, measured (gauge chain)";
        a.style = plot::Style::markers;
        a.x = idx;
        a.y = meas;
        b.label = "model, raw contact force";
        b.style = plot::Style::markers;
        b.x = idx;
        b.y = raw;
        f.series = {a, b};
        f.ref_lines.push_back(plot::RefLine::horizontal(paper_force_mean, "paper mean 4.67 N", "#d62728"));
        f.ref_lines.push_back(plot::RefLine::horizontal(paper_force_min, "paper min 3.5 / max 6.1 N", "#999999"));
        f.ref_lines.push_back(plot::RefLine::horizontal(paper_force_max, "", "#999999"));
        plot::write_svg(out / "peak_force.svg", f);
    }
    io::write_json(out / "batch_summary.json", summary);

    std::printf("clamdem drop-batch: %zu drops (%zu cached, %zu failed) in %.1f s; results in %s\n", res.size(), n_cached,
                n_failed, wall, out.string().c_str());
    std::printf("  height_cm   n  fractured  rate   paper\n");
    for (std::size_t ih = 0; ih < heights.size(); ++ih) {
        const auto& r = rates.at(ih);
        const PaperRate* p = paper_rate(heights[ih]);
        std::printf("  %9.6g %3lld %10lld  %5s  %5s\n", 100 * heights[ih], static_cast<long long>(r.at("n").as_double()),
                    static_cast<long long>(r.at("fractured").as_double()),
                    r.at("n").as_double() > 0 ? g(r.at("rate").as_double(), 3).c_str() : "-",
                    p ? g(double(p->fractured) / p->n, 3).c_str() : "-");
    }
    if (sm.n)
        std::printf("  130 cm peak force, measured: min %.3g / mean %.3g / max %.3g N (paper 3.5 / 4.67 / 6.1 N); "
                    "raw: %.4g / %.4g / %.4g N\n",
                    sm.min, sm.mean, sm.max, sr.min, sr.mean, sr.max);
    if (n_failed) {
        std::cerr << "clamdem drop-batch: " << study::failure_report(res);
        return 1;
    }
    return 0;
}

}  // namespace clamdem
