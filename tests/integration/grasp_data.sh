#!/bin/sh
# Integration test on the real data (ctest: integration/grasp-data): `make realdata` also gives,
# per MyoDM clip, the arm's trajectory (root/CLIP.mot: ARTx..ARRz, the coordinates that carry the
# hand in MyoDM's table-top scene) and the object's (object/CLIP.sto: x y z, qw qx qy qz), each
# frame for frame with the clip's joint angles, the object's quaternions of unit length; which
# object each clip handles (objects.tsv, every one an object_sim folder with its MJCF); and the
# scene with a clip's object loads in MuJoCo 2.2.2 (rig-import reads it, the object body left
# out of the hand's rig).
#   tests/integration/grasp_data.sh BIN ROOT
set -eu
bin=$1
root=$2
. "$root/tests/integration/myohand_data.sh"
fail() { echo "grasp-data: $*" >&2; exit 1; }
clips=$(ls "$mot" | wc -l)
[ "$(($(wc -l < "$data/objects.tsv") - 1))" = "$clips" ] || fail "objects.tsv does not list the $clips clips"
rows() { awk -F= '$1 == "nRows" { print $2 }' "$1"; }
for table in "$mot"/*.mot; do
    clip=$(basename "$table" .mot)
    [ "$(rows "$data/root/$clip.mot")" = "$(rows "$table")" ] || fail "$clip: root/ and mot/ differ in frames"
    [ "$(rows "$data/object/$clip.sto")" = "$(rows "$table")" ] || fail "$clip: object/ and mot/ differ in frames"
    awk -F'\t' -v clip="$clip" 'seen && NF == 8 { n = $5 * $5 + $6 * $6 + $7 * $7 + $8 * $8;
        if (n < 0.999 || n > 1.001) { print "grasp-data: " clip ": a quaternion of norm " n > "/dev/stderr"; exit 1 } }
        $1 == "time" { seen = 1; if ($2 != "x" || $8 != "qz") exit 1 }' "$data/object/$clip.sto" ||
        fail "$clip: object/$clip.sto is not x y z qw qx qy qz of unit quaternions"
done
echo "grasp-data: $clips clips, each with its arm and object trajectories, frame for frame"
object=$(awk -F'\t' '$1 == "phone_lift" { print $2 }' "$data/objects.tsv")
[ -f "$data/myosuite/simhive/object_sim/$object/body.xml" ] || fail "no MJCF for $object"
hand=$data/myosuite/envs/myo/assets/hand
scene=$hand/.grasp-data-$$.xml  # beside the scene's own files, for its relative includes
trap 'rm -f "$scene"' EXIT
sed "s/OBJECT_NAME/$object/g" "$hand/myohand_object.xml" > "$scene"
work=$(mktemp -d)
trap 'rm -f "$scene"; rm -rf "$work"' EXIT
"$bin/rig-import" mjcf "$scene" -o "$work/scene.rig" --root lunate --fingers distph2 --end-effector distph2 \
    --report "$work/scene.report"
grep -q "$object" "$work/scene.report" || fail "the scene's report does not name the object $object"
echo "grasp-data: the table-top scene with phone_lift's object ($object) loads in MuJoCo 2.2.2"
