#!/bin/sh
# Integration test on the real data (ctest: integration/grasp-replay): a MyoDM grasp replayed with
# its object. The whole hand is imported from MyoSuite's table-top scene with the clip's object
# (`make realdata`'s scene_OBJECT.xml: the skin, the object's contact geoms, the table), the clip's
# hand joints and arm coordinates (grasp/CLIP.mot) carry the base, and the tracker replays it with
# the object free from its captured first pose. Checked: the import keeps the object and its
# contacts; the object starts exactly at its captured pose and rests there on the table until the
# hand reaches it (within 1 mm over the first 9 frames); the report carries the object's error,
# and the GLB the object and its ghost (tinygltf reads it back in the unit tests; here its bytes).
# Then the captured pose held rigidly (--hold-capture): no effort, the fingers on the tracker's
# target (within the 8 Hz smoothing and what the object's contacts push in a step: 6 mm, where the
# limp hand's are some 60 mm off), the object's error reported.
#   tests/integration/grasp_replay.sh BIN ROOT
set -eu
bin=$1
root=$2
. "$root/tests/integration/myohand_data.sh"
fail() { echo "grasp-replay: $*" >&2; exit 1; }
clip=phone_lift
object=$(awk -F'\t' -v clip=$clip '$1 == clip { print $2 }' "$data/objects.tsv")
scene=$data/myosuite/envs/myo/assets/hand/scene_$object.xml
[ -f "$scene" ] || fail "no scene for $object: $scene"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tips="distph2 distph3 distph4 distph5 distal_thumb"
"$bin/rig-import" mjcf "$scene" -o "$work/grasp.rig" --root lunate --object "$object" --max-vertices 64 \
    $(for t in $tips; do echo --fingers $t --end-effector $t; done) --report "$work/grasp.report"
grep -q "^object: $object, " "$work/grasp.report" || fail "the import's report names no object"
grep -q "^contact geoms: [1-9][0-9]* on the rig's bodies, [1-9][0-9]* on the object, [1-9][0-9]* in the world" \
    "$work/grasp.report" || fail "the import kept no skin, object or table contacts: $(grep '^contact' "$work/grasp.report")"
"$bin/mocap-to-vectors" "$data/grasp/$clip.mot" --rig "$work/grasp.rig" \
    --chain secondmc,mcp2,pm2_flexion,md2_flexion --chain thirdmc,mcp3,pm3_flexion,md3_flexion \
    --chain fourthmc,mcp4,pm4_flexion,md4_flexion --chain fifthmc,mcp5,pm5_flexion,md5_flexion \
    --chain trapezium,cmc,mp_flexion,ip_flexion -o "$work/clip.vec" 2> "$work/warnings"
"$bin/simulate" "$work/grasp.rig" --track --motion "$work/clip.vec" --base rig-rest \
    --object-motion "$data/object/$clip.sto" --object-out "$work/object.sto" --report "$work/report" \
    --gltf "$work/replay.glb" -o "$work/replay.vec" -q 2> "$work/warnings"
for line in object_position object_orientation object_within_2cm object_dropped object_held; do
    grep -q "^$line	" "$work/report" || fail "the report has no $line"
done
# The replayed object: at its captured pose at frame 1, and at rest on the table until the hand
# reaches it (over the first 9 frames; phone_lift's capture itself jumps 14 mm after frame 1).
start=$(paste "$work/object.sto" "$data/object/$clip.sto" | awk -F'\t' '
    $1 == "time" { seen = 1; next }
    seen && n == 0 { first = sqrt(($2 - $10) ^ 2 + ($3 - $11) ^ 2 + ($4 - $12) ^ 2); x = $2; y = $3; z = $4 }
    seen && n < 9 { d = sqrt(($2 - x) ^ 2 + ($3 - y) ^ 2 + ($4 - z) ^ 2); if (d > worst) worst = d }
    seen { n++ }
    END { printf "%.3g %.3g", first * 1000, worst * 1000 }')
first=${start% *}
worst=${start#* }
awk -v f="$first" -v w="$worst" 'BEGIN { exit !(f < 1e-6 && w < 1) }' ||
    fail "the object starts $first mm from its captured pose and moves $worst mm before the hand comes"
grep -q "capture\.$object" "$work/replay.glb" || fail "the GLB has no ghost of the object"
"$bin/simulate" "$work/grasp.rig" --hold-capture --motion "$work/clip.vec" --base rig-rest \
    --object-motion "$data/object/$clip.sto" --report "$work/held.report" -o "$work/held.vec" -q \
    2> "$work/warnings"
value() { awk -F'\t' -v name="$1" '$1 == name { print $2 }' "$2"; }
awk -v a="$(value mean_activation "$work/held.report")" \
    -v d="$(value fingertip_to_reachable "$work/held.report")" -v o="$(value object_position "$work/held.report")" \
    'BEGIN { exit !(a == 0 && d != "" && d < 6 && o != "") }' ||
    fail "the held capture: effort $(value mean_activation "$work/held.report"), fingertips" \
        "$(value fingertip_to_reachable "$work/held.report") mm from the target (< 6 wanted)"
echo "grasp-replay: $clip with its $object: starts at its capture, rests on the table ($worst mm" \
    "over 9 frames), $(awk -F'\t' '$1 == "object_position" || $1 == "object_held" { printf "%s %s ", $1, $2 }' "$work/report");" \
    "held rigidly: fingertips $(value fingertip_to_reachable "$work/held.report") mm from the target," \
    "object $(value object_position "$work/held.report") mm"
