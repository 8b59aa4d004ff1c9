# Coarse clam for quick runs and CI: the same 37 x 32 x 24 mm clam with
# shell r 1.2 mm and flesh r 0.8 mm (about 2,300 particles instead of
# about 25,000). Its numbers differ from the full model's: use it to check
# set-ups, not to calibrate. Its shell (three shell radii thick, one layer)
# is not closed: clamdem build warns; thickness 4.8e-3 closes it.
name: mactra_veneriformis_quick
geometry: {type: parametric, subdivisions: 4}
shell: {radius: 1.2e-3, thickness: 3.6e-3}
flesh: {radius: 0.8e-3}
output: {directory: model_quick}
