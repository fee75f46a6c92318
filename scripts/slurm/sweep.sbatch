#!/bin/bash
# One shard of a cartpole sweep per task of a Slurm job array:
#
#   sbatch --array=1-N scripts/slurm/sweep.sbatch N OUT SCENARIO [sweep options...]
#
# Task K runs `cartpole sweep SCENARIO [options] --shard K/N --out OUT/shard-K`
# (adding --resume when that folder holds an interrupted run, e.g. a task
# that hit its time limit), so resubmitting one task (--array=K, same
# arguments) redoes only that shard. Submit from the checkout: the job starts
# in the folder sbatch was called from, where build/cartpole, the scenario
# and OUT must be on a filesystem every node sees. CARTPOLE names another
# binary; --jobs is the task's --cpus-per-task. Merge with merge.sbatch.
#SBATCH --job-name=cartpole-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail
if [ "$#" -lt 3 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N scripts/slurm/sweep.sbatch N OUT SCENARIO [sweep options...]" >&2
  exit 2
fi
shards=$1
out=$2
shift 2
dir="$out/shard-$SLURM_ARRAY_TASK_ID"
resume=()
# An interrupted shard's rows wait in its pending folder beside it (analysis/sweep_journal.h).
if [ -f "$out/.shard-$SLURM_ARRAY_TASK_ID.pending/sweep.pending.json" ]; then resume=(--resume); fi
exec "${CARTPOLE:-build/cartpole}" sweep "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SLURM_ARRAY_TASK_ID/$shards" --out "$dir" "${resume[@]}"
