#pragma once
/// \file geometry.hpp
/// Clam shell geometry: the parametric quadrangular-ovate bivalve, and the
/// signed depth below a closed triangulated surface (parametric or STL).
///
/// Parametric shape (model frame: x anterior -> posterior along the length L,
/// y across the width W, valve to valve, z ventral -> dorsal along the
/// height H). With a = L/2, b = H/2, c = W/2, the solid is
///   g(x, y, z) = |x'/a|^n + |z/b|^n + |y/c|^m <= 1,
///   x' = x - delta ((z/b + 1)/2)^2,   delta = (u - 1/2) L,
/// a superellipsoid whose outline in the x-z plane is quadrangular-ovate
/// (n > 2 squares it off), inflated across y (m < 2 gives the lens-like
/// valve margin), and sheared so that the dorsal apex, the umbo, sits at the
/// fraction u of the length from the anterior end while the ventral margin
/// stays symmetric. The two valves are the halves y > 0 and y < 0; they
/// meet at the commissure plane y = 0, and the hinge line runs along the
/// dorsal margin (z > 0) of that plane. The solid is star-shaped about the
/// origin for |delta| < a/2, so the surface is meshed by projecting a
/// subdivided icosahedron radially onto g = 1 (bisection on each ray).
///
/// Depth. For a closed, outward-oriented mesh, depth(p) = +dist(p, S) inside
/// and -dist(p, S) outside; inside is decided by the parity of crossings of a
/// ray in +z. Closest-triangle queries use a uniform bin grid.
#include "dem/core/types.hpp"
#include "dem/io/stl.hpp"

#include <array>
#include <vector>

namespace dem::clam {

struct ShellShape {
    double length = 37e-3;            ///< L, m (anterior-posterior)
    double height = 32e-3;            ///< H, m (ventral-dorsal)
    double width = 24e-3;             ///< W, m (valve to valve, both valves)
    double umbo_position = 0.45;      ///< u, fraction of L from the anterior end, (0.25, 0.75)
    double outline_exponent = 2.3;    ///< n, [1.5, 4]
    double inflation_exponent = 1.8;  ///< m, [1.2, 3]
};

/// g(x) of the doc block (g < 1 inside).
double shape_function(const ShellShape& s, const Vec3& p);
/// The closed outer surface, outward normals; `subdivisions` of the
/// icosahedron (4: 5120 triangles, 5: 20480).
io::TriangleMesh parametric_surface(const ShellShape& s, int subdivisions = 5);

/// Signed depth below a closed triangle surface.
class SurfaceDepth {
public:
    explicit SurfaceDepth(io::TriangleMesh mesh);
    /// + inside, - outside, m.
    double depth(const Vec3& p) const;
    /// Depth and the closest surface point.
    double depth(const Vec3& p, Vec3& closest) const;
    /// Depth with |depth| capped at `cap` (faster: the search stops there).
    double depth_capped(const Vec3& p, double cap) const;
    bool inside(const Vec3& p) const;
    /// Trilinear interpolation of the depth (capped at `cap`) on a lattice
    /// of spacing `h`, filled lazily; error O(h^2 curvature). Call
    /// enable_lattice() first. Not thread-safe.
    void enable_lattice(double h, double cap);
    double depth_interpolated(const Vec3& p) const;
    /// Moves p along the local normal so that its depth becomes d.
    Vec3 project_to_depth(const Vec3& p, double d) const;
    const io::TriangleMesh& mesh() const { return mesh_; }
    Vec3 lo() const { return lo_; }
    Vec3 hi() const { return hi_; }

private:
    double unsigned_distance(const Vec3& p, Vec3& closest, double cap) const;
    int ray_crossings(const Vec3& p, bool& degenerate) const;
    io::TriangleMesh mesh_;
    Vec3 lo_, hi_;
    // 3-D bins for closest-point queries.
    double h_ = 0;
    std::array<int, 3> n_{};
    std::vector<int> off_, tri_;
    std::vector<int> bdist_;  // Chebyshev bin distance to the nearest bin with triangles
    // 2-D (x, y) bins for the +z ray parity.
    double h2_ = 0;
    std::array<int, 2> n2_{};
    std::vector<int> off2_, tri2_;
    // Lazily filled depth lattice.
    double lh_ = 0, lcap_ = 0;
    Vec3 llo_;
    std::array<int, 3> ln_{};
    mutable std::vector<float> lat_;
};

}  // namespace dem::clam
