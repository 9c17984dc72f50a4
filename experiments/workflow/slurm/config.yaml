# A Snakemake 7 profile for a SLURM cluster (documented, not tested here: CI runs the
# workflow locally). Use: snakemake -s experiments/workflow/Snakefile --profile
# experiments/workflow/slurm --config manifest=... out=... runner=...
# Each pair is one sbatch job; ISM's global passes use two threads, so ask for two
# cores. Adjust the partition, memory and time to the cluster and the manifest
# (pairs-large.manifest needs up to 24 GB and an hour per pair).
cluster: "sbatch --job-name=ism-{rule}-{wildcards} --cpus-per-task=2 --mem=8G --time=01:00:00 --output=slurm-%j.log"
jobs: 64
latency-wait: 60
keep-going: true
printshellcmds: true
