# Dual-layer bonded slab dropped onto stainless steel: the DEM engine's
# demonstration on a plain case file (before the clam builder). Shell
# particles (r 0.6 mm) sandwich a flesh core (r 0.4 mm); shell-shell,
# shell-flesh and flesh-flesh bonds carry the seed paper's calibrated
# values (Table 1; X1 3.64e11, X3 1.48e13, X6 3.23e12, X7 8.35e6 with
# the fixed mid-levels X2 3e15, X4 2.2e8, X5 4.55e12, X8 4.55e7). It
# hits the plate at the speed of a 1.30 m fall, v = sqrt(2 g h) =
# 5.05 m/s. Units: SI.
materials:
  shell:           {density: 2600, shear_modulus: 1.5e9, poisson_ratio: 0.28}
  flesh:           {density: 1050, shear_modulus: 2.0e4, poisson_ratio: 0.48}
  # Table 2 prints 7.8e12 Pa; real stainless steel is about 7.7e10 Pa.
  stainless_steel: {density: 7800, shear_modulus: 7.8e10, poisson_ratio: 0.30}
interactions:   # Table 2; its "dynamic friction" is EDEM's rolling friction
  - {pair: [shell, shell], restitution: 0.22, static_friction: 0.41, rolling_friction: 0.23}
  - {pair: [shell, flesh], restitution: 0.08, static_friction: 0.65, rolling_friction: 0.30}
  - {pair: [flesh, flesh], restitution: 0.15, static_friction: 0.45, rolling_friction: 0.30}
  - {pair: [shell, stainless_steel], restitution: 0.28, static_friction: 0.62, rolling_friction: 0.16}
  - {pair: [flesh, stainless_steel], restitution: 0.10, static_friction: 0.35, rolling_friction: 0.20}
contact: {law: hertz_mindlin, damping: exact, rolling: constant_directional_torque}
bonds:
  formation_time: 0.0
  tension: signed
  types:
    - {pair: [shell, shell], normal_stiffness: 4.55e12, shear_stiffness: 3.23e12,
       normal_strength: 8.35e6, shear_strength: 4.55e7}
    - {pair: [shell, flesh], normal_stiffness: 1.48e13, shear_stiffness: 1.48e13,
       normal_strength: 2.2e8, shear_strength: 2.2e8}
    - {pair: [flesh, flesh], normal_stiffness: 3.64e11, shear_stiffness: 3.64e11,
       normal_strength: 3.0e15, shear_strength: 3.0e15}
particles:
  contact_radius_factor: 1.1
  blocks:
    - {material: shell, radius: 0.6e-3, spacing: 1.2e-3, origin: [0, 0, 0.62e-3], counts: [10, 10, 1],
       velocity: [0, 0, -5.05], region: 0}
    - {material: flesh, radius: 0.4e-3, spacing: 0.8e-3, origin: [0.2e-3, 0.2e-3, 1.62e-3], counts: [14, 14, 3],
       velocity: [0, 0, -5.05], region: -1}
    - {material: shell, radius: 0.6e-3, spacing: 1.2e-3, origin: [0, 0, 4.22e-3], counts: [10, 10, 1],
       velocity: [0, 0, -5.05], region: 1}
walls:
  - {name: plate, type: plane, material: stainless_steel, point: [0, 0, 0], normal: [0, 0, 1]}
gravity: [0, 0, -9.81]
time: {step: 5.0e-8, end: 4.0e-4}
output: {directory: results, vtk_interval: 1.0e-5, csv_interval: 1.0e-6, checkpoint_interval: 1.0e-4}
