#!/bin/bash
# Issue 18's two-thread measurement on one domain at ~1M tets: two pairs
# each of --threads 1 and 2 on the sphere of radius 10 at h 0.315 and p3 at
# h 1.12, one run after the other (run it on an otherwise idle machine),
# a Markdown row per run (wall and user s from /usr/bin/time, the report's
# front and improvement s, peak RSS, tets, tets in the lattice core) and
# whether the two .vol of a pair are the same.
#   bench/threads_pairs.sh [MESHER]        (default build/bin/mesher)
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
m=$(realpath "${1:-$root/build/bin/mesher}")
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cd "$d"
printf 'algebraic3d\nsolid s = sphere (0, 0, 0; 10);\ntlo s;\n' > sphere.geo
for c in "sphere h 0.315|sphere.geo -h 0.315" "p3 h 1.12|$root/examples/csg/p3_cubespheres.geo -h 1.12"; do
  name=${c%%|*}; args=${c#*|}
  for pair in 1 2; do
    for t in 1 2; do
      /usr/bin/time -f "%e %U %M" -o tt "$m" $args --threads $t -o th_$t.vol -q --report th.json
      read -r wall user rss < tt
      /usr/bin/python3 -c "
import json; d = json.load(open('th.json')); t = d['timings_s']; v = d['volume_front']
print('| $name | $pair | $t | $wall | $user | %.1f | %.1f | %d MiB | {:,} | {:,} |'.format(d['tets'], v['core_tets'])
      % (t['volume front'], t['volume improve'], $rss / 1024))"
    done
    if cmp -s th_1.vol th_2.vol; then echo "(pair $pair: the same .vol)"; else echo "(pair $pair: the .vol DIFFER)"; fi
  done
done
