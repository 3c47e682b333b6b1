#!/bin/bash
# tools/sweep --campaign on a two-run campaign of the quick-start suspension
# (short runs): --dry-run runs nothing but its probe; a run records each
# summary and the table in the results folder; a second call, with the
# scratch runs gone, resumes from the committed summaries without rerunning
# them; --commit commits a newly completed run. Every shipped campaign lists
# its runs and passes oobleck check.
# Usage: test_campaign.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1 bin=$2
out=$bin/test-scratch/campaign
rm -rf "$out" && mkdir -p "$out/campaigns"
scenario=$(realpath --relative-to="$out/campaigns" "$src/scenarios/quickstart.yaml")
cat > "$out/campaigns/tiny.yaml" <<YAML
description: two critical loads, short runs
scenario: $scenario
variant: stokes_drag
set:
  modules.critical_load.force: [1e-9 N, 1e-10 N]
fixed:
  run: {steps: 30}
  modules.observers.discard_strain: 0
results: ../results
YAML
sweep=("$src/tools/sweep" --campaign "$out/campaigns/tiny.yaml" --oobleck "$bin/oobleck" --out "$out/scratch" --jobs 2)
"${sweep[@]}" --dry-run --probe-seconds 3 > "$out/dry.log"
grep -q "2 runs of" "$out/dry.log"
grep -q "pending    force=1e-9N" "$out/dry.log"
grep -q "estimate: 2 pending runs" "$out/dry.log"
test ! -e "$out/results"                                    # the dry run records nothing
test -z "$(ls -A "$out/scratch" 2>/dev/null)"               # and leaves no run behind
"${sweep[@]}" > "$out/run.log"
test -s "$out/results/force=1e-9N.summary.json" && test -s "$out/results/force=1e-10N.summary.json"
test "$(wc -l < "$out/results/tiny.csv")" -eq 3
grep -q '"variant": "stokes_drag"' "$out/results/force=1e-10N.summary.json"
rm -rf "$out/scratch"
"${sweep[@]}" > "$out/resume.log"
grep -q "2 of 2 runs complete" "$out/resume.log"
test ! -e "$out/scratch/force=1e-9N"                        # nothing ran again
"${sweep[@]}" --dry-run --probe-seconds 3 > "$out/dry2.log"
grep -q "committed  force=1e-10N" "$out/dry2.log"
# --commit: a run completed anew is committed with the table.
git -C "$out/results" init -q
git -C "$out/results" -c user.name=t -c user.email=t@t commit -q --allow-empty -m start
rm "$out/results/force=1e-9N.summary.json"
GIT_AUTHOR_NAME=t GIT_AUTHOR_EMAIL=t@t GIT_COMMITTER_NAME=t GIT_COMMITTER_EMAIL=t@t "${sweep[@]}" --commit > /dev/null
git -C "$out/results" log --format=%s > "$out/git.log"
git -C "$out/results" ls-files >> "$out/git.log"
grep -q "campaign tiny: force=1e-9N (2 of 2 runs)" "$out/git.log"
grep -q "tiny.csv" "$out/git.log"
# The shipped campaigns parse, list their runs and pass oobleck check.
for c in "$src"/scenarios/paper/campaigns/*.yaml; do
  "$src/tools/sweep" --campaign "$c" --oobleck "$bin/oobleck" --out "$out/shipped" --dry-run --probe-seconds 0 \
      > "$out/shipped.log"
  grep -q " runs of scenarios/paper/" "$out/shipped.log"
done
# A campaign with an unknown key is refused with exit 2.
printf 'scenario: %s\nset: {run.steps: [1]}\nsweep: 1\n' "$scenario" > "$out/campaigns/bad.yaml"
set +e
"$src/tools/sweep" --campaign "$out/campaigns/bad.yaml" --oobleck "$bin/oobleck" 2> "$out/bad.log"
status=$?
set -e
test $status -eq 2 && grep -q "unknown key 'sweep'" "$out/bad.log"
echo "campaign: ok"
