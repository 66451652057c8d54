name: ci
on: [push, pull_request]
jobs:
  format:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - run: apt-get update -qq && apt-get install -y -qq clang-format git
      - run: scripts/check-format.sh
  test:
    needs: format
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - run: scripts/test.sh
      - run: scripts/test.sh asan
      - run: scripts/fuzz.sh 60
