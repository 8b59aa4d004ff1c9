# The paper's batch (Table 3) on the coarse clam: heights 0.95..1.35 m in
# 0.05 m steps (the default), 10 specimens each, random orientations, 10 %
# lognormal scatter of the shell-shell bond strength. 90 drops: about 10 min
# with 2 processes on 2 free cores. For the full-resolution clam use
# base: drop.yaml (about 3 min per drop on 2 cores, so hours).
base: drop_quick.yaml
specimens: 10
seed: 1
orientation: random
scatter: {strength_cv: 0.10}
vtk_interval: 0
parallel: 2
threads_per_job: 1
output: results/batch_paper
