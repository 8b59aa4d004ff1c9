#pragma once
/// \file measurement_chain.hpp
/// What a force gauge reports for a plate-contact force history F(t).
///
/// A drop-test gauge never sees the contact force itself (see the reference
/// README: the paper's 4.67 N is the 0.1 N s impact impulse spread over
/// tens of milliseconds, while the contact lasts well under a millisecond).
/// The chain modelled here has three stages:
///  1. Plate on load cell: a mass-spring-damper driven by F,
///       x'' + 2 zeta w_n x' + w_n^2 x = F / m_p,
///     whose output is the force in the cell, F_c = m_p w_n^2 x (the strain
///     the cell measures). Its static gain is 1: F_c = F for a slow load.
///     Parameters: natural frequency f_n = w_n / 2 pi (Hz) and damping ratio
///     zeta; only the product m_p w_n^2 (the cell stiffness) enters F_c, so
///     m_p is not needed. Integrated with RK4 at the input sampling step.
///  2. Gauge filter: a Butterworth low-pass of order N (0: none) and cutoff
///     f_c, made by the bilinear transform with pre-warping from cascaded
///     second-order sections (and one first-order section for odd N).
///     Unit gain at DC, |H| = 1/sqrt(2) at f_c.
///  3. Sampling: the filtered signal is sampled at f_s (first sample at the
///     phase offset phi/f_s, phi in [0, 1)), optionally averaged over a
///     block of n consecutive samples, and the gauge's peak hold keeps the
///     largest output value.
/// The input is extended with F = 0 after its end until the chain has
/// settled (10 time constants of the slowest stage), so ringing and filter
/// delay are not cut off. Units: s, N, Hz.
#include <vector>

namespace dem::io {
class YamlNode;
}

namespace dem::experiments {

struct LoadCell {
    bool enabled = true;
    double natural_frequency = 500;  ///< Hz (plate on its load cell)
    double damping_ratio = 0.1;      ///< zeta, (0, 2]
};

struct Gauge {
    int filter_order = 2;            ///< Butterworth order, 0 (off) to 8
    double cutoff = 100;             ///< Hz
    double sample_rate = 1000;       ///< Hz
    double phase = 0;                ///< first sample at phase / sample_rate, [0, 1)
    int averaging = 1;               ///< samples per reported value
};

struct MeasurementChain {
    LoadCell load_cell;
    Gauge gauge;
};

struct MeasuredForce {
    std::vector<double> t;           ///< uniform grid of the input step, s (extended)
    std::vector<double> raw;         ///< contact force on that grid, N
    std::vector<double> cell;        ///< load-cell output, N
    std::vector<double> filtered;    ///< after the gauge filter, N
    std::vector<double> sample_t, sample_value;  ///< gauge readings, s / N
    double peak_raw = 0, peak_measured = 0;      ///< N (peak hold of the readings)
    double peak_measured_time = 0;               ///< s
};

/// Applies the chain to F sampled at a uniform step dt starting at t0.
/// Throws InputError for non-positive dt or out-of-range parameters.
MeasuredForce apply_chain(const MeasurementChain& chain, double t0, double dt, const std::vector<double>& force);

/// Butterworth low-pass applied to a uniformly sampled signal (stage 2).
std::vector<double> butterworth_lowpass(const std::vector<double>& x, double dt, int order, double cutoff);

/// Checks the parameters; the message names `where` and the key.
void check_chain(const MeasurementChain& chain, const char* where);

/// Reads the `measurement` section of a drop input (keys load_cell:
/// {enabled, natural_frequency, damping_ratio}, gauge: {filter_order, cutoff,
/// sample_rate, phase, averaging}); missing keys keep the defaults above.
MeasurementChain read_chain(const io::YamlNode& measurement);

}  // namespace dem::experiments
