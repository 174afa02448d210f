#!/usr/bin/env bash
# A sweep and a tiled render through a real Slurm (tools/slurm-local.sh: one node, this
# machine), checked against the same work done in one process: the merged sweep.csv (less its
# time column) and the merged image must be equal bit for bit. One task of the tiled render is
# killed mid-way; the job script's requeue must re-run it and the merge must still complete.
# A band's part is then removed: the merge refuses, and the command it gives (run with a task
# whose part exists too) makes the merge complete again. Last, the node goes down while the
# array runs and comes back: the tasks it ran are requeued and the merge completes. A task is
# killed mid-write while a merge starts, and a task writes onto a full disk.
#
# Usage: tests/cluster/slurm_test.sh MAPRAY SOURCE_DIR KILL_WRITER
# Exit status: 0 passed, 1 failed, 77 skipped (the daemons cannot start here; ctest reports it).
set -euo pipefail

mapray=$1
source_dir=$2
kill_writer=$3  # build/mapray_kill_writer (tests/cluster/kill_writer.cpp)
work=$(mktemp -d "${TMPDIR:-/tmp}/mapray-slurm-test.XXXXXX")
state=$work/cluster

cleanup() {
  "$source_dir/tools/slurm-local.sh" stop "$state" > /dev/null 2>&1 || true
  # Whatever of this cluster is left (a stop cut short), so that the next start finds its
  # ports free.
  pkill -KILL -f -- "$state/" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "FAILED: $*"
  exit 1
}

if ! started=$("$source_dir/tools/slurm-local.sh" start "$state" 2> "$work/start.log"); then
  status=$?
  if [ "$status" -eq 3 ]; then
    echo "SKIPPED: a local Slurm cannot start on this machine: $(tail -n 1 "$work/start.log")"
    exit 77
  fi
  cat "$work/start.log"
  fail "tools/slurm-local.sh start exited with $status"
fi
eval "$started"

# Waits until Slurm job $1 has ended; fails unless it COMPLETED.
wait_for_job() {
  local id=$1 state="" deadline=$((SECONDS + 600))
  while [ "$SECONDS" -lt "$deadline" ]; do
    state=$(scontrol show job "$id" -o 2> /dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1)
    state=${state#JobState=}
    case $state in
      COMPLETED) return 0 ;;
      FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE)
        scontrol show job "$id" || true
        fail "job $id ended $state" ;;
    esac
    sleep 0.5
  done
  fail "job $id still ${state:-unknown} after 600 s"
}

# The merge job's id from `mapray ... --slurm`'s answer.
merge_job() {
  sed -n 's/^slurm: array job \([0-9]*\) (.*), merge job \([0-9]*\) -> .*/\2/p' "$1"
}
array_job() {
  sed -n 's/^slurm: array job \([0-9]*\) (.*/\1/p' "$1"
}

# The CSV less its time columns (time_s, other seconds, and rates and ratios made of them):
# each unit is timed where it ran.
without_time() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) timed[i] = ($i ~ /(_s|_ns_per_query|speedup)$/) }
           { out = ""; for (i = 1; i <= NF; ++i) if (!timed[i]) out = out $i ","; print out }' "$1"
}

cd "$work"

# --- A sweep: 6 configurations and the reference, a task each. ---
sweep_args=(sweep "$source_dir/scenes/shadows/bias.toml" --reference-spp 1
            --set 'render.resolution=[96,72]' --reference-row
            --vary lights.key.shadow.constant_bias=0,0.01,0.1
            --vary lights.key.shadow.resolution=256,512)
"$mapray" "${sweep_args[@]}" -o one-sweep -q
"$mapray" "${sweep_args[@]}" -o slurm-sweep --slurm > sweep-submit.txt
cat sweep-submit.txt
id=$(merge_job sweep-submit.txt)
[ -n "$id" ] || fail "no merge job id in: $(cat sweep-submit.txt)"
wait_for_job "$id"
[ -f slurm-sweep/sweep.csv ] || fail "the merge job wrote no sweep.csv"
if ! diff <(without_time one-sweep/sweep.csv) <(without_time slurm-sweep/sweep.csv); then
  fail "the sweep through Slurm differs from the one-process sweep"
fi
echo "sweep: $(($(wc -l < slurm-sweep/sweep.csv) - 1)) rows equal to the one-process sweep"

# --- A tiled render, one of whose tasks is killed while it renders. ---
render_args=(render "$source_dir/scenes/showcase.toml" --set 'render.resolution=[160,128]'
             --spp 32)
"$mapray" "${render_args[@]}" -o one-frame.exr -q
"$mapray" "${render_args[@]}" -o slurm-frame.exr --slurm --tiles 4 > render-submit.txt
cat render-submit.txt
id=$(merge_job render-submit.txt)
array=$(array_job render-submit.txt)
[ -n "$id" ] && [ -n "$array" ] || fail "no job ids in: $(cat render-submit.txt)"
killed=""
for _ in $(seq 1 600); do
  if pkill -KILL -f -- "--tile 1/4 -o $work/" 2> /dev/null; then
    killed=yes
    break
  fi
  sleep 0.1
done
[ -n "$killed" ] || fail "task 1 was never seen running, so it could not be killed"
echo "render: killed task 1 while it ran"
wait_for_job "$id"
restarts=$(scontrol show job "${array}_1" -o | grep -o 'Restarts=[0-9]*' | cut -d= -f2)
[ "${restarts:-0}" -ge 1 ] || fail "task 1 was not requeued (Restarts=${restarts:-none})"
grep -q "requeued" "slurm-frame.parts/slurm/task-1.log" ||
  fail "task 1's log does not say it was requeued"
cmp one-frame.exr slurm-frame.exr || fail "the merged image differs from the one-process image"
echo "render: task 1 re-ran (Restarts=$restarts); the merged image equals the one-process image"

# --- The same job short of a band: the merge names it, writes nothing, and gives the command
# that runs only the missing tasks; run with a task whose part exists (run twice), the merge
# then gives the one-process image again. ---
rm slurm-frame.exr slurm-frame.parts/tile-2.exr
if "$mapray" merge slurm-frame.parts -o slurm-frame.exr -q 2> merge-short.txt; then
  fail "a merge short of tile 2 succeeded"
fi
[ ! -e slurm-frame.exr ] || fail "a merge short of tile 2 wrote its output"
grep -q "tile 2/4 (every sample)" merge-short.txt || fail "the merge did not name tile 2: $(cat merge-short.txt)"
resubmit=$(sed -n 's/.*to render only them again: \(sbatch --array=2 .*\), then merge again$/\1/p' merge-short.txt)
[ -n "$resubmit" ] || fail "no command to render tile 2 again in: $(cat merge-short.txt)"
resubmit=${resubmit/--array=2/--parsable --array=1,2}
again=$(eval "$resubmit" | cut -d';' -f1)
[ -n "$again" ] || fail "'$resubmit' submitted nothing"
wait_for_job "$again"
"$mapray" merge slurm-frame.parts -o slurm-frame.exr -q || fail "the merge after the resubmission failed"
cmp one-frame.exr slurm-frame.exr || fail "the image merged after a resubmission differs"
echo "render: tasks 1 (again) and 2 resubmitted as the merge said; the merged image is the same"

# --- The node disappears while the array runs (set DOWN, then back): Slurm requeues the
# tasks it was running (the array's --requeue) and the merge still gives the same image. ---
"$mapray" "${render_args[@]}" -o slurm-frame.exr --slurm --tiles 4 > node-submit.txt
id=$(merge_job node-submit.txt)
array=$(array_job node-submit.txt)
[ -n "$id" ] && [ -n "$array" ] || fail "no job ids in: $(cat node-submit.txt)"
node=$(sinfo -h -N -o %N | head -n 1)
running=""
for _ in $(seq 1 600); do
  if squeue -h -j "$array" -t RUNNING | grep -q .; then
    running=yes
    break
  fi
  sleep 0.1
done
[ -n "$running" ] || fail "no task of array $array was seen running"
scontrol update nodename="$node" state=down reason="mapray test: the node disappears"
# Back once its killed tasks are cleaned up (a node still completing them cannot resume; the
# cluster's ReturnToService may bring it back by itself).
back=""
for _ in $(seq 1 120); do
  sleep 0.5
  case $(sinfo -h -n "$node" -o %T) in
    down* | drain*) scontrol update nodename="$node" state=resume 2> /dev/null || true ;;
    *) back=yes; break ;;
  esac
done
[ -n "$back" ] || fail "node $node did not come back: $(sinfo -h -n "$node" -o %T)"
wait_for_job "$id"
requeued=0
for task in 0 1 2 3; do
  restarts=$(scontrol show job "${array}_$task" -o | grep -o 'Restarts=[0-9]*' | cut -d= -f2)
  [ "${restarts:-0}" -ge 1 ] && requeued=$((requeued + 1))
done
[ "$requeued" -ge 1 ] || fail "no task of array $array was requeued when its node went down"
cmp one-frame.exr slurm-frame.exr || fail "the image merged after the node came back differs"
echo "render: node $node went down while array $array ran; $requeued tasks re-ran and the image is the same"
# --- A task killed while it writes its part (SIGKILL after the temporary is created, before its
# rename). A merge started while it waits to run again names the missing band and writes
# nothing; the temporary is never taken for a part; the requeued task and the merge job then give
# the one-process image. ---
write_args=(render "$source_dir/scenes/showcase.toml" --set 'render.resolution=[640,480]' --spp 1)
"$mapray" "${write_args[@]}" -o one-write.exr -q
mkdir -p write-frame.parts
"$kill_writer" "$work/write-frame.parts" 300 > killed.txt &
watcher=$!
for _ in $(seq 1 100); do grep -q watching killed.txt && break; sleep 0.05; done
"$mapray" "${write_args[@]}" -o write-frame.exr --slurm --tiles 2 > write-submit.txt
id=$(merge_job write-submit.txt)
array=$(array_job write-submit.txt)
[ -n "$id" ] && [ -n "$array" ] || fail "no job ids in: $(cat write-submit.txt)"
wait "$watcher" || fail "no task was seen writing its part"
temporary=write-frame.parts/$(tail -n 1 killed.txt)
band=$(basename "$temporary" | sed -n 's/^tile-\([0-9]*\)\..*/\1/p')
[ -f "$temporary" ] || fail "$temporary was renamed before its writer was killed"
# Held once its script has requeued it, so that it runs again only after the merge below.
held=""
for _ in $(seq 1 600); do
  scontrol hold "${array}_$band" 2> /dev/null && held=yes && break
  sleep 0.05
done
[ -n "$held" ] || fail "tile $band's task was never pending again after its kill"
# The other band's part first.
other=write-frame.parts/tile-$((1 - band)).exr
for _ in $(seq 1 600); do [ -f "$other" ] && break; sleep 0.1; done
[ -f "$other" ] || fail "$other was never written"
if "$mapray" merge write-frame.parts -o write-frame.exr -q 2> merge-early.txt; then
  fail "a merge while tile $band was still to be written succeeded"
fi
[ ! -e write-frame.exr ] || fail "a merge while tasks still ran wrote its output"
grep -q "tile $band/2 (every sample)" merge-early.txt ||
  fail "the merge did not name tile $band: $(cat merge-early.txt)"
if grep -q "tmp.exr" merge-early.txt; then
  fail "the merge read the killed writer's temporary: $(cat merge-early.txt)"
fi
echo "render: killed tile $band's writer mid-write; a merge meanwhile named tile $band and wrote nothing"
scontrol release "${array}_$band"
wait_for_job "$id"
[ -f "$temporary" ] || fail "the killed writer's temporary is gone: nothing shows it was ignored"
cmp one-write.exr write-frame.exr || fail "the image merged after a kill mid-write differs"
echo "render: tile $band re-ran; the merge left its temporary alone and gave the one-process image"

# --- A full disk while a part is written: a task of the job above run with its parts folder on
# a 64 KiB file system (a private mount) ends with 1, says why and leaves no part and no
# temporary. Skipped where this machine refuses the mount. ---
cp write-frame.parts/slurm/array.sh full-disk-task.sh
if unshare -m true 2> /dev/null; then
  status=0
  SLURM_ARRAY_TASK_ID=1 SLURM_RESTART_COUNT=99 unshare -m bash -c '
    mount -t tmpfs -o size=64k tmpfs write-frame.parts || exit 77
    bash full-disk-task.sh 2> full-disk.txt
    status=$?
    ls -A write-frame.parts > full-disk-left.txt
    exit "$status"' || status=$?
  if [ "$status" -eq 77 ]; then
    echo "render: full disk not tried: a tmpfs cannot be mounted here"
  else
    [ "$status" -eq 1 ] || fail "a task on a full disk ended with $status, not 1: $(cat full-disk.txt)"
    grep -q "No space left on device" full-disk.txt ||
      fail "a task on a full disk did not say so: $(cat full-disk.txt)"
    [ ! -s full-disk-left.txt ] || fail "a task on a full disk left: $(cat full-disk-left.txt)"
    echo "render: a task on a full disk ended with 1 ($(tail -n 1 full-disk.txt)) and left nothing"
  fi
else
  echo "render: full disk not tried: no private mount namespace here"
fi

# --- A compare whose reference is rendered in 3 bands; the merge job renders the rest. ---
compare_args=(compare "$source_dir/scenes/showcase.toml" --set 'render.resolution=[96,72]'
              --reference-spp 24)
"$mapray" "${compare_args[@]}" -o one-compare -q
"$mapray" "${compare_args[@]}" -o slurm-compare --slurm --tiles 3 > compare-submit.txt
cat compare-submit.txt
id=$(merge_job compare-submit.txt)
[ -n "$id" ] || fail "no merge job id in: $(cat compare-submit.txt)"
wait_for_job "$id"
for file in approx.exr reference.exr error.exr error.png; do
  cmp "one-compare/$file" "slurm-compare/$file" || fail "compare: $file differs from one process's"
done
echo "compare: approx, reference and error images equal to the one-process compare"
echo "PASSED"
