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

      # Option 1: straight from the shell — render, compare, keep the diff images.
      - name: Render and compare
        run: |
          mkdir -p out
          status=0
          for scene in scenarios/*.ini; do
            name=$(basename "$scene" .ini)
            nutate still "$scene" -t 5 -o "out/$name.png" --width 320 --height 180 --quiet
            # The documented defaults (nutate's docs/compare.md): RMSE <= 0.25, SSIM >= 0.9999.
            nutate compare "reference/$name.png" "out/$name.png" --max-rmse 0.25 --min-ssim 0.9999 \
                --diff "out/$name-diff.png" || status=1
          done
          exit $status

      # Option 2: through CTest, with nutate_add_image_test() in your CMakeLists.txt
      # (the diff images land in build/**/nutate-image-tests/).
      - name: CTest image tests
        run: |
          cmake -S . -B build -G Ninja
          cmake --build build
          ctest --test-dir build -L nutate-image --output-on-failure

      - name: Upload difference images
        if: failure()
        uses: actions/upload-artifact@v4
        with:
          name: nutate-diff-images
          path: |
            out/*-diff.png
            out/*.png
            build/**/nutate-image-tests/*.png
          if-no-files-found: ignore
