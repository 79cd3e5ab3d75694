#!/usr/bin/env bash
# Seeds the fuzz corpora under $1: corpus/scenario from examples/*.ini (each also with a few
# --set overrides after NUL bytes, the harness's format), corpus/png from tests/golden/*.png and
# fuzz/seeds/png (7x5 pictures of every PNG colour type: grey 1/8/16 bits, grey+alpha, palette
# with tRNS, RGB with and without tRNS, RGBA),
# corpus/video from fuzz/seeds/video (32x24, two frames of `nutate render direct` as MP4, WebM
# and GIF), each with the inputs of fuzz/regressions/<name>/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$1"
mkdir -p "$out/scenario" "$out/png" "$out/video" "$out/cli"
for f in "$here"/examples/*.ini; do
  b="$(basename "$f" .ini)"
  cp "$f" "$out/scenario/$b.ini"
  { cat "$f"; printf '\0body.mass=2\0integrator.method=rk4\0integrator.step=0.01'; } > "$out/scenario/$b-set.ini"
done
for f in "$here"/tests/golden/*.png; do
  [ -s "$f" ] && [ "$(stat -c %s "$f")" -lt 200000 ] && cp "$f" "$out/png/"
done
cp "$here"/fuzz/seeds/png/* "$out/png/"
cp "$here"/fuzz/seeds/video/* "$out/video/"
cp "$here"/fuzz/seeds/cli/* "$out/cli/"
# and what the fuzzers found, fixed since: the corpus keeps exploring around it
for h in scenario png video cli; do
  if [ -d "$here/fuzz/regressions/$h" ]; then cp "$here/fuzz/regressions/$h"/* "$out/$h/"; fi
done
