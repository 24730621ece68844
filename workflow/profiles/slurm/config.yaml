# Snakemake profile for a SLURM cluster (needs `pip install snakemake-executor-plugin-slurm`):
#   snakemake --profile workflow/profiles/slurm --configfile config/paper.yaml
# Each solver job asks for `threads` CPUs of one node (config key `threads`); adjust the
# partition/account to your site.
executor: slurm
jobs: 50
latency-wait: 60
retries: 1
default-resources:
  slurm_partition: "compute"
  runtime: 240
  mem_mb_per_cpu: 2000
set-resources:
  simulate:
    runtime: 1440
    cpus_per_task: 16
