# A couple of minutes: the workflow test's study (coarse, short, two corrections).
out: results/quick
threads: 1
checkpoint_every: 300
scenes:
  wedge2d:
    resolutions: [0.02, 0.015]
    replicates: 2           # each run twice, the second at a 5e-4 higher sample rate
    params:
      end_time: 0.006
      sample_rate: 10000
      snapshot_interval: 0.003
  flat_plate2d:
    resolutions: [10]
    params:
      end_time: 0.012
      sample_rate: 10000
      snapshot_interval: 0.006
corrections: [none, rusanov]
ratios: [1, 2]
filters: [raw, cfc1000]
report:
  ratio: 2
  filter: cfc1000
  gauges:
    wedge2d: [P1]
    flat_plate2d: [xi0.20]
  snapshot_time:
    wedge2d: 0.003
    flat_plate2d: 0.006
peaks:
  post_window: 0.001
