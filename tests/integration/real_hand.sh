#!/bin/sh
# Integration test on the real hand (ctest: integration/real-hand): MyoHand's index finger
# imported from its MJCF, one MyoDM clip as its chain, a network trained briefly on it, and
# the replay's fingertip error checked to be below the best constant activations', on that
# clip and on one it was not trained on; then the
# whole hand as one rig, where that network must move the index finger as in its own rig.
#   tests/integration/real_hand.sh BIN ROOT
# The data is `make realdata`'s, fetched when missing (tests/integration/myohand_data.sh).
set -eu
bin=$1
root=$2
. "$root/tests/integration/myohand_data.sh"
clip=$mot/phone_lift.mot
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$bin/rig-import" mjcf "$model" -o index.rig --fingers distph2 --end-effector distph2 --max-vertices 64 --force-scale 0.3
"$bin/mocap-to-vectors" "$clip" --rig index.rig --chain secondmc,mcp2,pm2_flexion,md2_flexion -o clip.vec 2> /dev/null
"$bin/train-controller" index.rig clip.vec --base rig-rest --optimizer cmaes --cma-covariance full --init-sigma 0.3 --threshold-genes \
    --hidden 10 --relative-window --velocity-feedback --spacing 1 --generations 100 --population 16 --seed 1 -q -o index.net --baseline constant.sto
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

# A clip the network was not trained on (the inputs relative to the finger are what carry it
# there: docs/decisions/relative-inputs.md), against the same baseline.
"$bin/mocap-to-vectors" "$mot/cylindersmall_pass1.mot" --rig index.rig --chain secondmc,mcp2,pm2_flexion,md2_flexion \
    -o unseen.vec 2> /dev/null
"$bin/simulate" index.rig --network index.net --motion unseen.vec --base rig-rest -o unseen-trained.vec --report unseen-trained.txt
"$bin/simulate" index.rig --activations constant.sto --motion unseen.vec --base rig-rest -o unseen-constant.vec \
    --report unseen-constant.txt
unseen_trained=$(awk '$1 == "fingertip" { print $2 }' unseen-trained.txt)
unseen_constant=$(awk '$1 == "fingertip" { print $2 }' unseen-constant.txt)
echo "real-hand: cylindersmall_pass1, not trained on: fingertip RMS error $unseen_trained mm trained, $unseen_constant mm constant"
awk -v a="$unseen_trained" -v b="$unseen_constant" 'BEGIN { exit !(a < b) }' || {
    echo "real-hand: on a clip it was not trained on, the network does not track better than the constant baseline" >&2
    exit 1
}

# The whole hand as one rig, five chains, the index finger's network driving its chain: the
# fingers are independent (a kinematic base, no finger contact), so the index finger moves as
# it does in its own rig, and its report lines read the same.
tips=distph2,distph3,distph4,distph5,distal_thumb
"$bin/rig-import" mjcf "$model" -o hand.rig --fingers $tips --end-effector $tips --max-vertices 64 --force-scale 0.3
"$bin/mocap-to-vectors" "$clip" --rig hand.rig --chain secondmc,mcp2,pm2_flexion,md2_flexion \
    --chain thirdmc,mcp3,pm3_flexion,md3_flexion --chain fourthmc,mcp4,pm4_flexion,md4_flexion \
    --chain fifthmc,mcp5,pm5_flexion,md5_flexion --chain trapezium,cmc,mp_flexion,ip_flexion -o hand.vec 2> /dev/null
"$bin/simulate" hand.rig --network index.net --motion hand.vec --base rig-rest -o hand-replay.vec --report hand.txt
index_lines() { awk '$1 == "mcp2" || $1 == "pm2_flexion" || $1 == "md2_flexion"' "$1"; }
if [ "$(index_lines trained.txt)" != "$(index_lines hand.txt)" ] ||
   [ "$(awk '$1 == "distph2_tip" { print $2 }' hand.txt)" != "$trained" ]; then
    echo "real-hand: the index finger in the whole-hand rig does not move as in its own rig" >&2
    cat hand.txt >&2
    exit 1
fi
echo "real-hand: the whole hand (five chains): the index finger replays as in its own rig"
