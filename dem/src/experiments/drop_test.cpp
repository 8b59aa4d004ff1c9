// The drop test (definitions in drop_test.hpp).
#include "dem/experiments/drop_test.hpp"

#include "dem/io/atomic_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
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

namespace {

// Merges `over` into `base`: maps recursively; `bonds` entries named
// "A-B" update the bond type with pair [A, B] (either order).
void merge_physics(YAML::Node base, const YAML::Node& over, const std::string& path)
{
    for (const auto& kv : over) {
        const std::string key = kv.first.as<std::string>();
        if (path == "bonds" && key != "formation_time" && key != "tension" && key != "types") {
            const auto dash = key.find('-');
            if (dash == std::string::npos) throw InputError("physics override bonds." + key + ": expected a bond type name like shell-shell");
            const std::string a = key.substr(0, dash), b = key.substr(dash + 1);
            bool found = false;
            for (auto t : base["types"]) {
                const std::string pa = t["pair"][0].as<std::string>(), pb = t["pair"][1].as<std::string>();
                if ((pa == a && pb == b) || (pa == b && pb == a)) {
                    for (const auto& f : kv.second) t[f.first.as<std::string>()] = f.second;
                    found = true;
                }
            }
            if (!found) throw InputError("physics override bonds." + key + ": no such bond type in the model");
            continue;
        }
        if (kv.second.IsMap() && base[key].IsMap()) merge_physics(base[key], kv.second, path.empty() ? key : path + "." + key);
        else base[key] = kv.second;
    }
}

}  // namespace

std::filesystem::path write_drop_case(const clam::ClamModel& m, const DropSettings& s, const std::string& override_yaml,
                                      double time_step, const std::filesystem::path& dir)
{
    if (!(s.height >= 0.01 && s.height <= 10)) throw InputError("drop: height " + std::to_string(s.height) + " m is outside [0.01, 10]");
    std::filesystem::create_directories(dir);
    const Eigen::Matrix3d R = drop_orientation(s.orientation, s.seed);
    std::vector<Vec3> x(m.size());
    double zmin = 1e30;
    for (std::size_t i = 0; i < m.size(); ++i) {
        x[i] = R * (m.x[i] - m.centre_of_mass);
        zmin = std::min(zmin, x[i].z() - m.radius[i]);
    }
    const double v0 = std::sqrt(2 * 9.81 * s.height);
    std::string csv = "id,material,x,y,z,radius,contact_radius,vx,vy,vz,region\n";
    char line[320];
    for (std::size_t i = 0; i < m.size(); ++i) {
        std::snprintf(line, sizeof line, "%llu,%s,%.17g,%.17g,%.17g,%.17g,%.17g,0,0,%.17g,%d\n",
                      static_cast<unsigned long long>(m.id[i]), m.material_names[m.material[i]].c_str(), x[i].x(),
                      x[i].y(), x[i].z() - zmin + s.gap, m.radius[i], m.contact_radius[i], -v0, m.region[i]);
        csv += line;
    }
    io::write_file_atomic(dir / "particles.csv", csv);

    YAML::Node c = YAML::Load(m.physics_yaml);
    if (!override_yaml.empty()) {
        const YAML::Node over = YAML::Load(override_yaml);
        if (over.IsMap()) merge_physics(c, over, "");
    }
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
    r.energy_before = sim.energies();
    const double dt = sim.settings.time_step;
    const long per_bin = std::max(1L, std::lround(s.force_interval / dt));
    r.force_dt = per_bin * dt;
    double bin_sum = 0;
    long bin_n = 0;
    bool touched = false;
    double separated_at = -1;
    while (sim.time() < s.max_time - 0.5 * dt) {
        sim.step();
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
    if (!r.separated) r.v_after = com_vz();
    r.e_eff = r.v_before != 0 ? r.v_after / -r.v_before : 0;
    r.rebound_height = r.separated && r.v_after > 0 ? r.v_after * r.v_after / (2 * 9.81) : 0;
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
