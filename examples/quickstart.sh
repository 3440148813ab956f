#!/usr/bin/env bash
# The main job on the shipped defaults, at small scale. Grows as pipeline stages land.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${MAGE_OUT:-build/quickstart}"
mkdir -p "$OUT"

echo "== 1. validate the shipped HAGs (22 categories)" >&2
mage validate examples/hag/*.yaml

# --split train: the first 7-8 instances of each of the 14 benchmark categories are mage-bench's held-out
# appliances (step 6 builds them); a 44-instance library drawn from index 0 would hold only those for the
# benchmark categories, and the model of step 7 would never train on them.
echo "== 2. generate a small library: 44 training instances (2 per category, none held out for mage-bench) with PDF manuals, page images and text" >&2
mage library generate --count 44 --seed 0 --split train --out "$OUT/library"
mage validate "$OUT/library" --quiet

echo "== 2b. mage collect: four of those PDFs read back as a user's manuals are (page images, text layer or OCR, language, page types, HAG drafts); the fourth as a scan whose pages 2-3 have no text layer, and a copy of the first (a duplicate)" >&2
MANUALS=$(ls -d "$OUT"/library/*/ | head -n 4)
mkdir -p "$OUT/scans"
python -c "import sys; from mage_cli.collect.pdf import blank_text_layer; data = open(sys.argv[1], 'rb').read(); open(sys.argv[2], 'wb').write(blank_text_layer(data, {2, 3}))" \
    "$(echo "$MANUALS" | sed -n 4p)manual.pdf" "$OUT/scans/scanned-manual.pdf"
cp "$(echo "$MANUALS" | sed -n 1p)manual.pdf" "$OUT/scans/copy-of-first.pdf"
mage collect $(for m in $(echo "$MANUALS" | head -n 3); do echo "${m}manual.pdf"; done) "$OUT/scans" --out "$OUT/collected"
mage validate "$OUT"/collected/*/hag.yaml --quiet
echo "== 2c. mage annotate: a HAG draft of each collected manual, parts, states and logic read from it (FOLDER/annotated.yaml)" >&2
mage annotate "$OUT/collected"
mage validate "$OUT"/collected/*/annotated.yaml --quiet

echo "== 3. the symbolic simulator: a shortest plan, executed step by step" >&2
mage plan examples/hag/microwave.yaml --goal "status=finished" | tee "$OUT/microwave_plan.txt"
mage sim examples/hag/microwave.yaml "$OUT/microwave_plan.txt" --goal "status=finished" > "$OUT/microwave_states.jsonl"

echo "== 4. synthesize verified tasks and plans, then closed-loop disturbance steps" >&2
mage synth-plans "$OUT/library" --tasks 10 --rewriter builtin --out "$OUT/plans.jsonl"
mage inject "$OUT/plans.jsonl" --out "$OUT/closed_loop.jsonl"
head -n 1 "$OUT/plans.jsonl" >&2

echo "== 4b. pybullet: boxes for the grounding data, observation images, a contact sheet" >&2
mage annotate examples/hag/microwave.yaml examples/hag/toaster.yaml --out "$OUT/annotated"
mage observe "$OUT/closed_loop.jsonl" --images "$OUT/observations" --out "$OUT/closed_loop_images.jsonl"
mage view examples/hag/microwave.yaml --sheet "$OUT/microwave_views.png"

echo "== 5. the same in one command: a small UseAppliance-style dataset, its Table 1, plots and a ShareGPT export" >&2
mage dataset build --out "$OUT/dataset" --count 44 --tasks 10 --split train
mage stats "$OUT/dataset" --plots "$OUT/dataset/plots"
mage dataset export "$OUT/dataset" --split train --out "$OUT/dataset/train.sharegpt.json"

echo "== 6. mage-bench (100 held-out appliances, checksummed) and the random and oracle planners on three tracks" >&2
mage bench build --out "$OUT/mage-bench"
mage eval --bench "$OUT/mage-bench" --planner random --limit 40 --out "$OUT/eval-random" > "$OUT/eval-random.md"
mage eval --bench "$OUT/mage-bench" --planner oracle --limit 40 --out "$OUT/eval-oracle" > "$OUT/eval-oracle.md"
cat "$OUT/eval-oracle.md" >&2

echo "== 7. train the default AppliancePlan model (tiny Qwen2.5-VL from a config) on the small dataset (2 training appliances of each of the 22 categories), then evaluate it on held-out ones" >&2
mage train "$OUT/dataset" --out "$OUT/model" --steps 40 --batch-size 8 --save-every 20
mage eval --bench "$OUT/mage-bench" --model "$OUT/model" --limit 6 --out "$OUT/eval-model" > "$OUT/eval-model.md"
cat "$OUT/eval-model.md" >&2
echo "   (40 steps of a tiny model built from a config, not from pretrained weights: a smoke test of the pipeline," >&2
echo "    so expect scores near 0, grounding included; the model has trained on every category, held-out appliances aside)" >&2

echo "== 8. mage robot: a simulated Franka Panda runs a kettle task closed loop (oracle planner): motion primitives, joints read back, GIF and contact sheet" >&2
mage robot reach examples/hag/kettle.yaml > "$OUT/robot-reach.jsonl"
mage robot run examples/hag/kettle.yaml --task kettle_00012-t0001 --out "$OUT/robot-kettle" > "$OUT/robot-kettle.json"

echo "== done: outputs in $OUT" >&2
