#!/bin/bash
# One data-parallel training on a Slurm cluster: srun starts one hmloco rank per task; the ranks
# split env.num_envs evenly and average their gradients every minibatch (docs/distributed.md).
#
#   sbatch scripts/slurm/train.sbatch --config configs/train/flat.yaml --run-dir runs/flat-mpi
#   sbatch --nodes=4 scripts/slurm/train.sbatch --config configs/train/terrain.yaml \
#     --init-from assets/policies/flat_walk.h5 --set env.num_envs=2048 --run-dir runs/terrain-mpi
#   sbatch scripts/slurm/train.sbatch --resume runs/flat-mpi --set ppo.max_iterations=3000
#
# Every argument goes to `hmloco train`. env.num_envs must be a multiple of the task count
# (nodes x ntasks-per-node). The run directory must be on a filesystem every node sees: rank 0
# writes it, every rank reads the checkpoint of --resume / --init-from. Slurm's SIGTERM at the time
# limit (then SIGKILL after KillWait) makes the job save checkpoint.h5 after its current iteration.
#SBATCH --job-name=hmloco-train
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=4
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%j.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
threads="${SLURM_CPUS_PER_TASK:-1}"
export OMP_NUM_THREADS="$threads" OMP_WAIT_POLICY=passive
# --mpi=pmix is Debian's OpenMPI 4 default plugin; sites with another PMI set HMLOCO_SRUN_MPI.
srun --mpi="${HMLOCO_SRUN_MPI:-pmix}" --cpu-bind=cores build/hmloco train "$@" \
  --set env.threads="$threads"
