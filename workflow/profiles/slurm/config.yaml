# Cluster profile for snakemake-executor-plugin-slurm (pip install ".[cluster]"):
#   snakemake --profile workflow/profiles/slurm
# Every rule declares threads, runtime (minutes) and mem_mb; map figures are scattered over
# chunk jobs (config: figures.figNN.chunks), the paper check over paper_check.chunks jobs.
executor: slurm
jobs: 64
latency-wait: 60
retries: 1
default-resources:
  # slurm_partition: your-partition   (else the cluster default)
  runtime: 30
  mem_mb: 1000
  cpus_per_task: 1
set-resources:
  paper_check_part:
    runtime: 20
    mem_mb: 500
  map_chunk:
    runtime: 30
    mem_mb: 1000
