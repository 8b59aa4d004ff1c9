# A fixed simple-cubic bed of glass spheres, d = 1 mm at 1 mm spacing
# (bed.csv, written by scripts/makeBed). SI units.
materials:
  glass: {density: 2500, shear_modulus: 1.0e7, poisson_ratio: 0.25}
interactions:
  - {pair: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.0}
particles: {file: bed.csv}
# No gravity: the holder reaction is then the fluid force alone (the bed's
# weight and buoyancy would add to it), comparable with the pressure drop.
gravity: [0, 0, 0]
time: {step: 1.0e-5, end: 1.0}   # end: unused (the fluid run sets it)
