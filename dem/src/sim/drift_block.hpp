#pragma once
// Private to dem/src: the first half of a velocity-Verlet step over a run of
// particles (Simulation::step), as a vector pass. Like the contact and bond
// kernels, this header includes no Eigen and the pass uses plain doubles, so
// drift_block.cpp alone can be compiled for the build machine's widest
// vectors (CLAMDEM_NATIVE).
//
// For each particle that is not fixed, with h = dt/2:
//   v += (h/m) F,  w += (h/I) T,  x += dt v,
//   the external work (f_ext.v + t_ext.w) h,
//   q <- dq q with dq = (cos(|w| h), sin(|w| h) w/|w|), then
//   q *= 1.5 - |q|^2/2 (|q| = 1 to first order), when w != 0;
// a fixed particle only drifts (x += dt v). cos and sin(x)/x come from x^2 =
// |w|^2 h^2 by their series (exact to double precision for x^2 < 1e-4), and
// from libm beyond, in a scalar fix-up. Each operation is that of the Eigen
// expressions the loop had (the vector dot products summed (x + y) + z, the
// quaternion product and |q|^2 as Eigen's SSE2 code orders them), so the
// results are the same bits. A test checks this against the Eigen code.
#include <cstddef>
#include <cstdint>

namespace dem::drift_kernel {

// The particle arrays, Vec3 as three packed doubles and the quaternions as
// Eigen stores them (x, y, z, w).
struct DriftArrays {
    double* x;
    double* v;
    double* w;
    double* q;
    const double* f;
    const double* t;
    const double* f_ext;
    const double* t_ext;
    const double* inv_mass;
    const double* inv_inertia;
    const std::uint8_t* fixed;
    const double* x0;  ///< positions at the last list build, or null
};

/// The half-kick, drift and rotation of particles [i0, i1). Returns their
/// external work, summed in particle order; `moved_far` is set to 1 when a
/// particle has moved more than sqrt(lim2) from x0 (or is not finite).
double first_half_step(const DriftArrays& a, std::size_t i0, std::size_t i1, double dt, double lim2,
                       int& moved_far);

}  // namespace dem::drift_kernel
