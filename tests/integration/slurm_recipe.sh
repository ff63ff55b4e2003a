#!/bin/sh
# The Slurm recipe's single-machine form: scripts/slurm/myohand.sbatch as array task 0 (the
# index finger) on one clip, into a scratch OUT; it must make the finger's network and the
# clip's replay report as `make -C samples/myohand` does. The MyoHand data is fetched or the
# test skipped (77) as the other real-hand tests do (myohand_data.sh).
#   slurm_recipe.sh BIN SOURCE
set -eu
bin=$1
root=$2
. "$root/tests/integration/myohand_data.sh"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
SLURM_ARRAY_TASK_ID=0 SLURM_CPUS_PER_TASK=2 SINEW_ROOT="$root" DATA="$data" OUT="$out" BIN="$bin" \
    CLIPS=phone_lift sh "$root/scripts/slurm/myohand.sbatch" > "$out/task.log" 2>&1 ||
    { tail -n 20 "$out/task.log"; exit 1; }
for made in index/network.net index/phone_lift.report; do
  [ -s "$out/$made" ] || { echo "task 0 did not make $made"; tail -n 20 "$out/task.log"; exit 1; }
done
echo "myohand.sbatch task 0: $(grep -m1 fingertip "$out/index/phone_lift.report")"
