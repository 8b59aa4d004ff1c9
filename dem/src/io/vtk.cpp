#include "dem/io/vtk.hpp"

#include "dem/io/atomic_file.hpp"
#include "dem/io/errors.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string_view>
#include <type_traits>

namespace dem::io {

namespace fs = std::filesystem;

VtkArray VtkArray::float64(std::string name, int components, std::vector<double> values) {
    VtkArray a;
    a.name = std::move(name);
    a.components = components;
    a.f64 = std::move(values);
    return a;
}

VtkArray VtkArray::int32(std::string name, int components, std::vector<std::int32_t> values) {
    VtkArray a;
    a.name = std::move(name);
    a.components = components;
    a.i32 = std::move(values);
    return a;
}

VtkArray VtkArray::int64(std::string name, int components, std::vector<std::int64_t> values) {
    VtkArray a;
    a.name = std::move(name);
    a.components = components;
    a.i64 = std::move(values);
    return a;
}

VtkArray VtkArray::uint8(std::string name, int components, std::vector<std::uint8_t> values) {
    VtkArray a;
    a.name = std::move(name);
    a.components = components;
    a.u8 = std::move(values);
    return a;
}

VtkArray VtkArray::vectors(std::string name, const std::vector<Eigen::Vector3d>& values) {
    std::vector<double> flat;
    flat.reserve(3 * values.size());
    for (const auto& v : values) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
    return float64(std::move(name), 3, std::move(flat));
}

std::string base64_encode(const void* data, std::size_t bytes) {
    static const char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* p = static_cast<const unsigned char*>(data);
    std::string out;
    out.reserve((bytes + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 3 <= bytes; i += 3) {
        const unsigned v = (unsigned{p[i]} << 16) | (unsigned{p[i + 1]} << 8) | p[i + 2];
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += table[(v >> 6) & 63];
        out += table[v & 63];
    }
    if (const std::size_t rest = bytes - i; rest > 0) {
        const unsigned v = (unsigned{p[i]} << 16) | (rest == 2 ? unsigned{p[i + 1]} << 8 : 0u);
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += rest == 2 ? table[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

namespace {

std::string xml_escape(std::string_view s) {
    std::string out;
    for (const char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string xml_unescape(std::string_view s) {
    static const std::pair<std::string_view, char> ents[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        bool hit = false;
        if (s[i] == '&') {
            for (const auto& [e, c] : ents) {
                if (s.substr(i, e.size()) == e) {
                    out += c;
                    i += e.size();
                    hit = true;
                    break;
                }
            }
        }
        if (!hit) out += s[i++];
    }
    return out;
}

std::string format_double(double d) {
    char buf[40];
    // The shortest text that reads back as the same double (0.1, not
    // 0.10000000000000001).
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    return std::string(buf, static_cast<std::size_t>(r.ptr - buf));
}

// Byte by byte, so the file is little endian whatever the host is.
template <class T>
void append_le(std::string& raw, T v) {
    using U = std::conditional_t<sizeof(T) == 8, std::uint64_t,
                                 std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint8_t>>;
    static_assert(sizeof(U) == sizeof(T));
    U u;
    std::memcpy(&u, &v, sizeof u);
    for (std::size_t b = 0; b < sizeof(U); ++b) raw += static_cast<char>((u >> (8 * b)) & 0xFFu);
}

// One DataArray element; the payload is a UInt32 byte count followed by the
// values, base64-encoded as one stream (VTK's uncompressed inline layout).
template <class T>
void data_array(std::string& xml, const fs::path& path, const char* vtk_type, const std::string& name,
                int components, const T* values, std::size_t count, const std::string& extra,
                const std::string& indent) {
    const std::size_t bytes = count * sizeof(T);
    if (bytes > std::numeric_limits<std::uint32_t>::max()) {
        throw IoError(path.string() + ": array '" + name +
                      "' exceeds 4 GiB, the limit of VTK's UInt32 headers; split the output");
    }
    std::string raw;
    raw.reserve(4 + bytes);
    append_le(raw, static_cast<std::uint32_t>(bytes));
    for (std::size_t i = 0; i < count; ++i) append_le(raw, values[i]);
    xml += indent + "<DataArray type=\"" + vtk_type + "\"";
    if (!name.empty()) xml += " Name=\"" + xml_escape(name) + "\"";
    xml += " NumberOfComponents=\"" + std::to_string(components) + "\"" + extra + " format=\"binary\">\n";
    xml += indent + "  " + base64_encode(raw.data(), raw.size()) + "\n";
    xml += indent + "</DataArray>\n";
}

std::size_t value_count(const VtkArray& a, const fs::path& path) {
    int used = 0;
    std::size_t n = 0;
    for (const std::size_t s : {a.f64.size(), a.i32.size(), a.i64.size(), a.u8.size()}) {
        if (s > 0) {
            ++used;
            n = s;
        }
    }
    if (used > 1) {
        throw IoError(path.string() + ": array '" + a.name + "' fills more than one value vector");
    }
    return n;
}

// `pad` tuples of filler go first: the vertex cells that precede lines.
void write_array(std::string& xml, const fs::path& path, const VtkArray& a, std::size_t tuples,
                 std::size_t pad, const char* where) {
    if (a.name.empty()) throw IoError(path.string() + ": unnamed " + std::string(where) + " array");
    if (a.components < 1) {
        throw IoError(path.string() + ": array '" + a.name + "' has " + std::to_string(a.components) +
                      " components");
    }
    const auto comps = static_cast<std::size_t>(a.components);
    const std::size_t n = value_count(a, path);
    if (n != comps * tuples) {
        throw IoError(path.string() + ": " + where + " array '" + a.name + "' has " + std::to_string(n) +
                      " values, expected " + std::to_string(comps) + " x " + std::to_string(tuples) + " = " +
                      std::to_string(comps * tuples));
    }
    const std::string indent = "        ";
    auto emit = [&](const char* type, const auto& v, auto filler) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if (pad == 0) {
            data_array(xml, path, type, a.name, a.components, v.data(), v.size(), "", indent);
            return;
        }
        std::vector<T> all(pad * comps, static_cast<T>(filler));
        all.insert(all.end(), v.begin(), v.end());
        data_array(xml, path, type, a.name, a.components, all.data(), all.size(), "", indent);
    };
    if (!a.i32.empty()) emit("Int32", a.i32, 0);
    else if (!a.i64.empty()) emit("Int64", a.i64, 0);
    else if (!a.u8.empty()) emit("UInt8", a.u8, 0);
    else emit("Float64", a.f64, std::numeric_limits<double>::quiet_NaN());
}

void check_unique(const std::vector<VtkArray>& arrays, const fs::path& path, const char* where) {
    for (std::size_t i = 0; i < arrays.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (arrays[i].name == arrays[j].name) {
                throw IoError(path.string() + ": duplicate " + std::string(where) + " array '" +
                              arrays[i].name + "'");
            }
        }
    }
}

} // namespace

void write_vtp(const fs::path& path, const VtpData& d) {
    const std::size_t np = d.points.size();
    const std::size_t nverts = d.point_vertices ? np : 0;
    const std::size_t nlines = d.lines.size();
    const auto inp = static_cast<std::int64_t>(np);
    for (std::size_t l = 0; l < nlines; ++l) {
        for (const std::int64_t v : d.lines[l]) {
            if (v < 0 || v >= inp) {
                throw IoError(path.string() + ": line " + std::to_string(l) + " references point " +
                              std::to_string(v) + ", there are " + std::to_string(np));
            }
        }
    }
    if (!std::isfinite(d.time)) throw IoError(path.string() + ": non-finite time");
    const std::size_t cell_tuples = nlines > 0 ? nlines : nverts;
    const std::size_t cell_pad = nlines > 0 ? nverts : 0;
    if (cell_tuples == 0 && !d.cell_data.empty()) {
        throw IoError(path.string() + ": cell array '" + d.cell_data.front().name +
                      "' given, but there are no cells (no lines, point_vertices off)");
    }
    check_unique(d.point_data, path, "point");
    check_unique(d.cell_data, path, "cell");

    std::string xml;
    xml += "<?xml version=\"1.0\"?>\n";
    xml += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt32\">\n";
    xml += "  <PolyData>\n";
    // ParaView shows a lone snapshot's time from this array.
    xml += "    <FieldData>\n";
    data_array(xml, path, "Float64", "TimeValue", 1, &d.time, 1, " NumberOfTuples=\"1\"", "      ");
    // Text as VTK writes it in ascii: each string's character codes, then 0.
    for (const auto& [name, strings] : d.field_strings) {
        xml += "      <DataArray type=\"String\" Name=\"" + name + "\" NumberOfTuples=\"" +
               std::to_string(strings.size()) + "\" format=\"ascii\">\n        ";
        for (const std::string& str : strings) {
            for (const unsigned char ch : str) {
                if (ch == 0) throw IoError(path.string() + ": field '" + name + "': a text value holds a NUL");
                xml += std::to_string(static_cast<int>(ch)) + " ";
            }
            xml += "0 ";
        }
        xml += "\n      </DataArray>\n";
    }
    xml += "    </FieldData>\n";
    xml += "    <Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfVerts=\"" + std::to_string(nverts) +
           "\" NumberOfLines=\"" + std::to_string(nlines) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";

    xml += "      <PointData>\n";
    for (const auto& a : d.point_data) write_array(xml, path, a, np, 0, "point");
    xml += "      </PointData>\n";
    xml += "      <CellData>\n";
    for (const auto& a : d.cell_data) write_array(xml, path, a, cell_tuples, cell_pad, "cell");
    xml += "      </CellData>\n";

    std::vector<double> xyz;
    xyz.reserve(3 * np);
    for (const auto& p : d.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    xml += "      <Points>\n";
    data_array(xml, path, "Float64", "Points", 3, xyz.data(), xyz.size(), "", "        ");
    xml += "      </Points>\n";

    // PolyData offsets are end offsets of each cell, without a leading 0.
    std::vector<std::int64_t> conn, offs;
    if (nverts > 0) {
        conn.resize(nverts);
        offs.resize(nverts);
        for (std::size_t i = 0; i < nverts; ++i) {
            conn[i] = static_cast<std::int64_t>(i);
            offs[i] = static_cast<std::int64_t>(i + 1);
        }
    }
    xml += "      <Verts>\n";
    data_array(xml, path, "Int64", "connectivity", 1, conn.data(), conn.size(), "", "        ");
    data_array(xml, path, "Int64", "offsets", 1, offs.data(), offs.size(), "", "        ");
    xml += "      </Verts>\n";

    conn.clear();
    offs.clear();
    for (std::size_t l = 0; l < nlines; ++l) {
        conn.push_back(d.lines[l][0]);
        conn.push_back(d.lines[l][1]);
        offs.push_back(static_cast<std::int64_t>(2 * (l + 1)));
    }
    xml += "      <Lines>\n";
    data_array(xml, path, "Int64", "connectivity", 1, conn.data(), conn.size(), "", "        ");
    data_array(xml, path, "Int64", "offsets", 1, offs.data(), offs.size(), "", "        ");
    xml += "      </Lines>\n";

    xml += "    </Piece>\n";
    xml += "  </PolyData>\n";
    xml += "</VTKFile>\n";
    write_file_atomic(path, xml);
}

// ---- PvdSeries --------------------------------------------------------------

namespace {

// Attribute value from a tag written by PvdSeries (or a similar tool).
bool attribute(std::string_view tag, std::string_view name, std::string& value) {
    const std::string key = " " + std::string(name) + "=\"";
    std::size_t at = tag.find(key);
    if (at == std::string_view::npos) {
        const std::string key2 = "\t" + std::string(name) + "=\"";
        at = tag.find(key2);
        if (at == std::string_view::npos) return false;
    }
    const std::size_t b = at + key.size();
    const std::size_t e = tag.find('"', b);
    if (e == std::string_view::npos) return false;
    value = xml_unescape(tag.substr(b, e - b));
    return true;
}

std::size_t line_of(std::string_view text, std::size_t pos) {
    std::size_t line = 1;
    for (std::size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n';
    return line;
}

} // namespace

PvdSeries::PvdSeries(fs::path pvd_file, bool resume) : path_(std::move(pvd_file)) {
    std::error_code ec;
    if (!resume || !fs::exists(path_, ec)) return;
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw IoError(path_.string() + ": cannot open to resume it");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1)) {
        const std::size_t end = text.find('>', at);
        const std::size_t line = line_of(text, at);
        if (end == std::string::npos) {
            throw IoError(path_.string() + ":" + std::to_string(line) + ": unterminated DataSet tag");
        }
        const std::string_view tag(text.data() + at, end - at);
        std::string t, file;
        if (!attribute(tag, "timestep", t) || !attribute(tag, "file", file)) {
            throw IoError(path_.string() + ":" + std::to_string(line) +
                          ": DataSet without timestep or file attribute");
        }
        double time = 0.0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), time);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
            throw IoError(path_.string() + ":" + std::to_string(line) + ": bad timestep '" + t + "'");
        }
        entries_.push_back({time, file});
    }
}

void PvdSeries::add(double time, const fs::path& dataset_relative_to_pvd) {
    if (!std::isfinite(time)) throw IoError(path_.string() + ": non-finite time for a .pvd entry");
    entries_.push_back({time, dataset_relative_to_pvd.generic_string()});
    write();
}

void PvdSeries::drop_after(double time) {
    std::vector<Entry> kept;
    for (const auto& e : entries_) {
        if (e.time <= time + 1e-9 * std::abs(time)) kept.push_back(e);
    }
    entries_ = std::move(kept);
    write();
}

void PvdSeries::write() const {
    std::string xml;
    xml += "<?xml version=\"1.0\"?>\n";
    xml += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    xml += "  <Collection>\n";
    for (const auto& e : entries_) {
        xml += "    <DataSet timestep=\"" + format_double(e.time) + "\" group=\"\" part=\"0\" file=\"" +
               xml_escape(e.file) + "\"/>\n";
    }
    xml += "  </Collection>\n";
    xml += "</VTKFile>\n";
    write_file_atomic(path_, xml);
}

} // namespace dem::io
