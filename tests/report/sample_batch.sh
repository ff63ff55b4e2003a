#!/bin/sh
# A small batch in the MyoHand batch's layout (samples/myohand/Makefile), made from the sample
# forefinger in a few seconds, for the report page's tests: two clips (the sample's BVH, and the
# motion its activation table flex-extend.sto makes), replayed per group:
#   forefinger/  by a network trained briefly on flex-extend (its wall time in training.seconds),
#                each replay with its tracking plot, activation plot and GLB, and the constant
#                baseline fitted on the same clip (CLIP.constant.report);
#   tracker/     by simulate --track: no network, no baseline.
# Its pages are made and checked with --trained forefinger=flex-extend.
#   tests/report/sample_batch.sh BIN OUT
set -eu
bin=$1
out=$2
sample=samples/forefinger
rig=tests/data/fixtures/forefinger.rig
mkdir -p "$out/forefinger" "$out/tracker"
PATH="$bin:$PATH"

mocap-to-vectors "$sample/forefinger.bvh" --chain WristJnt,MCPJnt,PIPJnt,DIPJnt -o "$out/bvh.vec"
simulate "$rig" --activations "$sample/flex-extend.sto" -o "$out/flex-extend.vec"
start=$(date +%s.%N)
train-controller "$rig" "$out/flex-extend.vec" --generations 2 --population 4 --hidden 2 -q -o "$out/network.net"
echo "$(date +%s.%N) $start" | awk '{ printf "%.1f\n", $1 - $2 }' > "$out/forefinger/training.seconds"
train-controller "$rig" "$out/flex-extend.vec" --generations 1 --population 2 --baseline-generations 2 -q \
  -o "$out/constant.net" --baseline "$out/constant.sto"
for clip in bvh flex-extend; do
  simulate "$rig" --network "$out/network.net" --motion "$out/$clip.vec" -o "$out/$clip.replay.vec" \
    --report "$out/forefinger/$clip.report" --plot "$out/forefinger/$clip.activations.svg" \
    --tracking-plot "$out/forefinger/$clip.tracking.svg" --gltf "$out/forefinger/$clip.glb"
  simulate "$rig" --activations "$out/constant.sto" --motion "$out/$clip.vec" -o "$out/$clip.constant.vec" \
    --report "$out/forefinger/$clip.constant.report"
  simulate "$rig" --track --motion "$out/$clip.vec" -o "$out/$clip.track.vec" --report "$out/tracker/$clip.report" \
    --plot "$out/tracker/$clip.activations.svg" --tracking-plot "$out/tracker/$clip.tracking.svg" \
    --gltf "$out/tracker/$clip.glb"
done
