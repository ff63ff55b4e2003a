#!/bin/sh
# The MyoHand batch (samples/myohand) across a Slurm cluster: a job array of one task per
# finger, each running the batch's own Makefile for its finger on the cores Slurm gives it.
# The networks, rigs and reports land in OUT, which must be on storage every node sees.
#
#   sbatch --array=0-4 --cpus-per-task=8 scripts/slurm/myohand.sbatch
#   sbatch --dependency=afterok:JOBID --wrap 'make -C samples/myohand hand summary OUT=...'
#
# Task N does finger N of FINGERS ("index middle ring little thumb"); the whole hand (which
# needs every finger's network) and the summary table come after, as the second line shows.
# Run alone (no Slurm), `SLURM_ARRAY_TASK_ID=0 sh scripts/slurm/myohand.sbatch` does task 0
# here: the form ctest's integration/slurm-recipe runs. Set DATA, OUT, BIN, CLIPS as for the
# Makefile; each task's make runs only what is missing or changed, so a task that is
# preempted or fails can simply be submitted again.
#SBATCH --job-name=sinew-myohand
#SBATCH --output=sinew-myohand-%A_%a.log
set -eu
root=${SINEW_ROOT:-${SLURM_SUBMIT_DIR:-$(pwd)}}
fingers=${FINGERS:-index middle ring little thumb}
task=${SLURM_ARRAY_TASK_ID:?"set by sbatch --array (or by hand: SLURM_ARRAY_TASK_ID=0)"}
finger=$(echo $fingers | cut -d' ' -f$((task + 1)))
[ -n "$finger" ] || { echo "myohand.sbatch: task $task: no finger $((task + 1)) in '$fingers'" >&2; exit 2; }
jobs=${SLURM_CPUS_PER_TASK:-$(nproc)}
echo "myohand.sbatch: task $task: finger $finger on $jobs cores"
exec make -C "$root/samples/myohand" -j"$jobs" FINGERS="$finger" ${CLIPS:+CLIPS="$CLIPS"} \
    ${OUT:+OUT="$OUT"} ${DATA:+DATA="$DATA"} ${BIN:+BIN="$BIN"}
