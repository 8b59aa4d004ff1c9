// clamfoam test: the surface-load mapping (src/demCoupling/bridge/
// surface_load_map.hpp), without OpenFOAM.
//
// A closed triangulated ellipsoid (semi-axes 20, 10, 15 mm) stands for the
// clam patch; its face centres and face areas are the fluid faces. The
// surface particles lie on an ellipsoid 1 mm inside. Checks (exit status 1
// on the first failure):
//   1. the grid locator gives the brute-force nearest particle for every face;
//   2. random face forces, accumulated in two halves (two "ranks") and summed,
//      then mapped with each moment correction: total force and moment about
//      the centre equal the face integrals, relative defect <= 1e-13 of the
//      load scale; the moment about another point is conserved too;
//      minimumNorm puts no torque on the particles;
//   3. known loads: a uniform pressure gives zero net force (relative to the
//      load scale, 1e-13); a linear pressure p = p0 + g.x gives the
//      buoyancy-like force -g V (V: the polyhedron's volume, by the
//      divergence theorem), exactly for the discrete surface (round-off:
//      1e-13 of the load scale, 1e-9 of the net force), and V is within 1 %
//      of the ellipsoid's 4/3 pi a b c.
#include "surface_load_map.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using namespace clamfoam;

namespace {

int failures = 0;

void check(bool ok, const char* what, double value, double limit)
{
    std::printf("%s %s: %.3e (limit %.1e)\n", ok ? "ok  " : "FAIL", what, value, limit);
    if (!ok) ++failures;
}

struct Surface {
    std::vector<double> centre, area;  // face centres, area vectors (outward)
};

// Triangulated ellipsoid from a latitude-longitude grid (outward normals).
Surface ellipsoid(double a, double b, double c, int nlat, int nlon)
{
    const double pi = 3.14159265358979323846;
    std::vector<double> v;
    auto point = [&](int i, int j, double* p) {
        const double th = pi * i / nlat, ph = 2 * pi * (j % nlon) / nlon;
        p[0] = a * std::sin(th) * std::cos(ph);
        p[1] = b * std::sin(th) * std::sin(ph);
        p[2] = c * std::cos(th);
    };
    Surface s;
    auto tri = [&](const double* p0, const double* p1, const double* p2) {
        const double e1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
        const double e2[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
        const double n[3] = {0.5 * (e1[1] * e2[2] - e1[2] * e2[1]), 0.5 * (e1[2] * e2[0] - e1[0] * e2[2]),
                             0.5 * (e1[0] * e2[1] - e1[1] * e2[0])};
        if (std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) < 1e-300) return;  // pole degenerate
        for (int k = 0; k < 3; ++k) {
            s.centre.push_back((p0[k] + p1[k] + p2[k]) / 3);
            s.area.push_back(n[k]);
        }
    };
    for (int i = 0; i < nlat; ++i)
        for (int j = 0; j < nlon; ++j) {
            double p00[3], p01[3], p10[3], p11[3];
            point(i, j, p00);
            point(i, j + 1, p01);
            point(i + 1, j, p10);
            point(i + 1, j + 1, p11);
            tri(p00, p10, p11);
            tri(p00, p11, p01);
        }
    return s;
}

double norm3(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

void cross(const double* a, const double* b, double* r)
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

// Maps face forces with both corrections and checks conservation.
void check_mapping(const char* label, const Surface& s, const std::vector<double>& forces,
                   const std::vector<double>& px, const std::vector<std::size_t>& nearest, const double* centre)
{
    const std::size_t nf = forces.size() / 3, np = px.size() / 3;
    // Patch integrals, Eq. (1).
    double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};
    for (std::size_t f = 0; f < nf; ++f) {
        const double r[3] = {s.centre[3 * f] - centre[0], s.centre[3 * f + 1] - centre[1],
                             s.centre[3 * f + 2] - centre[2]};
        double m[3];
        cross(r, &forces[3 * f], m);
        for (int k = 0; k < 3; ++k) {
            F[k] += forces[3 * f + k];
            M[k] += m[k];
        }
    }
    // Two "ranks": each accumulates half of the faces, then they add up.
    std::vector<double> fa(3 * np, 0.0), ca(3 * np, 0.0), fb(3 * np, 0.0), cb(3 * np, 0.0);
    double sa[2] = {0, 0}, sb[2] = {0, 0};
    const std::size_t half = nf / 2;
    accumulate_face_loads(s.centre.data(), forces.data(), half, nearest.data(), px.data(), centre, fa.data(),
                          ca.data(), sa);
    accumulate_face_loads(s.centre.data() + 3 * half, forces.data() + 3 * half, nf - half, nearest.data() + half,
                          px.data(), centre, fb.data(), cb.data(), sb);
    for (std::size_t k = 0; k < 3 * np; ++k) {
        fa[k] += fb[k];
        ca[k] += cb[k];
    }
    const double scales[2] = {sa[0] + sb[0], sa[1] + sb[1]};
    for (MomentCorrection mode : {MomentCorrection::couple, MomentCorrection::minimumNorm}) {
        std::vector<double> fo(3 * np), to(3 * np);
        const MappingDefect d =
            finish_surface_loads(mode, np, px.data(), centre, fa.data(), ca.data(), F, M, scales, fo.data(), to.data());
        char what[160];
        std::snprintf(what, sizeof what, "%s, %s: force defect", label, moment_correction_name(mode));
        check(d.force <= 1e-13, what, d.force, 1e-13);
        std::snprintf(what, sizeof what, "%s, %s: moment defect", label, moment_correction_name(mode));
        check(d.moment <= 1e-13, what, d.moment, 1e-13);
        // Moment about another point: the same defect bound holds.
        const double other[3] = {0.03, -0.02, 0.05};
        double Fo[3], Mo[3], Mt[3] = {0, 0, 0}, S = 0;
        particle_load_totals(np, px.data(), other, fo.data(), to.data(), Fo, Mo);
        for (std::size_t f = 0; f < nf; ++f) {
            const double r[3] = {s.centre[3 * f] - other[0], s.centre[3 * f + 1] - other[1],
                                 s.centre[3 * f + 2] - other[2]};
            double m[3];
            cross(r, &forces[3 * f], m);
            for (int k = 0; k < 3; ++k) Mt[k] += m[k];
            S += norm3(r) * norm3(&forces[3 * f]);
        }
        const double dM[3] = {Mo[0] - Mt[0], Mo[1] - Mt[1], Mo[2] - Mt[2]};
        std::snprintf(what, sizeof what, "%s, %s: moment defect about another point", label,
                      moment_correction_name(mode));
        check(norm3(dM) / S <= 1e-13, what, norm3(dM) / S, 1e-13);
        if (mode == MomentCorrection::minimumNorm) {
            double tmax = 0;
            for (double t : to) tmax = std::fmax(tmax, std::fabs(t));
            check(tmax == 0, "minimumNorm: particle torques are zero", tmax, 0);
        }
    }
}

}  // namespace

int main()
{
    const double a = 0.020, b = 0.010, c = 0.015, r = 0.001;
    const Surface s = ellipsoid(a, b, c, 60, 120);
    const std::size_t nf = s.centre.size() / 3;
    // Surface particles: a coarser grid on the inner ellipsoid.
    const Surface inner = ellipsoid(a - r, b - r, c - r, 24, 48);
    std::vector<double> px = inner.centre;
    const std::size_t np = px.size() / 3;
    std::printf("%zu faces, %zu surface particles\n", nf, np);
    const double centre[3] = {0.001, -0.0005, 0.002};

    // 1. Locator against brute force.
    NearestPointLocator loc;
    loc.build(px.data(), np);
    std::vector<std::size_t> nearest(nf);
    std::size_t wrong = 0;
    for (std::size_t f = 0; f < nf; ++f) {
        nearest[f] = loc.nearest(&s.centre[3 * f]);
        double best = 1e300;
        std::size_t bi = 0;
        for (std::size_t i = 0; i < np; ++i) {
            double d = 0;
            for (int k = 0; k < 3; ++k) d += std::pow(s.centre[3 * f + k] - px[3 * i + k], 2);
            if (d < best) {
                best = d;
                bi = i;
            }
        }
        wrong += bi != nearest[f];
    }
    // Far-away queries too (outside the grid).
    const double far[3][3] = {{1, 0, 0}, {-0.3, 0.2, -0.5}, {0, 0, 0}};
    for (const auto& q : far) {
        const std::size_t got = loc.nearest(q);
        double best = 1e300;
        std::size_t bi = 0;
        for (std::size_t i = 0; i < np; ++i) {
            double d = 0;
            for (int k = 0; k < 3; ++k) d += std::pow(q[k] - px[3 * i + k], 2);
            if (d < best) {
                best = d;
                bi = i;
            }
        }
        wrong += bi != got;
    }
    check(wrong == 0, "locator: faces whose nearest particle differs from brute force", double(wrong), 0);

    // 2. Random face forces.
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> forces(3 * nf);
    for (double& f : forces) f = u(rng);
    check_mapping("random forces", s, forces, px, nearest, centre);

    // 3. Known loads: uniform and linear pressure. Force on the body from
    // the fluid: -p S (S outward from the body).
    const double p0 = 5e6, g[3] = {1.0e5, -2.0e5, 3.0e5};  // Pa, Pa/m
    double V = 0;  // divergence theorem: V = 1/3 sum c_f . S_f
    for (std::size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) V += s.centre[3 * f + k] * s.area[3 * f + k] / 3;
    std::vector<double> fu(3 * nf), fl(3 * nf);
    for (std::size_t f = 0; f < nf; ++f) {
        const double pl = p0 + g[0] * s.centre[3 * f] + g[1] * s.centre[3 * f + 1] + g[2] * s.centre[3 * f + 2];
        for (int k = 0; k < 3; ++k) {
            fu[3 * f + k] = -p0 * s.area[3 * f + k];
            fl[3 * f + k] = -pl * s.area[3 * f + k];
        }
    }
    check_mapping("uniform pressure", s, fu, px, nearest, centre);
    check_mapping("linear pressure", s, fl, px, nearest, centre);
    double Fu[3] = {0, 0, 0}, Fl[3] = {0, 0, 0}, Su = 0;
    for (std::size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) {
            Fu[k] += fu[3 * f + k];
            Fl[k] += fl[3 * f + k];
        }
    for (std::size_t f = 0; f < nf; ++f) Su += norm3(&fu[3 * f]);
    check(norm3(Fu) / Su <= 1e-13, "uniform pressure: |net force| / sum |F_f|", norm3(Fu) / Su, 1e-13);
    const double expect[3] = {-g[0] * V, -g[1] * V, -g[2] * V};
    const double dF[3] = {Fl[0] - expect[0], Fl[1] - expect[1], Fl[2] - expect[2]};
    // p0 S_f sums to zero through cancellation of terms 1e4 times the net
    // force, so the net force is exact to round-off of the load scale.
    double Sl = 0;
    for (std::size_t f = 0; f < nf; ++f) Sl += norm3(&fl[3 * f]);
    check(norm3(dF) / Sl <= 1e-13, "linear pressure: |net force + g V_polyhedron| / sum |F_f|", norm3(dF) / Sl,
          1e-13);
    check(norm3(dF) / norm3(expect) <= 1e-9, "linear pressure: net force vs -g V_polyhedron (relative)",
          norm3(dF) / norm3(expect), 1e-9);
    const double Vexact = 4.0 / 3.0 * 3.14159265358979323846 * a * b * c;
    check(std::fabs(V - Vexact) / Vexact <= 0.01, "polyhedron volume vs 4/3 pi a b c (relative)",
          std::fabs(V - Vexact) / Vexact, 0.01);
    std::printf("linear pressure: net force (%.6g %.6g %.6g) N, expected -g V = (%.6g %.6g %.6g) N\n", Fl[0], Fl[1],
                Fl[2], expect[0], expect[1], expect[2]);

    std::printf(failures ? "test_surface_load_map: FAILED (%d)\n" : "test_surface_load_map: PASSED\n", failures);
    return failures ? 1 : 0;
}
