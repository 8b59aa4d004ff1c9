#include "dem/sim/simulation.hpp"

#include "dem/contact/hertz_mindlin.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

namespace dem {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string fmt(double v)
{
    std::ostringstream s;
    s.precision(4);
    s << v;
    return s.str();
}

// Blocked, thread-count-independent sum of per-particle wall loads.
WallLoad sum_wall(const std::vector<Vec3>& f, const std::vector<Vec3>& t, std::size_t n,
                  std::size_t nw, std::size_t w)
{
    WallLoad out;
    for (std::size_t i = 0; i < n; ++i) {
        out.force += f[i * nw + w];
        out.torque += t[i * nw + w];
    }
    return out;
}

}  // namespace

int Simulation::bond_type_of(int ma, int mb) const
{
    for (std::size_t k = 0; k < bond_types.size(); ++k) {
        const BondType& t = bond_types[k];
        if ((t.material_a == ma && t.material_b == mb) || (t.material_a == mb && t.material_b == ma))
            return static_cast<int>(k);
    }
    return -1;
}

std::vector<std::string> Simulation::wall_names() const
{
    std::vector<std::string> n;
    for (const auto& p : planes) n.push_back(p.name);
    for (const auto& m : meshes) n.push_back(m.name);
    return n;
}

void Simulation::initialise()
{
    const std::size_t n = particles.size();
    if (materials.size() == 0) throw InputError("no materials are defined");
    for (std::size_t i = 0; i < n; ++i) {
        const std::string who = "particle " + std::to_string(particles.id[i]);
        if (!(particles.radius[i] > 0.0) || !std::isfinite(particles.radius[i]))
            throw InputError(who + ": radius " + fmt(particles.radius[i]) + " m is outside the accepted range (0, inf)");
        if (!(particles.contact_radius[i] >= particles.radius[i]) || !std::isfinite(particles.contact_radius[i]))
            throw InputError(who + ": contact radius " + fmt(particles.contact_radius[i])
                             + " m must be finite and >= the radius " + fmt(particles.radius[i]) + " m");
        if (particles.material[i] < 0 || particles.material[i] >= materials.size())
            throw InputError(who + ": material index out of range");
    }
    {
        std::vector<Id> ids = particles.id;
        std::sort(ids.begin(), ids.end());
        const auto dup = std::adjacent_find(ids.begin(), ids.end());
        if (dup != ids.end()) throw InputError("particle id " + std::to_string(*dup) + " is used twice");
    }
    // Every pair of materials that can meet needs an interaction.
    std::set<int> used;
    for (int m : particles.material) used.insert(m);
    std::set<int> wall_mats;
    for (const auto& p : planes) wall_mats.insert(p.material);
    for (const auto& m : meshes) wall_mats.insert(m.material);
    for (int a : used) {
        for (int b : used)
            if (!materials.has_interaction(a, b))
                throw InputError("interactions: no entry for the material pair [" + materials[a].name + ", "
                                 + materials[b].name + "]");
        for (int w : wall_mats)
            if (!materials.has_interaction(a, w))
                throw InputError("interactions: no entry for the material pair [" + materials[a].name + ", "
                                 + materials[w].name + "] (particle on wall)");
    }
    materials.finalise(settings.edem_damping);
    particles.finalise(materials);
    rolling_ = make_rolling_law(settings.rolling_law, settings.rolling_coeffs, "contact.rolling");
    if (settings.skin <= 0.0) {
        double rmax = 0.0;
        for (double r : particles.radius) rmax = std::max(rmax, r);
        settings.skin = 0.1 * rmax;
    }
    search_radius_ = particles.radius;
    for (auto& m : meshes) m.move_to(time_);
    plane_xi_.assign(n * planes.size(), Vec3::Zero());
    plane_mr_.assign(n * planes.size(), Vec3::Zero());
    mesh_cand_.assign(meshes.size(), MeshCandidates{});
    const std::size_t nw = planes.size() + meshes.size();
    pw_force_.assign(n * nw, Vec3::Zero());
    pw_torque_.assign(n * nw, Vec3::Zero());
    wall_energy_.assign(n, 0.0);
    wall_loads_.assign(nw, WallLoad{});
    initialised_ = true;
    if (settings.form_bonds && !bonds_formed_ && time_ >= settings.bond_formation_time) create_bonds();
    check_time_step();
    rebuild_lists();
    compute_forces();
    check_finite();
    mech0_ = mechanical_energy();
}

std::size_t Simulation::create_bonds()
{
    std::vector<Pair> cand;
    CellList cl;
    cl.find_pairs(particles.x, particles.contact_radius, particles.id, 0.0, cand);
    // Existing bonds (e.g. read from a model file) are kept, not doubled.
    std::set<std::pair<Id, Id>> existing;
    for (std::size_t k = 0; k < bonds.size(); ++k)
        existing.insert({particles.id[bonds.a[k]], particles.id[bonds.b[k]]});
    std::size_t made = 0;
    for (const Pair& p : cand) {
        const int t = bond_type_of(particles.material[p.i], particles.material[p.j]);
        if (t < 0) continue;
        if (existing.count({particles.id[p.i], particles.id[p.j]})) continue;
        const double rb = bond_types[t].radius_factor * std::min(particles.radius[p.i], particles.radius[p.j]);
        bonds.add(p.i, p.j, t, rb, particles.x[p.i], particles.x[p.j]);
        ++made;
    }
    index_bonds();
    bonds_formed_ = true;
    if (initialised_) check_time_step();
    return made;
}

void Simulation::index_bonds()
{
    // Keep bonds in global-id order (a, b) so gathers are order-independent.
    std::vector<std::size_t> order(bonds.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t u, std::size_t v) {
        const Id au = particles.id[bonds.a[u]], av = particles.id[bonds.a[v]];
        return au != av ? au < av : particles.id[bonds.b[u]] < particles.id[bonds.b[v]];
    });
    BondStore sorted;
    for (std::size_t k : order) {
        sorted.add(bonds.a[k], bonds.b[k], bonds.type[k], bonds.radius[k], particles.x[bonds.a[k]],
                   particles.x[bonds.b[k]]);
        const std::size_t s = sorted.size() - 1;
        sorted.length0[s] = bonds.length0[k];
        sorted.broken[s] = bonds.broken[k];
        sorted.Fn[s] = bonds.Fn[k];
        sorted.Fs[s] = bonds.Fs[k];
        sorted.Mt[s] = bonds.Mt[k];
        sorted.Mb[s] = bonds.Mb[k];
        sorted.n_prev[s] = bonds.n_prev[k];
        sorted.utilisation[s] = bonds.utilisation[k];
    }
    bonds = std::move(sorted);
    // Bond gather CSR: filled in bond order, so each particle's partners come
    // out in increasing id (the argument of rebuild_lists()).
    const std::size_t n = particles.size();
    bgather_off_.assign(n + 1, 0);
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        ++bgather_off_[bonds.a[k] + 1];
        ++bgather_off_[bonds.b[k] + 1];
    }
    for (std::size_t i = 0; i < n; ++i) bgather_off_[i + 1] += bgather_off_[i];
    bgather_.assign(bgather_off_[n], 0);
    std::vector<int> next(bgather_off_.begin(), bgather_off_.end() - 1);
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        bgather_[next[bonds.b[k]]++] = static_cast<int>(2 * k + 1);
        bgather_[next[bonds.a[k]]++] = static_cast<int>(2 * k);
    }
}

TimeStepReport Simulation::time_step_report() const
{
    TimeStepReport r;
    r.rayleigh.value = r.bond_translational.value = r.bond_rotational.value = inf;
    const std::size_t n = particles.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Material& m = materials[particles.material[i]];
        const double rad = particles.radius[i];
        const double dt = pi * rad * std::sqrt(m.density / m.shear_modulus) / (0.1631 * m.poisson_ratio + 0.8766);
        if (dt < r.rayleigh.value) {
            r.rayleigh.value = dt;
            r.rayleigh.set_by = "material '" + m.name + "' (particle " + std::to_string(particles.id[i]) + ", r = "
                                + fmt(rad) + " m)";
        }
    }
    std::vector<double> kt(n, 0.0), kr(n, 0.0);
    std::vector<int> stiffest(n, -1);
    std::vector<double> kmax(n, 0.0);
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        if (bonds.broken[k]) continue;
        const BondType& t = bond_types[bonds.type[k]];
        const double rb = bonds.radius[k];
        const double A = pi * rb * rb, I = 0.25 * pi * rb * rb * rb * rb, J = 2 * I;
        const double s = std::max(t.normal_stiffness, t.shear_stiffness);
        const double krot = std::max(t.normal_stiffness * I, t.shear_stiffness * J);
        const Index ia = bonds.a[k], ib = bonds.b[k];
        const double L = bonds.length0[k];
        const double la = L * particles.radius[ia] / (particles.radius[ia] + particles.radius[ib]);
        const double lb = L - la;
        kt[ia] += s * A;
        kt[ib] += s * A;
        kr[ia] += krot + s * A * la * la;
        kr[ib] += krot + s * A * lb * lb;
        for (Index q : {ia, ib})
            if (s * A > kmax[q]) {
                kmax[q] = s * A;
                stiffest[q] = bonds.type[k];
            }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (kt[i] <= 0.0) continue;
        const std::string who = " (particle " + std::to_string(particles.id[i]) + ", " + std::to_string(0) + ")";
        const double dtt = 2.0 * std::sqrt(particles.mass[i] / kt[i]);
        const double dtr = 2.0 * std::sqrt(particles.inertia[i] / kr[i]);
        const std::string by = "bond type '" + bond_types[stiffest[i]].name + "' at particle "
                               + std::to_string(particles.id[i]) + " (material '"
                               + materials[particles.material[i]].name + "')";
        if (dtt < r.bond_translational.value) {
            r.bond_translational.value = dtt;
            r.bond_translational.set_by = by;
        }
        if (dtr < r.bond_rotational.value) {
            r.bond_rotational.value = dtr;
            r.bond_rotational.set_by = by;
        }
        (void)who;
    }
    r.safety_factor = settings.safety_factor;
    double m = r.rayleigh.value;
    r.limiting = "Rayleigh time step";
    if (r.bond_translational.value < m) {
        m = r.bond_translational.value;
        r.limiting = "translational bond limit";
    }
    if (r.bond_rotational.value < m) {
        m = r.bond_rotational.value;
        r.limiting = "rotational bond limit";
    }
    r.allowed = settings.safety_factor * m;
    return r;
}

void Simulation::check_time_step() const
{
    const double dt = settings.time_step;
    if (!(dt > 0.0) || !std::isfinite(dt))
        throw InputError("time.step = " + fmt(dt) + " s is outside the accepted range (0, inf)");
    if (!(settings.safety_factor > 0.0 && settings.safety_factor <= 1.0))
        throw InputError("time.safety_factor = " + fmt(settings.safety_factor) + " is outside (0, 1]");
    const TimeStepReport r = time_step_report();
    if (dt <= r.allowed) return;
    const TimeStepLimit& lim = r.limiting == "Rayleigh time step" ? r.rayleigh
                               : r.limiting == "translational bond limit" ? r.bond_translational
                                                                           : r.bond_rotational;
    const std::string msg = "time.step = " + fmt(dt) + " s exceeds the allowed " + fmt(r.allowed) + " s = "
                            + fmt(r.safety_factor) + " x the " + r.limiting + " " + fmt(lim.value)
                            + " s, set by " + lim.set_by;
    if (!settings.allow_unsafe_time_step)
        throw InputError(msg + "; reduce time.step or set time.allow_unsafe: true");
    std::cerr << "warning: " << msg << " (allowed by time.allow_unsafe)\n";
}

void Simulation::rebuild_lists()
{
    const std::size_t n = particles.size();
    // Keep the old pairs and their history to carry it over.
    std::vector<Pair> old_pairs;
    old_pairs.swap(pairs_);
    std::vector<Vec3> old_xi, old_mr;
    old_xi.swap(pair_xi_);
    old_mr.swap(pair_mr_);
    cells_.find_pairs(particles.x, search_radius_, particles.id, settings.skin, pairs_);
    const std::size_t np = pairs_.size();
    pair_xi_.assign(np, Vec3::Zero());
    pair_mr_.assign(np, Vec3::Zero());
    pair_f_.resize(np);
    pair_ti_.resize(np);
    pair_tj_.resize(np);
    pair_energy_.resize(np);
    {
        const auto& id = particles.id;
        std::size_t o = 0;
        for (std::size_t k = 0; k < np && o < old_pairs.size(); ++k) {
            const Id a = id[pairs_[k].i], b = id[pairs_[k].j];
            while (o < old_pairs.size()) {
                const Id oa = id[old_pairs[o].i], ob = id[old_pairs[o].j];
                if (oa < a || (oa == a && ob < b)) { ++o; continue; }
                if (oa == a && ob == b) {
                    pair_xi_[k] = old_xi[o];
                    pair_mr_[k] = old_mr[o];
                }
                break;
            }
        }
    }
    // Gather CSR: in pair order each particle meets first the pairs where it
    // is j (partner id lower, increasing) and then those where it is i
    // (partner id higher, increasing): the segment comes out sorted.
    pgather_off_.assign(n + 1, 0);
    for (const Pair& p : pairs_) {
        ++pgather_off_[p.i + 1];
        ++pgather_off_[p.j + 1];
    }
    for (std::size_t i = 0; i < n; ++i) pgather_off_[i + 1] += pgather_off_[i];
    pgather_.resize(pgather_off_[n]);
    scratch_.assign(pgather_off_.begin(), pgather_off_.end() - 1);
    for (std::size_t k = 0; k < np; ++k) {
        pgather_[scratch_[pairs_[k].i]++] = static_cast<int>(2 * k);
        pgather_[scratch_[pairs_[k].j]++] = static_cast<int>(2 * k + 1);
    }
    // Mesh candidates: (particle, triangle) within r + skin.
    double rmax = 0.0;
    for (double r : particles.radius) rmax = std::max(rmax, r);
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const MeshWall& w = meshes[m];
        MeshCandidates& mc = mesh_cand_[m];
        struct Cand { Id pid; Index p; int tri; Vec3 xi, mr; };
        std::vector<Cand> old;
        for (std::size_t i = 0; i < n; ++i)
            for (int c = mc.off.empty() ? 0 : mc.off[i]; !mc.off.empty() && c < mc.off[i + 1]; ++c)
                old.push_back(Cand{particles.id[i], static_cast<Index>(i), mc.tri[c], mc.xi[c], mc.mr[c]});
        std::vector<Cand> now;
        for (std::size_t t = 0; t < w.triangles.size(); ++t) {
            const Vec3& a = w.vertices[w.triangles[t][0]];
            const Vec3& b = w.vertices[w.triangles[t][1]];
            const Vec3& c = w.vertices[w.triangles[t][2]];
            const Vec3 pad = Vec3::Constant(rmax + settings.skin);
            scratch_.clear();
            cells_.query_box(a.cwiseMin(b).cwiseMin(c) - pad, a.cwiseMax(b).cwiseMax(c) + pad, scratch_);
            for (Index i : scratch_) {
                TriFeature f;
                const Vec3 cp = closest_point_on_triangle(particles.x[i], a, b, c, f);
                const double lim = particles.radius[i] + settings.skin;
                if ((cp - particles.x[i]).squaredNorm() < lim * lim)
                    now.push_back(Cand{particles.id[i], i, static_cast<int>(t), Vec3::Zero(), Vec3::Zero()});
            }
        }
        auto less = [](const Cand& u, const Cand& v) { return u.pid != v.pid ? u.pid < v.pid : u.tri < v.tri; };
        std::sort(now.begin(), now.end(), less);
        std::sort(old.begin(), old.end(), less);
        std::size_t o = 0;
        for (Cand& c : now) {
            while (o < old.size() && less(old[o], c)) ++o;
            if (o < old.size() && old[o].pid == c.pid && old[o].tri == c.tri) {
                c.xi = old[o].xi;
                c.mr = old[o].mr;
            }
        }
        // CSR by storage index; within a particle, triangles ascending.
        std::stable_sort(now.begin(), now.end(), [](const Cand& u, const Cand& v) { return u.p < v.p; });
        mc.off.assign(n + 1, 0);
        mc.particle.resize(now.size());
        mc.tri.resize(now.size());
        mc.xi.resize(now.size());
        mc.mr.resize(now.size());
        for (std::size_t c = 0; c < now.size(); ++c) {
            ++mc.off[now[c].p + 1];
            mc.particle[c] = now[c].p;
            mc.tri[c] = now[c].tri;
            mc.xi[c] = now[c].xi;
            mc.mr[c] = now[c].mr;
        }
        for (std::size_t i = 0; i < n; ++i) mc.off[i + 1] += mc.off[i];
    }
    mesh_time_at_build_ = time_;
    tracker_.reset(particles.x);
}

void Simulation::compute_forces()
{
    ParticleStore& p = particles;
    const long np = static_cast<long>(pairs_.size());
    const double dt = settings.time_step;
    const RollingLaw* roll = rolling_.get();

#pragma omp parallel for schedule(static)
    for (long k = 0; k < np; ++k) {
        const Index i = pairs_[k].i, j = pairs_[k].j;
        const Vec3 d = p.x[j] - p.x[i];
        const double dist = d.norm();
        const double delta = p.radius[i] + p.radius[j] - dist;
        if (!(delta > 0.0)) {
            pair_f_[k].setZero();
            pair_ti_[k].setZero();
            pair_tj_[k].setZero();
            pair_xi_[k].setZero();
            pair_mr_[k].setZero();
            pair_energy_[k] = 0.0;
            continue;
        }
        const Vec3 n = d / dist;
        const double ai = p.radius[i] - 0.5 * delta, aj = p.radius[j] - 0.5 * delta;
        const Vec3 v_rel = p.v[i] - p.v[j] + (ai * p.omega[i] + aj * p.omega[j]).cross(n);
        const double R_star = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
        const double m_star = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
        const PairConstants& pc = materials.pair(p.material[i], p.material[j]);
        const HertzMindlinResult hm = hertz_mindlin(pc, n, delta, v_rel, R_star, m_star, dt, pair_xi_[k]);
        pair_f_[k] = -hm.F_n * n + hm.F_t;
        const Vec3 tt = n.cross(hm.F_t);
        pair_ti_[k] = ai * tt;
        pair_tj_[k] = aj * tt;
        if (roll && pc.mu_r > 0.0) {
            RollingInput in;
            in.n = n;
            in.w_rel = p.omega[i] - p.omega[j];
            in.F_n = hm.F_n;
            in.S_n = hm.S_n;
            in.R_star = R_star;
            const double Ii = p.inertia[i] + p.mass[i] * p.radius[i] * p.radius[i];
            const double Ij = p.inertia[j] + p.mass[j] * p.radius[j] * p.radius[j];
            in.I_roll = Ii * Ij / (Ii + Ij);
            in.I_spin = p.inertia[i] * p.inertia[j] / (p.inertia[i] + p.inertia[j]);
            in.mu_r = pc.mu_r;
            in.dt = dt;
            const Vec3 M = roll->torque(in, pair_mr_[k]);
            pair_ti_[k] += M;
            pair_tj_[k] -= M;
        }
        const double S_t = 8.0 * pc.G_star * std::sqrt(R_star * delta);
        pair_energy_[k] = 0.4 * hm.k_n * delta * delta * std::sqrt(delta) + 0.5 * S_t * pair_xi_[k].squaredNorm();
    }

    const std::size_t n_broke = update_parallel_bonds(bonds, p, bond_types, dt, settings.bond_options);

    const long n = static_cast<long>(p.size());
    const std::size_t npl = planes.size(), nw = npl + meshes.size();
    const Vec3 g = settings.gravity;
    const double t_now = time_;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
        Vec3 f = p.mass[i] * g + p.f_ext[i];
        Vec3 t = p.t_ext[i];
        for (int e = pgather_off_[i]; e < pgather_off_[i + 1]; ++e) {
            const int k = pgather_[e] >> 1;
            if (pgather_[e] & 1) {
                f -= pair_f_[k];
                t += pair_tj_[k];
            } else {
                f += pair_f_[k];
                t += pair_ti_[k];
            }
        }
        for (int e = bgather_off_.empty() ? 0 : bgather_off_[i]; !bgather_off_.empty() && e < bgather_off_[i + 1]; ++e) {
            const int k = bgather_[e] >> 1;
            if (bonds.broken[k]) continue;
            if (bgather_[e] & 1) {
                f += bonds.force_b[k];
                t += bonds.torque_b[k];
            } else {
                f -= bonds.force_b[k];
                t += bonds.torque_a[k];
            }
        }
        double e_wall = 0.0;
        const double r = p.radius[i];
        // Planes.
        for (std::size_t w = 0; w < npl; ++w) {
            const PlaneWall& pl = planes[w];
            Vec3& xi = plane_xi_[i * npl + w];
            Vec3& mr = plane_mr_[i * npl + w];
            Vec3& wf = pw_force_[i * nw + w];
            Vec3& wt = pw_torque_[i * nw + w];
            const Vec3 pt = pl.point(t_now);
            const double s = (p.x[i] - pt).dot(pl.normal);
            const double delta = r - s;
            if (!(delta > 0.0)) {
                xi.setZero();
                mr.setZero();
                wf.setZero();
                wt.setZero();
                continue;
            }
            const Vec3 nrm = -pl.normal;  // from particle to wall
            const double ai = r - delta;  // contact point on the plane
            const Vec3 v_rel = p.v[i] + ai * p.omega[i].cross(nrm) - pl.velocity;
            const PairConstants& pc = materials.pair(p.material[i], pl.material);
            const HertzMindlinResult hm = hertz_mindlin(pc, nrm, delta, v_rel, r, p.mass[i], dt, xi);
            const Vec3 F = -hm.F_n * nrm + hm.F_t;
            Vec3 T = ai * nrm.cross(hm.F_t);
            if (roll && pc.mu_r > 0.0) {
                RollingInput in;
                in.n = nrm;
                in.w_rel = p.omega[i];
                in.F_n = hm.F_n;
                in.S_n = hm.S_n;
                in.R_star = r;
                in.I_roll = p.inertia[i] + p.mass[i] * r * r;
                in.I_spin = p.inertia[i];
                in.mu_r = pc.mu_r;
                in.dt = dt;
                T += roll->torque(in, mr);
            }
            f += F;
            t += T;
            const Vec3 cp = p.x[i] + ai * nrm;
            wf = -F;
            wt = (cp - pt).cross(-F) - (T - ai * nrm.cross(hm.F_t));
            const double S_t = 8.0 * pc.G_star * std::sqrt(r * delta);
            e_wall += 0.4 * hm.k_n * delta * delta * std::sqrt(delta) + 0.5 * S_t * xi.squaredNorm();
        }
        // Meshes, with duplicate edge and vertex contacts removed.
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            const MeshWall& mw = meshes[m];
            MeshCandidates& mc = mesh_cand_[m];
            Vec3& wf = pw_force_[i * nw + npl + m];
            Vec3& wt = pw_torque_[i * nw + npl + m];
            wf.setZero();
            wt.setZero();
            if (mc.off.empty()) continue;
            constexpr int max_local = 32;
            int acc_c[max_local];
            int acc_v[max_local][2];
            TriFeature acc_f[max_local];
            Vec3 acc_cp[max_local];
            int nacc = 0;
            // Two passes: faces first, then edges and vertices not covered.
            for (int pass = 0; pass < 2; ++pass) {
                for (int c = mc.off[i]; c < mc.off[i + 1]; ++c) {
                    const auto& tri = mw.triangles[mc.tri[c]];
                    TriFeature feat;
                    const Vec3 cp = closest_point_on_triangle(p.x[i], mw.vertices[tri[0]], mw.vertices[tri[1]],
                                                              mw.vertices[tri[2]], feat);
                    const double dist = (cp - p.x[i]).norm();
                    if (!(dist < r)) continue;
                    const bool is_face = feat == TriFeature::face;
                    if ((pass == 0) != is_face) continue;
                    int va = -1, vb = -1;
                    switch (feat) {
                    case TriFeature::edge01: va = tri[0]; vb = tri[1]; break;
                    case TriFeature::edge12: va = tri[1]; vb = tri[2]; break;
                    case TriFeature::edge20: va = tri[2]; vb = tri[0]; break;
                    case TriFeature::vertex0: va = tri[0]; break;
                    case TriFeature::vertex1: va = tri[1]; break;
                    case TriFeature::vertex2: va = tri[2]; break;
                    case TriFeature::face: break;
                    }
                    if (va > vb && vb >= 0) std::swap(va, vb);
                    bool covered = false;
                    for (int q = 0; q < nacc && !is_face; ++q) {
                        const auto& tq = mw.triangles[mc.tri[acc_c[q]]];
                        auto has = [&](int v) { return v < 0 || tq[0] == v || tq[1] == v || tq[2] == v; };
                        if (acc_f[q] == TriFeature::face && has(va) && has(vb)) covered = true;
                        if (acc_f[q] != TriFeature::face) {
                            // same feature, or a vertex of an accepted edge
                            if (acc_v[q][0] == va && acc_v[q][1] == vb) covered = true;
                            if (vb < 0 && (acc_v[q][0] == va || acc_v[q][1] == va)) covered = true;
                        }
                    }
                    if (covered || nacc == max_local) continue;
                    acc_c[nacc] = c;
                    acc_v[nacc][0] = va;
                    acc_v[nacc][1] = vb;
                    acc_f[nacc] = feat;
                    acc_cp[nacc] = cp;
                    ++nacc;
                }
            }
            const Vec3 centre = mw.centre(t_now);
            int q = 0;
            for (int c = mc.off[i]; c < mc.off[i + 1]; ++c) {
                bool accepted = false;
                int qa = 0;
                for (qa = 0; qa < nacc; ++qa)
                    if (acc_c[qa] == c) {
                        accepted = true;
                        break;
                    }
                if (!accepted) {
                    mc.xi[c].setZero();
                    mc.mr[c].setZero();
                    continue;
                }
                ++q;
                const Vec3 cp = acc_cp[qa];
                const Vec3 dvec = cp - p.x[i];
                const double dist = dvec.norm();
                const double delta = r - dist;
                const Vec3 nrm = dvec / dist;
                const double ai = dist;
                const Vec3 v_rel = p.v[i] + ai * p.omega[i].cross(nrm) - mw.velocity_at(cp, t_now);
                const PairConstants& pc = materials.pair(p.material[i], mw.material);
                const HertzMindlinResult hm = hertz_mindlin(pc, nrm, delta, v_rel, r, p.mass[i], dt, mc.xi[c]);
                const Vec3 F = -hm.F_n * nrm + hm.F_t;
                Vec3 T = ai * nrm.cross(hm.F_t);
                Vec3 Mroll = Vec3::Zero();
                if (roll && pc.mu_r > 0.0) {
                    RollingInput in;
                    in.n = nrm;
                    in.w_rel = p.omega[i];
                    in.F_n = hm.F_n;
                    in.S_n = hm.S_n;
                    in.R_star = r;
                    in.I_roll = p.inertia[i] + p.mass[i] * r * r;
                    in.I_spin = p.inertia[i];
                in.I_spin = p.inertia[i];
                    in.mu_r = pc.mu_r;
                    in.dt = dt;
                    Mroll = roll->torque(in, mc.mr[c]);
                    T += Mroll;
                }
                f += F;
                t += T;
                wf -= F;
                wt += (cp - centre).cross(-F) - Mroll;
                const double S_t = 8.0 * pc.G_star * std::sqrt(r * delta);
                e_wall += 0.4 * hm.k_n * delta * delta * std::sqrt(delta) + 0.5 * S_t * mc.xi[c].squaredNorm();
            }
            (void)q;
        }
        wall_energy_[i] = e_wall;
        p.f[i] = f;
        p.torque[i] = t;
    }
    for (std::size_t w = 0; w < nw; ++w) wall_loads_[w] = sum_wall(pw_force_, pw_torque_, p.size(), nw, w);
    if (n_broke > 0) record_breaks();
}

void Simulation::record_breaks()
{
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        if (bonds.broken[k] != 1) continue;
        bonds.broken[k] = 2;
        const Index a = bonds.a[k], b = bonds.b[k];
        const BondStress s = parallel_bond_stress(bonds.Fn[k], bonds.Fs[k], bonds.Mt[k], bonds.Mb[k],
                                                  bonds.radius[k], bond_types[bonds.type[k]],
                                                  settings.bond_options.absolute_tension);
        BreakEvent e;
        e.time = time_;
        e.id_a = particles.id[a];
        e.id_b = particles.id[b];
        e.position = 0.5 * (particles.x[a] + particles.x[b]);
        e.mode = s.mode;
        e.bond_type = bonds.type[k];
        e.region = particles.region[a] >= 0 ? particles.region[a] : particles.region[b];
        e.sigma = s.sigma;
        e.tau = s.tau;
        events_.push_back(e);
        ++particles.broken_bonds[a];
        ++particles.broken_bonds[b];
    }
}

void Simulation::step()
{
    if (!initialised_) throw StateError("Simulation::step() called before initialise()");
    ParticleStore& p = particles;
    const double dt = settings.time_step;
    const double h = 0.5 * dt;
    const long n = static_cast<long>(p.size());
    // Work of the walls over this step (first half with the current loads).
    double work = 0.0;
    for (std::size_t w = 0; w < planes.size(); ++w) work -= wall_loads_[w].force.dot(planes[w].velocity) * h;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const WallLoad& L = wall_loads_[planes.size() + m];
        work -= (L.force.dot(meshes[m].velocity) + L.torque.dot(meshes[m].angular_velocity)) * h;
    }
    double ext = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : ext)
    for (long i = 0; i < n; ++i) {
        if (p.fixed[i]) {
            p.x[i] += dt * p.v[i];
            continue;
        }
        p.v[i] += h / p.mass[i] * p.f[i];
        p.omega[i] += h / p.inertia[i] * p.torque[i];
        ext += (p.f_ext[i].dot(p.v[i]) + p.t_ext[i].dot(p.omega[i])) * h;
        p.x[i] += dt * p.v[i];
        const double wn = p.omega[i].norm();
        if (wn > 0.0) {
            const Quat dq(Eigen::AngleAxisd(wn * dt, p.omega[i] / wn));
            p.q[i] = (dq * p.q[i]).normalized();
        }
    }
    time_ += dt;
    ++step_;
    for (auto& m : meshes) m.move_to(time_);
    if (settings.form_bonds && !bonds_formed_ && time_ >= settings.bond_formation_time) create_bonds();

    double mesh_travel = 0.0;
    for (const auto& m : meshes) {
        double rmax = 0.0;
        for (const auto& v : m.vertices) rmax = std::max(rmax, (v - m.centre(time_)).norm());
        mesh_travel = std::max(mesh_travel, (m.velocity.norm() + m.angular_velocity.norm() * rmax)
                                                * (time_ - mesh_time_at_build_));
    }
    const double eff_skin = settings.skin - 2.0 * mesh_travel;
    if (eff_skin <= 0.0 || tracker_.needs_rebuild(p.x, eff_skin)) rebuild_lists();
    compute_forces();
#pragma omp parallel for schedule(static) reduction(+ : ext)
    for (long i = 0; i < n; ++i) {
        if (p.fixed[i]) continue;
        p.v[i] += h / p.mass[i] * p.f[i];
        p.omega[i] += h / p.inertia[i] * p.torque[i];
        ext += (p.f_ext[i].dot(p.v[i]) + p.t_ext[i].dot(p.omega[i])) * h;
    }
    for (std::size_t w = 0; w < planes.size(); ++w) work -= wall_loads_[w].force.dot(planes[w].velocity) * h;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const WallLoad& L = wall_loads_[planes.size() + m];
        work -= (L.force.dot(meshes[m].velocity) + L.torque.dot(meshes[m].angular_velocity)) * h;
    }
    work_in_ += work + ext;
}

void Simulation::check_finite() const
{
    const ParticleStore& p = particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!std::isfinite(p.x[i].sum()) || !std::isfinite(p.v[i].sum()) || !std::isfinite(p.omega[i].sum())
            || !std::isfinite(p.f[i].sum()) || !std::isfinite(p.torque[i].sum()))
            throw StateError("non-finite state at t = " + fmt(time_) + " s, step " + std::to_string(step_)
                             + ": particle " + std::to_string(p.id[i]) + " (material '"
                             + materials[p.material[i]].name + "'); the run stops here");
    }
}

double Simulation::mechanical_energy() const
{
    return energies().mechanical();
}

Energies Simulation::energies() const
{
    Energies e;
    const ParticleStore& p = particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        e.kinetic_translational += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        e.kinetic_rotational += 0.5 * p.inertia[i] * p.omega[i].squaredNorm();
        e.gravity_potential -= p.mass[i] * settings.gravity.dot(p.x[i]);
        e.contact_elastic += wall_energy_.empty() ? 0.0 : wall_energy_[i];
    }
    for (double pe : pair_energy_) e.contact_elastic += pe;
    for (std::size_t k = 0; k < bonds.size(); ++k)
        if (!bonds.broken[k])
            e.bond_elastic += parallel_bond_energy(bonds.Fn[k], bonds.Fs[k], bonds.Mt[k], bonds.Mb[k],
                                                   bonds.radius[k], bond_types[bonds.type[k]]);
    e.work_in = work_in_;
    e.dissipated = mech0_ + work_in_ - e.mechanical();
    return e;
}

std::size_t Simulation::intact_bonds() const
{
    std::size_t c = 0;
    for (auto b : bonds.broken) c += b == 0;
    return c;
}

std::vector<std::size_t> Simulation::broken_by_type() const
{
    std::vector<std::size_t> c(bond_types.size(), 0);
    for (std::size_t k = 0; k < bonds.size(); ++k)
        if (bonds.broken[k]) ++c[bonds.type[k]];
    return c;
}

std::size_t Simulation::contacts_in_touch() const
{
    std::size_t c = 0;
    for (std::size_t k = 0; k < pairs_.size(); ++k)
        c += (particles.radius[pairs_[k].i] + particles.radius[pairs_[k].j]
              - (particles.x[pairs_[k].j] - particles.x[pairs_[k].i]).norm()) > 0.0;
    return c;
}

}  // namespace dem
