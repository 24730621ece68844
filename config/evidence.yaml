# The grids of the experiments behind docs/accuracy.md (`snakemake --cores 2 evidence`,
# checked against workflow/schemas/evidence.schema.yaml).  One job per run; each
# experiment's rows are concatenated in this order into docs/evidence/<table>.
# `corrections` may be left out: then every correction of the code table runs.  The groups
# below name the corrections their committed tables were run with.
threads: 2
tables: docs/evidence             # where the tables and plots go (committed)
runs: results/evidence/runs       # one row file per job (not committed)

# cost against error: the 10° wedge at 3 m/s to 20 ms, Π = 2 peaks and force
# (cost_vs_error.csv, cost_vs_error.png).  `rates: [20000, 19990, 20010]` on a group runs
# each rung once per sample rate (runs perturbed by fractions of dt); the table keeps every
# run, and the plot and the convergence statistics use each rung's mean and σ
# (sphstudy.evidence.rung_spread).  The groups below are the runs of the committed table.
wedge_ladder:
  - {corrections: [none, shepard, rusanov, delta], spacings: [0.01, 0.008, 0.006, 0.004]}
  - {corrections: [delta], spacings: [0.003]}
  - {corrections: [rusanov], spacings: [0.003, 0.0025, 0.002, 0.0015]}
  - {corrections: [rusanov], rusanov_eps: 1.0, spacings: [0.004, 0.003, 0.0025, 0.002, 0.0015]}
  - {corrections: [riemann], spacings: [0.01, 0.008, 0.006, 0.004, 0.003, 0.002],
     rates: [20000, 19990, 20010]}

# the still 2D tank (H = 1 m, 20 sqrt(H/g)), particles over H (hydrostatic_ladder.csv)
hydrostatic_ladder:
  - {corrections: [none, shepard, rusanov, delta], resolutions: [20, 40, 60, 80], c0_factor: 10}
  - {corrections: [none, shepard, rusanov, delta], resolutions: [80], c0_factor: 20}

# the Martin & Moyce dam break (a = 0.25 m), particles over a (dam_break_ladder.csv)
dam_break_ladder:
  - {corrections: [none, shepard, rusanov, delta], resolutions: [20, 40, 80]}

# the wedge at the scene's defaults, and the quick 2 mm wedge (wedge_coarse.csv)
wedge_coarse:
  - {correction: delta}
  - {correction: rusanov}
  - {correction: rusanov, spacing: 0.002, tank_half_width: 1.5, tank_depth: 1.0}
  - {correction: rusanov, spacing: 0.002, tank_half_width: 1.5, tank_depth: 1.0, end_time: 0.02}

# one run's luck: the same wedge at sample rates a few parts in 1e4 apart (wedge_spread.csv)
wedge_spread:
  - {correction: rusanov, spacing: 0.002, tank_half_width: 1.5, tank_depth: 1.0, end_time: 0.02,
     rates: [20000, 19990, 20010, 19980, 20020]}
  - {correction: rusanov, spacing: 0.004, end_time: 0.02, rates: [20000, 19990, 20010, 19980, 20020]}
  - {correction: rusanov, spacing: 0.003, tank_half_width: 1.5, tank_depth: 1.0, end_time: 0.02,
     rates: [20000, 19990, 20010, 19980, 20020]}
  - {correction: rusanov, spacing: 0.003, end_time: 0.02, rates: [19990, 20010]}
  - {correction: rusanov, rusanov_eps: 1.0, spacing: 0.002, tank_half_width: 1.5,
     tank_depth: 1.0, end_time: 0.02, rates: [20000, 19990, 20010]}
  - {correction: riemann, surface_clamp: 0.9, end_time: 0.02, rates: [20000, 19990, 20010]}
  - {correction: delta, end_time: 0.02, rates: [20000, 19990, 20010]}
  - {correction: antuono, end_time: 0.02, rates: [20000, 19990, 20010]}
  - {correction: riemann, riemann_walls: true, end_time: 0.02, rates: [20000, 19990, 20010]}
  - {correction: riemann, surface_reset: 0.95, end_time: 0.02, rates: [20000, 19990, 20010]}
  - {correction: riemann, surface_reset: 0.95, spacing: 0.002, end_time: 0.02,
     rates: [20000, 19990, 20010]}

# the 2D Smiley plate (b/s = 25 and 35, to 50 ms) perturbed by its sample rate: what the
# plates' default correction rests on (plate_spread.csv)
plate_spread:
  - {correction: riemann, b_over_s: 25, end_time: 0.05, rates: [20000, 19990, 20010]}
  - {correction: rusanov, b_over_s: 25, end_time: 0.05, rates: [20000, 19990, 20010]}
  - {correction: none, b_over_s: 25, end_time: 0.05, rates: [20000, 19990, 20010]}
  - {correction: riemann, b_over_s: 35, end_time: 0.05, rates: [20000]}
  - {correction: rusanov, b_over_s: 35, end_time: 0.05, rates: [20000]}

# the same engine on other wedges (wedge_angles.csv): 15°, 20°, 25°, 30° and 45° deadrise at
# 2-6 m/s, spacing 1/100 of the wetted half-width at chine wetting, against the Zhao–Faltinsen
# similarity solution (which has no gravity: the gravity-free runs isolate its share); the
# 15° and 25° rows test the free-surface reset with α = 0.03 at walls on angles it was not
# chosen on (prediction written down before the runs: docs/accuracy.md, "Tried on 15° and
# 25°", in "The artificial viscosity at the root")
wedge_angles:
  - {deadrise: 20, velocities: [3.0], rates: [20000, 19990, 20010]}
  - {deadrise: 20, velocities: [2.0, 6.0]}
  - {deadrise: 20, velocities: [3.0], gravity: 0.0}
  - {deadrise: 30, velocities: [3.0], rates: [20000, 19990, 20010]}
  - {deadrise: 45, velocities: [3.0], rates: [20000, 19990, 20010]}
  - {deadrise: 45, velocities: [6.0]}
  - {deadrise: 45, velocities: [3.0], gravity: 0.0}
  - {deadrise: 20, velocities: [3.0], rates: [20000, 19990, 20010], riemann_walls: true}
  - {deadrise: 30, velocities: [3.0], rates: [20000, 19990, 20010], riemann_walls: true}
  - {deadrise: 20, velocities: [3.0], rates: [20000, 19990, 20010], surface_reset: 0.95}
  - {deadrise: 30, velocities: [3.0], rates: [20000], surface_reset: 0.95}
  - {deadrise: 15, velocities: [3.0], rates: [20000, 19990, 20010]}
  - {deadrise: 25, velocities: [3.0], rates: [20000, 19990, 20010]}
  - {deadrise: 15, velocities: [3.0], rates: [20000, 19990, 20010], surface_reset: 0.95,
     wall_alpha: 0.03}
  - {deadrise: 25, velocities: [3.0], rates: [20000, 19990, 20010], surface_reset: 0.95,
     wall_alpha: 0.03}

# where the wedge's pressure peak runs against Wagner's c(t) (wedge_root.csv)
wedge_root:
  - {spacings: [0.008, 0.006, 0.004, 0.003, 0.002]}
  - {spacings: [0.004], h_factors: [1.2, 2.0]}

# where the ringing comes from (wedge_ringing.csv): the 4 mm wedge's face, P2 gauges and
# points in the water recorded at 100 kHz from 4 to 13.5 ms (sphstudy.evidence.ringing)
wedge_ringing:
  - {label: riemann, correction: riemann}
  - {label: riemann_depth1, correction: riemann, tank_depth: 1.0}
  - {label: riemann_c0x2, correction: riemann, c0_factor: 20.0}
  - {label: riemann_slip, correction: riemann, wall_alpha: 0.0}
  - {label: riemann_clamp, correction: riemann, surface_clamp: 0.9}

# the 3D ditching plate (ditching3d.csv, sphstudy.evidence.ditching): at 25 mm the water
# beside (tank_side, over the plate width) and below (tank_depth, over L) the plate against
# more of it, the scene's earlier tank (0.5, 0.3) among them, and the scene's tank (1.5,
# 0.8) against a larger one, all with the earlier window (1.25 L ahead, 0.5 L behind); at
# 20 mm the earlier and the scene's tank with it; then the scene's defaults (its tank and
# window) at 25, 20, 17 and 19 mm (27, 80 and 49 min of loop on 2 threads: 19 mm is the
# finest run that fits an hour here, 17 mm the finest made; from 19 mm on the contact panel
# is overlap-weighted, 800 mm² at any spacing); the paper's fig. 6 figures are in every row
ditching:
  - {spacing: 0.025, tank_side: 0.25, tank_depth: 0.3, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025, tank_side: 0.5, tank_depth: 0.3, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025, tank_side: 1.0, tank_depth: 0.3, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025, tank_side: 1.5, tank_depth: 0.3, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025, tank_side: 0.5, tank_depth: 0.2, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025, tank_side: 0.5, tank_depth: 0.45, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025, tank_side: 0.5, tank_depth: 0.6, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025, tank_side: 1.0, tank_depth: 0.6, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025, tank_side: 1.5, tank_depth: 0.8, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025, tank_side: 2.0, tank_depth: 1.0, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.02, tank_side: 0.5, tank_depth: 0.3, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.02, tank_side: 1.5, tank_depth: 0.8, window_ahead: 1.25, window_behind: 0.5}
  - {spacing: 0.025}
  - {spacing: 0.02}
  - {spacing: 0.017}
  - {spacing: 0.019}

# the stability stress map (stability.csv, stability.png): CFL against each axis
stress:
  corrections: [none, shepard, rusanov, delta, riemann, antuono]
  base:
    wedge2d: {spacing: 0.02, velocity: 3.0}
    flat_plate2d: {b_over_s: 10}
  plate_sink: {vz: 1.77, vx: 13.35}  # the plate keeps Smiley run 4's vz / vx at any speed
  samples: 100                     # samples per run
  cfl: [0.1, 0.3, 0.6, 1.0, 1.5]   # against c0 / u_max
  cfl_sweeps: [0.2, 0.6, 1.0]      # against the other axes
  c0_factor: [3.0, 6.0, 10.0, 20.0, 40.0]
  alpha: [0.0, 0.02, 0.05, 0.1, 0.2]
  wedge_speed: [1.0, 3.0, 10.0, 20.0, 30.0]
  plate_speed: [5.0, 13.47, 30.0, 60.0]
  wedge_spacing: [0.03, 0.02, 0.015]
