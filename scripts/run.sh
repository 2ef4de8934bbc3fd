#!/usr/bin/env bash
# The main job: install dependencies, build, then on a bundled object: its combos, the exact switching
# graph with certificates (re-checked independently), the sampling graphs, and a regrasp plan with pictures.
# Results go to out/ (override the object with OBJECT=path, the friction with MU=1/5; START and GOAL are
# combos of the default object, "a,b,c,d").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
object=${OBJECT:-data/objects/paper-d-42.off}
mu=${MU:-1/5}
mkdir -p out
./build/regrasp info "$object"
./build/regrasp combos "$object" --mu "$mu" -o out/combos.json
./build/regrasp graph "$object" --mu "$mu" --method exact --certificates -o out/graph-exact.json
./build/regrasp check "$object" out/graph-exact.json
# The paper's sampling region (4x the bounding cube) and the region proven to hold every focus cell.
./build/regrasp graph "$object" --mu "$mu" --method sampling --samples 20000 --seed 1 -o out/graph-sampling.json
./build/regrasp graph "$object" --mu "$mu" --method sampling --samples 20000 --seed 1 --region guaranteed \
  -o out/graph-sampling-guaranteed.json
./build/regrasp compare out/graph-exact.json out/graph-sampling.json out/graph-sampling-guaranteed.json
if [[ -z ${OBJECT:-} || -n ${START:-} ]]; then
  # Five switchings across paper-d-42's largest component, with one picture per hand state.
  ./build/regrasp plan "$object" --mu "$mu" --graph out/graph-exact.json --start "${START:-6,13,26,36}" \
    --goal "${GOAL:-8,15,27,38}" -o out/plan.json --pictures out/plan --text > out/plan.txt
  ./build/regrasp verify-plan "$object" out/plan.json --quiet
  echo "plan: out/plan.txt, pictures: out/plan/index.html"
fi
echo "results in out/"
