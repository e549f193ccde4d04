# SPDX-License-Identifier: MIT
# GitLab CI: the golden-image check on a Debian 12 container. Include it from .gitlab-ci.yml
# (include: local: examples/golden-ci/gitlab-ci.yml) or copy the job there.
golden-images:
  image: debian:12
  variables:
    # Where rotviz comes from: its source repository and a tag (or install a released .deb).
    ROTVIZ_GIT: https://example.org/rotviz.git
    ROTVIZ_REF: main
  before_script:
    - apt-get update -qq
    - apt-get install -y -qq --no-install-recommends git ca-certificates
    - git clone --depth 1 --branch "$ROTVIZ_REF" "$ROTVIZ_GIT" /opt/rotviz-src
    # the build-and-run packages, the `user` preset (no tests), the rotviz package's files only
    - bash /opt/rotviz-src/scripts/install-deps.sh
    - (cd /opt/rotviz-src && cmake --preset user && cmake --build --preset user)
    - cmake --install /opt/rotviz-src/build/user --component rotviz
    - rotviz --version
  script:
    - cd examples/golden-ci
    - bash golden-check.sh
  artifacts:
    when: always
    expose_as: golden report
    paths:
      - examples/golden-ci/golden-report/
    reports:
      junit: examples/golden-ci/golden-junit.xml
