# The coarse clam's drop test as a model to compare with the paper's data
# (keys: dem/include/dem/study/comparison.hpp).
# gauge: ideal -- the peak force is the raw plate contact force, which is what
# a DEM drop test reports (and what the paper compared with its 4.67 N).
format: clamfoam-comparison-model
drop: ../clamDrop/drop_quick.yaml
gauge: ideal
run: {parallel: 2, threads_per_job: 1, cache: cache}
