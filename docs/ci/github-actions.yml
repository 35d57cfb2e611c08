# .github/workflows/tierlint.yml: lint shaders on every push and pull request
# and upload the findings to GitHub code scanning (SARIF).
name: tierlint
on: [push, pull_request]
permissions:
  contents: read
  security-events: write
jobs:
  tierlint:
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      matrix:
        shard: [1, 2, 3, 4]   # spread a large shader tree over four machines
    steps:
      - run: apt-get update && apt-get install -y git
      - uses: actions/checkout@v4
      - name: Build tierlint
        run: |
          git clone --depth 1 "$TIERLINT_REPO" /opt/tierlint
          /opt/tierlint/scripts/install-deps.sh && /opt/tierlint/scripts/build.sh
        env:
          TIERLINT_REPO: ${{ vars.TIERLINT_REPO }}
      - name: Lint (one shard)
        run: |
          /opt/tierlint/build/analyzer/tierlint lint shaders/ --shard ${{ matrix.shard }}/4 \
            --format json -o shard-${{ matrix.shard }}.json --fail-on never
      - uses: actions/upload-artifact@v4
        with:
          name: tierlint-shard-${{ matrix.shard }}
          path: shard-${{ matrix.shard }}.json
  report:
    needs: tierlint
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update && apt-get install -y git
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4
        with:
          pattern: tierlint-shard-*
          merge-multiple: true
      - name: Build tierlint
        run: |
          git clone --depth 1 "$TIERLINT_REPO" /opt/tierlint
          /opt/tierlint/scripts/install-deps.sh && /opt/tierlint/scripts/build.sh
        env:
          TIERLINT_REPO: ${{ vars.TIERLINT_REPO }}
      - name: Merge the shards, write SARIF, fail on errors
        run: |
          t=/opt/tierlint/build/analyzer/tierlint
          $t merge shard-*.json -o tierlint.json    # exit 2 when a shard is missing
          # render exits 2 when an input failed to compile (as the lint did); the
          # SARIF is written first and says so in invocations[0], and the log
          # still gets the findings and the compile errors.
          status=0
          $t render tierlint.json --format sarif -o tierlint.sarif || status=$?
          $t render tierlint.json || status=$?  # compiler-style findings in the log
          [ "$status" = 0 ]
          # Fail the job when an error-level finding exists.
          ! grep -q '"severity": "error"' tierlint.json
      - uses: github/codeql-action/upload-sarif@v3
        if: always()
        with:
          sarif_file: tierlint.sarif
          category: tierlint
