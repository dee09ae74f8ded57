#!/bin/sh
# Regenerates the glTF sample scenes (docs/gallery/scenes/*.glb) and renders each with fixedgl
# into docs/gallery/gltf/NAME.png, and with f3d (Debian package f3d, under Xvfb) into
# docs/gallery/gltf/NAME.f3d.png when f3d and xvfb-run are installed. See docs/gallery.md.
set -eu
cd "$(dirname "$0")/../.."
cargo build --release -q -p fixedgl
bin=target/release
out=docs/gallery/gltf
mkdir -p "$out"
"$bin/make_gallery_scenes" docs/gallery/scenes

# fixedgl: NAME OUTPUT-SUFFIX ARGS...
fx() {
    name=$1 suffix=$2
    shift 2
    "$bin/fixedgl" render "docs/gallery/scenes/$name.glb" -o "$out/$name$suffix.png" -q "$@"
}
fx vertex_colors "" --size 400x200
fx alpha_modes "" --size 500x200
fx double_sided "" --size 600x200
fx sparse "" --size 400x200
fx lines_points "" --size 600x400
for i in 0 1 2; do fx cameras "_$i" --size 300x200 --camera-index "$i"; done
fx cameras _auto --size 300x200 --auto-frame
fx roughness_sweep "" --size 800x200
fx roughness_sweep _phong --size 800x200 --shade phong
fx emissive_lamp "" --size 450x300
for t in 0 0.5 1; do fx animated "_t$t" --size 320x200 --time "$t"; done
fx textured "" --size 800x200
fx textured_sphere "" --size 240x240
"$bin/fixedgl" render -o "$out/default_ssaa1.png" -q --size 400x300
"$bin/fixedgl" render -o "$out/default_ssaa4.png" -q --size 400x300 --ssaa 4
"$bin/fixedgl" render -o "$out/default_accum8.png" -q --size 400x300 --accum 8

# f3d 1.3 (its own PBR shading, lights and tone): the file's camera 0, fixedgl's background.
if command -v f3d >/dev/null && command -v xvfb-run >/dev/null; then
    f3() {
        name=$1 size=$2
        shift 2
        xvfb-run -a -s "-screen 0 1280x1024x24" f3d "docs/gallery/scenes/$name.glb" \
            --output="$out/$name.f3d.png" --resolution="$size" --bg-color=0.06,0.06,0.08 \
            --camera-index=0 "$@" >/dev/null 2>&1 || echo "f3d failed on $name"
    }
    f3 vertex_colors 400,200
    f3 alpha_modes 500,200
    f3 double_sided 600,200
    f3 sparse 400,200
    f3 lines_points 600,400
    f3 cameras 300,200
    f3 roughness_sweep 800,200
    f3 emissive_lamp 450,300
    f3 animated 320,200
    f3 textured 800,200
    f3 textured_sphere 240,240
else
    echo "f3d or xvfb-run not installed: no f3d images"
fi
