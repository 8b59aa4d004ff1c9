#pragma once
// Sub-commands of clamdem; each lives in its own file in this folder.
#include "dem/core/types.hpp"

#include <cerrno>
#include <cstdlib>
#include <string>

namespace clamdem {
int cmd_run(int argc, char** argv);    // run.cpp:   clamdem run case.yaml
int cmd_bench(int argc, char** argv);  // bench.cpp: clamdem bench [options]
int cmd_build(int argc, char** argv);  // build.cpp: clamdem build clam.yaml
int cmd_drop(int argc, char** argv);   // drop.cpp:  clamdem drop drop.yaml
int cmd_drop_batch(int argc, char** argv);  // drop_batch.cpp: clamdem drop-batch batch.yaml
int cmd_calibrate(int argc, char** argv);  // calibrate.cpp: clamdem calibrate study.yaml
int cmd_compare(int argc, char** argv);    // compare.cpp: clamdem compare model.yaml data.yaml
int cmd_diagnose(int argc, char** argv);   // diagnose.cpp: clamdem diagnose model.yaml data.yaml
int cmd_synth(int argc, char** argv);      // synth.cpp: clamdem synth synth.yaml (hidden-effect data)

/// The value of an option "--name N" that must be a whole number >= 1 (e.g.
/// --parallel); anything else throws dem::InputError naming the command, the
/// option and the value.
inline int positive_int_option(const char* command, const char* option, const char* value)
{
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(value, &end, 10);
    if (end == value || *end || errno || n < 1 || n > 1000000)
        throw dem::InputError(std::string("clamdem ") + command + ": " + option + " needs a whole number in [1, 1e6], got '"
                              + value + "'");
    return static_cast<int>(n);
}
}  // namespace clamdem
