#!/bin/sh
# usage: sh fsonly.sh nir.txt [k]  -- prints the k-th (default last) fragment shader's ALU lines
awk -v want="${2:-0}" '
/NIR before handing off/ {sec++; buf[sec]=""; isfs[sec]=0; next}
/shader: MESA_SHADER_FRAGMENT/ {isfs[sec]=1}
{ if ($0 ~ /= (f|vec4|\(float32\)tex|intrinsic load_deref|frcp|mov)/ && $0 !~ /load_const/) buf[sec]=buf[sec] $0 "\n" }
END { n=0; for (i=1;i<=sec;i++) if (isfs[i]) {n++; last=i; if (n==want) pick=i}
      if (!pick) pick=last; printf "%s", buf[pick] }' "$1"
