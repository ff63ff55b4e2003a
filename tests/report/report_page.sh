#!/bin/sh
# The batch report page without a browser (ctest: report/page): scripts/batch-report on the
# sample batch (sample_batch.sh), checked by check_report.py against the batch's own reports,
# plots and GLBs. Skipped (exit 77) where three.js is not cached and cannot be fetched.
#   tests/report/report_page.sh BIN ROOT
set -eu
bin=$1
cd "$2"
if ! timeout 300 python3 -c "import sys; sys.path.insert(0, 'scripts'); import threejs; threejs.three_js()" 2> /dev/null; then
  echo "report-page: skipped: three.js could not be fetched from the npm registry"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sh tests/report/sample_batch.sh "$bin" "$work/batch"
python3 scripts/batch-report "$work/batch" -o "$work/report" --trained forefinger=flex-extend
python3 tests/report/check_report.py "$work/report" --batch "$work/batch" --trained forefinger=flex-extend
