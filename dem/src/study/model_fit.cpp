#include "dem/study/model_fit.hpp"

#include "dem/study/distributions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace dem::study {

namespace {
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

Eigen::MatrixXd model_matrix(const Rows& coded, const std::vector<Term>& terms)
{
    Eigen::MatrixXd X(coded.size(), terms.size());
    for (std::size_t i = 0; i < coded.size(); ++i)
        for (std::size_t t = 0; t < terms.size(); ++t) {
            double v = 1;
            for (std::size_t j = 0; j < terms[t].size(); ++j)
                for (int e = 0; e < terms[t][j]; ++e) v *= coded[i][j];
            X(i, t) = v;
        }
    return X;
}

double sse_of(const Eigen::MatrixXd& X, const Eigen::VectorXd& y)
{
    if (X.cols() == 0) return y.squaredNorm();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    const Eigen::VectorXd b = qr.solve(y);
    return (y - X * b).squaredNorm();
}

double pval_f(double f, double d1, double d2)
{
    return (d1 > 0 && d2 > 0 && std::isfinite(f)) ? f_upper_p(f, d1, d2) : nan_v;
}
}  // namespace

std::vector<Term> linear_terms(std::size_t k)
{
    std::vector<Term> t{Term(k, 0)};
    for (std::size_t j = 0; j < k; ++j) {
        Term a(k, 0);
        a[j] = 1;
        t.push_back(a);
    }
    return t;
}

std::vector<Term> interaction_terms(std::size_t k)
{
    auto t = linear_terms(k);
    for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = i + 1; j < k; ++j) {
            Term a(k, 0);
            a[i] = a[j] = 1;
            t.push_back(a);
        }
    return t;
}

std::vector<Term> quadratic_terms(std::size_t k)
{
    auto t = interaction_terms(k);
    for (std::size_t j = 0; j < k; ++j) {
        Term a(k, 0);
        a[j] = 2;
        t.push_back(a);
    }
    return t;
}

std::string term_name(const Term& t, const std::vector<std::string>& names)
{
    std::string s;
    for (std::size_t j = 0; j < t.size(); ++j) {
        if (t[j] == 0) continue;
        s += names.at(j);
        if (t[j] > 1) s += "^" + std::to_string(t[j]);
    }
    return s.empty() ? "Intercept" : s;
}

std::vector<std::string> aliased_terms(const Rows& coded, const std::vector<Term>& terms,
                                       const std::vector<std::string>& names)
{
    const Eigen::MatrixXd X = model_matrix(coded, terms);
    std::vector<std::string> out;
    std::vector<Eigen::Index> kept;
    for (std::size_t t = 0; t < terms.size(); ++t) {
        Eigen::MatrixXd sub(X.rows(), kept.size() + 1);
        for (std::size_t c = 0; c < kept.size(); ++c) sub.col(c) = X.col(kept[c]);
        sub.col(kept.size()) = X.col(t);
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(sub);
        qr.setThreshold(1e-10);
        if (qr.rank() == static_cast<Eigen::Index>(kept.size() + 1))
            kept.push_back(static_cast<Eigen::Index>(t));
        else
            out.push_back(term_name(terms[t], names));
    }
    return out;
}

ModelFit fit_model(const Rows& coded, const std::vector<double>& yv, const std::vector<Term>& terms,
                   const std::vector<std::string>& names)
{
    const std::size_t n = coded.size(), p = terms.size();
    if (yv.size() != n)
        throw std::invalid_argument("model fit: " + std::to_string(n) + " runs but " + std::to_string(yv.size()) + " responses");
    for (double v : yv)
        if (!std::isfinite(v)) throw std::invalid_argument("model fit: a response is missing or not finite");
    if (n < p)
        throw std::invalid_argument("model fit: " + std::to_string(n) + " runs cannot estimate " + std::to_string(p) +
                                    " terms");
    if (n > 0 && std::all_of(yv.begin(), yv.end(), [&](double v) { return v == yv[0]; }))
        throw std::invalid_argument("model fit: the response is " + std::to_string(yv[0]) +
                                    " in every run, so there is nothing to fit (is the observable the right one?)");
    const auto al = aliased_terms(coded, terms, names);
    if (!al.empty()) {
        std::string l;
        for (const auto& a : al) l += (l.empty() ? "" : ", ") + a;
        throw std::invalid_argument("model fit: the model matrix is singular; aliased term(s): " + l +
                                    " (each is a linear combination of the terms before it for this design)");
    }
    ModelFit m;
    m.factor_names = names;
    m.terms = terms;
    m.coded = coded;
    m.n = n;
    m.p = p;
    m.y = yv;
    const Eigen::MatrixXd X = model_matrix(coded, terms);
    const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(yv.data(), static_cast<Eigen::Index>(n));
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    const Eigen::VectorXd b = qr.solve(y);
    const Eigen::VectorXd fit = X * b, e = y - fit;
    // (X'X)^-1 = P R^-1 R^-T P^T
    const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(p, p).template triangularView<Eigen::Upper>();
    const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
    const Eigen::MatrixXd P = qr.colsPermutation();
    m.xtx_inv = P * (Rinv * Rinv.transpose()) * P.transpose();

    m.mean = y.mean();
    m.sse = e.squaredNorm();
    m.sst = (y.array() - m.mean).square().sum();
    m.df_error = static_cast<double>(n - p);
    m.mse = m.df_error > 0 ? m.sse / m.df_error : nan_v;
    m.std_dev = std::sqrt(m.mse);
    m.cv_percent = 100 * m.std_dev / std::abs(m.mean);
    const double tq = m.df_error > 0 ? t_quantile(0.975, m.df_error) : nan_v;
    // VIF from the correlation form of the non-intercept columns.
    for (std::size_t t = 0; t < p; ++t) {
        Coefficient c;
        c.term = term_name(terms[t], names);
        c.estimate = b(t);
        c.se = std::sqrt(m.mse * m.xtx_inv(t, t));
        c.t = c.estimate / c.se;
        c.p = m.df_error > 0 ? t_two_sided_p(c.t, m.df_error) : nan_v;
        c.ci_low = c.estimate - tq * c.se;
        c.ci_high = c.estimate + tq * c.se;
        const bool intercept = std::all_of(terms[t].begin(), terms[t].end(), [](int q) { return q == 0; });
        if (!intercept) {
            const Eigen::VectorXd col = X.col(t).array() - X.col(t).mean();
            const double sxx = col.squaredNorm();
            c.vif = sxx > 0 ? m.xtx_inv(t, t) * sxx : nan_v;
        }
        m.coef.push_back(c);
    }
    m.fitted.assign(fit.data(), fit.data() + n);
    m.residual.assign(e.data(), e.data() + n);
    m.leverage.resize(n);
    m.studentized.resize(n);
    m.press = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::VectorXd xi = X.row(i).transpose();
        m.leverage[i] = xi.dot(m.xtx_inv * xi);
        m.studentized[i] = e(i) / std::sqrt(m.mse * (1 - m.leverage[i]));
        const double d = 1 - m.leverage[i];
        m.press += d > 1e-12 ? std::pow(e(i) / d, 2) : std::numeric_limits<double>::infinity();
    }
    m.r2 = 1 - m.sse / m.sst;
    m.adj_r2 = m.df_error > 0 ? 1 - (m.sse / m.df_error) / (m.sst / (n - 1.0)) : nan_v;
    m.pred_r2 = 1 - m.press / m.sst;
    m.adeq_precision = (fit.maxCoeff() - fit.minCoeff()) / std::sqrt(p * m.mse / n);

    // ANOVA.
    const bool has_intercept = std::any_of(terms.begin(), terms.end(), [](const Term& t) {
        return std::all_of(t.begin(), t.end(), [](int q) { return q == 0; });
    });
    const double df_model = static_cast<double>(p) - (has_intercept ? 1 : 0);
    const double ss_model = m.sst - m.sse;
    AnovaRow model{"Model", ss_model, df_model, ss_model / df_model, 0, 0};
    model.f = model.ms / m.mse;
    model.p = pval_f(model.f, df_model, m.df_error);
    m.anova.push_back(model);
    for (std::size_t t = 0; t < p; ++t) {
        if (std::all_of(terms[t].begin(), terms[t].end(), [](int q) { return q == 0; })) continue;
        Eigen::MatrixXd Xr(n, p - 1);
        for (std::size_t c = 0, k = 0; c < p; ++c)
            if (c != t) Xr.col(k++) = X.col(c);
        const double ss = sse_of(Xr, y) - m.sse;
        AnovaRow r{m.coef[t].term, ss, 1, ss, ss / m.mse, 0};
        r.p = pval_f(r.f, 1, m.df_error);
        m.anova.push_back(r);
    }
    m.anova.push_back({"Residual", m.sse, m.df_error, m.mse, nan_v, nan_v});
    // Pure error from replicated rows.
    std::map<std::vector<double>, std::vector<double>> groups;
    for (std::size_t i = 0; i < n; ++i) groups[coded[i]].push_back(yv[i]);
    for (const auto& [row, ys] : groups) {
        if (ys.size() < 2) continue;
        double mu = 0;
        for (double v : ys) mu += v;
        mu /= ys.size();
        for (double v : ys) m.ss_pure_error += (v - mu) * (v - mu);
        m.df_pure_error += ys.size() - 1.0;
    }
    if (m.df_pure_error > 0) {
        const double df_lof = m.df_error - m.df_pure_error, ss_lof = m.sse - m.ss_pure_error;
        const double ms_pe = m.ss_pure_error / m.df_pure_error;
        AnovaRow lof{"Lack of Fit", ss_lof, df_lof, df_lof > 0 ? ss_lof / df_lof : nan_v, nan_v, nan_v};
        if (df_lof > 0 && ms_pe > 0) {
            lof.f = lof.ms / ms_pe;
            lof.p = pval_f(lof.f, df_lof, m.df_pure_error);
        }
        m.anova.push_back(lof);
        m.anova.push_back({"Pure Error", m.ss_pure_error, m.df_pure_error, ms_pe, nan_v, nan_v});
    }
    m.anova.push_back({"Cor Total", m.sst, n - 1.0, nan_v, nan_v, nan_v});
    return m;
}

Eigen::VectorXd ModelFit::row(const std::vector<double>& x) const
{
    return model_matrix(Rows{x}, terms).row(0).transpose();
}

double ModelFit::predict(const std::vector<double>& x) const
{
    const Eigen::VectorXd r = row(x);
    double s = 0;
    for (std::size_t t = 0; t < p; ++t) s += r(t) * coef[t].estimate;
    return s;
}

Prediction ModelFit::predict_interval(const std::vector<double>& x, double level) const
{
    const Eigen::VectorXd r = row(x);
    Prediction o;
    o.mean = predict(x);
    const double v = r.dot(xtx_inv * r);
    o.se_mean = std::sqrt(mse * v);
    const double tq = df_error > 0 ? t_quantile(0.5 + 0.5 * level, df_error) : nan_v;
    const double spi = std::sqrt(mse * (1 + v));
    o.pi_low = o.mean - tq * spi;
    o.pi_high = o.mean + tq * spi;
    o.ci_low = o.mean - tq * o.se_mean;
    o.ci_high = o.mean + tq * o.se_mean;
    return o;
}

std::vector<double> ModelFit::actual_coefficients(const std::vector<Factor>& f) const
{
    if (f.size() != factor_names.size()) throw std::invalid_argument("actual_coefficients: factor count differs");
    // Polynomial in the actual variables u_j (a_j, or log10 a_j): map powers -> coefficient.
    std::map<Term, double> poly;
    const std::size_t k = f.size();
    for (std::size_t t = 0; t < p; ++t) {
        std::map<Term, double> prod{{Term(k, 0), coef[t].estimate}};
        for (std::size_t j = 0; j < k; ++j) {
            double lo = f[j].low, hi = f[j].high;
            if (f[j].coding == Coding::log) {
                lo = std::log10(lo);
                hi = std::log10(hi);
            }
            const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
            // x_j = u_j / half - mid / half
            for (int e = 0; e < terms[t][j]; ++e) {
                std::map<Term, double> next;
                for (const auto& [pw, c] : prod) {
                    Term up = pw;
                    up[j] += 1;
                    next[up] += c / half;
                    next[pw] += -c * mid / half;
                }
                prod.swap(next);
            }
        }
        for (const auto& [pw, c] : prod) poly[pw] += c;
    }
    std::vector<double> out;
    for (const auto& t : terms) {
        const auto it = poly.find(t);
        out.push_back(it == poly.end() ? 0.0 : it->second);
    }
    return out;
}

}  // namespace dem::study
