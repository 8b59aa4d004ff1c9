#pragma once
// Small builders shared by the unit tests.
#include "dem/sim/simulation.hpp"

namespace dem::test {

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

}  // namespace dem::test
