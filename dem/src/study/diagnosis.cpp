// Which missing effect explains the residuals (method in diagnosis.hpp).
#include "dem/study/diagnosis.hpp"

#include "dem/core/splitmix.hpp"
#include "dem/study/distributions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace dem::study {

namespace {

using Rng = SplitMix64;

// Orthonormal basis of range(J) by column-pivoted QR.
Eigen::MatrixXd range_basis(const Eigen::MatrixXd& J)
{
    if (J.cols() == 0 || J.rows() == 0) return Eigen::MatrixXd(J.rows(), 0);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
    qr.setThreshold(1e-10);
    const Eigen::Index rank = qr.rank();
    Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(J.rows(), rank);
    return Q;
}

Eigen::VectorXd project_out(const Eigen::MatrixXd& Q, const Eigen::VectorXd& v)
{
    if (Q.cols() == 0) return v;
    return v - Q * (Q.transpose() * v);
}

struct SubsetFit {
    bool admissible = false;
    double chi2 = 0;
    Eigen::VectorXd s, se;
};

SubsetFit fit_subset(const Eigen::VectorXd& r, const std::vector<Eigen::VectorXd>& Sp, const std::vector<int>& T,
                     const std::vector<Candidate>& c)
{
    SubsetFit f;
    const auto n = r.size();
    Eigen::MatrixXd A(n, static_cast<Eigen::Index>(T.size()));
    for (std::size_t j = 0; j < T.size(); ++j) A.col(static_cast<Eigen::Index>(j)) = Sp[static_cast<std::size_t>(T[j])];
    const Eigen::MatrixXd AtA = A.transpose() * A;
    Eigen::LDLT<Eigen::MatrixXd> ldlt(AtA);
    if (ldlt.info() != Eigen::Success || !(AtA.diagonal().minCoeff() > 0)) return f;
    if (T.size() > 1 && std::abs(AtA.determinant()) < 1e-12 * AtA.diagonal().prod()) return f;  // collinear
    f.s = ldlt.solve(A.transpose() * r);
    const Eigen::MatrixXd cov = AtA.inverse();
    f.se = cov.diagonal().cwiseSqrt();
    for (std::size_t j = 0; j < T.size(); ++j) {
        const Candidate& cj = c[static_cast<std::size_t>(T[j])];
        double& s = f.s[static_cast<Eigen::Index>(j)];
        if (s < cj.lower || s > cj.upper) {
            if (T.size() > 1) return f;
            s = std::clamp(s, cj.lower, cj.upper);
        }
    }
    f.admissible = true;
    f.chi2 = (r - A * f.s).squaredNorm();
    return f;
}

struct Selection {
    std::vector<int> T;
    SubsetFit fit;
};

// log of the binomial coefficient C(K, t).
double log_choose(int K, int t)
{
    return std::lgamma(K + 1.0) - std::lgamma(t + 1.0) - std::lgamma(K - t + 1.0);
}

// Selection by extended BIC; a second term only when the best single one
// leaves a misfit (lack-of-fit p < alpha).
Selection select(const Eigen::VectorXd& rp, const std::vector<Eigen::VectorXd>& Sp, const std::vector<Candidate>& c,
                 int max_terms, double rank, double alpha)
{
    const double n = static_cast<double>(rp.size()), ln = std::log(n);
    const int K = static_cast<int>(c.size());
    Selection best;
    best.fit.admissible = true;
    best.fit.chi2 = rp.squaredNorm();
    double best_bic = best.fit.chi2 + rank * ln;
    auto fits = [&](const Selection& s) {
        const double dof = n - rank - static_cast<double>(s.T.size());
        return dof >= 1 && chi2_upper_p(s.fit.chi2, dof) >= alpha;
    };
    auto consider = [&](const std::vector<int>& T, Selection& into, double& into_bic) {
        SubsetFit f = fit_subset(rp, Sp, T, c);
        if (!f.admissible) return;
        const int t = static_cast<int>(T.size());
        const double bic = f.chi2 + (rank + t) * ln + 2 * log_choose(K, t);
        if (bic < into_bic - 1e-12) {
            into_bic = bic;
            into.T = T;
            into.fit = f;
        }
    };
    for (int size = 1; size <= max_terms && (size == 1 || !fits(best)); ++size) {
        Selection grown = best;
        double grown_bic = best_bic;
        if (size == 1)
            for (int a = 0; a < K; ++a) consider({a}, grown, grown_bic);
        else
            for (int a = 0; a < K; ++a)
                for (int b = a + 1; b < K; ++b) consider({a, b}, grown, grown_bic);
        if (grown.T.size() != static_cast<std::size_t>(size)) break;  // no subset of this size beats the smaller one
        best = grown;
        best_bic = grown_bic;
    }
    return best;
}

}  // namespace

const char* to_string(Verdict v)
{
    switch (v) {
    case Verdict::no_misfit: return "no_misfit";
    case Verdict::absorbed: return "absorbed";
    case Verdict::confounded: return "confounded";
    case Verdict::explained: return "explained";
    case Verdict::unexplained: return "unexplained";
    }
    return "?";
}

Diagnosis diagnose(const Eigen::VectorXd& r, const Eigen::MatrixXd& J, const std::vector<std::string>& params,
                   const std::vector<Candidate>& cands, const DiagnosisOptions& o)
{
    const auto N = r.size();
    if (J.rows() != N || static_cast<std::size_t>(J.cols()) != params.size())
        throw std::invalid_argument("diagnose: J is " + std::to_string(J.rows()) + " x " + std::to_string(J.cols()) +
                                    " for " + std::to_string(N) + " records and " + std::to_string(params.size()) +
                                    " parameters");
    for (const auto& c : cands)
        if (c.signature.size() != N) throw std::invalid_argument("diagnose: signature of " + c.name + " has the wrong length");
    if (o.max_terms < 0 || o.max_terms > 2) throw std::invalid_argument("diagnose: max_terms must be 0, 1 or 2");
    Diagnosis d;
    d.n = static_cast<std::size_t>(N);
    const Eigen::MatrixXd Q = range_basis(J);
    d.rank = static_cast<std::size_t>(Q.cols());
    const double dn = static_cast<double>(N), rank = static_cast<double>(d.rank);
    if (dn - rank < 1) throw std::invalid_argument("diagnose: no degrees of freedom left after recalibration");
    d.chi2_baseline = r.squaredNorm();
    d.p_baseline = chi2_upper_p(d.chi2_baseline, dn);
    const Eigen::VectorXd rp = project_out(Q, r);
    d.chi2_recalibrated = rp.squaredNorm();
    d.dof_recalibrated = dn - rank;
    d.p_recalibrated = chi2_upper_p(d.chi2_recalibrated, d.dof_recalibrated);
    d.recalibration = J.cols() ? Eigen::VectorXd(J.colPivHouseholderQr().solve(r)) : Eigen::VectorXd();

    std::vector<Eigen::VectorXd> Sp;
    for (const auto& c : cands) Sp.push_back(project_out(Q, c.signature));

    // Per-candidate evidence on all records.
    std::vector<CandidateResult> res(cands.size());
    for (std::size_t k = 0; k < cands.size(); ++k) {
        CandidateResult& cr = res[k];
        const Candidate& c = cands[k];
        cr.name = c.name;
        const double sn = c.signature.norm(), spn = Sp[k].norm();
        cr.identifiability = sn > 0 ? spn / sn : 0;
        cr.reach = spn * std::max(std::abs(c.lower), std::abs(c.upper));
        for (Eigen::Index j = 0; j < J.cols(); ++j) {
            const double jn = J.col(j).norm();
            const double cs = (sn > 0 && jn > 0) ? c.signature.dot(J.col(j)) / (sn * jn) : 0;
            if (std::abs(cs) > std::abs(cr.closest_cosine) || cr.closest_parameter.empty()) {
                cr.closest_cosine = cs;
                cr.closest_parameter = params[static_cast<std::size_t>(j)];
            }
        }
        const SubsetFit f = fit_subset(rp, Sp, {static_cast<int>(k)}, cands);
        if (f.admissible) {
            cr.strength = f.s[0];
            cr.se = f.se[0];
            cr.chi2 = f.chi2;
        } else {
            cr.chi2 = d.chi2_recalibrated;
            cr.se = std::numeric_limits<double>::infinity();
        }
        cr.p = dn - rank - 1 >= 1 ? chi2_upper_p(cr.chi2, dn - rank - 1) : 0;
        cr.delta_bic = cr.chi2 - d.chi2_recalibrated + std::log(dn) + 2 * log_choose(static_cast<int>(cands.size()), 1);
        // Alone, without recalibration.
        const std::vector<Eigen::VectorXd> Sraw = {c.signature};
        std::vector<Candidate> one = {c};
        const SubsetFit fr = fit_subset(r, Sraw, {0}, one);
        cr.chi2_raw_alone = fr.admissible ? fr.chi2 : d.chi2_baseline;
        cr.p_raw_alone = dn - 1 >= 1 ? chi2_upper_p(cr.chi2_raw_alone, dn - 1) : 0;
        // A signature the data cannot constrain spans the whole admissible range.
        cr.lo = std::isfinite(cr.se) ? std::max(c.lower, cr.strength - 1.96 * cr.se) : c.lower;
        cr.hi = std::isfinite(cr.se) ? std::min(c.upper, cr.strength + 1.96 * cr.se) : c.upper;
    }

    // Selection on all records.
    const Selection full = select(rp, Sp, cands, o.max_terms, rank, o.alpha);
    for (int k : full.T) d.selected.push_back(cands[static_cast<std::size_t>(k)].name);
    d.selected_strength = full.T.empty() ? Eigen::VectorXd() : full.fit.s;
    d.chi2_selected = full.fit.chi2;
    const double dof_sel = dn - rank - static_cast<double>(full.T.size());
    d.p_selected = dof_sel >= 1 ? chi2_upper_p(d.chi2_selected, dof_sel) : 0;
    {
        // Parameters refitted together with the selected effects.
        Eigen::MatrixXd A(N, J.cols() + static_cast<Eigen::Index>(full.T.size()));
        A.leftCols(J.cols()) = J;
        for (std::size_t j = 0; j < full.T.size(); ++j)
            A.col(J.cols() + static_cast<Eigen::Index>(j)) = cands[static_cast<std::size_t>(full.T[j])].signature;
        d.recalibration_with_selected =
            A.cols() ? Eigen::VectorXd(A.colPivHouseholderQr().solve(r).head(J.cols())) : Eigen::VectorXd();
    }

    // Bagging.
    std::vector<int> hits(cands.size(), 0);
    std::vector<std::vector<double>> boot_s(cands.size());
    Rng rng{o.seed};
    for (int b = 0; b < o.bootstrap; ++b) {
        // Half-sampling without replacement (stability selection): duplicated
        // records of a with-replacement bootstrap would overstate the evidence
        // for spurious terms.
        std::vector<Eigen::Index> all(static_cast<std::size_t>(N));
        for (Eigen::Index i = 0; i < N; ++i) all[static_cast<std::size_t>(i)] = i;
        for (std::size_t i = all.size() - 1; i > 0; --i) std::swap(all[i], all[rng.next() % (i + 1)]);
        const Eigen::Index M = std::max<Eigen::Index>(static_cast<Eigen::Index>(std::ceil(o.subsample * static_cast<double>(N))),
                                                      static_cast<Eigen::Index>(J.cols()) + 3);
        std::vector<Eigen::Index> idx(all.begin(), all.begin() + std::min(M, N));
        const Eigen::Index Nb = static_cast<Eigen::Index>(idx.size());
        Eigen::VectorXd rb(Nb);
        Eigen::MatrixXd Jb(Nb, J.cols());
        for (Eigen::Index i = 0; i < Nb; ++i) {
            rb[i] = r[idx[static_cast<std::size_t>(i)]];
            Jb.row(i) = J.row(idx[static_cast<std::size_t>(i)]);
        }
        const Eigen::MatrixXd Qb = range_basis(Jb);
        const Eigen::VectorXd rbp = project_out(Qb, rb);
        std::vector<Eigen::VectorXd> Sb;
        for (const auto& c : cands) {
            Eigen::VectorXd s(Nb);
            for (Eigen::Index i = 0; i < Nb; ++i) s[i] = c.signature[idx[static_cast<std::size_t>(i)]];
            Sb.push_back(project_out(Qb, s));
        }
        const Selection sel = select(rbp, Sb, cands, o.max_terms, static_cast<double>(Qb.cols()), o.alpha);
        for (std::size_t j = 0; j < sel.T.size(); ++j) {
            const auto k = static_cast<std::size_t>(sel.T[j]);
            ++hits[k];
            boot_s[k].push_back(sel.fit.s[static_cast<Eigen::Index>(j)]);
        }
    }
    for (std::size_t k = 0; k < cands.size(); ++k) {
        res[k].inclusion = o.bootstrap > 0 ? static_cast<double>(hits[k]) / o.bootstrap : 0;
        auto& v = boot_s[k];
        if (v.size() >= 10) {
            std::sort(v.begin(), v.end());
            const auto q = [&](double p) { return v[static_cast<std::size_t>(std::floor(p * static_cast<double>(v.size() - 1)))]; };
            res[k].lo = std::min(res[k].lo, q(0.025));
            res[k].hi = std::max(res[k].hi, q(0.975));
        }
        // The selected subset's joint fit replaces the single-term one.
        for (std::size_t j = 0; j < full.T.size(); ++j)
            if (static_cast<std::size_t>(full.T[j]) == k && full.T.size() > 1) {
                res[k].strength = full.fit.s[static_cast<Eigen::Index>(j)];
                res[k].se = full.fit.se[static_cast<Eigen::Index>(j)];
            }
    }
    std::vector<std::size_t> order(cands.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (res[a].inclusion != res[b].inclusion) return res[a].inclusion > res[b].inclusion;
        return res[a].delta_bic < res[b].delta_bic;
    });
    for (std::size_t k : order) d.ranked.push_back(res[k]);

    // Verdict.
    if (d.p_baseline >= o.alpha) {
        d.verdict = Verdict::no_misfit;
    } else if (d.p_recalibrated >= o.alpha) {
        for (const auto& c : d.ranked)
            if (c.identifiability < o.identifiability_min && c.p_raw_alone >= o.alpha)
                d.confounded.push_back(c.name + "~" + c.closest_parameter);
        d.verdict = d.confounded.empty() ? Verdict::absorbed : Verdict::confounded;
    } else {
        // Claim only the robust members of the selection: those with inclusion
        // >= claim_inclusion; the claimed set must bring the residuals within
        // the scatter on its own.
        std::vector<int> robust;
        for (int k : full.T)
            if (res[static_cast<std::size_t>(k)].inclusion >= o.claim_inclusion) robust.push_back(k);
        if (!robust.empty() && robust.size() < full.T.size()) {
            const SubsetFit f = fit_subset(rp, Sp, robust, cands);
            d.selected.clear();
            for (int k : robust) d.selected.push_back(cands[static_cast<std::size_t>(k)].name);
            d.selected_strength = f.admissible ? f.s : Eigen::VectorXd();
            d.chi2_selected = f.admissible ? f.chi2 : d.chi2_recalibrated;
            const double dof = dn - rank - static_cast<double>(robust.size());
            d.p_selected = f.admissible && dof >= 1 ? chi2_upper_p(d.chi2_selected, dof) : 0;
        }
        const bool claim = !robust.empty() && d.p_selected >= o.alpha;
        d.verdict = claim ? Verdict::explained : Verdict::unexplained;
    }
    return d;
}

double uncertainty_from_range(double range, int n)
{
    // d2(n): expected range of n standard normal samples.
    static const double d2[] = {0,     0,     1.128, 1.693, 2.059, 2.326, 2.534, 2.704, 2.847, 2.970, 3.078, 3.173, 3.258,
                                3.336, 3.407, 3.472, 3.532, 3.588, 3.640, 3.689, 3.735, 3.778, 3.819, 3.858, 3.895, 3.931};
    if (n < 2) throw std::invalid_argument("uncertainty_from_range: needs n >= 2 specimens");
    const double d = n <= 25 ? d2[n] : 3.931 + 0.5 * std::log(static_cast<double>(n) / 25.0);
    return range / (d * std::sqrt(static_cast<double>(n)));
}

double replicate_variance_factor(int n)
{
    if (n <= 4) return 3.0;
    return static_cast<double>(n - 1) / static_cast<double>(n - 3);
}

}  // namespace dem::study
