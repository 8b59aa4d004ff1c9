// Comparison model, conditions and forward runs (comparison.hpp).
#include "dem/study/comparison.hpp"

#include "dem/core/types.hpp"
#include "dem/io/csv.hpp"
#include "dem/io/yaml_node.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dem::study {

namespace fs = std::filesystem;

namespace {

// Sets a dotted path of a YAML map, creating maps on the way.
void set_path(YAML::Node& root, const std::string& dotted, double value)
{
    const auto dot = dotted.rfind('.');
    if (dot == std::string::npos) {
        root[dotted] = value;
        return;
    }
    YAML::Node parent = effects::drop_section(root, dotted.substr(0, dot));
    parent[dotted.substr(dot + 1)] = value;
}

std::string fmt(double v)
{
    std::ostringstream o;
    o.precision(6);
    o << v;
    return o.str();
}

}  // namespace

YAML::Node drop_with_parameters(const ComparisonModel& m)
{
    YAML::Node d = YAML::Clone(m.drop);
    for (const ModelParameter& p : m.parameters)
        for (const auto& key : p.keys) set_path(d, key, p.value);
    return d;
}

ComparisonModel read_comparison_model(const fs::path& file)
{
    const io::YamlNode top = io::YamlNode::load(file);
    top.keys({"format", "drop", "gauge", "specimens", "effects", "parameters", "run"});
    if (top.required("format").str() != "clamfoam-comparison-model")
        top.child("format").fail("expected 'clamfoam-comparison-model'");
    ComparisonModel m;
    m.file = fs::absolute(file);
    const fs::path base = m.file.parent_path();
    m.drop_file = fs::weakly_canonical(base / top.required("drop").str());
    if (!fs::exists(m.drop_file)) top.child("drop").fail("no such file: " + m.drop_file.string());
    const io::YamlNode drop = io::YamlNode::load(m.drop_file);
    m.drop = YAML::Clone(drop.node());
    m.model_dir = fs::weakly_canonical(m.drop_file.parent_path() / drop.required("model").str());
    m.drop["model"] = m.model_dir.string();
    m.drop.remove("output");
    m.drop.remove("threads");
    {
        const io::YamlNode model = io::YamlNode::load(m.model_dir / "model.yaml");
        YAML::Emitter em;
        em << model.required("physics").node();
        m.physics_yaml = em.c_str();
    }
    if (drop.has("measurement")) m.chain = experiments::read_chain(drop.child("measurement"));
    m.ideal_gauge = top.get_choice("gauge", "model", {"model", "ideal"}) == "ideal";
    m.specimens = static_cast<int>(top.get_int("specimens", 1, 1, 10000));
    if (top.has("effects")) {
        const io::YamlNode e = top.child("effects");
        if (!e.is_map()) e.fail("expected {effect_name: strength}");
        for (const auto& kv : e.node()) {
            const std::string name = kv.first.as<std::string>();
            const effects::Effect& eff = effects::find(name, e.child(name).where());
            const double s = e.child(name).num();
            effects::check_strength(eff, s, e.child(name).where());
            m.effects[name] = s;
        }
    }
    if (top.has("parameters")) {
        const io::YamlNode ps = top.child("parameters");
        if (!ps.is_sequence()) ps.fail("expected a list of {name, key, value, step}");
        for (std::size_t i = 0; i < ps.size(); ++i) {
            const io::YamlNode p = ps.item(i);
            p.keys({"name", "key", "value", "step"});
            ModelParameter mp;
            mp.name = p.required("name").str();
            const io::YamlNode k = p.required("key");
            if (k.is_sequence())
                for (std::size_t j = 0; j < k.size(); ++j) {
                    mp.keys.push_back(k.item(j).str());
                    mp.key_where.push_back(k.item(j).where());
                }
            else {
                mp.keys.push_back(k.str());
                mp.key_where.push_back(k.where());
            }
            mp.value = p.required("value").num();
            if (mp.value == 0) p.child("value").fail("a parameter needs a non-zero value (its steps are relative)");
            mp.step = p.get("step", 0.05, 0, 1, true);
            m.parameters.push_back(mp);
        }
    }
    const io::YamlNode r = top.section("run");
    r.keys({"parallel", "threads_per_job", "timeout", "cache"});
    m.run.parallel = static_cast<int>(r.get_int("parallel", 2, 1, 1024));
    m.run.threads_per_job = static_cast<int>(r.get_int("threads_per_job", 1, 0, 1024));
    m.run.timeout_s = r.get("timeout", 0, 0, 1e7);
    m.run.cache_dir = base / r.get_str("cache", "cache");
    return m;
}

const std::vector<std::string>& drop_observables()
{
    static const std::vector<std::string> names = {"peak_force_measured", "peak_force_raw", "impulse",
                                                   "contact_duration",    "rebound_height", "restitution",
                                                   "broken_shell_bonds",  "fracture_rate"};
    return names;
}

void check_drop_observables(const MeasurementSet& data)
{
    const auto& known = drop_observables();
    for (const auto& r : data.records) {
        if (std::find(known.begin(), known.end(), r.observable) != known.end()) continue;
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        throw InputError((r.observable_where.empty() ? r.where : r.observable_where) + ": '" + r.observable +
                         "' is not an observable of the drop test, which the model is run as; valid: " + list);
    }
}

std::string Condition::text() const
{
    std::string t;
    for (const auto& [k, v] : values) t += (t.empty() ? "" : " ") + k + "=" + fmt(v);
    for (const auto& [k, v] : labels) t += (t.empty() ? "" : " ") + k + "=" + v;
    return t;
}

std::vector<Condition> conditions_of(const MeasurementSet& set)
{
    std::vector<Condition> out;
    for (const auto& r : set.records) {
        Condition c{r.conditions, r.labels};
        if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    }
    return out;
}

std::size_t condition_index(const std::vector<Condition>& cs, const Measurement& m)
{
    const Condition c{m.conditions, m.labels};
    const auto it = std::find(cs.begin(), cs.end(), c);
    if (it == cs.end()) throw std::logic_error("condition_index: " + m.where + " has a condition not in the list");
    return static_cast<std::size_t>(it - cs.begin());
}

Observables observe_run(const fs::path& dir, const io::Json& s, const experiments::MeasurementChain& chain,
                        bool ideal_gauge)
{
    Observables o;
    const io::CsvTable f = io::read_csv_numeric(dir / "force.csv");
    const std::vector<double> t = f.column("time_s"), F = f.column("plate_force_N");
    if (t.size() < 2) throw std::runtime_error(dir.string() + "/force.csv: fewer than 2 samples");
    const double dt = t[1] - t[0];
    if (ideal_gauge) {
        o["peak_force_measured"] = *std::max_element(F.begin(), F.end());
    } else {
        experiments::MeasurementChain c = chain;
        if (c.gauge.sample_rate <= 0) c.gauge.sample_rate = 1 / dt;
        const experiments::MeasuredForce mf = experiments::apply_chain(c, t[0] - 0.5 * dt, dt, F);
        o["peak_force_measured"] = mf.peak_measured;
    }
    o["peak_force_raw"] = s.at("peak_force").at("raw_N").as_double();
    o["impulse"] = s.at("impulse_N_s").as_double();
    o["contact_duration"] = s.at("contact").at("duration_s").as_double();
    o["rebound_height"] = s.at("rebound_height_m").as_double();
    o["restitution"] = s.at("restitution_effective").as_double();
    o["broken_shell_bonds"] = s.at("broken_bonds").at("shell-shell").as_double();
    o["fracture_rate"] = s.at("fractured").as_bool() ? 1.0 : 0.0;
    return o;
}

std::vector<std::vector<Observables>> predict(const ComparisonModel& m, const std::vector<Condition>& conditions,
                                              const std::vector<Variant>& variants, std::ostream* progress)
{
    const YAML::Node physics = YAML::Load(m.physics_yaml);
    struct Slot {
        std::size_t variant, condition;
    };
    std::vector<Job> jobs;
    std::vector<Slot> slots;
    std::vector<experiments::MeasurementChain> chains(variants.size(), m.chain);
    std::vector<bool> ideal(variants.size(), m.ideal_gauge);
    for (std::size_t v = 0; v < variants.size(); ++v) {
        const Variant& var = variants[v];
        if (!var.factors.empty() && var.factors.size() != m.parameters.size())
            throw std::invalid_argument("predict: variant '" + var.label + "' has " + std::to_string(var.factors.size()) +
                                        " parameter factors for " + std::to_string(m.parameters.size()) + " parameters");
        if (!var.at.empty() && var.at.size() != conditions.size())
            throw std::invalid_argument("predict: variant '" + var.label + "' names " + std::to_string(var.at.size()) +
                                        " conditions of " + std::to_string(conditions.size()));
        std::map<std::string, double> on = m.effects;
        for (const auto& [k, s] : var.effects) on[k] = s;
        std::vector<const effects::Effect*> drop_effects, spec_effects;
        for (const auto& [k, s] : on) {
            const effects::Effect& e = effects::find(k);
            effects::check_strength(e, s, "variant '" + var.label + "'");
            if (s == 0) continue;
            if (e.kind == effects::Kind::measurement) {
                e.edit_chain(chains[v], s);
                ideal[v] = false;
            } else if (e.kind == effects::Kind::specimen) {
                spec_effects.push_back(&e);
            } else {
                drop_effects.push_back(&e);
            }
        }
        if (!ideal[v] && m.ideal_gauge) {
            // An ideal gauge with a measurement effect: only that effect's stage.
            chains[v].gauge.filter_order = 0;
            chains[v].gauge.sample_rate = 0;  // observe_run: every point of the history
        }
        // Parameters of the measurement chain act on the chain, not on the runs.
        bool chain_param = false;
        YAML::Node with_params = YAML::Clone(m.drop);
        for (std::size_t j = 0; j < m.parameters.size(); ++j) {
            const double f = var.factors.empty() ? 1.0 : var.factors[j];
            for (const auto& key : m.parameters[j].keys)
                if (key.rfind("measurement.", 0) == 0 && f != 1.0) {
                    set_path(with_params, key, m.parameters[j].value * f);
                    chain_param = true;
                }
        }
        if (chain_param) {
            experiments::MeasurementChain c = experiments::read_chain(
                io::YamlNode(m.drop_file.string(), with_params["measurement"], "measurement"));
            for (const auto& [k, sv] : on) {
                const effects::Effect& e = effects::find(k);
                if (sv > 0 && e.kind == effects::Kind::measurement) e.edit_chain(c, sv);
            }
            chains[v] = c;
        }
        int population = m.specimens;
        for (const auto* e : spec_effects) population *= e->population;
        for (std::size_t c = 0; c < conditions.size(); ++c) {
            if (!var.at.empty() && !var.at[c]) continue;
            for (int k = 0; k < population; ++k) {
                YAML::Node d = YAML::Clone(m.drop);
                for (const auto& [name, val] : conditions[c].values) {
                    if (name == "height") d["height"] = val;
                    else if (name == "seed") d["seed"] = static_cast<long long>(std::llround(val));
                    else
                        throw InputError("condition '" + name + "' is not a drop-test input; supported: height, seed, orientation");
                }
                for (const auto& [name, val] : conditions[c].labels) {
                    if (name == "orientation") d["orientation"] = val;
                    else
                        throw InputError("condition '" + name + "' is not a drop-test input; supported: height, seed, orientation");
                }
                for (std::size_t j = 0; j < m.parameters.size(); ++j) {
                    const double f = var.factors.empty() ? 1.0 : var.factors[j];
                    if (f == 1.0) continue;
                    for (const auto& key : m.parameters[j].keys)
                        if (key.rfind("measurement.", 0) != 0) set_path(d, key, m.parameters[j].value * f);
                }
                // The gauge is applied to the stored history (observe_run), so
                // the run itself does not depend on it: runs that differ only in
                // their chain share one cache entry.
                d.remove("measurement");
                int rest = k;
                if (m.specimens > 1) {
                    d["seed"] = rest % m.specimens + 1;
                    rest /= m.specimens;
                }
                for (const auto* e : drop_effects) e->edit_drop(d, physics, on[e->name], 0);
                for (const auto* e : spec_effects) {
                    e->edit_drop(d, physics, on[e->name], rest % e->population);
                    rest /= e->population;
                }
                // No frames, no dissipation tally: the comparison reads neither.
                d["output"]["vtk_interval"] = 0;
                d["output"]["dissipation_tally"] = false;
                YAML::Emitter em;
                em << d;
                Job j;
                j.name = var.label + " | " + conditions[c].text() + " | specimen " + std::to_string(k + 1);
                j.input_text = std::string(em.c_str()) + "\n";
                j.input_file = "input.yaml";
                j.command = {m.exe.string(), "drop", "{input}", "--output", "{dir}"};
                j.depends = {m.model_dir / "model.yaml", m.model_dir / "particles.csv"};
                j.salt = m.salt;
                jobs.push_back(std::move(j));
                slots.push_back({v, c});
            }
        }
    }
    RunnerOptions opt = m.run;
    opt.progress = progress;
    const std::vector<RunResult> res = run_jobs(jobs, opt);
    const std::string fail = failure_report(res);
    if (!fail.empty()) throw std::runtime_error(fail);

    std::vector<std::vector<Observables>> out(variants.size(), std::vector<Observables>(conditions.size()));
    std::vector<std::vector<int>> count(variants.size(), std::vector<int>(conditions.size(), 0));
    for (std::size_t i = 0; i < res.size(); ++i) {
        const Slot& sl = slots[i];
        const Observables o = observe_run(res[i].dir, res[i].summary, chains[sl.variant], ideal[sl.variant]);
        Observables& acc = out[sl.variant][sl.condition];
        for (const auto& [k, val] : o) acc[k] += val;
        ++count[sl.variant][sl.condition];
    }
    for (std::size_t v = 0; v < variants.size(); ++v)
        for (std::size_t c = 0; c < conditions.size(); ++c)
            for (auto& [k, val] : out[v][c]) val /= count[v][c];
    return out;
}

}  // namespace dem::study
