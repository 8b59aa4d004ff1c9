// The rolling-law registry: adding a law is one file and one row here;
// and the base class's lane-by-lane block form of a law.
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

void RollingLaw::torque_block(RollingBlock& b, int m, double dt) const
{
    for (int q = 0; q < m; ++q) {
        RollingInput in;
        in.n = Vec3(b.n[0][q], b.n[1][q], b.n[2][q]);
        in.w_rel = Vec3(b.w_rel[0][q], b.w_rel[1][q], b.w_rel[2][q]);
        in.F_n = b.F_n[q];
        in.S_n = b.S_n[q];
        in.R_star = b.R_star[q];
        in.I_roll = b.I_roll[q];
        in.I_spin = b.I_spin[q];
        in.mu_r = b.mu_r[q];
        in.dt = dt;
        const Vec3 M = torque(in, *b.history[q]);
        for (int e = 0; e < 3; ++e) b.M[e][q] = M[e];
    }
}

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
