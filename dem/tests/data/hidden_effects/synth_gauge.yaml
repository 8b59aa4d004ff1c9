# Synthetic drop-test data with a hidden effect (clamdem synth; the effect is
# given on the command line: --with-effect NAME=S).
format: clamfoam-synthetic-measurements
model: model_gauge.yaml
conditions:
  height: [0.95, 1.05, 1.15, 1.25, 1.35]
  orientation: [flat, dorsal]
observables: [peak_force_measured, impulse, contact_duration, rebound_height]
replicates: 10
noise: 0.015
seed: 1
output: data
