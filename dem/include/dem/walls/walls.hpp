#pragma once
/// \file walls.hpp
/// Rigid walls with prescribed motion: infinite planes and triangle meshes
/// (from STL). A wall is a body of infinite mass and radius for the contact
/// law, so a sphere-wall contact uses R* = r_i and m* = m_i with the pair
/// constants of (particle material, wall material).
///
/// Motion: a plane translates, x_p(t) = x_p0 + v t. A mesh translates and
/// rotates rigidly about its centre c(t) = c_0 + v t with a constant
/// angular velocity w: x(t) = c(t) + R(w t) (x_0 - c_0); the wall velocity
/// at a point is v + w x (x - c(t)).
/// Each wall records the total contact force on it and the torque about its
/// reference point (the plane point or the mesh centre) every step:
///   F_wall = -sum_c F_c,  T_wall = sum_c (x_c - x_ref) x (-F_c) - M_roll,c.
///
/// Mesh contacts: a sphere touches a triangle where the closest point of the
/// triangle (its face, one of its edges or one of its vertices) is nearer
/// than r; the normal runs from the centre to that point and the overlap is
/// r - distance. A sphere on a shared edge or vertex is seen by several
/// triangles, so the candidates are taken faces first, then edges, then
/// vertices, and one is dropped when (a) its edge or vertex belongs to an
/// accepted face, (b) it is the same edge or vertex as an accepted one, (c)
/// it is a vertex of an accepted edge, or (d) its contact point lies within
/// 1e-8 r of an accepted one (two coplanar faces meeting at their edge). On
/// a flat mesh this gives exactly one contact, the plane's. The tangential
/// and rolling histories belong to a (particle, triangle) candidate; when a
/// contact moves onto a triangle that shares a vertex with the one that held
/// it (a sphere sliding across an edge), its history moves along. Tested in
/// tests/walls/test_mesh_wall.cpp against a plane and against Hertz theory.
#include "dem/core/types.hpp"

#include <array>
#include <string>
#include <vector>

namespace dem {

struct PlaneWall {
    std::string name;
    int material = -1;
    Vec3 point0{0, 0, 0};   ///< a point of the plane at t = 0, m
    Vec3 normal{0, 0, 1};   ///< unit normal, pointing to the particles' side
    Vec3 velocity{0, 0, 0}; ///< m/s
    Vec3 point(double t) const { return point0 + velocity * t; }
};

struct MeshWall {
    std::string name;
    int material = -1;
    std::vector<Vec3> vertices0;            ///< at t = 0, m
    std::vector<std::array<int, 3>> triangles;
    Vec3 centre0{0, 0, 0};
    Vec3 velocity{0, 0, 0};
    Vec3 angular_velocity{0, 0, 0};         ///< rad/s about the centre
    std::vector<Vec3> vertices;             ///< current positions
    void move_to(double t);
    Vec3 centre(double t) const { return centre0 + velocity * t; }
    Vec3 velocity_at(const Vec3& x, double t) const { return velocity + angular_velocity.cross(x - centre(t)); }
};

/// Where the closest point of a triangle lies: its interior, an edge or a vertex.
enum class TriFeature : std::uint8_t { face, edge01, edge12, edge20, vertex0, vertex1, vertex2 };

/// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision
/// Detection, 5.1.5), and which feature it lies on.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                               TriFeature& feature);

/// Per-step wall loads: force on the wall (sum of reactions), N, and torque
/// about its reference point, N m.
struct WallLoad {
    Vec3 force{0, 0, 0};
    Vec3 torque{0, 0, 0};
};

/// The largest load on a wall over a run: |F| (N), the load then and the time (s).
struct WallPeak {
    double magnitude = 0.0;
    Vec3 force{0, 0, 0};
    double time = 0.0;
};

}  // namespace dem
