#pragma once
/// \file plane_support.hpp
/// Key: plate.support (drop test). A plane wall on a compliant support: the
/// plane is a rigid mass m_p on a spring-dashpot along its normal n, driven
/// by the particles' contact force on it:
///   m_p u'' = F_w.n - k u - c u',   c = 2 zeta sqrt(k m_p),
/// u: displacement from the rest position (the plate's weight is carried by
/// the pre-load of the spring, so gravity does not appear), F_w: the contact
/// force on the wall (WallLoad::force). k = 0 means a rigid, fixed plane.
///
/// Integration, in step with the particles' velocity Verlet (Strang split):
///   u' += dt/2 F_w(t)/m_p                      (contact half-kick)
///   (u, u') over dt under the spring-dashpot alone by the trapezoidal rule
///     u1 = u0 + dt/2 (u'0 + u'1),
///     u'1 = u'0 + dt/m_p (-k (u0 + u1)/2 - c (u'0 + u'1)/2),
///   which is A-stable (bounded for any dt, exact energy for zeta = 0);
///   the wall is then moved to u1 with the velocity (u1 - u0)/dt;
///   u' += dt/2 F_w(t + dt)/m_p                 (after the particle step).
/// The contact impulse on the plate equals the one on the particles step by
/// step, so clam + plate momentum balances with gravity and the support
/// impulse J_s = sum m_p (u'1 - u'0) over the spring-dashpot sub-steps.
/// Parameters: stiffness k [N/m] >= 0 (0: rigid), mass m_p [kg] in (0, 100],
/// damping_ratio zeta [-] in [0, 2].
/// Example YAML (drop test): plate: {material: stainless_steel,
///   support: {stiffness: 1e7, mass: 0.5, damping_ratio: 0.05}}
/// See also: walls.hpp (prescribed motion), experiments/drop_test.hpp.
#include "dem/walls/walls.hpp"

namespace dem {

struct PlaneSupport {
    double stiffness = 0;      ///< k, N/m (0: rigid plate)
    double mass = 0.1;         ///< m_p, kg, (0, 100]
    double damping_ratio = 0;  ///< zeta, [0, 2]
    bool rigid() const { return !(stiffness > 0); }
};

/// InputError naming plate.support.<key> when a parameter is out of range.
void check_plane_support(const PlaneSupport& support);

/// The state of a plane on its support (above).
class SupportedPlane {
public:
    /// Validates the parameters (InputError naming plate.support.<key>).
    SupportedPlane(const PlaneSupport& support, const PlaneWall& wall, double dt);
    /// u' += h F.n / m_p for the contact force F on the wall.
    void kick(const Vec3& wall_force, double h);
    /// Advances (u, u') by dt under the spring-dashpot and moves `wall` so
    /// that wall.point(t_next) is at u along the normal.
    void drift(PlaneWall& wall, double t_next);
    double displacement() const { return u_; }      ///< m, along the normal
    double velocity() const { return v_; }          ///< m/s
    double momentum() const { return m_ * v_; }     ///< N s, along the normal
    double support_impulse() const { return J_; }   ///< N s, along the normal
    double min_displacement() const { return u_min_; }

private:
    double m_, k_, c_, dt_;
    Vec3 n_, base_;
    double u_ = 0, v_ = 0, J_ = 0, u_min_ = 0;
};

}  // namespace dem
