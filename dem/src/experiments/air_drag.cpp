// Air drag during the drop (definitions in air_drag.hpp).
#include "dem/experiments/air_drag.hpp"

#include <cmath>
#include <limits>

namespace dem::experiments {

double terminal_speed(double mass, double g, double cd, double rho, double area)
{
    const double q = rho * cd * area;
    return q > 0 ? std::sqrt(2 * mass * g / q) : std::numeric_limits<double>::infinity();
}

double impact_speed(double height, double mass, double g, double cd, double rho, double area)
{
    const double k = rho * cd * area / (2 * mass);  // 1/m
    if (!(k > 0)) return std::sqrt(2 * g * height);
    return std::sqrt(g / k * -std::expm1(-2 * k * height));
}

}  // namespace dem::experiments
