#!/usr/bin/env bash
# check.sh MESHGEN PYTHON OUT KIND SEED ARGS... : writes `meshgen KIND SEED
# ARGS` to OUT, then checks OUT with check_mesh.py KIND OUT ARGS.
set -eu
meshgen=$1 python=$2 out=$3 kind=$4 seed=$5
shift 5
"$meshgen" "$kind" "$seed" "$@" >"$out"
exec "$python" "$(dirname "$0")/check_mesh.py" "$kind" "$out" "$@"
