# The GL context backends (src/render/backend_egl.c, backend_osmesa.c; docs/rendering.md).
# Both libraries are dlopen'ed at run time, so the build needs headers only, and not even those
# for OSMesa: EGL/egl.h and GL/glcorearb.h (Debian's libegl-dev, which brings libgl-dev) are
# required; GL/osmesa.h (libosmesa6-dev) is used when present (CMakeLists.txt's optional
# pkg-config look-up), else backend_osmesa.c declares the few functions itself. Neither
# libEGL.so nor libOSMesa.so is looked for.
find_path(NT_EGL_INCLUDE_DIR EGL/egl.h HINTS ${OSMESA_INCLUDE_DIRS})
find_path(NT_GLCOREARB_INCLUDE_DIR GL/glcorearb.h HINTS ${OSMESA_INCLUDE_DIRS})
if(NOT NT_EGL_INCLUDE_DIR OR NOT NT_GLCOREARB_INCLUDE_DIR)
  message(FATAL_ERROR "nutate needs the EGL and OpenGL headers EGL/egl.h, GL/glcorearb.h (Debian: libegl-dev)")
endif()
# Only the backends include them: no public header does.
target_include_directories(nutate_lib PRIVATE "${NT_EGL_INCLUDE_DIR}" "${NT_GLCOREARB_INCLUDE_DIR}")
if(OSMESA_FOUND)
  message(STATUS "GL backends: EGL and OSMesa headers found (both backends use their own headers)")
else()
  message(STATUS "GL backends: no osmesa.pc; backend_osmesa.c uses its own declarations")
endif()

if(BUILD_TESTING)
  # test_gl_backends.sh and test_render_backends.c exit 77 where a backend gives no llvmpipe context (its comparisons
  # then prove nothing): a skip, not a pass.
  set_tests_properties(test_gl_backends test_render_backends PROPERTIES SKIP_RETURN_CODE 77)
endif()
if(BUILD_TESTING AND COMMAND nt_golden_time)
  # The golden stills under each backend named explicitly (golden_PRESET runs auto), with the
  # baselines and default tolerances of tests/golden/golden.cmake. LIBGL_ALWAYS_SOFTWARE=1 keeps
  # Mesa's EGL on llvmpipe where a GPU is present: the baselines are llvmpipe's. The OSMesa ones
  # are labelled gl-osmesa, so the run with OSMesa hidden (.ci/run) can leave them out.
  set(NUTATE_EXECUTABLE "$<TARGET_FILE:nutate>")
  include("${CMAKE_SOURCE_DIR}/cmake/NutateImageTest.cmake")
  file(GLOB NT_GL_GOLDEN_PRESETS CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/examples/*.ini")
  foreach(ini IN LISTS NT_GL_GOLDEN_PRESETS)
    get_filename_component(preset "${ini}" NAME_WE)
    set(baseline "${CMAKE_SOURCE_DIR}/tests/golden/${preset}.png")
    nt_golden_time(${preset} time)  # tests/golden/golden.cmake's rule
    if(EXISTS "${baseline}")
      nutate_add_image_test(NAME golden_${preset}_egl SCENARIO ${preset} TIME ${time} BASELINE "${baseline}"
                            LABELS golden gl-egl NO_UPDATE ENVIRONMENT NUTATE_GL=egl LIBGL_ALWAYS_SOFTWARE=1)
      nutate_add_image_test(NAME golden_${preset}_osmesa SCENARIO ${preset} TIME ${time} BASELINE "${baseline}"
                            LABELS golden gl-osmesa NO_UPDATE ENVIRONMENT NUTATE_GL=osmesa)
    endif()
  endforeach()
endif()
