# Template input of the stand-in model: the study sets these keys.
flesh_stiffness: 5.5e11
flesh_strength: 3e15
shell_flesh_stiffness: 2.2e13
shell_flesh_strength: 2.2e8
shell_normal_stiffness: 4.55e12
shell_shear_stiffness: 4.55e12
shell_normal_strength: 4.55e7
shell_shear_strength: 4.55e7
