# One glass sphere at rest near the top of the box (SI units). Soft shear
# modulus: the sphere touches nothing, and the Rayleigh step is larger.
materials:
  glass: {density: 2500, shear_modulus: 1.0e7, poisson_ratio: 0.25}
interactions:
  - {pair: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.0}
particles: {file: sphere.csv}
gravity: [0, 0, -9.81]
time: {step: 1.0e-5, end: 1.0}   # end: unused (the fluid run sets it)
