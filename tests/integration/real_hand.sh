#!/bin/sh
# Integration test on the real hand (ctest: integration/real-hand): MyoHand's index finger
# imported from its MJCF, one MyoDM clip as its chain, a network trained briefly on it, and
# the replay's fingertip error checked to be below the best constant activations'.
#   tests/integration/real_hand.sh BIN ROOT
# The data is `make realdata`'s ($SINEW_DATA, default ~/.cache/sinew/myosuite-2.12.2). When it
# is not there yet, the test fetches it with scripts/realdata (a 90 MB download from PyPI, a
# few seconds where PyPI answers); when that fails, it says why and exits 77, which ctest
# reports as skipped.
set -eu
bin=$1
root=$2
data=${SINEW_DATA:-$HOME/.cache/sinew/myosuite-2.12.2}
model=$data/myo_sim/hand/myohand.xml
clip=$data/mot/phone_lift.mot
if [ ! -f "$model" ] || [ ! -f "$clip" ]; then
    if ! fetched=$(timeout 300 python3 "$root/scripts/realdata" --data "$data" 2>&1); then
        echo "real-hand: skipped: the MyoHand data could not be fetched into $data:"
        printf '%s\n' "$fetched" | tail -n 3
        exit 77
    fi
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$bin/rig-import" --mjcf "$model" -o index.rig --fingers distph2 --end-effector distph2 --max-vertices 64 --force-scale 0.3
"$bin/mocap-to-vectors" "$clip" --rig index.rig --chain secondmc,mcp2,pm2_flexion,md2_flexion -o clip.vec 2> /dev/null
"$bin/train-controller" index.rig clip.vec --base rig-rest --optimizer cmaes --cma-covariance full --init-sigma 0.3 --threshold-genes \
    --hidden 10 --state-feedback --spacing 1 --generations 100 --population 16 --seed 1 -q -o index.net --baseline constant.sto
"$bin/simulate" index.rig --network index.net --motion clip.vec --base rig-rest -o trained.vec --report trained.txt
"$bin/simulate" index.rig --activations constant.sto --motion clip.vec --base rig-rest -o constant.vec --report constant.txt
trained=$(awk '$1 == "fingertip" { print $2 }' trained.txt)
constant=$(awk '$1 == "fingertip" { print $2 }' constant.txt)
echo "real-hand: phone_lift, index finger: fingertip RMS error $trained mm trained, $constant mm with the best constant activations"
cat trained.txt constant.txt
awk -v a="$trained" -v b="$constant" 'BEGIN { exit !(a < b) }' || {
    echo "real-hand: the trained network does not track better than the constant baseline" >&2
    exit 1
}
