#pragma once
// Small builders shared by the unit tests.
#include "dem/sim/simulation.hpp"

#include <iostream>
#include <sstream>
#include <string>

namespace dem::test {

/// What std::cerr receives while it lives (warnings of the code under test);
/// std::cerr gets its own buffer back on destruction, also on a throw.
class CerrCapture {
public:
    CerrCapture() : old_(std::cerr.rdbuf(text_.rdbuf())) {}
    ~CerrCapture() { std::cerr.rdbuf(old_); }
    CerrCapture(const CerrCapture&) = delete;
    CerrCapture& operator=(const CerrCapture&) = delete;
    std::string str() const { return text_.str(); }

private:
    std::ostringstream text_;
    std::streambuf* old_;
};

/// One material "m" (and "wall"), with a single interaction for all pairs.
inline void one_material(Simulation& s, double rho, double G, double nu, double e, double mu_s, double mu_r,
                         double wall_G = 0)
{
    s.materials.add(Material{"m", rho, G, nu});
    s.materials.add(Material{"wall", 7800, wall_G > 0 ? wall_G : G, nu});
    const Interaction in{e, mu_s, mu_r};
    s.materials.set_interaction(0, 0, in);
    s.materials.set_interaction(0, 1, in);
    s.materials.set_interaction(1, 1, in);
}

/// Two equal spheres of radius r, 1 nm apart along x, moving head-on at
/// +v0 and -v0; no gravity. Materials are left to the caller.
inline void head_on_pair(Simulation& s, double r, double v0, double contact_radius = 0)
{
    const double rc = contact_radius > 0 ? contact_radius : r;
    s.particles.add(1, 0, Vec3(0, 0, 0), r, rc);
    s.particles.add(2, 0, Vec3(2 * r + 1e-9, 0, 0), r, rc);
    s.particles.v[0] = Vec3(v0, 0, 0);
    s.particles.v[1] = Vec3(-v0, 0, 0);
    s.settings.gravity = Vec3::Zero();
}

/// The state by id (x + omega, index 0 unused) for bit comparisons between
/// runs, with the intact and broken bond counts in entry 0.
inline std::vector<Vec3> state_by_id(const Simulation& s, std::size_t max_id)
{
    std::vector<Vec3> by_id(max_id + 1);
    for (std::size_t i = 0; i < s.particles.size(); ++i) by_id[s.particles.id[i]] = s.particles.x[i] + s.particles.omega[i];
    by_id[0] = Vec3(static_cast<double>(s.intact_bonds()), static_cast<double>(s.break_events().size()), 0);
    return by_id;
}

inline BondType bond_type(double Sn, double St, double sig, double tau, double lambda = 1.0, double zeta = 0.0)
{
    BondType t;
    t.name = "m-m";
    t.material_a = t.material_b = 0;
    t.normal_stiffness = Sn;
    t.shear_stiffness = St;
    t.normal_strength = sig;
    t.shear_strength = tau;
    t.radius_factor = lambda;
    t.damping_ratio = zeta;
    return t;
}

/// A 10 mm square mesh of material 1 in z = 0, turning about z at W rad/s.
inline MeshWall turntable(double W)
{
    MeshWall mw;
    mw.name = "table";
    mw.material = 1;
    const double L = 5e-3;
    mw.vertices0 = {Vec3(-L, -L, 0), Vec3(L, -L, 0), Vec3(L, L, 0), Vec3(-L, L, 0)};
    mw.triangles = {{0, 1, 2}, {0, 2, 3}};
    mw.centre0 = Vec3::Zero();
    mw.angular_velocity = Vec3(0, 0, W);
    mw.vertices = mw.vertices0;
    return mw;
}

}  // namespace dem::test
