#!/usr/bin/env bash
# The auxiliary-objective ablation (paper Table 4 style): the same short run with all six objectives and
# with each auxiliary objective dropped, each evaluated on the same spread of mage-bench queries.
#   bash scripts/ablate.sh DATASET BENCH OUT [STEPS] [LIMIT]
set -euo pipefail
DATASET="$1"; BENCH="$2"; OUT="$3"; STEPS="${4:-200}"; LIMIT="${5:-150}"
SIZE="${SIZE:-micro}"
TRACK="${TRACK:-all}"   # one track or all
mkdir -p "$OUT"
for run in all alignment key_steps part_state; do
  flags=()
  [ "$run" != all ] && flags=(--no-aux "$run")
  mage train "$DATASET" --out "$OUT/$run" --size "$SIZE" --steps "$STEPS" --batch-size 16 --lr 2e-3 \
    --warmup 20 --save-every 50 "${flags[@]}"
  mage eval --bench "$BENCH" --model "$OUT/$run" --track "$TRACK" --limit "$LIMIT" --jobs 2 --fresh \
    --out "$OUT/eval-$run" > "$OUT/eval-$run.md"
done
mage eval compare "$OUT"/eval-{all,alignment,key_steps,part_state}/summary.json
