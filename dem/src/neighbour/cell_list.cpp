#include "dem/neighbour/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <omp.h>

namespace dem {

void CellList::find_pairs(const std::vector<Vec3>& x, const std::vector<double>& s,
                          const std::vector<Id>& id, double skin, std::vector<Pair>& out)
{
    out.clear();
    const std::size_t n = x.size();
    if (n == 0) return;
    Vec3 lo = x[0], hi = x[0];
    double smax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        lo = lo.cwiseMin(x[i]);
        hi = hi.cwiseMax(x[i]);
        smax = std::max(smax, s[i]);
    }
    if (!std::isfinite(lo.sum()) || !std::isfinite(hi.sum()))
        throw StateError("neighbour search: a particle position is not finite");
    h_ = 2.0 * smax + skin;
    const Vec3 ext = hi - lo;
    // Finite but absurd: an unstable run (its cell counts would overflow).
    if (ext.maxCoeff() > 1e9 * h_) {
        std::ostringstream m;
        m << "neighbour search: the particles spread over " << ext.maxCoeff() << " m, " << ext.maxCoeff() / h_
          << " times the search distance " << h_ << " m: the state has blown up (a time step above the critical one?)";
        throw StateError(m.str());
    }
    // Keep the grid at most a few cells per particle (sparse, spread-out systems).
    for (;;) {
        nx_ = static_cast<long>(ext.x() / h_) + 1;
        ny_ = static_cast<long>(ext.y() / h_) + 1;
        nz_ = static_cast<long>(ext.z() / h_) + 1;
        if (static_cast<double>(nx_) * ny_ * nz_ <= 4.0 * n + 64) break;
        h_ *= 1.5;
    }
    origin_ = lo;
    const std::size_t ncell = static_cast<std::size_t>(nx_ * ny_ * nz_);
    cell_start_.assign(ncell + 1, 0);
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 r = (x[i] - origin_) / h_;
        const long cx = std::min(nx_ - 1, static_cast<long>(r.x()));
        const long cy = std::min(ny_ - 1, static_cast<long>(r.y()));
        const long cz = std::min(nz_ - 1, static_cast<long>(r.z()));
        cell_of_[i] = static_cast<Index>((cz * ny_ + cy) * nx_ + cx);
        ++cell_start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_items_.resize(n);
    cell_next_.assign(cell_start_.begin(), cell_start_.end() - 1);  // counting sort
    for (std::size_t i = 0; i < n; ++i) cell_items_[cell_next_[cell_of_[i]]++] = static_cast<Index>(i);

    const int nt = omp_get_max_threads();
    if (static_cast<int>(per_thread_.size()) < nt) per_thread_.resize(nt);
    for (int t = 0; t < nt; ++t) per_thread_[t].v.clear();  // a smaller team leaves some unused
#pragma omp parallel
    {
        std::vector<Pair>& mine = per_thread_[omp_get_thread_num()].v;
#pragma omp for schedule(static)
        for (long i = 0; i < static_cast<long>(n); ++i) {
            const Index c = cell_of_[i];
            const long cx = c % nx_, cy = (c / nx_) % ny_, cz = c / (nx_ * ny_);
            for (long dz = -1; dz <= 1; ++dz) {
                const long z = cz + dz;
                if (z < 0 || z >= nz_) continue;
                for (long dy = -1; dy <= 1; ++dy) {
                    const long y = cy + dy;
                    if (y < 0 || y >= ny_) continue;
                    for (long dx = -1; dx <= 1; ++dx) {
                        const long xx = cx + dx;
                        if (xx < 0 || xx >= nx_) continue;
                        const long cell = (z * ny_ + y) * nx_ + xx;
                        for (Index q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) {
                            const Index j = cell_items_[q];
                            if (id[j] <= id[i]) continue;
                            const double cut = s[i] + s[j] + skin;
                            if ((x[j] - x[i]).squaredNorm() < cut * cut)
                                mine.push_back(Pair{static_cast<Index>(i), j});
                        }
                    }
                }
            }
        }
    }
    // Ids increasing with the storage index (the usual case): the threads'
    // lists, each over a run of i in order (static schedule), come out in
    // id_i order, so only each i's few pairs need sorting, by id_j.
    bool ids_in_order = true;
    for (std::size_t i = 1; i < n && ids_in_order; ++i) ids_in_order = id[i] > id[i - 1];
    if (ids_in_order) {
        for (int t = 0; t < nt; ++t) out.insert(out.end(), per_thread_[t].v.begin(), per_thread_[t].v.end());
        for (std::size_t k0 = 0; k0 < out.size();) {
            std::size_t k1 = k0 + 1;
            while (k1 < out.size() && out[k1].i == out[k0].i) ++k1;
            for (std::size_t k = k0 + 1; k < k1; ++k) {  // insertion sort of the run by id_j
                const Pair p = out[k];
                std::size_t q = k;
                for (; q > k0 && id[out[q - 1].j] > id[p.j]; --q) out[q] = out[q - 1];
                out[q] = p;
            }
            k0 = k1;
        }
        return;
    }
    keyed_.clear();
    for (int t = 0; t < nt; ++t)
        for (const Pair& p : per_thread_[t].v) keyed_.push_back(Keyed{id[p.i], id[p.j], p});
    std::sort(keyed_.begin(), keyed_.end(), [](const Keyed& u, const Keyed& v) {
        return u.a != v.a ? u.a < v.a : u.b < v.b;
    });
    out.resize(keyed_.size());
    for (std::size_t k = 0; k < keyed_.size(); ++k) out[k] = keyed_[k].p;
}

void CellList::query_box(const Vec3& lo, const Vec3& hi, std::vector<Index>& out) const
{
    if (nx_ == 0) return;
    auto clampc = [](long v, long nmax) { return std::max(0L, std::min(nmax - 1, v)); };
    const Vec3 a = (lo - origin_) / h_, b = (hi - origin_) / h_;
    if (b.x() < 0 || b.y() < 0 || b.z() < 0) return;
    if (a.x() >= nx_ || a.y() >= ny_ || a.z() >= nz_) return;
    const long x0 = clampc(static_cast<long>(std::floor(a.x())), nx_), x1 = clampc(static_cast<long>(b.x()), nx_);
    const long y0 = clampc(static_cast<long>(std::floor(a.y())), ny_), y1 = clampc(static_cast<long>(b.y()), ny_);
    const long z0 = clampc(static_cast<long>(std::floor(a.z())), nz_), z1 = clampc(static_cast<long>(b.z()), nz_);
    for (long z = z0; z <= z1; ++z)
        for (long y = y0; y <= y1; ++y)
            for (long x = x0; x <= x1; ++x) {
                const long cell = (z * ny_ + y) * nx_ + x;
                for (Index q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) out.push_back(cell_items_[q]);
            }
}

bool VerletTracker::needs_rebuild(const std::vector<Vec3>& x, double skin) const
{
    if (x.size() != x0_.size()) return true;
    const double lim2 = 0.25 * skin * skin;
    const long n = static_cast<long>(x.size());
    int flag = 0;
#pragma omp parallel for schedule(static) reduction(| : flag)
    for (long i = 0; i < n; ++i)
        if (!((x[i] - x0_[i]).squaredNorm() <= lim2)) flag |= 1;  // NaN also triggers
    return flag != 0;
}

std::vector<Pair> find_pairs_brute_force(const std::vector<Vec3>& x, const std::vector<double>& s,
                                         const std::vector<Id>& id, double skin)
{
    std::vector<Pair> out;
    for (Index i = 0; i < x.size(); ++i)
        for (Index j = 0; j < x.size(); ++j) {
            if (id[j] <= id[i]) continue;
            const double cut = s[i] + s[j] + skin;
            if ((x[j] - x[i]).squaredNorm() < cut * cut) out.push_back(Pair{i, j});
        }
    std::sort(out.begin(), out.end(), [&](const Pair& u, const Pair& v) {
        return id[u.i] != id[v.i] ? id[u.i] < id[v.i] : id[u.j] < id[v.j];
    });
    return out;
}

}  // namespace dem
