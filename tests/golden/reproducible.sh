#!/bin/sh
# Reproducibility: two runs of one method at 1 and two at 2 threads (LP_NUM_THREADS for
# llvmpipe, PENUMBRA_THREADS for TBB: the CPU tracers and Embree) must give bit-identical EXRs,
# checked with `penumbra compare --max-diff 0` on every channel.
# usage: reproducible.sh PENUMBRA OUTDIR NAME CHANNELS SCENE [render flags...]
set -u
penumbra=$1 dir=$2 name=$3 channels=$4
shift 4
mkdir -p "$dir" || exit 1
for threads in 1 2; do
  for run in a b; do
    LP_NUM_THREADS=$threads PENUMBRA_THREADS=$threads \
      "$penumbra" render "$@" --out "$dir/$name.$threads$run.exr" >/dev/null || exit 1
  done
done
for other in 1b 2a 2b; do
  "$penumbra" compare "$dir/$name.1a.exr" "$dir/$name.$other.exr" --max-diff 0 --channel "$channels" || exit 1
done
