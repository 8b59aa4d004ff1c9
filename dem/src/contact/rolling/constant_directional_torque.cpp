/// Key: constant_directional_torque (EDEM's "rolling friction").
///
/// Model: M_i = -mu_r F_n R* w/|w|, with w = omega_i - omega_j (EDEM uses
/// omega_i and the distance R_i; the relative spin and R* make the law
/// frame-independent and let it act as a pure couple on both bodies).
/// The torque is limited so that it cannot reverse w within one step:
/// |M| <= I_spin |w| / dt, which stops the chatter of a constant torque at
/// rest. A rolling sphere (I = 2/5 m R^2) on a plane then decelerates at
///   a = -5/7 mu_r g,
/// and stops after t = 7 v / (5 mu_r g).
/// Reference: Zhou et al. (1999) Physica A 269, 536; EDEM theory guide.
/// Parameters: mu_r from the material pair. No extra coefficients.
/// History: none.
#include "dem/contact/rolling.hpp"
#include "src/contact/rolling/laws.hpp"

#include <cmath>

namespace dem {

namespace {
class ConstantDirectionalTorque final : public RollingLaw {
public:
    Vec3 torque(const RollingInput& in, Vec3&) const override
    {
        const double w = in.w_rel.norm();
        if (w <= 0.0) return Vec3::Zero();
        double m = in.mu_r * in.F_n * in.R_star;
        const double stop = in.I_spin * w / in.dt;
        if (m > stop) m = stop;
        return -m / w * in.w_rel;
    }

    // torque() on each lane, as selects between values computed on every
    // lane (a lane with w = 0 divides by 1 instead), so the loop vectorises.
    void torque_block(RollingBlock& b, int m, double dt) const override
    {
#pragma omp simd  // [vectorised]: tests/check_vectorised.sh
        for (int q = 0; q < m; ++q) {
            const double wx = b.w_rel[0][q], wy = b.w_rel[1][q], wz = b.w_rel[2][q];
            const double w = std::sqrt(wx * wx + wy * wy + wz * wz);  // Eigen's norm()
            const bool spin = !(w <= 0.0);
            const double full = b.mu_r[q] * b.F_n[q] * b.R_star[q];
            const double stop = b.I_spin[q] * w / dt;
            const double mc = full > stop ? stop : full;
            const double wd = spin ? w : 1.0;
            const double s = -mc / wd;
            const double mx = s * wx, my = s * wy, mz = s * wz;
            b.M[0][q] = spin ? mx : 0.0;
            b.M[1][q] = spin ? my : 0.0;
            b.M[2][q] = spin ? mz : 0.0;
        }
    }
};
}  // namespace

std::unique_ptr<RollingLaw> make_constant_directional_torque(const RollingCoeffs& c, const std::string& ctx)
{
    check_no_coeffs(c, ctx, "constant_directional_torque");
    return std::make_unique<ConstantDirectionalTorque>();
}

}  // namespace dem
