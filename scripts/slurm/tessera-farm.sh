#!/usr/bin/env bash
# Renders one frame on a Slurm cluster: an `sbatch --array=0-(N-1)` of partial renders (each
# `tessera render --sample-part K/N` or `--region-part K/N`), a retry job that resubmits the
# array tasks that failed, and a merge job (`--dependency=afterok` on the retry job) that runs
# `tessera merge` into the final EXR, bit-identical to a single `tessera render` of the scene.
#
#   scripts/slurm/tessera-farm.sh SCENE --jobs N [-o OUT.exr] [--spp S]
#       [--split samples|regions] [--retries R] [--tessera BIN] [--work DIR]
#       [--sbatch-args "ARGS"] [--wait] [-- RENDER_ARGS...]
#
# --jobs N        array tasks (parts); --split samples (default): each takes spp/N samples of
#                 every pixel; regions: each takes a band of rows
# -o OUT.exr      the merged image (default SCENE's stem .exr in the current directory)
# --spp S         samples per pixel (else the scene's)
# --retries R     rounds of resubmitting failed tasks (default 2)
# --tessera BIN   the tessera binary, a path every node sees (default: `tessera` on PATH)
# --work DIR      parts, job scripts and logs (default OUT.farm/), on storage every node sees
# --sbatch-args   extra sbatch options for every job (partition, account, time limit, ...)
# --wait          wait for the merge job and exit with its status
# RENDER_ARGS     more `tessera render` options (--resolution, --seed, ...), the same for all
#
# A task that is stopped (SIGTERM at the job's time limit, preemption) writes its part so far,
# which is also its resume state; the retry resumes it with `tessera render --resume`, so work
# done is kept. docs/scale-out.md explains the design and how it maps onto other schedulers.
# Testing hook: TESSERA_FARM_FAIL_ONCE=K makes the first attempt of task K fail (exit 1).
set -euo pipefail

usage() { sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-2}"; }

scene=""; jobs=""; out=""; spp=""; split=samples; retries=2; tessera=tessera; work=""
sbatch_args=""; wait_merge=0; render_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    -o|--output) out=$2; shift 2 ;;
    --spp) spp=$2; shift 2 ;;
    --split) split=$2; shift 2 ;;
    --retries) retries=$2; shift 2 ;;
    --tessera) tessera=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --sbatch-args) sbatch_args=$2; shift 2 ;;
    --wait) wait_merge=1; shift ;;
    -h|--help) usage 0 ;;
    --) shift; render_args=("$@"); break ;;
    -*) echo "tessera-farm: unknown option $1" >&2; usage ;;
    *) if [ -n "$scene" ]; then echo "tessera-farm: more than one scene" >&2; usage; fi
       scene=$1; shift ;;
  esac
done
if [ -z "$scene" ] || [ -z "$jobs" ]; then usage; fi
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "tessera-farm: --jobs: expected N >= 1" >&2; exit 2; }
case "$split" in samples) part_option=--sample-part ;; regions) part_option=--region-part ;;
  *) echo "tessera-farm: --split: samples or regions" >&2; exit 2 ;; esac
[ -f "$scene" ] || { echo "tessera-farm: $scene: scene file not found" >&2; exit 2; }
command -v sbatch >/dev/null || { echo "tessera-farm: sbatch not found (Slurm)" >&2; exit 2; }

scene=$(realpath "$scene")
[ -n "$out" ] || out=$(basename "${scene%.*}").exr
out=$(realpath -m "$out")
[ -n "$work" ] || work=${out%.*}.farm
mkdir -p "$work"
work=$(realpath "$work")
if [[ "$tessera" == */* ]]; then tessera=$(realpath "$tessera"); fi
render=("$scene" -q)
[ -z "$spp" ] || render+=(--spp "$spp")
render+=("${render_args[@]}")

# One task: part K, resumed from what an earlier attempt left; "part-K.ok" marks it complete.
cat >"$work/task.sh" <<EOF
#!/usr/bin/env bash
# Array task of tessera-farm.sh: renders part \$SLURM_ARRAY_TASK_ID of $jobs.
set -uo pipefail
k=\$SLURM_ARRAY_TASK_ID
part="$work/part-\$k.exr"
echo "task \$k (job \$SLURM_JOB_ID) on \$(hostname)"
if [ "\${TESSERA_FARM_FAIL_ONCE:-}" = "\$k" ] && [ ! -e "$work/injected-\$k" ]; then
  touch "$work/injected-\$k"
  echo "task \$k: injected failure (TESSERA_FARM_FAIL_ONCE)" >&2
  exit 1
fi
if [ -e "\$part" ]; then
  $(printf '%q' "$tessera") render --resume "\$part" -q
else
  $(printf '%q ' "$tessera" render "${render[@]}") $part_option "\$k/$jobs" -o "\$part"
fi
status=\$?
[ \$status -eq 0 ] && touch "\$part.ok"
exit \$status
EOF

# The retry job: after the array (afterany), resubmits the tasks without "part-K.ok" and waits
# for them (sbatch --wait), up to R rounds; exits 0 once every part is complete.
cat >"$work/retry.sh" <<EOF
#!/usr/bin/env bash
# Retry job of tessera-farm.sh: resubmits failed array tasks.
set -uo pipefail
for round in \$(seq 0 $retries); do
  missing=()
  for k in \$(seq 0 $((jobs - 1))); do [ -e "$work/part-\$k.exr.ok" ] || missing+=("\$k"); done
  if [ \${#missing[@]} -eq 0 ]; then echo "all $jobs parts complete"; exit 0; fi
  [ "\$round" -lt $retries ] || break
  list=\$(IFS=,; echo "\${missing[*]}")
  echo "round \$((round + 1)): resubmitting tasks \$list"
  sbatch --wait --array="\$list" --job-name=tessera-retry $sbatch_args \\
    --output="$work/task-%a-retry.log" "$work/task.sh" || true
done
echo "parts still missing after $retries retries: \${missing[*]}" >&2
exit 1
EOF

parts=()
for k in $(seq 0 $((jobs - 1))); do parts+=("$work/part-$k.exr"); done
cat >"$work/merge.sh" <<EOF
#!/usr/bin/env bash
# Merge job of tessera-farm.sh.
exec $(printf '%q ' "$tessera" merge "${parts[@]}" -o "$out")
EOF
chmod +x "$work/task.sh" "$work/retry.sh" "$work/merge.sh"
rm -f "$work"/part-*.ok "$work"/injected-*

read -r -a sbargs <<<"$sbatch_args"
array=$(sbatch --parsable --array=0-$((jobs - 1)) --job-name=tessera-part "${sbargs[@]}" \
  --output="$work/task-%a.log" "$work/task.sh")
array=${array%%;*}
retry=$(sbatch --parsable --dependency=afterany:"$array" --job-name=tessera-retry \
  "${sbargs[@]}" --output="$work/retry.log" "$work/retry.sh")
retry=${retry%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$retry" --kill-on-invalid-dep=yes \
  --job-name=tessera-merge "${sbargs[@]}" --output="$work/merge.log" "$work/merge.sh")
merge=${merge%%;*}
echo "tessera-farm: array $array ($jobs parts, split by $split), retry $retry, merge $merge"
echo "tessera-farm: parts and logs in $work; the image will be $out"
if [ "$wait_merge" = 1 ]; then
  while squeue -h -j "$array,$retry,$merge" 2>/dev/null | grep -q .; do sleep 1; done
  state=$(sacct -n -X -j "$merge" -o State 2>/dev/null | head -1 | tr -d ' ' || true)
  if [ -f "$out" ] && grep -q "merged" "$work/merge.log" 2>/dev/null; then
    echo "tessera-farm: merged into $out"
    exit 0
  fi
  echo "tessera-farm: the merge did not complete ${state:+($state)}; see $work/*.log" >&2
  exit 1
fi
