noise:
  bound_rad: 0.026
  kind: uniform
