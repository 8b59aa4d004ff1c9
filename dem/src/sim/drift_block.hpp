#pragma once
// Private to dem/src: the two halves of a velocity-Verlet step over a run
// of particles (Simulation::step_once and compute_forces), as vector passes.
// Like the contact and bond kernels, this header includes no Eigen and the
// passes use plain doubles, so drift_block.cpp alone can be compiled for the
// build machine's widest vectors (CLAMDEM_NATIVE).
//
// First half, for each particle that is not fixed, with h = dt/2:
//   v += (h/m) F,  w += (h/I) T,  x += dt v,
//   the external work (f_ext.v + t_ext.w) h,
//   q <- dq q with dq = (cos(|w| h), sin(|w| h) w/|w|), then
//   q *= 1.5 - |q|^2/2 (|q| = 1 to first order), when w != 0 (only when
//   the orientations are integrated: DriftArrays::q not null);
// a fixed particle only drifts (x += dt v). cos and sin(x)/x come from
// x^2 = |w|^2 h^2 by their series (exact to double precision for x^2 <
// 1e-4), and from libm beyond, in a scalar fix-up.
// - `pre_kick`: the pass first applies the previous step's second
//   half-kick (below) to every free particle, with the same loads, so that
//   two steps need one pass between their force evaluations (advance()).
// The pass then starts the next loads of every particle, F = m g + f_ext,
// T = t_ext (saving compute_forces a pass).
//
// Second half, after the loads: v += (h/m) F, w += (h/I) T and the external
// work (f_ext.v + t_ext.w) h, for the particles that are not fixed and are
// marked for it (those without a wall contact; the scalar wall loop kicks
// the others).
//
// Each operation is that of the Eigen expressions the loops had (the vector
// dot products summed (x + y) + z, the quaternion product and |q|^2 as
// Eigen's SSE2 code orders them), so the results are the same bits; the
// tests check this against the Eigen code.
#include <cstddef>
#include <cstdint>

namespace dem::drift_kernel {

// The particle arrays, Vec3 as three packed doubles and the quaternions as
// Eigen stores them (x, y, z, w).
struct DriftArrays {
    double* x;
    double* v;
    double* w;
    double* q;  ///< or null: the orientations are not integrated
    double* f;
    double* t;
    const double* f_ext;  ///< or null: all +0.0
    const double* t_ext;  ///< or null: all +0.0
    const double* inv_mass;
    const double* inv_inertia;
    const std::uint8_t* fixed;
    const double* x0;  ///< positions at the last list build, or null
    const double* mass = nullptr;  ///< first_half_step: the masses (for m g)
    double g[3] = {0, 0, 0};        ///< first_half_step: gravity
    bool pre_kick = false;          ///< apply the last step's second half-kick first
};

/// The half-kick, drift and rotation of particles [i0, i1). Returns their
/// external work, summed in particle order; `moved_far` is set to 1 when a
/// particle has moved more than sqrt(lim2) from x0 (or is not finite). With
/// pre_kick, kick_work is the work of that kick, summed in particle order
/// (else 0).
double first_half_step(const DriftArrays& a, std::size_t i0, std::size_t i1, double dt, double lim2,
                       int& moved_far, double& kick_work);

/// Clears mark[q] for the particles [i0, i0 + m) that touch the plane
/// through `point` with unit normal `normal` (radius - (x - point).normal
/// > 0, as the wall loop computes it) or have a history on it (hist[i *
/// stride] != 0). m <= 256.
void mark_off_plane(const double* x, const double* radius, std::size_t i0, int m, const double* point,
                    const double* normal, const std::uint8_t* hist, std::size_t stride, std::uint8_t* mark);

/// The second half-kick of particles [i0, i0 + m) for which `mark[q]` is
/// set and that are not fixed; each one's external work goes to work[q]
/// (the others' entries are left alone). m <= 256.
void second_half_kick(const DriftArrays& a, std::size_t i0, int m, const std::uint8_t* mark, double h,
                      double* work);

}  // namespace dem::drift_kernel
