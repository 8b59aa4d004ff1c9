#!/bin/sh
# A stand-in for `clamdem drop`: reads the substituted input (block YAML, one
# key a line) and writes summary.json with peak_force.measured (N). It is a
# known quadratic of the bond parameters in units of their Table 1 ranges, so
# the chain's result can be checked. Usage: stand_in_model.sh INPUT.yaml
awk '{gsub(":", "", $1); v[$1] = $2}
END {
  x1 = v["flesh_stiffness"] / 1e12; x3 = v["shell_flesh_stiffness"] / 4e13
  x6 = v["shell_shear_stiffness"] / 9e12; x7 = v["shell_normal_strength"] / 9e7
  f = 3.9 + 0.6 * x1 + 0.5 * x3 + 1.2 * x6 - 1.1 * x6 * x6 + 0.9 * x7 - 0.6 * x7 * x7 + 0.3 * x3 * x7
  printf "{\"peak_force\": {\"measured\": %.10g}}\n", f
}' "$1" > summary.json
