#!/bin/bash
# The merge of a sweep's job array (sweep.sbatch), as a job that starts when
# every task of the array has ended, failed ones included:
#
#   sbatch --dependency=afterany:ARRAY_JOB_ID scripts/slurm/merge.sbatch OUT [merge options...]
#
# Merges the shard folders that finished (OUT/shard-K with a sweep.json) into
# OUT/merged. `cartpole merge` refuses, exit 2, naming each missing shard,
# unless all N are there; the merged folder appears whole or not at all.
# afterany rather than afterok: under afterok a failed task leaves this job
# pending forever, or cancelled (--kill-on-invalid-dep) with `sbatch --wait`
# returning 0, and either way no log says which shard is missing.
#SBATCH --job-name=cartpole-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
if [ "$#" -lt 1 ]; then
  echo "usage: sbatch --dependency=afterany:ARRAY_JOB_ID scripts/slurm/merge.sbatch OUT [merge options...]" >&2
  exit 2
fi
out=$1
shift
dirs=()
for d in "$out"/shard-*; do
  if [ -f "$d/sweep.json" ]; then dirs+=("$d"); fi
done
if [ "${#dirs[@]}" -eq 0 ]; then
  echo "merge: no finished shard in $out (no $out/shard-K/sweep.json): see the array tasks' logs" >&2
  exit 2
fi
exec "${CARTPOLE:-build/cartpole}" merge "${dirs[@]}" --out "$out/merged" "$@"
