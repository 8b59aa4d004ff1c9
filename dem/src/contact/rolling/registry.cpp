// The rolling-law registry: adding a law is one file and one row here.
#include "dem/contact/rolling.hpp"
#include "src/contact/rolling/laws.hpp"

namespace dem {

namespace {
struct Row {
    const char* key;
    std::unique_ptr<RollingLaw> (*make)(const RollingCoeffs&, const std::string&);
};
const Row rows[] = {
    {"constant_directional_torque", make_constant_directional_torque},
    {"epsd_type_c", make_epsd_type_c},
};
}  // namespace

std::vector<std::string> rolling_law_keys()
{
    std::vector<std::string> k{"none"};
    for (const auto& r : rows) k.emplace_back(r.key);
    return k;
}

std::unique_ptr<RollingLaw> make_rolling_law(const std::string& key, const RollingCoeffs& coeffs,
                                             const std::string& context)
{
    if (key == "none") return nullptr;
    for (const auto& r : rows)
        if (key == r.key) return r.make(coeffs, context);
    std::string valid;
    for (const auto& k : rolling_law_keys()) valid += (valid.empty() ? "" : ", ") + k;
    throw InputError(context + ": unknown rolling law '" + key + "'; valid: " + valid);
}

}  // namespace dem
