# The seed paper's drop-test measurements (Xu et al., Fishes 2025, 10, 429),
# in clamfoam's measurement format (dem/include/dem/study/measurements.hpp).
format: clamfoam-measurements
version: 1
source: "Xu et al. 2025, Fishes 10, 429: Table 3 and the 130 cm force statistics (section 3.2)"
experiment: drop_test
specimen: {mass: 15.2e-3, length: 37.0e-3, height: 32.0e-3, width: 24.0e-3}
chain: "digital force gauge DS2-500N-XD with load cell LY-103, peak hold; filter and sampling not reported"
tables:
  - file: table3_fracture.csv
    observable: fracture_rate
    unit: "1"
    value: fracture_rate
    count: fractured
    n_specimens: n
    conditions: {height: {column: drop_height_m, unit: m}}
  - file: peak_force_130cm.csv
    observable: peak_force_measured
    unit: N
    value: mean_N
    minimum: min_N
    maximum: max_N
    n_specimens: n
    conditions: {height: {column: drop_height_m, unit: m}}
