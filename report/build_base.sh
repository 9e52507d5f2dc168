#!/usr/bin/env bash
# The base version for a before/after in one report run (issue 13):
#   bash report/build_base.sh COMMIT [DIR]        (DIR: default target/base/COMMIT)
# Checks COMMIT out into a detached worktree, puts this checkout's harness into it
# (benches/fmu_step.rs, benches/common/, examples/sweep.rs: the same measurement, the base's library),
# builds there the sweep example, the fmu_step bench and the default FMU (cargo xtask fmu), and copies
#   DIR/sweep  DIR/fmu_step  DIR/quatbeam.fmu  DIR/label.txt
# then removes the worktree and its build folder. Use: bash report/run.sh --targets --base DIR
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
cleanup() { git worktree remove --force "$src" 2>/dev/null || rm -rf "$src"; git worktree prune; }
trap cleanup EXIT
cp benches/fmu_step.rs "$src/benches/fmu_step.rs"
rm -rf "$src/benches/common" && cp -r benches/common "$src/benches/common"
cp examples/sweep.rs "$src/examples/sweep.rs"
(
  cd "$src"
  cargo build --release --example sweep
  cp target/release/examples/sweep "$dir/sweep"
  bench=$(cargo bench --bench fmu_step --no-run --message-format=json 2>/dev/null |
    python3 -c 'import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("target", {}).get("name") == "fmu_step" and m.get("executable"):
        print(m["executable"])')
  cp "$bench" "$dir/fmu_step"
  cargo xtask fmu
  cp target/fmu/quatbeam.fmu "$dir/quatbeam.fmu"
)
echo "$short ($(git log -1 --format=%cs "$full"), the harness of $(git rev-parse --short HEAD))" > "$dir/label.txt"
echo "base version in $dir: $(cat "$dir/label.txt")"
