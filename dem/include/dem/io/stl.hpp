#pragma once
// STL wall geometry: reading (ASCII and binary), writing, and the few mesh
// checks a wall needs before it is used for contact.

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dem::io {

/// An indexed triangle surface. Triangles are counter-clockwise seen from
/// outside (outward normals), as STL specifies.
struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;
};

/// What read_stl found, for logs and for checks that a wall is clean.
struct StlReadInfo {
    bool binary = false;
    std::string name;                   ///< solid name (ASCII) or header text (binary)
    std::size_t triangles_in_file = 0;  ///< facets before degenerate ones were dropped
    std::size_t degenerate_dropped = 0; ///< zero-area facets removed after welding
    std::size_t vertices_welded = 0;    ///< 3·facets − distinct vertices kept
};

/// Reads an STL file, detecting the format by the binary size rule
/// (84 + 50·n bytes, n from the header) and by content, not by the leading
/// word "solid", which many binary exporters also write. Vertices that match
/// exactly, or lie within 1e-9 of the bounding-box diagonal of each other,
/// are welded so the mesh is indexed and closedness can be checked; facets of
/// zero area after welding are dropped (count in `info`). File normals are
/// ignored: orientation comes from the vertex order. Throws IoError naming the
/// file and the line (ASCII) or triangle index (binary).
TriangleMesh read_stl(const std::filesystem::path& path, StlReadInfo* info = nullptr);

/// Writes binary STL (float32, so coordinates are rounded) atomically. The
/// header holds `name`, prefixed if it starts with "solid" because naive
/// readers take such files for ASCII.
void write_stl_binary(const std::filesystem::path& path, const TriangleMesh& mesh,
                      std::string_view name = "clamfoam");

/// Writes ASCII STL with 17 significant digits (exact round trip) atomically.
void write_stl_ascii(const std::filesystem::path& path, const TriangleMesh& mesh,
                     std::string_view name = "clamfoam");

/// Signed enclosed volume by the divergence theorem; positive for a closed
/// mesh with outward normals. Meaningless for an open mesh.
double mesh_volume(const TriangleMesh& mesh);

/// True if every edge is shared by exactly two triangles that traverse it in
/// opposite directions (closed, consistently oriented, manifold). An empty
/// mesh is not closed.
bool mesh_is_closed(const TriangleMesh& mesh);

/// Component-wise bounds of the vertices; throw IoError for an empty mesh.
Eigen::Vector3d mesh_bbox_min(const TriangleMesh& mesh);
Eigen::Vector3d mesh_bbox_max(const TriangleMesh& mesh);

} // namespace dem::io
