#!/bin/sh
# Checkpoints and --resume of a 3D-0D run (six 1-ms steps on the 10 mm mesh):
#  1. a reference run with a checkpoint every 2 steps;
#  2. a crash after the checkpoint of step 2 (its folder with the later
#     checkpoints and the records removed), resumed: traces.csv,
#     wall_traces.csv, final_state.json and the saved states (surface VTUs)
#     byte for byte as the reference, which heartloop render draws again;
#     another scene, or a checkpoint of an older format, refused;
#  3. (RANKS > 1) the reference as the 1-rank reference, within 1e-6;
#     (RANKS = 1) SIGTERM during the run: the step finishes, a checkpoint is
#     written, exit 3; resumed with the command the message prints (the
#     run's --set included): the rows up to the interrupt byte for byte,
#     the later ones within 1e-6 (the resumed run sets up fresh
#     preconditioners where the uninterrupted one kept its own).
#   sh checkpoint_resume.sh HEARTLOOP WORK RANKS
set -u
heartloop=$1 work=$2 ranks=$3
fail() { echo "checkpoint_resume: $*" >&2; exit 1; }
# close_traces A B TOLERANCE WHAT: every value of two traces.csv within
# TOLERANCE relative (absolute below 1); prints the largest difference.
close_traces() {
  awk -F, -v tolerance="$3" -v what="$4" '
    NR == FNR { for (i = 1; i <= NF; ++i) a[FNR, i] = $i; n = FNR; next }
    FNR > 1 {
      for (i = 1; i <= NF; ++i) {
        d = a[FNR, i] - $i; if (d < 0) d = -d
        s = a[FNR, i]; if (s < 0) s = -s; if (s < 1) s = 1
        if (d > tolerance * s) { printf "row %d column %d: %s vs %s\n", FNR, i, a[FNR, i], $i; bad = 1 }
        if (d / s > worst) worst = d / s
      }
    }
    END { if (FNR != n) { print "row counts differ"; bad = 1 }
          printf "largest relative difference %s: %g\n", what, worst; exit bad }' "$1" "$2"
}
rm -rf "$work"; mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
launch=""
[ "$ranks" -gt 1 ] && launch="mpirun -np $ranks --oversubscribe"
scene=scenes/electromechanics.prm
set -- --set "coupling/duration=0.006" --set "coupling/ep refinements=0" \
       --set "ep run/prepacing beats=0" --set "coupling/frames=false" \
       --set "coupling/inflation steps=1" --set "geometry/mesh size=10" \
       --set "mechanics/newton/linear solver=amg" \
       --set "coupling/reference configuration/recover=false" \
       --set "coupling/output interval=0.001"

# 1. Reference.
$launch "$heartloop" run $scene --out "$work/reference" "$@" \
  --set "coupling/checkpoint interval=0.002" --set "coupling/checkpoints kept=3" \
  > "$work/reference.log" 2>&1 || fail "reference run failed: $(tail -3 "$work/reference.log")"
[ -f "$work/reference/checkpoints/step_000002/run.json" ] || fail "no checkpoint at step 2"

# 2. Crash after step 2's checkpoint; resume.
cp -r "$work/reference" "$work/crashed"
rm -rf "$work/crashed/checkpoints/step_000004" "$work/crashed/checkpoints/step_000006"
rm -f "$work/crashed/traces.csv" "$work/crashed/wall_traces.csv" "$work/crashed/final_state.json"
echo step_000002 > "$work/crashed/checkpoints/latest"
# Another model: refused, naming the entry; nothing changes in the folder.
$launch "$heartloop" run $scene --resume "$work/crashed" "$@" --set "coupling/substeps=5" \
  > "$work/other_scene.log" 2>&1
code=$?
[ $code -eq 2 ] || fail "resuming with another scene: exit $code (expected 2)"
grep -q "entry 'coupling/substeps': is 5 here but 10 in the checkpoint" "$work/other_scene.log" \
  || fail "resuming with another scene: $(cat "$work/other_scene.log")"
[ ! -f "$work/crashed/traces.csv" ] || fail "resuming with another scene wrote traces.csv"
# A checkpoint of another format (an older heartloop): refused, naming it.
cp -r "$work/crashed" "$work/old_format"
sed -i 's/"format": *[0-9]*/"format": 1/' "$work/old_format/checkpoints/step_000002/run.json"
$launch "$heartloop" run $scene --resume "$work/old_format" "$@" \
  > "$work/old_format.log" 2>&1
code=$?
[ $code -eq 2 ] || fail "resuming an old-format checkpoint: exit $code (expected 2)"
grep -q "run.json: written by another version of heartloop (checkpoint format 1, this one reads 2)" \
  "$work/old_format.log" || fail "resuming an old-format checkpoint: $(cat "$work/old_format.log")"
$launch "$heartloop" run $scene --resume "$work/crashed" "$@" \
  --set "coupling/checkpoint interval=0.002" --set "coupling/checkpoints kept=3" \
  > "$work/crashed.log" 2>&1 || fail "resumed run failed: $(tail -3 "$work/crashed.log")"
grep -q "resuming from .*step_000002" "$work/crashed.log" || fail "no 'resuming from' message"
for file in traces.csv wall_traces.csv final_state.json; do
  cmp -s "$work/reference/$file" "$work/crashed/$file" || fail "$file differs after resuming from step 2"
done
echo "resumed from step 2: traces.csv, wall_traces.csv, final_state.json identical"
# The saved states too (those after step 2 were written by the resumed run),
# and heartloop render reads them back.
n=0
for file in "$work"/reference/vtu/*_surface_*.vtu; do
  cmp -s "$file" "$work/crashed/vtu/$(basename "$file")" || fail "$(basename "$file") differs after resuming"
  n=$((n + 1))
done
[ $n -eq 14 ] || fail "expected 14 saved-state surfaces (7 outputs), found $n"
"$heartloop" render "$work/reference" --field S_ff --out "$work/rendered" > "$work/render.log" 2>&1 \
  || fail "heartloop render of the $ranks-rank run failed: $(tail -3 "$work/render.log")"
[ -f "$work/rendered/S_ff_0006.png" ] || fail "heartloop render wrote no S_ff_0006.png"
echo "saved states identical after resuming; rendered again from the $ranks-rank run"

# On N ranks the run is the 1-rank run (cli.checkpoint_resume_np1's
# reference) but for the rounding the partition brings (AMG on other
# subdomains, sums in another order).
if [ "$ranks" -gt 1 ]; then
  one_rank="$(dirname "$work")/checkpoint_np1/reference/traces.csv"
  [ -f "$one_rank" ] || fail "no 1-rank reference: $one_rank"
  close_traces "$one_rank" "$work/reference/traces.csv" 1e-6 "from the 1-rank run" \
    || fail "the $ranks-rank run differs from the 1-rank run"
  exit 0
fi

# 3. SIGTERM while it runs.
"$heartloop" run $scene --out "$work/signalled" "$@" --set "coupling/checkpoint interval=0" \
  > "$work/signalled.log" 2>&1 &
pid=$!
waited=0
while [ ! -f "$work/signalled/vtu/mechanics_0001.vtu" ]; do
  sleep 0.2; waited=$((waited + 1))
  [ $waited -lt 1500 ] || { kill -9 $pid; fail "the run made no step in 300 s"; }
  kill -0 $pid 2>/dev/null || fail "the run ended before the signal: $(tail -3 "$work/signalled.log")"
done
kill -TERM $pid
wait $pid; code=$?
[ $code -eq 3 ] || fail "exit $code after SIGTERM (expected 3): $(tail -3 "$work/signalled.log")"
grep -q "interrupted (signal 15) at t = .*--resume" "$work/signalled.log" || fail "no interrupt message"
stopped=$(cat "$work/signalled/checkpoints/latest") || fail "no checkpoint after SIGTERM"
rows=$(wc -l < "$work/signalled/traces.csv")
# The command the message prints, run as printed (its --set included).
resume=$(sed -n 's/.*; continue with: heartloop run //p' "$work/signalled.log")
case "$resume" in
  *"--set 'coupling/checkpoint interval=0' --resume "*) ;;
  *) fail "the printed resume command lacks the run's --set: $resume" ;;
esac
eval "\"\$heartloop\" run $resume" \
  > "$work/resumed.log" 2>&1 || fail "resume after SIGTERM failed: $(tail -3 "$work/resumed.log")"
head -n "$rows" "$work/reference/traces.csv" > "$work/a.csv"
head -n "$rows" "$work/signalled/traces.csv" > "$work/b.csv"
cmp -s "$work/a.csv" "$work/b.csv" || fail "rows before the interrupt differ"
close_traces "$work/reference/traces.csv" "$work/signalled/traces.csv" 1e-6 \
  "after the interrupt" || fail "traces differ after the interrupt"
echo "SIGTERM after $stopped ($((rows - 1)) samples), resumed to the end"
