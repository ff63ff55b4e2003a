#!/bin/sh
# Integration test on the real WebXR hand (ctest: integration/webxr-hand): the README's own
# `rig-import skeleton right.glb --hulls hand.hulls --flexion-axis -x --end-effector index-finger-tip` on
# @webxr-input-profiles/assets' generic-hand (MIT, from the npm registry, fetched once into
# $SINEW_DATA/../webxr-input-profiles-assets-1.0.20, default ~/.cache/sinew/...; skipped, exit 77,
# where it cannot be fetched). Its 25 joint nodes hang flat from the armature: the import says so
# and hangs them as their names say, so the index fingertip's chain reaches the root.
#   tests/integration/webxr_hand.sh BIN ROOT
set -eu
bin=$1
version=1.0.20
cache=${SINEW_WEBXR:-$HOME/.cache/sinew/webxr-input-profiles-assets-$version}
hand=$cache/package/dist/profiles/generic-hand/right.glb
fail() { echo "webxr-hand: $*" >&2; exit 1; }
if [ ! -f "$hand" ]; then
    mkdir -p "$cache"
    url=https://registry.npmjs.org/@webxr-input-profiles/assets/-/assets-$version.tgz
    if ! timeout 300 python3 -c "import sys, urllib.request; urllib.request.urlretrieve(sys.argv[1], sys.argv[2])" \
            "$url" "$cache/assets.tgz" 2> /dev/null ||
       ! tar xzf "$cache/assets.tgz" -C "$cache" package/dist/profiles/generic-hand 2> /dev/null; then
        echo "webxr-hand: skipped: the WebXR hand could not be fetched from $url"
        exit 77
    fi
    rm -f "$cache/assets.tgz"
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/hull-gen" "$hand" -o "$work/hand.hulls"
"$bin/rig-import" skeleton "$hand" --hulls "$work/hand.hulls" --flexion-axis -x --end-effector index-finger-tip \
    -o "$work/hand.rig" 2> "$work/warnings"
grep -q "joints hang flat from one node: they are hung as their WebXR names say" "$work/warnings" ||
    fail "rig-import did not say how it hung the joints: $(cat "$work/warnings")"
bodies=$(grep -c '^<body>' "$work/hand.rig")
[ "$bodies" -ge 20 ] || fail "the rig has $bodies bodies, not the hand's 20 or more"
joints=$(awk '/^<joint>/ { getline; sub("name=", ""); printf "%s ", $0 }' "$work/hand.rig")
case "$joints" in
    *"index-finger-metacarpal index-finger-phalanx-proximal index-finger-phalanx-intermediate index-finger-phalanx-distal"*) ;;
    *) fail "the index finger's joints are not a chain in the rig: $joints" ;;
esac
"$bin/mocap-to-vectors" "$hand" -o "$work/hand.vec" 2> "$work/warnings" \
    --chain index-finger-metacarpal,index-finger-phalanx-proximal,index-finger-phalanx-intermediate,index-finger-phalanx-distal
[ "$(grep -c '^<vector>' "$work/hand.vec")" = 3 ] || fail "mocap-to-vectors gave no chain of the index finger's three bones"
echo "webxr-hand: generic-hand/right.glb: $bodies bodies, the index finger's chain from the wrist to its tip"
