#pragma once
// Shared helpers for the study tests: a scratch folder and the reference tables.

#include "../files.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace dem::study::test {
using dem::test::slurp;
using dem::test::spit;
using dem::test::TempDir;

/// The paper's tables (copies of shared/reference in tutorials/clamdem/calibration/tables).
inline std::filesystem::path reference(std::string_view name) { return std::filesystem::path(CLAMDEM_REFERENCE_DIR) / std::string(name); }

}  // namespace dem::study::test
