#pragma once
// Shared helpers for the study tests: a scratch folder and the reference tables.

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include <unistd.h>

namespace dem::study::test {

/// A fresh folder under the system temp dir, removed with its contents.
class TempDir {
public:
    explicit TempDir(std::string_view tag)
    {
        static std::atomic<int> counter{0};
        path_ = std::filesystem::temp_directory_path() /
                ("clamdem_study_" + std::string(tag) + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::filesystem::path operator/(std::string_view name) const { return path_ / std::string(name); }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline std::string slurp(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void spit(const std::filesystem::path& p, std::string_view s)
{
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << s;
}

/// The paper's tables (copies of shared/reference in tutorials/clamdem/calibration/tables).
inline std::filesystem::path reference(std::string_view name) { return std::filesystem::path(CLAMDEM_REFERENCE_DIR) / std::string(name); }

}  // namespace dem::study::test
