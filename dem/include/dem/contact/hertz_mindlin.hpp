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
/// Dissipation (returned for the engine's tally, sim/simulation.hpp):
///   the normal dashpot part actually applied, D_n = F_n - k_n delta^{3/2}
///   (so that with the clamp F_n = 0 it is -k_n delta^{3/2});
///   the tangential dashpot F_td = -gamma_t sqrt(S_t m*) v_t of (2) while
///   the contact sticks; while it slides, F_t = mu_s F_n is the whole force
///   and F_td = 0 (the tangential work then counts as Coulomb slip);
///   the spring energy E_s = S_t/2 |xi_new|^2, J; the Coulomb slip loss is
///   the work of -S_t xi minus the change of E_s (the reset of (3) changes
///   the spring energy, and so do the change of S_t with the overlap and
///   the reset of xi when a contact opens).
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

/// Per-contact constants of Eq. (1)-(2), cached once per pair when the
/// neighbour list is built (they depend on the materials, R* and m* only):
///   k_n = 4/3 E* sqrt(R*),  s_n = 2 E* sqrt(R*),  s_t = 8 G* sqrt(R*),
///   c_n = gamma_n sqrt(m* k_n),  c_t = gamma_t sqrt(s_t m*),
/// so that S_n = s_n delta^1/2, S_t = s_t delta^1/2 and the dashpots are
/// c_n delta^1/4 v_n and c_t delta^1/4 v_t.
struct ContactCoeffs {
    double k_n = 0, s_n = 0, s_t = 0, c_n = 0, c_t = 0, mu_s = 0;
};

inline ContactCoeffs contact_coeffs(const PairConstants& pc, double R_star, double m_star)
{
    ContactCoeffs c;
    const double sR = std::sqrt(R_star);
    c.k_n = 4.0 / 3.0 * pc.E_star * sR;
    c.s_n = 2.0 * pc.E_star * sR;
    c.s_t = 8.0 * pc.G_star * sR;
    c.c_n = pc.gamma_n * std::sqrt(m_star * c.k_n);
    c.c_t = pc.gamma_t * std::sqrt(c.s_t * m_star);
    c.mu_s = pc.mu_s;
    return c;
}

struct HertzMindlinResult {
    Vec3 F_t;          ///< tangential force on i
    double F_n = 0;    ///< normal force magnitude (>= 0), pushes i along -n
    double S_n = 0;    ///< tangent normal stiffness dF_n/d(delta) of the elastic part
    double D_n = 0;    ///< dashpot part of F_n as applied: F_n - k_n delta^{3/2}, N
    Vec3 F_td;         ///< tangential dashpot force on i, -c_t delta^1/4 v_t (0 while sliding), N
    double E_s = 0;    ///< spring energy S_t/2 |xi_new|^2, J
};

/// Evaluates Eq. (1)-(3) for one contact and updates its history xi.
/// Defined in the header so that the force loops inline it.
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline HertzMindlinResult hertz_mindlin(const ContactCoeffs& cc, const Vec3& n, double delta, const Vec3& v_rel,
                                        double dt, Vec3& xi)
{
    HertzMindlinResult r;
    const double sqrt_d = std::sqrt(delta);
    const double q_d = std::sqrt(sqrt_d);  // delta^1/4
    r.S_n = cc.s_n * sqrt_d;
    const double vn = v_rel.dot(n);  // > 0: approaching
    const double fe = cc.k_n * delta * sqrt_d;
    const double fn = fe + cc.c_n * q_d * vn;
    r.F_n = fn > 0.0 ? fn : 0.0;
    r.D_n = r.F_n - fe;

    const Vec3 vt = v_rel - vn * n;
    // Keep the spring in the current tangent plane, with its length.
    const double xn = xi.dot(n);
    if (xn != 0.0) {
        const double len2 = xi.squaredNorm();
        xi -= xn * n;
        const double new2 = xi.squaredNorm();
        if (new2 > 0.0) xi *= std::sqrt(len2 / new2);
    }
    xi += vt * dt;
    const double S_t = cc.s_t * sqrt_d;
    const double c_t = cc.c_t * q_d;
    r.F_td = -c_t * vt;
    r.F_t = -S_t * xi - c_t * vt;
    const double ft2 = r.F_t.squaredNorm();
    const double limit = cc.mu_s * r.F_n;
    if (ft2 > limit * limit) {
        r.F_t *= limit / std::sqrt(ft2);
        xi = -(r.F_t + c_t * vt) / S_t;
        r.F_td.setZero();
    }
    r.E_s = 0.5 * S_t * xi.squaredNorm();
    return r;
}

/// Elastic energy of one contact, J: the Hertz part 2/5 k_n delta^5/2 and
/// the tangential spring 1/2 S_t |xi|^2.
inline double hertz_mindlin_energy(const ContactCoeffs& cc, double delta, const Vec3& xi)
{
    const double sqrt_d = std::sqrt(delta);
    return 0.4 * cc.k_n * delta * delta * sqrt_d + 0.5 * cc.s_t * sqrt_d * xi.squaredNorm();
}

/// The same law from the material-pair constants, R* and m* (for tests and
/// single contacts).
inline HertzMindlinResult hertz_mindlin(const PairConstants& pc, const Vec3& n, double delta, const Vec3& v_rel,
                                        double R_star, double m_star, double dt, Vec3& xi)
{
    return hertz_mindlin(contact_coeffs(pc, R_star, m_star), n, delta, v_rel, dt, xi);
}

}  // namespace dem
