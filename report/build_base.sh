#!/usr/bin/env bash
# The base version for a before/after in one report run (issue 13):
#   bash report/build_base.sh COMMIT [DIR]        (DIR: default target/base/COMMIT)
# Checks COMMIT out into a detached worktree, puts this checkout's harness into it
# (benches/fmu_step.rs, benches/common/, examples/sweep.rs: the same measurement, the base's library),
# builds there the sweep example, the fmu_step bench, the base's own benches/steps.rs (its API is the
# base's: the instruction counts of report/callgrind_split.py) and the default FMU (cargo xtask fmu), and copies
#   DIR/sweep  DIR/fmu_step  DIR/steps  DIR/quatbeam.fmu  DIR/label.txt
# then removes the worktree. Use: bash report/run.sh --targets --base DIR; bash report/run.sh --split --base DIR
# The build shares this checkout's target folder (CARGO_TARGET_DIR, default ./target; BASE_TARGET_DIR
# overrides it): the dependencies are compiled once. The base's quatbeam replaces this checkout's in that
# folder (cargo rebuilds it at this checkout's next build), and the uplifted files
# (target/release/examples/sweep, target/fmu/quatbeam.fmu) are the base's until this checkout's next
# cargo build / cargo xtask fmu, which the report runs first. A base whose workspace crates have changed
# since (4ed6e1b's quatbeam-scene) needs a folder of its own (BASE_TARGET_DIR=/tmp/basetarget): in the
# shared one cargo builds it against this checkout's crate and fails. After a base build in the shared
# folder, `touch build.rs` before this checkout's next build: the build script's output (the default
# scene's path) may still be the base's.
set -euo pipefail
cd "$(dirname "$0")/.."
commit=${1:?usage: bash report/build_base.sh COMMIT [DIR]}
full=$(git rev-parse --verify "$commit^{commit}")
short=$(git rev-parse --short "$full")
dir=${2:-target/base/$short}
src=$(pwd)/target/base/src-$short
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
if [ -e "$src" ]; then
  git worktree remove --force "$src" 2>/dev/null || rm -rf "$src"
fi
git worktree add --detach "$src" "$full"
export CARGO_TARGET_DIR=${BASE_TARGET_DIR:-${CARGO_TARGET_DIR:-$(pwd)/target}}
cleanup() { git worktree remove --force "$src" 2>/dev/null || rm -rf "$src"; git worktree prune; }
trap cleanup EXIT
cp benches/fmu_step.rs "$src/benches/fmu_step.rs"
rm -rf "$src/benches/common" && cp -r benches/common "$src/benches/common"
cp examples/sweep.rs "$src/examples/sweep.rs"
if ! git grep -q "pub factorisations" "$full" -- src/simulation.rs src/simulation; then
  # a base from before modified Newton (ac33462): StepStats has no factorisations; its default is
  # full Newton, one factorisation per iteration (report/callgrind_split.py counts the calls of factor)
  sed -i 's/\bst\.factorisations\b/st.iterations/' "$src/examples/sweep.rs" "$src/benches/fmu_step.rs"
fi
(
  cd "$src"
  cargo build --release --example sweep
  cp "$CARGO_TARGET_DIR/release/examples/sweep" "$dir/sweep"
  bench_exe() {
    cargo bench --bench "$1" --no-run --message-format=json 2>/dev/null |
      python3 -c 'import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("target", {}).get("name") == sys.argv[1] and m.get("executable"):
        print(m["executable"])' "$1"
  }
  bench=$(bench_exe fmu_step)
  cp "$bench" "$dir/fmu_step"
  steps=$(bench_exe steps)
  cp "$steps" "$dir/steps"
  cargo xtask fmu
  cp "$CARGO_TARGET_DIR/fmu/quatbeam.fmu" "$dir/quatbeam.fmu"
)
echo "$short ($(git log -1 --format=%cs "$full"), the harness of $(git rev-parse --short HEAD))" > "$dir/label.txt"
echo "base version in $dir: $(cat "$dir/label.txt")"
