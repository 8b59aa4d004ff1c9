#include "dem/core/particles.hpp"

#include "dem/core/materials.hpp"

namespace dem {

Index ParticleStore::add(Id gid, int mat, const Vec3& pos, double r, double rc)
{
    id.push_back(gid);
    material.push_back(mat);
    region.push_back(-1);
    body.push_back(0);
    fixed.push_back(0);
    radius.push_back(r);
    contact_radius.push_back(rc);
    mass.push_back(0.0);
    inertia.push_back(0.0);
    x.push_back(pos);
    v.push_back(Vec3::Zero());
    omega.push_back(Vec3::Zero());
    q.push_back(Quat::Identity());
    f.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    f_ext.push_back(Vec3::Zero());
    t_ext.push_back(Vec3::Zero());
    broken_bonds.push_back(0);
    return static_cast<Index>(id.size() - 1);
}

void ParticleStore::finalise(const MaterialTable& materials)
{
    for (std::size_t i = 0; i < size(); ++i) {
        const double r = radius[i];
        mass[i] = materials[material[i]].density * 4.0 / 3.0 * pi * r * r * r;
        inertia[i] = 0.4 * mass[i] * r * r;
    }
}

void ParticleStore::reserve(std::size_t n)
{
    id.reserve(n); material.reserve(n); region.reserve(n); body.reserve(n); fixed.reserve(n);
    radius.reserve(n); contact_radius.reserve(n); mass.reserve(n); inertia.reserve(n);
    x.reserve(n); v.reserve(n); omega.reserve(n); q.reserve(n); f.reserve(n);
    torque.reserve(n); f_ext.reserve(n); t_ext.reserve(n); broken_bonds.reserve(n);
}

}  // namespace dem
