# What fuzz/run (the short runs) and fuzz/campaign (the long ones) share, sourced by both: the
# targets (one per fuzz/corpus/<target>/), the folders and libFuzzer options of one run of a target,
# and the excerpt of a failed run's log.
#   source "$(dirname "${BASH_SOURCE[0]}")/targets.bash"
fuzz=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
available=$(cd "$fuzz/corpus" && echo *)

# Exits with the usage code (3, as railvv's own: harness/exit_codes.hpp) when BUILD has no
# executable for TARGET.
fuzz_check_target() {
  if [[ ! -x "$1/fuzz/fuzz_$2" ]]; then
    echo "railvv fuzz: no target '$2'; targets: $available" >&2
    exit 3
  fi
}

# fuzz_setup BUILD TARGET: sets `exe`, `corpus` (where the run adds its finds), `log`, `options`
# (the libFuzzer options every run takes) and `dirs` (the corpus folders: the finds, the seeds, the
# past findings' inputs, which every run replays). A crashing input goes to
# BUILD/fuzz-artifacts/TARGET/.
fuzz_setup() {
  local artifacts="$1/fuzz-artifacts/$2/"
  exe="$1/fuzz/fuzz_$2" corpus="$1/fuzz-corpus/$2" log="$1/fuzz-logs/$2.log"
  mkdir -p "$corpus" "$artifacts" "${log%/*}"
  options=(-timeout=10 -print_final_stats=1 -artifact_prefix="$artifacts")
  dirs=("$corpus" "$fuzz/corpus/$2")
  [[ -d "$fuzz/findings/$2" ]] && dirs+=("$fuzz/findings/$2")
}

# What failed in the run logged in LOG (the report and where the input went), on stderr.
fuzz_failure() {
  grep -E -m1 -A12 'terminate called|^==[0-9]+==ERROR|runtime error|ERROR: libFuzzer|deadly signal|timeout after' "$1" | cut -c1-200 | sed 's/^/  /' >&2
  grep -E 'Test unit written to|^artifact_prefix' "$1" | cut -c1-200 | sed 's/^/  /' >&2
}
