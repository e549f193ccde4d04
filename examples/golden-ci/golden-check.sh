#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The golden-image check a course repository's CI runs (github-workflow.yml, gitlab-ci.yml call
# exactly this script; tests/golden_workflow/ci_example_test.sh runs it locally): every scene
# against its goldens, an HTML report folder to upload and a JUnit file to publish.
#   bash golden-check.sh            from this folder; exit 0 pass, 1 a figure changed, 2 an error
# The goldens are made and refreshed, after looking at the report, with
#   rotviz golden update scenes/*.toml --goldens goldens
# and committed with the scenes.
set -euo pipefail
cd "$(dirname "$0")"
# 6 levels and 0.5 % of the pixels absorb llvmpipe's rounding on another CPU kind (docs/guide/golden.md);
# any moved, recoloured or missing element exceeds them.
exec rotviz golden check scenes/*.toml --goldens goldens \
  --max-delta 6 --max-pixels 0.5% \
  --report golden-report --junit golden-junit.xml
