# A user's project with nutate image tests: `cmake -S . -B build && ctest --test-dir build`.
# Rewrite the baselines after an intended change: NUTATE_UPDATE_BASELINES=1 ctest --test-dir build
cmake_minimum_required(VERSION 3.22...3.25)
project(my_mission_images NONE)
enable_testing()
find_package(nutate 0.1 REQUIRED)

nutate_add_image_test(NAME retrograde_t2
  SCENARIO retrograde              # a preset name, or a path to your scenario file
  TIME 2
  BASELINE reference/retrograde_t2.png)

nutate_add_image_test(NAME retrograde_no_h_t2
  SCENARIO retrograde TIME 2
  SET view.show_h=false
  BASELINE reference/retrograde_no_h_t2.png
  MAX_RMSE 0.25 MIN_SSIM 0.9999)
