#pragma once
/// \file cell_list.hpp
/// Linked-cell neighbour search with a Verlet skin, O(N).
///
/// find_pairs() returns every pair (i, j) with |x_i - x_j| < s_i + s_j + skin,
/// ordered by (id_i, id_j) with id_i < id_j: the order does not depend on
/// storage order or on the thread count. Cells have edge
/// h >= 2 max(s) + skin, so only the 27 neighbouring cells are searched.
/// The list stays valid while no particle has moved more than skin/2 since
/// it was built (VerletTracker).
#include "dem/core/types.hpp"

#include <vector>

namespace dem {

struct Pair {
    Index i, j;  ///< storage indices, id[i] < id[j]
};

/// Reusable workspace (no allocation once it has grown to size).
class CellList {
public:
    void find_pairs(const std::vector<Vec3>& x, const std::vector<double>& s,
                    const std::vector<Id>& id, double skin, std::vector<Pair>& out);
    /// Particles in the cells overlapping an axis-aligned box, after find_pairs()
    /// (used by mesh walls). Appends storage indices to out.
    void query_box(const Vec3& lo, const Vec3& hi, std::vector<Index>& out) const;

private:
    Vec3 origin_{0, 0, 0};
    double h_ = 1;
    long nx_ = 0, ny_ = 0, nz_ = 0;
    std::vector<Index> cell_start_, cell_items_, cell_of_, cell_next_;
    // One list per thread, each on cache lines of its own: adjacent vector
    // headers would share a line that every push_back writes (false sharing).
    struct alignas(64) ThreadPairs {
        std::vector<Pair> v;
    };
    std::vector<ThreadPairs> per_thread_;
    struct Keyed { Id a, b; Pair p; };
    std::vector<Keyed> keyed_;
};

/// Tracks displacements since the last rebuild.
class VerletTracker {
public:
    void reset(const std::vector<Vec3>& x) { x0_ = x; }
    /// Positions at the last reset (the integrator tests displacements in
    /// its own loop against these).
    const std::vector<Vec3>& reference() const { return x0_; }
    /// True when some particle moved more than skin/2 (or the count changed).
    bool needs_rebuild(const std::vector<Vec3>& x, double skin) const;

private:
    std::vector<Vec3> x0_;
};

/// Brute-force O(N^2) reference for tests.
std::vector<Pair> find_pairs_brute_force(const std::vector<Vec3>& x, const std::vector<double>& s,
                                         const std::vector<Id>& id, double skin);

}  // namespace dem
