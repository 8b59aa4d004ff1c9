// Comparison tables, plots and report sections (mvm_report.hpp).
#include "mvm_report.hpp"
#include "commands.hpp"

#include "dem/core/types.hpp"
#include "dem/effects/effect.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace clamdem {

namespace fs = std::filesystem;
using namespace dem;

std::string num(double v, int digits)
{
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

void add_effect_switch(std::map<std::string, double>& with, const std::string& arg)
{
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
        throw UsageError("--with-effect '" + arg + "': expected NAME=STRENGTH, e.g. air_drag=1.0");
    const std::string name = arg.substr(0, eq);
    double s = 0;
    try {
        std::size_t used = 0;
        s = std::stod(arg.substr(eq + 1), &used);
        if (used != arg.size() - eq - 1) throw std::invalid_argument("x");
    } catch (const std::exception&) {
        throw UsageError("--with-effect '" + arg + "': the strength is not a number");
    }
    // An option's value: a bad command line (exit 2), not a bad file.
    try {
        effects::check_strength(effects::find(name, "--with-effect '" + arg + "'"), s, "--with-effect");
    } catch (const InputError& e) {
        throw UsageError(e.what());
    }
    if (const auto [at, fresh] = with.emplace(name, s); !fresh)
        throw UsageError("--with-effect '" + arg + "': the effect " + name + " is already switched on (strength "
                         + num(at->second, 6) + "); give each effect once");
}

namespace {

// One marker series per observable over the rows of a comparison, with the
// point (x(r), y(r)) and the error bar err(r) of each of its rows.
template <class Rows, class X, class Y, class E>
std::vector<plot::Series> series_per_observable(const std::set<std::string>& observables, const Rows& rows, X x, Y y,
                                                E err)
{
    std::vector<plot::Series> out;
    for (const auto& o : observables) {
        plot::Series s;
        s.label = o;
        s.style = plot::Style::markers;
        for (const auto& r : rows) {
            if (r.observable != o) continue;
            s.x.push_back(x(r));
            s.y.push_back(y(r));
            s.y_err.push_back(err(r));
        }
        if (std::all_of(s.y_err.begin(), s.y_err.end(), [](double e) { return e == 0; })) s.y_err.clear();
        out.push_back(s);
    }
    return out;
}

fs::path self_exe()
{
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && !p.empty()) return p;
    return "clamdem";
}

}  // namespace

study::ComparisonModel load_model(const fs::path& file, int parallel_override)
{
    study::ComparisonModel m = study::read_comparison_model(file);
    check_drop_file(m.drop_file);  // its mistakes once, with its own lines, not in every run
    if (!m.parameters.empty()) {
        // The parameters' keys and values, in the drop input they edit: a
        // misspelt key would otherwise only be set (and refused) in the
        // sensitivity runs, or never.
        // Each key on its own first, so that a refusal names the key's line
        // in the model file; then all together.
        auto check = [&](const study::ComparisonModel& with) {
            YAML::Emitter em;
            em.SetDoublePrecision(17);
            em << study::drop_with_parameters(with);
            check_drop_case(em.c_str(), "(the drop input with the parameters)", m.drop_file.parent_path());
        };
        for (const study::ModelParameter& p : m.parameters)
            for (std::size_t k = 0; k < p.keys.size(); ++k) {
                study::ComparisonModel one = m;
                one.parameters = {p};
                one.parameters[0].keys = {p.keys[k]};
                try {
                    check(one);
                } catch (const InputError& e) {
                    throw InputError(p.key_where.at(k) + ": parameter '" + p.name + "' set to " + num(p.value, 6) + " in "
                                     + m.drop_file.string() + ": " + e.what());
                }
            }
        try {
            check(m);
        } catch (const InputError& e) {
            throw InputError(m.file.string() + ": parameters, set to their values in " + m.drop_file.string() + ": "
                             + e.what());
        }
    }
    m.exe = self_exe();
    m.salt = study::program_fingerprint(m.exe.string());
    if (parallel_override > 0) m.run.parallel = parallel_override;
    return m;
}

std::vector<std::string> write_comparison(const fs::path& dir, const study::MeasurementSet& set,
                                          const std::vector<study::Condition>& conditions,
                                          const std::vector<ModelColumn>& models, io::HtmlReport& report, io::Json& json)
{
    // CSV, one row per record and model.
    std::ostringstream csv;
    csv << "model,record,where,observable,conditions,measured,uncertainty,predicted,z,relative_error,fails\n";
    for (const auto& mc : models)
        for (const auto& r : mc.stats.rows)
            csv << '"' << mc.label << "\"," << r.record << ",\"" << r.where << "\"," << r.observable << ",\""
                << conditions[r.condition].text() << "\"," << num(r.measured, 10) << ',' << num(r.u, 10) << ','
                << num(r.predicted, 10) << ',' << num(r.z, 6) << ',' << num(r.relative_error, 6) << ','
                << (r.fails ? 1 : 0) << '\n';
    io::write_file_atomic(dir / "comparison.csv", csv.str());

    // Error table.
    report.heading("Aggregate error");
    std::vector<std::vector<io::HtmlCell>> rows;
    for (const auto& mc : models) {
        const auto& s = mc.stats;
        const bool lof = s.p < 0.01;
        rows.push_back({mc.label, num(100 * s.mean_relative_error, 3) + " %", num(s.chi2, 4) + " / " + num(s.dof, 3),
                        num(s.chi2_per_dof, 3), {num(s.p, 3), lof ? "fail" : "ok"},
                        std::to_string(s.failing) + " of " + std::to_string(s.rows.size())});
    }
    report.table({"model", "mean relative error |F_exp - F_sim|/F_exp", "chi2 / dof", "chi2/dof", "lack-of-fit p",
                  "records with |z| > 2"},
                 rows, "Lack of fit against the measurement scatter: p < 0.01 says the model does not fit.");
    std::set<std::string> observables;
    for (const auto& r : models.front().stats.rows) observables.insert(r.observable);
    {
        std::vector<std::string> head = {"model"};
        for (const auto& o : observables) head.push_back("RMSE " + o);
        std::vector<std::vector<io::HtmlCell>> rr;
        for (const auto& mc : models) {
            std::vector<io::HtmlCell> row = {mc.label};
            for (const auto& o : observables) row.push_back(num(mc.stats.rmse.at(o), 4));
            rr.push_back(row);
        }
        report.table(head, rr, "Root-mean-square error per observable, in its own SI unit");
    }

    // Parity plots: each observable scaled by its mean measured value.
    std::map<std::string, double> scale;
    {
        std::map<std::string, std::pair<double, int>> acc;
        for (const auto& r : models.front().stats.rows) {
            acc[r.observable].first += std::abs(r.measured);
            ++acc[r.observable].second;
        }
        for (const auto& [k, a] : acc) scale[k] = a.first > 0 ? a.first / a.second : 1;
    }
    std::vector<std::string> parity_files, parity_caps;
    for (std::size_t k = 0; k < models.size(); ++k) {
        plot::Figure f;
        f.title = "Parity: " + models[k].label;
        f.x_axis.label = "measured / mean measured";
        f.y_axis.label = "predicted / mean measured";
        f.series = series_per_observable(
            observables, models[k].stats.rows, [&](const auto& r) { return r.measured / scale[r.observable]; },
            [&](const auto& r) { return r.predicted / scale[r.observable]; },
            [&](const auto& r) { return r.u / scale[r.observable]; });
        double lo = 1e300, hi = -1e300;
        for (const auto& s : f.series)
            for (std::size_t i = 0; i < s.x.size(); ++i) {
                lo = std::min({lo, s.x[i], s.y[i]});
                hi = std::max({hi, s.x[i], s.y[i]});
            }
        plot::Series diag;
        diag.label = "1:1";
        diag.x = {lo, hi};
        diag.y = {lo, hi};
        diag.colour = "#444444";
        diag.dashed = true;
        f.series.push_back(diag);
        const std::string name = "parity_" + std::to_string(k + 1) + ".svg";
        plot::write_svg(dir / name, f);
        parity_files.push_back(name);
        parity_caps.push_back(models[k].label);
    }
    report.heading("Measured against predicted");
    report.figures(parity_files, parity_caps);

    // Standardised residuals against each numeric condition.
    std::set<std::string> cond_names;
    for (const auto& c : conditions)
        for (const auto& kv : c.values) cond_names.insert(kv.first);
    report.heading("Standardised residuals z = (measured - predicted) / u");
    std::vector<std::string> res_files, res_caps;
    for (const auto& cn : cond_names) {
        for (std::size_t k = 0; k < models.size(); ++k) {
            plot::Figure f;
            f.title = "Residuals vs " + cn + ": " + models[k].label;
            // Conditions are read in SI (measurements.hpp): a height is in m.
            f.x_axis.label = cn + (cn == "height" ? " (m)" : " (SI)");
            f.y_axis.label = "z";
            f.series = series_per_observable(
                observables, models[k].stats.rows,
                [&](const auto& r) { return conditions[r.condition].values.at(cn); },
                [](const auto& r) { return r.z; }, [](const auto&) { return 0.0; });
            f.ref_lines.push_back(plot::RefLine::horizontal(2, "|z| = 2"));
            f.ref_lines.push_back(plot::RefLine::horizontal(-2));
            f.ref_lines.push_back(plot::RefLine::horizontal(0, "", "#999999"));
            const std::string name = "residuals_" + cn + "_" + std::to_string(k + 1) + ".svg";
            plot::write_svg(dir / name, f);
            res_files.push_back(name);
            res_caps.push_back(models[k].label);
        }
    }
    if (!res_files.empty()) report.figures(res_files, res_caps);

    // Where it fails (last model).
    std::vector<std::string> fails;
    for (const auto& r : models.back().stats.rows)
        if (r.fails)
            fails.push_back(r.observable + " at " + conditions[r.condition].text() + ": measured " + num(r.measured) +
                            ", predicted " + num(r.predicted) + " (z = " + num(r.z, 3) + ", " + r.where + ")");
    report.heading("Where it fails: " + models.back().label);
    if (fails.empty()) report.paragraph("Every residual lies within twice its measurement uncertainty.", "ok");
    else report.bullets(fails);

    // Per-record table.
    std::vector<std::string> head = {"observable", "conditions", "measured", "u"};
    for (const auto& mc : models) {
        head.push_back("predicted (" + mc.label + ")");
        head.push_back("z (" + mc.label + ")");
    }
    std::vector<std::vector<io::HtmlCell>> rr;
    for (std::size_t i = 0; i < models.front().stats.rows.size(); ++i) {
        const auto& r0 = models.front().stats.rows[i];
        std::vector<io::HtmlCell> row = {r0.observable, conditions[r0.condition].text(), num(r0.measured), num(r0.u, 3)};
        for (const auto& mc : models) {
            const auto& r = mc.stats.rows[i];
            row.push_back(num(r.predicted));
            row.push_back({num(r.z, 3), r.fails ? "fail" : ""});
        }
        rr.push_back(row);
    }
    report.heading("Every record", 3);
    report.table(head, rr);
    report.link("comparison.csv", "comparison.csv (every record, every model)");

    // JSON.
    io::Json ms = io::Json::array();
    for (const auto& mc : models) {
        io::Json m = io::Json::object();
        m["label"] = mc.label;
        m["records"] = static_cast<long long>(mc.stats.rows.size());
        m["mean_relative_error"] = mc.stats.mean_relative_error;
        m["chi2"] = mc.stats.chi2;
        m["dof"] = mc.stats.dof;
        m["chi2_per_dof"] = mc.stats.chi2_per_dof;
        m["lack_of_fit_p"] = mc.stats.p;
        m["rms_z"] = mc.stats.rms_z;
        m["failing"] = static_cast<long long>(mc.stats.failing);
        io::Json rm = io::Json::object();
        for (const auto& [k, v] : mc.stats.rmse) rm[k] = v;
        m["rmse"] = rm;
        io::Json recs = io::Json::array();
        for (const auto& r : mc.stats.rows) {
            io::Json x = io::Json::object();
            x["observable"] = r.observable;
            x["conditions"] = conditions[r.condition].text();
            x["measured"] = r.measured;
            x["uncertainty"] = r.u;
            x["predicted"] = r.predicted;
            x["z"] = r.z;
            x["fails"] = r.fails;
            recs.push_back(x);
        }
        m["rows"] = recs;
        ms.push_back(m);
    }
    json["models"] = ms;
    io::Json fj = io::Json::array();
    for (const auto& f : fails) fj.push_back(f);
    json["where_it_fails"] = fj;
    (void)set;
    return fails;
}

}  // namespace clamdem
