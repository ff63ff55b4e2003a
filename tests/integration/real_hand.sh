#!/bin/sh
# Integration test on the real hand (ctest: integration/real-hand): MyoHand's index finger
# imported from its MJCF, one MyoDM clip as its chain, a network trained briefly on it, and
# the replay's fingertip error checked to be below the best constant activations'.
#   tests/integration/real_hand.sh BIN
# The data comes from `make realdata` ($SINEW_DATA, default ~/.cache/sinew/myosuite-2.12.2).
# This test never downloads it (90 MB: too slow and too fragile for every test run): without
# it, it says so and exits 77, which ctest reports as skipped.
set -eu
bin=$1
data=${SINEW_DATA:-$HOME/.cache/sinew/myosuite-2.12.2}
model=$data/myo_sim/hand/myohand.xml
clip=$data/mot/phone_lift.mot
if [ ! -f "$model" ] || [ ! -f "$clip" ]; then
    echo "real-hand: skipped: no MyoHand data in $data (run 'make realdata' once; this test does not download)"
    exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$bin/rig-import" --mjcf "$model" -o index.rig --fingers distph2 --end-effector distph2 --max-vertices 64 --force-scale 0.3
"$bin/mocap-to-vectors" "$clip" --rig index.rig --chain secondmc,mcp2,pm2_flexion,md2_flexion -o clip.vec 2> /dev/null
"$bin/train-controller" index.rig clip.vec --base rig-rest --optimizer cmaes --init-sigma 0.3 --threshold-genes \
    --hidden 10 --state-feedback --generations 100 --population 16 --seed 1 -q -o index.net --baseline constant.sto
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
