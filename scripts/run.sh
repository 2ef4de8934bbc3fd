#!/usr/bin/env bash
# The main job: install dependencies, build, and build a switching graph of a bundled object.
# Results go to out/ (override the object with OBJECT=path, the friction with MU=1/5).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
object=${OBJECT:-data/objects/paper-d-42.off}
mu=${MU:-1/5}
mkdir -p out
./build/regrasp info "$object"
./build/regrasp combos "$object" --mu "$mu" -o out/combos.json
# The paper's sampling region (4x the bounding cube) and the region proven to hold every focus cell.
./build/regrasp graph "$object" --mu "$mu" --method sampling --samples 20000 --seed 1 -o out/graph-sampling.json
./build/regrasp graph "$object" --mu "$mu" --method sampling --samples 20000 --seed 1 --region guaranteed \
  -o out/graph-sampling-guaranteed.json
echo "results in out/"
