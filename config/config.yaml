# Default sensitivity study (`make study`, i.e. `snakemake --cores 2`): the 2D wedge and
# the 2D flat plate at three resolutions each, three corrections, seven gauge ratios,
# raw and CFC 1000.  Resolutions are coarse so that the study runs in minutes on a
# laptop; config/paper.yaml has the paper's.
out: results
threads: 1                  # numba threads per solver job: with --cores 2, two jobs at once
checkpoint_every: 300       # s of wall time between solver checkpoints (a killed job resumes)
scenes:
  wedge2d:                  # resolution: particle spacing, m
    resolutions: [0.01, 0.008, 0.006]
    # replicates: 3           # runs per configuration, perturbed by fractions of a step:
    #                         # the peaks' mean and spread (README, "The run-to-run spread")
    params:
      end_time: 0.02        # s: P3 (0.45 m from the keel) is wetted at 16.6 ms (Wagner)
      snapshot_interval: 0.01
  flat_plate2d:             # resolution: plate width over spacing, b/s
    resolutions: [15, 25, 35]
    params:
      end_time: 0.05        # s: the spray root passes xi = 0.4 by about 36 ms
      snapshot_interval: 0.025
corrections: [shepard, rusanov, riemann]  # the paper's two methods and the best measured
ratios: [1, 1.5, 2, 3, 4, 6, 10]
filters: [raw, cfc1000]
report:
  ratio: 2                  # Π of the time-history plots
  filter: cfc1000
  gauges:
    wedge2d: [P1, P2, P3]
    flat_plate2d: [xi0.40]
  snapshot_time:            # s, time of the pressure-field plots
    wedge2d: 0.01
    flat_plate2d: 0.025
peaks:
  post_window: 0.002        # s after the peak for the post-peak mean
