// The drop test (definitions in drop_test.hpp).
#include "dem/experiments/drop_test.hpp"

#include "dem/io/atomic_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <optional>
#include <random>

namespace dem::experiments {

Eigen::Matrix3d drop_orientation(const std::string& name, std::uint64_t seed)
{
    using Eigen::AngleAxisd;
    if (name == "flat") return AngleAxisd(-pi / 2, Vec3::UnitX()).toRotationMatrix();   // -y -> -z
    if (name == "anterior") return AngleAxisd(-pi / 2, Vec3::UnitY()).toRotationMatrix();  // -x -> -z
    if (name == "posterior") return AngleAxisd(pi / 2, Vec3::UnitY()).toRotationMatrix();  // +x -> -z
    if (name == "dorsal") return AngleAxisd(pi, Vec3::UnitX()).toRotationMatrix();        // +z -> -z
    if (name == "ventral") return Eigen::Matrix3d::Identity();
    if (name == "random") {
        // Uniform random rotation (Shoemake's subgroup algorithm).
        std::mt19937_64 g(seed);
        auto u = [&] { return static_cast<double>(g() >> 11) * 0x1.0p-53; };
        const double u1 = u(), u2 = u(), u3 = u();
        const Quat q(std::sqrt(u1) * std::cos(2 * pi * u3), std::sqrt(1 - u1) * std::sin(2 * pi * u2),
                     std::sqrt(1 - u1) * std::cos(2 * pi * u2), std::sqrt(u1) * std::sin(2 * pi * u3));
        return q.normalized().toRotationMatrix();
    }
    throw InputError("orientation '" + name + "' is not accepted; valid: flat, anterior, posterior, dorsal, ventral, random");
}

Eigen::Matrix3d drop_tilt(double angle_deg, double azimuth_deg)
{
    if (!(angle_deg >= 0 && angle_deg <= 90))
        throw InputError("drop: tilt.angle = " + std::to_string(angle_deg) + " degrees is outside [0, 90]");
    if (!(azimuth_deg >= 0 && azimuth_deg < 360))
        throw InputError("drop: tilt.azimuth = " + std::to_string(azimuth_deg) + " degrees is outside [0, 360)");
    const double az = azimuth_deg * pi / 180;
    return Eigen::AngleAxisd(angle_deg * pi / 180, Vec3(std::cos(az), std::sin(az), 0)).toRotationMatrix();
}

Eigen::Matrix3d drop_rotation(const DropSettings& s)
{
    const Eigen::Matrix3d R = drop_orientation(s.orientation, s.seed);
    const Eigen::Matrix3d T = drop_tilt(s.tilt_angle, s.tilt_azimuth);
    return s.tilt_angle == 0 ? R : Eigen::Matrix3d(T * R);  // no tilt: R exactly
}

namespace {

constexpr double g_earth = 9.81;  // m/s^2, as the case's gravity

// True when `key` names the pair [pa, pb] as "A-B" (either order); material
// names may contain dashes, so every split point is tried.
bool names_pair(const std::string& key, const std::string& pa, const std::string& pb)
{
    for (std::size_t d = key.find('-'); d != std::string::npos; d = key.find('-', d + 1)) {
        const std::string a = key.substr(0, d), b = key.substr(d + 1);
        if ((pa == a && pb == b) || (pa == b && pb == a)) return true;
    }
    return false;
}

// Merges the fields of `over` into every entry of the list `list` whose
// `pair` is named by `key`; false when none matches.
bool merge_into_pair(YAML::Node list, const std::string& key, const YAML::Node& over)
{
    bool found = false;
    for (auto t : list) {
        if (!t["pair"].IsSequence() || t["pair"].size() != 2) continue;
        if (!names_pair(key, t["pair"][0].as<std::string>(), t["pair"][1].as<std::string>())) continue;
        for (const auto& f : over) t[f.first.as<std::string>()] = f.second;
        found = true;
    }
    return found;
}

// "A-B, C-D": the pairs of the entries of `list`, for messages.
std::string pair_names(const YAML::Node& list)
{
    std::string names;
    for (const auto& t : list)
        if (t["pair"].IsSequence() && t["pair"].size() == 2)
            names += (names.empty() ? "" : ", ") + t["pair"][0].as<std::string>() + "-" + t["pair"][1].as<std::string>();
    return names.empty() ? "none" : names;
}

// Merges `over` into `base`: maps recursively; `bonds` entries named
// "A-B" update the bond type with pair [A, B] (either order), and an
// `interactions` map of "A-B" entries updates the interactions list.
void merge_physics(YAML::Node base, const YAML::Node& over, const std::string& path)
{
    for (const auto& kv : over) {
        const std::string key = kv.first.as<std::string>();
        if (path == "bonds" && key != "formation_time" && key != "tension" && key != "scatter_seed" && key != "types") {
            if (key.find('-') == std::string::npos) throw InputError("physics override bonds." + key + ": expected a bond type name like shell-shell");
            if (!kv.second.IsMap()) throw InputError("physics override bonds." + key + ": expected a map of bond-type keys");
            if (!merge_into_pair(base["types"], key, kv.second)) throw InputError("physics override bonds." + key + ": no such bond type in the model (its bond types: "
                                 + pair_names(base["types"]) + ")");
            continue;
        }
        if (path.empty() && key == "interactions" && kv.second.IsMap()) {
            for (const auto& e : kv.second) {
                const std::string pair = e.first.as<std::string>();
                const std::string where = "physics override interactions." + pair;
                if (pair.find('-') == std::string::npos) throw InputError(where + ": expected a material pair like shell-stainless_steel");
                if (!e.second.IsMap()) throw InputError(where + ": expected a map of interaction keys (restitution, static_friction, rolling_friction)");
                if (!merge_into_pair(base["interactions"], pair, e.second))
                    throw InputError(where + ": the model has no interactions entry for this material pair (its pairs: "
                                     + pair_names(base["interactions"]) + ")");
            }
            continue;
        }
        if (path == "materials" && !base[key] && !(kv.second.IsMap() && kv.second["density"] && kv.second["shear_modulus"]
                                                     && kv.second["poisson_ratio"])) {
            std::string names;
            for (const auto& m : base) names += (names.empty() ? "" : ", ") + m.first.as<std::string>();
            throw InputError("physics override materials." + key + ": the model has no material '" + key + "' (its materials: "
                             + names + "); a new material needs density, shear_modulus and poisson_ratio");
        }
        if (kv.second.IsMap() && base[key].IsMap()) merge_physics(base[key], kv.second, path.empty() ? key : path + "." + key);
        else base[key] = kv.second;
    }
}

void check_settings(const DropSettings& s)
{
    auto range = [](const char* key, double v, double lo, double hi, const char* unit) {
        if (!(v >= lo && v <= hi))
            throw InputError(std::string("drop: ") + key + " = " + std::to_string(v) + unit + " is outside [" +
                             std::to_string(lo) + ", " + std::to_string(hi) + "]");
    };
    range("height", s.height, min_drop_height, max_drop_height, " m");
    range("specimen.size_scale", s.size_scale, 0.5, 2, "");
    range("specimen.density_scale", s.density_scale, 0.5, 2, "");
    range("air_drag.drag_coefficient", s.air_drag.drag_coefficient, 0, 5, "");
    range("air_drag.air_density", s.air_drag.air_density, 0, 10, " kg/m^3");
    range("air_drag.frontal_area", s.air_drag.frontal_area, 0, 1e3, " m^2");
    drop_tilt(s.tilt_angle, s.tilt_azimuth);
    check_plane_support(s.plate_support);
}

// The clam as placed in the case: scaled, rotated, resting `gap` above the
// plate, with the merged physics and the impact state.
struct Placement {
    YAML::Node physics;
    std::vector<Vec3> x;
    std::vector<double> radius, contact_radius;
    DropImpact impact;
};

Placement place(const clam::ClamModel& m, const DropSettings& s, const std::string& override_yaml)
{
    check_settings(s);
    Placement P;
    P.physics = YAML::Load(m.physics_yaml);
    if (!override_yaml.empty()) {
        const YAML::Node over = YAML::Load(override_yaml);
        if (over.IsMap()) merge_physics(P.physics, over, "");
    }
    // Density scale on the clam's particle materials (a shared plate material
    // would not matter: a wall has no mass).
    std::vector<double> density(m.material_names.size());
    for (std::size_t k = 0; k < m.material_names.size(); ++k) {
        YAML::Node mat = P.physics["materials"][m.material_names[k]];
        if (!mat.IsMap() || !mat["density"]) throw InputError("drop: the model's physics has no density for material '" + m.material_names[k] + "'");
        if (s.density_scale != 1) mat["density"] = s.density_scale * mat["density"].as<double>();
        density[k] = mat["density"].as<double>();
    }
    const Eigen::Matrix3d R = drop_rotation(s);
    const double sc = s.size_scale;
    P.x.resize(m.size());
    P.radius = m.radius;
    P.contact_radius = m.contact_radius;
    double zmin = 1e30;
    Vec3 lo = Vec3::Constant(1e30), hi = Vec3::Constant(-1e30);
    double mass = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (sc != 1) {
            P.x[i] = R * (sc * (m.x[i] - m.centre_of_mass));
            P.radius[i] *= sc;
            P.contact_radius[i] *= sc;
        } else {
            P.x[i] = R * (m.x[i] - m.centre_of_mass);
        }
        const double r = P.radius[i];
        zmin = std::min(zmin, P.x[i].z() - r);
        lo = lo.cwiseMin(P.x[i] - Vec3::Constant(r));
        hi = hi.cwiseMax(P.x[i] + Vec3::Constant(r));
        mass += density[m.material[i]] * 4.0 / 3.0 * pi * r * r * r;  // as ParticleStore::finalise
    }
    for (auto& xi : P.x) xi.z() = xi.z() - zmin + s.gap;  // this rounding order, as before
    DropImpact& I = P.impact;
    I.mass = mass;
    I.area_from_clam = !(s.air_drag.frontal_area > 0);
    I.frontal_area = I.area_from_clam ? pi / 4 * (hi.x() - lo.x()) * (hi.y() - lo.y()) : s.air_drag.frontal_area;
    const auto& d = s.air_drag;
    I.terminal_speed = terminal_speed(mass, g_earth, d.drag_coefficient, d.air_density, I.frontal_area);
    I.free_fall_speed = std::sqrt(2 * g_earth * s.height);
    I.speed = impact_speed(s.height, mass, g_earth, d.drag_coefficient, d.air_density, I.frontal_area);
    return P;
}

}  // namespace

DropImpact drop_impact(const clam::ClamModel& model, const DropSettings& s, const std::string& physics_override)
{
    return place(model, s, physics_override).impact;
}

std::filesystem::path write_drop_case(const clam::ClamModel& m, const DropSettings& s, const std::string& override_yaml,
                                      double time_step, const std::filesystem::path& dir)
{
    const Placement P = place(m, s, override_yaml);
    std::filesystem::create_directories(dir);
    const double v0 = P.impact.speed;
    std::string csv = "id,material,x,y,z,radius,contact_radius,vx,vy,vz,region\n";
    char line[320];
    for (std::size_t i = 0; i < m.size(); ++i) {
        std::snprintf(line, sizeof line, "%llu,%s,%.17g,%.17g,%.17g,%.17g,%.17g,0,0,%.17g,%d\n",
                      static_cast<unsigned long long>(m.id[i]), m.material_names[m.material[i]].c_str(), P.x[i].x(),
                      P.x[i].y(), P.x[i].z(), P.radius[i], P.contact_radius[i], -v0, m.region[i]);
        csv += line;
    }
    io::write_file_atomic(dir / "particles.csv", csv);

    YAML::Node c = P.physics;
    c["particles"]["file"] = "particles.csv";
    YAML::Node plate;
    plate["name"] = "plate";
    plate["type"] = "plane";
    plate["material"] = s.plate_material;
    plate["point"] = std::vector<double>{0, 0, 0};
    plate["normal"] = std::vector<double>{0, 0, 1};
    c["walls"].push_back(plate);
    c["gravity"] = std::vector<double>{0, 0, -9.81};
    c["time"]["step"] = time_step;
    c["time"]["end"] = s.max_time;
    if (s.allow_unsafe_time_step) c["time"]["allow_unsafe"] = true;
    c["output"]["directory"] = ".";
    YAML::Emitter em;
    em.SetDoublePrecision(17);
    em << c;
    const auto file = dir / "case.yaml";
    io::write_file_atomic(file, "# Drop-test case written by `clamdem drop` (rerun with `clamdem run case.yaml`).\n" +
                                    std::string(em.c_str()) + "\n");
    return file;
}

DropResult run_drop(Simulation& sim, const DropSettings& s, const std::function<void(const Simulation&)>& each_step)
{
    DropResult r;
    const ParticleStore& p = sim.particles;
    const auto names = sim.wall_names();
    const auto it = std::find(names.begin(), names.end(), "plate");
    if (it == names.end()) throw InputError("drop: the case has no wall named 'plate'");
    const std::size_t plate = static_cast<std::size_t>(it - names.begin());
    auto com_vz = [&] {
        double mv = 0, m = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            mv += p.mass[i] * p.v[i].z();
            m += p.mass[i];
        }
        r.mass = m;
        return mv / m;
    };
    r.v_before = com_vz();
    // The energy budget of the report needs the tally (the clam is released
    // above the plate, so nothing is dissipated before this). It costs about
    // 12 % of a quick drop and changes nothing else, so studies that do not
    // report it switch it off (output.dissipation_tally: false).
    sim.settings.dissipation_tally = s.dissipation_tally;
    r.energy_before = sim.energies();
    const double dt = sim.settings.time_step;
    // Compliant plate: its contact half-kicks bracket each particle step, and
    // the spring-dashpot sub-step moves the wall before it (plane_support.hpp).
    const bool sprung = !s.plate_support.rigid();
    if (sprung && plate >= sim.planes.size()) throw InputError("drop: plate.support needs the plate to be a plane wall");
    std::optional<SupportedPlane> support;
    if (sprung) support.emplace(s.plate_support, sim.planes[plate], dt);
    const long per_bin = std::max(1L, std::lround(s.force_interval / dt));
    r.force_dt = per_bin * dt;
    // Room for the whole series (no growth in the loop), up to 2^20 bins.
    r.force.reserve(static_cast<std::size_t>(std::min(s.max_time / r.force_dt + 2.0, 1048576.0)));
    double bin_sum = 0;
    long bin_n = 0;
    bool touched = false;
    double separated_at = -1;
    while (sim.time() < s.max_time - 0.5 * dt) {
        if (sprung) {
            support->kick(sim.wall_loads()[plate].force, 0.5 * dt);
            support->drift(sim.planes[plate], sim.time() + dt);
        }
        sim.step();
        if (sprung) support->kick(sim.wall_loads()[plate].force, 0.5 * dt);
        const double F = -sim.wall_loads()[plate].force.z();
        r.impulse += F * dt;
        bin_sum += F;
        if (++bin_n == per_bin) {
            r.force.push_back(bin_sum / per_bin);
            bin_sum = 0;
            bin_n = 0;
        }
        if (F > 0) {
            if (!touched) r.contact_start = sim.time() - dt;
            touched = true;
            r.contact_end = sim.time();
            separated_at = -1;
        } else if (touched && separated_at < 0 && com_vz() > 0) {
            separated_at = sim.time();
            r.separated = true;
            r.v_after = com_vz();
        }
        if (each_step) each_step(sim);
        if (separated_at >= 0 && sim.time() >= separated_at + s.settle_time) break;
    }
    if (bin_n) r.force.push_back(bin_sum / per_bin);
    sim.check_finite();
    r.end_time = sim.time();
    r.steps = sim.step_index();
    r.v_final = com_vz();
    if (!r.separated) r.v_after = r.v_final;
    if (sprung) {
        r.plate_velocity = support->velocity();
        r.plate_min_displacement = support->min_displacement();
        r.support_impulse = support->support_impulse();
    }
    r.e_eff = r.v_before != 0 ? r.v_after / -r.v_before : 0;
    r.rebound_height = r.separated && r.v_after > 0 ? r.v_after * r.v_after / (2 * g_earth) : 0;
    r.energy_after = sim.energies();
    r.measured = apply_chain(s.chain, 0.0, r.force_dt, r.force);
    r.broken_by_type = sim.broken_by_type();

    // Crack map and the largest crack: clusters of broken shell-shell bonds.
    const int ss = [&] {
        const int shell = sim.materials.find("shell");
        return shell >= 0 ? sim.bond_type_of(shell, shell) : -1;
    }();
    std::map<Id, Id> parent;
    auto find = [&](Id a) {
        while (parent.at(a) != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    std::vector<const BreakEvent*> shell_breaks;
    for (const auto& e : sim.break_events()) {
        if (e.bond_type != ss) continue;
        shell_breaks.push_back(&e);
        if (e.region >= 0 && e.region < clam::n_regions) ++r.broken_shell_by_region[e.region];
        parent.emplace(e.id_a, e.id_a);
        parent.emplace(e.id_b, e.id_b);
        parent[find(e.id_a)] = find(e.id_b);
    }
    std::map<Id, std::pair<Vec3, Vec3>> box;
    for (const auto* e : shell_breaks) {
        const Id root = find(e->id_a);
        auto b = box.find(root);
        if (b == box.end()) box.emplace(root, std::make_pair(e->position, e->position));
        else {
            b->second.first = b->second.first.cwiseMin(e->position);
            b->second.second = b->second.second.cwiseMax(e->position);
        }
    }
    for (const auto& [root, b] : box) r.largest_crack = std::max(r.largest_crack, (b.second - b.first).norm());
    r.fractured = !shell_breaks.empty() && r.largest_crack >= s.crack_length;
    return r;
}

}  // namespace dem::experiments
