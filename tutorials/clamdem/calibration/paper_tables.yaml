# The paper's calibration chain (Xu et al. 2025, Tables 1, 4, 5 and 6), analysed
# from the printed tables: nothing is simulated. Response: the simulated peak
# force F_sim_N (N) that the paper regressed; target: the measured 4.67 N.
name: Xu et al. 2025, Tables 4-6
output: results/paper_tables
target: {value: 4.67, uncertainty: 0.8, unit: N}   # mean of 10 drops at 1.30 m (3.5 .. 6.1 N)
response: {name: F_sim_N, unit: N}
factors:                                            # Table 1 ranges; `fixed` = Table 1's mid level
  - {name: X1, low: 1e11, high: 1e12, unit: N/m^3, key: "bonds.types[pair=flesh,flesh].normal_stiffness"}
  - {name: X2, low: 1e15, high: 5e15, fixed: 3e15, unit: Pa, key: "bonds.types[pair=flesh,flesh].normal_strength"}
  - {name: X3, low: 4e12, high: 4e13, unit: N/m^3, key: "bonds.types[pair=shell,flesh].normal_stiffness"}
  - {name: X4, low: 4e7, high: 4e8, fixed: 2.2e8, unit: Pa, key: "bonds.types[pair=shell,flesh].normal_strength"}
  - {name: X5, low: 1e11, high: 9e12, fixed: 4.55e12, unit: N/m^3, key: "bonds.types[pair=shell,shell].normal_stiffness"}
  - {name: X6, low: 1e11, high: 9e12, unit: N/m^3, key: "bonds.types[pair=shell,shell].shear_stiffness"}
  - {name: X7, low: 1e6, high: 9e7, unit: Pa, key: "bonds.types[pair=shell,shell].normal_strength"}
  - {name: X8, low: 1e6, high: 9e7, fixed: 4.55e7, unit: Pa, key: "bonds.types[pair=shell,shell].shear_strength"}
stages:
  - name: screening                 # Table 4: PB-12, coded
    type: pb
    runs: 12
    table: tables/table4_plackett_burman.csv
  - name: screening_reduced         # Table 4 again, the four largest effects only: the other
    type: pb                        # four columns pooled into the error (7 df, as Design-Expert
    runs: 12                        # does with the terms left out of the model)
    factors: [X1, X3, X6, X7]
    table: tables/table4_plackett_burman.csv
  - name: path                      # Table 5: actual values along the path
    type: steepest
    from: screening                 # also prints the true steepest-ascent path for comparison
    factors: [X7, X3, X1, X6]
    steps: 5
    step: 0.4
    table: tables/table5_steepest_ascent.csv
    units: actual
  - name: surface_as_printed        # Table 6 as printed: flagged by the design check
    type: bbd
    factors: [X1, X3, X6, X7]
    centre_points: 3
    box_from: path                  # -1/0/+1 = Table 5 runs 1/2/3
    table: tables/table6_box_behnken_as_printed.csv
    allow_design_errors: true       # analyse anyway, to compare with the corrected table
  - name: surface                   # Table 6 with the two corrections of shared/reference/README.md
    type: bbd
    factors: [X1, X3, X6, X7]
    centre_points: 3
    box_from: path
    table: tables/table6_box_behnken_as_printed.csv
    corrections:
      - {run: 16, coded: [0, -1, 0, 1], note: "printed as a copy of run 3; (0,-1,0,+1) is missing"}
      - {run: 19, coded: [0, 0, 0, 0], note: "printed as a copy of run 12; the third centre point is missing"}
  - name: surface_E                 # the same corrected table with Table 6's E % column as the
    type: bbd                       # response: the paper's R^2 0.9600 and adjusted R^2 0.9134
    factors: [X1, X3, X6, X7]       # are this fit's, not the force model's (0.915, 0.816)
    centre_points: 3
    box_from: path
    table: tables/table6_box_behnken_as_printed.csv
    response_column: relative_error_percent
    corrections:
      - {run: 16, coded: [0, -1, 0, 1], note: "as in stage surface"}
      - {run: 19, coded: [0, 0, 0, 0], note: "as in stage surface"}
  - name: optimum
    type: optimise
    from: surface
