#pragma once
// Factories of the rolling laws, one per law file; registry.cpp lists them.
#include "dem/contact/rolling.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dem {

using RollingCoeffs = std::vector<std::pair<std::string, double>>;

inline void check_no_coeffs(const RollingCoeffs& c, const std::string& ctx, const char* law)
{
    if (!c.empty())
        throw InputError(ctx + ": rolling law '" + law + "' takes no coefficients, got '" + c.front().first + "'");
}

std::unique_ptr<RollingLaw> make_constant_directional_torque(const RollingCoeffs&, const std::string&);
std::unique_ptr<RollingLaw> make_epsd_type_c(const RollingCoeffs&, const std::string&);

}  // namespace dem
