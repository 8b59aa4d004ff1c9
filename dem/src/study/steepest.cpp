#include "dem/study/steepest.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dem::study {

SteepestPath steepest_path(const std::vector<std::string>& f, const std::vector<double>& b, bool ascent, double step,
                           int n_steps, const std::vector<double>& origin)
{
    if (f.size() != b.size() || origin.size() != b.size() || b.empty())
        throw std::invalid_argument("steepest path: factors, coefficients and origin must have the same non-zero size");
    if (!(step > 0) || n_steps < 1) throw std::invalid_argument("steepest path: step must be > 0 and steps >= 1");
    SteepestPath p;
    p.factors = f;
    p.coefficients = b;
    p.step = step;
    p.ascent = ascent;
    for (std::size_t j = 1; j < b.size(); ++j)
        if (std::abs(b[j]) > std::abs(b[p.base])) p.base = j;
    if (!(std::abs(b[p.base]) > 0)) throw std::invalid_argument("steepest path: all first-order coefficients are zero");
    const double s = ascent ? 1 : -1;
    for (double v : b) p.direction.push_back(s * v / std::abs(b[p.base]));
    for (int k = 0; k <= n_steps; ++k) {
        std::vector<double> x(b.size());
        for (std::size_t j = 0; j < b.size(); ++j) x[j] = origin[j] + k * step * p.direction[j];
        p.coded.push_back(x);
    }
    return p;
}

std::string SteepestPath::description() const
{
    std::ostringstream o;
    o << "steepest " << (ascent ? "ascent" : "descent") << " from (";
    const std::vector<double> start = coded.empty() ? std::vector<double>(factors.size(), 0.0) : coded.front();
    for (std::size_t j = 0; j < factors.size(); ++j) o << (j ? ", " : "") << start[j];
    o << ") in " << (coded.empty() ? 0 : coded.size() - 1) << " steps of " << step
      << " coded units along the base factor " << factors[base]
      << ", the others in proportion to their coefficients; per step:";
    for (std::size_t j = 0; j < factors.size(); ++j)
        o << (j ? "," : "") << " " << factors[j] << " " << (direction[j] >= 0 ? "+" : "") << step * direction[j];
    return o.str();
}

double relative_error(double f_sim, double f_exp)
{
    if (f_exp == 0) throw std::invalid_argument("relative error: the target is 0");
    return std::abs(f_exp - f_sim) / std::abs(f_exp);
}

}  // namespace dem::study
