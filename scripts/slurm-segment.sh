#!/usr/bin/env bash
# Segments a list of stacks as one task of a SLURM array job: task i of n
# takes lines i, i + n, i + 2n, ... of the list. Results are one set of files
# per stack, so the tasks' folders merge by copying (or share one folder).
#
#   sbatch --array=0-9 --cpus-per-task=2 scripts/slurm-segment.sh stacks.txt results/ [SEGMENT OPTIONS]
#
# Without SLURM it is one task that takes every line. RIGID_PARTS_CMD replaces
# the command that runs the CLI (default: java -jar target/rigid-parts-cli.jar).
set -euo pipefail
if [ $# -lt 2 ]; then
    echo "usage: slurm-segment.sh LIST_FILE OUT_DIR [segment options]" >&2
    exit 2
fi
list=$1
out=$2
shift 2
tasks=${SLURM_ARRAY_TASK_COUNT:-1}
task=$(( ${SLURM_ARRAY_TASK_ID:-0} - ${SLURM_ARRAY_TASK_MIN:-0} ))
files=()
while IFS= read -r line || [ -n "$line" ]; do
    files+=("$line")
done < <(awk -v t="$task" -v n="$tasks" 'NF { if (k++ % n == t) print }' "$list")
if [ ${#files[@]} -eq 0 ]; then
    echo "task $task of $tasks: no stacks"
    exit 0
fi
mkdir -p "$out"
read -r -a command <<< "${RIGID_PARTS_CMD:-java -jar target/rigid-parts-cli.jar}"
exec "${command[@]}" segment --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$out" "$@" "${files[@]}"
