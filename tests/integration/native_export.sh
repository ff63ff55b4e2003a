#!/bin/sh
# Integration test on the real hand (ctest: integration/native-export): MyoHand's own muscles,
# as `--muscle-model native` drives them, work outside sinew. The whole hand with the wrist
# muscle-driven (--root ulna: pronation and the wrist's two axes are the rig's joints, all 39
# muscles pull on moving bones), a MyoDM clip tracked by computed muscle control on the model's
# muscles; the excitation table simulate writes then drives the rig's MJCF export in MuJoCo
# alone (tests/tools/drive_mjcf.cpp, no sinew in the loop) to simulate's joint angles within
# 0.01° at every joint and frame; likewise MyoHand as shipped, through the unmodified
# myohand.xml (below). Also the index finger's own rig tracked on the same clip, its
# fingertip within 6 mm of the capture (measured 2.9 mm; the via-point model's 0.7 mm).
#   tests/integration/native_export.sh BIN ROOT
set -eu
bin=$1
root=$2
. "$root/tests/integration/myohand_data.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
tips=distph2,distph3,distph4,distph5,distal_thumb
"$bin/rig-import" mjcf "$model" -o hand.rig --root ulna --end-effector $tips --max-vertices 64 \
    --mjcf-out hand.xml --frame-rate 50 --substeps 8 --report hand.report
muscles=$(awk '/^muscles: / { print $2; exit }' hand.report)
[ "$muscles" = 39 ] || { echo "native-export: the wrist-driven hand keeps $muscles muscles, not 39" >&2; exit 1; }
"$bin/mocap-to-vectors" "$mot/phone_lift.mot" --rig hand.rig --chain secondmc,mcp2,pm2_flexion,md2_flexion \
    --chain thirdmc,mcp3,pm3_flexion,md3_flexion --chain fourthmc,mcp4,pm4_flexion,md4_flexion \
    --chain fifthmc,mcp5,pm5_flexion,md5_flexion --chain trapezium,cmc,mp_flexion,ip_flexion -o hand.vec 2> /dev/null
"$bin/simulate" hand.rig --track --motion hand.vec --base fixed --muscle-model native -q -o replay.vec \
    --activations-out excitations.sto --coordinates-out coordinates.mot 2> /dev/null
columns=$(awk '$1 == "time" { print NF - 1; exit }' excitations.sto)
[ "$columns" = 39 ] || { echo "native-export: the excitation table has $columns columns, not 39" >&2; exit 1; }
echo "native-export: the whole hand's export driven in MuJoCo alone by simulate's excitations, worst joint difference (degrees):"
"$bin/drive-mjcf" hand.xml excitations.sto coordinates.mot --rig hand.rig --tolerance 0.01 > drive.txt ||
    { cat drive.txt; exit 1; }
cat drive.txt
moved=$(awk '$1 == "moved" { print $2 }' drive.txt)
awk -v a="$moved" 'BEGIN { exit !(a > 5) }' || { echo "native-export: the hand moved only $moved degrees" >&2; exit 1; }

# MyoHand exactly as shipped: the model's own masses and inertias (--inertia model), its joints'
# damping and springs (--joint-dynamics model), its armature (1e-4), MuJoCo's default solver and
# soft limits (--constraints mujoco), its time step (0.002 s: 50 frames/s x 10). The table drives
# the unmodified myohand.xml in MuJoCo alone to sinew's joint angles, its skin capsules'
# contacts turned off (the rig has no skin: with them the fingers touch on this clip).
"$bin/rig-import" mjcf "$model" -o shipped.rig --root ulna --end-effector $tips --inertia model \
    --joint-dynamics model
"$bin/simulate" shipped.rig --track --motion hand.vec --base fixed --muscle-model native --substeps 10 \
    --armature 1e-4 --constraints mujoco -q -o shipped.vec --activations-out shipped.sto \
    --coordinates-out shipped.mot 2> /dev/null
echo "native-export: the unmodified myohand.xml driven in MuJoCo alone by simulate's excitations (no contacts):"
"$bin/drive-mjcf" "$model" shipped.sto shipped.mot --no-contacts --tolerance 0.01 > shipped.txt ||
    { cat shipped.txt; exit 1; }
cat shipped.txt
moved=$(awk '$1 == "moved" { print $2 }' shipped.txt)
awk -v a="$moved" 'BEGIN { exit !(a > 5) }' || { echo "native-export: MyoHand moved only $moved degrees" >&2; exit 1; }
echo "native-export: the same with the model's skin contacts on (a number, not a check):"
"$bin/drive-mjcf" "$model" shipped.sto shipped.mot | tail -3 || true
# The same table in another MuJoCo (pip's newest `mujoco`, where the python3 on PATH has it):
# a number for the notes (tests/integration/native_in_python.py; prints that it skipped without).
python3 "$root/tests/integration/native_in_python.py" "$model" shipped.sto shipped.mot --no-contacts || true

"$bin/rig-import" mjcf "$model" -o index.rig --fingers distph2 --end-effector distph2 --max-vertices 64
"$bin/mocap-to-vectors" "$mot/phone_lift.mot" --rig index.rig --chain secondmc,mcp2,pm2_flexion,md2_flexion \
    -o index.vec 2> /dev/null
"$bin/simulate" index.rig --track --motion index.vec --base rig-rest --muscle-model native -q -o index-replay.vec \
    --report index.report
tip=$(awk '$1 == "fingertip" { print $2 }' index.report)
echo "native-export: phone_lift, the index finger tracked on MyoHand's own muscles: fingertip RMS $tip mm"
awk -v a="$tip" 'BEGIN { exit !(a < 6) }' || {
    echo "native-export: the native tracker misses the index fingertip by $tip mm RMS, more than 6" >&2
    exit 1
}
