#pragma once
/// \file yaml_node.hpp
/// Strict reading of YAML input files: a node with its key path, so every
/// error reads "file:line: key.path: what is wrong (accepted range)".
///
/// Unknown keys are errors that list the valid ones; optional numerical
/// settings that are absent are written back into the document with their
/// default, so emitting the root gives the resolved input.
#include "dem/core/types.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace dem::io {

/// YAML forbids a key twice in one mapping, but yaml-cpp keeps both and
/// reads the first: an InputError "file:line: path: key 'k' is given twice"
/// for the first such key anywhere below `node`. YamlNode::load and parse
/// call it; so does io::load_case.
void check_unique_keys(const YAML::Node& node, const std::string& file, const std::string& path = "");

class YamlNode {
public:
    /// `key_line`: the 0-based line of the key that names this node in its
    /// parent, or -1 (then the node's own line is used).
    YamlNode(std::string file, YAML::Node node, std::string path = "", int key_line = -1)
        : file_(std::move(file)), node_(std::move(node)), path_(std::move(path)), key_line_(key_line) {}

    /// Loads a file; syntax errors name the file and line.
    static YamlNode load(const std::filesystem::path& file);
    /// Parses text (for generated input); `name` is used in messages.
    static YamlNode parse(const std::string& text, const std::string& name);

    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }
    YAML::Node& node() const { return node_; }
    /// "file:line: key.path". The line is that of the node's value, except
    /// for a mapping or a list given under a key: that key's line (yaml-cpp
    /// puts a block mapping at its first key, so an error about the section
    /// `physics:` would otherwise name the line of the key below it).
    std::string where() const;
    [[noreturn]] void fail(const std::string& msg) const;

    bool has(const std::string& key) const;
    YamlNode child(const std::string& key) const;
    YamlNode item(std::size_t i) const;
    /// The child `key`, created as an empty map when absent (recorded).
    YamlNode section(const std::string& key) const;
    YamlNode required(const std::string& key) const;
    /// Fails on any key not in `valid`, listing the valid keys.
    void keys(std::initializer_list<const char*> valid) const;
    std::size_t size() const { return node_.size(); }
    bool is_map() const { return node_.IsMap(); }
    bool is_sequence() const { return node_.IsSequence(); }

    double num(double lo = -std::numeric_limits<double>::infinity(),
               double hi = std::numeric_limits<double>::infinity(), bool lo_open = false) const;
    long integer(long lo, long hi) const;
    /// A scalar as text (a list or a map is an error).
    std::string str() const;
    /// A list of scalars as text.
    std::vector<std::string> strings() const;
    /// One of `valid`, or an error listing them.
    std::string choice(std::initializer_list<const char*> valid) const;
    bool boolean() const;
    Vec3 vec3() const;

    /// Optional settings: read, or record and return the default.
    double get(const std::string& key, double def, double lo, double hi, bool lo_open = false) const;
    long get_int(const std::string& key, long def, long lo, long hi) const;
    bool get_bool(const std::string& key, bool def) const;
    std::string get_choice(const std::string& key, const std::string& def, std::initializer_list<const char*> valid) const;
    std::string get_str(const std::string& key, const std::string& def) const;
    Vec3 get_vec3(const std::string& key, const Vec3& def) const;

    /// The whole document as YAML text (with recorded defaults).
    std::string emit() const;

private:
    std::string file_;
    mutable YAML::Node node_;  // handles share the document
    std::string path_;
    int key_line_ = -1;
};

}  // namespace dem::io
