#!/usr/bin/env bash
# Whole output sets under fire (issue 19, docs/reliability.md): `render --views init` re-run
# into the same --out and killed at seeded moments, SIGTERM and SIGKILL in turn. After every
# attempt the folder must be the old complete set (byte for byte) or the new complete set
# (the same files, run.json naming the attempt's seed); a SIGTERMed run leaves no stage
# folder of its own; a SIGKILLed run's stage is removed by the next run that gets that far.
# Usage: tests/integration/output_set_kill.sh BINARY [SEED [ATTEMPTS]]   (from the source root)
set -u
BIN=${1:?usage: output_set_kill.sh ACTIVEMAP_BINARY [SEED [ATTEMPTS]]}
SEED=${2:-19}
ATTEMPTS=${3:-16}
T=$(mktemp -d /tmp/activemap_kill.XXXXXX)
trap 'rm -rf "$T"' EXIT
OUT=$T/views
run() { exec "$BIN" -q render --scene assets/scenes/default.yaml --views init --seed "$1" --out "$OUT"; }
manifest() { (cd "$OUT" 2>/dev/null && find . -type f -exec md5sum {} + | sort -k 2) || echo missing; }
names() { (cd "$OUT" 2>/dev/null && find . -type f | sort) || echo missing; }
seed_of_set() { sed -n 's/^  "seed": "\([0-9]*\)",$/\1/p' "$OUT/run.json" 2>/dev/null; }

start=$(date +%s%N)
(run 1 > /dev/null 2>&1) || { echo "output_set_kill: the first run failed"; exit 1; }
full_ms=$(( ($(date +%s%N) - start) / 1000000 ))
old=$(manifest)
NAMES=$(names)
echo "output_set_kill: a whole run takes $full_ms ms; $(echo "$NAMES" | wc -l) files per set"

RANDOM=$SEED
fail=0; olds=0; news=0
for i in $(seq 1 "$ATTEMPTS"); do
  sig=TERM; [ $((i % 2)) -eq 0 ] && sig=KILL
  delay_ms=$((RANDOM % (full_ms + 300)))  # from at once to after the run's end
  seed=$((100 + i))
  (run "$seed" > /dev/null 2>&1) &  # exec: $! is activemap itself
  pid=$!
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  kill -"$sig" "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  rc=$?
  now=$(manifest)
  if [ "$now" = "$old" ]; then state=old; olds=$((olds + 1))
  elif [ "$(names)" = "$NAMES" ] && [ "$(seed_of_set)" = "$seed" ]; then state=new; news=$((news + 1)); old=$now
  else state=MIXED; fail=1
  fi
  stages=$(cd "$T" && ls -d "views.partial-$pid" "views.partial-$pid.removing" 2>/dev/null | tr '\n' ' ')
  if [ "$sig" = TERM ] && [ -n "$stages" ]; then state="$state, stage left after SIGTERM: $stages"; fail=1; fi
  echo "attempt $i: SIG$sig after $delay_ms ms (exit $rc): $state"
done
# The next whole run removes what SIGKILL left and leaves one complete set.
(run 999 > /dev/null 2>&1) || { echo "output_set_kill: the last run failed"; exit 1; }
left=$(cd "$T" && ls -A | grep -v '^views$' | tr '\n' ' ')
if [ -n "$left" ]; then echo "output_set_kill: left beside the folder after a whole run: $left"; fail=1; fi
if [ "$(names)" != "$NAMES" ] || [ "$(seed_of_set)" != 999 ]; then echo "output_set_kill: the last set is not whole"; fail=1; fi
echo "output_set_kill: $ATTEMPTS attempts: $olds left the old set, $news the new set, $([ $fail -eq 0 ] && echo 'none mixed' || echo FAILED)"
exit $fail
