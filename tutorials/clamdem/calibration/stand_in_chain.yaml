# The whole chain run for real: PB screening of 8 factors, steepest ascent on
# the four largest, Box-Behnken around the best path point, the optimum and a
# verification run. The model is stand_in_model.sh (seconds in all); for the
# DEM drop test replace `base` and `command` (see README.md).
name: stand-in calibration chain
output: results/stand_in_chain
target: {value: 4.67, uncertainty: 0.8, unit: N}
factors:
  - {name: X1, low: 1e11, high: 1e12, unit: N/m^3, key: flesh_stiffness}
  - {name: X2, low: 1e15, high: 5e15, fixed: 3e15, unit: Pa, key: flesh_strength}
  - {name: X3, low: 4e12, high: 4e13, unit: N/m^3, key: shell_flesh_stiffness}
  - {name: X4, low: 4e7, high: 4e8, fixed: 2.2e8, unit: Pa, key: shell_flesh_strength}
  - {name: X5, low: 1e11, high: 9e12, fixed: 4.55e12, unit: N/m^3, key: shell_normal_stiffness}
  - {name: X6, low: 1e11, high: 9e12, unit: N/m^3, key: shell_shear_stiffness}
  - {name: X7, low: 1e6, high: 9e7, unit: Pa, key: shell_normal_strength}
  - {name: X8, low: 1e6, high: 9e7, fixed: 4.55e7, unit: Pa, key: shell_shear_strength}
response:
  name: F
  unit: N
  base: stand_in_model.yaml
  command: [./stand_in_model.sh, "{input}"]   # a relative program path is relative to this file
  observable: peak_force.measured
  parallel: 2
stages:
  - {name: screening, type: pb, runs: 12}
  - {name: path, type: steepest, from: screening, factors: [X7, X6, X1, X3], steps: 5, step: 0.4, direction: auto}
  - {name: surface, type: bbd, factors: [X1, X3, X6, X7], centre_points: 3, box_from: path}
  - {name: optimum, type: optimise, from: surface}
  - {name: verification, type: verify, from: optimum}
