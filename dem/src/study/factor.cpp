#include "dem/study/factor.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dem::study {

const char* to_string(Coding c) { return c == Coding::log ? "log" : "linear"; }

void Factor::check() const
{
    if (!std::isfinite(low) || !std::isfinite(high) || !(low < high)) {
        std::ostringstream m;
        m << "factor '" << name << "': low (" << low << ") must be finite and below high (" << high << ")";
        throw std::invalid_argument(m.str());
    }
    if (coding == Coding::log && !(low > 0))
        throw std::invalid_argument("factor '" + name + "': log coding needs low > 0");
}

double Factor::to_coded(double a) const
{
    if (coding == Coding::log) {
        const double l = std::log10(low), h = std::log10(high);
        return (std::log10(a) - 0.5 * (l + h)) / (0.5 * (h - l));
    }
    return (a - 0.5 * (low + high)) / (0.5 * (high - low));
}

double Factor::to_actual(double c) const
{
    if (coding == Coding::log) {
        const double l = std::log10(low), h = std::log10(high);
        return std::pow(10.0, 0.5 * (l + h) + c * 0.5 * (h - l));
    }
    return 0.5 * (low + high) + c * 0.5 * (high - low);
}

namespace {
std::vector<std::vector<double>> map_rows(const std::vector<Factor>& f, const std::vector<std::vector<double>>& rows,
                                          bool coded_to_actual)
{
    std::vector<std::vector<double>> out;
    for (const auto& r : rows) {
        if (r.size() != f.size()) throw std::invalid_argument("a design row has " + std::to_string(r.size()) +
                                                             " values for " + std::to_string(f.size()) + " factors");
        std::vector<double> o(r.size());
        for (std::size_t j = 0; j < r.size(); ++j) o[j] = coded_to_actual ? f[j].to_actual(r[j]) : f[j].to_coded(r[j]);
        out.push_back(o);
    }
    return out;
}
}  // namespace

std::vector<std::vector<double>> to_actual(const std::vector<Factor>& f, const std::vector<std::vector<double>>& c)
{
    return map_rows(f, c, true);
}
std::vector<std::vector<double>> to_coded(const std::vector<Factor>& f, const std::vector<std::vector<double>>& a)
{
    return map_rows(f, a, false);
}

}  // namespace dem::study
