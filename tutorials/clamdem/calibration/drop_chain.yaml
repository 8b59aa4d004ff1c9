# The real calibration chain on the DEM drop test (issue 5, end to end):
# the quick-mode drop (coarse clam, 130 cm, flat; drop_base.yaml) with its
# gauge reading, peak_force.measured_N, calibrated to the paper's mean 4.67 N.
# Four bond factors with the paper's Table 1 ranges (the other four stay at
# the model's defaults): PB-12 screening, the path of steepest descent/ascent
# of e = |4.67 - F| / 4.67, a Box-Behnken design around the best path point,
# the optimum and a verification run. See README.md for the numbers and why
# the observable is the measured (not the raw) force.
name: drop-test calibration (quick mode)
output: results/drop_chain
target: {value: 4.67, uncertainty: 0.8, unit: N}   # 10 specimens: 3.5 .. 6.1 N
factors:
  - {name: X1, low: 1e11, high: 1e12, unit: N/m^3,     # flesh-flesh stiffness (normal = shear)
     keys: [physics.bonds.flesh-flesh.normal_stiffness, physics.bonds.flesh-flesh.shear_stiffness]}
  - {name: X3, low: 4e12, high: 4e13, unit: N/m^3,     # shell-flesh stiffness (normal = shear)
     keys: [physics.bonds.shell-flesh.normal_stiffness, physics.bonds.shell-flesh.shear_stiffness]}
  - {name: X6, low: 1e11, high: 9e12, unit: N/m^3, key: physics.bonds.shell-shell.shear_stiffness}
  - {name: X7, low: 1e6, high: 9e7, unit: Pa, key: physics.bonds.shell-shell.normal_strength}
response:
  name: F
  unit: N
  base: drop_base.yaml
  command: [clamdem, drop, "{input}", --output, "{dir}"]
  observable: peak_force.measured_N
  parallel: 2
  threads_per_job: 1
  timeout: 300
stages:
  - {name: screening, type: pb, runs: 12}
  - {name: path, type: steepest, from: screening, steps: 4, step: 0.5, direction: auto}
  - {name: surface, type: bbd, factors: [X1, X3, X6, X7], centre_points: 3, box_from: path}
  - {name: optimum, type: optimise, from: surface}
  - {name: verification, type: verify, from: optimum}
