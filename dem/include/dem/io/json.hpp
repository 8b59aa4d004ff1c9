#pragma once
// A small JSON value for results, resolved configurations and golden data.
// Objects keep insertion order so files diff cleanly between runs.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace dem::io {

/// A JSON value. Integers and doubles are kept apart so ids and counts
/// survive a round trip exactly and print without a decimal point.
class Json {
public:
    enum class Type { null, boolean, number, integer, string, array, object };
    using Array = std::vector<Json>;
    using Object = std::vector<std::pair<std::string, Json>>;

    Json() = default;
    Json(std::nullptr_t) {}
    Json(bool b) : v_(b) {}
    /// Any integral type except bool becomes an integer; unsigned values
    /// above INT64_MAX throw IoError rather than wrap.
    template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
    Json(T i) : v_(to_int64(i)) {}
    /// float and double become a number. NaN/Inf are accepted here and
    /// rejected by dump(), which can name the key path.
    template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
    Json(T d) : v_(static_cast<double>(d)) {}
    Json(const char* s) : v_(std::string(s)) {}
    Json(std::string s) : v_(std::move(s)) {}
    Json(std::string_view s) : v_(std::string(s)) {}
    Json(Array a) : v_(std::move(a)) {}
    Json(Object o) : v_(std::move(o)) {}

    /// An empty array / object (a default Json is null).
    static Json array() { return Json(Array{}); }
    static Json object() { return Json(Object{}); }

    Type type() const { return static_cast<Type>(v_.index()); }
    bool is_null() const { return type() == Type::null; }
    bool is_bool() const { return type() == Type::boolean; }
    /// True for both doubles and integers.
    bool is_integer() const { return type() == Type::integer; }
    bool is_string() const { return type() == Type::string; }
    bool is_array() const { return type() == Type::array; }
    bool is_object() const { return type() == Type::object; }

    /// Typed access; each throws IoError on a type mismatch.
    bool as_bool() const;
    double as_double() const; ///< integers convert
    std::int64_t as_int() const; ///< doubles convert only if integral and in range
    const std::string& as_string() const;
    const Array& as_array() const;
    Array& as_array();
    const Object& as_object() const;
    Object& as_object();

    /// Object member, inserted as null if missing; a null value becomes an
    /// object first. Lookup is linear: objects here are small.
    Json& operator[](std::string_view key);
    /// Object member; throws IoError naming the key if missing.
    const Json& at(std::string_view key) const;
    /// Array element; throws IoError if out of range.
    const Json& at(std::size_t i) const;
    /// Object member or nullptr.
    const Json* find(std::string_view key) const;
    bool contains(std::string_view key) const { return find(key) != nullptr; }
    /// Appends to an array; a null value becomes an array first.
    Json& push_back(Json v);
    /// Elements of an array or members of an object; 0 otherwise.
    std::size_t size() const;

    /// Serialises. indent > 0 pretty-prints with that many spaces per level;
    /// indent <= 0 gives one compact line. Doubles use the shortest text that
    /// reads back as the same double (0.1, 1e-07: an exact round trip) and always carry '.' or an exponent, so they read
    /// back as doubles. Throws IoError naming the key path (e.g.
    /// `$.run.energy[3]`) on NaN or Inf, which JSON cannot represent.
    std::string dump(int indent = 2) const;

    friend bool operator==(const Json& a, const Json& b) { return a.v_ == b.v_; }
    friend bool operator!=(const Json& a, const Json& b) { return !(a == b); }

private:
    template <class T>
    static std::int64_t to_int64(T i) {
        if constexpr (std::is_unsigned_v<T> && sizeof(T) >= sizeof(std::int64_t)) {
            if (i > static_cast<T>(INT64_MAX)) throw_out_of_range();
        }
        return static_cast<std::int64_t>(i);
    }
    [[noreturn]] static void throw_out_of_range();
    [[noreturn]] void type_error(const char* wanted) const;

    std::variant<std::nullptr_t, bool, double, std::int64_t, std::string, Array, Object> v_{nullptr};
};

/// Parses JSON text (RFC 8259, plus nothing else). `source_name` (usually a
/// file name) prefixes error messages as `source:line:column: ...`.
/// Integers that fit int64 become integers, other numbers doubles. Duplicate
/// keys are an error because silently keeping one hides typos.
Json parse_json(std::string_view text, std::string_view source_name);

/// Reads and parses a JSON file; errors name the file, line and column.
Json read_json(const std::filesystem::path& p);

/// Writes `j.dump(indent)` plus a newline atomically (see write_file_atomic).
void write_json(const std::filesystem::path& p, const Json& j, int indent = 2);

} // namespace dem::io
