name: ci
on: [push, pull_request]
jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:bookworm
    steps:
      - run: apt-get update && apt-get install -y git ca-certificates sudo
      - uses: actions/checkout@v4
      - name: scripts/test (installs, builds and runs every test, like .ci/run)
        run: CI=true bash .ci/run
