// Measured against predicted (compare.hpp).
#include "dem/study/compare.hpp"

#include "dem/core/types.hpp"
#include "dem/study/diagnosis.hpp"
#include "dem/study/distributions.hpp"

#include <cmath>
#include <numeric>

namespace dem::study {

double record_uncertainty(const Measurement& m)
{
    if (m.uncertainty > 0)
        return m.uncertainty * (m.n_specimens > 1 ? std::sqrt(replicate_variance_factor(m.n_specimens)) : 1.0);
    if (m.has_range && m.n_specimens >= 2 && m.maximum > m.minimum) return uncertainty_from_range(m.maximum - m.minimum, m.n_specimens);
    if (m.count >= 0) {
        const double n = m.n_specimens, p = (m.count + 1) / (n + 2);
        return std::sqrt(p * (1 - p) / n);
    }
    throw InputError(m.where + ": " + m.observable +
                     " has no uncertainty, range or count: a comparison needs the measurement scatter");
}

CompareStats compare_stats(const MeasurementSet& set, const std::vector<Condition>& conditions,
                           const std::vector<Observables>& predicted, const std::vector<std::size_t>& use_in)
{
    std::vector<std::size_t> use = use_in;
    if (use.empty()) {
        use.resize(set.records.size());
        std::iota(use.begin(), use.end(), 0);
    }
    CompareStats s;
    std::map<std::string, std::pair<double, int>> sq;
    for (std::size_t i : use) {
        const Measurement& m = set.records.at(i);
        RecordResidual r;
        r.record = i;
        r.condition = condition_index(conditions, m);
        r.observable = m.observable;
        r.where = m.where;
        r.measured = m.value;
        const Observables& o = predicted.at(r.condition);
        const auto it = o.find(m.observable);
        if (it == o.end()) {
            std::string names;
            for (const auto& kv : o) names += " " + kv.first;
            throw InputError(m.where + ": the model does not predict '" + m.observable + "'; it predicts:" + names);
        }
        r.predicted = it->second;
        r.u = record_uncertainty(m);
        r.z = (r.measured - r.predicted) / r.u;
        r.relative_error = m.value != 0 ? std::abs(r.measured - r.predicted) / std::abs(m.value) : std::abs(r.predicted);
        r.fails = std::abs(r.z) > 2;
        s.chi2 += r.z * r.z;
        s.mean_relative_error += r.relative_error;
        s.failing += r.fails ? 1 : 0;
        auto& q = sq[r.observable];
        q.first += (r.measured - r.predicted) * (r.measured - r.predicted);
        ++q.second;
        s.rows.push_back(r);
    }
    const double n = static_cast<double>(s.rows.size());
    if (n == 0) throw InputError("compare: no records to compare");
    s.mean_relative_error /= n;
    s.dof = n;
    s.chi2_per_dof = s.chi2 / n;
    s.rms_z = std::sqrt(s.chi2 / n);
    s.p = chi2_upper_p(s.chi2, n);
    for (const auto& [k, q] : sq) s.rmse[k] = std::sqrt(q.first / q.second);
    return s;
}

}  // namespace dem::study
