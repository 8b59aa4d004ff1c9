#pragma once
/// \file rolling.hpp
/// Rolling-resistance laws: a family with one file per law and one row in
/// src/contact/rolling/registry.cpp.
///
/// A law returns the rolling torque on particle i (the torque on j is its
/// negative: a pure couple, so linear and angular momentum are conserved)
/// from the relative angular velocity w = omega_i - omega_j, the normal
/// force F_n, the effective radius R* and its per-contact history.
///
/// Keys (see each law's file for equations and references):
/// - constant_directional_torque: EDEM's rolling friction,
///   M = -mu_r F_n R* w/|w|;
/// - epsd_type_c: the elastic-plastic spring-dashpot of Ai et al. (2011),
///   "model C".
#include "dem/core/types.hpp"

#include <memory>
#include <string>
#include <vector>

namespace dem {

struct RollingInput {
    Vec3 n;            ///< unit contact normal
    Vec3 w_rel;        ///< omega_i - omega_j, rad/s
    double F_n = 0;    ///< normal contact force, N
    double S_n = 0;    ///< normal contact stiffness, N/m
    double R_star = 0; ///< effective radius, m
    double I_roll = 0; ///< equivalent rolling inertia about the contact, kg m^2
    double I_spin = 0; ///< (1/I_i + 1/I_j)^-1, kg m^2 (I_i for a wall)
    double mu_r = 0;   ///< rolling friction coefficient
    double dt = 0;
};

/// The inputs of torque() for a block of contacts, structure of arrays, one
/// lane per contact (the pair loop of Simulation fills it), and the output.
struct RollingBlock {
    static constexpr int kSize = 64;
    double n[3][kSize], w_rel[3][kSize];
    double F_n[kSize], S_n[kSize], R_star[kSize], I_roll[kSize], I_spin[kSize], mu_r[kSize];
    Vec3* history[kSize];  ///< each lane's history
    double M[3][kSize];    ///< out: the torque on i
};

class RollingLaw {
public:
    virtual ~RollingLaw() = default;
    /// Torque on i; `history` is the law's per-contact state (zero at contact start).
    virtual Vec3 torque(const RollingInput& in, Vec3& history) const = 0;
    /// torque() for lanes 0 .. m-1 of a block, time step dt: the same bits
    /// as torque() lane by lane, which is what this default does. A law may
    /// override it with a loop that vectorises.
    virtual void torque_block(RollingBlock& b, int m, double dt) const;
};

/// Creates a law by key; "none" gives nullptr. Throws InputError with the
/// valid keys for an unknown one. `coeffs` are the law's extra parameters
/// (name, value), validated by the law.
std::unique_ptr<RollingLaw> make_rolling_law(const std::string& key,
                                             const std::vector<std::pair<std::string, double>>& coeffs,
                                             const std::string& context);
/// All keys, for messages and the registry test.
std::vector<std::string> rolling_law_keys();

}  // namespace dem
