#pragma once
// ParaView output: VTK XML PolyData (.vtp) for particles and bonds, and a
// .pvd collection that strings the snapshots into a time series.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace dem::io {

/// One named data array. Exactly one of the value vectors is used (all empty
/// is allowed for zero tuples); its size must be components × tuple count.
struct VtkArray {
    std::string name;
    int components = 1;
    std::vector<double> f64;
    std::vector<std::int32_t> i32;
    std::vector<std::int64_t> i64;
    std::vector<std::uint8_t> u8;

    static VtkArray float64(std::string name, int components, std::vector<double> values);
    static VtkArray int32(std::string name, int components, std::vector<std::int32_t> values);
    static VtkArray int64(std::string name, int components, std::vector<std::int64_t> values);
    static VtkArray uint8(std::string name, int components, std::vector<std::uint8_t> values);
    /// A 3-component Float64 array (velocities, forces, ...).
    static VtkArray vectors(std::string name, const std::vector<Eigen::Vector3d>& values);
};

/// A PolyData snapshot: points (particle centres), optional one-vertex cells
/// per point so ParaView draws them without a filter, and optional 2-point
/// lines (bonds).
///
/// Cell data is per line when lines exist, else per vertex cell. VTK orders
/// a PolyData's cells as all Verts, then all Lines, so when both exist the
/// written cell arrays are padded in front with one tuple per vertex cell
/// (NaN for Float64, 0 for integers) that the caller need not supply.
struct VtpData {
    std::vector<Eigen::Vector3d> points;
    std::vector<std::array<std::int64_t, 2>> lines; ///< point indices
    bool point_vertices = true;
    std::vector<VtkArray> point_data; ///< one tuple per point
    std::vector<VtkArray> cell_data;  ///< one tuple per line (or per vertex cell, see above)
    double time = 0.0;                ///< written as FieldData "TimeValue" [s]
    /// Named lists of text, written as FieldData String arrays (ParaView's
    /// Information panel lists them), e.g. the material names that the
    /// integer `material` point array indexes.
    std::vector<std::pair<std::string, std::vector<std::string>>> field_strings;
};

/// Writes `data` as a .vtp file in inline base64 binary (UInt32 headers,
/// little endian) that ParaView and VTK read directly; atomic. Throws IoError
/// naming the array when its length is not components × count, on
/// out-of-range line indices, on duplicate names, and when an array exceeds
/// the 4 GiB a UInt32 header can describe.
void write_vtp(const std::filesystem::path& path, const VtpData& data);

/// A .pvd collection listing datasets with their times. Every add() rewrites
/// the whole file atomically, so ParaView can open it while the run goes on
/// and a crash leaves it consistent with the snapshots already written.
class PvdSeries {
public:
    struct Entry {
        double time;
        std::string file; ///< as written in the .pvd (relative to it)
    };

    /// Starts an empty series; with `resume` an existing file's entries are
    /// kept (a restarted run), else the file is overwritten at the first add().
    explicit PvdSeries(std::filesystem::path pvd_file, bool resume = false);

    /// Appends an entry and rewrites the file. The dataset path should be
    /// relative to the .pvd's folder so the results folder can be moved.
    void add(double time, const std::filesystem::path& dataset_relative_to_pvd);

    /// Drops entries later than `time` (a restart from an earlier state) and
    /// rewrites the file. An entry within 1e-9 |time| of it is kept: a time
    /// read back from an OpenFOAM time folder's name ("3.3075e-05") may be
    /// a few ulp from the one stored when the frame was written.
    void drop_after(double time);

    const std::vector<Entry>& entries() const { return entries_; }
    const std::filesystem::path& path() const { return path_; }

private:
    void write() const;
    std::filesystem::path path_;
    std::vector<Entry> entries_;
};

/// Standard base64 (RFC 4648, with padding), as VTK's binary format uses.
std::string base64_encode(const void* data, std::size_t bytes);

} // namespace dem::io
