#!/usr/bin/env bash
# Wheel smoke: build the wheel from the tracked files, install it (not editable) into fresh venvs
# without system site-packages, and run mage the way a new user would, outside the checkout.
#
#   scripts/wheel_smoke.sh [bare] [all] [gym029] [deepspeed]   (default: bare all gym029)
#
#   bare    no extras: --help, --version, validate, plan | sim, synth-plans, the shipped data comes
#           from site-packages, and commands whose extra is missing (train, view, annotate) print
#           ONE line naming the extra and exit non-zero without a traceback (and so does
#           `--executor ray` without [ray], `dataset export --format hf` without [hf]).
#   all     the wheel with [all]: the same, then the extras' commands get past their imports
#           (view renders a sheet, train reaches its own input check, the Gymnasium env steps).
#   gym029  Gymnasium 0.29 (the last with the `gymnasium.envs` plugin loader) in the bare venv:
#           `import gymnasium; gym.make("mage/Appliance-v0")` with no mage import at all.
#   deepspeed  [deepspeed] into the [all] venv (DeepSpeed builds from its source archive; on CPU
#           with DS_BUILD_OPS=0), then the README's `accelerate launch --config_file
#           configs/accelerate_zero3.yaml -m mage_cli train` gets past "DeepSpeed is not installed"
#           to mage's own argument parsing (`--help`). Needs the `all` stage before it.
#
# Every check logs `wheel-smoke[LABEL]: WHAT ... ok (Ns)`; the first failure prints its output and
# exits 1. Packages come from pip's configured indexes (torch==2.13.0 from the local wheel folder).
# Installs skip byte-compiling (--no-compile): a smoke run imports each module once, and compiling torch
# and transformers was more than half of the [all] install (159 s -> 64 s on the 2-core dev machine).
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
python=${PYTHON:-python}
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=(bare all gym029)
unset PYTHONPATH  # the venvs must see the installed wheel only, never this checkout
export PIP_DISABLE_PIP_VERSION_CHECK=1

work=$(mktemp -d "${TMPDIR:-/tmp}/mage-wheel-smoke.XXXXXX")
trap 'rm -rf "$work"' EXIT
label=build
t0=$SECONDS

log() { echo "wheel-smoke[$label]: $*"; }

fail() {
    log "$1 ... FAILED"
    [ -f "$work/out" ] && sed 's/^/    | /' "$work/out" | tail -40
    exit 1
}

# check WHAT CMD...: run CMD (stdout+stderr to $work/out), log ok with its duration or fail.
check() {
    local what=$1 start=$SECONDS
    shift
    if "$@" >"$work/out" 2>&1; then
        log "$what ... ok ($((SECONDS - start))s)"
    else
        fail "$what"
    fi
}

# expect_missing_extra EXTRA WHAT CMD...: CMD must exit non-zero with exactly one stderr line that
# names `pip install "mage-cli[EXTRA]"`, and no traceback.
expect_missing_extra() {
    local extra=$1 what=$2 start=$SECONDS rc=0
    shift 2
    "$@" >"$work/stdout" 2>"$work/out" || rc=$?
    local lines
    lines=$(grep -c . "$work/out" || true)
    if [ "$rc" -ne 0 ] && [ "$lines" -eq 1 ] && ! grep -q Traceback "$work/out" \
        && grep -qF "pip install \"mage-cli[$extra]\"" "$work/out"; then
        log "$what without [$extra] ... ok: exit $rc, one line: $(cat "$work/out") ($((SECONDS - start))s)"
    else
        log "(exit $rc, $lines stderr line(s))"
        fail "$what without [$extra] should print one line naming the extra"
    fi
}

# --- build -------------------------------------------------------------------------------------
# From the tracked (and not ignored) files only, in a copy: what a clean clone would build.
mkdir -p "$work/src" "$work/dist" "$work/run"
(cd "$repo" && git ls-files -z --cached --others --exclude-standard \
    | while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done \
    | xargs -0 cp --parents -t "$work/src")
check "python -m pip wheel --no-deps" "$python" -m pip wheel -q --no-deps -w "$work/dist" "$work/src"
wheel=$(ls "$work/dist"/mage_cli-*.whl)
log "built $(basename "$wheel")"
check "wheel ships schemas/, templates/ and the bench lock" "$python" - "$wheel" <<'EOF'
import sys, zipfile
names = set(zipfile.ZipFile(sys.argv[1]).namelist())
need = ["mage_cli/_shipped/schemas/hag.schema.json", "mage_cli/_shipped/templates/_common.yaml",
        "mage_cli/_shipped/templates/microwave.yaml", "mage_cli/eval/mage_bench.lock.json"]
missing = [n for n in need if n not in names]
assert not missing, missing
assert not any(n.startswith(("schemas/", "templates/", "tests/")) for n in names), "top-level data outside the package"
EOF

# Inputs a user would have: copies of the shipped example HAGs, in a folder outside the checkout.
cp -r "$repo/examples/hag" "$work/run/hag"
version=$(sed -n 's/^version = "\(.*\)"/\1/p' "$repo/pyproject.toml" | head -1)

# base_checks BIN: what must work with no extras at all.
base_checks() {
    local bin=$1
    cd "$work/run"
    check "mage --help" bash -c "'$bin/mage' --help | grep -q 'Usage: mage'"
    check "mage --version" bash -c "'$bin/mage' --version | grep -qx 'mage $version'"
    check "mage validate hag/*.yaml" bash -c "'$bin/mage' validate hag/*.yaml 2>&1 | grep -q ' 0 problem(s)'"
    check "mage plan | mage sim" bash -o pipefail -c \
        "'$bin/mage' plan hag/microwave.yaml --goal status=finished | '$bin/mage' sim hag/microwave.yaml --goal status=finished"
    check "mage synth-plans hag/microwave.yaml" bash -o pipefail -c \
        "'$bin/mage' synth-plans hag/microwave.yaml --tasks 3 > plans.jsonl && test -s plans.jsonl \
         && '$bin/mage' inject plans.jsonl > closed_loop.jsonl && test -s closed_loop.jsonl"
    check "shipped data is read from site-packages" "$bin/python" -c "
import json, mage_cli.schemas as s, mage_cli.synth.templates as t, mage_cli.eval.bench as b
for p in (s.SCHEMA_DIR, t.TEMPLATE_DIR, b.LOCK):
    assert 'site-packages' in str(p) and p.exists(), p
json.loads(b.LOCK.read_text())"
}

for stage in "${stages[@]}"; do
    label=$stage
    start=$SECONDS
    case $stage in
    bare)
        check "python -m venv (no system site-packages)" "$python" -m venv "$work/bare"
        check "pip install <wheel> (no extras)" "$work/bare/bin/python" -m pip install -q --no-compile "$wheel"
        base_checks "$work/bare/bin"
        expect_missing_extra train "mage train" "$work/bare/bin/mage" train data --out run
        expect_missing_extra sim "mage view" "$work/bare/bin/mage" view hag/microwave.yaml
        expect_missing_extra sim "mage annotate" "$work/bare/bin/mage" annotate hag/microwave.yaml --out annotated
        expect_missing_extra collect "mage collect" "$work/bare/bin/mage" collect hag/microwave.yaml --out collected
        expect_missing_extra review "mage review" "$work/bare/bin/mage" review hag/microwave.yaml --no-browser
        expect_missing_extra ray "mage library generate --executor ray" "$work/bare/bin/mage" library generate \
            --out lib --count 1 --no-manuals --executor ray
        expect_missing_extra hf "mage dataset export --format hf" "$work/bare/bin/mage" dataset export dataset \
            --format hf --out hf
        ;;
    all)
        check "python -m venv (no system site-packages)" "$python" -m venv "$work/all"
        check "pip install <wheel>[all]" "$work/all/bin/python" -m pip install -q --no-compile --find-links "$work/dist" "$wheel[all]"
        base_checks "$work/all/bin"
        check "mage view (pybullet)" bash -c "'$work/all/bin/mage' view hag/microwave.yaml --sheet view.png --size 64 && test -s view.png"
        # A manual with one page as a scan: the wheel's page typer weights and Tesseract's model must be there.
        check "mage collect (page typer, OCR)" bash -c "'$work/all/bin/python' -c \"
from mage_cli.library.variants import build_instance
from mage_cli.library.manual import build_pages
from mage_cli.library.manual.pdf import manual_pdf
from mage_cli.collect.pdf import blank_text_layer
h = build_instance('kettle', 0)
open('kettle.pdf', 'wb').write(blank_text_layer(manual_pdf(build_pages(h), h), {2}))\" \
            && '$work/all/bin/mage' collect kettle.pdf --out collected --dpi 50 > collect.txt && grep -q '^kept .*, 1 OCR' collect.txt \
            && '$work/all/bin/mage' validate collected/*/hag.yaml"
        log "  (mage collect said: $(cut -c1-110 "$work/run/collect.txt"))"
        # Past the torch/transformers imports to train's own check of its input folder.
        check "mage train gets past its imports" bash -c \
            "if '$work/all/bin/mage' train no-such-dataset --out run 2> err.txt; then exit 1; fi; cat err.txt; \
             grep -q . err.txt && ! grep -q -e 'mage-cli\[' -e Traceback err.txt"
        log "  (mage train no-such-dataset said: $(tail -1 "$work/run/err.txt"))"
        # The review page's templates and script must ship in the wheel (package data of mage_cli.review).
        check "mage review's page renders" "$work/all/bin/python" -c "
import yaml
from mage_cli.review.server import create_app
from mage_cli.review.session import ReviewSession
hag = yaml.safe_load(open('hag/microwave.yaml'))
for page in hag['pages']:
    page.pop('file', None); page.pop('text_file', None)
open('review.yaml', 'w').write(yaml.safe_dump(hag))
client = create_app(ReviewSession('review.yaml', by='smoke'), 't').test_client()
assert client.get('/?token=t').status_code == 200 and client.get('/static/review.js?token=t').status_code == 200"
        check "gym.make(\"mage_cli.sim.gym_plugin:mage/Appliance-v0\")" "$work/all/bin/python" -c "
import gymnasium as gym
env = gym.make('mage_cli.sim.gym_plugin:mage/Appliance-v0', size=32)
assert env.reset(seed=0)[0]['image'].shape == (32, 32, 3)"
        check "gymnasium.envs entry point installed" "$work/all/bin/python" -c "
from importlib.metadata import entry_points
assert [ep.value for ep in entry_points(group='gymnasium.envs') if ep.name == 'mage'] == ['mage_cli.sim.gym_plugin:register_envs']"
        ;;
    gym029)
        [ -x "$work/bare/bin/python" ] || { check "python -m venv" "$python" -m venv "$work/bare"
            check "pip install <wheel>" "$work/bare/bin/python" -m pip install -q --no-compile "$wheel"; }
        check "pip install gymnasium==0.29.1 pybullet numpy" "$work/bare/bin/python" -m pip install -q --no-compile \
            "gymnasium==0.29.1" "pybullet==3.2.7" "numpy>=1.24"
        check "import gymnasium; gym.make(\"mage/Appliance-v0\") (plugin loader)" "$work/bare/bin/python" -c "
import sys, gymnasium as gym
env = gym.make('mage/Appliance-v0', size=32)
assert env.reset(seed=0)[0]['image'].shape == (32, 32, 3)
print('gymnasium', gym.__version__)"
        ;;
    deepspeed)
        [ -x "$work/all/bin/python" ] || fail "the deepspeed stage needs the all stage first"
        check "pip install <wheel>[deepspeed] (DS_BUILD_OPS=0)" env DS_BUILD_OPS=0 "$work/all/bin/python" -m pip install -q --no-compile \
            --find-links "$work/dist" "$wheel[deepspeed]"
        check "import deepspeed" "$work/all/bin/python" -c "import deepspeed; print(deepspeed.__version__)"
        # The README's launcher line, with `--help` for the 7B run's arguments (8 processes on CPU),
        # run outside the checkout (with a copy of configs/) so that `-m mage_cli` is the wheel's.
        check "accelerate launch --config_file configs/accelerate_zero3.yaml -m mage_cli train --help" bash -c \
            "cd '$work/run' && cp -r '$repo/configs' . && '$work/all/bin/accelerate' launch --config_file configs/accelerate_zero3.yaml \
             -m mage_cli train --help > '$work/launch.txt' 2>&1; rc=\$?; tail -5 '$work/launch.txt'; \
             ! grep -q 'DeepSpeed is not installed' '$work/launch.txt' && grep -q 'Usage: mage train' '$work/launch.txt' && [ \$rc -eq 0 ]"
        ;;
    *)
        echo "wheel_smoke.sh: unknown stage $stage (bare, all, gym029, deepspeed)" >&2
        exit 2
        ;;
    esac
    log "done in $((SECONDS - start))s"
done
label=total
log "all stages passed in $((SECONDS - t0))s"
