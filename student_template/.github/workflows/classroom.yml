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
      # Where shadergrade comes from. Empty: the wheel in .github/shadergrade/, which
      # `shadergrade classroom build` puts there, so every student is graded by that one version;
      # or a wheel URL, or a git+https:// URL of a tagged shadergrade.
      SHADERGRADE_PACKAGE: ""
      # The assignment this repository is graded against, pinned here (docs/ci.md: make .github/ a
      # protected path): a shipped name, or a folder checked out outside the repository.
      SHADERGRADE_ASSIGNMENT: phong
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Install Mesa (headless EGL with llvmpipe) and shadergrade
        id: install
        run: |
          sudo apt-get update -qq
          sudo apt-get install -y -qq libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1
          echo "mesa=$(dpkg-query -W -f='${Version}' libgl1-mesa-dri)" >> "$GITHUB_OUTPUT"
          if [ -n "$SHADERGRADE_PACKAGE" ]; then
            python -m pip install -q "$SHADERGRADE_PACKAGE"
          elif compgen -G ".github/shadergrade/shadergrade-*.whl" > /dev/null; then
            python -m pip install -q .github/shadergrade/shadergrade-*.whl
          else
            echo "::error title=shadergrade is not set up::This workflow has no shadergrade to grade with: no wheel in .github/shadergrade/ and no SHADERGRADE_PACKAGE. Your instructor makes this template with 'shadergrade classroom build --assignment NAME --out DIR', which puts the wheel there, or sets SHADERGRADE_PACKAGE in this workflow."
            exit 1
          fi
          shadergrade doctor
      - name: Keep shadergrade's reference frames between pushes
        # keyed by shadergrade (the wheel, or the package asked for), the assignment and Mesa: a
        # second push grades warm; the frames' signing key goes with them (~/.config/shadergrade)
        uses: actions/cache@v4
        with:
          path: |
            ~/.cache/shadergrade
            ~/.config/shadergrade
          key: shadergrade-${{ hashFiles('.github/shadergrade/**') }}-${{ env.SHADERGRADE_PACKAGE }}-${{ env.SHADERGRADE_ASSIGNMENT }}-mesa-${{ steps.install.outputs.mesa }}
      - name: shadergrade
        id: shadergrade
        run: shadergrade check --junit shadergrade-junit.xml --out shadergrade-pictures
      - name: Keep the pictures and the JUnit report
        id: pictures
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: shadergrade
          path: |
            shadergrade-pictures/
            shadergrade-junit.xml
          if-no-files-found: ignore
      - name: Link the pictures from the job summary
        # artifact-url: an output of upload-artifact since v4.1.0
        if: always() && steps.pictures.outputs.artifact-url != ''
        env:
          URL: ${{ steps.pictures.outputs.artifact-url }}
        run: |
          echo "**[Your renders, the reference and what differs](${URL})**: download, unzip, open \`shadergrade-pictures/index.html\`." >> "$GITHUB_STEP_SUMMARY"
      - name: Autograding Reporter
        if: always()
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
          # two runners: the points earned and the points missed (docs/ci.md says why)
          SHADERGRADE_RESULTS: "${{ steps.shadergrade.outputs.result }}"
          MISSED_RESULTS: "${{ steps.shadergrade.outputs.missed }}"
        with:
          runners: shadergrade,missed
