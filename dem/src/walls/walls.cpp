#include "dem/walls/walls.hpp"

#include <cmath>

namespace dem {

void MeshWall::move_to(double t)
{
    vertices.resize(vertices0.size());
    const double wn = angular_velocity.norm();
    const Vec3 c = centre(t);
    if (wn == 0.0) {
        for (std::size_t i = 0; i < vertices0.size(); ++i) vertices[i] = vertices0[i] + velocity * t;
        return;
    }
    const Eigen::AngleAxisd rot(wn * t, angular_velocity / wn);
    const Eigen::Matrix3d R = rot.toRotationMatrix();
    for (std::size_t i = 0; i < vertices0.size(); ++i) vertices[i] = c + R * (vertices0[i] - centre0);
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                               TriFeature& feature)
{
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) { feature = TriFeature::vertex0; return a; }
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) { feature = TriFeature::vertex1; return b; }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        feature = TriFeature::edge01;
        return a + d1 / (d1 - d3) * ab;
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) { feature = TriFeature::vertex2; return c; }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        feature = TriFeature::edge20;
        return a + d2 / (d2 - d6) * ac;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        feature = TriFeature::edge12;
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    }
    const double denom = 1.0 / (va + vb + vc);
    feature = TriFeature::face;
    return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace dem
