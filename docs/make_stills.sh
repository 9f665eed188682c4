#!/usr/bin/env bash
# The README's pictures (docs/*.png), from the shipped policies:
#
#   bash docs/make_stills.sh
#
# A still of each shipped expert (hairl_render, the robot in its option's
# colour: the AntPush expert's options are its stages), one of the shipped
# H-AIRL AntPush policy, and where that policy uses each option beside the
# expert's stages (bench/antpush_options.sh).
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
still() {  # NAME POLICY FRAME CAMERA
  mkdir -p "$tmp/$1"
  "$ws/devel/bin/hairl_render" "$2" "$tmp/$1.mp4" --size 480x360 --camera "$4" \
    --frames "$tmp/$1" > /dev/null
  cp "$tmp/$1/$(printf 'frame_%05d.png' "$3")" "$repo/docs/$1.png"
  echo "docs/$1.png"
}
still hopper_expert "$repo/data/experts/hopper.pt" 120 track
still walker2d_expert "$repo/data/experts/walker2d.pt" 120 track
still antpush_expert "$repo/data/experts/antpush.pt" 120 track
still antpush_hairl "$repo/data/policies/antpush_hairl.pt" 120 track
bash "$repo/bench/antpush_options.sh" "$repo/data/policies/antpush_hairl.pt" \
  "$repo/docs/antpush_hairl_options.png" 20
