#include "dem/io/yaml_node.hpp"
#include "dem/study/calibration.hpp"
#include "dem/study/canonical.hpp"

#include "dem/core/types.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/csv.hpp"
#include "dem/io/errors.hpp"
#include "dem/io/html_report.hpp"
#include "dem/io/json.hpp"
#include "dem/io/svg_plot.hpp"
#include "dem/study/design.hpp"
#include "dem/study/design_check.hpp"
#include "dem/study/effects.hpp"
#include "dem/study/input_template.hpp"
#include "dem/study/model_fit.hpp"
#include "dem/study/optimise.hpp"
#include "dem/study/runner.hpp"
#include "dem/study/steepest.hpp"
#include "dem/study/study_plots.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace dem::study {

namespace fs = std::filesystem;

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

// Strict YAML access: file:line: key.path in every message.
using Y = io::YamlNode;

// ---- the study ---------------------------------------------------------------
struct Response {
    std::string name = "response", unit;
    fs::path base;
    std::string base_text;
    std::vector<std::pair<std::string, double>> set;
    std::string input_file = "input.yaml";
    std::vector<std::string> command;
    std::string observable;
    std::string observable_where;  // file:line: key, for a path the summaries lack
    int parallel = 1, threads_per_job = 0;
    double timeout = 0;
    fs::path cache;
    std::vector<fs::path> depends;  // files whose content enters every run's cache key
    bool runnable() const { return !command.empty(); }
};

struct StudyFactor {
    Factor f;
    std::vector<std::string> keys;
    double fixed = nan_v;
    double fixed_value() const { return std::isfinite(fixed) ? fixed : f.to_actual(0); }
};

struct Stage {
    std::string name, type;
    Y y;
};

struct Study {
    std::string name;
    fs::path file, dir, out;
    double target = nan_v, target_unc = 0;
    std::string target_unit;
    std::vector<StudyFactor> factors;
    Response response;
    std::vector<Stage> stages;

    std::size_t factor_index(const Y& at, const std::string& n) const
    {
        std::string l;
        for (std::size_t i = 0; i < factors.size(); ++i) {
            if (factors[i].f.name == n) return i;
            l += (l.empty() ? "" : ", ") + factors[i].f.name;
        }
        at.fail("unknown factor '" + n + "'; factors: " + l);
    }
};

std::string read_text(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    if (!in) throw InputError(p.string() + ": cannot be read");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The model files of a base input with a top-level `model: DIR` (a clamdem
// drop or jet input), so that a rebuilt model reruns the runs. The path is
// resolved as the run will resolve it: relative to its input file in
// <cache>/<key>/, which is one folder below the cache whatever the key.
std::vector<fs::path> model_files(const Response& R)
{
    std::vector<fs::path> files;
    if (R.base_text.empty()) return files;
    YAML::Node b;
    try {
        b = YAML::Load(R.base_text);
    } catch (const YAML::Exception&) {
        return files;  // substitute_yaml reports the error with its line
    }
    if (!b.IsMap() || !b["model"] || !b["model"].IsScalar()) return files;
    const fs::path m = b["model"].as<std::string>();
    const fs::path dir = (m.is_absolute() ? m : fs::absolute(R.cache) / "key" / m).lexically_normal();
    // Not a clam model folder (or not built yet: the run reports that itself).
    if (!fs::is_regular_file(dir / "model.yaml")) return files;
    for (const char* f : {"model.yaml", "particles.csv"})
        if (fs::is_regular_file(dir / f)) files.push_back(dir / f);
    return files;
}

Study parse_study(const fs::path& file)
{
    Study s;
    s.file = fs::absolute(file);
    s.dir = s.file.parent_path();
    const Y top = Y::load(file);
    top.keys({"name", "output", "target", "factors", "response", "stages"});
    s.name = top.has("name") ? top.child("name").str() : s.file.stem().string();
    s.out = s.dir / (top.has("output") ? top.child("output").str() : s.file.stem().string() + "_results");
    {
        const Y t = top.required("target");
        t.keys({"value", "uncertainty", "unit"});
        s.target = t.required("value").num();
        if (s.target == 0) t.child("value").fail("the target must not be 0 (the error is relative to it)");
        if (t.has("uncertainty")) s.target_unc = t.child("uncertainty").num(0);
        if (t.has("unit")) s.target_unit = t.child("unit").str();
    }
    const Y fl = top.required("factors");
    if (!fl.node().IsSequence() || fl.size() == 0) fl.fail("expected a non-empty list of factors");
    for (std::size_t i = 0; i < fl.size(); ++i) {
        const Y f = fl.item(i);
        f.keys({"name", "key", "keys", "low", "high", "fixed", "coding", "unit"});
        StudyFactor sf;
        sf.f.name = f.required("name").str();
        for (const auto& o : s.factors)
            if (o.f.name == sf.f.name) f.child("name").fail("duplicate factor name '" + sf.f.name + "'");
        sf.f.low = f.required("low").num();
        sf.f.high = f.required("high").num();
        if (f.has("coding")) sf.f.coding = f.child("coding").choice({"linear", "log"}) == "log" ? Coding::log : Coding::linear;
        if (f.has("unit")) sf.f.unit = f.child("unit").str();
        if (f.has("key")) sf.keys.push_back(f.child("key").str());
        if (f.has("keys")) {
            for (const auto& k : f.child("keys").strings()) sf.keys.push_back(k);
        }
        if (f.has("fixed")) {
            sf.fixed = f.child("fixed").num();
            if (!(sf.fixed >= std::min(sf.f.low, sf.f.high) && sf.fixed <= std::max(sf.f.low, sf.f.high))) {
                std::ostringstream m;
                m << "the fixed value " << sf.fixed << " is outside the factor's range [" << sf.f.low << ", " << sf.f.high
                  << "]";
                f.child("fixed").fail(m.str());
            }
        }
        try {
            sf.f.check();
        } catch (const std::invalid_argument& e) {
            f.fail(e.what());
        }
        sf.f.key = sf.keys.empty() ? "" : sf.keys[0];
        s.factors.push_back(sf);
    }
    if (top.has("response")) {
        const Y r = top.child("response");
        r.keys({"name", "unit", "base", "set", "input_file", "command", "observable", "parallel", "threads_per_job",
                "timeout", "cache", "depends"});
        Response& R = s.response;
        if (r.has("name")) R.name = r.child("name").str();
        if (r.has("unit")) R.unit = r.child("unit").str();
        if (r.has("command")) {
            R.command = r.child("command").strings();
            if (R.command.empty()) r.child("command").fail("the command is empty");
            R.observable = r.required("observable").str();
            R.observable_where = r.child("observable").where();
            // A program given with a relative path is relative to the study file.
            if (R.command[0].find('/') != std::string::npos && fs::path(R.command[0]).is_relative())
                R.command[0] = (s.dir / R.command[0]).lexically_normal().string();
        }
        if (r.has("base")) {
            R.base = s.dir / r.child("base").str();
            R.base_text = read_text(R.base);
        }
        if (r.has("set")) {
            const Y st = r.child("set");
            if (!st.node().IsMap()) st.fail("expected a mapping PATH: VALUE");
            for (const auto& kv : st.node()) R.set.emplace_back(kv.first.as<std::string>(), st.child(kv.first.as<std::string>()).num());
        }
        if (r.has("input_file")) R.input_file = r.child("input_file").str();
        if (r.has("parallel")) R.parallel = r.child("parallel").integer(1, 1024);
        if (r.has("threads_per_job")) R.threads_per_job = r.child("threads_per_job").integer(0, 1024);
        if (r.has("timeout")) R.timeout = r.child("timeout").num(0);
        R.cache = s.out / (r.has("cache") ? r.child("cache").str() : "cache");
        if (r.has("depends")) {
            const Y dy = r.child("depends");
            if (!dy.node().IsSequence()) dy.fail("expected a list of files");
            for (std::size_t i = 0; i < dy.size(); ++i) {
                const fs::path d = (s.dir / dy.item(i).str()).lexically_normal();
                if (!fs::is_regular_file(d)) dy.item(i).fail("'" + d.string() + "' is not a readable file");
                R.depends.push_back(d);
            }
        }
        for (const auto& m : model_files(R)) R.depends.push_back(m);
        if (R.runnable())
            for (const auto& f : s.factors)
                if (f.keys.empty() && !R.base_text.empty())
                    r.fail("factor '" + f.f.name + "' has no model key, so runs cannot set it (give key: PATH)");
        // Every key the runs will set, tried on the base now: a misspelt key
        // is named at its line here, before the study writes anything.
        if (R.runnable() && !R.base_text.empty())
            for (const auto& [key, v] : R.set) {
                try {
                    substitute_yaml(R.base_text, R.base.string(), {{key, v}});
                } catch (const InputError& e) {
                    r.child("set").child(key).fail(e.what());
                }
            }
        if (R.runnable() && !R.base_text.empty())
            for (std::size_t i = 0; i < s.factors.size(); ++i)
                for (std::size_t k = 0; k < s.factors[i].keys.size(); ++k) {
                    try {
                        substitute_yaml(R.base_text, R.base.string(), {{s.factors[i].keys[k], s.factors[i].fixed_value()}});
                    } catch (const InputError& e) {
                        const Y f = fl.item(i);
                        const bool one = f.has("key");
                        (one && k == 0 ? f.child("key") : f.child("keys").item(one ? k - 1 : k)).fail(e.what());
                    }
                }
    }
    const Y st = top.required("stages");
    if (!st.node().IsSequence() || st.size() == 0) st.fail("expected a non-empty list of stages");
    std::set<std::string> names;
    for (std::size_t i = 0; i < st.size(); ++i) {
        const Y g = st.item(i);
        Stage sg{g.required("name").str(), g.required("type").choice({"pb", "factorial", "steepest", "bbd", "ccd", "optimise", "verify"}), g};
        if (!names.insert(sg.name).second) g.child("name").fail("duplicate stage name '" + sg.name + "'");
        static const std::map<std::string, std::vector<const char*>> valid = {
            {"pb", {"name", "type", "factors", "runs", "table", "units", "response_column", "corrections", "allow_design_errors"}},
            {"factorial", {"name", "type", "factors", "generators", "table", "units", "response_column", "corrections", "allow_design_errors", "box"}},
            {"steepest", {"name", "type", "from", "factors", "steps", "step", "direction", "clamp", "table", "units", "response_column"}},
            {"bbd", {"name", "type", "factors", "centre_points", "box", "box_from", "table", "units", "response_column", "corrections", "allow_design_errors"}},
            {"ccd", {"name", "type", "factors", "centre_points", "alpha", "box", "box_from", "table", "units", "response_column", "corrections", "allow_design_errors"}},
            {"optimise", {"name", "type", "from"}},
            {"verify", {"name", "type", "from"}}};
        const auto& v = valid.at(sg.type);
        std::set<std::string> ok(v.begin(), v.end());
        for (const auto& kv : g.node()) {
            const std::string k = kv.first.as<std::string>();
            if (!ok.count(k)) {
                std::string l;
                for (const auto* o : v) l += (l.empty() ? "" : ", ") + std::string(o);
                Y{g.file(), kv.first, g.path() + "." + k}.fail("unknown key '" + k + "' for a " + sg.type + " stage; valid keys: " + l);
            }
        }
        s.stages.push_back(sg);
    }
    // Each stage's references and values, before any run: a mistake in a
    // late stage would otherwise show after the earlier stages' drops. (The
    // stages read them again, with the same ranges, when they run.)
    std::map<std::string, std::string> type_of;                  // the earlier stages
    std::map<std::string, std::vector<std::string>> factors_of;  // and the factors they vary
    for (const Stage& sg : s.stages) {
        const Y& g = sg.y;
        auto earlier = [&](const char* key, std::initializer_list<const char*> types) {
            if (!g.has(key)) return;
            const Y at = g.child(key);
            const auto it = type_of.find(at.str());
            if (it == type_of.end()) at.fail("no earlier stage named '" + at.str() + "'");
            for (const auto* t : types)
                if (it->second == t) return;
            at.fail("stage '" + at.str() + "' is a " + it->second + " stage, which cannot be used here");
        };
        std::vector<std::string> fn;  // the factors the stage varies
        if (g.has("factors")) {
            const Y fy = g.child("factors");
            fy.strings();  // a list of names
            for (std::size_t i = 0; i < fy.size(); ++i) {
                const std::string n = fy.item(i).str();
                s.factor_index(fy.item(i), n);
                if (std::find(fn.begin(), fn.end(), n) != fn.end())
                    fy.item(i).fail("factor '" + n + "' is listed twice in this stage");
                fn.push_back(n);
            }
        } else {
            for (const auto& f : s.factors) fn.push_back(f.f.name);
        }
        const int k = static_cast<int>(fn.size());
        const bool table = g.has("table");
        if (g.has("units")) g.child("units").choice({"coded", "actual"});
        if (g.has("allow_design_errors")) g.child("allow_design_errors").boolean();
        // The design itself, as the stage will make it. A screening design
        // needs an error degree of freedom for its t tests: k + 2 runs.
        const Y& fat = g.has("factors") ? g.child("factors") : g;
        const auto saturated = [&](std::size_t runs, const std::string& what) {
            if (table || runs > static_cast<std::size_t>(k) + 1) return;
            fat.fail(std::to_string(k) + " factors in the " + std::to_string(runs) + " runs of " + what +
                     " leave no degree of freedom for the error of the main effects (at most " +
                     std::to_string(static_cast<long>(runs) - 2) + " factors)");
        };
        if (sg.type == "pb") {
            const long runs = g.has("runs") ? g.child("runs").integer(12, 24) : 12;
            try {
                plackett_burman(static_cast<int>(runs), k);
            } catch (const std::invalid_argument& e) {
                (g.has("runs") ? g.child("runs") : g).fail(e.what());
            }
            saturated(static_cast<std::size_t>(runs), "this Plackett-Burman design (runs: 12, 20 or 24)");
        }
        if (sg.type == "factorial") {
            Design d;
            try {
                d = g.has("generators") ? fractional_factorial(k, g.child("generators").strings()) : full_factorial(k);
            } catch (const std::invalid_argument& e) {
                (g.has("generators") ? g.child("generators") : fat).fail(e.what());
            }
            saturated(d.coded.size(), g.has("generators") ? "this fractional factorial" : "this full factorial");
        }
        if ((sg.type == "bbd" || sg.type == "ccd") && !table) {
            const int nc = g.has("centre_points") ? static_cast<int>(g.child("centre_points").integer(0, 100)) : 3;
            try {
                if (sg.type == "bbd")
                    box_behnken(k, nc);
                else
                    central_composite(k, CcdType::face_centred, nc);
            } catch (const std::invalid_argument& e) {
                fat.fail(e.what());
            }
        }
        if (sg.type == "steepest") {
            earlier("from", {"pb", "factorial"});
            // The path moves the factors the screening estimated.
            if (g.has("from"))
                for (std::size_t i = 0; i < fn.size(); ++i) {
                    const auto& from_f = factors_of.at(g.child("from").str());
                    if (std::find(from_f.begin(), from_f.end(), fn[i]) != from_f.end()) continue;
                    (g.has("factors") ? g.child("factors").item(i) : g)
                        .fail("factor '" + fn[i] + "' was not in stage '" + g.child("from").str() + "'" +
                              (g.has("factors") ? "" : " (give factors: the ones the path moves)"));
                }
            if (g.has("steps")) g.child("steps").integer(1, 100);
            if (g.has("step")) g.child("step").num(1e-6, 100);
            if (g.has("direction")) g.child("direction").choice({"auto", "ascent", "descent"});
            if (g.has("clamp")) g.child("clamp").boolean();
        }
        if (sg.type == "bbd" || sg.type == "ccd") {
            earlier("box_from", {"steepest"});
            if (g.has("centre_points")) g.child("centre_points").integer(0, 100);
            if (sg.type == "ccd" && g.has("alpha")) g.child("alpha").choice({"face_centred", "rotatable"});
        }
        if (sg.type == "optimise") earlier("from", {"bbd", "ccd"});
        if (sg.type == "verify") earlier("from", {"optimise"});
        if ((sg.type == "optimise" || sg.type == "verify") && !g.has("from")) g.fail("missing required key 'from'");
        type_of[sg.name] = sg.type;
        factors_of[sg.name] = fn;
    }
    return s;
}

// ---- per-stage state -------------------------------------------------------------
struct State {
    std::string type;
    // The fitted column: the study's response, or a stage's response_column.
    // Only the study's response has a target, so only it gets e.
    std::string response;
    bool on_target = true;
    std::vector<std::size_t> fidx;  // study factor indices varied by the stage
    std::vector<Factor> box;        // their coding (low/high) in this stage
    Rows coded;
    std::vector<double> y;
    std::vector<int> labels;
    std::optional<EffectsAnalysis> effects;
    std::optional<ModelFit> fit;
    std::optional<SteepestPath> path;
    std::size_t best = 0;
    std::vector<std::vector<double>> actual;  // rows in actual units
    std::optional<OptimumResult> opt;
    std::vector<double> opt_actual;
};

std::string fmt(double v, int sig = 4)
{
    if (!std::isfinite(v)) return std::isnan(v) ? "" : (v > 0 ? "inf" : "-inf");
    char b[48];
    std::snprintf(b, sizeof b, "%.*g", sig, v);
    return b;
}

std::string fmt_p(double p)
{
    if (!std::isfinite(p)) return "";
    if (p < 1e-4) return "< 0.0001";
    char b[32];
    std::snprintf(b, sizeof b, "%.4f", p);
    return b;
}

// A p value in a markdown table: significant at 5 % gets a star.
std::string md_p(double p) { return fmt_p(p) + (std::isfinite(p) && p < 0.05 ? " *" : ""); }

class Calibration {
public:
    Calibration(Study s, const CalibrateOptions& o, std::ostream& log)
        : s_(std::move(s)), opt_(o), log_(log), html_("Calibration report: " + s_.name)
    {
    }

    int run()
    {
        fs::create_directories(s_.out);
        html_intro();
        md_ << "# Calibration report: " << s_.name << "\n\n"
            << "Study file: `" << s_.file.string() << "`  \n"
            << "Target: " << fmt(s_.target) << " " << s_.target_unit << " (uncertainty " << fmt(s_.target_unc) << ")  \n"
            << "Response: " << s_.response.name << (s_.response.unit.empty() ? "" : " (" + s_.response.unit + ")")
            << "; the error minimised is e = |F_exp - F_sim| / F_exp.\n\n## Factors\n\n"
            << "| factor | coding | low (-1) | high (+1) | fixed value when not varied | model key(s) |\n|---|---|---|---|---|---|\n";
        for (const auto& f : s_.factors) {
            std::string k;
            for (const auto& kk : f.keys) k += (k.empty() ? "" : ", ") + ("`" + kk + "`");
            md_ << "| " << f.f.name << " | " << to_string(f.f.coding) << " | " << fmt(f.f.low) << " | " << fmt(f.f.high) << " | "
                << fmt(f.fixed_value()) << " | " << k << " |\n";
        }
        md_ << "\n";
        for (const auto& st : s_.stages) {
            log_ << "== stage '" << st.name << "' (" << st.type << ")\n";
            md_ << "## Stage `" << st.name << "` (" << st.type << ")\n\n";
            html_.heading("Stage " + st.name + " (" + stage_title(st.type) + ")");
            const fs::path dir = s_.out / st.name;
            fs::create_directories(dir);
            State S;
            S.type = st.type;
            S.response = s_.response.name;
            try {
                if (st.type == "pb" || st.type == "factorial") screening(st, S, dir);
                else if (st.type == "steepest") steepest(st, S, dir);
                else if (st.type == "bbd" || st.type == "ccd") surface(st, S, dir);
                else if (st.type == "optimise") optimise(st, S, dir);
                else verify(st, S, dir);
            } catch (const std::exception& e) {
                // The reports still show what was found, above all the design
                // check that stopped the study.
                md_ << "**The study stopped here:** " << e.what() << "\n";
                html_.paragraph(std::string("The study stopped here: ") + e.what(), "fail");
                summary_.push_back({st.name + ": stopped (" + first_line(e.what()) + ")", "fail"});
                write_reports();
                throw;
            }
            states_[st.name] = std::move(S);
        }
        write_reports();
        return 0;
    }

private:
    static std::string stage_title(const std::string& type)
    {
        static const std::map<std::string, std::string> t = {
            {"pb", "Plackett-Burman screening"}, {"factorial", "two-level factorial"},
            {"steepest", "path of steepest ascent/descent"}, {"bbd", "Box-Behnken response surface"},
            {"ccd", "central composite response surface"}, {"optimise", "optimiser"}, {"verify", "verification run"}};
        return t.at(type);
    }

    static std::string first_line(const std::string& t) { return t.substr(0, t.find('\n')); }

    void html_intro()
    {
        html_.paragraph("Study file: " + s_.file.string() + ". Target: " + fmt(s_.target) + " " + s_.target_unit +
                        " (uncertainty " + fmt(s_.target_unc) + "). Response: " + s_.response.name +
                        (s_.response.unit.empty() ? "" : " (" + s_.response.unit + ")") +
                        "; the error minimised is e = |F_exp - F_sim| / F_exp.");
        std::vector<std::string> st;
        for (const auto& g : s_.stages) st.push_back(g.name + ": " + stage_title(g.type));
        html_.bullets(st);
        html_.link("report.md", "The same report as Markdown (report.md)");
        html_.heading("Factors");
        std::vector<std::vector<io::HtmlCell>> rows;
        for (const auto& f : s_.factors)
            rows.push_back({f.f.name, to_string(f.f.coding), fmt(f.f.low), fmt(f.f.high), fmt(f.fixed_value()), f.f.unit,
                            join(f.keys)});
        html_.table({"factor", "coding", "low (-1)", "high (+1)", "fixed value when not varied", "unit", "model key(s)"}, rows,
                    "Factors in actual units; coded -1 and +1 are the low and high values");
    }

    void write_reports()
    {
        html_.heading("Summary");
        std::vector<std::vector<io::HtmlCell>> rows;
        for (const auto& [text, css] : summary_) rows.push_back({io::HtmlCell(text, css)});
        html_.table({"stage: result"}, rows);
        io::write_file_atomic(s_.out / "report.md", md_.str());
        html_.write(s_.out / "report.html");
        log_ << "report: " << (s_.out / "report.md").string() << " and " << (s_.out / "report.html").string() << "\n";
    }

    // The design table (coded and actual units) in the HTML report. Rows that
    // repeat a non-centre point are marked: as failures when the design check
    // calls them duplicates, else as notes (replicates).
    void design_table_html(const State& S, const std::string& caption, const std::vector<double>* predicted = nullptr,
                           std::size_t best = static_cast<std::size_t>(-1), const DesignCheck* check = nullptr)
    {
        bool dup_error = false;
        if (check)
            for (const auto& i : check->issues) dup_error |= i.kind == "duplicate" && i.severity == "error";
        const std::string rep_css = dup_error ? "fail" : "note";
        std::vector<std::string> h{"run"};
        for (const auto& f : S.box) h.push_back(f.name + " coded");
        for (const auto& f : S.box) h.push_back(f.name + " actual" + (f.unit.empty() ? "" : " (" + f.unit + ")"));
        h.push_back(S.on_target ? s_.response.name + (s_.response.unit.empty() ? "" : " (" + s_.response.unit + ")")
                                : S.response);
        if (predicted) h.push_back("predicted");
        if (S.on_target) h.push_back("e (%)");
        std::map<std::vector<double>, int> count;
        for (const auto& x : S.coded) ++count[x];
        std::vector<std::vector<io::HtmlCell>> rows;
        bool repeats = false;
        for (std::size_t i = 0; i < S.coded.size(); ++i) {
            const bool centre = std::all_of(S.coded[i].begin(), S.coded[i].end(), [](double v) { return v == 0; });
            const bool repeated = !centre && count[S.coded[i]] > 1;
            repeats |= repeated;
            const std::string css = i == best ? "ok" : "";
            std::vector<io::HtmlCell> r{io::HtmlCell(std::to_string(S.labels[i]), repeated ? rep_css : css)};
            for (double v : S.coded[i]) r.emplace_back(fmt(v), css);
            for (double v : S.actual[i]) r.emplace_back(fmt(v), css);
            r.emplace_back(fmt(S.y[i]), css);
            if (predicted) r.emplace_back(fmt((*predicted)[i]), css);
            if (S.on_target) r.emplace_back(fmt(100 * relative_error(S.y[i], s_.target), 3), css);
            rows.push_back(r);
        }
        html_.table(h, rows, caption);
        if (repeats)
            html_.paragraph(dup_error ? "Runs marked in red repeat another non-centre point: duplicates that the design "
                                        "does not have (see the design check)."
                                      : "Runs marked in yellow repeat another non-centre point of the table (replicates).",
                            rep_css);
    }

    // A p value cell: significant at 5 % is marked.
    static io::HtmlCell p_cell(double p) { return io::HtmlCell(fmt_p(p), std::isfinite(p) && p < 0.05 ? "ok" : ""); }

    void stage_files(const Stage& st, std::initializer_list<const char*> files)
    {
        for (const auto* f : files) html_.link(st_rel(st, f), "Data: " + st_rel(st, f));
    }

    // Factors of a stage (default: all), with their stage box.
    void stage_factors(const Stage& st, State& S)
    {
        if (st.y.has("factors")) {
            const Y fy = st.y.child("factors");
            for (const auto& n : fy.strings()) S.fidx.push_back(s_.factor_index(fy, n));
        } else {
            for (std::size_t i = 0; i < s_.factors.size(); ++i) S.fidx.push_back(i);
        }
        for (auto i : S.fidx) S.box.push_back(s_.factors[i].f);
        if (st.y.has("box")) {
            const Y b = st.y.child("box");
            if (!b.node().IsMap()) b.fail("expected {FACTOR: [low, high]}");
            for (const auto& kv : b.node()) {
                const std::string n = kv.first.as<std::string>();
                const Y e = b.child(n);
                const std::size_t fi = s_.factor_index(b, n);
                auto it = std::find(S.fidx.begin(), S.fidx.end(), fi);
                if (it == S.fidx.end()) e.fail("factor '" + n + "' is not varied by this stage");
                if (!e.node().IsSequence() || e.size() != 2) e.fail("expected [low, high]");
                Factor& f = S.box[it - S.fidx.begin()];
                f.low = e.item(0).num();
                f.high = e.item(1).num();
                try {
                    f.check();
                } catch (const std::invalid_argument& x) {
                    e.fail(x.what());
                }
            }
        }
        if (st.y.has("box_from")) {
            const Y bf = st.y.child("box_from");
            const State& P = from(bf, {"steepest"});
            // Centre = the best path point; -1 and +1 reach its neighbours on
            // the path: the half-width (in the path's coded units) is the
            // larger distance to them, so the box stays centred on the best
            // point where a bound made the path steps unequal.
            const std::size_t n = P.actual.size();
            const std::size_t b = P.best;
            const std::size_t lo = b == 0 ? 0 : b - 1, hi = b + 1 >= n ? n - 1 : b + 1;
            if (b == 0 || b + 1 == n)
                log_ << "warning: the best point of '" << bf.str() << "' is at the end of the path; the box "
                     << "reaches as far beyond it as its one neighbour lies before it\n";
            for (std::size_t k = 0; k < S.fidx.size(); ++k) {
                auto it = std::find(P.fidx.begin(), P.fidx.end(), S.fidx[k]);
                if (it == P.fidx.end()) continue;  // not on the path: keep its range
                const std::size_t c = it - P.fidx.begin();
                const double cb = P.coded[b][c];
                double w = std::max(std::abs(P.coded[lo][c] - cb), std::abs(P.coded[hi][c] - cb));
                if (!(w > 0)) {
                    // The neighbours coincide (a path stopped at a bound): one path
                    // step (at least 0.2 coded) either side of the best point.
                    w = std::max(P.path ? P.path->step * std::abs(P.path->direction[c]) : 0.0, 0.2);
                    log_ << "warning: " << S.box[k].name << ": the path points around the best one coincide; box "
                         << P.box[c].to_actual(cb - w) << " .. " << P.box[c].to_actual(cb + w) << "\n";
                }
                S.box[k].low = P.box[c].to_actual(cb - w);
                S.box[k].high = P.box[c].to_actual(cb + w);
                if (std::abs(cb) + w > 1 + 1e-12)
                    log_ << "warning: " << S.box[k].name << ": the box centred on the best path point, " << S.box[k].low
                         << " .. " << S.box[k].high << ", reaches beyond the screening range " << P.box[c].low << " .. "
                         << P.box[c].high << "\n";
                try {
                    S.box[k].check();
                } catch (const std::invalid_argument& e) {
                    bf.fail(std::string("the box from the path is not usable: ") + e.what());
                }
            }
        }
    }

    const State& from(const Y& at, std::initializer_list<const char*> types) const
    {
        const std::string n = at.str();
        const auto it = states_.find(n);
        if (it == states_.end()) at.fail("no earlier stage named '" + n + "'");
        for (const auto* t : types)
            if (it->second.type == t) return it->second;
        at.fail("stage '" + n + "' is a " + it->second.type + " stage, which cannot be used here");
    }

    std::vector<std::string> names(const State& S) const
    {
        std::vector<std::string> n;
        for (const auto& f : S.box) n.push_back(f.name);
        return n;
    }

    // Reads a table (design + response) for the stage factors.
    void load_table(const Stage& st, State& S)
    {
        const Y ty = st.y.child("table");
        const fs::path p = s_.dir / ty.str();
        io::CsvTable t;
        try {
            t = io::read_csv_numeric(p);
        } catch (const std::exception& e) {
            ty.fail(e.what());
        }
        const bool actual = st.y.has("units") && st.y.child("units").choice({"coded", "actual"}) == "actual";
        const std::string rc = st.y.has("response_column") ? st.y.child("response_column").str() : s_.response.name;
        S.response = rc;
        S.on_target = rc == s_.response.name;
        if (!S.on_target && st.type == "steepest")
            st.y.child("response_column").fail("a steepest path looks for the run nearest the target, so it reads the study's "
                                               "response '" + s_.response.name + "', not '" + rc + "'");
        // Coded values beyond this are a table in the other units (or a typo):
        // a design lies within a few coded units, a path within steps x step.
        double reach = 10;
        if (st.type == "steepest")
            reach = std::max(reach, (st.y.has("steps") ? st.y.child("steps").integer(1, 100) : 5) *
                                        (st.y.has("step") ? st.y.child("step").num(1e-6, 100) : 1.0));
        std::vector<std::size_t> cols;
        try {
            for (const auto& f : S.box) cols.push_back(t.column_index(f.name));
            const std::size_t ry = t.column_index(rc);
            const bool has_run = std::find(t.header.begin(), t.header.end(), "run") != t.header.end();
            for (std::size_t i = 0; i < t.rows.size(); ++i) {
                const std::string at = p.string() + ":" + std::to_string(t.line[i]) + ": column '";
                const auto text = [](double v) {
                    return std::isnan(v) ? std::string("nan") : std::isinf(v) ? std::string(v > 0 ? "inf" : "-inf") : fmt(v);
                };
                if (!std::isfinite(t.rows[i][ry]))
                    ty.fail(at + rc + "': the response " + text(t.rows[i][ry]) + " is not a finite number");
                std::vector<double> x;
                for (std::size_t k = 0; k < cols.size(); ++k) {
                    const double v = t.rows[i][cols[k]];
                    const double c = actual ? S.box[k].to_coded(v) : v;
                    if (!std::isfinite(v) || !(std::abs(c) <= reach))
                        ty.fail(at + S.box[k].name + "': " +
                                (!std::isfinite(v) ? text(v) + " is not a finite number"
                                 : actual ? "the actual value " + fmt(v) + " is " + fmt(c) + " in coded units of the box " +
                                                fmt(S.box[k].low) + " .. " + fmt(S.box[k].high) +
                                                ", outside the accepted [-" + fmt(reach) + ", " + fmt(reach) + "]"
                                          : "the coded value " + fmt(v) + " is outside the accepted [-" + fmt(reach) +
                                                ", " + fmt(reach) + "]; is the table in actual units? (units: actual)"));
                    x.push_back(c);
                }
                S.coded.push_back(x);
                S.y.push_back(t.rows[i][ry]);
                S.labels.push_back(has_run ? static_cast<int>(t.rows[i][t.column_index("run")]) : static_cast<int>(i + 1));
            }
        } catch (const io::IoError& e) {
            ty.fail(e.what());
        }
        log_ << "table " << p.string() << ": " << S.coded.size() << " runs, response column '" << rc << "'\n";
        md_ << "Design and responses read from `" << ty.str() << "` (" << S.coded.size() << " runs, "
            << (actual ? "actual" : "coded") << " units, response column `" << rc << "`).\n\n";
        html_.paragraph("Design and responses read from " + ty.str() + " (" + std::to_string(S.coded.size()) + " runs, " +
                        (actual ? "actual" : "coded") + " units, response column " + rc + "); nothing was simulated.");
        if (st.y.has("corrections")) {
            const Y cy = st.y.child("corrections");
            if (!cy.node().IsSequence()) cy.fail("expected a list of {run, coded}");
            md_ << "Corrections applied before the analysis:\n\n";
            std::vector<std::vector<io::HtmlCell>> rows;
            for (std::size_t i = 0; i < cy.size(); ++i) {
                const Y c = cy.item(i);
                c.keys({"run", "coded", "response", "note"});
                const int run = c.required("run").integer(-1000000, 1000000);
                const auto it = std::find(S.labels.begin(), S.labels.end(), run);
                if (it == S.labels.end()) c.child("run").fail("no run " + std::to_string(run) + " in the table");
                const std::size_t r = it - S.labels.begin();
                const std::string before = format_point(S.coded[r]);
                if (c.has("coded")) {
                    const Y cc = c.child("coded");
                    if (!cc.node().IsSequence() || cc.size() != S.box.size())
                        cc.fail("expected " + std::to_string(S.box.size()) + " coded values (" + join(names(S)) + ")");
                    for (std::size_t k = 0; k < S.box.size(); ++k) S.coded[r][k] = cc.item(k).num(-10, 10);
                }
                if (c.has("response")) S.y[r] = c.child("response").num();
                md_ << "- run " << run << ": " << before << " -> " << format_point(S.coded[r])
                    << (c.has("note") ? " (" + c.child("note").str() + ")" : "") << "\n";
                rows.push_back({std::to_string(run), io::HtmlCell(before, "fail"), io::HtmlCell(format_point(S.coded[r]), "ok"),
                                c.has("note") ? c.child("note").str() : ""});
                log_ << "correction: run " << run << " " << before << " -> " << format_point(S.coded[r]) << "\n";
            }
            md_ << "\n";
            html_.table({"run", "as in the table (coded)", "corrected (coded)", "note"}, rows,
                        "Corrections applied before the analysis (" + join(names(S)) + ")");
        }
    }

    static std::string join(const std::vector<std::string>& v)
    {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
        return s;
    }

    // Runs the model at actual rows of the stage factors; returns the responses.
    std::vector<double> evaluate(const std::string& stage, const State& S, const Rows& actual_rows,
                                 std::vector<fs::path>* dirs = nullptr)
    {
        const Response& R = s_.response;
        if (!R.runnable())
            throw InputError(s_.file.string() + ": stage '" + stage +
                             "' has no table, so it must run the model, but response.command is not set");
        std::vector<Job> jobs;
        for (std::size_t r = 0; r < actual_rows.size(); ++r) {
            std::vector<std::pair<std::string, double>> vals = R.set;
            for (std::size_t i = 0; i < s_.factors.size(); ++i) {
                const auto it = std::find(S.fidx.begin(), S.fidx.end(), i);
                const double v = it == S.fidx.end() ? s_.factors[i].fixed_value() : actual_rows[r][it - S.fidx.begin()];
                for (const auto& k : s_.factors[i].keys) vals.emplace_back(k, v);
            }
            Job j;
            j.name = stage + "/" + std::to_string(r + 1);
            j.input_file = R.input_file;
            if (!R.base_text.empty()) {
                j.input_text = substitute_yaml(R.base_text, R.base.string(), vals);
            } else {
                // No template: the values as a flat YAML mapping of key: value.
                for (const auto& [k, v] : vals) j.input_text += k + ": " + fmt(v, 17) + "\n";
            }
            j.command = R.command;
            j.depends = R.depends;
            j.salt = program_salt();
            jobs.push_back(j);
        }
        RunnerOptions ro;
        ro.cache_dir = R.cache;
        ro.parallel = opt_.parallel > 0 ? opt_.parallel : R.parallel;
        ro.threads_per_job = R.threads_per_job;
        ro.timeout_s = R.timeout;
        ro.progress = opt_.quiet ? nullptr : &log_;
        ro.label = stage;
        // The observable is read from each summary as its run ends: a wrong
        // one stops the study after one run.
        std::string not_there;  // the check's reason, if the observable is not in a summary
        ro.check = [&R, &not_there](const io::Json& summary) {
            try {
                json_at_path(summary, R.observable).as_double();
                return std::string();
            } catch (const std::exception& e) {
                not_there = e.what();
                return "observable '" + R.observable + "': " + not_there;
            }
        };
        const auto res = run_jobs(jobs, ro);
        // A run that succeeded without the observable: the study file's
        // mistake (exit 3, its line), not a failed run.
        if (!not_there.empty())
            throw InputError(R.observable_where + ": '" + R.observable + "' is not in the runs' summary.json (stage '" +
                             stage + "'): " + not_there);
        const std::string fail = failure_report(res);
        if (!fail.empty()) throw std::runtime_error("stage '" + stage + "': " + fail);
        std::vector<double> y;
        for (const auto& r : res) {
            y.push_back(json_at_path(r.summary, R.observable).as_double());  // ro.check has read it
            if (dirs) dirs->push_back(r.dir);
        }
        return y;
    }

    // The content of the program the runs call (and the libclamdem it
    // loads), hashed once per study, so that a rebuilt clamdem reruns them.
    const std::string& program_salt()
    {
        if (!program_salt_) program_salt_ = program_fingerprint(s_.response.command.at(0));
        return *program_salt_;
    }

    void design_or_table(const Stage& st, State& S, const Design& d)
    {
        if (st.y.has("table")) {
            load_table(st, S);
        } else {
            S.coded = d.coded;
            for (std::size_t i = 0; i < d.coded.size(); ++i) S.labels.push_back(static_cast<int>(i + 1));
            const Rows act = to_actual(S.box, S.coded);
            std::vector<fs::path> dirs;
            S.y = evaluate(st.name, S, act, &dirs);
            dirs_ = dirs;
            md_ << "Design generated: " << d.kind << ", " << d.coded.size() << " runs, run by `" << join(s_.response.command)
                << "` (observable `" << s_.response.observable << "`).\n\n";
            html_.paragraph("Design generated: " + d.kind + ", " + std::to_string(d.coded.size()) + " runs, run by " +
                            join(s_.response.command) + " (observable " + s_.response.observable + ").");
        }
        S.actual = to_actual(S.box, S.coded);
    }

    void check_or_stop(const Stage& st, const DesignCheck& c)
    {
        log_ << c.report();
        md_ << "Design check:\n\n";
        if (c.issues.empty()) md_ << "- no problems found\n";
        for (const auto& i : c.issues) md_ << "- **" << i.severity << "**: " << i.message << "\n";
        md_ << "\n";
        const bool allow = st.y.has("allow_design_errors") && st.y.child("allow_design_errors").boolean();
        html_.heading("Design check", 3);
        if (c.issues.empty()) {
            html_.paragraph("Design check: no problems found; the table is the design it claims to be.", "ok");
        } else {
            std::vector<std::vector<io::HtmlCell>> rows;
            for (const auto& i : c.issues) {
                const std::string css = i.severity == "error" ? "fail" : "note";
                rows.push_back({io::HtmlCell(i.severity, css), i.kind, io::HtmlCell(i.message, css)});
            }
            html_.table({"severity", "kind", "finding"}, rows, "Design check: is the table the design it claims to be?");
            if (!c.ok())
                html_.paragraph(allow ? "The table is NOT the design it claims to be. It is analysed anyway "
                                        "(allow_design_errors: true): read the results below with that in mind."
                                      : "The table is NOT the design it claims to be, so the study stops here. Fix the "
                                        "table, give corrections: [{run: N, coded: [...]}], or set allow_design_errors: true.",
                                "fail");
            else
                html_.paragraph("Warnings only: the analysis goes on.", "note");
        }
        if (!c.ok()) {
            if (!allow)
                throw std::runtime_error("stage '" + st.name + "': the table is not a valid design:\n" + c.report() +
                                         "Fix the table, give `corrections: [{run: N, coded: [...]}]`, or set "
                                         "`allow_design_errors: true` to analyse it as it is.");
            log_ << "warning: stage '" << st.name << "': analysing despite the design errors (allow_design_errors)\n";
            std::size_t n = 0;
            for (const auto& i : c.issues) n += i.severity == "error";
            summary_.push_back({st.name + ": the table fails the design check (" + std::to_string(n) +
                                    " errors); analysed anyway (allow_design_errors)",
                                "fail"});
        }
    }

    void write_design_csv(const fs::path& p, const State& S, const std::vector<double>* extra = nullptr,
                          const char* extra_name = nullptr)
    {
        std::ostringstream o;
        o << "run";
        for (const auto& f : S.box) o << "," << f.name << "_coded";
        for (const auto& f : S.box) o << "," << f.name << "_actual";
        o << "," << S.response;
        if (extra) o << "," << extra_name;
        o << (S.on_target ? ",relative_error\n" : "\n");
        for (std::size_t i = 0; i < S.coded.size(); ++i) {
            o << S.labels[i];
            for (double v : S.coded[i]) o << "," << fmt(v, 6);
            for (double v : S.actual[i]) o << "," << fmt(v, 6);
            o << "," << fmt(S.y[i], 8);
            if (extra) o << "," << fmt((*extra)[i], 8);
            if (S.on_target) o << "," << fmt(relative_error(S.y[i], s_.target), 6);
            o << "\n";
        }
        io::write_file_atomic(p, o.str());
    }

    void design_table_md(const State& S)
    {
        md_ << "| run |";
        for (const auto& f : S.box) md_ << " " << f.name << " coded | " << f.name << " actual |";
        md_ << " " << S.response << (S.on_target ? " | e (%) |\n|---|" : " |\n|---|");
        for (std::size_t k = 0; k < S.box.size(); ++k) md_ << "---|---|";
        md_ << (S.on_target ? "---|---|\n" : "---|\n");
        for (std::size_t i = 0; i < S.coded.size(); ++i) {
            md_ << "| " << S.labels[i] << " |";
            for (std::size_t k = 0; k < S.box.size(); ++k) md_ << " " << fmt(S.coded[i][k]) << " | " << fmt(S.actual[i][k]) << " |";
            md_ << " " << fmt(S.y[i]) << " |";
            if (S.on_target) md_ << " " << fmt(100 * relative_error(S.y[i], s_.target), 3) << " |";
            md_ << "\n";
        }
        md_ << "\n";
    }

    // A steepest stage read from a table that also has the path computed from
    // its screening: the computed points (coded and actual), and how far the
    // table's runs lie from them, so a reader sees whether the table follows
    // the path it is said to follow.
    void path_against_table(const State& S)
    {
        const SteepestPath& path = *S.path;
        const Rows actual = to_actual(S.box, path.coded);
        std::vector<std::string> h{"step"};
        for (const auto& f : S.box) h.push_back(f.name + " coded");
        for (const auto& f : S.box) h.push_back(f.name + " actual" + (f.unit.empty() ? "" : " (" + f.unit + ")"));
        md_ << "The path computed from the screening effects (not run here):\n\n| step |";
        for (const auto& f : S.box) md_ << " " << f.name << " coded | " << f.name << " actual |";
        md_ << "\n|---|";
        for (std::size_t k = 0; k < S.box.size(); ++k) md_ << "---|---|";
        md_ << "\n";
        std::vector<std::vector<io::HtmlCell>> rows;
        for (std::size_t i = 0; i < path.coded.size(); ++i) {
            md_ << "| " << i << " |";
            std::vector<io::HtmlCell> r{io::HtmlCell(std::to_string(i))};
            for (std::size_t k = 0; k < S.box.size(); ++k) md_ << " " << fmt(path.coded[i][k]) << " | " << fmt(actual[i][k]) << " |";
            md_ << "\n";
            for (double v : path.coded[i]) r.emplace_back(fmt(v));
            for (double v : actual[i]) r.emplace_back(fmt(v));
            rows.push_back(r);
        }
        html_.table(h, rows, "The path computed from the screening effects (step 0: the centre of the screening box)");
        // Each table run's distance (coded units) to the nearest computed point.
        double worst = 0;
        int worst_run = 0;
        for (std::size_t i = 0; i < S.coded.size(); ++i) {
            double best = HUGE_VAL;
            for (const auto& q : path.coded) {
                double d2 = 0;
                for (std::size_t k = 0; k < q.size(); ++k) d2 += (S.coded[i][k] - q[k]) * (S.coded[i][k] - q[k]);
                best = std::min(best, std::sqrt(d2));
            }
            if (best > worst) {
                worst = best;
                worst_run = S.labels[i];
            }
        }
        const std::string note =
            worst <= 0.05 ? "The table's runs lie on the computed path (within 0.05 coded units)."
                          : "The table's runs do not follow the computed path: run " + std::to_string(worst_run) + " lies " +
                                fmt(worst, 3) + " coded units from its nearest point.";
        md_ << "\n" << note << "\n\n";
        html_.paragraph(note, worst <= 0.05 ? "" : "note");
        summary_.push_back({"path: " + note, worst <= 0.05 ? "" : "note"});
    }

    io::Json factors_json(const State& S)
    {
        io::Json a = io::Json::array();
        for (const auto& f : S.box) {
            io::Json j = io::Json::object();
            j["name"] = f.name;
            j["coding"] = to_string(f.coding);
            j["low"] = f.low;
            j["high"] = f.high;
            j["unit"] = f.unit;
            a.push_back(j);
        }
        return a;
    }

    static io::Json num_or_null(double v) { return std::isfinite(v) ? io::Json(v) : io::Json(); }

    // ---- pb / factorial ------------------------------------------------------------
    void screening(const Stage& st, State& S, const fs::path& dir)
    {
        stage_factors(st, S);
        const int k = static_cast<int>(S.fidx.size());
        Design d;
        if (st.type == "pb") {
            const int runs = st.y.has("runs") ? st.y.child("runs").integer(12, 24) : 12;
            try {
                d = plackett_burman(runs, k);
            } catch (const std::invalid_argument& e) {
                (st.y.has("runs") ? st.y.child("runs") : st.y).fail(e.what());
            }
        } else {
            try {
                d = st.y.has("generators") ? fractional_factorial(k, st.y.child("generators").strings()) : full_factorial(k);
            } catch (const std::invalid_argument& e) {
                st.y.fail(e.what());
            }
            if (!d.defining_relation.empty()) {
                md_ << "Fractional factorial, resolution " << d.resolution << ", defining relation " << d.defining_relation << ".\n\n";
                html_.paragraph("Fractional factorial, resolution " + std::to_string(d.resolution) + ", defining relation " +
                                d.defining_relation + ".");
            }
        }
        design_or_table(st, S, d);
        if (st.y.has("table") && st.y.has("runs") && S.coded.size() != d.coded.size())
            st.y.child("runs").fail("the stage says " + std::to_string(d.coded.size()) + " runs, the table " +
                                    st.y.child("table").str() + " has " + std::to_string(S.coded.size()));
        DesignCheck c = check_two_level(S.coded, S.labels, names(S));
        check_model_rank(c, S.coded, linear_terms(k), names(S));
        check_or_stop(st, c);
        try {
            S.effects = main_effects(S.coded, S.y, names(S));
        } catch (const std::invalid_argument& e) {
            (st.y.has("table") ? st.y.child("table") : st.y).fail(e.what());
        }
        const auto& a = *S.effects;
        write_design_csv(dir / "design.csv", S);
        md_ << "Main effects (coded -1/+1; error from " << a.df_error << " df"
            << (st.type == "pb" ? ", the unused Plackett-Burman columns" : "") << "; t crit " << fmt(a.t_crit) << "):\n\n"
            << "| rank | factor | low | high | effect | coefficient | se(effect) | t | p | contribution % |\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n";
        std::ostringstream csv;
        csv << "rank,factor,low_actual,high_actual,effect,coefficient,se_effect,t,p,contribution_percent\n";
        io::Json ej = io::Json::array();
        std::vector<std::vector<io::HtmlCell>> hrows;
        for (auto j : a.by_size) {
            const auto& e = a.effects[j];
            hrows.push_back({std::to_string(e.rank), e.factor, fmt(S.box[j].low), fmt(S.box[j].high), fmt(e.effect),
                             fmt(e.coefficient), fmt(e.se), fmt(e.t), p_cell(e.p), fmt(e.contribution_percent, 3)});
            md_ << "| " << e.rank << " | " << e.factor << " | " << fmt(S.box[j].low) << " | " << fmt(S.box[j].high) << " | "
                << fmt(e.effect) << " | " << fmt(e.coefficient) << " | " << fmt(e.se) << " | " << fmt(e.t) << " | "
                << md_p(e.p) << " | " << fmt(e.contribution_percent, 3) << " |\n";
            csv << e.rank << "," << e.factor << "," << fmt(S.box[j].low, 10) << "," << fmt(S.box[j].high, 10) << ","
                << fmt(e.effect, 10) << "," << fmt(e.coefficient, 10) << "," << fmt(e.se, 10) << "," << fmt(e.t, 10) << ","
                << fmt(e.p, 10) << "," << fmt(e.contribution_percent, 6) << "\n";
            io::Json o = io::Json::object();
            o["rank"] = e.rank;
            o["factor"] = e.factor;
            o["effect"] = e.effect;
            o["coefficient"] = e.coefficient;
            o["se_effect"] = num_or_null(e.se);
            o["t"] = num_or_null(e.t);
            o["p"] = num_or_null(e.p);
            o["contribution_percent"] = e.contribution_percent;
            ej.push_back(o);
        }
        std::string order;
        for (auto j : a.by_size) order += (order.empty() ? "" : ", ") + a.effects[j].factor;
        // The main-effects model as a whole (its ANOVA row): whether the
        // screening found anything beyond noise at all.
        std::string model_test;
        for (const auto& r : a.fit.anova)
            if (r.source == "Model" && std::isfinite(r.f))
                model_test = "The main-effects model as a whole: F(" + fmt(r.df) + ", " + fmt(a.df_error) + ") = " + fmt(r.f) +
                             ", p = " + fmt_p(r.p) + (r.p < 0.05 ? " (significant at 5 %)." : " (not significant at 5 %).");
        md_ << "\n\\* p < 0.05. Contribution %: the factor's sum of squares over the total sum of squares of the "
               "responses (SS_j / SS_total). "
            << model_test << "\n\nRanking by |effect|: " << order << ".\n\n![Pareto chart](" << st_rel(st, "pareto.svg")
            << ")\n\n";
        log_ << "ranking by |effect|: " << order << "\n";
        design_table_md(S);
        html_.heading("Main effects", 3);
        html_.table({"rank", "factor", "low", "high", "effect", "coefficient", "se(effect)", "t", "p", "contribution %"}, hrows,
                    "Main effects (coded -1/+1; error from " + fmt(a.df_error) + " df" +
                        (st.type == "pb" ? ", the unused Plackett-Burman columns" : "") + "; t crit " + fmt(a.t_crit) +
                        "; p < 0.05 marked; contribution: SS_j / SS_total)");
        html_.paragraph((model_test.empty() ? "" : model_test + " ") + "Ranking by |effect|: " + order + ".");
        html_.figure(st_rel(st, "pareto.svg"), "Pareto chart of the effects");
        html_.heading("Design", 3);
        design_table_html(S, S.on_target ? "Design in coded and actual units, with the response and e = |F_exp - F_sim| / F_exp"
                                         : "Design in coded and actual units, with the response", nullptr,
                          static_cast<std::size_t>(-1), &c);
        stage_files(st, {"design.csv", "effects.csv", "analysis.json"});
        summary_.push_back({st.name + ": ranking by |effect| " + order, ""});
        io::write_file_atomic(dir / "effects.csv", csv.str());
        io::Json j = io::Json::object();
        j["stage"] = st.name;
        j["type"] = st.type;
        j["factors"] = factors_json(S);
        j["df_error"] = a.df_error;
        j["mse"] = num_or_null(a.mse);
        j["t_crit"] = a.t_crit;
        j["effects"] = ej;
        j["design_check"] = check_json(c);
        io::write_json(dir / "analysis.json", j);
        plot::write_svg(dir / "pareto.svg", pareto_figure(a, "Pareto chart of effects: " + st.name));
    }

    std::string st_rel(const Stage& st, const std::string& f) { return st.name + "/" + f; }

    static io::Json check_json(const DesignCheck& c)
    {
        io::Json a = io::Json::array();
        for (const auto& i : c.issues) {
            io::Json o = io::Json::object();
            o["kind"] = i.kind;
            o["severity"] = i.severity;
            o["message"] = i.message;
            a.push_back(o);
        }
        return a;
    }

    // ---- steepest ascent / descent ----------------------------------------------------
    void steepest(const Stage& st, State& S, const fs::path& dir)
    {
        const State* P = st.y.has("from") ? &from(st.y.child("from"), {"pb", "factorial"}) : nullptr;
        if (P && !P->on_target)
            st.y.child("from").fail("stage '" + st.y.child("from").str() + "' fits the column '" + P->response +
                                    "', not the study's response '" + s_.response.name + "': its effects point nowhere "
                                    "near the target");
        stage_factors(st, S);
        const int steps = st.y.has("steps") ? st.y.child("steps").integer(1, 100) : 5;
        const double step = st.y.has("step") ? st.y.child("step").num(1e-6, 100) : 1.0;
        if (P) {
            std::vector<double> b;
            for (auto fi : S.fidx) {
                auto it = std::find(P->fidx.begin(), P->fidx.end(), fi);
                if (it == P->fidx.end())
                    st.y.child("factors").fail("factor '" + s_.factors[fi].f.name + "' was not in stage '" + st.y.child("from").str() + "'");
                b.push_back(P->effects->effects[it - P->fidx.begin()].coefficient);
            }
            const std::string dirn = st.y.has("direction") ? st.y.child("direction").choice({"auto", "ascent", "descent"}) : "auto";
            const double centre = P->effects->fit.coef[0].estimate;
            const bool ascent = dirn == "auto" ? direction_for_target(centre, s_.target) : dirn == "ascent";
            // From the centre of the screening box, in its coded units.
            std::vector<Factor> pbox;
            for (auto fi : S.fidx) pbox.push_back(P->box[std::find(P->fidx.begin(), P->fidx.end(), fi) - P->fidx.begin()]);
            S.box = pbox;
            S.path = steepest_path(names(S), b, ascent, step, steps, std::vector<double>(b.size(), 0.0));
            // By default the path stays inside the screening box (the parameter ranges,
            // which keep stiffnesses and strengths physical): a coordinate that would
            // leave it stops at the bound.
            const bool clamp = !st.y.has("clamp") || st.y.child("clamp").boolean();
            if (clamp)
                for (auto& x : S.path->coded)
                    for (double& v : x) v = std::clamp(v, -1.0, 1.0);
            md_ << "Path: " << S.path->description() << ". Direction "
                << (dirn == "auto" ? std::string("chosen automatically: the screening mean ") + fmt(centre) +
                                         (ascent ? " is below" : " is above") + " the target"
                                   : "given") << ".\n\n";
            log_ << S.path->description() << "\n";
            html_.paragraph("Path: " + S.path->description() + ". Direction " +
                            (dirn == "auto" ? std::string("chosen automatically: the screening mean ") + fmt(centre) +
                                                  (ascent ? " is below" : " is above") + " the target"
                                            : "given") +
                            (clamp ? "; the path stops at the bounds of the screening box." : "."));
        }
        if (st.y.has("table")) {
            load_table(st, S);
            if (S.path) path_against_table(S);
        } else {
            if (!P) st.y.fail("a steepest stage needs `from: STAGE` (to compute the path) or a `table`");
            S.coded = S.path->coded;
            for (std::size_t i = 0; i < S.coded.size(); ++i) S.labels.push_back(static_cast<int>(i + 1));
            S.y = evaluate(st.name, S, to_actual(S.box, S.coded));
        }
        S.actual = to_actual(S.box, S.coded);
        std::vector<double> e;
        for (double v : S.y) e.push_back(relative_error(v, s_.target));
        S.best = std::min_element(e.begin(), e.end()) - e.begin();
        write_design_csv(dir / "path.csv", S);
        design_table_md(S);
        md_ << "Smallest error: run " << S.labels[S.best] << ", e = " << fmt(100 * e[S.best], 3) << " %"
            << ". A following response-surface stage with `box_from: " << st.name
            << "` is centred there, with the neighbouring path points as -1 and +1.\n\n"
            << "![path](" << st_rel(st, "path.svg") << ")\n\n";
        design_table_html(S, "Runs along the path in coded (screening box) and actual units; the smallest error is marked",
                          nullptr, S.best);
        html_.paragraph("Smallest error: run " + std::to_string(S.labels[S.best]) + ", e = " + fmt(100 * e[S.best], 3) +
                            " %. A following response-surface stage with box_from: " + st.name +
                            " is centred there, with the neighbouring path points as -1 and +1.",
                        "ok");
        html_.figure(st_rel(st, "path.svg"), "Relative error along the path");
        stage_files(st, {"path.csv", "analysis.json"});
        summary_.push_back({st.name + ": smallest error at run " + std::to_string(S.labels[S.best]) + ", e = " +
                                fmt(100 * e[S.best], 3) + " %",
                            ""});
        log_ << "best path point: run " << S.labels[S.best] << " (e = " << fmt(100 * e[S.best], 3) << " %)\n";
        plot::Figure f;
        f.title = "Path: " + st.name;
        f.x_axis.label = "run on the path";
        f.y_axis.label = "relative error e (%)";
        plot::Series se;
        for (std::size_t i = 0; i < e.size(); ++i) {
            se.x.push_back(S.labels[i]);
            se.y.push_back(100 * e[i]);
        }
        se.style = plot::Style::line_markers;
        se.label = "e = |F_exp - F_sim| / F_exp";
        f.series.push_back(se);
        plot::write_svg(dir / "path.svg", f);
        io::Json j = io::Json::object();
        j["stage"] = st.name;
        j["type"] = "steepest";
        j["factors"] = factors_json(S);
        if (S.path) {
            j["description"] = S.path->description();
            io::Json d = io::Json::array();
            for (double v : S.path->direction) d.push_back(v);
            j["direction_coded"] = d;
            j["step_coded"] = S.path->step;
            j["ascent"] = S.path->ascent;
        }
        j["best_run"] = S.labels[S.best];
        j["best_relative_error"] = e[S.best];
        io::Json best = io::Json::object();
        for (std::size_t k = 0; k < S.box.size(); ++k) best[S.box[k].name] = S.actual[S.best][k];
        j["best_actual"] = best;
        io::write_json(dir / "analysis.json", j);
    }

    // ---- bbd / ccd -------------------------------------------------------------------
    void surface(const Stage& st, State& S, const fs::path& dir)
    {
        stage_factors(st, S);
        const int k = static_cast<int>(S.fidx.size());
        const int nc = st.y.has("centre_points") ? st.y.child("centre_points").integer(0, 100) : 3;
        Design d;
        try {
            if (st.type == "bbd")
                d = box_behnken(k, nc);
            else
                d = central_composite(k,
                                      st.y.has("alpha") && st.y.child("alpha").choice({"face_centred", "rotatable"}) == "rotatable"
                                          ? CcdType::rotatable
                                          : CcdType::face_centred,
                                      nc);
        } catch (const std::invalid_argument& e) {
            st.y.fail(e.what());
        }
        design_or_table(st, S, d);
        const auto terms = quadratic_terms(k);
        DesignCheck c = check_against(S.coded, d, st.y.has("centre_points") ? nc : -1, S.labels, names(S));
        check_model_rank(c, S.coded, terms, names(S));
        check_or_stop(st, c);
        S.fit = fit_model(S.coded, S.y, terms, names(S));
        const ModelFit& m = *S.fit;
        write_design_csv(dir / "design.csv", S, &m.fitted, "predicted");
        const auto act = m.actual_coefficients(S.box);
        bool any_log = false;
        for (const auto& f : S.box) any_log |= f.coding == Coding::log;
        md_ << "Full quadratic model in coded units (and actual units" << (any_log ? "; log-coded factors in log10" : "")
            << "):\n\n| term | coefficient (coded) | se | t | p | 95% CI | VIF | coefficient (actual) |\n"
            << "|---|---|---|---|---|---|---|---|\n";
        std::ostringstream csv;
        csv << "term,coefficient_coded,se,t,p,ci_low,ci_high,vif,coefficient_actual\n";
        io::Json cj = io::Json::array();
        std::vector<std::vector<io::HtmlCell>> crows, arows;
        for (std::size_t t = 0; t < m.coef.size(); ++t) {
            const auto& q = m.coef[t];
            crows.push_back({q.term, fmt(q.estimate), fmt(q.se), fmt(q.t), p_cell(q.p),
                             "[" + fmt(q.ci_low) + ", " + fmt(q.ci_high) + "]", fmt(q.vif, 3), fmt(act[t], 6)});
            md_ << "| " << q.term << " | " << fmt(q.estimate) << " | " << fmt(q.se) << " | " << fmt(q.t) << " | " << md_p(q.p)
                << " | [" << fmt(q.ci_low) << ", " << fmt(q.ci_high) << "] | " << fmt(q.vif, 3) << " | " << fmt(act[t], 6) << " |\n";
            csv << q.term << "," << fmt(q.estimate, 12) << "," << fmt(q.se, 12) << "," << fmt(q.t, 12) << "," << fmt(q.p, 12)
                << "," << fmt(q.ci_low, 12) << "," << fmt(q.ci_high, 12) << "," << fmt(q.vif, 8) << "," << fmt(act[t], 12) << "\n";
            io::Json o = io::Json::object();
            o["term"] = q.term;
            o["coded"] = q.estimate;
            o["se"] = num_or_null(q.se);
            o["t"] = num_or_null(q.t);
            o["p"] = num_or_null(q.p);
            o["ci_low"] = num_or_null(q.ci_low);
            o["ci_high"] = num_or_null(q.ci_high);
            o["actual"] = act[t];
            cj.push_back(o);
        }
        io::write_file_atomic(dir / "coefficients.csv", csv.str());
        md_ << "\n\\* p < 0.05. The actual-unit intercept is the prediction with every factor at 0 in its actual "
               "unit: it belongs with the actual-unit coefficients only, not in front of the coded ones.\n"
            << "\nANOVA (partial sums of squares):\n\n| source | SS | df | MS | F | p |\n|---|---|---|---|---|---|\n";
        std::ostringstream acsv;
        acsv << "source,ss,df,ms,f,p\n";
        io::Json aj = io::Json::array();
        for (const auto& r : m.anova) {
            arows.push_back({r.source, fmt(r.ss), fmt(r.df), fmt(r.ms), fmt(r.f), p_cell(r.p)});
            md_ << "| " << r.source << " | " << fmt(r.ss) << " | " << r.df << " | " << fmt(r.ms) << " | " << fmt(r.f) << " | "
                << md_p(r.p) << " |\n";
            acsv << r.source << "," << fmt(r.ss, 12) << "," << r.df << "," << fmt(r.ms, 12) << "," << fmt(r.f, 12) << ","
                 << fmt(r.p, 12) << "\n";
            io::Json o = io::Json::object();
            o["source"] = r.source;
            o["ss"] = r.ss;
            o["df"] = r.df;
            o["ms"] = num_or_null(r.ms);
            o["f"] = num_or_null(r.f);
            o["p"] = num_or_null(r.p);
            aj.push_back(o);
        }
        io::write_file_atomic(dir / "anova.csv", acsv.str());
        md_ << "\nStd. dev. " << fmt(m.std_dev) << ", mean " << fmt(m.mean) << ", C.V. " << fmt(m.cv_percent, 3)
            << " %, R² " << fmt(m.r2) << ", adjusted R² " << fmt(m.adj_r2) << ", predicted R² " << fmt(m.pred_r2)
            << " (PRESS " << fmt(m.press) << "), adequate precision " << fmt(m.adeq_precision) << ".\n";
        if (m.df_pure_error > 0 && m.ss_pure_error == 0)
            md_ << "\nThe replicated runs are identical (a deterministic model), so the pure error is 0 and the "
                   "lack-of-fit F is undefined.\n";
        md_ << "\n![residuals](" << st_rel(st, "residuals.svg") << ") ![predicted vs actual](" << st_rel(st, "predicted_vs_actual.svg")
            << ")\n\n";
        log_ << "R2 " << fmt(m.r2) << ", adj R2 " << fmt(m.adj_r2) << ", pred R2 " << fmt(m.pred_r2) << ", adeq precision "
             << fmt(m.adeq_precision) << "\n";
        design_table_md(S);
        plot::write_svg(dir / "residuals.svg", residual_figure(m, S.response));
        plot::write_svg(dir / "predicted_vs_actual.svg", predicted_vs_actual_figure(m, S.response));
        for (int i = 0; i < k; ++i)
            for (int j = i + 1; j < k; ++j) {
                const std::string f = "contour_" + S.box[i].name + "_" + S.box[j].name + ".svg";
                plot::write_svg(dir / f, contour_figure(m, S.box, i, j, S.response, S.on_target ? s_.target : nan_v));
                md_ << "![" << f << "](" << st_rel(st, f) << ")\n";
            }
        md_ << "\n";
        surface_html(st, S, c, crows, arows, any_log);
        io::Json j = io::Json::object();
        j["stage"] = st.name;
        j["type"] = st.type;
        j["factors"] = factors_json(S);
        j["design_check"] = check_json(c);
        j["coefficients"] = cj;
        j["anova"] = aj;
        io::Json fs_ = io::Json::object();
        fs_["r2"] = m.r2;
        fs_["adj_r2"] = num_or_null(m.adj_r2);
        fs_["pred_r2"] = num_or_null(m.pred_r2);
        fs_["press"] = num_or_null(m.press);
        fs_["adeq_precision"] = num_or_null(m.adeq_precision);
        fs_["std_dev"] = num_or_null(m.std_dev);
        fs_["mean"] = m.mean;
        fs_["cv_percent"] = num_or_null(m.cv_percent);
        j["fit"] = fs_;
        io::write_json(dir / "analysis.json", j);
    }

    void surface_html(const Stage& st, const State& S, const DesignCheck& c, const std::vector<std::vector<io::HtmlCell>>& crows,
                      const std::vector<std::vector<io::HtmlCell>>& arows, bool any_log)
    {
        const ModelFit& m = *S.fit;
        html_.heading("Full quadratic model", 3);
        html_.table({"term", "coefficient (coded)", "se", "t", "p", "95% CI", "VIF", "coefficient (actual)"}, crows,
                    std::string("Coefficients in coded and actual units") +
                        (any_log ? " (log-coded factors in log10)" : "") + "; p < 0.05 marked");
        html_.table({"source", "SS", "df", "MS", "F", "p"}, arows, "ANOVA (partial sums of squares)");
        auto stat = [](const std::string& n, double v, const std::string& css = "") {
            return std::vector<io::HtmlCell>{n, io::HtmlCell(fmt(v), css)};
        };
        const bool lof = m.df_pure_error > 0 && m.ss_pure_error > 0;
        std::vector<std::vector<io::HtmlCell>> stats{
            stat("Std. dev.", m.std_dev), stat("Mean", m.mean), stat("C.V. %", m.cv_percent), stat("R²", m.r2),
            stat("Adjusted R²", m.adj_r2),
            // Design-Expert's rules of thumb: predicted R² within 0.2 of the
            // adjusted one, adequate precision above 4.
            stat("Predicted R²", m.pred_r2, std::isfinite(m.pred_r2) && std::abs(m.adj_r2 - m.pred_r2) > 0.2 ? "note" : ""),
            stat("PRESS", m.press),
            stat("Adequate precision", m.adeq_precision, std::isfinite(m.adeq_precision) && m.adeq_precision < 4 ? "fail" : "ok")};
        html_.table({"statistic", "value"}, stats, "Fit statistics (predicted R² more than 0.2 from adjusted R², or adequate "
                                                "precision below 4, are marked)");
        if (m.df_pure_error > 0 && m.ss_pure_error == 0)
            html_.paragraph("The replicated runs are identical (a deterministic model), so the pure error is 0 and the "
                            "lack-of-fit F is undefined.",
                            "note");
        else if (!lof)
            html_.paragraph("No replicated runs: lack of fit cannot be tested against pure error.", "note");
        html_.figures({st_rel(st, "residuals.svg"), st_rel(st, "predicted_vs_actual.svg")},
                      {"Residuals", "Predicted against actual"});
        std::vector<std::string> cf, cc;
        for (std::size_t i = 0; i < S.box.size(); ++i)
            for (std::size_t j = i + 1; j < S.box.size(); ++j) {
                cf.push_back(st_rel(st, "contour_" + S.box[i].name + "_" + S.box[j].name + ".svg"));
                cc.push_back("Contours of the model over " + S.box[i].name + " and " + S.box[j].name +
                             " (the others at their centre)");
            }
        if (!cf.empty()) html_.figures(cf, cc);
        html_.heading("Design", 3);
        design_table_html(S, S.on_target ? "Design in coded and actual units, with the response, the model's prediction and e"
                                         : "Design in coded and actual units, with the response and the model's prediction",
                          &m.fitted,
                          static_cast<std::size_t>(-1), &c);
        stage_files(st, {"design.csv", "coefficients.csv", "anova.csv", "analysis.json"});
        summary_.push_back({st.name + ": R² " + fmt(m.r2) + ", adjusted R² " + fmt(m.adj_r2) + ", predicted R² " +
                                fmt(m.pred_r2) + ", adequate precision " + fmt(m.adeq_precision),
                            c.ok() ? "" : "fail"});
    }

    // ---- optimise / verify ---------------------------------------------------------------
    void optimise(const Stage& st, State& S, const fs::path& dir)
    {
        const State& P = from(st.y.required("from"), {"bbd", "ccd"});
        if (!P.on_target)
            st.y.child("from").fail("stage '" + st.y.child("from").str() + "' fits the column '" + P.response +
                                    "', not the study's response '" + s_.response.name + "': it has no target to optimise for");
        S.fidx = P.fidx;
        S.box = P.box;
        S.fit = P.fit;
        S.opt = optimise_target(*P.fit, s_.target);
        const auto& o = *S.opt;
        for (std::size_t k = 0; k < S.box.size(); ++k) S.opt_actual.push_back(S.box[k].to_actual(o.coded[k]));
        md_ << "Setting that hits the target " << fmt(s_.target) << " inside the coded box (ties broken by the "
            << "narrowest prediction interval):\n\n| factor | coded | actual |\n|---|---|---|\n";
        io::Json j = io::Json::object(), x = io::Json::object(), xc = io::Json::object();
        for (std::size_t k = 0; k < S.box.size(); ++k) {
            md_ << "| " << S.box[k].name << " | " << fmt(o.coded[k]) << " | " << fmt(S.opt_actual[k]) << " |\n";
            x[S.box[k].name] = S.opt_actual[k];
            xc[S.box[k].name] = o.coded[k];
        }
        md_ << "\nPredicted " << s_.response.name << " = " << fmt(o.prediction.mean) << ", 95 % prediction interval ["
            << fmt(o.prediction.pi_low) << ", " << fmt(o.prediction.pi_high) << "], predicted e = "
            << fmt(100 * relative_error(o.prediction.mean, s_.target), 3) << " %, desirability " << fmt(o.desirability, 3)
            << ".\n\n";
        log_ << "optimum: predicted " << fmt(o.prediction.mean) << " [" << fmt(o.prediction.pi_low) << ", "
             << fmt(o.prediction.pi_high) << "]\n";
        {
            std::vector<std::vector<io::HtmlCell>> rows;
            for (std::size_t k = 0; k < S.box.size(); ++k)
                rows.push_back({S.box[k].name, fmt(o.coded[k]), fmt(S.opt_actual[k]), S.box[k].unit});
            html_.paragraph("The model of stage " + st.y.child("from").str() + " is searched inside its coded box for the "
                            "setting that hits the target " + fmt(s_.target) + " (ties broken by the narrowest "
                            "prediction interval).");
            html_.table({"factor", "coded", "actual", "unit"}, rows, "Optimum in coded and actual units");
            const double pe = relative_error(o.prediction.mean, s_.target);
            html_.table({"predicted " + s_.response.name, "95% PI low", "95% PI high", "target", "predicted e (%)", "desirability"},
                        {{io::HtmlCell(fmt(o.prediction.mean), "ok"), fmt(o.prediction.pi_low), fmt(o.prediction.pi_high),
                          fmt(s_.target), fmt(100 * pe, 3), fmt(o.desirability, 3)}},
                        "Prediction at the optimum, with its 95 % prediction interval");
            stage_files(st, {"analysis.json"});
            summary_.push_back({st.name + ": predicted " + fmt(o.prediction.mean) + ", 95 % PI [" + fmt(o.prediction.pi_low) +
                                    ", " + fmt(o.prediction.pi_high) + "]",
                                ""});
        }
        // The shape of the fitted surface, and why one target leaves the
        // parameters free (canonical.hpp).
        {
            const CanonicalAnalysis c = canonical_analysis(*P.fit);
            std::string text = "Canonical analysis of the fitted surface: ";
            io::Json cj = io::Json::object(), xs = io::Json::object(), ev = io::Json::array();
            if (c.nature == "ridge") {
                text += "a ridge (an eigenvalue of B is 0), no single stationary point";
            } else {
                text += "stationary point at coded (";
                for (std::size_t k = 0; k < c.stationary.size(); ++k) {
                    text += (k ? ", " : "") + fmt(c.stationary[k], 3);
                    xs[S.box[k].name] = c.stationary[k];
                }
                text += "), " + std::string(c.inside ? "inside" : "outside") + " the box, predicted " + fmt(c.response) +
                        ": a " + c.nature;
                cj["stationary_coded"] = xs;
                cj["stationary_response"] = c.response;
                cj["inside_box"] = c.inside;
            }
            text += "; eigenvalues of B";
            for (std::size_t k = 0; k < c.eigenvalues.size(); ++k) {
                text += (k ? ", " : " ") + fmt(c.eigenvalues[k], 3);
                ev.push_back(c.eigenvalues[k]);
            }
            if (o.miss <= 1e-6 * std::abs(s_.target) && S.box.size() > 1)
                text += ". The target is met on a whole " + std::to_string(S.box.size() - 1) +
                        "-dimensional surface of settings (wherever the prediction equals it), so this setting is one of "
                        "many: the target alone does not identify the " +
                        std::to_string(S.box.size()) + " parameters.";
            else
                text += ".";
            cj["nature"] = c.nature;
            cj["eigenvalues"] = ev;
            j["canonical"] = cj;
            md_ << text << "\n\n";
            html_.paragraph(text);
        }
        j["stage"] = st.name;
        j["type"] = "optimise";
        j["coded"] = xc;
        j["actual"] = x;
        j["predicted"] = o.prediction.mean;
        j["pi95_low"] = num_or_null(o.prediction.pi_low);
        j["pi95_high"] = num_or_null(o.prediction.pi_high);
        j["target"] = s_.target;
        j["desirability"] = o.desirability;
        io::write_json(dir / "analysis.json", j);
    }

    void verify(const Stage& st, State& S, const fs::path& dir)
    {
        const State& P = from(st.y.required("from"), {"optimise"});
        S.fidx = P.fidx;
        S.box = P.box;
        std::vector<fs::path> dirs;
        const double y = evaluate(st.name, S, {P.opt_actual}, &dirs)[0];
        const double e = relative_error(y, s_.target);
        const auto& pr = P.opt->prediction;
        const bool inside = y >= pr.pi_low && y <= pr.pi_high;
        md_ << "Verification run at the optimum (" << dirs[0].string() << "): " << s_.response.name << " = " << fmt(y)
            << ", e = " << fmt(100 * e, 3) << " % against the target " << fmt(s_.target) << "; predicted " << fmt(pr.mean)
            << ", which the run " << (inside ? "falls inside" : "falls OUTSIDE") << " the 95 % prediction interval ["
            << fmt(pr.pi_low) << ", " << fmt(pr.pi_high) << "]"
            << (s_.target_unc > 0 ? std::string(", and ") + (std::abs(y - s_.target) <= s_.target_unc ? "within" : "outside") +
                                        " the target uncertainty " + fmt(s_.target_unc)
                                  : std::string()) << ".\n\n";
        log_ << "verification: " << fmt(y) << " (e = " << fmt(100 * e, 3) << " %), " << (inside ? "inside" : "outside")
             << " the prediction interval\n";
        {
            std::vector<std::vector<io::HtmlCell>> rows;
            for (std::size_t k = 0; k < S.box.size(); ++k)
                rows.push_back({S.box[k].name, fmt(P.opt->coded[k]), fmt(P.opt_actual[k]), S.box[k].unit});
            html_.paragraph("One simulation at the optimum of stage " + st.y.child("from").str() + ".");
            html_.table({"factor", "coded", "actual", "unit"}, rows, "Setting of the verification run");
            const bool in_unc = std::abs(y - s_.target) <= s_.target_unc;
            std::vector<std::string> h{"simulated " + s_.response.name, "target", "e (%)", "predicted", "95% PI",
                                       "inside the PI"};
            std::vector<io::HtmlCell> r{io::HtmlCell(fmt(y), inside ? "ok" : "fail"), fmt(s_.target), fmt(100 * e, 3),
                                        fmt(pr.mean), "[" + fmt(pr.pi_low) + ", " + fmt(pr.pi_high) + "]",
                                        io::HtmlCell(inside ? "yes" : "NO", inside ? "ok" : "fail")};
            if (s_.target_unc > 0) {
                h.push_back("within the target uncertainty " + fmt(s_.target_unc));
                r.emplace_back(in_unc ? "yes" : "NO", in_unc ? "ok" : "fail");
            }
            html_.table(h, {r}, "Verification run against the target and the model's prediction");
            std::error_code ec;
            const fs::path rel = fs::relative(dirs[0], s_.out, ec);
            const std::string rd = ec || rel.empty() ? dirs[0].string() : rel.string();
            html_.link(rd + "/summary.json", "Run summary: " + rd + "/summary.json");
            html_.link(rd + "/log.txt", "Run log: " + rd + "/log.txt");
            stage_files(st, {"analysis.json"});
            summary_.push_back({st.name + ": simulated " + fmt(y) + ", e = " + fmt(100 * e, 3) + " %, " +
                                    (inside ? "inside" : "OUTSIDE") + " the prediction interval",
                                inside ? "ok" : "fail"});
        }
        io::Json j = io::Json::object();
        j["stage"] = st.name;
        j["type"] = "verify";
        j["simulated"] = y;
        j["relative_error"] = e;
        j["predicted"] = pr.mean;
        j["inside_prediction_interval"] = inside;
        j["run_dir"] = dirs[0].string();
        io::write_json(dir / "analysis.json", j);
    }

    Study s_;
    CalibrateOptions opt_;
    std::ostream& log_;
    std::ostringstream md_;
    io::HtmlReport html_;
    std::vector<std::pair<std::string, std::string>> summary_;  // one line per stage, and its css class
    std::optional<std::string> program_salt_;
    std::map<std::string, State> states_;
    std::vector<fs::path> dirs_;
};

}  // namespace

int run_calibration(const fs::path& study_file, const CalibrateOptions& options, std::ostream& log)
{
    Calibration c(parse_study(study_file), options, log);
    return c.run();
}

}  // namespace dem::study
