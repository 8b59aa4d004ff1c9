// clamdem: the command-line tool of the clamfoam DEM engine.
#include "commands.hpp"

#include "dem/core/types.hpp"

#include <cstring>
#include <exception>
#include <iostream>
#include <string>

namespace {
void usage(std::ostream& o)
{
    o << "usage: clamdem <command> [args]\n"
         "commands:\n"
         "  run CASE.yaml     run a DEM case (results next to it, see --help)\n"
         "  bench [--quick]   the standard throughput benchmark (prints figures)\n"
         "  build CLAM.yaml   build a dual-layer clam model\n"
         "  drop DROP.yaml    drop test of a clam model onto a plate\n"
         "  drop-batch BATCH.yaml  drop tests over heights x specimens (fracture rate, peak force)\n"
         "  calibrate STUDY.yaml  design of experiments and response-surface calibration\n"
         "  compare MODEL.yaml DATA.yaml   the model against measurements (report.html)\n"
         "  diagnose MODEL.yaml DATA.yaml  which missing physical effect explains the misfit\n"
         "  synth SYNTH.yaml   synthetic measurements with a hidden effect, from the simulator\n"
         "  plot TABLE --x C --y C   an SVG plot of columns of a CSV or OpenFOAM .dat table\n"
         "exit status: 0 done, 1 a run failed, 2 bad command line, 3 bad input file\n";
}
}  // namespace

int main(int argc, char** argv)
{
    if (argc < 2 || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help")) {
        usage(argc < 2 ? std::cerr : std::cout);
        return argc < 2 ? clamdem::exit_usage : clamdem::exit_done;
    }
    try {
        if (!std::strcmp(argv[1], "run")) return clamdem::cmd_run(argc - 1, argv + 1);
        if (!std::strcmp(argv[1], "bench")) return clamdem::cmd_bench(argc - 1, argv + 1);
        if (!std::strcmp(argv[1], "build")) return clamdem::cmd_build(argc - 1, argv + 1);
        if (!std::strcmp(argv[1], "drop")) return clamdem::cmd_drop(argc - 1, argv + 1);
        if (!std::strcmp(argv[1], "drop-batch")) return clamdem::cmd_drop_batch(argc - 1, argv + 1);
        if (!std::strcmp(argv[1], "calibrate")) return clamdem::cmd_calibrate(argc - 1, argv + 1);
        if (!std::strcmp(argv[1], "compare")) return clamdem::cmd_compare(argc - 1, argv + 1);
        if (!std::strcmp(argv[1], "diagnose")) return clamdem::cmd_diagnose(argc - 1, argv + 1);
        if (!std::strcmp(argv[1], "synth")) return clamdem::cmd_synth(argc - 1, argv + 1);
        if (!std::strcmp(argv[1], "plot")) return clamdem::cmd_plot(argc - 1, argv + 1);
    } catch (const clamdem::UsageError& e) {
        const std::string what = e.what();
        std::cerr << what;
        if (what.find("--help") == std::string::npos) std::cerr << " (see clamdem " << argv[1] << " --help)";
        std::cerr << "\n";
        return clamdem::exit_usage;
    } catch (const dem::InputError& e) {
        std::cerr << "clamdem: input error: " << e.what() << "\n";
        return clamdem::exit_input;
    } catch (const std::exception& e) {
        std::cerr << "clamdem: error: " << e.what() << "\n";
        return clamdem::exit_failed;
    }
    std::cerr << "clamdem: unknown command '" << argv[1] << "'\n";
    usage(std::cerr);
    return clamdem::exit_usage;
}
