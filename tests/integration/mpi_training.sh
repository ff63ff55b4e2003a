#!/bin/sh
# train-controller under `mpirun -n 3` (oversubscribed on a machine of fewer cores; allowed as
# root) against one process on one thread, on the sample forefinger: the network, the
# population file and the log must be the same bytes; so must a run resumed under MPI from a
# single-process checkpoint. Skipped (77) where Open MPI's mpirun is missing.
#   mpi_training.sh BIN SOURCE
set -eu
bin=$1
source=$2
command -v mpirun >/dev/null 2>&1 || { echo "mpirun missing (Debian's openmpi-bin): skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
rig="$source/tests/data/fixtures/forefinger.rig"
clip="$source/tests/data/fixtures/short.vec"
common="$rig $clip --hidden 6 --population 12 --seed 3 -q"
mpi="mpirun --allow-run-as-root --oversubscribe -n 3"
# Under `make check-sanitize`: Open MPI's and PMIx's components stay loaded and allocations are
# unwound the slow way, so that LeakSanitizer can name what Open MPI leaves at MPI_Finalize
# (suppressed by name, tests/sanitize/lsan.supp). Without the sanitizers these change nothing.
export OMPI_MCA_mca_base_component_disable_dlclose=1 PMIX_MCA_mca_base_component_disable_dlclose=1
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}fast_unwind_on_malloc=0"

"$bin/train-controller" $common --generations 4 --threads 1 -o one.net --population-file one.gao --log one.csv
$mpi "$bin/train-controller" $common --generations 4 --threads 2 -o three.net --population-file three.gao --log three.csv
for f in net gao csv; do
  cmp "one.$f" "three.$f" || { echo "mpirun -n 3 gave another .$f than one process"; exit 1; }
done

"$bin/train-controller" $common --generations 2 --threads 1 -o half.net --population-file half.gao
$mpi "$bin/train-controller" $rig $clip --hidden 6 -q --resume half.gao --generations 2 -o resumed.net --population-file resumed.gao
cmp one.net resumed.net || { echo "a run resumed under mpirun gave another network"; exit 1; }
echo "mpirun -n 3: the same network, population and log as one process; resumed the same"
