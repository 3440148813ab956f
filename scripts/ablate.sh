#!/usr/bin/env bash
# The auxiliary-objective ablation (paper Table 4 style): the same short run with all six objectives and
# with each auxiliary objective dropped, each evaluated on the same spread of mage-bench queries.
#   bash scripts/ablate.sh DATASET BENCH OUT [STEPS] [LIMIT]
# SIZE (default tiny) picks the model, TRACK (default all) one track; times go to OUT/times.tsv.
set -euo pipefail
DATASET="$1"; BENCH="$2"; OUT="$3"; STEPS="${4:-300}"; LIMIT="${5:-100}"
SIZE="${SIZE:-tiny}"
TRACK="${TRACK:-all}"
mkdir -p "$OUT"
for run in all alignment key_steps part_state; do
  flags=()
  [ "$run" != all ] && flags=(--no-aux "$run")
  start=$(date +%s)
  mage train "$DATASET" --out "$OUT/$run" --size "$SIZE" --steps "$STEPS" --batch-size 16 --lr 1e-3 \
    --warmup 20 --save-every 100 "${flags[@]}"
  trained=$(date +%s)
  mage eval --bench "$BENCH" --model "$OUT/$run" --track "$TRACK" --limit "$LIMIT" --jobs 2 \
    --out "$OUT/eval-$run" > "$OUT/eval-$run.md"
  printf '%s\t%s\t%s\n' "$run" "$((trained - start))" "$(($(date +%s) - trained))" >> "$OUT/times.tsv"
done
mage eval compare "$OUT"/eval-{all,alignment,key_steps,part_state}/summary.json
