# Sourced by the integration tests on the real hand: sets $data, $model and $mot (the MyoHand
# model and the folder of MyoDM clips as .mot tables, `make realdata`'s, $SINEW_DATA, default
# ~/.cache/sinew/myosuite-2.12.2; beside them root/, object/, grasp/ and objects.tsv, the clips'
# arm and object trajectories, and a scene per object). When the data is not there yet (or a part of it) it is fetched with
# scripts/realdata (a 90 MB download from PyPI, a few seconds where PyPI answers); when that
# fails, the test says why and exits 77, which ctest reports as skipped. Needs $root.
data=${SINEW_DATA:-$HOME/.cache/sinew/myosuite-2.12.2}
model=$data/myo_sim/hand/myohand.xml
mot=$data/mot
if [ ! -f "$model" ] || [ ! -f "$mot/phone_lift.mot" ] || [ ! -f "$data/object/phone_lift.sto" ] ||
   [ ! -f "$data/objects.tsv" ] || [ ! -f "$data/grasp/phone_lift.mot" ]; then
    if ! fetched=$(timeout 300 python3 "$root/scripts/realdata" --data "$data" 2>&1); then
        echo "$(basename "$0"): skipped: the MyoHand data could not be fetched into $data:"
        printf '%s\n' "$fetched" | tail -n 3
        exit 77
    fi
fi
