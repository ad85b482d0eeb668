robot:
  radius_m: 0.2
  max_linear_mps: 0.5
