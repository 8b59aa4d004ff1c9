#include "dem/io/csv.hpp"

#include "dem/io/atomic_file.hpp"
#include "dem/io/errors.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace dem::io {

namespace fs = std::filesystem;

namespace {

std::string join(const std::vector<std::string>& cols) {
    std::string s;
    for (std::size_t i = 0; i < cols.size(); ++i) {
        if (i > 0) s += ',';
        s += cols[i];
    }
    return s;
}

void write_all(int fd, const std::string& data, const fs::path& p) {
    const char* s = data.data();
    std::size_t n = data.size();
    while (n > 0) {
        const ssize_t w = ::write(fd, s, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            throw IoError(p.string() + ": write failed: " + std::strerror(errno));
        }
        s += w;
        n -= static_cast<std::size_t>(w);
    }
}

// Prepares an existing file for continuation: checks its header and cuts a
// torn last row (a crash mid-write) so the next row starts on its own line.
// Returns false if the file is empty, so the caller writes the header.
bool prepare_continuation(const fs::path& p, const std::string& header) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw IoError(p.string() + ": cannot open to continue it");
    std::string first;
    const bool had_newline = static_cast<bool>(std::getline(in, first)) && !in.eof();
    if (first.empty() && !had_newline) return false;
    if (!first.empty() && first.back() == '\r') first.pop_back();
    if (first != header) {
        throw IoError(p.string() + ":1: existing header '" + first + "' differs from '" + header +
                      "'; refusing to append rows with another column layout");
    }
    in.clear();
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::streamoff>(in.tellg());
    // Scan backwards for the last newline; rows are short, so this is quick.
    std::streamoff keep = 0;
    char c = 0;
    for (std::streamoff pos = size - 1; pos >= 0; --pos) {
        in.seekg(pos);
        in.get(c);
        if (c == '\n') {
            keep = pos + 1;
            break;
        }
    }
    in.close();
    if (keep == 0) {
        // Only the header, without its newline.
        std::ofstream out(p, std::ios::binary | std::ios::app);
        out << '\n';
        if (!out) throw IoError(p.string() + ": cannot append");
    } else if (keep < size) {
        std::error_code ec;
        fs::resize_file(p, static_cast<std::uintmax_t>(keep), ec);
        if (ec) throw IoError(p.string() + ": cannot cut torn last row: " + ec.message());
    }
    return true;
}

void append_number(std::string& out, double v) {
    if (std::isnan(v)) {
        out += "nan"; // to_chars may give "-nan", which some readers reject
        return;
    }
    char buf[40];
    // The shortest text that reads back as the same double.
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
    while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
    return std::string(s.substr(b, e - b));
}

std::string where(const fs::path& p, std::size_t line) {
    return p.string() + ":" + std::to_string(line) + ": ";
}

std::vector<std::string> split_line(std::string_view line, const fs::path& p, std::size_t lineno) {
    std::vector<std::string> fields;
    std::size_t i = 0;
    for (;;) {
        std::size_t j = i;
        while (j < line.size() && (line[j] == ' ' || line[j] == '\t')) ++j;
        if (j < line.size() && line[j] == '"') {
            std::string f;
            ++j;
            for (;;) {
                if (j >= line.size()) throw IoError(where(p, lineno) + "unterminated quoted field");
                if (line[j] == '"') {
                    if (j + 1 < line.size() && line[j + 1] == '"') {
                        f += '"';
                        j += 2;
                        continue;
                    }
                    ++j;
                    break;
                }
                f += line[j++];
            }
            while (j < line.size() && (line[j] == ' ' || line[j] == '\t')) ++j;
            if (j < line.size() && line[j] != ',') {
                throw IoError(where(p, lineno) + "unexpected text after a closing quote");
            }
            fields.push_back(std::move(f));
            if (j >= line.size()) return fields;
            i = j + 1;
        } else {
            const std::size_t comma = line.find(',', i);
            const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
            fields.push_back(trim(line.substr(i, end - i)));
            if (comma == std::string_view::npos) return fields;
            i = comma + 1;
        }
    }
}

} // namespace

CsvSeries::CsvSeries(fs::path path, std::vector<std::string> columns, bool append,
                     std::size_t buffer_bytes)
    : path_(std::move(path)), columns_(std::move(columns)), buffer_bytes_(buffer_bytes) {
    if (columns_.empty()) throw IoError(path_.string() + ": CSV series needs at least one column");
    for (std::size_t i = 0; i < columns_.size(); ++i) {
        const std::string& c = columns_[i];
        if (c.empty() || c.find_first_of(",\"#\r\n") != std::string::npos) {
            throw IoError(path_.string() + ": invalid CSV column name '" + c +
                          "' (empty or containing , \" # or a line break)");
        }
        for (std::size_t k = 0; k < i; ++k) {
            if (columns_[k] == c) throw IoError(path_.string() + ": duplicate CSV column '" + c + "'");
        }
    }
    const std::string header = join(columns_);
    if (const fs::path parent = path_.parent_path(); !parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec) throw IoError(path_.string() + ": cannot create folder: " + ec.message());
    }
    std::error_code ec;
    continued_ = append && fs::exists(path_, ec) && prepare_continuation(path_, header);
    const int flags = O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (continued_ ? 0 : O_TRUNC);
    fd_ = ::open(path_.c_str(), flags, 0644);
    if (fd_ < 0) throw IoError(path_.string() + ": cannot open: " + std::strerror(errno));
    if (!continued_) {
        // Written at once, so even a run that dies before its first flush
        // leaves a file that the restart logic recognises.
        try {
            write_all(fd_, header + "\n", path_);
        } catch (...) {
            ::close(fd_);
            throw;
        }
    }
    buffer_.reserve(buffer_bytes_ + 256);
}

CsvSeries::CsvSeries(CsvSeries&& other) noexcept
    : path_(std::move(other.path_)), columns_(std::move(other.columns_)),
      buffer_(std::move(other.buffer_)), buffer_bytes_(other.buffer_bytes_), fd_(other.fd_),
      continued_(other.continued_) {
    other.fd_ = -1;
    other.buffer_.clear();
}

CsvSeries::~CsvSeries() {
    if (fd_ < 0) return;
    try {
        flush();
    } catch (...) {
        // Destructors must not throw; flush() explicitly to see the error.
    }
    ::close(fd_);
}

void CsvSeries::append_row(const double* values, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0) buffer_ += ',';
        append_number(buffer_, values[i]);
    }
    buffer_ += '\n';
    if (buffer_.size() >= buffer_bytes_) flush();
}

void CsvSeries::row(const double* values) { append_row(values, columns_.size()); }

void CsvSeries::row(std::initializer_list<double> values) {
    if (values.size() != columns_.size()) {
        throw IoError(path_.string() + ": row has " + std::to_string(values.size()) +
                      " values, the series has " + std::to_string(columns_.size()) + " columns");
    }
    append_row(values.begin(), values.size());
}

void CsvSeries::row(const std::vector<double>& values) {
    if (values.size() != columns_.size()) {
        throw IoError(path_.string() + ": row has " + std::to_string(values.size()) +
                      " values, the series has " + std::to_string(columns_.size()) + " columns");
    }
    append_row(values.data(), values.size());
}

void CsvSeries::flush() {
    if (buffer_.empty() || fd_ < 0) return;
    write_all(fd_, buffer_, path_);
    buffer_.clear();
}


namespace {

// The rows of a CSV file with the line number of each (comments and blank
// lines skipped); the first row is the header.
std::vector<std::vector<std::string>> read_rows(const fs::path& path, std::vector<std::size_t>& lines) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path.string() + ": cannot open for reading");
    std::vector<std::vector<std::string>> rows;
    lines.clear();
    std::string line;
    std::size_t lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;
        std::vector<std::string> fields = split_line(line, path, lineno);
        if (!rows.empty() && fields.size() != rows.front().size()) {
            throw IoError(where(path, lineno) + "row has " + std::to_string(fields.size()) +
                          " fields, the header has " + std::to_string(rows.front().size()));
        }
        rows.push_back(std::move(fields));
        lines.push_back(lineno);
    }
    if (in.bad()) throw IoError(path.string() + ": read failed");
    return rows;
}

// A whole field as a double (a leading '+', nan and inf accepted).
bool parse_number(std::string_view f, double& v) {
    if (!f.empty() && f.front() == '+') f.remove_prefix(1);
    const auto res = std::from_chars(f.data(), f.data() + f.size(), v);
    return !f.empty() && res.ec == std::errc() && res.ptr == f.data() + f.size();
}

} // namespace

std::vector<std::vector<std::string>> read_csv(const fs::path& path, std::vector<std::size_t>* lines) {
    std::vector<std::size_t> own;
    return read_rows(path, lines ? *lines : own);
}

std::size_t CsvTable::column_index(std::string_view name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == name) return i;
    }
    std::string valid;
    for (const auto& h : header) valid += (valid.empty() ? "" : ", ") + h;
    throw IoError("csv: no column '" + std::string(name) + "'; columns are: " + valid);
}

std::vector<double> CsvTable::column(std::string_view name) const {
    const std::size_t k = column_index(name);
    std::vector<double> v;
    v.reserve(rows.size());
    for (const auto& r : rows) v.push_back(r[k]);
    return v;
}

CsvTable read_csv_numeric(const fs::path& path) {
    std::vector<std::size_t> lines;
    std::vector<std::vector<std::string>> rows = read_rows(path, lines);
    if (rows.empty()) throw IoError(path.string() + ": no header line");
    CsvTable t;
    t.header = std::move(rows.front());
    for (std::size_t r = 1; r < rows.size(); ++r) {
        std::vector<double> v(rows[r].size());
        for (std::size_t k = 0; k < v.size(); ++k) {
            if (!parse_number(rows[r][k], v[k])) {
                throw IoError(where(path, lines[r]) + "column '" + t.header[k] + "': '" + rows[r][k] +
                              "' is not a number");
            }
        }
        t.rows.push_back(std::move(v));
        t.line.push_back(lines[r]);
    }
    return t;
}

CsvRecords::CsvRecords(const fs::path& path) : path_(path) {
    rows_ = read_rows(path, lines_);
    if (rows_.empty()) throw IoError(path.string() + ": no header line");
    header_ = std::move(rows_.front());
    header_line_ = lines_.front();
    rows_.erase(rows_.begin());
    lines_.erase(lines_.begin());
}

std::string CsvRecords::header_where() const { return path_.string() + ":" + std::to_string(header_line_); }

bool CsvRecords::has(std::string_view column) const {
    for (const auto& h : header_) {
        if (h == column) return true;
    }
    return false;
}

std::size_t CsvRecords::index(std::string_view column) const {
    for (std::size_t i = 0; i < header_.size(); ++i) {
        if (header_[i] == column) return i;
    }
    std::string valid;
    for (const auto& h : header_) valid += (valid.empty() ? "" : ", ") + h;
    throw IoError(path_.string() + ": no column '" + std::string(column) + "'; columns are: " + valid);
}

void CsvRecords::require(std::initializer_list<std::string_view> columns) const {
    for (std::string_view c : columns) index(c);
}

const std::string& CsvRecords::text(std::size_t row, std::string_view column) const {
    return rows_.at(row)[index(column)];
}

double CsvRecords::number(std::size_t row, std::string_view column) const {
    const std::string& f = text(row, column);
    double v = 0;
    if (!parse_number(f, v)) {
        throw IoError(where(row) + ": column '" + std::string(column) + "': '" + f + "' is not a number");
    }
    return v;
}

std::string CsvRecords::where(std::size_t row) const {
    return path_.string() + ":" + std::to_string(lines_.at(row));
}

void CsvSeries::drop_after(double time) {
    flush();
    std::string kept;
    {
        std::ifstream in(path_, std::ios::binary);
        if (!in) throw IoError(path_.string() + ": cannot open to cut it");
        std::string line;
        bool header = true;
        while (std::getline(in, line)) {
            // The first field is the time; 17 digits read back to the same double.
            const std::string first = line.substr(0, line.find(','));
            double t = 0;
            if (header || (parse_number(first, t) && t <= time)) kept += line + "\n";
            header = false;
        }
    }
    write_file_atomic(path_, kept);
    // The descriptor still names the old file: open the new one.
    ::close(fd_);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0) throw IoError(path_.string() + ": cannot open: " + std::strerror(errno));
}

} // namespace dem::io
