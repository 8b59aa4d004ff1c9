#pragma once
// Shared helpers for the io tests: a scratch folder and raw file access
// (dem/tests/files.hpp).

#include "../files.hpp"

namespace dem::io::test {
using dem::test::entries_in;
using dem::test::slurp;
using dem::test::spit;
using dem::test::TempDir;
}  // namespace dem::io::test
