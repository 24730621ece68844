# The paper's study (Siemann & Groenenboom §5): wedge at h = 2 mm (spacing 1.33 mm at
# h/dx = 1.5), flat plate at b/s = 10-100, Π = 1-10, and the 3D guided plate at h = 10 mm.
# Hours to days on a workstation; meant for a cluster (workflow/profiles/slurm).
out: results/paper
threads: 16
checkpoint_every: 300
scenes:
  wedge2d:
    resolutions: [0.004, 0.002, 0.0013333]
    params:
      snapshot_interval: 0.01
  flat_plate2d:
    resolutions: [10, 20, 30, 50, 75, 100]
    params:
      snapshot_interval: 0.03
  ditching3d:
    resolutions: [0.0066667]
    params:
      snapshot_interval: 0.02
corrections: [none, shepard, rusanov]
ratios: [1, 1.5, 2, 3, 4, 5, 6, 8, 10]
filters: [raw, cfc600, cfc1000]
report:
  ratio: 2
  filter: cfc1000
  gauges:
    wedge2d: [P1, P2, P3]
    flat_plate2d: [xi0.40]
    ditching3d: [xi0.25]
  snapshot_time:
    wedge2d: 0.01
    flat_plate2d: 0.03
    ditching3d: 0.02
peaks:
  post_window: 0.002
