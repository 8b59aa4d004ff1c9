// Parametric clam surface and signed depth below a closed mesh.
#include "dem/clam/geometry.hpp"

#include "dem/walls/walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace dem::clam {

double shape_function(const ShellShape& s, const Vec3& p)
{
    const double a = 0.5 * s.length, b = 0.5 * s.height, c = 0.5 * s.width;
    const double zh = p.z() / b;
    const double delta = (s.umbo_position - 0.5) * s.length;
    const double q = 0.5 * (std::clamp(zh, -1.0, 1.0) + 1.0);
    const double xs = p.x() - delta * q * q;
    return std::pow(std::abs(xs / a), s.outline_exponent) + std::pow(std::abs(zh), s.outline_exponent) +
           std::pow(std::abs(p.y() / c), s.inflation_exponent);
}

io::TriangleMesh parametric_surface(const ShellShape& s, int subdivisions)
{
    // Icosahedron, then midpoint subdivision on the unit sphere.
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (auto& p : v) p.normalize();
    std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                         {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                         {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                         {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int i, int j) {
            const auto key = std::minmax(i, j);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back((v[i] + v[j]).normalized());
            return mid[key] = static_cast<int>(v.size()) - 1;
        };
        std::vector<std::array<int, 3>> g;
        g.reserve(4 * f.size());
        for (const auto& tri : f) {
            const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
            g.push_back({tri[0], a, c});
            g.push_back({tri[1], b, a});
            g.push_back({tri[2], c, b});
            g.push_back({a, b, c});
        }
        f.swap(g);
    }
    // Radial projection onto g = 1 (g grows monotonically along each ray of
    // a star-shaped solid).
    const double rmax = 2.0 * std::max({s.length, s.height, s.width});
    io::TriangleMesh m;
    m.vertices.reserve(v.size());
    for (const auto& d : v) {
        double lo = 0, hi = rmax;
        for (int it = 0; it < 80; ++it) {
            const double r = 0.5 * (lo + hi);
            (shape_function(s, r * d) < 1.0 ? lo : hi) = r;
        }
        m.vertices.push_back(0.5 * (lo + hi) * d);
    }
    m.triangles = f;  // icosahedron faces are counter-clockwise seen from outside
    return m;
}

// ---------------------------------------------------------------------------

SurfaceDepth::SurfaceDepth(io::TriangleMesh mesh) : mesh_(std::move(mesh))
{
    if (mesh_.triangles.empty()) throw InputError("surface mesh has no triangles");
    lo_ = hi_ = mesh_.vertices[0];
    for (const auto& p : mesh_.vertices) {
        lo_ = lo_.cwiseMin(p);
        hi_ = hi_.cwiseMax(p);
    }
    const Vec3 ext = hi_ - lo_;
    const std::size_t nt = mesh_.triangles.size();
    // 3-D bins: about 4 triangles per occupied bin on a surface.
    const double area_per_tri = 1e-30 + [&] {
        double a = 0;
        for (const auto& t : mesh_.triangles)
            a += 0.5 * (mesh_.vertices[t[1]] - mesh_.vertices[t[0]]).cross(mesh_.vertices[t[2]] - mesh_.vertices[t[0]]).norm();
        return a / static_cast<double>(nt);
    }();
    h_ = std::max(2.0 * std::sqrt(area_per_tri), 1e-3 * ext.maxCoeff());
    for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(std::ceil(ext[k] / h_)) + 1);
    auto bin3 = [&](const Vec3& p, int k) { return std::clamp(static_cast<int>((p[k] - lo_[k]) / h_), 0, n_[k] - 1); };
    std::vector<std::vector<int>> bins(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
    h2_ = h_;
    for (int k = 0; k < 2; ++k) n2_[k] = n_[k];
    std::vector<std::vector<int>> bins2(static_cast<std::size_t>(n2_[0]) * n2_[1]);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = mesh_.triangles[t];
        Vec3 a = mesh_.vertices[tri[0]], b = a;
        for (int c = 1; c < 3; ++c) {
            a = a.cwiseMin(mesh_.vertices[tri[c]]);
            b = b.cwiseMax(mesh_.vertices[tri[c]]);
        }
        for (int i = bin3(a, 0); i <= bin3(b, 0); ++i)
            for (int j = bin3(a, 1); j <= bin3(b, 1); ++j) {
                bins2[static_cast<std::size_t>(j) * n2_[0] + i].push_back(static_cast<int>(t));
                for (int k = bin3(a, 2); k <= bin3(b, 2); ++k)
                    bins[(static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i].push_back(static_cast<int>(t));
            }
    }
    auto flatten = [](const std::vector<std::vector<int>>& b, std::vector<int>& off, std::vector<int>& out) {
        off.assign(b.size() + 1, 0);
        for (std::size_t i = 0; i < b.size(); ++i) off[i + 1] = off[i] + static_cast<int>(b[i].size());
        out.clear();
        out.reserve(off.back());
        for (const auto& v : b) out.insert(out.end(), v.begin(), v.end());
    };
    flatten(bins, off_, tri_);
    flatten(bins2, off2_, tri2_);
    // Multi-source BFS (26-neighbour) from the occupied bins: a bin at
    // distance k has no triangle closer than (k - 1) h.
    bdist_.assign(bins.size(), -1);
    std::vector<std::size_t> front, next;
    for (std::size_t b = 0; b < bins.size(); ++b)
        if (!bins[b].empty()) {
            bdist_[b] = 0;
            front.push_back(b);
        }
    for (int level = 1; !front.empty(); ++level) {
        next.clear();
        for (std::size_t b : front) {
            const int i = static_cast<int>(b % n_[0]), j = static_cast<int>((b / n_[0]) % n_[1]),
                      k = static_cast<int>(b / (static_cast<std::size_t>(n_[0]) * n_[1]));
            for (int dk = -1; dk <= 1; ++dk)
                for (int dj = -1; dj <= 1; ++dj)
                    for (int di = -1; di <= 1; ++di) {
                        const int a = i + di, c = j + dj, e = k + dk;
                        if (a < 0 || c < 0 || e < 0 || a >= n_[0] || c >= n_[1] || e >= n_[2]) continue;
                        const std::size_t nb = (static_cast<std::size_t>(e) * n_[1] + c) * n_[0] + a;
                        if (bdist_[nb] >= 0) continue;
                        bdist_[nb] = level;
                        next.push_back(nb);
                    }
        }
        front.swap(next);
    }
}

double SurfaceDepth::unsigned_distance(const Vec3& p, Vec3& closest, double cap) const
{
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = static_cast<int>(std::floor((p[k] - lo_[k]) / h_));
    double best2 = cap < std::numeric_limits<double>::infinity() ? cap * cap : std::numeric_limits<double>::infinity();
    closest = p;
    // Bins at Chebyshev ring r around p's (possibly virtual) bin are at
    // least (r - 1) h away, which ends the search.
    const Vec3 q = p.cwiseMax(lo_).cwiseMin(hi_);
    const int rmax = std::max({n_[0], n_[1], n_[2]}) + static_cast<int>((p - q).norm() / h_) + 2;
    int ring0 = 0;
    if (c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < n_[0] && c[1] < n_[1] && c[2] < n_[2]) {
        const int k = bdist_[(static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0]];
        if (k > 1 && (k - 1) * h_ >= cap) return cap;
        ring0 = std::max(0, k);
    }
    for (int ring = ring0; ring <= rmax; ++ring) {
        if (ring > 0 && (ring - 1) * h_ * (ring - 1) * h_ > best2) break;
        for (int k = c[2] - ring; k <= c[2] + ring; ++k) {
            if (k < 0 || k >= n_[2]) continue;
            for (int j = c[1] - ring; j <= c[1] + ring; ++j) {
                if (j < 0 || j >= n_[1]) continue;
                const bool face_jk = std::abs(j - c[1]) == ring || std::abs(k - c[2]) == ring;
                for (int i = c[0] - ring; i <= c[0] + ring; i += (face_jk ? 1 : std::max(1, 2 * ring))) {
                    if (i < 0 || i >= n_[0]) continue;
                    const std::size_t b = (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
                    for (int e = off_[b]; e < off_[b + 1]; ++e) {
                        const auto& t = mesh_.triangles[tri_[e]];
                        TriFeature feat;
                        const Vec3 cp = closest_point_on_triangle(p, mesh_.vertices[t[0]], mesh_.vertices[t[1]],
                                                                  mesh_.vertices[t[2]], feat);
                        const double d2 = (cp - p).squaredNorm();
                        if (d2 < best2) {
                            best2 = d2;
                            closest = cp;
                        }
                    }
                }
            }
        }
    }
    return std::sqrt(best2);
}

bool SurfaceDepth::inside(const Vec3& p) const
{
    for (int k = 0; k < 3; ++k)
        if (p[k] <= lo_[k] || p[k] >= hi_[k]) return false;
    // A ray through an edge or a vertex is ambiguous: shift it by a tiny,
    // fixed amount and count again.
    const double eps = 1e-9 * (hi_ - lo_).maxCoeff();
    for (int attempt = 0; attempt < 4; ++attempt) {
        const Vec3 q = p + attempt * eps * Vec3(1.0, 0.618, 0.0);
        bool degenerate = false;
        const int crossings = ray_crossings(q, degenerate);
        if (!degenerate) return crossings % 2 == 1;
    }
    bool degenerate = false;
    return ray_crossings(p, degenerate) % 2 == 1;
}

int SurfaceDepth::ray_crossings(const Vec3& p, bool& degenerate) const
{
    const int i = std::clamp(static_cast<int>((p.x() - lo_.x()) / h2_), 0, n2_[0] - 1);
    const int j = std::clamp(static_cast<int>((p.y() - lo_.y()) / h2_), 0, n2_[1] - 1);
    const std::size_t b = static_cast<std::size_t>(j) * n2_[0] + i;
    // Ray p + t e_z, t > 0: triangles whose x-y projection contains p and
    // whose plane lies above it.
    int crossings = 0;
    for (int e = off2_[b]; e < off2_[b + 1]; ++e) {
        const auto& t = mesh_.triangles[tri2_[e]];
        const Vec3& A = mesh_.vertices[t[0]];
        const Vec3& B = mesh_.vertices[t[1]];
        const Vec3& C = mesh_.vertices[t[2]];
        auto edge = [&](const Vec3& u, const Vec3& w) {
            return (w.x() - u.x()) * (p.y() - u.y()) - (w.y() - u.y()) * (p.x() - u.x());
        };
        const double w0 = edge(B, C), w1 = edge(C, A), w2 = edge(A, B);
        const bool pos = w0 >= 0 && w1 >= 0 && w2 >= 0;
        const bool neg = w0 <= 0 && w1 <= 0 && w2 <= 0;
        if (!pos && !neg) continue;
        if (w0 == 0 || w1 == 0 || w2 == 0) {
            degenerate = true;
            continue;
        }
        const double z = (w0 * A.z() + w1 * B.z() + w2 * C.z()) / (w0 + w1 + w2);
        if (z > p.z()) ++crossings;
    }
    return crossings;
}

double SurfaceDepth::depth(const Vec3& p, Vec3& closest) const
{
    const double d = unsigned_distance(p, closest, std::numeric_limits<double>::infinity());
    return inside(p) ? d : -d;
}

double SurfaceDepth::depth_capped(const Vec3& p, double cap) const
{
    Vec3 c;
    const double d = unsigned_distance(p, c, cap);
    return inside(p) ? d : -d;
}

double SurfaceDepth::depth(const Vec3& p) const
{
    Vec3 c;
    return depth(p, c);
}

void SurfaceDepth::enable_lattice(double h, double cap)
{
    lh_ = h;
    lcap_ = cap;
    llo_ = lo_ - Vec3::Constant(2 * h);
    for (int k = 0; k < 3; ++k) ln_[k] = static_cast<int>(std::ceil((hi_[k] - lo_[k]) / h)) + 5;
    lat_.assign(static_cast<std::size_t>(ln_[0]) * ln_[1] * ln_[2], std::numeric_limits<float>::quiet_NaN());
}

double SurfaceDepth::depth_interpolated(const Vec3& p) const
{
    if (lat_.empty()) return depth_capped(p, std::numeric_limits<double>::infinity());
    const Vec3 u = (p - llo_) / lh_;
    int c[3];
    double f[3];
    for (int k = 0; k < 3; ++k) {
        const double fl = std::floor(u[k]);
        c[k] = static_cast<int>(fl);
        f[k] = u[k] - fl;
        if (c[k] < 0 || c[k] + 1 >= ln_[k]) return depth_capped(p, lcap_);
    }
    double v = 0;
    for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
                const std::size_t idx =
                    (static_cast<std::size_t>(c[2] + dz) * ln_[1] + (c[1] + dy)) * ln_[0] + (c[0] + dx);
                float& val = lat_[idx];
                if (std::isnan(val))
                    val = static_cast<float>(depth_capped(llo_ + lh_ * Vec3(c[0] + dx, c[1] + dy, c[2] + dz), lcap_));
                v += (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]) * val;
            }
    return v;
}

Vec3 SurfaceDepth::project_to_depth(const Vec3& p, double d) const
{
    Vec3 c;
    const double cur = depth(p, c);
    Vec3 n = p - c;  // points inward when p is inside
    const double len = n.norm();
    if (len < 1e-15) {
        // On the surface: step towards the centre of the bounding box.
        n = 0.5 * (lo_ + hi_) - p;
        return p + d * n.normalized();
    }
    n /= len;
    if (cur < 0) n = -n;
    return c + d * n;
}

}  // namespace dem::clam
