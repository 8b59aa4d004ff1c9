// The clam model directory: model.yaml + particles.csv (format in model.hpp).
#include "dem/clam/model.hpp"

#include "dem/io/atomic_file.hpp"
#include "dem/io/csv.hpp"
#include "dem/io/errors.hpp"
#include "dem/io/yaml_node.hpp"
#include "dem/sim/simulation.hpp"

#include <cstdio>
#include <map>
#include <sstream>

namespace dem::clam {

namespace {
constexpr const char* format_tag = "clamfoam-clam-model";
constexpr int format_version = 1;
}  // namespace

const char* region_name(int region)
{
    switch (region) {
    case anterior: return "anterior";
    case dorsal_margin: return "dorsal_margin";
    case posterior: return "posterior";
    default: return "flesh";
    }
}

void write_model(const std::filesystem::path& dir, const ClamModel& m)
{
    std::filesystem::create_directories(dir);
    {
        std::string csv = "id,material,x,y,z,radius,contact_radius,region,surface\n";
        csv.reserve(m.size() * 120);
        char line[256];
        for (std::size_t i = 0; i < m.size(); ++i) {
            std::snprintf(line, sizeof line, "%llu,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d\n",
                          static_cast<unsigned long long>(m.id[i]), m.material_names.at(m.material[i]).c_str(),
                          m.x[i].x(), m.x[i].y(), m.x[i].z(), m.radius[i], m.contact_radius[i], m.region[i],
                          static_cast<int>(m.surface[i]));
            csv += line;
        }
        io::write_file_atomic(dir / "particles.csv", csv);
    }
    YAML::Node y;
    y["format"] = format_tag;
    y["version"] = format_version;
    y["name"] = m.name;
    y["units"] = "SI (m, kg, s)";
    y["particles"] = "particles.csv";
    y["outer_surface"] = m.outer_surface_file;
    y["count"] = m.size();
    y["mass"] = m.mass;
    y["centre_of_mass"] = std::vector<double>{m.centre_of_mass.x(), m.centre_of_mass.y(), m.centre_of_mass.z()};
    y["frame"] = "x anterior->posterior, y valve to valve, z ventral->dorsal; origin at the centre of mass";
    y["regions"] = std::vector<std::string>{"anterior", "dorsal_margin", "posterior"};
    y["physics"] = YAML::Load(m.physics_yaml);
    YAML::Emitter em;
    em.SetDoublePrecision(17);
    em << y;
    io::write_file_atomic(dir / "model.yaml",
                          "# clamfoam clam model, written by `clamdem build`. Read by `clamdem drop` and demPimpleFoam.\n" +
                              std::string(em.c_str()) + "\n");
}

ClamModel read_model(const std::filesystem::path& dir_or_yaml)
{
    const std::filesystem::path file =
        std::filesystem::is_directory(dir_or_yaml) ? dir_or_yaml / "model.yaml" : dir_or_yaml;
    if (!std::filesystem::exists(file))
        throw InputError(file.string() + ": no clam model here (run `clamdem build` first)");
    const io::YamlNode top = io::YamlNode::load(file);
    top.keys({"format", "version", "name", "units", "particles", "outer_surface", "count", "mass", "centre_of_mass",
              "frame", "regions", "physics"});
    if (top.required("format").str() != format_tag) top.child("format").fail(std::string("expected '") + format_tag + "'");
    if (top.required("version").integer(1, 1000) != format_version)
        top.child("version").fail("version " + std::to_string(format_version) + " is the one this build reads");
    ClamModel m;
    m.directory = file.parent_path();
    m.name = top.required("name").str();
    m.mass = top.required("mass").num(0, 1e3, true);
    m.centre_of_mass = top.required("centre_of_mass").vec3();
    m.outer_surface_file = top.required("outer_surface").str();
    {
        YAML::Emitter em;
        em.SetDoublePrecision(17);
        em << top.required("physics").node();
        m.physics_yaml = std::string(em.c_str()) + "\n";
    }
    const std::filesystem::path pfile = m.directory / top.required("particles").str();
    // A file that cannot be read or parsed is bad input (exit 3), as the
    // YAML's errors are.
    try {
        const io::CsvRecords rows(pfile);
        rows.require({"id", "material", "x", "y", "z", "radius", "contact_radius", "region", "surface"});
        std::map<std::string, int> mat_index;
        for (std::size_t r = 0; r < rows.size(); ++r) {
            auto num = [&](const char* name) { return rows.number(r, name); };
            const std::string& mat = rows.text(r, "material");
            auto it = mat_index.find(mat);
            if (it == mat_index.end()) {
                it = mat_index.emplace(mat, static_cast<int>(m.material_names.size())).first;
                m.material_names.push_back(mat);
            }
            m.id.push_back(static_cast<Id>(num("id")));
            m.material.push_back(it->second);
            m.x.emplace_back(num("x"), num("y"), num("z"));
            m.radius.push_back(num("radius"));
            m.contact_radius.push_back(num("contact_radius"));
            m.region.push_back(static_cast<int>(num("region")));
            m.surface.push_back(num("surface") != 0 ? 1 : 0);
            if (!(m.radius.back() > 0) || m.contact_radius.back() < m.radius.back())
                throw InputError(rows.where(r) + ": radius must be > 0 and contact_radius >= radius");
        }
    } catch (const io::IoError& e) {
        throw InputError(e.what());
    }
    const auto count = static_cast<std::size_t>(top.required("count").integer(0, 1L << 40));
    if (count != m.size())
        throw InputError(file.string() + ": count is " + std::to_string(count) + " but " + pfile.string() + " has " +
                         std::to_string(m.size()) + " particles");
    return m;
}

}  // namespace dem::clam
