#!/bin/sh
# Integration test on the real data (ctest: integration/grasp-myosuite), issue 27's
# cross-check: a MyoDM grasp tracked on MyoHand's own muscles (--muscle-model native) with its
# object, and the excitations sinew wrote fed open-loop into MyoSuite's own environment for the
# clip (tests/integration/grasp_in_myosuite.py). Skipped where $SINEW_PYTHON (default python3)
# has no MyoSuite: `pip install myosuite==2.12.2` in a virtualenv and point SINEW_PYTHON at its
# python. Checked: every muscle of sinew's table is an actuator of MyoSuite's model, its frames
# are the environment's, both episodes run; a table naming a muscle MyoSuite lacks, or no table,
# is refused.
# The figures (steps survived, the object's error) are printed for the notes.
#   tests/integration/grasp_myosuite.sh BIN ROOT
set -eu
bin=$1
root=$2
python=${SINEW_PYTHON:-python3}
check=$root/tests/integration/grasp_in_myosuite.py
if ! "$python" -c "import myosuite" > /dev/null 2>&1; then
    echo "grasp-myosuite: skipped: $python has no MyoSuite (pip install myosuite==2.12.2; SINEW_PYTHON)"
    exit 77
fi
. "$root/tests/integration/myohand_data.sh"
fail() { echo "grasp-myosuite: $*" >&2; exit 1; }
clip=phone_lift
object=$(awk -F'\t' -v clip=$clip '$1 == clip { print $2 }' "$data/objects.tsv")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tips="distph2 distph3 distph4 distph5 distal_thumb"
"$bin/rig-import" mjcf "$data/myosuite/envs/myo/assets/hand/scene_$object.xml" -o "$work/grasp.rig" \
    --root lunate --object "$object" --max-vertices 64 \
    $(for t in $tips; do echo --fingers $t --end-effector $t; done)
"$bin/mocap-to-vectors" "$data/grasp/$clip.mot" --rig "$work/grasp.rig" \
    --chain secondmc,mcp2,pm2_flexion,md2_flexion --chain thirdmc,mcp3,pm3_flexion,md3_flexion \
    --chain fourthmc,mcp4,pm4_flexion,md4_flexion --chain fifthmc,mcp5,pm5_flexion,md5_flexion \
    --chain trapezium,cmc,mp_flexion,ip_flexion -o "$work/clip.vec" 2> "$work/warnings"
"$bin/simulate" "$work/grasp.rig" --track --motion "$work/clip.vec" --base rig-rest --muscle-model native \
    --object-motion "$data/object/$clip.sto" --activations-out "$work/excitations.sto" \
    --report "$work/report" -o "$work/replay.vec" -q 2> "$work/warnings"
"$python" "$check" $clip "$work/excitations.sto" > "$work/out" 2> "$work/err" ||
    fail "the cross-check failed: $(tail -n 3 "$work/err")"
for replay in sinew zero; do
    grep -q "^$replay: [0-9]*/46 steps, object [0-9.]* mm RMS" "$work/out" ||
        fail "no $replay episode in: $(cat "$work/out")"
done
# A table with a muscle MyoSuite's model lacks: refused, naming it.
sed 's/^time\tFDS5/time\tNOSUCH/' "$work/excitations.sto" > "$work/bad.sto"
if "$python" "$check" $clip "$work/bad.sto" > /dev/null 2> "$work/err"; then
    fail "a table with an unknown muscle was accepted"
fi
grep -q "muscle NOSUCH is not an actuator" "$work/err" || fail "unclear refusal: $(cat "$work/err")"
# A table that is not one: refused, naming it.
if "$python" "$check" $clip "$work/none.sto" > /dev/null 2> "$work/err"; then
    fail "a missing table was accepted"
fi
grep -q "none.sto: not a readable .sto table" "$work/err" || fail "unclear refusal: $(cat "$work/err")"
echo "grasp-myosuite: $clip, sinew's own replay: $(awk -F'\t' '$1 == "object_position" { printf "object %s mm RMS", $2 }' "$work/report");" \
    "in MyoSuite:" $(cat "$work/out")
