#include "dem/io/json.hpp"

#include "dem/io/atomic_file.hpp"
#include "dem/io/errors.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

namespace dem::io {

namespace {

const char* type_name(Json::Type t) {
    switch (t) {
    case Json::Type::null: return "null";
    case Json::Type::boolean: return "bool";
    case Json::Type::number: return "number";
    case Json::Type::integer: return "integer";
    case Json::Type::string: return "string";
    case Json::Type::array: return "array";
    case Json::Type::object: return "object";
    }
    return "?";
}

// ---- dump -------------------------------------------------------------------

// A key path is only rendered when a non-finite number is found, so the
// walk keeps cheap pointers rather than strings.
struct PathStep {
    const std::string* key;
    std::size_t index;
};

bool is_identifier(const std::string& k) {
    if (k.empty()) return false;
    for (std::size_t i = 0; i < k.size(); ++i) {
        const char c = k[i];
        const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
        const bool digit = c >= '0' && c <= '9';
        if (!alpha && !(digit && i > 0)) return false;
    }
    return true;
}

void escape_into(std::string& out, std::string_view s) {
    static const char hex[] = "0123456789abcdef";
    out += '"';
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (c < 0x20) {
                out += "\\u00";
                out += hex[c >> 4];
                out += hex[c & 0xf];
            } else {
                out += ch; // UTF-8 passes through unchanged
            }
        }
    }
    out += '"';
}

std::string render_path(const std::vector<PathStep>& path) {
    std::string s = "$";
    for (const PathStep& st : path) {
        if (st.key == nullptr) {
            s += '[' + std::to_string(st.index) + ']';
        } else if (is_identifier(*st.key)) {
            s += '.' + *st.key;
        } else {
            s += '[';
            escape_into(s, *st.key);
            s += ']';
        }
    }
    return s;
}

void format_double(std::string& out, double d) {
    char buf[40];
    // The shortest text that reads back as the same double (0.1, not
    // 0.10000000000000001).
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    std::string_view s(buf, static_cast<std::size_t>(r.ptr - buf));
    out += s;
    // Keep the value a double when read back ("1" would become an integer).
    if (s.find_first_of(".e") == std::string_view::npos) out += ".0";
}

class Dumper {
public:
    explicit Dumper(int indent) : indent_(indent > 0 ? indent : 0) {}

    void value(const Json& j, int depth) {
        switch (j.type()) {
        case Json::Type::null: out += "null"; break;
        case Json::Type::boolean: out += j.as_bool() ? "true" : "false"; break;
        case Json::Type::integer: out += std::to_string(j.as_int()); break;
        case Json::Type::number: {
            const double d = j.as_double();
            if (!std::isfinite(d)) {
                throw IoError("json: cannot write non-finite number (" +
                              std::string(std::isnan(d) ? "NaN" : "Inf") + ") at " +
                              render_path(path_));
            }
            format_double(out, d);
            break;
        }
        case Json::Type::string: escape_into(out, j.as_string()); break;
        case Json::Type::array: {
            const auto& a = j.as_array();
            if (a.empty()) {
                out += "[]";
                break;
            }
            out += '[';
            for (std::size_t i = 0; i < a.size(); ++i) {
                if (i > 0) out += ',';
                newline(depth + 1);
                path_.push_back({nullptr, i});
                value(a[i], depth + 1);
                path_.pop_back();
            }
            newline(depth);
            out += ']';
            break;
        }
        case Json::Type::object: {
            const auto& o = j.as_object();
            if (o.empty()) {
                out += "{}";
                break;
            }
            out += '{';
            for (std::size_t i = 0; i < o.size(); ++i) {
                if (i > 0) out += ',';
                newline(depth + 1);
                escape_into(out, o[i].first);
                out += indent_ > 0 ? ": " : ":";
                path_.push_back({&o[i].first, 0});
                value(o[i].second, depth + 1);
                path_.pop_back();
            }
            newline(depth);
            out += '}';
            break;
        }
        }
    }

    std::string out;

private:
    void newline(int depth) {
        if (indent_ == 0) return;
        out += '\n';
        out.append(static_cast<std::size_t>(depth) * static_cast<std::size_t>(indent_), ' ');
    }
    int indent_;
    std::vector<PathStep> path_;
};

// ---- parse ------------------------------------------------------------------

class Parser {
public:
    Parser(std::string_view text, std::string_view source) : s_(text), source_(source) {}

    Json document() {
        skip_ws();
        Json j = value(0);
        skip_ws();
        if (pos_ != s_.size()) error("unexpected text after the JSON value");
        return j;
    }

private:
    static constexpr int max_depth = 512; // deeper input is hostile, not data

    [[noreturn]] void error(const std::string& msg) const { error_at(pos_, msg); }
    [[noreturn]] void error_at(std::size_t at, const std::string& msg) const {
        std::size_t line = 1, col = 1;
        for (std::size_t i = 0; i < at && i < s_.size(); ++i) {
            if (s_[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        throw IoError(std::string(source_) + ":" + std::to_string(line) + ":" +
                      std::to_string(col) + ": " + msg);
    }

    bool eof() const { return pos_ >= s_.size(); }
    char peek() const { return eof() ? '\0' : s_[pos_]; }

    void skip_ws() {
        while (!eof() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
            ++pos_;
    }

    void expect_word(std::string_view w) {
        if (s_.substr(pos_, w.size()) != w) error("invalid literal (expected '" + std::string(w) + "')");
        pos_ += w.size();
    }

    Json value(int depth) {
        if (depth > max_depth) error("nesting deeper than " + std::to_string(max_depth));
        if (eof()) error("unexpected end of input, expected a value");
        const char c = peek();
        switch (c) {
        case '{': return object(depth);
        case '[': return array(depth);
        case '"': return Json(string());
        case 't': expect_word("true"); return Json(true);
        case 'f': expect_word("false"); return Json(false);
        case 'n': expect_word("null"); return Json(nullptr);
        default:
            if (c == '-' || (c >= '0' && c <= '9')) return number();
            error(std::string("unexpected character '") + c + "', expected a value");
        }
    }

    Json object(int depth) {
        ++pos_; // '{'
        Json::Object o;
        skip_ws();
        if (peek() == '}') {
            ++pos_;
            return Json(std::move(o));
        }
        for (;;) {
            skip_ws();
            if (peek() != '"') error("expected a string key in object");
            const std::size_t key_at = pos_;
            std::string key = string();
            for (const auto& kv : o) {
                if (kv.first == key) error_at(key_at, "duplicate key \"" + key + "\"");
            }
            skip_ws();
            if (peek() != ':') error("expected ':' after object key");
            ++pos_;
            skip_ws();
            Json v = value(depth + 1);
            o.emplace_back(std::move(key), std::move(v));
            skip_ws();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            if (peek() == '}') {
                ++pos_;
                return Json(std::move(o));
            }
            error(eof() ? "unexpected end of input in object" : "expected ',' or '}' in object");
        }
    }

    Json array(int depth) {
        ++pos_; // '['
        Json::Array a;
        skip_ws();
        if (peek() == ']') {
            ++pos_;
            return Json(std::move(a));
        }
        for (;;) {
            skip_ws();
            a.push_back(value(depth + 1));
            skip_ws();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            if (peek() == ']') {
                ++pos_;
                return Json(std::move(a));
            }
            error(eof() ? "unexpected end of input in array" : "expected ',' or ']' in array");
        }
    }

    unsigned hex4() {
        if (pos_ + 4 > s_.size()) error("truncated \\u escape");
        unsigned v = 0;
        for (int i = 0; i < 4; ++i) {
            const char c = s_[pos_++];
            v <<= 4;
            if (c >= '0' && c <= '9') v |= static_cast<unsigned>(c - '0');
            else if (c >= 'a' && c <= 'f') v |= static_cast<unsigned>(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F') v |= static_cast<unsigned>(c - 'A' + 10);
            else error_at(pos_ - 1, "invalid hex digit in \\u escape");
        }
        return v;
    }

    static void put_utf8(std::string& out, unsigned cp) {
        if (cp < 0x80) {
            out += static_cast<char>(cp);
        } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (cp >> 18));
            out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    std::string string() {
        const std::size_t start = pos_;
        ++pos_; // '"'
        std::string out;
        for (;;) {
            if (eof()) error_at(start, "unterminated string");
            const char c = s_[pos_];
            if (c == '"') {
                ++pos_;
                return out;
            }
            if (static_cast<unsigned char>(c) < 0x20) error("unescaped control character in string");
            if (c != '\\') {
                out += c;
                ++pos_;
                continue;
            }
            ++pos_;
            if (eof()) error_at(start, "unterminated string");
            const char e = s_[pos_++];
            switch (e) {
            case '"': out += '"'; break;
            case '\\': out += '\\'; break;
            case '/': out += '/'; break;
            case 'b': out += '\b'; break;
            case 'f': out += '\f'; break;
            case 'n': out += '\n'; break;
            case 'r': out += '\r'; break;
            case 't': out += '\t'; break;
            case 'u': {
                const std::size_t esc_at = pos_ - 2;
                unsigned cp = hex4();
                if (cp >= 0xD800 && cp <= 0xDBFF) {
                    if (s_.substr(pos_, 2) != "\\u") error_at(esc_at, "unpaired surrogate in \\u escape");
                    pos_ += 2;
                    const unsigned lo = hex4();
                    if (lo < 0xDC00 || lo > 0xDFFF) error_at(esc_at, "invalid surrogate pair in \\u escape");
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
                    error_at(esc_at, "unpaired surrogate in \\u escape");
                }
                put_utf8(out, cp);
                break;
            }
            default: error_at(pos_ - 2, std::string("invalid escape '\\") + e + "'");
            }
        }
    }

    Json number() {
        const std::size_t start = pos_;
        auto digits = [&] {
            const std::size_t d0 = pos_;
            while (!eof() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
            return pos_ - d0;
        };
        if (peek() == '-') ++pos_;
        if (peek() == '0') {
            ++pos_;
        } else if (digits() == 0) {
            error_at(start, "invalid number");
        }
        bool integral = true;
        if (peek() == '.') {
            ++pos_;
            integral = false;
            if (digits() == 0) error_at(start, "invalid number (digit expected after '.')");
        }
        bool negative_exponent = false;
        if (peek() == 'e' || peek() == 'E') {
            ++pos_;
            integral = false;
            if (peek() == '+' || peek() == '-') negative_exponent = s_[pos_++] == '-';
            if (digits() == 0) error_at(start, "invalid number (digit expected in exponent)");
        }
        const char* first = s_.data() + start;
        const char* last = s_.data() + pos_;
        if (integral) {
            std::int64_t i = 0;
            const auto r = std::from_chars(first, last, i);
            if (r.ec == std::errc() && r.ptr == last) return Json(i);
            // Too large for int64: keep it as a double, as other parsers do.
        }
        double d = 0.0;
        const auto r = std::from_chars(first, last, d);
        if (r.ec == std::errc::result_out_of_range) {
            if (!negative_exponent) error_at(start, "number out of double range");
            d = *first == '-' ? -0.0 : 0.0; // underflow below the smallest subnormal
        } else if (r.ec != std::errc() || r.ptr != last) {
            error_at(start, "invalid number");
        }
        return Json(d);
    }

    std::string_view s_;
    std::string_view source_;
    std::size_t pos_ = 0;
};

} // namespace

// ---- Json -------------------------------------------------------------------

void Json::throw_out_of_range() { throw IoError("json: unsigned integer exceeds int64 range"); }

void Json::type_error(const char* wanted) const {
    throw IoError(std::string("json: expected ") + wanted + ", value is " + type_name(type()));
}

bool Json::as_bool() const {
    if (!is_bool()) type_error("bool");
    return std::get<bool>(v_);
}

double Json::as_double() const {
    if (type() == Type::integer) return static_cast<double>(std::get<std::int64_t>(v_));
    if (type() != Type::number) type_error("number");
    return std::get<double>(v_);
}

std::int64_t Json::as_int() const {
    if (type() == Type::integer) return std::get<std::int64_t>(v_);
    if (type() != Type::number) type_error("integer");
    const double d = std::get<double>(v_);
    // 2^63 is exact in double; the range check must exclude it.
    if (!(d >= -9223372036854775808.0 && d < 9223372036854775808.0) || std::trunc(d) != d) {
        throw IoError("json: number is not representable as an integer");
    }
    return static_cast<std::int64_t>(d);
}

const std::string& Json::as_string() const {
    if (!is_string()) type_error("string");
    return std::get<std::string>(v_);
}

const Json::Array& Json::as_array() const {
    if (!is_array()) type_error("array");
    return std::get<Array>(v_);
}

Json::Array& Json::as_array() {
    if (!is_array()) type_error("array");
    return std::get<Array>(v_);
}

const Json::Object& Json::as_object() const {
    if (!is_object()) type_error("object");
    return std::get<Object>(v_);
}

Json::Object& Json::as_object() {
    if (!is_object()) type_error("object");
    return std::get<Object>(v_);
}

Json& Json::operator[](std::string_view key) {
    if (is_null()) v_ = Object{};
    Object& o = as_object();
    for (auto& kv : o) {
        if (kv.first == key) return kv.second;
    }
    o.emplace_back(std::string(key), Json());
    return o.back().second;
}

const Json* Json::find(std::string_view key) const {
    for (const auto& kv : as_object()) {
        if (kv.first == key) return &kv.second;
    }
    return nullptr;
}

const Json& Json::at(std::string_view key) const {
    const Json* j = find(key);
    if (j == nullptr) throw IoError("json: missing key \"" + std::string(key) + "\"");
    return *j;
}

const Json& Json::at(std::size_t i) const {
    const Array& a = as_array();
    if (i >= a.size()) {
        throw IoError("json: index " + std::to_string(i) + " out of range (size " +
                      std::to_string(a.size()) + ")");
    }
    return a[i];
}

Json& Json::push_back(Json v) {
    if (is_null()) v_ = Array{};
    Array& a = as_array();
    a.push_back(std::move(v));
    return a.back();
}

std::size_t Json::size() const {
    if (is_array()) return std::get<Array>(v_).size();
    if (is_object()) return std::get<Object>(v_).size();
    return 0;
}

std::string Json::dump(int indent) const {
    Dumper d(indent);
    d.value(*this, 0);
    return std::move(d.out);
}

Json parse_json(std::string_view text, std::string_view source_name) {
    return Parser(text, source_name).document();
}

Json read_json(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw IoError(p.string() + ": cannot open for reading");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw IoError(p.string() + ": read failed");
    return parse_json(text, p.string());
}

void write_json(const std::filesystem::path& p, const Json& j, int indent) {
    std::string text;
    try {
        text = j.dump(indent);
    } catch (const IoError& e) {
        throw IoError(p.string() + ": " + e.what());
    }
    text += '\n';
    write_file_atomic(p, text);
}

} // namespace dem::io
