#!/bin/sh
# run: sh run_all.sh   (rebuilds and reruns every probe; outputs in *.out)
set -e
cd "$(dirname "$0")"
export LP_NUM_THREADS=0
b() { gcc -O1 -ffp-contract=off -fwrapv -o "$1" "$1.c" -lOSMesa -lGLU -lGL -lm; }
for p in p_rastpos p_rastpos_light p_bitmap p_drawpix_conv p_drawpix_depth p_drawpix_stencil p_colorindex p_mapcolor_gpu p_transfer p_readpix p_copypix p_accum p_state p_misc p_model_validate p_font; do
  [ -f $p.c ] || continue
  b $p
done
./p_rastpos > p_rastpos.out 2>&1
./p_rastpos_light > p_rastpos_light.out 2>&1
./p_bitmap > p_bitmap.out 2>&1
./p_drawpix_conv > p_drawpix_conv.out 2>&1
timeout 60 ./p_drawpix_depth > p_drawpix_depth.out 2>&1
timeout 20 ./p_drawpix_stencil > p_drawpix_stencil.out 2>&1
./p_colorindex > p_colorindex.out 2>&1
./p_mapcolor_gpu > p_mapcolor_gpu.out 2>&1
timeout 300 ./p_transfer > p_transfer.out 2>&1
timeout 60 ./p_readpix > p_readpix.out 2>&1
timeout 300 ./p_copypix 2000 > p_copypix.out 2>&1
timeout 120 ./p_accum > p_accum.out 2>&1
timeout 60 ./p_state > p_state.out 2>&1
[ -x p_misc ] && timeout 60 ./p_misc > p_misc.out 2>&1
[ -x p_font ] && timeout 60 ./p_font > p_font.out 2>&1
(./p_model_validate 3000; LP_NUM_THREADS= ./p_model_validate 3000 256 256; ./p_model_validate 2000 97 61) > p_model_validate.out 2>&1
echo done
