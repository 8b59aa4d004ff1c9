# The confounding control: the elastic test clam read through a 6 kHz load
# cell whose natural frequency is itself a calibratable parameter. The effect
# measurement_chain (a slower cell) is then the same physics as recalibrating
# that parameter, and diagnose must say so.
format: clamfoam-comparison-model
drop: drop_elastic_gauge.yaml
gauge: model
parameters:
  - {name: shell_bond_stiffness, key: physics.bonds.shell-shell.normal_stiffness, value: 4.55e12, step: 0.1}
  - {name: shell_steel_restitution, key: physics.interactions.shell-stainless_steel.restitution, value: 0.28, step: 0.1}
  - {name: gauge_natural_frequency, key: measurement.load_cell.natural_frequency, value: 6000, step: 0.05}
run: {parallel: 2, threads_per_job: 1, cache: cache}
