#!/bin/sh
# Regenerates docs/gallery/: the paper's figures (Elber & Cohen, Figs. 4-12)
# drawn by silimp from the scenes in scenes/. Meshes are read in place from
# ../shared/data, so this needs the shared folder beside the clone.
#
#   scripts/gallery.sh [OUTPUT_FOLDER]      (default docs/gallery)
#
# Builds first if build/bin/silimp is missing (scripts/setup.sh).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/docs/gallery}
silimp=$here/build/bin/silimp
[ -x "$silimp" ] || "$here/scripts/setup.sh"
if [ ! -d "$here/../shared/data/mesh" ]; then
  echo "gallery.sh: $here/../shared/data is missing (the meshes are read from there)" >&2
  exit 2
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)  # absolute: the renders run from scenes/
cd "$here/scenes"

render() {  # OUTPUT-NAME SCENE [silimp render options...]
  name=$1 scene=$2
  shift 2
  "$silimp" render "$scene" -o "$out/$name.png" --seed 1 --quiet "$@"
  echo "$out/$name.png"
}

# Fig. 4: the wine glass with strokes of one kind each, no importance.
render fig04a-wineglass-isoclines wineglass/wineglass-isoclines.json
render fig04b-wineglass-orthoclines wineglass/wineglass-orthoclines.json
render fig04c-wineglass-curvature wineglass/wineglass-curvature.json

# Fig. 5: the importance map, green (low) through blue to red (high).
"$silimp" importance gallery/cow.json -o "$out/fig05-cow-importance.png" --width 700 --height 560 --quiet
echo "$out/fig05-cow-importance.png"

# Fig. 6: silhouettes only; importance isoclines; plus shading orthoclines.
render fig06a-armadillo-silhouettes gallery/armadillo.json --kinds silhouette,boundary
render fig06b-armadillo-isoclines gallery/armadillo.json --kinds silhouette,boundary,isocline --isoclines 6000
render fig06c-armadillo-shaded gallery/armadillo.json --kinds silhouette,boundary,isocline,orthocline \
  --isoclines 6000 --orthoclines 5000

# Fig. 7: silhouettes, then lines-of-curvature strokes seeded only where the
# normalised importance passes three threshold levels.
render fig07a-cow-silhouettes gallery/cow.json --height 560 --kinds silhouette,boundary
for t in 0.1 0.3 0.5; do
  render "fig07-cow-threshold-$t" gallery/cow.json --height 560 --kinds silhouette,boundary,curvature \
    --curvature 5000 --threshold "$t"
done

# Fig. 8 (the David statue there): silhouettes; shading; importance; both.
render fig08a-bunny-silhouettes gallery/bunny.json --kinds silhouette,boundary
render fig08b-bunny-shading gallery/bunny.json --kinds silhouette,boundary,orthocline --orthoclines 6000
render fig08c-bunny-isoclines gallery/bunny.json --kinds silhouette,boundary,isocline --isoclines 6000
render fig08d-bunny-both gallery/bunny.json --kinds silhouette,boundary,isocline,orthocline \
  --isoclines 6000 --orthoclines 5000

# Fig. 9 (David's head there): importance isoclines, then with shading.
render fig09a-face-isoclines gallery/face.json --kinds silhouette,boundary,isocline --isoclines 8000
render fig09b-face-shaded gallery/face.json --kinds silhouette,boundary,isocline,orthocline \
  --isoclines 8000 --orthoclines 6000

# Figs. 10 and 11: complete drawings (importance isoclines and shading orthoclines).
render fig10a-spot gallery/spot.json
render fig10b-fandisk gallery/fandisk.json
render fig11a-bob gallery/bob.json
render fig11b-teapot teapot/teapot.json --width 800 --height 600

# Fig. 12: the dinner scene (transparent glassware hides nothing) and the
# trimmed bicubic mask, silhouettes only and with importance strokes.
render fig12a-dinner dinner/dinner.json
render fig12b-mask-silhouettes mask/mask-silhouettes.json
render fig12c-mask mask/mask.json

# Plot-ready output (docs/plotting.md): the dinner scene on A4 as a pen
# plotter draws it, every line one pen wide, rasterised by rsvg-convert.
plot=$(mktemp --suffix=.svg)
"$silimp" render dinner/dinner.json --plot --page a4 -o "$plot" --seed 1 --quiet
rsvg-convert -b white -w 1000 "$plot" -o "$out/plot-dinner-a4.png"
rm -f "$plot"
echo "$out/plot-dinner-a4.png"

# The named styles (docs/rendering.md, "Styles") on a shared CAD part.
for style in illustration technical sketch; do
  "$silimp" render "$here/../shared/data/cad/step/bug27693_cornetta-step.stp" -o "$out/style-$style.png" \
    --width 700 --style "$style" --seed 1 --quiet
  echo "$out/style-$style.png"
done

# Feature lines (docs/feature-lines.md) on shared IRIT models: the importance
# drawing, then outlines with suggestive contours, ridges and valleys.
for m in ai_wiggl ir_wdgls; do
  f=$here/../shared/data/cad/irit/$m.itd
  render "features-$m-importance" "$f" --width 600 --height 600
  render "features-$m-lines" "$f" --width 600 --height 600 --kinds silhouette,boundary,crease,suggestive,ridge,valley
done

# Calm scanned meshes (docs/importance.md): the armadillo's importance
# isoclines with its normals as scanned, then filtered (the default).
for smooth in 0 3; do
  render "calm-armadillo-smooth-$smooth" gallery/armadillo.json --kinds silhouette,boundary,isocline \
    --isoclines 6000 --smooth-normals "$smooth"
done

# Orbits (docs/animation.md): 120 frames each, as animated WebP (about 1.3 MB).
for s in dinner teapot; do
  "$silimp" animate "$s/$s.json" -o "$out/orbit-$s.webp" --frames 120 --fps 24 --width 480 --height 480 --quiet
  echo "$out/orbit-$s.webp"
done

# The newcomer's first picture: every shared file drawn by the bare command
# at 512 px wide (the height follows), listed in docs/gallery/defaults.md.
data=$here/../shared/data
mkdir -p "$out/defaults"
page=$out/defaults.md
{
  echo "# Defaults: every shared file, drawn by the bare command"
  echo
  echo "Each picture is \`silimp render FILE -o NAME.png --width 512\`, with nothing else set:"
  echo "the default view, tone, hatching and styles. \`scripts/gallery.sh\` regenerates them."
  echo "The files are in \`../shared/data\` (credits in its SOURCES.md)."
  echo
} >"$page"
for f in cad/step/screw.step cad/step/linkrods.step cad/step/trj2_io1-ca-214.stp \
  cad/step/bug27693_cornetta-step.stp cad/iges/bearing.iges cad/iges/hammer.iges cad/iges/marsCapsule.igs \
  cad/iges/ship_kcs.igs cad/iges/sunglasses_lens.igs cad/irit/ai_b58.step cad/irit/ai_wiggl.step \
  cad/irit/ih_pawns.step cad/irit/ih_trim.itd cad/irit/il_dish.step cad/irit/ir_ornge.step cad/irit/ir_pawn.step \
  cad/irit/ir_wdgls.step bezier/newell_teaset/teapot mesh/stanford-bunny.obj mesh/armadillo.obj mesh/cow.obj \
  mesh/face.obj mesh/fandisk.off mesh/bob/bob_tri.obj mesh/spot/spot_triangulated.obj; do
  name=$(basename "$f" | sed 's/\.[^.]*$//')
  "$silimp" render "$data/$f" -o "$out/defaults/$name.png" --width 512 --quiet
  echo "$out/defaults/$name.png"
  printf '<a href="defaults/%s.png"><img src="defaults/%s.png" width="256" alt="%s"></a>\n' "$name" "$name" "$f" >>"$page"
done
