// The dual-layer clam builder: layered random packing with overlap
// relaxation, shell closure and density control (equations in builder.hpp).
#include "dem/clam/builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace dem::clam {

namespace {

constexpr int shell_layer = 0, flesh_layer = 1;

// Uniform [0, 1) from the top 53 bits: the same on every platform.
struct Rng {
    std::mt19937_64 g;
    explicit Rng(std::uint64_t seed) : g(seed) {}
    double u01() { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
};

// Linked cells over a fixed box, rebuilt by counting sort.
struct Cells {
    Vec3 lo;
    double h = 1;
    int n[3] = {1, 1, 1};
    std::vector<int> head, order;

    void setup(const Vec3& l, const Vec3& hi, double cell)
    {
        lo = l;
        h = cell;
        for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - l[k]) / h)) + 1);
    }
    int coord(double v, int k) const { return std::clamp(static_cast<int>((v - lo[k]) / h), 0, n[k] - 1); }
    std::size_t cell_of(const Vec3& p) const
    {
        return (static_cast<std::size_t>(coord(p.z(), 2)) * n[1] + coord(p.y(), 1)) * n[0] + coord(p.x(), 0);
    }
    void build(const std::vector<Vec3>& x)
    {
        const std::size_t nc = static_cast<std::size_t>(n[0]) * n[1] * n[2];
        head.assign(nc + 1, 0);
        for (const auto& p : x) ++head[cell_of(p) + 1];
        for (std::size_t c = 0; c < nc; ++c) head[c + 1] += head[c];
        order.resize(x.size());
        std::vector<int> fill(head.begin(), head.end() - 1);
        for (std::size_t i = 0; i < x.size(); ++i) order[fill[cell_of(x[i])]++] = static_cast<int>(i);
    }
    template <class F>
    void around(const Vec3& p, F&& f) const
    {
        const int ci = coord(p.x(), 0), cj = coord(p.y(), 1), ck = coord(p.z(), 2);
        for (int k = std::max(0, ck - 1); k <= std::min(n[2] - 1, ck + 1); ++k)
            for (int j = std::max(0, cj - 1); j <= std::min(n[1] - 1, cj + 1); ++j)
                for (int i = std::max(0, ci - 1); i <= std::min(n[0] - 1, ci + 1); ++i) {
                    const std::size_t c = (static_cast<std::size_t>(k) * n[1] + j) * n[0] + i;
                    for (int e = head[c]; e < head[c + 1]; ++e) f(order[e]);
                }
    }
};

// Particles being packed, with the depth band their centres must stay in.
struct Packing {
    std::vector<Vec3> x;
    std::vector<double> r;
    std::vector<int> layer;
    std::vector<std::uint8_t> frozen;
    std::vector<double> dmin, dmax;  // centre depth band
    std::vector<double> slack;       // distance it may move before a depth re-check
    const SurfaceDepth* outer = nullptr;
    const SurfaceDepth* flesh = nullptr;  // separate flesh surface, or null

    // Depth from the surface's interpolation lattice (the band tests need
    // it to a small fraction of a radius; projection uses the exact one).
    double depth_of(std::size_t i, const Vec3& p) const { return surface_of(i).depth_interpolated(p); }
    const SurfaceDepth& surface_of(std::size_t i) const
    {
        return (layer[i] == flesh_layer && flesh) ? *flesh : *outer;
    }
    void add(const Vec3& p, double rad, int lay, double lo, double hi)
    {
        x.push_back(p);
        r.push_back(rad);
        layer.push_back(lay);
        frozen.push_back(0);
        dmin.push_back(lo);
        dmax.push_back(hi);
        slack.push_back(0);
    }
    void remove(std::size_t i)
    {
        auto erase = [i](auto& v) { v.erase(v.begin() + static_cast<std::ptrdiff_t>(i)); };
        erase(x), erase(r), erase(layer), erase(frozen), erase(dmin), erase(dmax), erase(slack);
    }
    // Keeps a centre in its depth band; updates the re-check slack.
    void constrain(std::size_t i)
    {
        const double d = depth_of(i, x[i]);
        if (d < dmin[i]) {
            x[i] = surface_of(i).project_to_depth(x[i], dmin[i]);
            slack[i] = 0;
        } else if (d > dmax[i]) {
            x[i] = surface_of(i).project_to_depth(x[i], dmax[i]);
            slack[i] = 0;
        } else {
            slack[i] = std::min(d - dmin[i], dmax[i] - d);
        }
    }
};

struct OverlapStats {
    double ratio = 0, max = 0, mean = 0;  // of the contact radius
};

OverlapStats overlaps(const Packing& P, const Cells& cells, double rc_factor, double limit)
{
    const std::size_t n = P.x.size();
    std::vector<double> worst(n, 0.0);
    double sum = 0;
    std::size_t pairs = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum, pairs)
    for (std::size_t i = 0; i < n; ++i) {
        cells.around(P.x[i], [&](int j) {
            if (static_cast<std::size_t>(j) == i) return;
            const double d = (P.x[i] - P.x[j]).norm();
            const double ov = P.r[i] + P.r[j] - d;
            if (ov <= 0) return;
            const double rel = ov / (rc_factor * std::min(P.r[i], P.r[j]));
            worst[i] = std::max(worst[i], rel);
            sum += rel;
            ++pairs;
        });
    }
    OverlapStats s;
    std::size_t bad = 0;
    for (double w : worst) {
        s.max = std::max(s.max, w);
        if (w > limit) ++bad;
    }
    s.ratio = n ? static_cast<double>(bad) / static_cast<double>(n) : 0;
    s.mean = pairs ? sum / static_cast<double>(pairs) : 0;
    return s;
}

// Jacobi overlap relaxation with optional radius growth from `grow0` to 1
// over the first 60% of the sweeps. Returns the sweeps done.
int relax(Packing& P, Cells& cells, int sweeps, double rc_factor, double limit, double grow0 = 1.0)
{
    const std::size_t n = P.x.size();
    std::vector<Vec3> dx(n);
    const std::vector<double> r_full = P.r;
    const double omega = 0.8;
    int s = 0;
    for (; s < sweeps; ++s) {
        const double grow = std::min(1.0, grow0 + (1.0 - grow0) * s / (0.6 * sweeps));
        for (std::size_t i = 0; i < n; ++i) P.r[i] = grow * r_full[i];
        cells.build(P.x);
        double worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst)
        for (std::size_t i = 0; i < n; ++i) {
            Vec3 d = Vec3::Zero();
            if (!P.frozen[i]) {
                cells.around(P.x[i], [&](int j) {
                    if (static_cast<std::size_t>(j) == i) return;
                    Vec3 e = P.x[i] - P.x[j];
                    double dist = e.norm();
                    const double ov = P.r[i] + P.r[j] - dist;
                    if (ov <= 0) return;
                    if (dist < 1e-12) {  // coincident: separate along a fixed axis by id order
                        e = Vec3(1, 0, 0) * (i < static_cast<std::size_t>(j) ? -1.0 : 1.0);
                        dist = 1;
                    }
                    worst = std::max(worst, ov / (rc_factor * std::min(r_full[i], r_full[j])));
                    d += (P.frozen[j] ? 1.0 : 0.5) * ov * e / dist;
                });
            }
            dx[i] = omega * d;
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (P.frozen[i]) continue;
            P.x[i] += dx[i];
            P.slack[i] -= dx[i].norm();
            if (P.slack[i] <= 0) P.constrain(i);
        }
        if (grow >= 1.0 && worst < 0.5 * limit) {
            ++s;
            break;
        }
    }
    P.r = r_full;
    cells.build(P.x);
    return s;
}

// Random centre in [lo, hi] whose depth lies in [dmin, dmax].
Vec3 random_point(Rng& rng, const SurfaceDepth& surf, const Vec3& lo, const Vec3& hi, double dmin, double dmax)
{
    for (int tries = 0; tries < 100000; ++tries) {
        const Vec3 p(lo.x() + rng.u01() * (hi.x() - lo.x()), lo.y() + rng.u01() * (hi.y() - lo.y()),
                     lo.z() + rng.u01() * (hi.z() - lo.z()));
        if (!surf.inside(p)) continue;
        const double d = surf.depth_capped(p, 1.01 * (std::isfinite(dmax) ? dmax : dmin));
        if (d >= dmin && d <= dmax) return p;
    }
    throw InputError("clam builder: no room for particles between depths " + std::to_string(dmin) + " and " +
                     std::to_string(dmax) + " m; the shell thickness or the radii do not fit the geometry");
}

// Adds `count` particles, each at the best of `tries` random candidates
// (largest clearance to the particles already there).
void insert_particles(Packing& P, Cells& cells, Rng& rng, const SurfaceDepth& surf, const Vec3& lo, const Vec3& hi,
                      std::size_t count, double rad, int lay, double dmin, double dmax, int tries)
{
    cells.build(P.x);
    std::size_t since = 0;
    const std::size_t first_new = P.x.size();
    for (std::size_t k = 0; k < count; ++k) {
        Vec3 best = Vec3::Zero();
        double clearance = -1e30;
        for (int t = 0; t < tries; ++t) {
            const Vec3 c = random_point(rng, surf, lo, hi, dmin, dmax);
            double cl = 1e30;
            cells.around(c, [&](int j) { cl = std::min(cl, (P.x[j] - c).norm() - P.r[j] - rad); });
            for (std::size_t j = P.x.size() - since; j < P.x.size(); ++j)
                cl = std::min(cl, (P.x[j] - c).norm() - P.r[j] - rad);
            if (cl > clearance) {
                clearance = cl;
                best = c;
            }
            if (cl >= 0) break;
        }
        P.add(best, rad, lay, dmin, dmax);
        if (++since == 256) {
            cells.build(P.x);
            since = 0;
        }
    }
    (void)first_new;
    cells.build(P.x);
}

// Removes the `fraction` of the particles of a layer whose deepest overlap
// exceeds `limit` of their contact radius, worst first (at least one).
void trim_overlapping(Packing& P, Cells& cells, int lay, double rc_factor, double limit, double fraction)
{
    std::vector<std::pair<double, std::size_t>> bad;
    cells.build(P.x);
    for (std::size_t i = 0; i < P.x.size(); ++i) {
        if (P.layer[i] != lay) continue;
        double w = 0;
        cells.around(P.x[i], [&](int j) {
            if (static_cast<std::size_t>(j) != i)
                w = std::max(w, (P.r[i] + P.r[j] - (P.x[i] - P.x[j]).norm()) / (rc_factor * P.r[i]));
        });
        if (w > limit) bad.push_back({w, i});
    }
    std::sort(bad.begin(), bad.end(), [](auto& a, auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
    bad.resize(std::min(bad.size(), static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(bad.size())))));
    std::sort(bad.begin(), bad.end(), [](auto& a, auto& b) { return a.second > b.second; });
    for (const auto& b : bad) P.remove(b.second);
    cells.build(P.x);
}

// Monte Carlo volume of {p : depth in [dlo, dhi]}.
double band_volume(const SurfaceDepth& surf, double dlo, double dhi, std::uint64_t seed, std::size_t samples)
{
    Rng rng(seed);
    const Vec3 lo = surf.lo(), hi = surf.hi();
    std::size_t hit = 0;
    for (std::size_t k = 0; k < samples; ++k) {
        const Vec3 p(lo.x() + rng.u01() * (hi.x() - lo.x()), lo.y() + rng.u01() * (hi.y() - lo.y()),
                     lo.z() + rng.u01() * (hi.z() - lo.z()));
        if (!surf.inside(p)) continue;
        const double d = surf.depth_capped(p, 1.01 * (std::isfinite(dhi) ? dhi : dlo));
        if (d >= dlo && d <= dhi) ++hit;
    }
    return (hi - lo).prod() * static_cast<double>(hit) / static_cast<double>(samples);
}

// Closure samples: points of the surface, each with its inward normal,
// from a barycentric grid of spacing <= h on every triangle.
struct SurfaceSample {
    Vec3 p, n;
};
std::vector<SurfaceSample> surface_samples(const SurfaceDepth& surf, double probe, double h)
{
    const auto& m = surf.mesh();
    std::vector<SurfaceSample> pts;
    for (const auto& t : m.triangles) {
        const Vec3 &A = m.vertices[t[0]], &B = m.vertices[t[1]], &C = m.vertices[t[2]];
        const double e = std::max({(B - A).norm(), (C - B).norm(), (A - C).norm()});
        const int k = std::max(1, static_cast<int>(std::ceil(e / h)));
        for (int i = 0; i <= k; ++i)
            for (int j = 0; j <= k - i; ++j) {
                const Vec3 p = A + (B - A) * (double(i) / k) + (C - A) * (double(j) / k);
                const Vec3 q = surf.project_to_depth(p, probe);
                pts.push_back({p, (q - p).normalized()});
            }
    }
    return pts;
}

// Directions of the closure lines at a sample: the inward normal and eight
// directions tilted 40 deg from it, so oblique paths are closed as well.
std::vector<Vec3> closure_directions(const Vec3& n)
{
    const Vec3 t1 = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
    const Vec3 t2 = n.cross(t1);
    std::vector<Vec3> d{n};
    const double c = std::cos(40 * pi / 180), s = std::sin(40 * pi / 180);
    for (int k = 0; k < 8; ++k) {
        const double a = k * pi / 4;
        d.push_back(c * n + s * (std::cos(a) * t1 + std::sin(a) * t2));
    }
    return d;
}

// True if the segment p + t d, t in [0, len], passes through a shell sphere
// of radius `rc` (the shell contact radius: the layer is closed where the
// bonded shell is). Marching by half a cell visits every sphere it meets.
bool line_blocked(const Packing& P, const Cells& cells, const Vec3& p, const Vec3& d, double len, double rc)
{
    const double rc2 = rc * rc;
    bool blocked = false;
    for (double t = 0; t <= len + 0.5 * cells.h && !blocked; t += 0.5 * cells.h) {
        cells.around(p + std::min(t, len) * d, [&](int j) {
            if (blocked || P.layer[j] != shell_layer) return;
            const Vec3 c = P.x[j] - p;
            const double along = std::clamp(c.dot(d), 0.0, len);
            if ((c - along * d).squaredNorm() < rc2) blocked = true;
        });
    }
    return blocked;
}

std::size_t species_count(const Packing& P, int lay)
{
    return static_cast<std::size_t>(std::count(P.layer.begin(), P.layer.end(), lay));
}

}  // namespace

std::string default_physics_yaml()
{
    return R"(# The seed paper's model (Xu et al. 2025, Tables 1 and 2). Units SI.
materials:
  shell:           {density: 2600, shear_modulus: 1.5e9, poisson_ratio: 0.28}
  flesh:           {density: 1050, shear_modulus: 2.0e4, poisson_ratio: 0.48}
  # Table 2 prints 7.8e12 Pa; real stainless steel is about 7.7e10 Pa.
  stainless_steel: {density: 7800, shear_modulus: 7.8e10, poisson_ratio: 0.30}
interactions:   # Table 2; its "dynamic friction" is EDEM's rolling friction
  - {pair: [shell, shell], restitution: 0.22, static_friction: 0.41, rolling_friction: 0.23}
  - {pair: [shell, flesh], restitution: 0.08, static_friction: 0.65, rolling_friction: 0.30}
  - {pair: [flesh, flesh], restitution: 0.15, static_friction: 0.45, rolling_friction: 0.30}
  - {pair: [shell, stainless_steel], restitution: 0.28, static_friction: 0.62, rolling_friction: 0.16}
  - {pair: [flesh, stainless_steel], restitution: 0.10, static_friction: 0.35, rolling_friction: 0.20}
contact: {law: hertz_mindlin, damping: exact, rolling: constant_directional_torque}
bonds:   # X5 X6 X7 X8 shell-shell; X3 X4 shell-flesh; X1 X2 flesh-flesh
  formation_time: 0.0
  tension: signed
  types:
    - {pair: [shell, shell], normal_stiffness: 4.55e12, shear_stiffness: 3.23e12,
       normal_strength: 8.35e6, shear_strength: 4.55e7}
    - {pair: [shell, flesh], normal_stiffness: 1.48e13, shear_stiffness: 1.48e13,
       normal_strength: 2.2e8, shear_strength: 2.2e8}
    - {pair: [flesh, flesh], normal_stiffness: 3.64e11, shear_stiffness: 3.64e11,
       normal_strength: 3.0e15, shear_strength: 3.0e15}
)";
}

ClamModel build_clam(const BuildSettings& s, BuildReport& rep, io::TriangleMesh& outer_mesh,
                     const BuildProgress& progress)
{
    const auto t0 = std::chrono::steady_clock::now();
    auto say = [&](const std::string& m) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        char b[32];
        std::snprintf(b, sizeof b, "[%6.1f s] ", el);
        if (progress) progress(b + m);
    };
    rep = BuildReport{};
    const double rs = s.shell_radius, rf = s.flesh_radius, T = s.shell_thickness;
    if (T < 2 * rs) {
        std::ostringstream m;
        m << "shell_thickness " << T << " m must be at least one shell diameter (" << 2 * rs << " m)";
        throw InputError(m.str());
    }

    // Surfaces.
    if (s.outer_stl.empty()) {
        outer_mesh = parametric_surface(s.shape, s.surface_subdivisions);
    } else {
        outer_mesh = io::read_stl(s.outer_stl);
        for (auto& v : outer_mesh.vertices) v *= s.stl_scale;
        if (!io::mesh_is_closed(outer_mesh)) throw InputError(s.outer_stl.string() + ": the outer surface is not closed");
        if (io::mesh_volume(outer_mesh) <= 0)
            throw InputError(s.outer_stl.string() + ": the outer surface has inward normals (negative volume)");
    }
    SurfaceDepth outer(outer_mesh);
    const double lattice = 0.25 * std::min(rs, rf), lattice_cap = T + 2 * std::max(rs, rf);
    outer.enable_lattice(lattice, lattice_cap);
    std::unique_ptr<SurfaceDepth> flesh_surf;
    if (!s.flesh_stl.empty()) {
        auto fm = io::read_stl(s.flesh_stl);
        for (auto& v : fm.vertices) v *= s.stl_scale;
        if (!io::mesh_is_closed(fm)) throw InputError(s.flesh_stl.string() + ": the flesh surface is not closed");
        flesh_surf = std::make_unique<SurfaceDepth>(std::move(fm));
        flesh_surf->enable_lattice(lattice, lattice_cap);
    }
    const double inf = std::numeric_limits<double>::infinity();
    const Vec3 lo = outer.lo(), hi = outer.hi();

    // Volumes (Monte Carlo, seeded).
    const std::size_t mc = 200000;
    rep.outer_volume = io::mesh_volume(outer_mesh);
    rep.shell_band_volume = band_volume(outer, 0, T, s.seed + 11, mc);
    rep.flesh_volume = flesh_surf ? io::mesh_volume(flesh_surf->mesh()) : band_volume(outer, T, inf, s.seed + 12, mc);
    say("surface: " + std::to_string(outer_mesh.triangles.size()) + " triangles, volume " +
        std::to_string(rep.outer_volume * 1e6) + " cm^3");

    Packing P;
    P.outer = &outer;
    P.flesh = flesh_surf.get();
    Cells cells;
    cells.setup(lo - Vec3::Constant(2 * rs), hi + Vec3::Constant(2 * rs), 2 * std::max(rs, rf));
    Rng rng(s.seed);
    const double vs = 4.0 / 3.0 * pi * rs * rs * rs, vf = 4.0 / 3.0 * pi * rf * rf * rf;

    // Shell band: seed, relax with growth, close.
    const auto n_shell = static_cast<std::size_t>(std::llround(s.shell_packing * rep.shell_band_volume / vs));
    insert_particles(P, cells, rng, outer, lo, hi, n_shell, rs, shell_layer, rs, T - rs, 20);
    say("shell: " + std::to_string(n_shell) + " particles seeded");
    // Too dense for the band (thin bands hold less than a bulk packing):
    // trim the worst-overlapping shell particles and relax again.
    auto trim_shell = [&](OverlapStats ov) {
        for (int round = 0; round < 20 && ov.ratio >= s.overlap_ratio_limit; ++round) {
            trim_overlapping(P, cells, shell_layer, s.contact_radius_factor, s.overlap_depth_limit, 0.05);
            relax(P, cells, s.relax_sweeps, s.contact_radius_factor, s.overlap_depth_limit);
            ov = overlaps(P, cells, s.contact_radius_factor, s.overlap_depth_limit);
        }
        return ov;
    };
    {
        const int sw = relax(P, cells, 4 * s.relax_sweeps, s.contact_radius_factor, s.overlap_depth_limit, 0.6);
        OverlapStats ov = overlaps(P, cells, s.contact_radius_factor, s.overlap_depth_limit);
        std::ostringstream m;
        m << "shell: relaxed in " << sw << " sweeps, overlap ratio " << 100 * ov.ratio << "%, max overlap "
          << 100 * ov.max << "% of r_c";
        say(m.str());
        ov = trim_shell(ov);
        m.str("");
        m << "shell: " << species_count(P, shell_layer) << " particles after trimming, overlap ratio "
          << 100 * ov.ratio << "%";
        say(m.str());
    }
    // Closure: every line through the band along the surface normal must
    // pass through a shell sphere; a gap gets a particle at the depth with
    // the most clearance, then the shell is relaxed again.
    const std::vector<SurfaceSample> samples = surface_samples(outer, 0.5 * T, 0.25 * rs);
    const double rcs = s.contact_radius_factor * rs;
    // Open lines: (surface point, direction, length through the band).
    struct Line {
        Vec3 p, d;
        double len;
    };
    auto open_lines = [&](std::vector<Line>* out) {
        std::size_t open = 0;
        for (const auto& smp : samples)
            for (const Vec3& d : closure_directions(smp.n)) {
                const double len = T / d.dot(smp.n);
                if (line_blocked(P, cells, smp.p, d, len, rcs)) continue;
                ++open;
                if (out) out->push_back({smp.p, d, len});
            }
        return open;
    };
    std::size_t last_open = std::numeric_limits<std::size_t>::max();
    for (int round = 0; round < 10; ++round) {
        std::vector<Line> lines;
        open_lines(&lines);
        // Stop when a round no longer closes a tenth of the open lines: the
        // band has no room left (report the rest as closure_gaps).
        if (static_cast<double>(lines.size()) > 0.9 * static_cast<double>(last_open)) break;
        last_open = lines.size();
        std::vector<Vec3> added;
        for (const auto& L : lines) {
            bool near = false;
            for (const auto& g : added)
                if ((g - L.p).norm() < 2 * rs) { near = true; break; }
            if (near) continue;
            // The point of the segment inside the centre band with the most clearance.
            Vec3 best = L.p + 0.5 * L.len * L.d;
            double clearance = -1e30;
            for (int k = 0; k <= 8; ++k) {
                const Vec3 c = L.p + (0.1 + 0.8 * k / 8.0) * L.len * L.d;
                const double dep = outer.depth_interpolated(c);
                if (dep < rs || dep > T - rs) continue;
                double cl = 1e30;
                cells.around(c, [&](int j) { cl = std::min(cl, (P.x[j] - c).norm() - P.r[j] - rs); });
                if (cl > clearance) {
                    clearance = cl;
                    best = c;
                }
            }
            if (clearance < -0.2 * rs) continue;  // no room: leave it to the relaxation
            added.push_back(L.p);
            P.add(best, rs, shell_layer, rs, T - rs);
        }
        rep.closure_gaps = lines.size();
        if (added.empty()) break;
        rep.closure_added += added.size();
        const int sw = relax(P, cells, s.relax_sweeps, s.contact_radius_factor, s.overlap_depth_limit);
        const OverlapStats ov = trim_shell(overlaps(P, cells, s.contact_radius_factor, s.overlap_depth_limit));
        std::ostringstream m;
        m << "shell closure round " << round + 1 << ": " << lines.size() << " open lines, " << added.size()
          << " particles added, relaxed in " << sw << " sweeps, overlap ratio " << 100 * ov.ratio << "%";
        say(m.str());
    }
    rep.closure_gaps = open_lines(nullptr);
    say("shell: closure lines: " + std::to_string(rep.closure_added) + " particles added, " +
        std::to_string(rep.closure_gaps) + " point lines through the band still open");
    for (std::size_t i = 0; i < P.x.size(); ++i) P.frozen[i] = 1;

    // Flesh: fill to the target bulk density, iterating as the paper does.
    const double mf = s.flesh_density * vf;
    // Flesh centres may reach the inner surface; the relaxation keeps them
    // off the (frozen) shell particles.
    const double fdmin = flesh_surf ? rf : T;
    const Vec3 flo = flesh_surf ? flesh_surf->lo() : lo, fhi = flesh_surf ? flesh_surf->hi() : hi;
    const SurfaceDepth& fsurf = flesh_surf ? *flesh_surf : outer;
    auto add_flesh = [&](std::size_t count) {
        insert_particles(P, cells, rng, fsurf, flo, fhi, count, rf, flesh_layer, fdmin, inf, 20);
    };
    auto bulk = [&] { return static_cast<double>(species_count(P, flesh_layer)) * mf / rep.flesh_volume; };
    add_flesh(static_cast<std::size_t>(std::llround(s.target_bulk_density * rep.flesh_volume / mf)));
    double previous = 0;
    for (int it = 1; it <= s.max_iterations; ++it) {
        relax(P, cells, (it == 1 ? 4 : 1) * s.relax_sweeps, s.contact_radius_factor, s.overlap_depth_limit, it == 1 ? 0.8 : 1.0);
        const OverlapStats ov = overlaps(P, cells, s.contact_radius_factor, s.overlap_depth_limit);
        BuildIteration rec{it, species_count(P, shell_layer), species_count(P, flesh_layer), bulk(), ov.ratio, ov.max};
        rep.iterations.push_back(rec);
        std::ostringstream m;
        m << "iteration " << it << ": flesh " << rec.flesh << ", bulk density " << rec.bulk_density
          << " kg/m^3, overlap ratio " << 100 * ov.ratio << "%, max overlap " << 100 * ov.max << "% of r_c";
        say(m.str());
        const double err = (rec.bulk_density - s.target_bulk_density) / s.target_bulk_density;
        const double change = previous > 0 ? std::abs(rec.bulk_density - previous) / previous : 1.0;
        previous = rec.bulk_density;
        if (std::abs(err) <= s.density_tolerance && change < s.density_change_stop && ov.ratio < s.overlap_ratio_limit) {
            rep.converged = true;
            break;
        }
        if (std::abs(err) > 0.25 * s.density_tolerance) {
            const long delta = std::lround(-err * s.target_bulk_density * rep.flesh_volume / mf);
            if (delta > 0) add_flesh(static_cast<std::size_t>(delta));
            for (long k = 0; k < -delta; ++k) {
                // Trim: remove a random flesh particle.
                std::size_t i;
                do i = static_cast<std::size_t>(rng.u01() * static_cast<double>(P.x.size()));
                while (P.layer[i] != flesh_layer);
                P.remove(i);
            }
        } else if (ov.ratio >= s.overlap_ratio_limit) {
            // Too dense to relax: trim the flesh particles that overlap most.
            trim_overlapping(P, cells, flesh_layer, s.contact_radius_factor, s.overlap_depth_limit, 0.1);
        }
    }

    // The model, in id order: shell first, then flesh.
    ClamModel m;
    m.name = s.name;
    m.material_names = {"shell", "flesh"};
    std::vector<std::size_t> order(P.x.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return P.layer[a] < P.layer[b]; });
    const double x_umbo = (s.shape.umbo_position - 0.5) * s.shape.length;
    double mass = 0;
    Vec3 com = Vec3::Zero();
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        const bool shell = P.layer[i] == shell_layer;
        m.id.push_back(static_cast<Id>(k + 1));
        m.material.push_back(shell ? 0 : 1);
        m.x.push_back(P.x[i]);
        m.radius.push_back(P.r[i]);
        m.contact_radius.push_back(s.contact_radius_factor * P.r[i]);
        int region = flesh_region;
        if (shell) {
            const double th = std::atan2(P.x[i].z(), P.x[i].x() - x_umbo) * 180.0 / pi;
            region = (th >= 60 && th <= 120) ? dorsal_margin : (P.x[i].x() < x_umbo ? anterior : posterior);
            ++rep.region_count[region];
        }
        m.region.push_back(region);
        const bool surf = shell && outer.depth(P.x[i]) < 1.5 * rs;
        m.surface.push_back(surf ? 1 : 0);
        rep.surface += surf;
        const double mi = (shell ? s.shell_density * vs : mf);
        mass += mi;
        com += mi * P.x[i];
        (shell ? rep.shell_mass : rep.flesh_mass) += mi;
    }
    rep.shell = species_count(P, shell_layer);
    rep.flesh = species_count(P, flesh_layer);
    rep.mass_unscaled = mass;
    rep.density_scale = s.match_mass ? s.measured_mass / mass : 1.0;
    rep.mass = mass * rep.density_scale;
    rep.shell_mass *= rep.density_scale;
    rep.flesh_mass *= rep.density_scale;
    m.mass = rep.mass;
    // Model frame: origin at the centre of mass (the surface moves with it).
    com /= mass;
    for (auto& p : m.x) p -= com;
    for (auto& v : outer_mesh.vertices) v -= com;
    m.centre_of_mass = Vec3::Zero();
    rep.box_lo = Vec3::Constant(inf);
    rep.box_hi = -rep.box_lo;
    for (std::size_t i = 0; i < m.size(); ++i) {
        rep.box_lo = rep.box_lo.cwiseMin(m.x[i] - Vec3::Constant(m.radius[i]));
        rep.box_hi = rep.box_hi.cwiseMax(m.x[i] + Vec3::Constant(m.radius[i]));
    }
    rep.bulk_density = rep.flesh_mass / rep.flesh_volume;
    rep.bulk_density_bounding_box = rep.mass / (rep.box_hi - rep.box_lo).prod();
    rep.shell_packing = static_cast<double>(rep.shell) * vs / rep.shell_band_volume;
    rep.flesh_packing = static_cast<double>(rep.flesh) * vf / rep.flesh_volume;
    cells.build(P.x);
    const OverlapStats ov = overlaps(P, cells, s.contact_radius_factor, s.overlap_depth_limit);
    rep.overlap_ratio = ov.ratio;
    rep.max_overlap = ov.max;
    rep.mean_overlap = ov.mean;

    // Physics with the (possibly scaled) densities.
    YAML::Node phys = YAML::Load(s.physics_yaml.empty() ? default_physics_yaml() : s.physics_yaml);
    if (rep.density_scale != 1.0) {
        for (const char* name : {"shell", "flesh"}) {
            const double rho = phys["materials"][name]["density"].as<double>();
            phys["materials"][name]["density"] = rho * rep.density_scale;
        }
    }
    YAML::Emitter em;
    em << phys;
    m.physics_yaml = std::string(em.c_str()) + "\n";
    count_bonds(m, rep.bonds_shell_shell, rep.bonds_shell_flesh, rep.bonds_flesh_flesh);

    // Closure check: the ray test with the flesh contact sphere, and with points.
    {
        SurfaceDepth surf(outer_mesh);  // moved to the model frame with the particles
        const std::vector<Vec3> dirs = lattice_directions();
        rep.closure_probe = s.contact_radius_factor * rf;
        // Flesh reachable by the shortest way, and by it or a lattice direction.
        auto reachable = [&](double probe, std::size_t& shortest, std::size_t& any) {
            const std::vector<Index> a = unshielded_flesh(m, surf, {}, probe);
            const std::vector<Index> b = unshielded_flesh(m, surf, dirs, probe);
            std::vector<Index> u;
            std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(u));
            shortest = a.size();
            any = u.size();
        };
        reachable(rep.closure_probe, rep.reachable_shortest, rep.reachable_any);
        reachable(0.0, rep.reachable_point_shortest, rep.reachable_point_any);
        rep.closed = rep.reachable_any == 0;
        std::ostringstream msg;
        msg << "closure: " << (rep.closed ? "closed" : "NOT closed") << " to the flesh contact sphere (r_c "
            << rep.closure_probe << " m): " << rep.reachable_shortest << " flesh particles reachable by the shortest way, "
            << rep.reachable_any << " counting the 26 lattice directions; point rays reach " << rep.reachable_point_shortest
            << " and " << rep.reachable_point_any << " of " << rep.flesh;
        say(msg.str());
    }
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return m;
}

void count_bonds(const ClamModel& m, std::size_t& ss, std::size_t& sf, std::size_t& ff)
{
    ss = sf = ff = 0;
    if (m.size() == 0) return;
    Vec3 lo = m.x[0], hi = m.x[0];
    double rcmax = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
        lo = lo.cwiseMin(m.x[i]);
        hi = hi.cwiseMax(m.x[i]);
        rcmax = std::max(rcmax, m.contact_radius[i]);
    }
    Cells cells;
    cells.setup(lo, hi, 2 * rcmax);
    cells.build(m.x);
    for (std::size_t i = 0; i < m.size(); ++i)
        cells.around(m.x[i], [&](int j) {
            if (static_cast<std::size_t>(j) <= i) return;
            if ((m.x[i] - m.x[j]).norm() >= m.contact_radius[i] + m.contact_radius[j]) return;
            const int s = (m.material[i] == 0) + (m.material[j] == 0);
            (s == 2 ? ss : s == 1 ? sf : ff) += 1;
        });
}

std::vector<Vec3> lattice_directions()
{
    std::vector<Vec3> dirs;
    for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
            for (int k = -1; k <= 1; ++k)
                if (i || j || k) dirs.emplace_back(i, j, k);
    return dirs;
}

std::vector<Index> unshielded_flesh(const ClamModel& m, const SurfaceDepth& outer, const std::vector<Vec3>& directions,
                                    double probe)
{
    if (!(probe >= 0)) throw InputError("unshielded_flesh: the probe radius must be >= 0 m");
    std::vector<Vec3> shell;
    std::vector<double> reach;  // r_c + probe
    double rmax = 0;
    for (std::size_t i = 0; i < m.size(); ++i)
        if (m.material[i] == 0) {
            shell.push_back(m.x[i]);
            reach.push_back(m.contact_radius[i] + probe);
            rmax = std::max(rmax, m.contact_radius[i] + probe);
        }
    if (shell.empty()) rmax = 1e-3;
    const Vec3 blo = outer.lo() - Vec3::Constant(2 * rmax), bhi = outer.hi() + Vec3::Constant(2 * rmax);
    Cells cells;
    cells.setup(blo, bhi, 2 * rmax);
    cells.build(shell);
    const long n = static_cast<long>(m.size());
    std::vector<std::uint8_t> reached(m.size(), 0);
#pragma omp parallel for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i) {
        if (m.material[i] != 1) continue;
        std::vector<Vec3> own;
        if (directions.empty()) {
            // The shortest way out: towards the closest point of the surface.
            Vec3 c;
            outer.depth(m.x[i], c);
            own.push_back(c - m.x[i]);
        }
        for (const Vec3& d0 : directions.empty() ? own : directions) {
            const Vec3 d = d0.normalized();
            bool blocked = false;
            // March by h/2; every sphere the ray meets has its centre within
            // reach + h/4 < h of a sample, so the 27 cells around it hold it.
            int outside = 0;
            for (double t = 0; !blocked; t += 0.5 * cells.h) {
                const Vec3 p = m.x[i] + t * d;
                if ((p.array() < blo.array()).any() || (p.array() > bhi.array()).any()) break;
                cells.around(p, [&](int j) {
                    const Vec3 c = shell[j] - m.x[i];
                    const double along = c.dot(d);
                    if (along < 0) return;
                    if ((c - along * d).squaredNorm() < reach[j] * reach[j]) blocked = true;
                });
                // Shell centres lie inside the surface: a few samples
                // outside it end the ray.
                outside = outer.inside(p) ? 0 : outside + 1;
                if (outside > 3) break;
            }
            if (!blocked) {
                reached[i] = 1;
                break;
            }
        }
    }
    std::vector<Index> open;
    for (std::size_t i = 0; i < m.size(); ++i)
        if (reached[i]) open.push_back(static_cast<Index>(i));
    return open;
}

}  // namespace dem::clam
