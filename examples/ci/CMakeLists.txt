# A user's project with nutate image tests: `cmake -S . -B build && cmake --build build && ctest --test-dir build`.
# Write (or rewrite, after an intended change) the baselines: NUTATE_UPDATE_BASELINES=1 ctest --test-dir build
cmake_minimum_required(VERSION 3.22...3.25)
project(my_mission_images C)
enable_testing()
find_package(nutate 0.1 REQUIRED)

# 1. Your own renderer (renderer/disc.c stands in for it): COMMAND runs it, IMAGE is what it
#    writes, and nutate compares IMAGE with the baseline. A baseline reference/disc_1.png beside
#    reference/disc.png, if you add one, is a second valid result (another platform's).
add_executable(disc renderer/disc.c)
target_link_libraries(disc PRIVATE m)
nutate_add_image_test(NAME disc
  IMAGE out/disc.png
  BASELINE reference/disc.png
  MAX_RMSE 0.5 MIN_SSIM 0.999
  COMMAND disc out/disc.png 256 160)   # a target name: runs the program it builds

# 2. A video (any renderer's; here nutate's own animation), compared frame by frame.
nutate_add_image_test(NAME retrograde_clip
  IMAGE out/retrograde.webm
  BASELINE reference/retrograde.webm
  MIN_PSNR 40 MIN_SSIM 0.99
  COMMAND nutate::cli render retrograde --duration 1 --fps 10 --width 160 --height 90 --quiet
          -o out/retrograde.webm)

# 3. nutate's own stills of your scenario.
nutate_add_image_test(NAME retrograde_t2
  SCENARIO retrograde              # a preset name, or a path to your scenario file
  TIME 2
  BASELINE reference/retrograde_t2.png)

nutate_add_image_test(NAME retrograde_no_h_t2
  SCENARIO retrograde TIME 2
  SET view.show_h=false
  BASELINE reference/retrograde_no_h_t2.png
  MAX_RMSE 0.25 MIN_SSIM 0.9999)
