#!/usr/bin/env bash
# Re-renders the visual-regression baselines (tests/visual/baselines/) from
# scenes/circulation_0d.prm, tests/visual/scene3d_images,
# scenes/biventricle.prm (heartloop mesh, heartloop fibers) and a tiny coupled
# run of scenes/demo.prm (its frames and the scripted replay; about 75 s) with
# the current build. Review the new PNGs (git diff shows them changed) before committing
# them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
out=$(mktemp -d)
"$build/heartloop" run "$root/scenes/circulation_0d.prm" --out "$out" >/dev/null
for plot in pv_loop pressures volumes; do
  cp "$out/plots/$plot.png" "$root/tests/visual/baselines/$plot.png"
  echo "refreshed tests/visual/baselines/$plot.png"
done
"$build/tests/visual/scene3d_images" "$out/scene3d"
for image in tags_shell fiber_glyphs; do
  cp "$out/scene3d/$image.png" "$root/tests/visual/baselines/scene3d_$image.png"
  echo "refreshed tests/visual/baselines/scene3d_$image.png"
done
small=(--set "plots/width=320" --set "plots/height=240" --set "plots/font size=12")
"$build/heartloop" mesh "$root/scenes/biventricle.prm" --out "$out/mesh" "${small[@]}" >/dev/null
cp "$out/mesh/images/mesh_tags_anterior.png" "$root/tests/visual/baselines/biventricle_tags.png"
echo "refreshed tests/visual/baselines/biventricle_tags.png"
"$build/heartloop" render "$out/mesh/mesh.vtu" --field rank --slice --width 320 --height 240 \
  --out "$root/tests/visual/baselines/saved_vtu_slice.png" >/dev/null
echo "refreshed tests/visual/baselines/saved_vtu_slice.png"
"$build/heartloop" fibers "$root/scenes/biventricle.prm" --method brbm --out "$out/fibers" "${small[@]}" >/dev/null
cp "$out/fibers/images/fibers_brbm_anterior.png" "$root/tests/visual/baselines/biventricle_fibers_brbm.png"
echo "refreshed tests/visual/baselines/biventricle_fibers_brbm.png"
"$build/heartloop" run "$root/scenes/demo.prm" --out "$out/coupled" "${small[@]}" \
  --set "coupling/duration=0.015" --set "coupling/output interval=0.005" \
  --set "ep run/prepacing beats=0" --set "coupling/limit cycle/emulator=false" >/dev/null
for frame in calcium displacement S_ff fibers pv_loop; do
  cp "$out/coupled/images/${frame}_0003.png" "$root/tests/visual/baselines/coupled_$frame.png"
  echo "refreshed tests/visual/baselines/coupled_$frame.png"
done
"$build/heartloop" replay "$out/coupled" --script "$root/tests/visual/replay_script.json" \
  --out "$out/replay" >/dev/null
for frame in 0000 0001 0002; do
  cp "$out/replay/replay_$frame.png" "$root/tests/visual/baselines/replay_$frame.png"
  echo "refreshed tests/visual/baselines/replay_$frame.png"
done
rm -rf "$out"
