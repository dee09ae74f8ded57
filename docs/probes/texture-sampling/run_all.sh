#!/bin/sh
# run_all.sh - builds and runs every validation mode of val_tex (RGBA8 and GL_FLOAT colour buffers,
# several seeds and framebuffer sizes) and the targeted probes; results -> validation_results.txt
# run: sh run_all.sh   (~3 min)
set -e
cd "$(dirname "$0")"
M=../../../crates/raster/tests/texture_model   # the reference model (ref_sample.c/.h)
gcc -O1 -ffp-contract=off -I$M -o val_tex val_tex.c $M/ref_sample.c -lOSMesa -lGL -lm
export LP_NUM_THREADS=0
# the on-disk shader cache is keyed without LP_NATIVE_VECTOR_WIDTH: never mix widths with the cache on
export MESA_SHADER_CACHE_DISABLE=true
out=validation_results.txt
: > $out
names="0:2D-RGBA8-all 1:2D-AoS-wraps 2:2D-SoA-wraps 3:2D-no-mipmaps 4:2D-mipmaps 5:2D-formats 6:1D 7:3D 8:cube 9:2D-depth 10:1D-depth 11:NPOT-base-level"
for nm in $names; do
  m=${nm%%:*}
  for seed in 101 202; do
    echo "[$nm seed $seed rgba8]  $(./val_tex 300 $seed $m | tail -1)" >> $out
    echo "[$nm seed $seed float]  $(FLOATBUF=1 ./val_tex 300 $seed $m | tail -1)" >> $out
  done
done
echo "[0 odd fb 37x29]  $(./val_tex 300 303 0 37 29 | tail -1)" >> $out
echo "[4 odd fb 63x47]  $(./val_tex 300 304 4 63 47 | tail -1)" >> $out
echo "[0 BGRA no depth] $(BGRA=1 ZBITS=0 ./val_tex 300 305 0 | tail -1)" >> $out
echo "[3 LP_NATIVE_VECTOR_WIDTH=128, model without pairing] $(LP_NATIVE_VECTOR_WIDTH=128 NOPAIR=1 ./val_tex 300 308 3 | tail -1)" >> $out
echo "[3 LP_NATIVE_VECTOR_WIDTH=128, model with pairing (wrong for 4-wide)] $(LP_NATIVE_VECTOR_WIDTH=128 ./val_tex 300 308 3 | tail -1)" >> $out
echo "[3 default width 256, model without pairing (wrong for 8-wide)] $(NOPAIR=1 ./val_tex 300 308 3 | tail -1)" >> $out
unset LP_NUM_THREADS
echo "[0 default threads] $(./val_tex 300 306 0 | tail -1)" >> $out
echo "[11 BASE_LEVEL set before upload, model width0 = w1<<1] $(LP_NUM_THREADS=0 PREBASE=1 GUESS=1 FLOATBUF=1 ./val_tex 300 307 11 | tail -1)" >> $out
echo "[11 BASE_LEVEL set before upload, model width0 = w0 (wrong)] $(LP_NUM_THREADS=0 PREBASE=1 FLOATBUF=1 ./val_tex 300 307 11 | tail -1)" >> $out
grep -v "wrong" $out | awk '{for(i=1;i<=NF;i++) if ($i ~ /^[0-9]+\/[0-9]+$/) {split($i,a,"/"); ok+=a[1]; tot+=a[2]} if ($0 ~ /cases/) n++} END {printf "TOTAL (all lines except the deliberately wrong controls): %d/%d pixels exact over %d runs\n", ok, tot, n}' > /tmp/tot.txt; cat /tmp/tot.txt >> $out
cat $out
