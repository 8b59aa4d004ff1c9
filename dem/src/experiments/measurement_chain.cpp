// The force gauge's measurement chain (equations in measurement_chain.hpp).
#include "dem/experiments/measurement_chain.hpp"

#include "dem/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dem::experiments {

void check_chain(const MeasurementChain& c, const char* where)
{
    auto bad = [&](const char* key, double v, const char* range) {
        std::ostringstream m;
        m << where << ": " << key << " = " << v << " is outside the accepted range " << range;
        throw InputError(m.str());
    };
    const auto& L = c.load_cell;
    const auto& G = c.gauge;
    if (L.enabled && !(L.natural_frequency > 0 && L.natural_frequency <= 1e7)) bad("load_cell.natural_frequency", L.natural_frequency, "(0, 1e7] Hz");
    if (L.enabled && !(L.damping_ratio > 0 && L.damping_ratio <= 2)) bad("load_cell.damping_ratio", L.damping_ratio, "(0, 2]");
    if (G.filter_order < 0 || G.filter_order > 8) bad("gauge.filter_order", G.filter_order, "0 to 8");
    if (G.filter_order > 0 && !(G.cutoff > 0 && G.cutoff <= 1e7)) bad("gauge.cutoff", G.cutoff, "(0, 1e7] Hz");
    if (!(G.sample_rate > 0 && G.sample_rate <= 1e8)) bad("gauge.sample_rate", G.sample_rate, "(0, 1e8] Hz");
    if (!(G.phase >= 0 && G.phase < 1)) bad("gauge.phase", G.phase, "[0, 1)");
    if (G.averaging < 1 || G.averaging > 100000) bad("gauge.averaging", G.averaging, "1 to 100000");
}

std::vector<double> butterworth_lowpass(const std::vector<double>& x, double dt, int order, double cutoff)
{
    if (order <= 0) return x;
    if (!(cutoff * dt < 0.5)) throw InputError("gauge filter: the cutoff must be below the Nyquist frequency of the force history");
    // Pre-warped analog cutoff, then per section the bilinear transform of
    // H(s) = w^2 / (s^2 + 2 sin(theta_k) w s + w^2), theta_k = pi (2k+1) / (2N),
    // and for odd N a first-order H(s) = w / (s + w).
    const double K = std::tan(pi * cutoff * dt);  // = w T / 2 after pre-warping
    std::vector<double> y = x;
    for (int k = 0; k < order / 2; ++k) {
        const double q = 2.0 * std::sin(pi * (2.0 * k + 1.0) / (2.0 * order));
        const double norm = 1.0 / (1.0 + q * K + K * K);
        const double b0 = K * K * norm, b1 = 2 * b0, b2 = b0;
        const double a1 = 2.0 * (K * K - 1.0) * norm, a2 = (1.0 - q * K + K * K) * norm;
        double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
        for (double& v : y) {
            const double out = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
            x2 = x1, x1 = v, y2 = y1, y1 = out;
            v = out;
        }
    }
    if (order % 2) {
        const double b0 = K / (1 + K), a1 = (K - 1) / (1 + K);
        double x1 = 0, y1 = 0;
        for (double& v : y) {
            const double out = b0 * (v + x1) - a1 * y1;
            x1 = v, y1 = out;
            v = out;
        }
    }
    return y;
}

MeasuredForce apply_chain(const MeasurementChain& c, double t0, double dt, const std::vector<double>& force)
{
    check_chain(c, "measurement");
    if (!(dt > 0)) throw InputError("measurement: the force history needs a positive time step");
    MeasuredForce out;
    // Settling tail: 10 time constants of the slowest stage.
    double tau = 0;
    if (c.load_cell.enabled) tau = std::max(tau, 1.0 / (c.load_cell.damping_ratio * 2 * pi * c.load_cell.natural_frequency));
    if (c.gauge.filter_order > 0) tau = std::max(tau, c.gauge.filter_order / (2 * pi * c.gauge.cutoff));
    tau = std::max(tau, 2.0 * c.gauge.averaging / c.gauge.sample_rate);
    const auto n = force.size() + static_cast<std::size_t>(std::ceil(10 * tau / dt));
    out.raw.assign(n, 0.0);
    std::copy(force.begin(), force.end(), out.raw.begin());
    out.t.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.t[i] = t0 + dt * static_cast<double>(i);
    // 1. Load cell: RK4 with F linear between samples.
    out.cell = out.raw;
    if (c.load_cell.enabled) {
        const double w = 2 * pi * c.load_cell.natural_frequency, z = c.load_cell.damping_ratio;
        // State (u, v) with u = w^2 x (so F_c = m u), forcing F/m -> F: u'' + 2 z w u' + w^2 u = w^2 F.
        double u = 0, v = 0;
        out.cell[0] = 0;
        auto acc = [&](double uu, double vv, double F) { return w * w * (F - uu) - 2 * z * w * vv; };
        for (std::size_t i = 1; i < n; ++i) {
            const double F0 = out.raw[i - 1], F1 = out.raw[i], Fm = 0.5 * (F0 + F1);
            const double k1u = v, k1v = acc(u, v, F0);
            const double k2u = v + 0.5 * dt * k1v, k2v = acc(u + 0.5 * dt * k1u, v + 0.5 * dt * k1v, Fm);
            const double k3u = v + 0.5 * dt * k2v, k3v = acc(u + 0.5 * dt * k2u, v + 0.5 * dt * k2v, Fm);
            const double k4u = v + dt * k3v, k4v = acc(u + dt * k3u, v + dt * k3v, F1);
            u += dt / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
            v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
            out.cell[i] = u;
        }
    }
    // 2. Gauge filter.
    out.filtered = butterworth_lowpass(out.cell, dt, c.gauge.filter_order, c.gauge.cutoff);
    // 3. Sampling (linear interpolation between grid points), block averaging, peak hold.
    const double ts = 1.0 / c.gauge.sample_rate;
    const double tend = out.t.back();
    double acc_sum = 0;
    int acc_n = 0;
    for (double t = t0 + c.gauge.phase * ts; t <= tend; t += ts) {
        const double s = (t - t0) / dt;
        const auto i = std::min(static_cast<std::size_t>(s), n - 2);
        const double f = s - static_cast<double>(i);
        acc_sum += (1 - f) * out.filtered[i] + f * out.filtered[i + 1];
        if (++acc_n == c.gauge.averaging) {
            out.sample_t.push_back(t);
            out.sample_value.push_back(acc_sum / acc_n);
            acc_sum = 0;
            acc_n = 0;
        }
    }
    for (double v : out.raw) out.peak_raw = std::max(out.peak_raw, v);
    for (std::size_t k = 0; k < out.sample_value.size(); ++k)
        if (out.sample_value[k] > out.peak_measured) {
            out.peak_measured = out.sample_value[k];
            out.peak_measured_time = out.sample_t[k];
        }
    return out;
}

}  // namespace dem::experiments
