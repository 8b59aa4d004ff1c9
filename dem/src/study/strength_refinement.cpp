// Strength refinement on the simulated response (see strength_refinement.hpp).
#include "dem/study/strength_refinement.hpp"

#include "dem/core/types.hpp"

#include <algorithm>
#include <cmath>

namespace dem::study {

StrengthRefinement refine_strength(const Eigen::VectorXd& r, const Eigen::MatrixXd& J,
                                   std::vector<StrengthSample>& smp, double s_start, double s_max, int max_iter,
                                   const std::function<Eigen::VectorXd(double)>& simulate)
{
    if (smp.size() < 2) throw InputError("refine_strength: needs the samples at 0 and at one more strength");
    const Eigen::MatrixXd Qj = J.cols() ? Eigen::MatrixXd(Eigen::HouseholderQR<Eigen::MatrixXd>(J).householderQ() *
                                                          Eigen::MatrixXd::Identity(J.rows(), J.cols()))
                                        : Eigen::MatrixXd(J.rows(), 0);
    auto perp = [&](const Eigen::VectorXd& v) { return Qj.cols() ? Eigen::VectorXd(v - Qj * (Qj.transpose() * v)) : v; };
    const Eigen::VectorXd rp0 = perp(r);
    // Lagrange interpolation through the 3 samples nearest sv, and its slope.
    auto model_at = [&](double sv, Eigen::VectorXd* slope) {
        std::vector<const StrengthSample*> near;
        for (const auto& q : smp) near.push_back(&q);
        std::sort(near.begin(), near.end(),
                  [&](const StrengthSample* x, const StrengthSample* y) { return std::abs(x->s - sv) < std::abs(y->s - sv); });
        if (near.size() > 3) near.resize(3);
        Eigen::VectorXd v = Eigen::VectorXd::Zero(r.size()), dv = Eigen::VectorXd::Zero(r.size());
        for (std::size_t a = 0; a < near.size(); ++a) {
            double L = 1, dL = 0;
            for (std::size_t b = 0; b < near.size(); ++b) {
                if (b == a) continue;
                const double den = near[a]->s - near[b]->s;
                double prod = 1 / den;
                for (std::size_t c2 = 0; c2 < near.size(); ++c2)
                    if (c2 != a && c2 != b) prod *= (sv - near[c2]->s) / (near[a]->s - near[c2]->s);
                dL += prod;
                L *= (sv - near[b]->s) / den;
            }
            v += L * near[a]->D;
            dv += dL * near[a]->D;
        }
        if (slope) *slope = dv;
        return v;
    };
    auto chi2_at = [&](double sv) { return (rp0 - perp(model_at(sv, nullptr))).squaredNorm(); };
    auto se_at = [&](double sv) {
        Eigen::VectorXd slope;
        model_at(sv, &slope);
        Eigen::MatrixXd A(J.rows(), J.cols() + 1);
        A.leftCols(J.cols()) = J;
        A.col(J.cols()) = slope;
        const Eigen::MatrixXd AtA = A.transpose() * A;
        return std::sqrt(std::max(0.0, AtA.inverse()(J.cols(), J.cols())));
    };
    StrengthRefinement out;
    auto add_sample = [&](double sv) {
        for (const auto& x : smp)
            if (std::abs(x.s - sv) <= 1e-9 * std::max(1.0, sv)) return;  // already simulated
        StrengthSample q;
        q.s = sv;
        q.D = simulate(sv);
        smp.push_back(q);
        ++out.simulations;
    };
    double s_cur = std::clamp(s_start, 1e-6 * s_max, s_max);
    for (int it = 0; it < max_iter; ++it) {
        add_sample(s_cur);
        double hi_s = 0;
        for (const auto& x : smp) hi_s = std::max(hi_s, x.s);
        hi_s = std::min(s_max, 4 * hi_s);
        double best = s_cur, bestc = chi2_at(s_cur);
        for (int i = 1; i <= 400; ++i) {
            const double sv = hi_s * i / 400.0, c2 = chi2_at(sv);
            if (c2 < bestc) {
                bestc = c2;
                best = sv;
            }
        }
        double lo = std::max(0.0, best - hi_s / 400), up = std::min(hi_s, best + hi_s / 400);
        for (int i = 0; i < 60; ++i) {
            const double a1 = up - 0.618 * (up - lo), a2 = lo + 0.618 * (up - lo);
            if (chi2_at(a1) < chi2_at(a2)) up = a2;
            else lo = a1;
        }
        const double s_new = 0.5 * (lo + up);
        const double tol = std::max(1e-3 * s_new, 0.25 * se_at(s_new));
        const bool done = std::abs(s_new - s_cur) <= tol;
        s_cur = s_new;
        if (done) break;
    }
    // The result must be a simulated sample.
    const double tol = std::max(1e-3 * s_cur, 0.25 * se_at(s_cur));
    std::size_t fin = smp.size();
    for (std::size_t j = 0; j < smp.size(); ++j)
        if (smp[j].s > 0 && std::abs(smp[j].s - s_cur) <= tol &&
            (fin == smp.size() || std::abs(smp[j].s - s_cur) < std::abs(smp[fin].s - s_cur)))
            fin = j;
    if (fin == smp.size()) {
        add_sample(s_cur);
        fin = smp.size() - 1;
    }
    out.sample = fin;
    out.strength = smp[fin].s;
    out.se = se_at(out.strength);
    return out;
}

}  // namespace dem::study
