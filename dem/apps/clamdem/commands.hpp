#pragma once
// Sub-commands of clamdem; each lives in its own file in this folder.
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
}  // namespace clamdem
