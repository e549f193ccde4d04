#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The CI examples of examples/golden-ci/ run locally, as a script (no CI service here): the
# commands the GitHub workflow and the GitLab job run — they call golden-check.sh, checked
# below — on a copy of the folder, with the built rotviz first on PATH as the install step would
# put it. The report and JUnit file they upload are read back; a deliberate change to a scene
# must fail the check and name that scene.
#   ci_example_test.sh ROTVIZ_BINARY SOURCE_DIR
set -euo pipefail
rotviz_bin=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin"
ln -s "$rotviz_bin" "$work/bin/rotviz"
export PATH="$work/bin:$PATH"
cp -r "$src/examples/golden-ci" "$work/repo"
cd "$work/repo"
check="python3 $src/tests/golden_workflow/check_report.py"
fail() { echo "ci_example_test: $*" >&2; exit 1; }

# The workflows run this folder's script, upload its report folder and publish its JUnit file.
grep -q '^        run: bash golden-check.sh$' github-workflow.yml || fail "the GitHub workflow does not run golden-check.sh"
grep -q '^    - bash golden-check.sh$' gitlab-ci.yml || fail "the GitLab job does not run golden-check.sh"
grep -q 'path: examples/golden-ci/golden-report/' github-workflow.yml || fail "the GitHub workflow uploads no report"
grep -q 'report_paths: examples/golden-ci/golden-junit.xml' github-workflow.yml || fail "the GitHub workflow publishes no JUnit"
grep -q 'junit: examples/golden-ci/golden-junit.xml' gitlab-ci.yml || fail "the GitLab job publishes no JUnit"
grep -q -- '--report golden-report --junit golden-junit.xml' golden-check.sh || fail "golden-check.sh writes other files"
grep -q '^    container: debian:12$' github-workflow.yml && grep -q '^  image: debian:12$' gitlab-ci.yml ||
  fail "the examples do not run on Debian 12"

# A developer makes the goldens once; CI's check then passes.
rotviz golden update scenes/*.toml --goldens goldens -q > update.txt
grep -q '^new      quarter_turn/manifest.json' update.txt || fail "update did not write the manifest: $(cat update.txt)"
bash golden-check.sh > check.txt 2>&1 || fail "the check of fresh goldens failed: $(cat check.txt)"
$check report golden-report > /dev/null || fail "the report does not read back"
[[ "$($check junit golden-junit.xml | head -1)" == "6 0" ]] || fail "JUnit: $($check junit golden-junit.xml)"

# A deliberate change fails, names the scene, and the report shows it.
sed -i 's/^angle = 120$/angle = 110/' scenes/half_turn_axis.toml
set +e
bash golden-check.sh > check.txt 2>&1
code=$?
set -e
[[ $code == 1 ]] || fail "a changed scene gave exit $code: $(cat check.txt)"
grep -q '^FAILED scene half_turn_axis (scenes/half_turn_axis.toml): 1 of 1 files$' check.txt ||
  fail "the failure does not name the scene: $(cat check.txt)"
[[ "$($check report golden-report)" == "half_turn_axis.png" ]] || fail "report shows: $($check report golden-report)"
[[ "$($check junit golden-junit.xml)" == $'6 1\nhalf_turn_axis.png' ]] || fail "JUnit: $($check junit golden-junit.xml)"
echo "ci_example_test: passed"
