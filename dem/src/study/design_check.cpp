#include "dem/study/design_check.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace dem::study {

namespace {
// Points compared after rounding to 1e-6 (coded values are O(1)).
std::vector<long long> key_of(const std::vector<double>& x)
{
    std::vector<long long> k;
    for (double v : x) k.push_back(std::llround(v * 1e6));
    return k;
}
std::string runs_list(const std::vector<int>& r)
{
    std::string s;
    for (std::size_t i = 0; i < r.size(); ++i)
        s += (i == 0 ? "" : (i + 1 == r.size() ? " and " : ", ")) + std::to_string(r[i]);
    return s;
}
std::vector<int> labels_or_default(const std::vector<int>& l, std::size_t n)
{
    if (!l.empty()) return l;
    std::vector<int> d(n);
    for (std::size_t i = 0; i < n; ++i) d[i] = static_cast<int>(i + 1);
    return d;
}
bool is_centre(const std::vector<double>& x)
{
    for (double v : x)
        if (std::abs(v) > 1e-9) return false;
    return true;
}
}  // namespace

std::string format_point(const std::vector<double>& x)
{
    std::string s = "(";
    for (std::size_t j = 0; j < x.size(); ++j) {
        char b[32];
        if (std::abs(x[j] - std::round(x[j])) < 1e-9)
            std::snprintf(b, sizeof b, x[j] > 0.5 ? "+%.0f" : "%.0f", x[j] + 0.0);
        else
            std::snprintf(b, sizeof b, "%+.4g", x[j]);
        s += (j ? "," : "") + std::string(b);
    }
    return s + ")";
}

bool DesignCheck::ok() const
{
    for (const auto& i : issues)
        if (i.severity == "error") return false;
    return true;
}

std::string DesignCheck::report() const
{
    if (issues.empty()) return "design check: no problems found\n";
    std::string s;
    for (const auto& i : issues) s += "design check: " + i.severity + ": " + i.message + "\n";
    return s;
}

DesignCheck check_against(const Rows& coded, const Design& expected, int centre_points, const std::vector<int>& rl,
                          const std::vector<std::string>& names)
{
    DesignCheck out;
    const auto labels = labels_or_default(rl, coded.size());
    const std::size_t k = expected.factors();
    // Levels used by the design, per factor.
    std::vector<std::set<long long>> levels(k);
    for (const auto& r : expected.coded)
        for (std::size_t j = 0; j < k; ++j) levels[j].insert(std::llround(r[j] * 1e6));
    bool level_problem = false;
    for (std::size_t i = 0; i < coded.size(); ++i) {
        if (coded[i].size() != k) {
            out.issues.push_back({"non_design_level", "error",
                                  "run " + std::to_string(labels[i]) + " has " + std::to_string(coded[i].size()) +
                                      " factor values, the design has " + std::to_string(k)});
            level_problem = true;
            continue;
        }
        for (std::size_t j = 0; j < k; ++j)
            if (!levels[j].count(std::llround(coded[i][j] * 1e6))) {
                std::ostringstream m;
                m << "run " << labels[i] << ": " << names.at(j) << " = " << coded[i][j]
                  << " (coded) is not a level of the " << expected.kind << " design";
                out.issues.push_back({"non_design_level", "error", m.str()});
                level_problem = true;
            }
    }
    if (level_problem) return out;
    // Multisets of points.
    std::map<std::vector<long long>, int> want;
    std::map<std::vector<long long>, std::vector<double>> point_of;
    std::size_t non_centre = 0;
    for (const auto& r : expected.coded) {
        if (is_centre(r)) continue;
        ++want[key_of(r)];
        point_of[key_of(r)] = r;
        ++non_centre;
    }
    const int centres = centre_points >= 0 ? centre_points : std::max(0, int(coded.size()) - int(non_centre));
    if (centres > 0) {
        want[key_of(std::vector<double>(k, 0.0))] = centres;
        point_of[key_of(std::vector<double>(k, 0.0))] = std::vector<double>(k, 0.0);
    }
    std::map<std::vector<long long>, std::vector<int>> have;
    for (std::size_t i = 0; i < coded.size(); ++i) {
        have[key_of(coded[i])].push_back(labels[i]);
        point_of.emplace(key_of(coded[i]), coded[i]);
    }
    for (const auto& [key, runs] : have) {
        const auto w = want.find(key);
        const std::string pt = format_point(point_of[key]);
        const bool centre = is_centre(point_of[key]);
        if (w == want.end()) {
            out.issues.push_back({"not_in_design", "error",
                                  "run(s) " + runs_list(runs) + ": " + pt + " is not a point of the " + expected.kind + " design"});
        } else if (static_cast<int>(runs.size()) > w->second) {
            if (centre)
                out.issues.push_back({"duplicate", "warning",
                                      std::to_string(runs.size()) + " centre points (runs " + runs_list(runs) + ") where " +
                                          std::to_string(w->second) + " were expected"});
            else
                out.issues.push_back({"duplicate", "error",
                                      "duplicated run: runs " + runs_list(runs) + " are all " + pt + ", which the design has " +
                                          std::to_string(w->second) + " time(s)"});
        }
    }
    for (const auto& [key, n] : want) {
        const auto h = have.find(key);
        const int got = h == have.end() ? 0 : static_cast<int>(h->second.size());
        if (got >= n) continue;
        const std::string pt = format_point(point_of[key]);
        if (is_centre(point_of[key]))
            out.issues.push_back({"missing", "error",
                                  "missing centre point(s): " + std::to_string(got) + " centre run(s) where " +
                                      std::to_string(n) + " are expected (" + std::to_string(coded.size()) + " runs = " +
                                      std::to_string(non_centre) + " design points + " + std::to_string(n) + " centre points)"});
        else
            out.issues.push_back({"missing", "error",
                                  "missing design point " + pt + (got ? " (only " + std::to_string(got) + " of " + std::to_string(n) + ")" : "")});
    }
    return out;
}

DesignCheck check_two_level(const Rows& coded, const std::vector<int>& rl, const std::vector<std::string>& names)
{
    DesignCheck out;
    const auto labels = labels_or_default(rl, coded.size());
    if (coded.empty()) return out;
    const std::size_t k = coded[0].size(), n = coded.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < k; ++j)
            if (std::abs(std::abs(coded[i][j]) - 1) > 1e-9) {
                std::ostringstream m;
                m << "run " << labels[i] << ": " << names.at(j) << " = " << coded[i][j]
                  << " (coded); a two-level design uses only -1 and +1";
                out.issues.push_back({"non_design_level", "error", m.str()});
            }
    if (!out.ok()) return out;
    std::map<std::vector<long long>, std::vector<int>> have;
    for (std::size_t i = 0; i < n; ++i) have[key_of(coded[i])].push_back(labels[i]);
    for (const auto& [key, runs] : have)
        if (runs.size() > 1)
            out.issues.push_back({"duplicate", "warning", "runs " + runs_list(runs) + " are the same point (replicates?)"});
    for (std::size_t j = 0; j < k; ++j) {
        double s = 0;
        for (std::size_t i = 0; i < n; ++i) s += coded[i][j];
        if (std::abs(s) > 1e-9)
            out.issues.push_back({"unbalanced", "error",
                                  names[j] + " is not balanced: " + std::to_string(int((n + s) / 2)) + " runs at +1, " +
                                      std::to_string(int((n - s) / 2)) + " at -1"});
        for (std::size_t l = j + 1; l < k; ++l) {
            double c = 0;
            for (std::size_t i = 0; i < n; ++i) c += coded[i][j] * coded[i][l];
            if (std::abs(c) > 1e-9) {
                std::ostringstream m;
                m << names[j] << " and " << names[l] << " are not orthogonal (correlation " << c / n << ")";
                out.issues.push_back({"not_orthogonal", "error", m.str()});
            }
        }
    }
    return out;
}

void check_model_rank(DesignCheck& check, const Rows& coded, const std::vector<Term>& terms,
                      const std::vector<std::string>& names)
{
    if (coded.size() < terms.size()) {
        check.issues.push_back({"singular", "error",
                                std::to_string(coded.size()) + " runs cannot estimate the " + std::to_string(terms.size()) +
                                    " model terms"});
        return;
    }
    const auto al = aliased_terms(coded, terms, names);
    if (al.empty()) return;
    std::string l;
    for (const auto& a : al) l += (l.empty() ? "" : ", ") + a;
    check.issues.push_back({"singular", "error", "the model matrix is singular: aliased term(s) " + l});
}

}  // namespace dem::study
