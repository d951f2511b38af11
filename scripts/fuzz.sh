#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz (issue 7), in one of two modes:
#
#   scripts/fuzz.sh [--seconds N] [--seed S] [TARGET...]   exploration (developers): builds build-asan/ (clang,
#                                                            ASan+UBSan) and fuzzes each target for N seconds
#                                                            (default 40) from a random seed (S, default 0 =
#                                                            a new one each run), the corpus kept between runs
#   scripts/fuzz.sh --fuzzer BINARY --work DIR --runs N [--seed S] TARGET
#                                                            what ctest runs (label "fuzz"): exactly N executions
#                                                            from seed S (default 1), from a corpus made afresh
#                                                            in DIR, binary already built
#
# TARGET is gltf, image or hdr (default: all three). The corpus a run starts from, in DIR/TARGET/corpus: the
# committed seeds (tests/fuzz/corpus/TARGET), the committed regressions (tests/fuzz/regressions/TARGET) and the
# small files of the matching kind in ../shared/assets when it is there. libFuzzer first executes every one of
# them, then mutates. A crash, hang, leak or out-of-memory ends with exit status 1 and the input saved in
# DIR/TARGET/artifacts; commit it as tests/fuzz/regressions/TARGET/<name> and the unit test
# FuzzRegressions.ReplayCommittedInputs replays it on every `make test`.
#
# Why two modes: a run bounded by time explores as many inputs as the machine manages, so two machines test
# different inputs and a busy CI machine could fail what an idle one passed. With --runs the same seed, corpus
# and binary give the same inputs on every machine, so `make test` has one verdict everywhere; time-bounded,
# random-seed exploration is for finding new problems, here.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=40
runs=""
seed=""
fuzzer=""
work=""
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --fuzzer) fuzzer="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    gltf|image|hdr) targets+=("$1"); shift ;;
    *) echo "fuzz.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#targets[@]} -eq 0 ] && targets=(gltf image hdr)
if [ -n "$fuzzer" ] && [ ${#targets[@]} -ne 1 ]; then
  echo "fuzz.sh: --fuzzer runs exactly one target" >&2
  exit 2
fi
if [ -n "$runs" ]; then
  [ -z "$seed" ] && seed=1
  [ "$seed" = 0 ] && { echo "fuzz.sh: --runs needs a fixed --seed (not 0)" >&2; exit 2; }
  budget=(-runs="$runs")
  hang_seconds=60  # a hang, not a slow machine: no input of a fixed run comes near it
else
  [ -z "$seed" ] && seed=0
  budget=(-max_total_time="$seconds")
  hang_seconds=10
fi

build="$root/build-asan"
if [ -z "$fuzzer" ]; then
  make -C "$root" --no-print-directory sanitize-build  # the same configuration `make test` uses
fi
[ -z "$work" ] && work="$build/fuzz-work"
shared="$root/../shared/assets"

# Small files of one kind from ../shared/assets (reference renders and screenshots are images too).
seed_files() {
  local kind="$1"
  [ -d "$shared" ] || return 0
  case "$kind" in
    gltf) find "$shared" -type f \( -name '*.glb' -o -name '*.gltf' \) -size -128k ;;
    image) find "$shared" -type f \( -name '*.png' -o -name '*.jpg' -o -name '*.jpeg' -o -name '*.webp' \) -size -48k ;;
    # The Poly Haven files are 1.5 MB each: too slow per input. The committed seeds are small ones.
    hdr) find "$shared" -type f -name '*.hdr' -size -128k ;;
  esac | sort | head -n 300
}

status=0
for target in "${targets[@]}"; do
  binary="${fuzzer:-$build/tests/fuzz/fuzz_$target}"
  corpus="$work/$target/corpus"
  artifacts="$work/$target/artifacts"
  # A fixed run starts from exactly the committed and shared inputs, never from what earlier runs added.
  [ -n "$runs" ] && rm -rf "$corpus"
  mkdir -p "$corpus" "$artifacts"
  for directory in "$root/tests/fuzz/corpus/$target" "$root/tests/fuzz/regressions/$target"; do
    [ -d "$directory" ] && find "$directory" -type f ! -name '*.md' -exec cp -f {} "$corpus/" \;
  done
  while IFS= read -r file; do
    cp -f "$file" "$corpus/shared-$(printf '%s' "$file" | md5sum | cut -c1-12)-$(basename "$file")"
  done < <(seed_files "$target")
  dictionary=()
  [ -f "$root/tests/fuzz/$target.dict" ] && dictionary=(-dict="$root/tests/fuzz/$target.dict")
  echo "fuzz.sh: $target, ${budget[0]#-} (seed $seed), from $(find "$corpus" -type f | wc -l) corpus inputs"
  # -rss_limit_mb/-malloc_limit_mb make "allocates without bound" a finding; -timeout makes a hang one.
  if ! "$binary" "$corpus" "${dictionary[@]}" "${budget[@]}" -seed="$seed" -timeout="$hang_seconds" -rss_limit_mb=2048 \
      -malloc_limit_mb=2048 -max_len=131072 -print_final_stats=1 -artifact_prefix="$artifacts/"; then
    echo "fuzz.sh: $target FOUND A PROBLEM; the input is in $artifacts:" >&2
    ls -1 "$artifacts" >&2
    echo "fuzz.sh: commit it as tests/fuzz/regressions/$target/<descriptive-name> once fixed" >&2
    status=1
  fi
done
exit $status
