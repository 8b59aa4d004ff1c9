#pragma once
// Time-series CSV output (one row per sampled step) and a small reader for
// such files and for reference data.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace dem::io {

/// Appends rows of doubles to a CSV file whose header line names the columns
/// with their units (e.g. `time_s,kinetic_energy_J`). Rows are buffered and
/// written with one write() per flush, so a crash loses at most the buffer.
/// The file is opened once, in append mode.
///
/// Restart: with `append = true` and an existing file whose header matches,
/// rows continue after the existing ones (a torn last line left by a crash is
/// cut off first). A different header is an error, because mixing column
/// layouts in one file silently corrupts it. With `append = false` the file
/// is truncated and the header written anew.
class CsvSeries {
public:
    /// Default buffer size before an automatic flush.
    static constexpr std::size_t default_buffer_bytes = 1 << 16;

    /// Opens (creating parents) and writes the header unless continuing.
    /// Column names must be non-empty and free of ',', '"', '#' and line breaks.
    CsvSeries(std::filesystem::path path, std::vector<std::string> columns, bool append = false,
              std::size_t buffer_bytes = default_buffer_bytes);
    /// Flushes; errors at this point are swallowed (call flush() to see them).
    ~CsvSeries();
    CsvSeries(const CsvSeries&) = delete;
    CsvSeries& operator=(const CsvSeries&) = delete;
    CsvSeries(CsvSeries&& other) noexcept;
    CsvSeries& operator=(CsvSeries&&) = delete;

    /// Appends one row of columns().size() values, each as the shortest text
    /// that reads back as the same double (exact round trip).
    /// NaN and Inf are written as nan/inf/-inf, which numpy and pandas read.
    void row(const double* values);
    /// As above; throws IoError if the count differs from the column count.
    void row(std::initializer_list<double> values);
    void row(const std::vector<double>& values);

    /// Writes the buffer to the file (not fsync'ed: a crash of this process
    /// then loses nothing, only a crash of the machine might). Throws IoError.
    void flush();

    /// Keeps the header and the rows whose first column (the time) is <=
    /// `time`, rewriting the file atomically (temporary file, then rename):
    /// for a run restarted from a checkpoint at `time`, whose rows follow.
    /// Flushes first. Throws IoError.
    void drop_after(double time);

    const std::vector<std::string>& columns() const { return columns_; }
    const std::filesystem::path& path() const { return path_; }
    /// True if the constructor continued an existing file.
    bool continued() const { return continued_; }

private:
    void append_row(const double* values, std::size_t n);

    std::filesystem::path path_;
    std::vector<std::string> columns_;
    std::string buffer_;
    std::size_t buffer_bytes_;
    int fd_ = -1;
    bool continued_ = false;
};

/// Reads a CSV file into rows of fields; the first row is the header and
/// every later row must have as many fields (else IoError naming file and
/// line). Lines whose first non-blank character is '#', and blank lines, are
/// skipped. Unquoted fields are trimmed of spaces and tabs; double-quoted
/// fields may hold commas and "" for a quote, but not line breaks. With
/// `lines`, lines->at(k) is the file line (1-based) of row k.
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path,
                                               std::vector<std::size_t>* lines = nullptr);

/// A CSV file with a header and numeric rows.
struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    std::vector<std::size_t> line;  ///< the file line (1-based) of each row

    /// Index of a column; throws IoError listing the valid names if absent.
    std::size_t column_index(std::string_view name) const;
    /// All values of one column, in row order.
    std::vector<double> column(std::string_view name) const;
};

/// read_csv plus number parsing (accepting nan/inf); a field that is not a
/// number gives an IoError naming the file, line and column.
CsvTable read_csv_numeric(const std::filesystem::path& path);

/// A CSV file (read_csv's format) read by column name, with its fields kept
/// as text, for files that mix names and numbers (particle files). Every
/// error names the file, the line and the column.
class CsvRecords {
public:
    /// Reads the file; IoError if it cannot be read or has no header line.
    explicit CsvRecords(const std::filesystem::path& path);
    std::size_t size() const { return rows_.size(); }  ///< data rows
    bool has(std::string_view column) const;
    /// IoError naming the first of `columns` that the header lacks.
    void require(std::initializer_list<std::string_view> columns) const;
    const std::string& text(std::size_t row, std::string_view column) const;
    /// The field as a number (nan and inf accepted), else IoError.
    double number(std::size_t row, std::string_view column) const;
    /// "file:line" of a data row, for messages.
    std::string where(std::size_t row) const;
    /// The column names, and "file:line" of the header.
    const std::vector<std::string>& header() const { return header_; }
    std::string header_where() const;

private:
    std::size_t index(std::string_view column) const;
    std::filesystem::path path_;
    std::vector<std::string> header_;
    std::size_t header_line_ = 0;
    std::vector<std::vector<std::string>> rows_;
    std::vector<std::size_t> lines_;
};

} // namespace dem::io
