#pragma once
/// \file vec3_columns.hpp
/// A sequence of Vec3 stored as three contiguous columns x, y, z, for data
/// that vector loops read and write component by component (the bond
/// history, bonds.hpp).
#include "dem/core/types.hpp"

#include <vector>

namespace dem {

/// The doubles of a std::vector<Vec3> (x0 y0 z0 x1 ...), for raw loops.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
inline double* flat(std::vector<Vec3>& v) { return reinterpret_cast<double*>(v.data()); }
inline const double* flat(const std::vector<Vec3>& v) { return reinterpret_cast<const double*>(v.data()); }

struct Vec3Columns {
    std::vector<double> x, y, z;

    std::size_t size() const { return x.size(); }
    Vec3 get(std::size_t k) const { return Vec3(x[k], y[k], z[k]); }
    void set(std::size_t k, const Vec3& v)
    {
        x[k] = v.x();
        y[k] = v.y();
        z[k] = v.z();
    }
    void push_back(const Vec3& v)
    {
        x.push_back(v.x());
        y.push_back(v.y());
        z.push_back(v.z());
    }
};

}  // namespace dem
