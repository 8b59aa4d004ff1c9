// Canonical analysis of a second-order response surface (see canonical.hpp).
#include "dem/study/canonical.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace dem::study {

CanonicalAnalysis canonical_analysis(const ModelFit& m)
{
    const std::size_t k = m.factor_names.size();
    std::map<Term, double> c;
    for (std::size_t t = 0; t < m.terms.size(); ++t) c[m.terms[t]] = m.coef[t].estimate;
    const auto coefficient = [&](const Term& t) {
        const auto it = c.find(t);
        if (it == c.end())
            throw std::invalid_argument("canonical analysis: the model has no term " + term_name(t, m.factor_names) +
                                        " (it needs the full quadratic)");
        return it->second;
    };
    const double b0 = coefficient(Term(k, 0));
    Eigen::VectorXd b(k);
    Eigen::MatrixXd B(k, k);
    for (std::size_t i = 0; i < k; ++i) {
        Term t(k, 0);
        t[i] = 1;
        b(i) = coefficient(t);
        t[i] = 2;
        B(i, i) = coefficient(t);
        for (std::size_t j = i + 1; j < k; ++j) {
            Term u(k, 0);
            u[i] = u[j] = 1;
            B(i, j) = B(j, i) = 0.5 * coefficient(u);
        }
    }
    CanonicalAnalysis a;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(B);
    for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) a.eigenvalues.push_back(eig.eigenvalues()(i));
    std::sort(a.eigenvalues.begin(), a.eigenvalues.end());
    double big = 0;
    for (double l : a.eigenvalues) big = std::max(big, std::abs(l));
    const bool ridge = std::any_of(a.eigenvalues.begin(), a.eigenvalues.end(),
                                   [&](double l) { return !(std::abs(l) > 1e-6 * big); });
    if (ridge) {
        a.nature = "ridge";
        return a;
    }
    const Eigen::VectorXd xs = -0.5 * B.ldlt().solve(b);
    a.stationary.assign(xs.data(), xs.data() + k);
    a.response = b0 + 0.5 * xs.dot(b);
    a.inside = (xs.array().abs() <= 1.0).all();
    const bool all_neg = a.eigenvalues.back() < 0, all_pos = a.eigenvalues.front() > 0;
    a.nature = all_neg ? "maximum" : all_pos ? "minimum" : "saddle point";
    return a;
}

}  // namespace dem::study
