#!/usr/bin/env bash
# A microrov campaign on a Slurm cluster, as MPI ranks (docs/scaleout.md). No `module load`: it
# runs the microrov on PATH (or MICROROV=/path/to/microrov), built against the cluster's MPI.
#
#   sbatch scripts/microrov-campaign.sbatch [robust|tune]
#   LAUNCHER=mpirun sbatch scripts/microrov-campaign.sbatch
#   sbatch --nodes=8 --ntasks=8 scripts/microrov-campaign.sbatch   (options override these)
#
# One rank a node, with the whole node for its worker threads: the campaigns start a worker per core
# of the node (std::thread::hardware_concurrency), not per core the rank is bound to, so several
# ranks a node would oversubscribe it.
#
# Rank 0's stdout, the result, goes to microrov-campaign-JOBID/result.json; the ranks' stderr and
# Slurm's messages to microrov-campaign-JOBID.log. The job's exit code is the command's: 0, 2 for
# bad input, 1 for a failure.
#SBATCH --job-name=microrov-campaign
#SBATCH --nodes=2
#SBATCH --ntasks=2
#SBATCH --ntasks-per-node=1
#SBATCH --exclusive
#SBATCH --time=01:00:00
#SBATCH --output=microrov-campaign-%j.log
set -euo pipefail

microrov=${MICROROV:-microrov}
launcher=${LAUNCHER:-srun}   # srun, or mpirun (an Open MPI built with Slurm support)
out=${OUT:-microrov-campaign-${SLURM_JOB_ID:-local}}

case "${1:-robust}" in
  robust) command=("$microrov" robust --ensemble 2000 --json) ;;
  tune) command=("$microrov" tune --robust 64 --axis heave --algorithm mpa --runs 10 --evaluator nonlinear --json) ;;
  *) echo "microrov-campaign: unknown campaign '$1' (robust or tune)" >&2; exit 2 ;;
esac

command -v "$microrov" >/dev/null 2>&1 || { echo "microrov-campaign: $microrov not found (set MICROROV)" >&2; exit 2; }
mkdir -p "$out"
echo "microrov-campaign: ${SLURM_NTASKS:-?} ranks on ${SLURM_JOB_NUM_NODES:-?} nodes: ${command[*]}" >&2

cpus=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-1}}   # a rank's cores: the node's, unless --cpus-per-task
case "$launcher" in
  # --mpi: the PMI plugin the ranks find each other through (srun --mpi=list shows the site's; pmi2
  # where there is no PMIx). --cpus-per-task again: srun no longer takes it from sbatch (Slurm 22.05).
  srun) srun --mpi="${SRUN_MPI:-pmix}" --cpus-per-task="$cpus" "${command[@]}" >"$out/result.json" ;;
  # Open MPI's mpirun: each rank bound to its own $cpus cores, for its worker threads.
  mpirun) mpirun -n "${SLURM_NTASKS:?not in a Slurm allocation}" --map-by "slot:PE=$cpus" "${command[@]}" \
            >"$out/result.json" ;;
  *) echo "microrov-campaign: LAUNCHER is '$launcher' (srun or mpirun)" >&2; exit 2 ;;
esac
echo "microrov-campaign: result in $out/result.json" >&2
