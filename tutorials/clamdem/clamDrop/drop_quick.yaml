# Quick variant: the coarse clam (clamModel/clam_quick.yaml).
# Drop test of the dual-layer clam from 130 cm onto stainless steel (the
# height of the paper's calibration, where all 10 specimens fractured).
# Units: SI. Keys: dem/apps/clamdem/drop.cpp.
model: ../clamModel/model_quick
height: 1.30
orientation: flat          # flat | anterior | posterior | dorsal | ventral | random
max_time: 1.5e-3           # impact and rebound; stops earlier after separation
settle_time: 1.0e-4
fracture: {crack_length: 3.0e-3}
# The force gauge (assumed values; the paper does not give them).
measurement:
  load_cell: {natural_frequency: 500, damping_ratio: 0.1}
  gauge: {filter_order: 2, cutoff: 100, sample_rate: 1000}
output: {directory: quick, vtk_interval: 5.0e-5}
