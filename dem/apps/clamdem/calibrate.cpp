// clamdem calibrate STUDY.yaml: screening, steepest ascent, response surface,
// optimum and verification, as stages of a study file (dem/include/dem/study/calibration.hpp).
#include "commands.hpp"

#include "dem/study/calibration.hpp"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace clamdem {
int cmd_calibrate(int argc, char** argv)
{
    const char* usage =
        "usage: clamdem calibrate STUDY.yaml [--parallel N] [--quiet]\n"
        "  Runs the stages of the study (pb, factorial, steepest, bbd, ccd, optimise, verify).\n"
        "  Runs are cached under the output folder: a second call repeats no finished run.\n"
        "  Outputs: <output>/<stage>/{design.csv, analysis.json, *.svg}, <output>/report.md and\n"
        "  <output>/report.html (every stage's tables and plots on one page).\n"
        "  A rebuilt clamdem (or model) reruns the cached runs it affects.\n";
    std::string file;
    dem::study::CalibrateOptions opt;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::cout << usage;
            return 0;
        } else if (a == "--parallel") {
            opt.parallel = positive_int_option("calibrate", "--parallel", option_value("calibrate", argc, argv, i));
        } else if (a == "--quiet") {
            opt.quiet = true;
        } else if (!a.empty() && a[0] != '-' && file.empty()) {
            file = a;
        } else {
            std::cerr << "clamdem calibrate: unexpected argument '" << a << "'\n" << usage;
            return 2;
        }
    }
    if (file.empty()) {
        std::cerr << usage;
        return 2;
    }
    return dem::study::run_calibration(file, opt, std::cerr);
}
}  // namespace clamdem
