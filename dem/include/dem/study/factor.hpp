#pragma once
/// \file factor.hpp
/// A design factor and its coding between actual and coded units.
///
///   linear:  c = (a - m) / h,                m = (high + low)/2, h = (high - low)/2
///   log:     c = (log10 a - m) / h,          m, h from log10 low and log10 high
/// so that low -> -1 and high -> +1 in both. Linear is the default and is
/// what the paper (and Design-Expert) use: Table 5's steps are equal in
/// actual units. Log coding suits parameters that span decades (stiffnesses
/// 1e11..9e12 N/m^3); with it, the "actual units" polynomial of a response
/// surface is in log10 of the actual values.

#include <string>
#include <vector>

namespace dem::study {

enum class Coding { linear, log };

const char* to_string(Coding c);

struct Factor {
    std::string name;    ///< short name used in tables: X1, X3 ...
    std::string key;     ///< model key path (study files), e.g. bonds.shell-shell.normal_strength
    double low = -1;     ///< actual value at coded -1 (SI)
    double high = 1;     ///< actual value at coded +1 (SI)
    Coding coding = Coding::linear;
    std::string unit;    ///< for tables, e.g. N/m^3

    double to_coded(double actual) const;
    double to_actual(double coded) const;
    /// Throws std::invalid_argument unless low < high (and low > 0 for log).
    void check() const;
};

/// Coded rows -> actual rows (or back), factor j in column j.
std::vector<std::vector<double>> to_actual(const std::vector<Factor>& f, const std::vector<std::vector<double>>& coded);
std::vector<std::vector<double>> to_coded(const std::vector<Factor>& f, const std::vector<std::vector<double>>& actual);

}  // namespace dem::study
