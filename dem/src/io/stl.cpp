#include "dem/io/stl.hpp"

#include "dem/io/atomic_file.hpp"
#include "dem/io/errors.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <unordered_map>

namespace dem::io {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t header_bytes = 84;
constexpr std::size_t facet_bytes = 50;

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const char x = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
        const char y = b[i] >= 'A' && b[i] <= 'Z' ? static_cast<char>(b[i] - 'A' + 'a') : b[i];
        if (x != y) return false;
    }
    return true;
}

std::uint32_t get_u32(const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
           (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

float get_f32(const unsigned char* p) {
    const std::uint32_t u = get_u32(p);
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

void put_u32(std::string& out, std::uint32_t u) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((u >> (8 * i)) & 0xFFu);
}

void put_f32(std::string& out, float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    put_u32(out, u);
}

// Binary facet data nearly always holds bytes below 0x20 (zero attribute
// words, small exponents); ASCII STL never does, apart from whitespace.
bool looks_like_ascii_stl(std::string_view data) {
    std::size_t i = 0;
    while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
    if (!iequals(data.substr(i, 5), "solid")) return false;
    for (const char ch : data) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\v' && c != '\f') return false;
        if (c == 0x7F) return false;
    }
    return true;
}

struct RawFacets {
    std::vector<Eigen::Vector3d> corners; // 3 per facet
    std::string name;
};

RawFacets parse_binary(std::string_view data, const fs::path& path) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    const std::size_t n = get_u32(bytes + 80);
    RawFacets raw;
    std::string_view head = data.substr(0, 80);
    head = head.substr(0, std::min(head.find('\0'), head.size()));
    while (!head.empty() && std::isspace(static_cast<unsigned char>(head.back()))) head.remove_suffix(1);
    raw.name = std::string(head);
    raw.corners.reserve(3 * n);
    for (std::size_t t = 0; t < n; ++t) {
        const unsigned char* f = bytes + header_bytes + t * facet_bytes + 12; // skip normal
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d v(get_f32(f + 12 * k), get_f32(f + 12 * k + 4), get_f32(f + 12 * k + 8));
            if (!v.allFinite()) {
                throw IoError(path.string() + ": binary STL triangle " + std::to_string(t) +
                              ": non-finite vertex coordinate");
            }
            raw.corners.push_back(v);
        }
    }
    return raw;
}

// Line-aware tokens: solid names run to the end of their line and may hold
// spaces, so the lexer must know where lines end.
class AsciiLexer {
public:
    AsciiLexer(std::string_view s, const fs::path& path) : s_(s), path_(path) {}

    std::string_view next() {
        skip_space();
        // At the end, report the last line with content, as an editor shows it.
        if (pos_ < s_.size()) line_ = cur_line_;
        const std::size_t b = pos_;
        while (pos_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
        return s_.substr(b, pos_ - b); // empty at end of input
    }

    std::string rest_of_line() {
        while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
        const std::size_t b = pos_;
        while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
        std::string_view r = s_.substr(b, pos_ - b);
        while (!r.empty() && std::isspace(static_cast<unsigned char>(r.back()))) r.remove_suffix(1);
        return std::string(r);
    }

    [[noreturn]] void error(const std::string& msg) const {
        throw IoError(path_.string() + ":" + std::to_string(line_) + ": " + msg);
    }

    void expect(std::string_view word) {
        const std::string_view t = next();
        if (!iequals(t, word)) {
            error("expected '" + std::string(word) + "', got " + describe(t));
        }
    }

    double number() {
        const std::string_view t = next();
        std::string_view u = t;
        if (!u.empty() && u.front() == '+') u.remove_prefix(1);
        double d = 0.0;
        const auto r = std::from_chars(u.data(), u.data() + u.size(), d);
        if (u.empty() || r.ec != std::errc() || r.ptr != u.data() + u.size()) {
            error("expected a number, got " + describe(t));
        }
        if (!std::isfinite(d)) error("non-finite coordinate " + describe(t));
        return d;
    }

    static std::string describe(std::string_view t) {
        return t.empty() ? std::string("end of file") : "'" + std::string(t) + "'";
    }

private:
    void skip_space() {
        while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) {
            if (s_[pos_] == '\n') ++cur_line_;
            ++pos_;
        }
    }

    std::string_view s_;
    const fs::path& path_;
    std::size_t pos_ = 0;
    std::size_t cur_line_ = 1;
    std::size_t line_ = 1;
};

RawFacets parse_ascii(std::string_view data, const fs::path& path) {
    AsciiLexer lex(data, path);
    RawFacets raw;
    lex.expect("solid");
    raw.name = lex.rest_of_line();
    for (;;) {
        const std::string_view t = lex.next();
        if (iequals(t, "facet")) {
            lex.expect("normal");
            for (int k = 0; k < 3; ++k) lex.number();
            lex.expect("outer");
            lex.expect("loop");
            for (int k = 0; k < 3; ++k) {
                lex.expect("vertex");
                const double x = lex.number();
                const double y = lex.number();
                const double z = lex.number();
                raw.corners.emplace_back(x, y, z);
            }
            lex.expect("endloop");
            lex.expect("endfacet");
        } else if (iequals(t, "endsolid")) {
            lex.rest_of_line();
            const std::string_view after = lex.next();
            if (after.empty()) return raw;
            // Several solids in one file are common (one per surface patch).
            if (!iequals(after, "solid")) lex.error("expected 'solid' or end of file, got " + AsciiLexer::describe(after));
            lex.rest_of_line();
        } else {
            lex.error("expected 'facet' or 'endsolid', got " + AsciiLexer::describe(t));
        }
    }
}

struct CellKey {
    std::int64_t x, y, z;
    bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct CellHash {
    std::size_t operator()(const CellKey& k) const {
        std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h);
    }
};

std::int64_t bits(double d) {
    d += 0.0; // -0.0 and 0.0 are the same point
    std::int64_t b;
    std::memcpy(&b, &d, sizeof b);
    return b;
}

// Returns, for each corner, the index of its welded vertex.
std::vector<int> weld(const std::vector<Eigen::Vector3d>& corners, std::vector<Eigen::Vector3d>& out) {
    std::vector<int> id(corners.size());
    if (corners.empty()) return id;
    Eigen::Vector3d lo = corners.front(), hi = corners.front();
    for (const auto& c : corners) {
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
    }
    const double tol = 1e-9 * (hi - lo).norm();
    std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
    grid.reserve(corners.size());
    if (tol > 0.0) {
        // Cells as wide as the tolerance: any partner lies in the 27 cells
        // around a point.
        for (std::size_t i = 0; i < corners.size(); ++i) {
            const Eigen::Vector3d q = (corners[i] - lo) / tol;
            const CellKey c{static_cast<std::int64_t>(std::floor(q.x())),
                            static_cast<std::int64_t>(std::floor(q.y())),
                            static_cast<std::int64_t>(std::floor(q.z()))};
            int found = -1;
            for (std::int64_t dx = -1; dx <= 1; ++dx)
                for (std::int64_t dy = -1; dy <= 1; ++dy)
                    for (std::int64_t dz = -1; dz <= 1; ++dz) {
                        const auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
                        if (it == grid.end()) continue;
                        for (const int v : it->second) {
                            // Lowest index wins, so the result does not
                            // depend on the order cells are visited.
                            if ((out[v] - corners[i]).norm() <= tol && (found < 0 || v < found)) found = v;
                        }
                    }
            if (found < 0) {
                found = static_cast<int>(out.size());
                out.push_back(corners[i]);
                grid[c].push_back(found);
            }
            id[i] = found;
        }
    } else {
        for (std::size_t i = 0; i < corners.size(); ++i) {
            const CellKey c{bits(corners[i].x()), bits(corners[i].y()), bits(corners[i].z())};
            auto& bucket = grid[c];
            if (bucket.empty()) {
                bucket.push_back(static_cast<int>(out.size()));
                out.push_back(corners[i]);
            }
            id[i] = bucket.front();
        }
    }
    return id;
}

TriangleMesh build_mesh(const RawFacets& raw, StlReadInfo& info) {
    std::vector<Eigen::Vector3d> welded;
    const std::vector<int> id = weld(raw.corners, welded);
    const std::size_t n = raw.corners.size() / 3;
    TriangleMesh mesh;
    mesh.triangles.reserve(n);
    for (std::size_t t = 0; t < n; ++t) {
        const std::array<int, 3> tri{id[3 * t], id[3 * t + 1], id[3 * t + 2]};
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
            ++info.degenerate_dropped;
            continue;
        }
        const Eigen::Vector3d& a = welded[tri[0]];
        const Eigen::Vector3d& b = welded[tri[1]];
        const Eigen::Vector3d& c = welded[tri[2]];
        const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
        // Collinear corners: height below 1e-12 of the longest edge is
        // rounding noise, and such a facet has no usable normal.
        if ((b - a).cross(c - a).norm() <= 1e-12 * longest2) {
            ++info.degenerate_dropped;
            continue;
        }
        mesh.triangles.push_back(tri);
    }
    // Keep only referenced vertices, in first-use order of the file.
    std::vector<int> remap(welded.size(), -1);
    for (auto& tri : mesh.triangles) {
        for (int& v : tri) {
            if (remap[v] < 0) {
                remap[v] = static_cast<int>(mesh.vertices.size());
                mesh.vertices.push_back(welded[v]);
            }
            v = remap[v];
        }
    }
    info.triangles_in_file = n;
    info.vertices_welded = raw.corners.size() - mesh.vertices.size();
    return mesh;
}

std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path.string() + ": cannot open STL file");
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw IoError(path.string() + ": read failed");
    return data;
}

void check_indices(const TriangleMesh& mesh, const std::string& who) {
    const auto nv = static_cast<long long>(mesh.vertices.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (const int v : mesh.triangles[t]) {
            if (v < 0 || v >= nv) {
                throw IoError(who + ": triangle " + std::to_string(t) + " references vertex " +
                              std::to_string(v) + ", mesh has " + std::to_string(nv));
            }
        }
    }
}

Eigen::Vector3d facet_normal(const TriangleMesh& m, const std::array<int, 3>& t) {
    const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    const double len = n.norm();
    return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

void append_double(std::string& out, double d) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::general, 17);
    out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

std::string clean_name(std::string_view name) {
    std::string s(name);
    for (char& c : s) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = '_';
    }
    return s;
}

} // namespace

TriangleMesh read_stl(const fs::path& path, StlReadInfo* info) {
    const std::string data = read_all(path);
    const std::string_view view(data);
    StlReadInfo local;
    RawFacets raw;
    bool binary = false;
    if (data.size() >= header_bytes) {
        const std::size_t n = get_u32(reinterpret_cast<const unsigned char*>(data.data()) + 80);
        binary = header_bytes + facet_bytes * n == data.size();
    }
    if (binary) {
        raw = parse_binary(view, path);
    } else if (looks_like_ascii_stl(view)) {
        raw = parse_ascii(view, path);
    } else if (data.size() >= header_bytes) {
        const std::size_t n = get_u32(reinterpret_cast<const unsigned char*>(data.data()) + 80);
        const std::size_t expected = header_bytes + facet_bytes * n;
        if (data.size() < expected) {
            const std::size_t t = (data.size() - header_bytes) / facet_bytes;
            throw IoError(path.string() + ": binary STL truncated in triangle " + std::to_string(t) +
                          ": header declares " + std::to_string(n) + " triangles (" +
                          std::to_string(expected) + " bytes), file has " + std::to_string(data.size()) +
                          " bytes");
        }
        throw IoError(path.string() + ": binary STL has " + std::to_string(data.size() - expected) +
                      " bytes after triangle " + std::to_string(n == 0 ? 0 : n - 1) + " (header declares " +
                      std::to_string(n) + " triangles)");
    } else {
        throw IoError(path.string() + ": not an STL file (" + std::to_string(data.size()) +
                      " bytes: too short for binary, and not ASCII 'solid ...' text)");
    }
    if (raw.corners.size() > static_cast<std::size_t>(INT_MAX)) {
        throw IoError(path.string() + ": too many triangles for int vertex indices");
    }
    local.binary = binary;
    local.name = raw.name;
    TriangleMesh mesh = build_mesh(raw, local);
    if (info != nullptr) *info = local;
    return mesh;
}

void write_stl_binary(const fs::path& path, const TriangleMesh& mesh, std::string_view name) {
    check_indices(mesh, path.string());
    if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
        throw IoError(path.string() + ": too many triangles for binary STL");
    }
    std::string head = clean_name(name);
    if (iequals(std::string_view(head).substr(0, 5), "solid")) head = "binary " + head;
    head.resize(80, '\0');
    std::string out;
    out.reserve(header_bytes + facet_bytes * mesh.triangles.size());
    out += head;
    put_u32(out, static_cast<std::uint32_t>(mesh.triangles.size()));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3d n = facet_normal(mesh, tri);
        for (int k = 0; k < 3; ++k) put_f32(out, static_cast<float>(n[k]));
        for (const int v : tri) {
            for (int k = 0; k < 3; ++k) {
                const auto f = static_cast<float>(mesh.vertices[v][k]);
                if (!std::isfinite(f)) {
                    throw IoError(path.string() + ": triangle " + std::to_string(t) +
                                  ": coordinate not finite in float32");
                }
                put_f32(out, f);
            }
        }
        out += '\0';
        out += '\0';
    }
    write_file_atomic(path, out);
}

void write_stl_ascii(const fs::path& path, const TriangleMesh& mesh, std::string_view name) {
    check_indices(mesh, path.string());
    const std::string label = clean_name(name);
    std::string out = label.empty() ? "solid\n" : "solid " + label + "\n";
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3d n = facet_normal(mesh, tri);
        out += "  facet normal";
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            append_double(out, n[k]);
        }
        out += "\n    outer loop\n";
        for (const int v : tri) {
            if (!mesh.vertices[v].allFinite()) {
                throw IoError(path.string() + ": triangle " + std::to_string(t) + ": non-finite coordinate");
            }
            out += "      vertex";
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                append_double(out, mesh.vertices[v][k]);
            }
            out += '\n';
        }
        out += "    endloop\n  endfacet\n";
    }
    out += label.empty() ? "endsolid\n" : "endsolid " + label + "\n";
    write_file_atomic(path, out);
}

double mesh_volume(const TriangleMesh& mesh) {
    if (mesh.triangles.empty()) return 0.0;
    check_indices(mesh, "mesh_volume");
    // Relative to the box centre: far from the origin the plain formula
    // cancels away most digits.
    const Eigen::Vector3d c = 0.5 * (mesh_bbox_min(mesh) + mesh_bbox_max(mesh));
    double six_v = 0.0;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d a = mesh.vertices[t[0]] - c;
        const Eigen::Vector3d b = mesh.vertices[t[1]] - c;
        const Eigen::Vector3d d = mesh.vertices[t[2]] - c;
        six_v += a.dot(b.cross(d));
    }
    return six_v / 6.0;
}

bool mesh_is_closed(const TriangleMesh& mesh) {
    if (mesh.triangles.empty()) return false;
    check_indices(mesh, "mesh_is_closed");
    auto key = [](int a, int b) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
    };
    std::unordered_map<std::uint64_t, int> directed;
    directed.reserve(3 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
        for (int k = 0; k < 3; ++k) {
            // A directed edge used twice means two triangles disagree on
            // orientation or more than two meet at the edge.
            if (++directed[key(t[k], t[(k + 1) % 3])] > 1) return false;
        }
    }
    for (const auto& kv : directed) {
        const auto a = static_cast<int>(kv.first >> 32);
        const auto b = static_cast<int>(kv.first & 0xFFFFFFFFu);
        if (directed.find(key(b, a)) == directed.end()) return false;
    }
    return true;
}

Eigen::Vector3d mesh_bbox_min(const TriangleMesh& mesh) {
    if (mesh.vertices.empty()) throw IoError("mesh_bbox_min: mesh has no vertices");
    Eigen::Vector3d lo = mesh.vertices.front();
    for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v);
    return lo;
}

Eigen::Vector3d mesh_bbox_max(const TriangleMesh& mesh) {
    if (mesh.vertices.empty()) throw IoError("mesh_bbox_max: mesh has no vertices");
    Eigen::Vector3d hi = mesh.vertices.front();
    for (const auto& v : mesh.vertices) hi = hi.cwiseMax(v);
    return hi;
}

} // namespace dem::io
