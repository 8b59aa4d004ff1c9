# The drop test behind the hidden-effect tests: the test clam
# (clam_test.yaml) with bonds too strong to break.
# Why: once bonds break, a single drop's rebound and contact duration are
# chaotic in the inputs (a 1 % change of height moves e_eff by 6 %: see
# the hidden-effect notes in dem/README.md), so signatures made from
# single runs would be noise. The elastic clam responds smoothly, which is what
# a test of the diagnosis method needs.
model: model_test
height: 1.15
orientation: flat
max_time: 1.5e-3
settle_time: 2.0e-5
physics:
  bonds:
    shell-shell: {normal_strength: 1.0e9, shear_strength: 1.0e9}
    shell-flesh: {normal_strength: 1.0e9, shear_strength: 1.0e9}
output: {vtk_interval: 0}
