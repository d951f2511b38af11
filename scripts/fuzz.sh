#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz for a bounded time each (issue 7).
#
#   scripts/fuzz.sh [--seconds N] [TARGET...]          builds build-asan/ (clang, ASan+UBSan) and fuzzes
#   scripts/fuzz.sh --fuzzer BINARY --work DIR TARGET   what ctest runs (label "fuzz"), binary already built
#
# TARGET is gltf, image or hdr (default: all three). The corpus each run starts from, in DIR/TARGET/corpus:
# the committed seeds (tests/fuzz/corpus/TARGET), the committed regressions (tests/fuzz/regressions/TARGET)
# and the small files of the matching kind in ../shared/assets when it is there. The corpus is kept between
# runs, so local runs build on earlier ones. A crash, hang, leak or out-of-memory ends with exit status 1 and
# the input saved in DIR/TARGET/artifacts; commit it as tests/fuzz/regressions/TARGET/<name> and the unit
# test FuzzRegressions.ReplayCommittedInputs replays it on every `make test`.
#
# --seed N (default $FUZZ_SEED, else 1) fixes libFuzzer's random seed, so that `make test` explores the same
# inputs on every run and a red CI means a change, not luck; --seed 0 draws a new seed each run (use it
# locally, for longer, to find new problems).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=40
seed="${FUZZ_SEED:-1}"
fuzzer=""
work=""
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --fuzzer) fuzzer="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    gltf|image|hdr) targets+=("$1"); shift ;;
    *) echo "fuzz.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#targets[@]} -eq 0 ] && targets=(gltf image hdr)
if [ -n "$fuzzer" ] && [ ${#targets[@]} -ne 1 ]; then
  echo "fuzz.sh: --fuzzer runs exactly one target" >&2
  exit 2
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
  mkdir -p "$corpus" "$artifacts"
  for directory in "$root/tests/fuzz/corpus/$target" "$root/tests/fuzz/regressions/$target"; do
    [ -d "$directory" ] && find "$directory" -type f ! -name '*.md' -exec cp -f {} "$corpus/" \;
  done
  while IFS= read -r file; do
    cp -f "$file" "$corpus/shared-$(printf '%s' "$file" | md5sum | cut -c1-12)-$(basename "$file")"
  done < <(seed_files "$target")
  dictionary=()
  [ -f "$root/tests/fuzz/$target.dict" ] && dictionary=(-dict="$root/tests/fuzz/$target.dict")
  echo "fuzz.sh: $target for ${seconds}s (seed $seed) from $(find "$corpus" -type f | wc -l) corpus inputs"
  # -rss_limit_mb/-malloc_limit_mb make "allocates without bound" a finding; -timeout makes a hang one.
  if ! "$binary" "$corpus" "${dictionary[@]}" -max_total_time="$seconds" -seed="$seed" -timeout=10 -rss_limit_mb=2048 \
      -malloc_limit_mb=2048 -max_len=131072 -print_final_stats=1 -artifact_prefix="$artifacts/"; then
    echo "fuzz.sh: $target FOUND A PROBLEM; the input is in $artifacts:" >&2
    ls -1 "$artifacts" >&2
    echo "fuzz.sh: commit it as tests/fuzz/regressions/$target/<descriptive-name> once fixed" >&2
    status=1
  fi
done
exit $status
