threads: 2
tables: results/evidence_tiny
runs: results/evidence_tiny/runs
dam_break_ladder:
  - {corrections: [none], resolutions: [10]}
wedge_ladder:
  - {corrections: [rusanov], spacings: [0.03, 0.025], rates: [10000, 10010]}
stress:
  corrections: [none]
  base:
    wedge2d: {spacing: 0.03, velocity: 3.0}
    flat_plate2d: {b_over_s: 8}
  plate_sink: {vz: 1.77, vx: 13.35}
  samples: 20
  cfl: [0.3]
  cfl_sweeps: [0.3]
  c0_factor: [10.0]
  alpha: [0.1]
  wedge_speed: [3.0]
  plate_speed: [13.47]
  wedge_spacing: [0.03]
