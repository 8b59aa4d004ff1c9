// A plane wall on a spring-dashpot support (definitions in plane_support.hpp).
#include "dem/walls/plane_support.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace dem {

void check_plane_support(const PlaneSupport& s)
{
    if (!(s.stiffness >= 0 && std::isfinite(s.stiffness)))
        throw InputError("plate.support.stiffness = " + std::to_string(s.stiffness) + " N/m is outside [0, inf)");
    if (!(s.mass > 0 && s.mass <= 100))
        throw InputError("plate.support.mass = " + std::to_string(s.mass) + " kg is outside (0, 100]");
    if (!(s.damping_ratio >= 0 && s.damping_ratio <= 2))
        throw InputError("plate.support.damping_ratio = " + std::to_string(s.damping_ratio) + " is outside [0, 2]");
}

SupportedPlane::SupportedPlane(const PlaneSupport& s, const PlaneWall& wall, double dt)
    : m_(s.mass), k_(s.stiffness), dt_(dt), n_(wall.normal), base_(wall.point0)
{
    check_plane_support(s);
    if (!(dt > 0)) throw InputError("plate.support: the time step must be positive");
    if (!wall.velocity.isZero(0)) throw InputError("plate.support: the plane must not have a prescribed velocity");
    c_ = 2 * s.damping_ratio * std::sqrt(s.stiffness * s.mass);
}

void SupportedPlane::kick(const Vec3& wall_force, double h) { v_ += h * wall_force.dot(n_) / m_; }

void SupportedPlane::drift(PlaneWall& wall, double t_next)
{
    // Trapezoidal rule, solved for u'1: (1 + b) u'1 = (1 - b) u'0 - (dt k/m) u0,
    // b = dt (k dt/2 + c) / (2 m).
    const double b = dt_ * (0.5 * k_ * dt_ + c_) / (2 * m_);
    const double v1 = ((1 - b) * v_ - dt_ * k_ / m_ * u_) / (1 + b);
    const double u1 = u_ + 0.5 * dt_ * (v_ + v1);
    const double vbar = (u1 - u_) / dt_;
    J_ += m_ * (v1 - v_);
    u_ = u1;
    v_ = v1;
    u_min_ = std::min(u_min_, u_);
    wall.velocity = vbar * n_;
    wall.point0 = base_ + u_ * n_ - wall.velocity * t_next;
}

}  // namespace dem
