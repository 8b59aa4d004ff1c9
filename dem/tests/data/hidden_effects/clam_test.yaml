# The test clam of the hidden-effect tests: the same 37 x 32 x 24 mm clam as
# tutorials/clamdem/clamModel/clam_quick.yaml, coarser still (shell r 1.5 mm,
# thickness 4.5 mm, flesh r 1.0 mm: about 1,000 particles against the quick
# clam's 2,300 and the full model's 25,000; a drop in about 0.8 s on one
# core against 2.3 s). The tests check the diagnosis method, which needs a
# clam that responds smoothly to each effect, not a faithful one (its shell is
# not closed, as `clamdem build` warns: irrelevant to a drop with unbreakable
# bonds).
name: mactra_veneriformis_test
geometry: {type: parametric, subdivisions: 4}
shell: {radius: 1.5e-3, thickness: 4.5e-3}
flesh: {radius: 1.0e-3}
output: {directory: model_test}
