// clamdem synth SYNTH.yaml: synthetic measurements with a hidden effect, made
// with the project's own simulator, for testing compare and diagnose (and for
// anyone who wants to check that the loop finds what was hidden).
//
// Keys (paths relative to the file; SI):
//   format: clamfoam-synthetic-measurements   [required]
//   model: truth.yaml          [required] a comparison model (comparison.hpp)
//   hidden: {NAME: S}          effects switched on in the truth only (may be
//                              empty: the null case); --with-effect adds more
//   conditions:                a full grid of drop conditions
//     height: [0.95, 1.15, 1.35]        m
//     orientation: [flat, dorsal]       text
//   observables: [peak_force_measured, impulse, contact_duration, rebound_height]
//   replicates: 10             specimens per condition, [2, 1000]
//   noise: 0.03                relative standard deviation of one replicate
//                              (Gaussian), or {observable: value}; (0, 1)
//   seed: 1                    noise seed
//   output: data               folder for the measurement files
// Command line: --with-effect NAME=S, --seed N, --output DIR, --parallel N, --quiet.
// The truth is simulated once per condition (deterministic); replicate j of
// observable o is y_o (1 + noise_o z_j), z_j standard normal (splitmix64 +
// Box-Muller, the same numbers on every platform). Each table row reports the
// replicate mean, its standard uncertainty sd/sqrt(n), min, max and n.
// Writes: measurements.yaml (format clamfoam-measurements), one CSV per
// observable, replicates.csv and truth.json (the hidden effects, noise and
// the noise-free values).
#include "commands.hpp"
#include "mvm_report.hpp"

#include "dem/core/splitmix.hpp"
#include "dem/core/types.hpp"
#include "dem/experiments/drop_test.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/json.hpp"
#include "dem/io/yaml_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace clamdem {

using namespace dem;
namespace fs = std::filesystem;

namespace {

using Rng = dem::SplitMix64;

const char* unit_of(const std::string& o)
{
    if (o == "peak_force_measured" || o == "peak_force_raw") return "N";
    if (o == "impulse") return "N s";
    if (o == "contact_duration") return "s";
    if (o == "rebound_height") return "m";
    if (o == "broken_shell_bonds") return "count";
    return "1";
}

}  // namespace

int cmd_synth(int argc, char** argv)
{
    const char* usage = "usage: clamdem synth SYNTH.yaml [--with-effect NAME=S]... [--seed N] [--output DIR] [--parallel N] [--quiet]\n";
    std::string file;
    std::map<std::string, double> extra;
    long seed_override = -1;
    std::string out_override;
    int parallel = 0;
    bool quiet = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::cout << usage;
            return 0;
        } else if (a == "--with-effect") {
            add_effect_switch(extra, option_value("synth", argc, argv, i));
        } else if (a == "--seed") {
            seed_override = whole_option("synth", "--seed", option_value("synth", argc, argv, i), 0, max_seed);
        } else if (a == "--output") {
            out_override = option_value("synth", argc, argv, i);
        } else if (a == "--parallel") {
            parallel = positive_int_option("synth", "--parallel", option_value("synth", argc, argv, i));
        } else if (a == "--quiet") {
            quiet = true;
        } else if (!a.empty() && a[0] != '-' && file.empty()) {
            file = a;
        } else {
            std::cerr << "clamdem synth: unexpected argument '" << a << "'\n" << usage;
            return 2;
        }
    }
    if (file.empty()) {
        std::cerr << usage;
        return 2;
    }
    const io::YamlNode top = io::YamlNode::load(file);
    top.keys({"format", "model", "hidden", "conditions", "observables", "replicates", "noise", "seed", "output"});
    if (top.required("format").str() != "clamfoam-synthetic-measurements")
        top.child("format").fail("expected 'clamfoam-synthetic-measurements'");
    const fs::path base = fs::absolute(file).parent_path();
    const study::ComparisonModel model = load_model(base / top.required("model").str(), parallel);
    std::map<std::string, double> hidden;
    if (top.has("hidden")) {
        const io::YamlNode h = top.child("hidden");
        if (!h.is_map() && !h.node().IsNull()) h.fail("expected {effect_name: strength}");
        if (h.is_map())
            for (const auto& kv : h.node()) {
                const std::string n = kv.first.as<std::string>();
                const double s = h.child(n).num();
                effects::check_strength(effects::find(n, h.child(n).where()), s, h.child(n).where());
                hidden[n] = s;
            }
    }
    for (const auto& [k, s] : extra) hidden[k] = s;
    // The grid.
    std::vector<study::Condition> grid = {{}};
    const io::YamlNode cs = top.required("conditions");
    if (!cs.is_map()) cs.fail("expected {height: [..], orientation: [..]}");
    std::vector<std::string> cond_names;
    for (const auto& kv : cs.node()) {
        const std::string name = kv.first.as<std::string>();
        const io::YamlNode list = cs.child(name);
        if (!list.is_sequence() || list.size() == 0) list.fail("expected a non-empty list");
        if (name != "orientation" && name != "height") list.fail("a synthetic grid varies height and orientation only");
        cond_names.push_back(name);
        // Each value checked here, where the message can name it (not in a
        // drop of the cache), and once only (twice would double records).
        std::vector<std::string> seen_text;
        std::vector<double> seen_value;
        for (std::size_t i = 0; i < list.size(); ++i) {
            const io::YamlNode v = list.item(i);
            bool twice = false;
            if (name == "orientation") {
                const std::string o = v.str();
                try {
                    experiments::drop_orientation(o, 0);
                } catch (const InputError& e) {
                    v.fail(e.what());
                }
                twice = std::find(seen_text.begin(), seen_text.end(), o) != seen_text.end();
                seen_text.push_back(o);
            } else {
                const double h = v.num(experiments::min_drop_height, experiments::max_drop_height);
                twice = std::find(seen_value.begin(), seen_value.end(), h) != seen_value.end();
                seen_value.push_back(h);
            }
            if (twice) v.fail("given twice in " + name);
        }
        std::vector<study::Condition> next;
        for (const auto& g : grid)
            for (std::size_t i = 0; i < list.size(); ++i) {
                study::Condition c = g;
                if (name == "orientation") c.labels[name] = list.item(i).str();
                else c.values[name] = list.item(i).num(experiments::min_drop_height, experiments::max_drop_height);
                next.push_back(c);
            }
        grid = next;
    }
    std::vector<std::string> observables;
    {
        const io::YamlNode o = top.required("observables");
        if (!o.is_sequence() || o.size() == 0) o.fail("expected a list of observable names");
        for (std::size_t i = 0; i < o.size(); ++i) {
            const std::string n = o.item(i).str();
            const auto& known = study::drop_observables();
            if (std::find(known.begin(), known.end(), n) == known.end()) {
                std::string list;
                for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
                o.item(i).fail("not an observable of the drop test; valid: " + list);
            }
            observables.push_back(n);
        }
    }
    const int n = static_cast<int>(top.get_int("replicates", 10, 2, 1000));
    std::map<std::string, double> noise;
    {
        const io::YamlNode nz = top.required("noise");
        for (const auto& o : observables)
            noise[o] = nz.is_map() ? nz.required(o).num(0, 1, true) : nz.num(0, 1, true);
    }
    const std::uint64_t seed = seed_override >= 0 ? static_cast<std::uint64_t>(seed_override)
                                                  : static_cast<std::uint64_t>(top.get_int("seed", 1, 0, 1L << 53));
    const fs::path out = out_override.empty() ? base / top.get_str("output", "data") : fs::path(out_override);

    std::string label = "truth";
    for (const auto& [k, s] : hidden) label += " " + k + "=" + num(s);
    if (!quiet) std::cerr << "clamdem synth: " << label << ", " << grid.size() << " conditions x " << n << " replicates\n";
    const auto pred = study::predict(model, grid, {{label, hidden, {}, {}}}, quiet ? nullptr : &std::cerr);

    fs::create_directories(out);
    Rng rng{seed * 0x2545F4914F6CDD1Dull + 7};
    std::ostringstream yaml, reps;
    yaml << "# Synthetic measurements made by `clamdem synth " << fs::path(file).filename().string() << "`.\n"
         << "format: clamfoam-measurements\nversion: 1\n"
         << "source: \"clamdem synth: " << label << "; " << n << " replicates, seed " << seed << "\"\n"
         << "experiment: drop_test\nchain: \"synthetic\"\ntables:\n";
    reps << "observable,height_m,orientation,replicate,value\n";
    io::Json truth = io::Json::object();
    io::Json hj = io::Json::object();
    for (const auto& [k, s] : hidden) hj[k] = s;
    truth["hidden"] = hj;
    truth["seed"] = static_cast<long long>(seed);
    truth["replicates"] = n;
    io::Json values = io::Json::array();
    for (const auto& o : observables) {
        std::ostringstream csv;
        csv << "height_m,orientation,n,mean,uncertainty,min,max\n";
        for (std::size_t c = 0; c < grid.size(); ++c) {
            const double y = pred[0][c].at(o);
            double sum = 0, sq = 0, lo = 1e300, hi = -1e300;
            std::vector<double> v(static_cast<std::size_t>(n));
            for (int j = 0; j < n; ++j) {
                v[static_cast<std::size_t>(j)] = y * (1 + noise[o] * rng.normal());
                sum += v[static_cast<std::size_t>(j)];
                lo = std::min(lo, v[static_cast<std::size_t>(j)]);
                hi = std::max(hi, v[static_cast<std::size_t>(j)]);
            }
            const double mean = sum / n;
            for (double x : v) sq += (x - mean) * (x - mean);
            const double sd = std::sqrt(sq / (n - 1));
            const double h = grid[c].values.count("height") ? grid[c].values.at("height") : model.drop["height"].as<double>(1.3);
            const std::string ori = grid[c].labels.count("orientation") ? grid[c].labels.at("orientation")
                                                                         : model.drop["orientation"].as<std::string>("flat");
            csv << num(h, 10) << ',' << ori << ',' << n << ',' << num(mean, 12) << ',' << num(sd / std::sqrt(n), 12) << ','
                << num(lo, 12) << ',' << num(hi, 12) << '\n';
            for (int j = 0; j < n; ++j)
                reps << o << ',' << num(h, 10) << ',' << ori << ',' << j + 1 << ',' << num(v[static_cast<std::size_t>(j)], 12) << '\n';
            io::Json tv = io::Json::object();
            tv["observable"] = o;
            tv["conditions"] = grid[c].text();
            tv["noise_free"] = y;
            values.push_back(tv);
        }
        io::write_file_atomic(out / (o + ".csv"), csv.str());
        yaml << "  - file: " << o << ".csv\n    observable: " << o << "\n    unit: \"" << unit_of(o) << "\"\n"
             << "    value: mean\n    uncertainty: uncertainty\n    minimum: min\n    maximum: max\n    n_specimens: n\n"
             << "    conditions: {height: {column: height_m, unit: m}";
        if (std::find(cond_names.begin(), cond_names.end(), "orientation") != cond_names.end())
            yaml << ", orientation: {column: orientation, unit: text}";
        yaml << "}\n";
    }
    truth["values"] = values;
    io::write_file_atomic(out / "replicates.csv", reps.str());
    io::write_json(out / "truth.json", truth);
    io::write_file_atomic(out / "measurements.yaml", yaml.str());
    std::cout << "clamdem synth: " << label << ": " << observables.size() * grid.size() << " records in "
              << (out / "measurements.yaml").string() << "\n";
    return 0;
}

}  // namespace clamdem
