#include "dem/effects/effect.hpp"

#include "dem/core/types.hpp"

#include <sstream>

namespace dem::effects {

#define EFFECT(name) Effect make_##name();
#include "effects.def"
#undef EFFECT

const char* to_string(Kind k)
{
    switch (k) {
    case Kind::process: return "process";
    case Kind::specimen: return "specimen";
    case Kind::measurement: return "measurement";
    }
    return "?";
}

const std::vector<Effect>& registry()
{
    static const std::vector<Effect> all = {
#define EFFECT(name) make_##name(),
#include "effects.def"
#undef EFFECT
    };
    return all;
}

const Effect& find(const std::string& name, const std::string& where)
{
    for (const auto& e : registry())
        if (e.name == name) return e;
    std::ostringstream m;
    m << where << (where.empty() ? "" : ": ") << "unknown effect '" << name << "'; the effects are:";
    for (const auto& e : registry()) m << ' ' << e.name;
    throw InputError(m.str());
}

void check_strength(const Effect& e, double s, const std::string& where)
{
    if (!(s >= 0 && s <= e.max_strength)) {
        std::ostringstream m;
        m << where << ": strength " << s << " of effect " << e.name << " (" << e.strength_unit << ") is outside [0, "
          << e.max_strength << "]";
        throw InputError(m.str());
    }
}

YAML::Node drop_section(YAML::Node& drop, const std::string& dotted)
{
    // Node::reset rebinds; operator= would overwrite the node it refers to.
    YAML::Node n;
    n.reset(drop);
    std::size_t start = 0;
    while (start <= dotted.size()) {
        const std::size_t dot = dotted.find('.', start);
        const std::string key = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        if (!n[key] || !n[key].IsMap()) n[key] = YAML::Node(YAML::NodeType::Map);
        YAML::Node child = n[key];
        n.reset(child);
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    return n;
}

}  // namespace dem::effects
