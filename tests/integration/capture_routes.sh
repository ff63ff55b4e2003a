#!/bin/sh
# Integration test (ctest: integration/capture-routes-forefinger, -myohand): a capture of the
# rig's own skeleton gives the same chains, and so the same training and replay, whatever
# route it comes by. The joint angles of a clip (.mot) become chains through the rig; the
# same angles are written as a BVH of the rig's skeleton as an animator's export writes it
# (the root turned by -90° about y, every joint below undoing it; channels X Z Y: rig-to-bvh),
# which is fitted back onto the rig (mocap-to-vectors --rig, inverse kinematics). Checked:
# both routes' chains within 1e-9 (m, rad: 1e-6 mm); the fitted coordinates (--ik) within
# 1e-6 rad of the clip's, from the BVH and from the .mot route's chains; a network trained on
# each route's chains replays each with the same report, to the printed digit.
#   tests/integration/capture_routes.sh forefinger|myohand BIN ROOT
set -eu
subject=$1
bin=$2
root=$3
compare="python3 $root/tests/integration/compare_numbers.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ "$subject" = forefinger ]; then
    sample=$root/samples/forefinger
    chain=WristJnt,MCPJnt,PIPJnt,DIPJnt
    clip=$sample/forefinger.mot
    train="--generations 6 --seed 1"
    cd "$work"
    "$bin/hull-gen" "$sample/forefinger.bdy" -o rig.hulls
    "$bin/rig-import" thesis --hulls rig.hulls --joints "$sample/forefinger.jnt" --muscles "$sample/forefinger.mus" \
        --end "$sample/forefinger.end" -o rig.rig
else
    . "$root/tests/integration/myohand_data.sh"
    chain=secondmc,mcp2,pm2_flexion,md2_flexion
    clip=$mot/cylindersmall_inspect1.mot  # the index finger's joints within their ranges
    train="--base rig-rest --optimizer cmaes --cma-covariance full --init-sigma 0.3 --threshold-genes --hidden 10 \
        --state-feedback --spacing 1 --generations 40 --population 16 --seed 1"
    cd "$work"
    "$bin/rig-import" mjcf "$model" -o rig.rig --fingers distph2 --end-effector distph2 --max-vertices 64 --force-scale 0.3
fi
base=$(echo "$train" | grep -o -- '--base [a-z-]*' || true)

"$bin/mocap-to-vectors" "$clip" --rig rig.rig --chain $chain -o angles.vec 2> /dev/null
"$bin/rig-to-bvh" rig.rig "$clip" export.bvh --turn y -90 --order XZY
"$bin/mocap-to-vectors" export.bvh --rig rig.rig --chain $chain -o fitted.vec --ik fitted.mot
"$bin/mocap-to-vectors" angles.vec --rig rig.rig --chain $chain -o refitted.vec --ik refitted.mot
$compare vec angles.vec fitted.vec 1e-9
$compare vec angles.vec refitted.vec 1e-9
$compare mot "$clip" fitted.mot 1e-6
$compare mot "$clip" refitted.mot 1e-6

for route in angles fitted; do
    # shellcheck disable=SC2086
    "$bin/train-controller" rig.rig $route.vec $train -q -o $route.net
    # shellcheck disable=SC2086
    "$bin/simulate" rig.rig --network $route.net --motion $route.vec $base -o $route.replay.vec --report $route.report
    sed 1d $route.report > $route.lines  # the first line names the motion file
done
if ! cmp -s angles.lines fitted.lines; then
    echo "capture-routes: $subject: the two routes' replays report differently" >&2
    diff angles.report fitted.report >&2 || true
    exit 1
fi
echo "capture-routes: $subject: the BVH export fitted onto the rig trains and replays as its joint angles do:"
cat fitted.report
