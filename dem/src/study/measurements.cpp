// Measurement files (format in measurements.hpp).
#include "dem/study/measurements.hpp"

#include "dem/experiments/drop_test.hpp"
#include "dem/io/csv.hpp"
#include "dem/io/yaml_node.hpp"

#include <cmath>
#include <sstream>
#include <tuple>

namespace dem::study {

namespace {

// The units a measurement file may use: each with its quantity and its
// factor to the SI unit of that quantity (the first of the quantity's list).
struct Unit {
    const char* name;
    const char* quantity;
    double factor;
};
const Unit units[] = {
    {"1", "ratio", 1},        {"%", "ratio", 0.01},    {"count", "count", 1},
    {"N", "force", 1},        {"kN", "force", 1e3},    {"mN", "force", 1e-3},
    {"N s", "impulse", 1},    {"N*s", "impulse", 1},   {"mN s", "impulse", 1e-3},
    {"s", "time", 1},         {"ms", "time", 1e-3},    {"us", "time", 1e-6},
    {"m", "length", 1},       {"cm", "length", 1e-2},  {"mm", "length", 1e-3},
    {"kg", "mass", 1},        {"g", "mass", 1e-3},     {"m/s", "speed", 1},
};

// The quantity of an observable or condition the project knows ("" if any).
std::string quantity_of(const std::string& name)
{
    if (name.rfind("peak_force", 0) == 0 || name == "holder_force") return "force";
    if (name == "impulse") return "impulse";
    if (name == "contact_duration") return "time";
    if (name == "rebound_height" || name == "height") return "length";
    if (name == "restitution" || name == "fracture_rate" || name == "fractured") return "ratio";
    if (name == "broken_shell_bonds" || name == "seed") return "count";
    return "";
}

// The unit `key` names, checked against what `name` measures; its factor to SI.
const Unit& unit_for(const io::YamlNode& key, const std::string& name)
{
    const std::string u = key.str();
    const std::string want = quantity_of(name);
    auto list = [&](const std::string& q) {
        std::string l;
        for (const Unit& x : units)
            if (q.empty() || q == x.quantity) l += (l.empty() ? "" : ", ") + std::string(x.name);
        return l;
    };
    for (const Unit& x : units) {
        if (u != x.name) continue;
        if (!want.empty() && want != x.quantity && !(want == "count" && std::string(x.quantity) == "ratio" && x.factor == 1))
            key.fail("unit '" + u + "' is a " + x.quantity + "; '" + name + "' is a " + want + ": use one of " + list(want));
        return x;
    }
    key.fail("unit '" + u + "' is not accepted" + (want.empty() ? "" : " for '" + name + "' (a " + want + ")")
             + "; accepted: " + list(want) + " (values are converted to SI)");
}

const char* si_unit(const Unit& u)
{
    for (const Unit& x : units)
        if (std::string(x.quantity) == u.quantity) return x.name;
    return u.name;
}

}  // namespace

MeasurementSet read_measurements(const std::filesystem::path& file)
{
    const io::YamlNode top = io::YamlNode::load(file);
    top.keys({"format", "version", "source", "experiment", "specimen", "chain", "tables"});
    if (top.required("format").str() != "clamfoam-measurements") top.child("format").fail("expected 'clamfoam-measurements'");
    if (top.required("version").integer(1, 1000) != 1) top.child("version").fail("this build reads version 1");
    MeasurementSet set;
    set.source = top.get_str("source", "");
    set.experiment = top.required("experiment").choice({"drop_test", "jet_impact"});
    set.chain = top.get_str("chain", "");
    if (top.has("specimen")) {
        const io::YamlNode sp = top.child("specimen");
        sp.keys({"mass", "length", "height", "width"});
        for (const char* k : {"mass", "length", "height", "width"})
            if (sp.has(k)) set.specimen[k] = sp.child(k).num(0, 10, true);
    }
    const io::YamlNode tables = top.required("tables");
    if (!tables.is_sequence() || tables.size() == 0) tables.fail("expected a list of tables");
    for (std::size_t t = 0; t < tables.size(); ++t) {
        const io::YamlNode tb = tables.item(t);
        tb.keys({"file", "observable", "unit", "value", "uncertainty", "minimum", "maximum", "count", "n_specimens",
                 "conditions"});
        const std::filesystem::path csv = file.parent_path() / tb.required("file").str();
        std::vector<std::vector<std::string>> rows;
        std::vector<std::size_t> line_of;  // file line of each row (comments are skipped)
        try {
            rows = io::read_csv(csv, &line_of);
        } catch (const std::exception& x) {
            tb.child("file").fail(x.what());
        }
        if (rows.size() < 2) tb.child("file").fail(csv.string() + " has no data rows");
        std::map<std::string, std::size_t> col;
        for (std::size_t k = 0; k < rows[0].size(); ++k) col[rows[0][k]] = k;
        auto column = [&](const io::YamlNode& key) {
            const std::string name = key.str();
            if (!col.count(name)) key.fail("column '" + name + "' is not in " + csv.string());
            return col.at(name);
        };
        const std::string observable = tb.required("observable").str();
        const std::string observable_where = tb.child("observable").where();
        const Unit& vu = unit_for(tb.required("unit"), observable);
        const std::string unit = si_unit(vu);  // the values are converted to it
        const std::size_t cv = column(tb.required("value"));
        const std::size_t cn = column(tb.required("n_specimens"));
        const bool has_u = tb.has("uncertainty"), has_min = tb.has("minimum"), has_max = tb.has("maximum"),
                   has_c = tb.has("count");
        const std::size_t cu = has_u ? column(tb.child("uncertainty")) : 0;
        const std::size_t cmin = has_min ? column(tb.child("minimum")) : 0;
        const std::size_t cmax = has_max ? column(tb.child("maximum")) : 0;
        const std::size_t cc = has_c ? column(tb.child("count")) : 0;
        if (has_min != has_max) tb.fail("give both minimum and maximum, or neither");
        std::vector<std::pair<std::string, std::size_t>> labels;
        std::vector<std::tuple<std::string, std::size_t, double>> conds;  // name, column, factor to SI
        if (tb.has("conditions")) {
            const io::YamlNode cs = tb.child("conditions");
            if (!cs.is_map()) cs.fail("expected {name: {column, unit}}");
            for (const auto& kv : cs.node()) {
                const std::string name = kv.first.as<std::string>();
                const io::YamlNode c = cs.child(name);
                c.keys({"column", "unit"});
                // The drop test's inputs (study/comparison.cpp sets them on
                // each drop): named here, at the line, not at the first run.
                if (set.experiment == "drop_test" && name != "height" && name != "seed" && name != "orientation")
                    c.fail("condition '" + name + "' is not a drop-test input; supported: height, seed, orientation");
                if (c.required("unit").str() == "text")
                    labels.push_back({name, column(c.required("column"))});
                else
                    conds.emplace_back(name, column(c.required("column")), unit_for(c.child("unit"), name).factor);
            }
        }
        for (std::size_t r = 1; r < rows.size(); ++r) {
            const std::string here = csv.string() + ":" + std::to_string(line_of.at(r));
            auto num = [&](std::size_t c) {
                try {
                    std::size_t used = 0;
                    const double v = std::stod(rows[r].at(c), &used);
                    if (used != rows[r].at(c).size() || !std::isfinite(v)) throw std::invalid_argument("x");
                    return v;
                } catch (const std::exception&) {
                    throw InputError(here + ": column '" + rows[0].at(c) + "' is not a number");
                }
            };
            Measurement m;
            m.experiment = set.experiment;
            m.observable = observable;
            m.unit = unit;
            m.where = here;
            m.observable_where = observable_where;
            const double f = vu.factor;  // to SI (counts are counts)
            m.value = f * num(cv);
            const double n = num(cn);
            if (!(n >= 1) || n != std::floor(n)) throw InputError(here + ": column '" + rows[0][cn] + "' must be a whole number >= 1");
            m.n_specimens = static_cast<int>(n);
            if (has_u) m.uncertainty = f * num(cu);
            if (has_min) {
                m.minimum = f * num(cmin);
                m.maximum = f * num(cmax);
                m.has_range = true;
                if (!(m.minimum <= m.value && m.value <= m.maximum))
                    throw InputError(here + ": the value is outside [minimum, maximum]");
            }
            if (has_c) {
                m.count = num(cc);
                if (!(m.count >= 0 && m.count <= n && m.count == std::floor(m.count)))
                    throw InputError(here + ": column '" + rows[0][cc] + "' must be a whole number in [0, " + rows[r][cn] + "] (the specimens)");
                // A rate given with its count is that count over the
                // specimens, to the rounding of its printed digits (half a
                // unit of its last decimal; the uncertainty is computed from
                // the count).
                const std::string& printed = rows[r].at(cv);
                const auto dot = printed.find('.');
                const bool plain = printed.find_first_of("eE") == std::string::npos;
                const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
                const double rounding = plain ? 0.5 * std::pow(10.0, -decimals) * f : 0.5 / n;
                if (observable.find("rate") != std::string::npos
                    && std::abs(m.value - m.count / n) > rounding * (1 + 1e-9)) {
                    std::ostringstream msg;
                    msg << here << ": the rate " << m.value << " in column '" << rows[0][cv] << "' is not the count "
                        << m.count << " of " << n << " specimens (" << m.count / n << ")";
                    throw InputError(msg.str());
                }
            }
            if (unit == "1" && observable.find("rate") != std::string::npos && !(m.value >= 0 && m.value <= 1))
                throw InputError(here + ": a rate must lie in [0, 1]");
            for (const auto& [name, c, fc] : conds) {
                m.conditions[name] = fc * num(c);
                // Checked here, at the row, not in a drop of the cache (a
                // column of cm given as m would fail there).
                const double h = m.conditions[name];
                if (set.experiment == "drop_test" && name == "height"
                    && !(h >= experiments::min_drop_height && h <= experiments::max_drop_height)) {
                    std::ostringstream msg;
                    msg << here << ": column '" << rows[0][c] << "': the height " << h << " m is outside the drop test's ["
                        << experiments::min_drop_height << ", " << experiments::max_drop_height << "] m (check its unit)";
                    throw InputError(msg.str());
                }
            }
            for (const auto& [name, c] : labels) {
                if (rows[r].at(c).empty()) throw InputError(here + ": column '" + rows[0][c] + "' is empty");
                m.labels[name] = rows[r].at(c);
            }
            set.records.push_back(m);
        }
    }
    return set;
}

}  // namespace dem::study
