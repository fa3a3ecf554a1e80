#!/usr/bin/env bash
# The README's image figures: mean FLIP and mean error over the reflector
# against the Embree reference (flip_mean.py), for the built-in scene's
# teapot body (`specular render`) and the coarse-contact and bowl scenes
# (`specular_passes_images`), every variant rendered by one build.
#   tests/passes/flip_figures.sh [BUILD_DIR=build] [OUT_DIR=out/flip]
# Needs `pip install flip-evaluator numpy pillow`; a minute or two on lavapipe.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
out=${2:-out/flip}
mkdir -p "$out"
specular="$build/bin/specular"
measure() { printf '%-36s ' "$1"; python3 "$here/flip_mean.py" "$2" "$3" "$4" "$5"; }

render() {  # NAME OPTIONS...: the built-in scene at 512x512
  local name=$1
  shift
  "$specular" render --size 512x512 "$@" --out "$out/builtin.$name.png" \
    --out-mask "$out/builtin.$name.mask.png" > /dev/null 2>&1
}
render embree --method embree
render vertices --edges vertices
render clip --edges clip
render refine
render all --reflections all
render all.unfocused --reflections all --shadow-focus 0
render one.unfocused --shadow-focus 0
render envmap --method envmap
render parallax --method envmap --parallax
for variant in vertices clip refine all all.unfocused one.unfocused envmap parallax; do
  measure "built-in $variant" "$out/builtin.embree.png" "$out/builtin.embree.mask.png" \
    "$out/builtin.$variant.png" "$out/builtin.$variant.mask.png"
done

"$build/bin/specular_passes_images" "$out" 512 > /dev/null 2>&1
for scene in coarse_contact bowl; do
  for variant in vertices clip refine all envmap parallax; do
    [ -e "$out/$scene.$variant.png" ] || continue
    measure "$scene $variant" "$out/$scene.embree.png" "$out/$scene.embree.mask.png" \
      "$out/$scene.$variant.png" "$out/$scene.$variant.mask.png"
  done
done
