$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Structure of a sphstudy parameter study.  Physics ranges (resolutions, Π >= 1,
  scene parameters, solver settings) are checked by sphstudy.config through
  sphstudy.study.check_study, which names the offending key.
type: object
required: [out, threads, checkpoint_every, scenes, corrections, ratios, filters, report, peaks]
additionalProperties: false
properties:
  scene_modules:
    type: array
    items: {type: string}
    description: modules or .py files (relative to the working directory) that register scenes
  evidence_config:
    type: string
    description: grids of the `evidence` target (default config/evidence.yaml)
  out:
    type: string
    description: folder for all results
  threads:
    type: integer
    minimum: 1
    description: numba threads of each solver job (Snakemake runs cores / threads at once)
  checkpoint_every:
    type: number
    exclusiveMinimum: 0
    description: wall seconds between checkpoints of a solver job (a killed job resumes)
  scenes:
    type: object
    minProperties: 1
    description: scene name -> its resolutions and fixed parameters
    additionalProperties:
      type: object
      required: [resolutions]
      additionalProperties: false
      properties:
        file:
          type: string
          description: a YAML scene file (relative to the working directory) read as this
            scene, instead of a registered scene of this name
        resolutions:
          type: array
          minItems: 1
          items: {type: number}
          description: values of the scene's resolution parameter (spacing in m, or b_over_s)
        params:
          type: object
          description: scene parameters and solver settings fixed for all runs of the scene
        replicates:
          type: integer
          minimum: 1
          maximum: 20
          description: runs of each resolution and correction, perturbed by fractions of a
            time step (sample rate raised by k x 5e-4 in the k-th); the peak table and the
            peak-vs-ratio plots then give each peak's mean and spread (default 1)
  corrections:
    type: array
    minItems: 1
    items: {type: string}
  ratios:
    type: array
    minItems: 1
    items: {type: number}
    description: gauge size ratios Π = hg / h, all evaluated inside every run
  filters:
    type: array
    minItems: 1
    items: {type: string}
    contains: {const: raw}
    description: raw, cfc60/180/600/1000 (SAE J211-1) or butterF (Butterworth, F Hz)
  report:
    type: object
    required: [ratio, filter, gauges, snapshot_time]
    additionalProperties: false
    properties:
      ratio: {type: number}
      filter: {type: string}
      gauges:
        type: object
        additionalProperties: {type: array, minItems: 1, items: {type: string}}
      snapshot_time:
        type: object
        additionalProperties: {type: number}
  peaks:
    type: object
    required: [post_window]
    additionalProperties: false
    properties:
      post_window:
        type: number
        exclusiveMinimum: 0
        description: s after the peak over which the post-peak mean is taken
