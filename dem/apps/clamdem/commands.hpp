#pragma once
// Sub-commands of clamdem; each lives in its own file in this folder.
#include "dem/core/types.hpp"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

namespace clamdem {
/// Exit status of every command: 0 done; 1 a run failed (an error while
/// computing, or failed runs of a batch or study); 2 a bad command line
/// (unknown option, option without its value, value out of range: a
/// UsageError); 3 bad input in a file (dem::InputError: file, line, key;
/// the time-step guard's refusal too).
enum ExitStatus { exit_done = 0, exit_failed = 1, exit_usage = 2, exit_input = 3 };

/// A bad command line (main() exits with exit_usage).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

int cmd_run(int argc, char** argv);    // run.cpp:   clamdem run case.yaml
int cmd_bench(int argc, char** argv);  // bench.cpp: clamdem bench [options]
int cmd_build(int argc, char** argv);  // build.cpp: clamdem build clam.yaml
int cmd_drop(int argc, char** argv);   // drop.cpp:  clamdem drop drop.yaml
int cmd_drop_batch(int argc, char** argv);  // drop_batch.cpp: clamdem drop-batch batch.yaml
int cmd_calibrate(int argc, char** argv);  // calibrate.cpp: clamdem calibrate study.yaml
int cmd_compare(int argc, char** argv);    // compare.cpp: clamdem compare model.yaml data.yaml
int cmd_diagnose(int argc, char** argv);   // diagnose.cpp: clamdem diagnose model.yaml data.yaml
int cmd_synth(int argc, char** argv);      // synth.cpp: clamdem synth synth.yaml (hidden-effect data)
int cmd_plot(int argc, char** argv);       // plot.cpp: clamdem plot table --x C --y C (an SVG plot)

/// Reads a drop file as `clamdem drop` does (keys, values, ranges; not the
/// physics override, which the model's case checks) and throws
/// dem::InputError naming its file and line (drop.cpp). For the commands
/// that run many drops from one base file: before the first run.
void check_drop_file(const std::filesystem::path& file);
/// For drop input as YAML text (messages name `name`; relative paths from
/// `base`): check_drop_file, and the DEM case the drop makes of its model
/// (the physics with the drop's override: names, keys, ranges).
void check_drop_case(const std::string& yaml, const std::string& name, const std::filesystem::path& base);

/// The value of an option "--name X" that must be a number in [lo, hi];
/// anything else throws UsageError naming the command, the option, the
/// value and the range.
inline double number_option(const char* command, const char* option, const char* value, double lo, double hi)
{
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(value, &end);
    if (end == value || *end || errno || !(v >= lo && v <= hi))
    {
        std::ostringstream m;
        m << "clamdem " << command << ": " << option << " needs a number in [" << lo << ", " << hi << "], got '" << value
          << "'";
        throw UsageError(m.str());
    }
    return v;
}

/// As number_option, for a whole number in [lo, hi] (seeds: [0, 2^53]).
inline long whole_option(const char* command, const char* option, const char* value, long lo, long hi)
{
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(value, &end, 10);
    if (end == value || *end || errno || n < lo || n > hi)
        throw UsageError(std::string("clamdem ") + command + ": " + option + " needs a whole number in ["
                              + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + value + "'");
    return n;
}
constexpr long max_seed = 1L << 53;

/// A whole number >= 1 (e.g. --parallel, at most 1024 as in the YAML files).
inline int positive_int_option(const char* command, const char* option, const char* value)
{
    return static_cast<int>(whole_option(command, option, value, 1, 1024));
}

/// The value after option argv[i] (i is advanced), or a UsageError saying
/// that the option needs one.
inline const char* option_value(const char* command, int argc, char** argv, int& i)
{
    if (i + 1 >= argc)
        throw UsageError(std::string("clamdem ") + command + ": " + argv[i] + " needs a value");
    return argv[++i];
}
}  // namespace clamdem
