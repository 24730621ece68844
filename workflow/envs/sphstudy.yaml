# Environment for `snakemake --use-conda`: Python 3.11 and sphstudy from this checkout.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -e ../..
