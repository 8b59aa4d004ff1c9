// Strict YAML reading with file:line:key messages.
#include "dem/io/yaml_node.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace dem::io {

void check_unique_keys(const YAML::Node& node, const std::string& file, const std::string& path)
{
    if (node.IsMap()) {
        std::set<std::string> seen;
        for (const auto& kv : node) {
            const std::string k = kv.first.Scalar();
            const std::string p = path.empty() ? k : path + "." + k;
            if (!seen.insert(k).second) YamlNode(file, kv.first, p).fail("key '" + k + "' is given twice");
            check_unique_keys(kv.second, file, p);
        }
    } else if (node.IsSequence()) {
        for (std::size_t i = 0; i < node.size(); ++i) check_unique_keys(node[i], file, path + "[" + std::to_string(i) + "]");
    }
}

YamlNode YamlNode::load(const std::filesystem::path& file)
{
    YAML::Node root;
    try {
        root = YAML::LoadFile(file.string());
    } catch (const YAML::BadFile&) {
        throw InputError(file.string() + ": cannot open the file");
    } catch (const YAML::ParserException& e) {
        throw InputError(file.string() + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
    }
    check_unique_keys(root, file.string());
    return YamlNode(file.string(), root);
}

YamlNode YamlNode::parse(const std::string& text, const std::string& name)
{
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
    }
    check_unique_keys(root, name);
    return YamlNode(name, root);
}

std::string YamlNode::where() const
{
    const int line = key_line_ >= 0 ? key_line_ : node_.Mark().line;
    return file_ + (line >= 0 ? ":" + std::to_string(line + 1) : "") + ": " + (path_.empty() ? "(top)" : path_);
}

void YamlNode::fail(const std::string& msg) const { throw InputError(where() + ": " + msg); }

bool YamlNode::has(const std::string& key) const
{
    return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YamlNode YamlNode::child(const std::string& key) const
{
    YAML::Node value = node_[key];
    int key_line = -1;
    if (value.IsMap() || value.IsSequence())
        for (const auto& kv : node_)
            if (kv.first.IsScalar() && kv.first.Scalar() == key) {
                key_line = kv.first.Mark().line;
                break;
            }
    return YamlNode(file_, value, path_.empty() ? key : path_ + "." + key, key_line);
}

YamlNode YamlNode::item(std::size_t i) const
{
    return YamlNode(file_, node_[i], path_ + "[" + std::to_string(i) + "]");
}

YamlNode YamlNode::section(const std::string& key) const
{
    if (!has(key)) node_[key] = YAML::Node(YAML::NodeType::Map);
    return child(key);
}

YamlNode YamlNode::required(const std::string& key) const
{
    if (!has(key)) fail("missing required key '" + key + "'");
    return child(key);
}

void YamlNode::keys(std::initializer_list<const char*> valid) const
{
    if (!node_.IsMap()) fail("expected a mapping of keys");
    std::set<std::string> ok(valid.begin(), valid.end());
    for (const auto& kv : node_) {
        const std::string k = kv.first.as<std::string>();
        if (ok.count(k)) continue;
        std::string list;
        for (const auto* v : valid) list += (list.empty() ? "" : ", ") + std::string(v);
        YamlNode(file_, kv.first, path_.empty() ? k : path_ + "." + k)
            .fail("unknown key '" + k + "'; valid keys: " + list);
    }
}

double YamlNode::num(double lo, double hi, bool lo_open) const
{
    double v = 0;
    try {
        v = node_.as<double>();
    } catch (const YAML::Exception&) {
        fail("expected a number");
    }
    if (!std::isfinite(v) || v < lo || v > hi || (lo_open && v == lo)) {
        std::ostringstream r;
        r << "value " << v << " is outside the accepted range " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
        fail(r.str());
    }
    return v;
}

long YamlNode::integer(long lo, long hi) const
{
    const double v = num(static_cast<double>(lo), static_cast<double>(hi));
    if (v != std::floor(v)) fail("expected a whole number");
    return static_cast<long>(v);
}

std::string YamlNode::str() const
{
    if (!node_.IsScalar()) fail("expected a text value");
    try {
        return node_.as<std::string>();
    } catch (const YAML::Exception&) {
        fail("expected a string");
    }
}

std::vector<std::string> YamlNode::strings() const
{
    if (!node_.IsSequence()) fail("expected a list");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(item(i).str());
    return out;
}

std::string YamlNode::choice(std::initializer_list<const char*> valid) const
{
    const std::string v = str();
    std::string list;
    for (const auto* ok : valid) {
        if (v == ok) return v;
        list += (list.empty() ? "" : ", ") + std::string(ok);
    }
    fail("'" + v + "' is not accepted; valid: " + list);
}

bool YamlNode::boolean() const
{
    try {
        return node_.as<bool>();
    } catch (const YAML::Exception&) {
        fail("expected true or false");
    }
}

Vec3 YamlNode::vec3() const
{
    if (!node_.IsSequence() || node_.size() != 3) fail("expected a list of three numbers [x, y, z]");
    return Vec3(item(0).num(), item(1).num(), item(2).num());
}

double YamlNode::get(const std::string& key, double def, double lo, double hi, bool lo_open) const
{
    if (has(key)) return child(key).num(lo, hi, lo_open);
    node_[key] = def;
    return def;
}

long YamlNode::get_int(const std::string& key, long def, long lo, long hi) const
{
    if (has(key)) return child(key).integer(lo, hi);
    node_[key] = def;
    return def;
}

bool YamlNode::get_bool(const std::string& key, bool def) const
{
    if (has(key)) return child(key).boolean();
    node_[key] = def;
    return def;
}

std::string YamlNode::get_choice(const std::string& key, const std::string& def,
                                 std::initializer_list<const char*> valid) const
{
    if (has(key)) return child(key).choice(valid);
    node_[key] = def;
    return def;
}

std::string YamlNode::get_str(const std::string& key, const std::string& def) const
{
    if (has(key)) return child(key).str();
    node_[key] = def;
    return def;
}

Vec3 YamlNode::get_vec3(const std::string& key, const Vec3& def) const
{
    if (has(key)) return child(key).vec3();
    node_[key] = std::vector<double>{def.x(), def.y(), def.z()};
    return def;
}

std::string YamlNode::emit() const
{
    YAML::Emitter em;
    em << node_;
    return std::string(em.c_str()) + "\n";
}

}  // namespace dem::io
