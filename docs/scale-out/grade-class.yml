# Grade a whole class on GitHub Actions: the class in shards, graded side by side, then one job that
# merges them into the report a single `shadergrade batch` would write (docs/batch.md, "Scale-out").
#
# Put this file in .github/workflows/ of the course's private grading repository, with
#   submissions/   the class, as the LMS's download or a folder per student,
#   vendor/        the shadergrade wheel every shard grades with (the one `shadergrade classroom
#                  build` puts in a template's .github/shadergrade/, or `pip wheel --no-deps -w
#                  vendor/ path/to/shadergrade`),
# and run it from the Actions tab. The report is the `report` artifact of the run.
name: Grade the class
on: workflow_dispatch
permissions:
  contents: read
env:
  ASSIGNMENT: phong    # a shipped assignment, or a folder of this repository
  SUBMISSIONS: submissions
  SHARDS: 4            # the number of shards below
jobs:
  grade:
    runs-on: ubuntu-24.04
    strategy:
      fail-fast: false   # a shard that fails leaves the others' grades
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"
      - name: Install Mesa (headless EGL with llvmpipe) and shadergrade
        run: |
          sudo apt-get update -qq
          sudo apt-get install -y -qq libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1
          python -m pip install -q vendor/shadergrade-*.whl
          shadergrade doctor --software
      - name: Grade the shard
        run: >-
          shadergrade batch "$SUBMISSIONS" --assignment "$ASSIGNMENT" --software
          --shard "${{ matrix.shard }}/$SHARDS" --out "shard-${{ matrix.shard }}"
      - name: Keep the shard
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.shard }}
          path: shard-${{ matrix.shard }}
          retention-days: 7
  merge:
    needs: grade
    if: always()         # merge what was graded; a shard that failed is named by merge
    runs-on: ubuntu-24.04
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"
      - name: Install shadergrade
        run: python -m pip install -q vendor/shadergrade-*.whl
      - uses: actions/download-artifact@v4
        with:
          pattern: shard-*
          path: shards
      - name: Merge the shards
        run: shadergrade merge shards/shard-* --out report
      - name: Keep the report
        uses: actions/upload-artifact@v4
        with:
          name: report
          path: report
