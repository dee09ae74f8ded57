#!/bin/sh
# sh run.sh [probe...]: builds each probe and runs it on Mesa (output in NAME.out) and, when
# FIXEDGL_DROPIN is set (a target/dropin directory), on fixedgl too (NAME.fixedgl, diffed).
set -e
cd "$(dirname "$0")"
export LP_NUM_THREADS=0
probes=${*:-$(ls p_*.c | sed 's/\.c$//')}
for p in $probes; do
  gcc -O1 -ffp-contract=off -fwrapv -o "$p" "$p.c" -lOSMesa -lGLU -lGL -lm
  timeout 120 ./"$p" > "$p.out" 2>&1 || echo "$p: exit $?" >> "$p.out"
  if [ -n "$FIXEDGL_DROPIN" ]; then
    LD_LIBRARY_PATH="$FIXEDGL_DROPIN" FIXEDGL_QUIET=1 timeout 120 ./"$p" > "$p.fixedgl" 2>&1 || echo "$p: exit $?" >> "$p.fixedgl"
    if diff -q "$p.out" "$p.fixedgl" > /dev/null; then echo "$p: same"; else echo "$p: DIFFERENT"; fi
  fi
  rm -f "$p"
done
