#!/bin/sh
# run: sh run_val_texenv.sh > val_texenv.summary   (about 5 minutes; per-run details in val_texenv_<seed>.out)
gcc -O1 -ffp-contract=off -o val_texenv val_texenv.c -lOSMesa -lGL -lm || exit 1
for a in "3000 401 -" "3000 402 l" "3000 403 c" "2000 404 f" "2000 405 b" "3000 406 F" "3000 407 lF" "3000 408 cF" "2000 409 fF"; do
  set -- $a
  LP_NUM_THREADS=0 ./val_texenv $1 $2 "$3v" > val_texenv_$2.out
  echo "$1 states, seed $2, flags '$3': $(tail -1 val_texenv_$2.out)"
done
# default threading (LP_NUM_THREADS unset) gives the same result:
./val_texenv 1000 410 v > val_texenv_410.out; echo "1000 states, seed 410, default LP_NUM_THREADS: $(tail -1 val_texenv_410.out)"
# ablation: without the nir_opt_algebraic emulation (plain GLSL evaluation order)
TE_NORULES=1 LP_NUM_THREADS=0 ./val_texenv 2000 411 "" | tail -1 | sed 's/^/ablation TE_NORULES, RGBA8, 2000 states: /'
TE_NORULES=1 LP_NUM_THREADS=0 ./val_texenv 2000 411 F | tail -1 | sed 's/^/ablation TE_NORULES, float bits, 2000 states: /'
TE_NORULES=1 LP_NUM_THREADS=0 ./val_texenv 2000 412 lF | tail -1 | sed 's/^/ablation TE_NORULES, legacy modes only, float bits: /'
