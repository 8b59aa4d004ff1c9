#include "dem/study/effects.hpp"

#include "dem/study/distributions.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace dem::study {

EffectsAnalysis main_effects(const Rows& coded, const std::vector<double>& y, const std::vector<std::string>& names,
                             double alpha)
{
    const std::size_t k = names.size(), n = coded.size();
    if (n <= k + 1)
        throw std::invalid_argument("main effects: " + std::to_string(n) + " runs and " + std::to_string(k) +
                                    " factors leave no degrees of freedom for the error");
    EffectsAnalysis a;
    a.alpha = alpha;
    a.fit = fit_model(coded, y, linear_terms(k), names);
    a.df_error = a.fit.df_error;
    a.mse = a.fit.mse;
    a.t_crit = t_quantile(1 - alpha / 2, a.df_error);
    for (std::size_t j = 0; j < k; ++j) {
        const Coefficient& c = a.fit.coef[j + 1];
        Effect e;
        e.factor = names[j];
        e.coefficient = c.estimate;
        e.effect = 2 * c.estimate;
        e.se = 2 * c.se;
        e.t = c.t;
        e.p = c.p;
        e.ss = a.fit.anova[j + 1].ss;
        e.contribution_percent = 100 * e.ss / a.fit.sst;
        a.effects.push_back(e);
    }
    a.by_size.resize(k);
    std::iota(a.by_size.begin(), a.by_size.end(), 0);
    std::stable_sort(a.by_size.begin(), a.by_size.end(),
                     [&](std::size_t i, std::size_t j) { return std::abs(a.effects[i].effect) > std::abs(a.effects[j].effect); });
    for (std::size_t r = 0; r < k; ++r) a.effects[a.by_size[r]].rank = static_cast<int>(r + 1);
    return a;
}

}  // namespace dem::study
