# Smoke run of the drop batch (clamdem drop-batch; keys: dem/apps/clamdem/drop_batch.cpp):
# the coarse clam (clamModel/clam_quick.yaml) dropped from 3 heights, 3
# specimens each, in random orientations, with a 10 % scatter of the
# shell-shell bond strength. The paper's batch is heights 0.95..1.35 m step
# 0.05 with 10 specimens each: drop the `heights` and `specimens` lines below.
base: drop_quick.yaml
heights: [0.95, 1.15, 1.30]
specimens: 3
seed: 1
orientation: random
scatter: {strength_cv: 0.10}   # lognormal factor on shell-shell normal_strength, per specimen
vtk_interval: 0                # no VTK frames per specimen (the batch is about statistics)
parallel: 2
threads_per_job: 1
output: results/batch_quick
