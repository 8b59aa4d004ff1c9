# The base drop input of drop_chain.yaml: tutorials/clamdem/clamDrop/drop_quick.yaml
# (the coarse clam from 130 cm, flat, the same load cell and gauge) with
#  - `model:` relative to the RUN directory, since clamdem calibrate writes
#    each run's input to results/drop_chain/cache/<key>/input.yaml and
#    clamdem drop resolves the model path next to its input file
#    (five levels up is this folder's parent, tutorials/clamdem);
#  - a `physics:` override holding the four calibrated bond parameters at the
#    model's defaults (the study's factor keys must exist in the base file);
#  - the gauge filter cutoff at 16 Hz instead of 100 Hz (README.md, "Drop-test
#    calibration": the paper's 4.67 N is the impulse spread over ~20 ms);
#  - no VTK frames (vtk_interval: 0) and no dissipation tally
#    (dissipation_tally: false), which the study does not need.
# Keys: dem/apps/clamdem/drop.cpp.
model: ../../../../../clamModel/model_quick
height: 1.30
orientation: flat
max_time: 1.5e-3
settle_time: 1.0e-4
fracture: {crack_length: 3.0e-3}
measurement:
  load_cell: {natural_frequency: 500, damping_ratio: 0.1}
  gauge: {filter_order: 2, cutoff: 16, sample_rate: 1000}   # drop_quick.yaml: 100 Hz; see README.md
physics:
  bonds:
    shell-shell: {normal_strength: 8.35e6, shear_stiffness: 3.23e12}
    shell-flesh: {normal_stiffness: 1.48e13, shear_stiffness: 1.48e13}
    flesh-flesh: {normal_stiffness: 3.64e11, shear_stiffness: 3.64e11}
output: {directory: results, vtk_interval: 0, dissipation_tally: false}
