# Grades the shaders in this repository on every push (GitHub Classroom autograding).
# A failing compile shows as an annotation on the line of your shader; the job summary shows the
# table and the hints; the job fails below the passing score.
name: Autograding Tests
on: [push, workflow_dispatch, repository_dispatch]
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    runs-on: ubuntu-latest
    if: github.actor != 'github-classroom[bot]'
    env:
      # Your course sets where shadergrade comes from: a PyPI name, a wheel URL or a git+https:// URL.
      SHADERGRADE_PACKAGE: shadergrade
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Install Mesa (headless EGL with llvmpipe) and shadergrade
        run: |
          sudo apt-get update -qq
          sudo apt-get install -y -qq libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1
          python -m pip install -q "$SHADERGRADE_PACKAGE"
          shadergrade doctor
      - name: shadergrade
        id: shadergrade
        run: shadergrade check --junit shadergrade-junit.xml
      - name: Keep the JUnit report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: shadergrade-junit
          path: shadergrade-junit.xml
      - name: Autograding Reporter
        if: always()
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
          # two runners: the points earned and the points missed (docs/ci.md says why)
          SHADERGRADE_RESULTS: "${{ steps.shadergrade.outputs.result }}"
          MISSED_RESULTS: "${{ steps.shadergrade.outputs.missed }}"
        with:
          runners: shadergrade,missed
