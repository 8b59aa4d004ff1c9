#pragma once
// Crash-safe file replacement: readers (ParaView, a restart, a post-processing
// script) see either the old file or the complete new one, never a torn one.

#include <filesystem>
#include <memory>
#include <ostream>
#include <string_view>

namespace dem::io {

/// Path of the temporary sibling used while writing `p`: `p.tmp.<pid>`.
/// Same folder, so the final rename never crosses a file system.
std::filesystem::path atomic_temp_path(const std::filesystem::path& p);

/// Writes `content` to `p` atomically: write `p.tmp.<pid>`, fsync, rename over
/// `p`, fsync the folder. Creates missing parent folders. Throws IoError.
void write_file_atomic(const std::filesystem::path& p, std::string_view content);

/// An ostream whose target is replaced only by commit(), with the same
/// temp-then-rename protocol as write_file_atomic. Destroying it without
/// commit() removes the temporary file and leaves the target untouched, so an
/// exception while writing never leaves a half-written result behind.
/// Not for two writers of one target in one process: they share the temp name.
class AtomicOfstream : public std::ostream {
public:
    /// Opens `target`'s temporary sibling for writing (parents are created).
    /// Throws IoError if it cannot be created.
    explicit AtomicOfstream(std::filesystem::path target);
    ~AtomicOfstream() override;
    AtomicOfstream(const AtomicOfstream&) = delete;
    AtomicOfstream& operator=(const AtomicOfstream&) = delete;

    /// Flushes, fsyncs and renames over the target. Throws IoError if any
    /// write failed (the temporary is then removed) or if already committed.
    void commit();

    /// True once commit() succeeded.
    bool committed() const { return committed_; }
    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& temp_path() const { return temp_; }

private:
    class FdBuf;
    std::filesystem::path target_;
    std::filesystem::path temp_;
    std::unique_ptr<FdBuf> buf_;
    bool committed_ = false;
};

} // namespace dem::io
