/// Key: epsd_type_c. Elastic-plastic spring-dashpot rolling resistance
/// (Ai, Chen, Rotter & Ooi (2011) Powder Technol. 206, 269, model C).
///
/// Model (w = omega_i - omega_j projected on the tangent plane):
///   k_r = 2.25 S_n mu_r^2 R*^2                       (Ai Eq. 19)
///   M_k <- M_k - k_r w dt,  |M_k| <= M_m = mu_r R* F_n  (Eq. 13-14)
///   M_d = -eta_r 2 sqrt(I_roll k_r) w  while |M_k| < M_m, else 0 (Eq. 15-18)
///   M   = M_k + M_d
/// I_roll = (1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2))^-1 (Eq. 17).
/// Coefficients: damping_ratio eta_r [-], default 0.3 (Ai et al.'s value).
/// History: the spring torque M_k (Vec3), reset when the contact opens.
#include "dem/contact/rolling.hpp"
#include "src/contact/rolling/laws.hpp"

#include <cmath>

namespace dem {

namespace {
class EpsdTypeC final : public RollingLaw {
public:
    explicit EpsdTypeC(double eta) : eta_(eta) {}
    Vec3 torque(const RollingInput& in, Vec3& mk) const override
    {
        const Vec3 w = in.w_rel - in.w_rel.dot(in.n) * in.n;
        const double kr = 2.25 * in.S_n * in.mu_r * in.mu_r * in.R_star * in.R_star;
        mk -= mk.dot(in.n) * in.n;
        mk -= kr * w * in.dt;
        const double mm = in.mu_r * in.R_star * in.F_n;
        const double mkn = mk.norm();
        if (mkn >= mm) {
            if (mkn > 0.0) mk *= mm / mkn;
            return mk;
        }
        return mk - eta_ * 2.0 * std::sqrt(in.I_roll * kr) * w;
    }

private:
    double eta_;
};
}  // namespace

std::unique_ptr<RollingLaw> make_epsd_type_c(const RollingCoeffs& c, const std::string& ctx)
{
    double eta = 0.3;
    for (const auto& [k, v] : c) {
        if (k == "damping_ratio") {
            if (!(v >= 0.0 && v <= 1.0))
                throw InputError(ctx + ".damping_ratio = " + std::to_string(v) + " is outside [0, 1]");
            eta = v;
        } else {
            throw InputError(ctx + ": unknown coefficient '" + k + "' for epsd_type_c; valid: damping_ratio");
        }
    }
    return std::make_unique<EpsdTypeC>(eta);
}

}  // namespace dem
