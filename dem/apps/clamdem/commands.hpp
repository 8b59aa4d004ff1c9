#pragma once
// Sub-commands of clamdem; each lives in its own file in this folder.
namespace clamdem {
int cmd_run(int argc, char** argv);    // run.cpp:   clamdem run case.yaml
int cmd_bench(int argc, char** argv);  // bench.cpp: clamdem bench [options]
}  // namespace clamdem
