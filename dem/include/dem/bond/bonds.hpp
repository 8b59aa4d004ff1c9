#pragma once
/// \file bonds.hpp
/// Bond types (parameters per material pair) and the structure-of-arrays
/// bond store with each bond's history (the parallel-bond state).
#include "dem/core/types.hpp"
#include "dem/core/vec3_columns.hpp"

#include <string>
#include <vector>

namespace dem {

/// Parameters of one bond type (e.g. shell-shell). See parallel_bond.hpp.
struct BondType {
    std::string name;             ///< "shell-shell" etc.
    int material_a = -1, material_b = -1;
    double normal_stiffness = 0;  ///< S_n, N/m^3 (stiffness per unit area)
    double shear_stiffness = 0;   ///< S_t, N/m^3
    double normal_strength = 0;   ///< sigma_c, Pa
    double shear_strength = 0;    ///< tau_c, Pa
    double radius_factor = 1.0;   ///< lambda: R_B = lambda min(r_i, r_j)
    double damping_ratio = 0.0;   ///< bond dashpot ratio zeta (0: off)
    /// Weibull modulus m of the per-bond strength factor (0: off, else [1, 100]);
    /// see strength_scatter.hpp.
    double strength_weibull_modulus = 0.0;
    /// C of the rate-dependent strength (0: off, [0, 10]); see rate_strength.hpp.
    double rate_coefficient = 0.0;
    double reference_rate = 1.0;  ///< 1/s, > 0; the strain rate where the rate effect starts
};

/// Why a bond broke.
enum class BreakMode : std::uint8_t { tension = 0, shear = 1 };

struct BreakEvent {
    double time = 0;
    Id id_a = 0, id_b = 0;
    Vec3 position;     ///< bond centre at breakage, m
    BreakMode mode = BreakMode::tension;
    int bond_type = 0;
    int region = -1;   ///< region tag of particle a (or b if a has none)
    double sigma = 0, tau = 0;  ///< stresses at breakage, Pa
};

struct BondStore {
    // Topology: a holds the lower global id; indices follow storage order.
    std::vector<Index> a, b;
    std::vector<int> type;
    std::vector<std::uint8_t> broken;
    // Geometry fixed at creation.
    std::vector<double> radius;    ///< R_B, m
    std::vector<double> length0;   ///< centre distance at creation, m
    // History (the bond's state), in the current bond frame; the vectors in
    // columns, as the kernel's vector passes read and write them.
    std::vector<double> Fn;        ///< normal force, N, tension positive
    Vec3Columns Fs;                ///< shear force on b, N
    std::vector<double> Mt;        ///< twisting moment on b about n, N m
    Vec3Columns Mb;                ///< bending moment on b, N m
    Vec3Columns n_prev;            ///< unit normal a->b of the last update
    std::vector<double> utilisation;  ///< max(sigma/sigma_c, tau/tau_c) of the last update
    /// Weibull strength factor w per bond (strength_scatter.hpp), in bond
    /// order; empty when no bond type has scatter. A function of the seed and
    /// the two particle ids, so it is re-derived (Simulation::index_bonds)
    /// rather than stored in checkpoints.
    std::vector<double> strength_factor;
    // Per-step outputs of the gather path only (one Vec3 each, as the
    // per-particle gather of Simulation::compute_forces adds them); left as
    // they were when the loads go straight onto the particles.
    std::vector<Vec3> force_b, torque_a, torque_b;
    /// Counts the calls of add() and clear(), so that a Simulation sees a
    /// changed store (and re-indexes it) even when the bond count is the same.
    /// Edits made straight to the vectors above are not counted.
    std::uint64_t edits = 0;

    std::size_t size() const { return a.size(); }
    void add(Index ia, Index ib, int t, double rb, const Vec3& xa, const Vec3& xb);
    void clear();
};

}  // namespace dem
