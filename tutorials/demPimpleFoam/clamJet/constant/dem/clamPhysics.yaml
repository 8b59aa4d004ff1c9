# DEM physics of the clam in the jet: the dual-layer parameters of
# tutorials/clamdem/dualLayerSlabDrop (the seed paper's Tables 1 and 2 at
# the calibrated levels). Allrun appends the particles (the clam model's
# particles.csv), the case-frame gravity and the DEM time step, and writes
# constant/dem/clam.yaml. Units: SI.
materials:
  shell: {density: 2600, shear_modulus: 1.5e9, poisson_ratio: 0.28}
  flesh: {density: 1050, shear_modulus: 2.0e4, poisson_ratio: 0.48}
interactions:   # Table 2; its "dynamic friction" is EDEM's rolling friction
  - {pair: [shell, shell], restitution: 0.22, static_friction: 0.41, rolling_friction: 0.23}
  - {pair: [shell, flesh], restitution: 0.08, static_friction: 0.65, rolling_friction: 0.30}
  - {pair: [flesh, flesh], restitution: 0.15, static_friction: 0.45, rolling_friction: 0.30}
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
