#!/usr/bin/env bash
# Regenerates docs/FIDELITY.md's table and its images (docs/images/fidelity/) from the current build by
# running the fidelity suite against the Khronos Sample Viewer references in ../shared/reference.
# Usage: scripts/make-fidelity-report.sh [build-dir]
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
images="$root/docs/images/fidelity"
document="$root/docs/FIDELITY.md"
cmake --build "$build" --target gpu_tests
mkdir -p "$images"
SALAMANDER_FIDELITY_DOCS="$images" "$build/tests/gpu_tests" --gtest_filter='Fidelity*' --gtest_brief=1
# Splice the table between the markers of FIDELITY.md.
awk -v table="$images/table.md" '
  /<!-- fidelity-table:begin -->/ { print; while ((getline line < table) > 0) print line; skipping = 1; next }
  /<!-- fidelity-table:end -->/ { skipping = 0 }
  !skipping { print }
' "$document" > "$document.new"
mv "$document.new" "$document"
rm "$images/table.md"
echo "updated $document and $images"
