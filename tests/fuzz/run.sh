#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the libFuzzer harnesses listed in tests/fuzz/harnesses (built by `-DHODT_FUZZ=ON`, clang)
# on their seed corpora, one after the other.
#   tests/fuzz/run.sh BUILD --runs ci|N [NAME...]   a fixed number of executions each (seed 1)
#   tests/fuzz/run.sh BUILD --seconds S [NAME...]   S seconds each
# Corpora grow in BUILD/fuzz/corpus/NAME (kept from run to run). A finding (a crash, a sanitizer
# report, a hang of more than 20 s, an exception that is not an InputError, a failed check) is
# saved in BUILD/fuzz/findings/NAME/ and makes the script fail; reproduce it with
# `BUILD/tests/fuzz/fuzz_NAME FILE`. Prints each harness's executions and final coverage.
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "$1" && pwd)"
mode="$2" amount="$3"
shift 3
case "$mode" in --runs | --seconds) ;; *) echo "usage: $0 BUILD --runs ci|N | --seconds S [NAME...]" >&2; exit 2 ;; esac
work="$build/fuzz"
mkdir -p "$work"
failed=()
summary=()
while read -r name dict max_len ci_runs seeds; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  if (($# > 0)) && [[ " $* " != *" $name "* ]]; then continue; fi
  bin="$build/tests/fuzz/fuzz_$name"
  [[ -x "$bin" ]] || { echo "fuzz: $bin is not built" >&2; exit 2; }
  # The seed corpus, made afresh from the source tree.
  seed="$work/seed/$name"
  rm -rf "$seed"
  mkdir -p "$seed" "$work/corpus/$name" "$work/findings/$name"
  i=0
  for spec in $seeds; do
    prefix="" pairs=0 glob="$spec"
    if [[ "$spec" == %%* ]]; then pairs=1 glob="${spec#%%}"; fi
    if [[ "$spec" == *+* ]]; then prefix="${spec%%+*}" glob="${spec#*+}"; fi
    for f in "$src"/$glob; do
      [[ -f "$f" ]] || continue
      i=$((i + 1))
      if ((pairs)); then
        [[ -f "${f%.*}.node" ]] || continue
        { cat "${f%.*}.node"; printf '\n%%%%\n'; cat "$f"; } > "$seed/$i"
      else
        { printf '%s' "$prefix"; cat "$f"; } > "$seed/$i"
      fi
    done
  done
  cat "$src/tests/fuzz/dict/numbers.dict" "$src/tests/fuzz/dict/$dict.dict" > "$work/$name.dict"
  if [[ "$mode" == --runs ]]; then
    runs="$amount"
    [[ "$runs" == ci ]] && runs="$ci_runs"
    limit=(-runs="$runs" -seed=1)
  else
    limit=(-max_total_time="$amount")
  fi
  echo "fuzz: $name (${limit[*]})"
  log="$work/$name.log"
  start=$SECONDS
  status=0
  "$bin" "${limit[@]}" -max_len="$max_len" -timeout=20 -rss_limit_mb=2560 \
    -dict="$work/$name.dict" -artifact_prefix="$work/findings/$name/" -print_final_stats=1 \
    "$work/corpus/$name" "$seed" > "$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1)
  line="$name: ${execs:-?} executions in $((SECONDS - start)) s, ${cov:-no coverage line}"
  summary+=("$line")
  if ((status != 0)); then
    failed+=("$name")
    echo "fuzz: $name FAILED (exit $status); the end of $log:" >&2
    tail -40 "$log" >&2
  fi
done < "$src/tests/fuzz/harnesses"
printf '%s\n' "${summary[@]}"
if ((${#failed[@]} > 0)); then
  echo "fuzz: findings in: ${failed[*]} (inputs in $work/findings/)" >&2
  exit 1
fi
