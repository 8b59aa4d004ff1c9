#pragma once
/// \file hertz_mindlin.hpp
/// Key: hertz_mindlin. Hertz-Mindlin (no slip) contact with restitution
/// damping and a Coulomb limit; the same law serves particle-particle and
/// particle-wall contacts (a wall is a body of infinite radius and mass).
///
/// Model (delta: physical overlap r_i + r_j - d > 0; n: unit normal from i
/// to j; v: velocity of i's contact point relative to j's):
///   R* = (1/R_i + 1/R_j)^-1,  m* = (1/m_i + 1/m_j)^-1
///   k_n = 4/3 E* sqrt(R*)                          (Hertz 1882)
///   F_n = max(0, k_n delta^{3/2} + gamma_n sqrt(m* k_n) delta^{1/4} v.n)   (1)
///   S_t = 8 G* sqrt(R* delta)                      (Mindlin 1949, no slip)
///   xi  <- xi rotated into the tangent plane + v_t dt   (spring history)
///   F_t = -S_t xi - gamma_t sqrt(S_t m*) v_t        (2)
///   |F_t| <= mu_s F_n; when it slides, xi is reset so that (2) gives
///   exactly mu_s F_n (Coulomb)                      (3)
/// The force on i is F_i = -F_n n + F_t; the force on j is -F_i. The
/// tangential force acts at the contact point, at lever arms
/// a_i = r_i - delta/2 and a_j = r_j - delta/2, so that
/// torque_i = a_i n x F_t and torque_j = a_j n x F_t, and total angular
/// momentum is conserved exactly (a_i + a_j = d).
/// gamma_n and gamma_t come from the restitution (contact/restitution.hpp).
///
/// References: Tsuji, Tanaka & Ishida (1992) Powder Technol. 71, 239;
/// the EDEM theory reference guide (Hertz-Mindlin no slip).
///
/// Parameters (per material pair, materials.hpp): E*, G* from G and nu;
/// e (restitution), mu_s (static friction).
/// History: tangential spring xi (Vec3), reset when the contact opens.
/// Validity: small strains (delta << R), elastic bulk behaviour, no
/// cohesion; F_n is clamped at zero, so a contact never pulls.
///
/// Example YAML:
///   contact: {law: hertz_mindlin, damping: exact, rolling: none}
/// See also: restitution.hpp, rolling.hpp, bond/parallel_bond.hpp.
#include "dem/core/materials.hpp"
#include "dem/core/types.hpp"

#include <cmath>

namespace dem {

struct HertzMindlinResult {
    Vec3 F_t;          ///< tangential force on i
    double F_n = 0;    ///< normal force magnitude (>= 0), pushes i along -n
    double S_n = 0;    ///< tangent normal stiffness dF_n/d(delta) of the elastic part
    double k_n = 0;    ///< 4/3 E* sqrt(R*)
};

/// Evaluates Eq. (1)-(3) for one contact and updates its history xi.
inline HertzMindlinResult hertz_mindlin(const PairConstants& pc, const Vec3& n, double delta,
                                        const Vec3& v_rel, double R_star, double m_star,
                                        double dt, Vec3& xi)
{
    HertzMindlinResult r;
    const double sqrt_d = std::sqrt(delta);
    const double sqrt_Rd = std::sqrt(R_star * delta);
    r.k_n = 4.0 / 3.0 * pc.E_star * std::sqrt(R_star);
    r.S_n = 2.0 * pc.E_star * sqrt_Rd;
    const double vn = v_rel.dot(n);  // > 0: approaching
    const double fn = r.k_n * delta * sqrt_d
                      + pc.gamma_n * std::sqrt(m_star * r.k_n) * std::sqrt(sqrt_d) * vn;
    r.F_n = fn > 0.0 ? fn : 0.0;

    const Vec3 vt = v_rel - vn * n;
    // Keep the spring in the current tangent plane, with its length.
    const double xi_norm = xi.norm();
    if (xi_norm > 0.0) {
        xi -= xi.dot(n) * n;
        const double new_norm = xi.norm();
        if (new_norm > 0.0) xi *= xi_norm / new_norm;
    }
    xi += vt * dt;
    const double S_t = 8.0 * pc.G_star * sqrt_Rd;
    const double c_t = pc.gamma_t * std::sqrt(S_t * m_star);
    r.F_t = -S_t * xi - c_t * vt;
    const double ft = r.F_t.norm();
    const double limit = pc.mu_s * r.F_n;
    if (ft > limit) {
        if (ft > 0.0) {
            r.F_t *= limit / ft;
            xi = -(r.F_t + c_t * vt) / S_t;
        }
    }
    return r;
}

}  // namespace dem
