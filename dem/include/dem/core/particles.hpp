#pragma once
/// \file particles.hpp
/// Structure-of-arrays particle store: one array per field, stable global
/// ids kept apart from storage order.
///
/// Every particle is a sphere with a physical radius r (contact forces act
/// on the physical overlap r_i + r_j - d) and a contact radius r_c >= r
/// (bonds form between pairs with d < r_c,i + r_c,j; default r_c = 1.1 r).
/// Mass m = rho 4/3 pi r^3 and moment of inertia I = 2/5 m r^2 are derived
/// from the material density.
///
/// The body tag groups particles into separate bodies (e.g. two clams in
/// one run): bonds form only between particles of the same body. It is a
/// plain integer, 0 by default; set particles.body[i] after add().
#include "dem/core/types.hpp"

#include <vector>

namespace dem {

class MaterialTable;

struct ParticleStore {
    std::vector<Id> id;                ///< stable global id
    std::vector<int> material;         ///< index into MaterialTable
    std::vector<int> region;           ///< user tag (e.g. shell region), -1 none
    std::vector<int> body;             ///< body tag: bonds form only within a body (default 0)
    std::vector<std::uint8_t> fixed;   ///< 1: not integrated (held in place)
    std::vector<double> radius;        ///< physical radius, m
    std::vector<double> contact_radius;///< bond-formation radius, m
    std::vector<double> mass;          ///< kg
    std::vector<double> inertia;       ///< kg m^2 (sphere: 2/5 m r^2)
    std::vector<Vec3> x;               ///< position, m
    std::vector<Vec3> v;               ///< velocity, m/s
    std::vector<Vec3> omega;           ///< angular velocity, rad/s
    std::vector<Quat> q;               ///< orientation (for output and tracking)
    std::vector<Vec3> f;               ///< total force of the last evaluation, N
    std::vector<Vec3> torque;          ///< total torque of the last evaluation, N m
    std::vector<Vec3> f_ext;           ///< external force set through the API (fluid), N
    std::vector<Vec3> t_ext;           ///< external torque set through the API, N m
    std::vector<int> broken_bonds;     ///< number of this particle's bonds that broke

    std::size_t size() const { return id.size(); }

    /// Appends a particle at rest; mass and inertia are set by finalise().
    Index add(Id gid, int mat, const Vec3& pos, double r, double rc);
    /// Sets mass and inertia from the materials' densities.
    void finalise(const MaterialTable& materials);
    void reserve(std::size_t n);
};

}  // namespace dem
