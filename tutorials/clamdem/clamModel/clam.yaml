# The default dual-layer Mactra veneriformis (a 15.2 g adult): shell
# particles r 0.6 mm (contact r 0.66 mm) over flesh r 0.4 mm (0.44 mm), the
# seed paper's section 2.3.1. Every key is optional; the values here are the
# defaults, written out so they can be edited. Units: SI.
name: mactra_veneriformis
geometry:
  type: parametric
  length: 37.0e-3          # anterior-posterior
  height: 32.0e-3          # ventral-dorsal
  width: 24.0e-3           # valve to valve
  umbo_position: 0.45      # fraction of the length from the anterior end
  outline_exponent: 2.3    # > 2 squares the ovate outline
  inflation_exponent: 1.8  # < 2 sharpens the valve margin
shell: {radius: 0.6e-3, thickness: 2.4e-3}
flesh: {radius: 0.4e-3}
contact_radius_factor: 1.1
packing: {target_bulk_density: 580, tolerance: 0.02, seed: 1}
mass: {measured: 15.2e-3, match: false}
output: {directory: model}
