#!/usr/bin/env bash
# The 3-D dam break of configs/dam_break_3d.json run by DualSPHysics 5.4 (CPU) on the same set-up
# (dam_break_3d_Def.xml; docs/peers.md, "3-D dam break"), its particles written as CSV every 4 ms.
#
# usage: bench/peers/dualsphysics/run_dam_break_3d.sh DP T_MAX THREADS OUT_DIR
#   DUALSPHYSICS  the solver built from src/source by Makefile_cpu (docs/peers.md says how)
#   GENCASE       GenCase 5.0's Linux binary (docs/peers.md says where it is)
# Then: scripts/peer_dam_break.py dsph OUT_DIR/case --dp DP -o TABLE.csv reduces the particles to
# the front and the water heights at the gauges.
set -euo pipefail
if [[ $# -ne 4 ]]; then
  sed -n '2,10p' "$0" >&2
  exit 2
fi
dp=$1 tmax=$2 threads=$3 out=$4
: "${DUALSPHYSICS:?set DUALSPHYSICS to the DualSPHysics CPU executable}"
: "${GENCASE:?set GENCASE to the GenCase executable}"
here=$(cd "$(dirname "$0")" && pwd)
if [[ -e "$out" ]]; then
  echo "run_dam_break_3d.sh: $out exists; give a new folder" >&2
  exit 2
fi
mkdir -p "$out"
# The tank's far planes lie one spacing beyond its size: each wall is half a spacing outside its plane.
read -r lx ly lz < <(python3 -c "d=float('$dp'); print(0.5+d, 0.1+d, 0.3+d)")
sed -e "s/@DP@/$dp/; s/@LX@/$lx/; s/@LY@/$ly/; s/@LZ@/$lz/; s/@TMAX@/$tmax/" \
  "$here/dam_break_3d_Def.xml" >"$out/Case_Def.xml"
(cd "$out" && "$GENCASE" Case_Def case/Case -save:all >gencase.log 2>&1) || {
  echo "run_dam_break_3d.sh: GenCase failed, see $out/gencase.log" >&2
  exit 1
}
start=$(date +%s.%N)
(cd "$out" && "$DUALSPHYSICS" case/Case case -dirdataout data -sv:csv,binx -svres -csvsep:1 \
  -ompthreads:"$threads" -tmax:"$tmax" >run.log 2>&1) || {
  echo "run_dam_break_3d.sh: DualSPHysics failed, see $out/run.log" >&2
  exit 1
}
end=$(date +%s.%N)
python3 -c "print(f'wall seconds: {$end - $start:.1f}')" | tee "$out/wall_seconds.txt"
