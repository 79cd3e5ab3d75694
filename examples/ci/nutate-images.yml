# GitHub Actions: render frames headlessly with nutate, compare them with the reference images
# committed in the repository, and upload the difference images when anything differs.
# Copy to .github/workflows/ in your project (see README.md beside this file).
name: nutate image regression

on:
  push:
  pull_request:

jobs:
  images:
    runs-on: ubuntu-24.04
    steps:
      - uses: actions/checkout@v4

      # nutate itself: its bootstrap installs the Debian/Ubuntu packages it needs (OSMesa,
      # FFmpeg libraries, Cairo, ...) and builds it; then install it where CMake finds it.
      - uses: actions/checkout@v4
        with:
          repository: your-org/nutate          # where your copy of nutate lives
          path: nutate
      - name: Build nutate
        run: |
          nutate/scripts/bootstrap
          sudo cmake --install nutate/build --prefix /usr/local

      # Option 1: through CTest, with nutate_add_image_test() in your CMakeLists.txt (your own
      # renderer's images and videos, or nutate's stills; the diffs and reports land in
      # build/**/nutate-image-tests/).
      - name: CTest image tests
        run: |
          cmake -S . -B build -G Ninja
          cmake --build build
          ctest --test-dir build -L nutate-image --output-on-failure

      # Option 2: a whole directory of renders against the references in one command: an HTML
      # report, JUnit XML for the test view, and ::error annotations on the changed files.
      - name: Render and compare a directory
        run: |
          mkdir -p out
          for scene in scenarios/*.ini; do
            nutate still "$scene" -t 5 -o "out/$(basename "$scene" .ini).png" --width 320 --height 180 --quiet
          done
          # The documented defaults (nutate's docs/compare.md): RMSE <= 0.25, SSIM >= 0.9999.
          nutate compare reference/ out/ --max-rmse 0.25 --min-ssim 0.9999 \
              --report report --junit junit.xml --github

      - name: Test report
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: junit.xml

      - name: Upload the report and the difference images
        if: failure()
        uses: actions/upload-artifact@v4
        with:
          name: nutate-image-report
          path: |
            report/
            build/**/nutate-image-tests/
          if-no-files-found: ignore
