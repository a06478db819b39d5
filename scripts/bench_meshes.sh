# Sourced by the benchmark scripts (run from the repository root): the
# PTINT comparison's grid mesh, generated into $MESHES when it is missing
# (../shared/tools/gen_off.py 48: 622,938 tets; never committed).
MESHES=${PTVK_BENCH_MESHES:-build/bench_meshes}
if [ ! -f "$MESHES/grid48.off" ]; then
  mkdir -p "$MESHES"
  /usr/bin/python3 ../shared/tools/gen_off.py 48 "$MESHES/grid48.off" >/dev/null
fi
