# SPDX-License-Identifier: MIT
# GitHub Actions: the golden-image check on a Debian 12 container. Copy to
# .github/workflows/golden.yml of a repository holding this folder's layout (scenes/, goldens/,
# golden-check.sh) under examples/golden-ci/ (or change `working-directory`).
name: golden images
on: [push, pull_request]

jobs:
  golden:
    runs-on: ubuntu-latest
    container: debian:12
    env:
      # Where rotviz comes from: its source repository and a tag (or install a released .deb:
      # apt-get install -y ./rotviz_<version>_amd64.deb).
      ROTVIZ_GIT: https://example.org/rotviz.git
      ROTVIZ_REF: main
    steps:
      - uses: actions/checkout@v4
      - name: Install rotviz
        run: |
          apt-get update -qq
          apt-get install -y -qq --no-install-recommends git ca-certificates
          git clone --depth 1 --branch "$ROTVIZ_REF" "$ROTVIZ_GIT" /opt/rotviz-src
          # the build-and-run packages, the `user` preset (no tests), the rotviz package's files only
          bash /opt/rotviz-src/scripts/install-deps.sh
          (cd /opt/rotviz-src && cmake --preset user && cmake --build --preset user)
          cmake --install /opt/rotviz-src/build/user --component rotviz
          rotviz --version
      - name: Golden check
        working-directory: examples/golden-ci
        run: bash golden-check.sh
      - name: Upload the HTML report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: golden-report
          path: examples/golden-ci/golden-report/
          if-no-files-found: ignore
      - name: Publish the JUnit results
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: examples/golden-ci/golden-junit.xml
          check_name: golden images
