// Surface-load mapping; equations in surface_load_map.hpp.
#include "surface_load_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace clamfoam {

namespace {

inline void cross(const double* a, const double* b, double* r)
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

inline double norm(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

inline double dist2(const double* a, const double* b)
{
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
}

}  // namespace

void NearestPointLocator::build(const double* points, std::size_t n)
{
    n_ = n;
    x_.assign(points, points + 3 * n);
    if (n == 0) return;
    double hi[3];
    for (int k = 0; k < 3; ++k) lo_[k] = hi[k] = points[k];
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) {
            lo_[k] = std::min(lo_[k], points[3 * i + k]);
            hi[k] = std::max(hi[k], points[3 * i + k]);
        }
    // About two points per cell for points on a surface: a cell edge of
    // about twice the mean spacing of n points spread over the box faces.
    double ext[3], area = 0;
    for (int k = 0; k < 3; ++k) ext[k] = hi[k] - lo_[k];
    area = 2 * (ext[0] * ext[1] + ext[1] * ext[2] + ext[2] * ext[0]);
    const double emax = std::max(ext[0], std::max(ext[1], ext[2]));
    h_ = area > 0 ? 2 * std::sqrt(area / static_cast<double>(n)) : (emax > 0 ? emax : 1.0);
    if (!(h_ > 0)) h_ = 1.0;
    for (int k = 0; k < 3; ++k) dims_[k] = std::max(1L, static_cast<long>(ext[k] / h_) + 1);
    const std::size_t ncell = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
    start_.assign(ncell + 1, 0);
    std::vector<std::size_t> cell(n);
    for (std::size_t i = 0; i < n; ++i) {
        long c[3];
        cell_of(&x_[3 * i], c);
        cell[i] = static_cast<std::size_t>((c[2] * dims_[1] + c[1]) * dims_[0] + c[0]);
        ++start_[cell[i] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
    items_.assign(n, 0);
    std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) items_[next[cell[i]]++] = i;  // ascending index per cell
}

void NearestPointLocator::cell_of(const double* q, long c[3]) const
{
    for (int k = 0; k < 3; ++k) {
        const long v = static_cast<long>(std::floor((q[k] - lo_[k]) / h_));
        c[k] = std::min(std::max(v, 0L), dims_[k] - 1);
    }
}

std::size_t NearestPointLocator::nearest(const double* q) const
{
    if (n_ == 0) throw std::logic_error("NearestPointLocator::nearest: no points");
    long c0[3];
    cell_of(q, c0);
    double best = std::numeric_limits<double>::infinity();
    std::size_t besti = 0;
    const long rmax = std::max(dims_[0], std::max(dims_[1], dims_[2]));
    for (long r = 0; r <= rmax; ++r) {
        // Cells at Chebyshev distance exactly r from c0.
        for (long iz = c0[2] - r; iz <= c0[2] + r; ++iz) {
            if (iz < 0 || iz >= dims_[2]) continue;
            for (long iy = c0[1] - r; iy <= c0[1] + r; ++iy) {
                if (iy < 0 || iy >= dims_[1]) continue;
                const bool yzShell = (iz == c0[2] - r || iz == c0[2] + r || iy == c0[1] - r || iy == c0[1] + r);
                for (long ix = c0[0] - r; ix <= c0[0] + r; ix += (yzShell || r == 0) ? 1 : 2 * r) {
                    if (ix < 0 || ix >= dims_[0]) continue;
                    const std::size_t cell = static_cast<std::size_t>((iz * dims_[1] + iy) * dims_[0] + ix);
                    for (std::size_t k = start_[cell]; k < start_[cell + 1]; ++k) {
                        const std::size_t i = items_[k];
                        const double d = dist2(q, &x_[3 * i]);
                        if (d < best || (d == best && i < besti)) {
                            best = d;
                            besti = i;
                        }
                    }
                }
            }
        }
        // Unvisited cells (ring >= r + 1) are at least r h away, also for a
        // query outside the grid (clamped to its nearest cell).
        const double bound = static_cast<double>(r) * h_;
        if (best < bound * bound) break;
    }
    return besti;
}

MomentCorrection moment_correction_from_name(const std::string& name)
{
    if (name == "couple") return MomentCorrection::couple;
    if (name == "minimumNorm") return MomentCorrection::minimumNorm;
    throw std::invalid_argument("unknown moment correction '" + name + "'; valid: couple, minimumNorm");
}

const char* moment_correction_name(MomentCorrection m)
{
    return m == MomentCorrection::couple ? "couple" : "minimumNorm";
}

void accumulate_face_loads(const double* face_centres, const double* face_forces, std::size_t n_faces,
                           const std::size_t* assignment, const double* particle_x, const double* centre,
                           double* force_acc, double* couple_acc, double* scales)
{
    for (std::size_t f = 0; f < n_faces; ++f) {
        const double* cf = face_centres + 3 * f;
        const double* Ff = face_forces + 3 * f;
        const std::size_t i = assignment[f];
        const double* xi = particle_x + 3 * i;
        const double lever[3] = {cf[0] - xi[0], cf[1] - xi[1], cf[2] - xi[2]};
        double c[3];
        cross(lever, Ff, c);
        for (int k = 0; k < 3; ++k) {
            force_acc[3 * i + k] += Ff[k];
            couple_acc[3 * i + k] += c[k];
        }
        const double arm[3] = {cf[0] - centre[0], cf[1] - centre[1], cf[2] - centre[2]};
        scales[0] += norm(Ff);
        scales[1] += norm(arm) * norm(Ff);
    }
}

void particle_load_totals(std::size_t n, const double* particle_x, const double* centre, const double* force,
                          const double* torque, double* total_force, double* total_moment)
{
    for (int k = 0; k < 3; ++k) total_force[k] = total_moment[k] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double r[3] = {particle_x[3 * i] - centre[0], particle_x[3 * i + 1] - centre[1],
                             particle_x[3 * i + 2] - centre[2]};
        double m[3];
        cross(r, force + 3 * i, m);
        for (int k = 0; k < 3; ++k) {
            total_force[k] += force[3 * i + k];
            total_moment[k] += m[k] + (torque ? torque[3 * i + k] : 0.0);
        }
    }
}

MappingDefect finish_surface_loads(MomentCorrection mode, std::size_t n, const double* particle_x,
                                   const double* centre, const double* force_acc, const double* couple_acc,
                                   const double* target_force, const double* target_moment,
                                   const double* scales, double* force_out, double* torque_out)
{
    std::copy(force_acc, force_acc + 3 * n, force_out);
    if (mode == MomentCorrection::couple) {
        std::copy(couple_acc, couple_acc + 3 * n, torque_out);
    } else {
        std::fill(torque_out, torque_out + 3 * n, 0.0);
        double F[3], M[3];
        particle_load_totals(n, particle_x, centre, force_acc, nullptr, F, M);
        const double dM[3] = {target_moment[0] - M[0], target_moment[1] - M[1], target_moment[2] - M[2]};
        double xbar[3] = {0, 0, 0};
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) xbar[k] += particle_x[3 * i + k];
        for (int k = 0; k < 3; ++k) xbar[k] /= static_cast<double>(n > 0 ? n : 1);
        // J = sum (|s|^2 I - s s^T), Eq. (4); symmetric 3x3.
        double J[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
        for (std::size_t i = 0; i < n; ++i) {
            const double s[3] = {particle_x[3 * i] - xbar[0], particle_x[3 * i + 1] - xbar[1],
                                 particle_x[3 * i + 2] - xbar[2]};
            const double s2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) J[a][b] += (a == b ? s2 : 0.0) - s[a] * s[b];
        }
        // lambda = J^-1 dM by the adjugate.
        const double A00 = J[1][1] * J[2][2] - J[1][2] * J[2][1];
        const double A01 = J[0][2] * J[2][1] - J[0][1] * J[2][2];
        const double A02 = J[0][1] * J[1][2] - J[0][2] * J[1][1];
        const double A11 = J[0][0] * J[2][2] - J[0][2] * J[2][0];
        const double A12 = J[0][2] * J[1][0] - J[0][0] * J[1][2];
        const double A22 = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        const double det = J[0][0] * A00 + J[0][1] * (J[1][2] * J[2][0] - J[1][0] * J[2][2]) + J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        const double trace = J[0][0] + J[1][1] + J[2][2];
        if (!(std::fabs(det) > 1e-12 * trace * trace * trace))
            throw std::runtime_error("minimumNorm moment correction: the surface particles are (nearly) collinear");
        const double lam[3] = {(A00 * dM[0] + A01 * dM[1] + A02 * dM[2]) / det,
                               (A01 * dM[0] + A11 * dM[1] + A12 * dM[2]) / det,
                               (A02 * dM[0] + A12 * dM[1] + A22 * dM[2]) / det};
        for (std::size_t i = 0; i < n; ++i) {
            const double s[3] = {particle_x[3 * i] - xbar[0], particle_x[3 * i + 1] - xbar[1],
                                 particle_x[3 * i + 2] - xbar[2]};
            double d[3];
            cross(lam, s, d);
            for (int k = 0; k < 3; ++k) force_out[3 * i + k] += d[k];
        }
    }
    MappingDefect defect;
    double F[3], M[3];
    particle_load_totals(n, particle_x, centre, force_out, torque_out, F, M);
    const double dF[3] = {F[0] - target_force[0], F[1] - target_force[1], F[2] - target_force[2]};
    const double dM[3] = {M[0] - target_moment[0], M[1] - target_moment[1], M[2] - target_moment[2]};
    defect.force = scales[0] > 0 ? norm(dF) / scales[0] : norm(dF);
    defect.moment = scales[1] > 0 ? norm(dM) / scales[1] : norm(dM);
    return defect;
}

}  // namespace clamfoam
