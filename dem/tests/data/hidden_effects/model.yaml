# The model under test: the elastic test clam, its gauge ideal (it reports
# the contact force), two calibratable parameters.
format: clamfoam-comparison-model
drop: drop_elastic.yaml
gauge: ideal
parameters:
  - {name: shell_bond_stiffness, key: physics.bonds.shell-shell.normal_stiffness, value: 4.55e12, step: 0.1}
  - {name: shell_steel_restitution, key: physics.interactions.shell-stainless_steel.restitution, value: 0.28, step: 0.1}
run: {parallel: 2, threads_per_job: 1, cache: cache}
