// clamdem diagnose MODEL.yaml DATA.yaml: which missing physical effect best
// explains the residuals of the model against the measurements.
//
// Method (dem/include/dem/study/diagnosis.hpp for the statistics):
//  1. Runs the model at every measured condition (baseline), once per model
//     parameter at value x (1 + step) (sensitivities J), and once per
//     candidate effect at its reference strength (signatures S). Measurement
//     effects reuse the stored force histories: no extra simulation. The
//     candidates and the refinement below run at the conditions of the
//     fitted records only; the held-out conditions are simulated for the
//     baseline, the sensitivities and the confirmed model only.
//  2. Recalibrates the parameters (linearised), projects out of residuals and
//     signatures what recalibration can absorb, selects a sparse combination
//     of signatures by extended BIC with half-sample bagging, and gives each
//     candidate an inclusion probability, a strength with a 95 % interval and
//     an identifiability index.
//  3. Refines the leader's strength on its simulated, nonlinear response
//     (study/strength_refinement.hpp: at most 5 + 1 run sets at the fitted
//     conditions, 12 + 1 for a measurement effect, since a signature is a
//     secant, not a tangent) and confirms the explanation: the effect on at
//     that strength (simulated at the held-out conditions now), recalibrated
//     again, chi2 and EBIC before and after, and the error on the held-out
//     conditions. `refinement_runs` in diagnosis.json counts the refinement's
//     run sets, not the held-out one.
// Options: `clamdem diagnose --help` (the text in cmd_diagnose below).
// Writes into DIR: report.html, diagnosis.json, ranked.csv, signatures.csv
// (the standardised residuals, sensitivities and signatures of the fitted
// records),
// residuals_<observable>.svg (the recalibrated residuals with the winning
// signature over them). Exit status 0 whatever the verdict.
#include "commands.hpp"
#include "mvm_report.hpp"

#include "dem/core/types.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/json.hpp"
#include "dem/io/svg_plot.hpp"
#include "dem/study/diagnosis.hpp"
#include "dem/study/distributions.hpp"
#include "dem/study/strength_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sstream>

namespace clamdem {

using namespace dem;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& s)
{
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string t;
    while (std::getline(ss, t, ','))
        if (!t.empty()) out.push_back(t);
    return out;
}

struct Holdout {
    std::string name, value;
};

bool held_out(const study::Measurement& m, const std::vector<Holdout>& hs)
{
    for (const auto& h : hs) {
        if (m.labels.count(h.name) && m.labels.at(h.name) == h.value) return true;
        if (m.conditions.count(h.name)) {
            char* end = nullptr;
            const double v = std::strtod(h.value.c_str(), &end);
            if (*end || end == h.value.c_str())
                throw UsageError("clamdem diagnose: --holdout " + h.name + "=" + h.value + ": '" + h.name
                                 + "' is a numeric condition, and '" + h.value + "' is not a number");
            if (std::abs(m.conditions.at(h.name) - v) <= 1e-9 * std::max(1.0, std::abs(v))) return true;
        }
    }
    return false;
}

// Standardised vector over records `idx` of (a - b)/u.
Eigen::VectorXd standardised(const study::MeasurementSet& data, const std::vector<study::Condition>& conds,
                             const std::vector<std::size_t>& idx, const std::vector<double>& u,
                             const std::vector<study::Observables>* a, const std::vector<study::Observables>& b,
                             double scale = 1)
{
    Eigen::VectorXd v(static_cast<Eigen::Index>(idx.size()));
    for (std::size_t i = 0; i < idx.size(); ++i) {
        const auto& m = data.records[idx[i]];
        const std::size_t c = study::condition_index(conds, m);
        const double av = a ? (*a)[c].at(m.observable) : m.value;
        v[static_cast<Eigen::Index>(i)] = (av - b[c].at(m.observable)) / (u[idx[i]] * scale);
    }
    return v;
}

struct ErrorPair {
    double chi2 = 0, dof = 0, p = 1, rms_z = 0, rel = 0;
};

ErrorPair errors(const Eigen::VectorXd& z, double params, const study::MeasurementSet& data,
                 const std::vector<std::size_t>& idx, const Eigen::VectorXd& pred)
{
    ErrorPair e;
    e.chi2 = z.squaredNorm();
    e.dof = std::max(1.0, static_cast<double>(z.size()) - params);
    e.p = z.size() ? study::chi2_upper_p(e.chi2, e.dof) : 1;
    e.rms_z = z.size() ? std::sqrt(e.chi2 / static_cast<double>(z.size())) : 0;
    for (std::size_t i = 0; i < idx.size(); ++i) {
        const double y = data.records[idx[i]].value;
        e.rel += (y != 0 ? std::abs(y - pred[static_cast<Eigen::Index>(i)]) / std::abs(y) : 0) / static_cast<double>(idx.size());
    }
    return e;
}

// The effects named in a --candidates or --without value, each checked
// against the registry (an unknown one is a bad command line).
std::vector<std::string> effect_list(const char* option, const std::string& value)
{
    std::vector<std::string> names = split(value);
    for (const auto& c : names) {
        try {
            effects::find(c, std::string("clamdem diagnose: ") + option);
        } catch (const InputError& e) {
            throw UsageError(e.what());
        }
    }
    return names;
}

}  // namespace

int cmd_diagnose(int argc, char** argv)
{
    const char* usage =
        "usage: clamdem diagnose MODEL.yaml DATA.yaml [--holdout NAME=VALUE]... [--candidates A,B] [--without A,B]\n"
        "                        [--bootstrap B] [--seed S] [--no-confirm] [--output DIR] [--parallel N] [--quiet]\n";
    std::vector<std::string> files;
    std::vector<Holdout> holdouts;
    std::vector<std::string> only, without;
    study::DiagnosisOptions opt;
    bool confirm = true, quiet = false;
    fs::path out = "diagnose";
    int parallel = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::cout << usage
                      << "  Which missing physical effect explains the misfit of MODEL.yaml (a comparison model) to\n"
                         "  DATA.yaml (measurements): each candidate effect's signature against the recalibrated\n"
                         "  residuals, ranked, then confirmed with the leading effect switched on.\n"
                         "  --holdout NAME=VALUE  hold out the records at this condition (repeatable; e.g. height=1.15,\n"
                         "                        orientation=dorsal): not fitted, only the before/after error\n"
                         "  --candidates A,B      the candidate effects (default: every effect not on in the model;\n"
                         "                        clamdem compare --list-effects)\n"
                         "  --without A,B         leave these out of the candidates\n"
                         "  --bootstrap B         resamples, 20 to 100000 (default 200); --seed S (default 1)\n"
                         "  --no-confirm          skip the confirmation runs\n"
                         "  --output DIR          default: diagnose (report.html, diagnosis.json, ranked.csv,\n"
                         "                        signatures.csv, residuals_<observable>.svg)\n"
                         "  Exit status 0 whatever the verdict; 2 a bad option; 3 a bad file.\n";
            return 0;
        } else if (a == "--holdout") {
            const std::string h = option_value("diagnose", argc, argv, i);
            const auto eq = h.find('=');
            if (eq == std::string::npos || eq == 0 || eq + 1 == h.size())
                throw UsageError("clamdem diagnose: --holdout '" + h + "': expected NAME=VALUE");
            holdouts.push_back({h.substr(0, eq), h.substr(eq + 1)});
        } else if (a == "--candidates") {
            only = effect_list("--candidates", option_value("diagnose", argc, argv, i));
        } else if (a == "--without") {
            without = effect_list("--without", option_value("diagnose", argc, argv, i));
        } else if (a == "--bootstrap") {
            // The inclusion probabilities are shares of the resamples: with
            // none every one is 0 and nothing can be claimed.
            opt.bootstrap = static_cast<int>(whole_option("diagnose", "--bootstrap", option_value("diagnose", argc, argv, i), 20, 100000));
        } else if (a == "--seed") {
            opt.seed = static_cast<std::uint64_t>(whole_option("diagnose", "--seed", option_value("diagnose", argc, argv, i), 0, max_seed));
        } else if (a == "--no-confirm") {
            confirm = false;
        } else if (a == "--output") {
            out = option_value("diagnose", argc, argv, i);
        } else if (a == "--parallel") {
            parallel = positive_int_option("diagnose", "--parallel", option_value("diagnose", argc, argv, i));
        } else if (a == "--quiet") {
            quiet = true;
        } else if (!a.empty() && a[0] != '-') {
            files.push_back(a);
        } else {
            std::cerr << "clamdem diagnose: unexpected argument '" << a << "'\n" << usage;
            return 2;
        }
    }
    if (files.size() != 2) {
        std::cerr << usage;
        return 2;
    }
    std::ostream* progress = quiet ? nullptr : &std::cerr;
    const study::ComparisonModel model = load_model(files[0], parallel);
    const study::MeasurementSet data = study::read_measurements(files[1]);
    study::check_drop_observables(data);
    const auto conds = study::conditions_of(data);
    std::vector<std::size_t> fit, hold;
    std::vector<double> u(data.records.size());
    for (std::size_t i = 0; i < data.records.size(); ++i) {
        u[i] = study::record_uncertainty(data.records[i]);
        (held_out(data.records[i], holdouts) ? hold : fit).push_back(i);
    }
    // Each --holdout names a condition of the data and one of its values.
    for (const auto& h : holdouts) {
        std::set<std::string> names, values;
        for (const auto& r : data.records) {
            for (const auto& [n, v] : r.labels) {
                names.insert(n);
                if (n == h.name) values.insert(v);
            }
            for (const auto& [n, v] : r.conditions) {
                names.insert(n);
                if (n == h.name) values.insert((std::ostringstream() << v).str());
            }
        }
        const auto list = [](const std::set<std::string>& x) {
            std::string l;
            for (const auto& e : x) l += (l.empty() ? "" : ", ") + e;
            return l;
        };
        if (!names.count(h.name))
            throw UsageError("clamdem diagnose: --holdout " + h.name + "=" + h.value + ": the data (" + files[1] +
                             ") have no condition '" + h.name + "'; their conditions: " + list(names));
        bool any = false;
        for (std::size_t i : hold) any = any || held_out(data.records[i], {h});
        if (!any)
            throw UsageError("clamdem diagnose: --holdout " + h.name + "=" + h.value + ": no record of the data (" +
                             files[1] + ") has " + h.name + " = " + h.value + "; its values there: " + list(values));
    }
    const std::size_t p = model.parameters.size();
    if (fit.size() < p + 3)
        throw InputError("diagnose: " + std::to_string(fit.size()) + " records to fit " + std::to_string(p) +
                         " parameters leave too few degrees of freedom (need at least p + 3)");

    // Candidates.
    std::vector<const effects::Effect*> cands;
    for (const auto& e : effects::registry()) {
        if (!only.empty() && std::find(only.begin(), only.end(), e.name) == only.end()) continue;
        if (std::find(without.begin(), without.end(), e.name) != without.end()) continue;
        if (model.effects.count(e.name) && model.effects.at(e.name) > 0) continue;
        cands.push_back(&e);
    }
    if (cands.empty()) {
        const std::string why = "no candidate effect is left to test (--candidates, --without and the effects already on "
                                "in the model exclude them all); see clamdem compare --list-effects";
        // The options' fault (exit 2), or the model's alone (exit 3).
        if (!only.empty() || !without.empty()) throw UsageError("clamdem diagnose: " + why);
        throw InputError(fs::path(files[0]).string() + ": " + why);
    }
    // The conditions of the fitted records (a condition's records are all
    // fitted or all held out): the candidates and the refinement are
    // simulated there only, since nothing else of them is read.
    std::vector<bool> fit_at(conds.size(), false);
    for (std::size_t i : fit) fit_at[study::condition_index(conds, data.records[i])] = true;
    // Variants: baseline, parameter steps (everywhere: the held-out errors
    // are recalibrated with them), candidates.
    std::vector<study::Variant> vars = {{"baseline", {}, {}, {}}};
    for (std::size_t j = 0; j < p; ++j) {
        std::vector<double> f(p, 1.0);
        f[j] = 1 + model.parameters[j].step;
        vars.push_back({"d " + model.parameters[j].name, {}, f, {}});
    }
    for (const auto* e : cands) vars.push_back({e->name, {{e->name, e->reference_strength}}, {}, fit_at});
    if (!quiet)
        std::cerr << "clamdem diagnose: " << fit.size() << " records to fit, " << hold.size() << " held out; " << p
                  << " parameters, " << cands.size() << " candidate effects\n";
    const auto pred = study::predict(model, conds, vars, progress);

    // Standardised inputs on the fitted records.
    const auto& base = pred[0];
    const Eigen::VectorXd r = standardised(data, conds, fit, u, nullptr, base);
    Eigen::MatrixXd J(static_cast<Eigen::Index>(fit.size()), static_cast<Eigen::Index>(p));
    Eigen::MatrixXd Jh(static_cast<Eigen::Index>(hold.size()), static_cast<Eigen::Index>(p));
    std::vector<std::string> pnames;
    for (std::size_t j = 0; j < p; ++j) {
        J.col(static_cast<Eigen::Index>(j)) = standardised(data, conds, fit, u, &pred[1 + j], base, model.parameters[j].step);
        Jh.col(static_cast<Eigen::Index>(j)) = standardised(data, conds, hold, u, &pred[1 + j], base, model.parameters[j].step);
        pnames.push_back(model.parameters[j].name);
    }
    std::vector<study::Candidate> cc;
    for (std::size_t k = 0; k < cands.size(); ++k) {
        const auto* e = cands[k];
        cc.push_back({e->name, standardised(data, conds, fit, u, &pred[1 + p + k], base, e->reference_strength), 0,
                      e->max_strength});
    }
    const study::Diagnosis d0 = study::diagnose(r, J, pnames, cc, opt);
    {
        // The standardised inputs, so the statistics can be redone elsewhere.
        std::ostringstream sc;
        sc << "record,observable,conditions,uncertainty,residual_z";
        for (const auto& n : pnames) sc << ",J_" << n;
        for (const auto& c : cc) sc << ",S_" << c.name;
        sc << '\n';
        for (std::size_t i = 0; i < fit.size(); ++i) {
            const auto& m = data.records[fit[i]];
            sc << fit[i] << ',' << m.observable << ",\"" << conds[study::condition_index(conds, m)].text() << "\","
               << num(u[fit[i]], 10) << ',' << num(r[static_cast<Eigen::Index>(i)], 10);
            for (std::size_t j = 0; j < p; ++j) sc << ',' << num(J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), 10);
            for (const auto& c : cc) sc << ',' << num(c.signature[static_cast<Eigen::Index>(i)], 10);
            sc << '\n';
        }
        fs::create_directories(out);
        io::write_file_atomic(out / "signatures.csv", sc.str());
    }

    // Refinement of the leader. A signature is the secant from 0 to the
    // reference strength; effects respond nonlinearly (the gauge peak to its
    // response time, the mean over a size population to s^2), so the leader's
    // strength is found by minimising chi2(s) = |P (r - D(s))|^2 on a
    // quadratic interpolation of its simulated responses D(s) (samples at 0,
    // the reference strength and each new estimate, until an estimate lies
    // within a quarter of its standard error of the last simulated one; at
    // most 5 new run sets and one more for the chosen strength, 12 + 1 for a
    // measurement effect, which costs none; at the fitted conditions), and
    // the diagnosis is redone with its secant at that strength.
    std::string refined;
    double s_final = 0, se_local = 0;
    std::vector<study::Observables> m_final;
    int refine_runs = 0;
    std::size_t lead_k = cc.size();
    if (!d0.ranked.empty() && d0.ranked.front().inclusion >= opt.claim_inclusion && d0.p_recalibrated < opt.alpha &&
        d0.ranked.front().strength > 0) {
        for (std::size_t k = 0; k < cc.size(); ++k)
            if (cc[k].name == d0.ranked.front().name) lead_k = k;
    }
    if (lead_k < cc.size()) {
        const effects::Effect& e = *cands[lead_k];
        std::vector<study::StrengthSample> smp = {{0, Eigen::VectorXd::Zero(r.size())},
                                                  {e.reference_strength, cc[lead_k].signature * e.reference_strength}};
        std::vector<std::vector<study::Observables>> smp_m = {base, pred[1 + p + lead_k]};  // beside smp
        auto simulate = [&](double sv) {
            smp_m.push_back(study::predict(model, conds, {{"refine " + e.name, {{e.name, sv}}, {}, fit_at}}, progress)[0]);
            return standardised(data, conds, fit, u, &smp_m.back(), base);
        };
        // Measurement effects cost no simulation, so they may take more steps.
        const int max_iter = e.kind == effects::Kind::measurement ? 12 : 5;
        const study::StrengthRefinement fin =
            study::refine_strength(r, J, smp, d0.ranked.front().strength, e.max_strength, max_iter, simulate);
        refine_runs = fin.simulations;
        refined = e.name;
        s_final = fin.strength;
        m_final = smp_m[fin.sample];  // at the fitted conditions
        cc[lead_k].signature = smp[fin.sample].D / fin.strength;
        se_local = fin.se;
    }
    const study::Diagnosis d = refined.empty() ? d0 : study::diagnose(r, J, pnames, cc, opt);

    // Predictions on a record set as a vector.
    auto values = [&](const std::vector<study::Observables>& pr, const std::vector<std::size_t>& idx) {
        Eigen::VectorXd v(static_cast<Eigen::Index>(idx.size()));
        for (std::size_t i = 0; i < idx.size(); ++i) {
            const auto& m = data.records[idx[i]];
            v[static_cast<Eigen::Index>(i)] = pr[study::condition_index(conds, m)].at(m.observable);
        }
        return v;
    };
    auto uvec = [&](const std::vector<std::size_t>& idx) {
        Eigen::VectorXd v(static_cast<Eigen::Index>(idx.size()));
        for (std::size_t i = 0; i < idx.size(); ++i) v[static_cast<Eigen::Index>(i)] = u[idx[i]];
        return v;
    };
    const Eigen::VectorXd uf = uvec(fit), uh = uvec(hold);
    // The prediction change of a linear recalibration delta, in SI units.
    auto shift = [&](const Eigen::MatrixXd& Jm, const Eigen::VectorXd& delta, const Eigen::VectorXd& uu) {
        Eigen::VectorXd v = Eigen::VectorXd::Zero(uu.size());
        if (Jm.cols() && Jm.rows()) v = (Jm * delta).cwiseProduct(uu);
        return v;
    };
    // Baseline, recalibrated (linearised).
    const Eigen::VectorXd delta0 = d.recalibration;
    const Eigen::VectorXd m0f = values(base, fit), m0h = values(base, hold);
    const Eigen::VectorXd zf0 = p ? Eigen::VectorXd(r - J * delta0) : r;
    const Eigen::VectorXd rh = standardised(data, conds, hold, u, nullptr, base);
    const Eigen::VectorXd zh0 = p ? Eigen::VectorXd(rh - Jh * delta0) : rh;
    const ErrorPair fit_before = errors(zf0, static_cast<double>(d.rank), data, fit, Eigen::VectorXd(m0f + shift(J, delta0, uf)));
    const ErrorPair hold_before = errors(zh0, 0, data, hold, Eigen::VectorXd(m0h + shift(Jh, delta0, uh)));

    // Confirmation of an explanation: the selected effects switched on at
    // their strengths (the refined one as simulated), parameters recalibrated
    // (linearised), errors on the fitted and the held-out records.
    io::Json conf = io::Json::object();
    bool confirmed = false;
    ErrorPair fit_after, hold_after;
    std::map<std::string, double> final_s, final_lo, final_hi;
    double ebic_delta = 0;
    if (confirm && d.verdict == study::Verdict::explained) {
        std::map<std::string, double> on;
        for (std::size_t j = 0; j < d.selected.size(); ++j) {
            const std::string& k = d.selected[j];
            const effects::Effect& e = effects::find(k);
            const study::CandidateResult* c = nullptr;
            for (const auto& x : d.ranked)
                if (x.name == k) c = &x;
            if (k == refined && d.selected.size() == 1) {
                final_s[k] = s_final;
                final_lo[k] = std::max(0.0, s_final - 1.96 * se_local);
                final_hi[k] = std::min(e.max_strength, s_final + 1.96 * se_local);
            } else {
                final_s[k] = std::clamp(d.selected_strength[static_cast<Eigen::Index>(j)], 0.0, e.max_strength);
                final_lo[k] = c ? c->lo : final_s[k];
                final_hi[k] = c ? c->hi : final_s[k];
            }
            on[k] = final_s[k];
        }
        std::vector<study::Observables> m1;
        if (d.selected.size() == 1 && d.selected[0] == refined) {
            // The refined sample as simulated, and now at the held-out
            // conditions too (the same runs as a refinement there).
            m1 = m_final;
            std::vector<bool> missing(conds.size());
            for (std::size_t c = 0; c < conds.size(); ++c) missing[c] = m1[c].empty();
            if (std::find(missing.begin(), missing.end(), true) != missing.end()) {
                const auto held =
                    study::predict(model, conds, {{"refine " + refined, {{refined, s_final}}, {}, missing}}, progress)[0];
                for (std::size_t c = 0; c < conds.size(); ++c)
                    if (missing[c]) m1[c] = held[c];
            }
        } else {
            m1 = study::predict(model, conds, {{"confirm", on, {}, {}}}, progress)[0];
        }
        const Eigen::VectorXd r1 = standardised(data, conds, fit, u, nullptr, m1);
        const Eigen::VectorXd delta1 = p ? Eigen::VectorXd(J.colPivHouseholderQr().solve(r1)) : Eigen::VectorXd();
        const Eigen::VectorXd z1 = p ? Eigen::VectorXd(r1 - J * delta1) : r1;
        const Eigen::VectorXd r1h = standardised(data, conds, hold, u, nullptr, m1);
        const Eigen::VectorXd z1h = p ? Eigen::VectorXd(r1h - Jh * delta1) : r1h;
        const Eigen::VectorXd m1f = values(m1, fit), m1h = values(m1, hold);
        fit_after = errors(z1, static_cast<double>(d.rank + final_s.size()), data, fit, Eigen::VectorXd(m1f + shift(J, delta1, uf)));
        hold_after = errors(z1h, 0, data, hold, Eigen::VectorXd(m1h + shift(Jh, delta1, uh)));
        const double n = static_cast<double>(fit.size()), K = static_cast<double>(cands.size()), t = static_cast<double>(final_s.size());
        const double lc = std::lgamma(K + 1) - std::lgamma(t + 1) - std::lgamma(K - t + 1);
        ebic_delta = fit_after.chi2 - fit_before.chi2 + t * std::log(n) + 2 * lc;
        confirmed = true;
        conf["strength"] = io::Json::object();
        for (const auto& [k, v] : final_s) {
            io::Json x = io::Json::object();
            x["value"] = v;
            x["lo95"] = final_lo[k];
            x["hi95"] = final_hi[k];
            conf["strength"][k] = x;
        }
        io::Json rc = io::Json::object();
        for (std::size_t j = 0; j < p; ++j) rc[pnames[j]] = 1 + delta1[static_cast<Eigen::Index>(j)];
        conf["parameter_factors"] = rc;
        conf["delta_ebic"] = ebic_delta;
        conf["refinement_runs"] = refine_runs;
    }

    // ---- outputs -----------------------------------------------------------
    fs::create_directories(out);
    const auto& leader = d.ranked.empty() ? study::CandidateResult{} : d.ranked.front();
    std::ostringstream sentence;
    const std::string unit_of_leader = leader.name.empty() ? "" : effects::find(leader.name).strength_unit;
    switch (d.verdict) {
    case study::Verdict::no_misfit:
        sentence << "The model agrees with the measurements within their scatter (chi2/dof " << num(d.chi2_baseline / d.n, 3)
                 << ", lack-of-fit p = " << num(d.p_baseline, 3) << "): there is nothing to explain, and no effect is claimed.";
        break;
    case study::Verdict::absorbed:
        sentence << "Recalibrating the model's own parameters removes the misfit (lack-of-fit p from " << num(d.p_baseline, 3)
                 << " to " << num(d.p_recalibrated, 3) << "); no missing effect is needed.";
        break;
    case study::Verdict::confounded: {
        sentence << "Recalibrating the model's own parameters removes the misfit (lack-of-fit p from " << num(d.p_baseline, 3)
                 << " to " << num(d.p_recalibrated, 3) << "), so the data cannot tell a missing effect from a parameter: ";
        for (std::size_t i = 0; i < d.confounded.size(); ++i) {
            const auto t = d.confounded[i].find('~');
            sentence << (i ? "; " : "") << d.confounded[i].substr(0, t) << " is confounded with parameter "
                     << d.confounded[i].substr(t + 1);
        }
        sentence << ".";
        break;
    }
    case study::Verdict::explained: {
        sentence << "The residuals are best explained by ";
        std::size_t i = 0;
        for (const auto& k : d.selected) {
            const double v = confirmed ? final_s[k] : d.selected_strength[static_cast<Eigen::Index>(i)];
            const double lo = confirmed ? final_lo[k] : leader.lo, hi = confirmed ? final_hi[k] : leader.hi;
            sentence << (i++ ? " and " : "") << k << " (strength " << num(v, 3) << ", 95 % interval " << num(lo, 3) << " to "
                     << num(hi, 3) << ", " << effects::find(k).strength_unit << ")";
        }
        if (confirmed)
            sentence << "; switching it on lowers the error from " << num(100 * fit_before.rel, 3) << " % to "
                     << num(100 * fit_after.rel, 3) << " % (chi2/dof " << num(fit_before.chi2 / fit_before.dof, 3) << " to "
                     << num(fit_after.chi2 / fit_after.dof, 3) << ")"
                     << (hold.empty() ? "" : ", and on the held-out conditions from " + num(100 * hold_before.rel, 3) +
                                                 " % to " + num(100 * hold_after.rel, 3) + " % (RMS z " +
                                                 num(hold_before.rms_z, 3) + " to " + num(hold_after.rms_z, 3) + ")");
        sentence << ".";
        break;
    }
    case study::Verdict::unexplained:
        sentence << "No candidate explains the residuals: the misfit survives recalibration (lack-of-fit p = "
                 << num(d.p_recalibrated, 3) << ")";
        if (!leader.name.empty() && leader.inclusion > 0)
            sentence << ", and the best candidate, " << leader.name << " (inclusion " << num(leader.inclusion, 2)
                     << "), leaves chi2/dof " << num(leader.chi2 / std::max(1.0, d.n - d.rank - 1.0), 3)
                     << " (p = " << num(leader.p, 3) << ")";
        sentence << ". The missing physics is not in the library.";
        break;
    }

    // Ranked CSV and JSON.
    std::ostringstream csv;
    csv << "rank,effect,kind,inclusion,strength,lo95,hi95,unit,identifiability,closest_parameter,cosine,chi2,p,delta_ebic,"
           "reach_sigma\n";
    io::Json jr = io::Json::array();
    for (std::size_t i = 0; i < d.ranked.size(); ++i) {
        const auto& c = d.ranked[i];
        const auto& e = effects::find(c.name);
        csv << i + 1 << ',' << c.name << ',' << effects::to_string(e.kind) << ',' << num(c.inclusion, 4) << ','
            << num(c.strength, 6) << ',' << num(c.lo, 6) << ',' << num(c.hi, 6) << ",\"" << e.strength_unit << "\","
            << num(c.identifiability, 4) << ',' << c.closest_parameter << ',' << num(c.closest_cosine, 4) << ','
            << num(c.chi2, 6) << ',' << num(c.p, 4) << ',' << num(c.delta_bic, 5) << ',' << num(c.reach, 4) << '\n';
        io::Json x = io::Json::object();
        x["effect"] = c.name;
        x["kind"] = effects::to_string(e.kind);
        x["inclusion"] = c.inclusion;
        x["strength"] = c.strength;
        x["lo95"] = c.lo;
        x["hi95"] = c.hi;
        x["unit"] = e.strength_unit;
        x["identifiability"] = c.identifiability;
        x["closest_parameter"] = c.closest_parameter;
        x["closest_cosine"] = c.closest_cosine;
        x["chi2"] = c.chi2;
        x["p"] = c.p;
        x["delta_ebic"] = c.delta_bic;
        x["reach_sigma"] = c.reach;
        jr.push_back(x);
    }
    io::write_file_atomic(out / "ranked.csv", csv.str());
    io::Json j = io::Json::object();
    j["model"] = fs::absolute(files[0]).string();
    j["data"] = fs::absolute(files[1]).string();
    j["records_fit"] = static_cast<long long>(fit.size());
    j["records_held_out"] = static_cast<long long>(hold.size());
    j["verdict"] = study::to_string(d.verdict);
    j["sentence"] = sentence.str();
    j["chi2_baseline"] = d.chi2_baseline;
    j["lack_of_fit_p_baseline"] = d.p_baseline;
    j["chi2_recalibrated"] = d.chi2_recalibrated;
    j["dof_recalibrated"] = d.dof_recalibrated;
    j["lack_of_fit_p_recalibrated"] = d.p_recalibrated;
    io::Json sel = io::Json::array();
    for (const auto& s : d.selected) sel.push_back(s);
    j["selected"] = sel;
    j["lack_of_fit_p_selected"] = d.p_selected;
    io::Json cf = io::Json::array();
    for (const auto& s : d.confounded) cf.push_back(s);
    j["confounded"] = cf;
    j["ranked"] = jr;
    auto ej = [](const ErrorPair& e) {
        io::Json x = io::Json::object();
        x["chi2"] = e.chi2;
        x["dof"] = e.dof;
        x["p"] = e.p;
        x["rms_z"] = e.rms_z;
        x["mean_relative_error"] = e.rel;
        return x;
    };
    // Without held-out records their errors are null (not a chi2 of 0 on
    // the floor of 1 degree of freedom).
    auto ej_hold = [&](const ErrorPair& e) { return hold.empty() ? io::Json(nullptr) : ej(e); };
    j["fit_before"] = ej(fit_before);
    j["held_out_before"] = ej_hold(hold_before);
    if (confirmed) {
        j["fit_after"] = ej(fit_after);
        j["held_out_after"] = ej_hold(hold_after);
        j["confirmation"] = conf;
    }
    io::write_json(out / "diagnosis.json", j);

    // Residual plots with the winning signature.
    std::set<std::string> obs;
    for (std::size_t i : fit) obs.insert(data.records[i].observable);
    const Eigen::VectorXd rp = p ? Eigen::VectorXd(r - J * delta0) : r;
    std::vector<std::string> figs, caps;
    const study::Candidate* win = nullptr;
    for (const auto& c : cc)
        if (!d.ranked.empty() && c.name == d.ranked.front().name) win = &c;
    Eigen::VectorXd wsig;
    if (win) {
        // The winner's signature after recalibration, at its fitted strength.
        Eigen::MatrixXd A(J.rows(), J.cols() + 1);
        A.leftCols(J.cols()) = J;
        A.col(J.cols()) = win->signature;
        const Eigen::VectorXd sol = A.colPivHouseholderQr().solve(r);
        wsig = sol[J.cols()] * win->signature + (p ? Eigen::VectorXd(J * (sol.head(J.cols()) - delta0)) : Eigen::VectorXd::Zero(r.size()));
    }
    for (const auto& o : obs) {
        plot::Figure f;
        f.title = o + ": recalibrated residuals";
        f.x_axis.label = "record (by condition)";
        f.y_axis.label = "z = (measured - model)/u";
        plot::Series res, sig;
        res.label = "residuals";
        res.style = plot::Style::markers;
        sig.label = win ? "signature of " + win->name : "";
        sig.style = plot::Style::line_markers;
        sig.dashed = true;
        std::string xl;
        int x = 0;
        for (std::size_t i = 0; i < fit.size(); ++i) {
            if (data.records[fit[i]].observable != o) continue;
            res.x.push_back(x);
            res.y.push_back(rp[static_cast<Eigen::Index>(i)]);
            if (win) {
                sig.x.push_back(x);
                sig.y.push_back(wsig[static_cast<Eigen::Index>(i)]);
            }
            ++x;
        }
        f.series.push_back(res);
        if (win) f.series.push_back(sig);
        f.ref_lines.push_back(plot::RefLine::horizontal(2, "|z| = 2"));
        f.ref_lines.push_back(plot::RefLine::horizontal(-2));
        const std::string name = "residuals_" + o + ".svg";
        plot::write_svg(out / name, f);
        figs.push_back(name);
        caps.push_back(o);
    }

    io::HtmlReport rep("Diagnosis: which physical effect is missing?");
    rep.paragraph(sentence.str(), d.verdict == study::Verdict::explained ? "ok"
                                  : d.verdict == study::Verdict::unexplained ? "fail"
                                                                             : "note");
    rep.paragraph("Model: " + fs::absolute(files[0]).string() + "; data: " + fs::absolute(files[1]).string() + " (" +
                  std::to_string(fit.size()) + " records fitted, " + std::to_string(hold.size()) + " held out).");
    rep.heading("Lack of fit");
    rep.table({"model", "chi2", "dof", "p"},
              {{"as given", num(d.chi2_baseline, 5), num(static_cast<double>(d.n), 3), {num(d.p_baseline, 3), d.p_baseline < opt.alpha ? "fail" : "ok"}},
               {"parameters recalibrated", num(d.chi2_recalibrated, 5), num(d.dof_recalibrated, 3),
                {num(d.p_recalibrated, 3), d.p_recalibrated < opt.alpha ? "fail" : "ok"}}},
              "p < " + num(opt.alpha, 2) + ": the residuals exceed the measurement scatter");
    rep.heading("Candidates, ranked");
    std::vector<std::vector<io::HtmlCell>> rows;
    for (const auto& c : d.ranked) {
        const bool conf_c = c.identifiability < opt.identifiability_min;
        rows.push_back({c.name, {num(c.inclusion, 3), c.inclusion >= 0.8 ? "ok" : ""}, num(c.strength, 4),
                        num(c.lo, 3) + " to " + num(c.hi, 3), effects::find(c.name).strength_unit,
                        {num(c.identifiability, 3) + (conf_c ? " (confounded with " + c.closest_parameter + ")" : ""),
                         conf_c ? "note" : ""},
                        num(c.delta_bic, 4), num(c.chi2, 5) + " (p " + num(c.p, 2) + ")", num(c.reach, 3)});
    }
    rep.table({"effect", "inclusion probability", "fitted strength", "95 % interval", "unit", "identifiability",
               "delta EBIC", "chi2 with it", "reach (sigma)"},
              rows,
              "Inclusion: the fraction of half-sample resamples whose selection holds the effect. Identifiability: the "
              "share of its signature that recalibrating the parameters cannot absorb. Reach: the largest misfit it "
              "can explain inside its strength range.");
    if (confirmed) {
        rep.heading("Confirmation: switched on, recalibrated, compared");
        std::vector<std::vector<io::HtmlCell>> cr = {
            {"fitted records, before", num(100 * fit_before.rel, 3) + " %", num(fit_before.rms_z, 3), num(fit_before.p, 3)},
            {"fitted records, after", num(100 * fit_after.rel, 3) + " %", num(fit_after.rms_z, 3), {num(fit_after.p, 3), fit_after.p >= opt.alpha ? "ok" : "fail"}}};
        if (!hold.empty()) {
            cr.push_back({"held-out records, before", num(100 * hold_before.rel, 3) + " %", num(hold_before.rms_z, 3), num(hold_before.p, 3)});
            cr.push_back({"held-out records, after", num(100 * hold_after.rel, 3) + " %", num(hold_after.rms_z, 3),
                          {num(hold_after.p, 3), hold_after.p >= opt.alpha ? "ok" : "fail"}});
        }
        rep.table({"records", "mean relative error", "RMS z", "lack-of-fit p"}, cr,
                  "delta EBIC of the confirmed model against the recalibrated baseline: " + num(ebic_delta, 4));
    }
    rep.heading("Residuals and the winning signature");
    rep.figures(figs, caps);
    rep.link("diagnosis.json", "diagnosis.json");
    rep.link("ranked.csv", "ranked.csv");
    rep.write(out / "report.html");

    std::cout << "clamdem diagnose: " << study::to_string(d.verdict) << ": " << sentence.str() << "\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(d.ranked.size(), 5); ++i)
        std::cout << "  " << i + 1 << ". " << d.ranked[i].name << ": inclusion " << num(d.ranked[i].inclusion, 3)
                  << ", strength " << num(d.ranked[i].strength, 4) << " [" << num(d.ranked[i].lo, 3) << ", "
                  << num(d.ranked[i].hi, 3) << "], identifiability " << num(d.ranked[i].identifiability, 3) << "\n";
    std::cout << "clamdem diagnose: report " << (out / "report.html").string() << "\n";
    return 0;
}

}  // namespace clamdem
