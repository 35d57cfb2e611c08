# .github/workflows/tierlint.yml: lint shaders on every push and pull request
# and upload the findings to GitHub code scanning (SARIF); on a pull request,
# also diff its costs and findings against the target branch's into the job
# summary, and fail on what `diff --fail-above` / `--fail-on` say.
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
      fail-fast: false        # a shard that fails must not cancel the others: the report needs all
      matrix:
        shard: [1, 2, 3, 4]   # spread a large shader tree over four machines
    steps:
      - run: apt-get update && apt-get install -y git
      - uses: actions/checkout@v4
      - name: Build tierlint
        run: |
          git clone --depth 1 "$TIERLINT_REPO" /opt/tierlint
          /opt/tierlint/scripts/install-deps.sh && /opt/tierlint/scripts/build.sh tierlint
        env:
          TIERLINT_REPO: ${{ vars.TIERLINT_REPO }}
      # Exits 2 when a shader does not compile, whatever --fail-on: the shard is
      # red, and its report (which has the compile error) is uploaded anyway.
      # (Shaders in a subfolder: run this and the report job's commands there,
      # `working-directory: game`, and give the SARIF render
      # `--sarif-root "$GITHUB_WORKSPACE"` so that alerts map to the files.)
      - name: Lint (one shard)
        run: |
          /opt/tierlint/build/analyzer/tierlint lint shaders/ --shard ${{ matrix.shard }}/4 \
            --format json -o shard-${{ matrix.shard }}.json --fail-on never
      - uses: actions/upload-artifact@v4
        if: ${{ !cancelled() }}
        with:
          name: tierlint-shard-${{ matrix.shard }}
          path: shard-${{ matrix.shard }}.json
  report:
    needs: tierlint
    if: ${{ !cancelled() }}   # also after a failed shard: its compile errors become alerts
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
          /opt/tierlint/scripts/install-deps.sh && /opt/tierlint/scripts/build.sh tierlint
        env:
          TIERLINT_REPO: ${{ vars.TIERLINT_REPO }}
      - name: Merge the shards, write SARIF, fail on errors
        run: |
          t=/opt/tierlint/build/analyzer/tierlint
          $t merge shard-*.json -o tierlint.json    # exit 2 when a shard is missing
          # render exits 2 when an input failed to compile (as the lint did),
          # after writing the SARIF: each compile error is an error-level alert
          # (rule compile-error) and invocations[0] says the run failed. The log
          # gets the findings and the compile errors.
          status=0
          $t render tierlint.json --format sarif -o tierlint.sarif || status=$?
          $t render tierlint.json || status=$?  # compiler-style findings in the log
          # Fail the job when an error-level finding exists.
          if [ "$status" = 0 ] && grep -q '"severity": "error"' tierlint.json; then status=1; fi
          exit "$status"
      # Both uploads run when the step above failed: the alerts and the merged
      # report are what explains the red job.
      - uses: github/codeql-action/upload-sarif@v3
        if: ${{ !cancelled() && hashFiles('tierlint.sarif') != '' }}
        with:
          sarif_file: tierlint.sarif
          category: tierlint
      - uses: actions/upload-artifact@v4   # for `tierlint html`, `diff`, `lint --baseline`
        if: ${{ !cancelled() && hashFiles('tierlint.json') != '' }}
        with:
          name: tierlint-report
          path: |
            tierlint.json
            tierlint.sarif
  diff:
    needs: report
    # Also after a red report job: the summary says what changed either way.
    if: ${{ !cancelled() && github.event_name == 'pull_request' }}
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update && apt-get install -y git
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4   # the merged report of the pull request: tierlint.json
        with:
          name: tierlint-report
      # The base: the target branch's tree, linted here by the same tierlint, so
      # that a difference comes from the shaders and not from the tool. (For a
      # tree too large to lint on one machine, download the `tierlint-report`
      # artifact of the target branch's latest push run instead, made by the
      # same tierlint commit.)
      - uses: actions/checkout@v4
        with:
          ref: ${{ github.event.pull_request.base.sha }}
          path: base
      - name: Build tierlint
        run: |
          git clone --depth 1 "$TIERLINT_REPO" /opt/tierlint
          /opt/tierlint/scripts/install-deps.sh && /opt/tierlint/scripts/build.sh tierlint
        env:
          TIERLINT_REPO: ${{ vars.TIERLINT_REPO }}
      - name: Lint the base
        working-directory: base
        run: |
          # Exits 2 when a base shader does not compile; its report says so, and
          # the diff counts it as compiling now if the pull request fixes it.
          /opt/tierlint/build/analyzer/tierlint lint shaders/ --format json -o ../base.json \
            --fail-on never || [ $? = 2 ]
      # Exit 1 on a variant more than 5% slower on a GPU, a new shader over a
      # tier budget, one failing now, or a new error-level finding; the Markdown
      # goes to the job summary first, whatever the exit.
      - name: Diff against the base, into the job summary
        run: |
          t=/opt/tierlint/build/analyzer/tierlint
          status=0
          $t diff base.json tierlint.json --fail-above 5 --fail-on error --format markdown \
            --link-base "$GITHUB_SERVER_URL/$GITHUB_REPOSITORY/blob/$HEAD_SHA" \
            -o tierlint-diff.md || status=$?
          cat tierlint-diff.md >> "$GITHUB_STEP_SUMMARY"
          $t diff base.json tierlint.json --fail-above 5 --fail-on error || true  # the log's copy
          exit "$status"
        env:
          HEAD_SHA: ${{ github.event.pull_request.head.sha }}
      - uses: actions/upload-artifact@v4   # to paste into a comment, or post with `gh pr comment --body-file`
        if: ${{ !cancelled() && hashFiles('tierlint-diff.md') != '' }}
        with:
          name: tierlint-diff
          path: tierlint-diff.md
