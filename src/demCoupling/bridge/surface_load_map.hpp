#pragma once
/// \file surface_load_map.hpp
/// Surface-load mapping: fluid face forces on the clam patch -> forces and
/// torques on the surface shell particles, conserving the total force and
/// the total moment about any point to round-off.
///
/// Plain C++11 (no OpenFOAM, no Eigen), so the same code is called by the
/// OpenFOAM coupling library and by an OpenFOAM-free unit test. Arrays are
/// flat, 3 doubles per point (x0 y0 z0 x1 y1 z1 ...).
///
/// Equations. Face f has centre c_f and fluid force F_f (pressure plus wall
/// shear, on the body). Each face is assigned to the surface particle i(f)
/// nearest to c_f (ties: lowest index). With x_i the particle centres and c
/// the reference point (the clam centre), the patch integrals are
///     F = sum_f F_f,        M = sum_f (c_f - c) x F_f.                 (1)
/// Accumulation (linear in the faces, so partial sums over MPI ranks add):
///     F_i = sum_{f: i(f)=i} F_f,
///     C_i = sum_{f: i(f)=i} (c_f - x_i) x F_f.                         (2)
/// Moment correction, two choices:
///   - couple (default): particle torques T_i = C_i. Then
///       sum_i F_i = F  and  sum_i [(x_i - c) x F_i + T_i] = M          (3)
///     exactly: each face force is moved to the particle centre together
///     with its transfer couple, which is the rigid-body equivalent load.
///   - minimumNorm: no particle torques; the forces get the smallest (in
///     sum_i |dF_i|^2) correction dF_i with sum_i dF_i = 0 and
///     sum_i (x_i - c) x dF_i = dM = M - sum_i (x_i - c) x F_i:
///       dF_i = lambda x s_i,  s_i = x_i - xbar,  xbar = mean of x_i,
///       J lambda = dM,  J = sum_i (|s_i|^2 I - s_i s_i^T),             (4)
///     (Lagrange multipliers; J is the second-moment tensor of the surface
///     particles, positive definite unless they are collinear).
/// Defects are reported relative to the load scales
///     S_F = sum_f |F_f|,  S_M = sum_f |c_f - c| |F_f|,                 (5)
/// because a nearly balanced load (uniform pressure) has |F| << S_F and
/// round-off is relative to S_F.
#include <cstddef>
#include <string>
#include <vector>

namespace clamfoam {

/// Nearest point of a fixed point set, on a uniform grid; exact (the same
/// answer as brute force, ties to the lowest index).
class NearestPointLocator {
public:
    NearestPointLocator() = default;
    /// Builds the grid over n points (3 n doubles).
    void build(const double* points, std::size_t n);
    /// Index of the point nearest to q (3 doubles). Requires size() > 0.
    std::size_t nearest(const double* q) const;
    std::size_t size() const { return n_; }

private:
    void cell_of(const double* q, long c[3]) const;
    std::vector<double> x_;
    std::size_t n_ = 0;
    double lo_[3] = {0, 0, 0};
    double h_ = 1;
    long dims_[3] = {1, 1, 1};
    std::vector<std::size_t> start_, items_;  // CSR: cell -> point indices
};

/// How the moment defect of the nearest-particle assignment is closed.
enum class MomentCorrection { couple, minimumNorm };

/// "couple" or "minimumNorm"; throws std::invalid_argument listing both.
MomentCorrection moment_correction_from_name(const std::string& name);
const char* moment_correction_name(MomentCorrection m);

/// Adds Eq. (2) for n_faces faces into force_acc and couple_acc (3 per
/// particle, not cleared), and the face loads' scales Eq. (5) into
/// scales[0..1] (not cleared). assignment[f] is the particle of face f.
void accumulate_face_loads(const double* face_centres, const double* face_forces, std::size_t n_faces,
                           const std::size_t* assignment, const double* particle_x, const double* centre,
                           double* force_acc, double* couple_acc, double* scales);

/// Conservation check of a mapped load: totals over particles against
/// targets F, M (Eq. 1), relative to the scales (Eq. 5).
struct MappingDefect {
    double force = 0;   ///< |sum_i F_i - F| / S_F
    double moment = 0;  ///< |sum_i (x_i - c) x F_i + T_i - M| / S_M
};

/// Turns the (reduced) accumulation into particle forces and torques, Eq. (3)
/// or (4). target_force and target_moment are Eq. (1) about `centre`.
/// Returns the conservation defect of the result.
MappingDefect finish_surface_loads(MomentCorrection mode, std::size_t n, const double* particle_x,
                                   const double* centre, const double* force_acc, const double* couple_acc,
                                   const double* target_force, const double* target_moment,
                                   const double* scales, double* force_out, double* torque_out);

/// Totals of particle loads: force and moment about `centre`
/// (sum_i (x_i - c) x F_i + T_i), 3 doubles each.
void particle_load_totals(std::size_t n, const double* particle_x, const double* centre, const double* force,
                          const double* torque, double* total_force, double* total_moment);

}  // namespace clamfoam
