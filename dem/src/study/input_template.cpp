#include "dem/study/input_template.hpp"

#include "dem/core/types.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <stdexcept>

namespace dem::study {

namespace {
std::vector<std::string> split_path(const std::string& p)
{
    std::vector<std::string> out;
    std::string cur;
    int depth = 0;
    for (char c : p) {
        if (c == '[') ++depth;
        if (c == ']') --depth;
        if (c == '.' && depth == 0) {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(cur);
    return out;
}

bool is_index(const std::string& s)
{
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

std::string keys_of(const YAML::Node& n)
{
    std::string s;
    if (n.IsMap())
        for (const auto& kv : n) s += (s.empty() ? "" : ", ") + kv.first.as<std::string>();
    else if (n.IsSequence())
        s = "a sequence of " + std::to_string(n.size()) + " items (use an index or name[field=value])";
    else
        s = "a scalar";
    return s;
}

std::string scalar_text(const YAML::Node& n)
{
    if (n.IsScalar()) return n.as<std::string>();
    if (n.IsSequence()) {
        std::string s;
        for (const auto& e : n) s += (s.empty() ? "" : ",") + scalar_text(e);
        return s;
    }
    return "";
}
}  // namespace

std::string substitute_yaml(const std::string& text, const std::string& base_name,
                            const std::vector<std::pair<std::string, double>>& values, bool create)
{
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw InputError(base_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    for (const auto& [path, value] : values) {
        const auto seg = split_path(path);
        YAML::Node n = root;
        std::string done;
        for (std::size_t i = 0; i < seg.size(); ++i) {
            const std::string& s = seg[i];
            const bool last = i + 1 == seg.size();
            const auto fail = [&](const std::string& why) -> void {
                throw InputError(base_name + ": key '" + path + "': " + why + " at '" + (done.empty() ? "(top)" : done) +
                                 "', which holds: " + keys_of(n));
            };
            YAML::Node next;
            const auto br = s.find('[');
            if (br != std::string::npos) {
                const std::string key = s.substr(0, br);
                const auto eq = s.find('=', br);
                if (s.back() != ']' || eq == std::string::npos) fail("segment '" + s + "' is not of the form name[field=value]");
                const std::string field = s.substr(br + 1, eq - br - 1), want = s.substr(eq + 1, s.size() - eq - 2);
                if (!n.IsMap() || !n[key]) fail("no key '" + key + "'");
                YAML::Node seq = n[key];
                if (!seq.IsSequence()) fail("'" + key + "' is not a sequence");
                bool found = false;
                std::string have;
                for (std::size_t e = 0; e < seq.size(); ++e) {
                    YAML::Node el = seq[e];
                    if (el.IsMap() && el[field]) {
                        const std::string v = scalar_text(el[field]);
                        have += (have.empty() ? "" : "; ") + v;
                        if (v == want) {
                            next = el;
                            found = true;
                            break;
                        }
                    }
                }
                if (!found) fail("no element of '" + key + "' has " + field + " = " + want + " (found: " + have + ")");
            } else if (is_index(s) && n.IsSequence()) {
                const std::size_t idx = std::stoul(s);
                if (idx >= n.size()) fail("index " + s + " is out of range");
                next = n[idx];
            } else {
                if (!n.IsMap()) fail("'" + s + "' cannot be looked up");
                if (!n[s]) {
                    if (last && create) {
                        char b[40];
                        std::snprintf(b, sizeof b, "%.17g", value);
                        n[s] = std::string(b);
                        break;
                    }
                    fail("no key '" + s + "'");
                }
                next = n[s];
            }
            done += (done.empty() ? "" : ".") + s;
            if (last) {
                if (!next.IsScalar() && !next.IsNull())
                    throw InputError(base_name + ": key '" + path + "' is not a scalar value (it holds: " + keys_of(next) + ")");
                char b[40];
                std::snprintf(b, sizeof b, "%.17g", value);
                next = std::string(b);
            } else {
                n.reset(next);
            }
        }
    }
    YAML::Emitter out;
    out << root;
    return std::string(out.c_str()) + "\n";
}

const io::Json& json_at_path(const io::Json& j, const std::string& path)
{
    const io::Json* n = &j;
    std::string done;
    for (const auto& s : split_path(path)) {
        const io::Json* next = nullptr;
        if (n->is_object())
            next = n->find(s);
        else if (n->is_array() && is_index(s) && std::stoul(s) < n->size())
            next = &n->at(static_cast<std::size_t>(std::stoul(s)));
        if (!next) {
            std::string have;
            if (n->is_object())
                for (const auto& kv : n->as_object()) have += (have.empty() ? "" : ", ") + kv.first;
            else if (n->is_array())
                have = "an array of " + std::to_string(n->size());
            else
                have = "a scalar";
            throw std::runtime_error("JSON path '" + path + "': no '" + s + "' at '" + (done.empty() ? "$" : done) +
                                     "' (it holds: " + have + ")");
        }
        done += (done.empty() ? "" : ".") + s;
        n = next;
    }
    return *n;
}

}  // namespace dem::study
