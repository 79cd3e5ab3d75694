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
target_include_directories(nutate_lib PUBLIC "${NT_EGL_INCLUDE_DIR}" "${NT_GLCOREARB_INCLUDE_DIR}")
if(OSMESA_FOUND)
  message(STATUS "GL backends: EGL and OSMesa headers found (both backends use their own headers)")
else()
  message(STATUS "GL backends: no osmesa.pc; backend_osmesa.c uses its own declarations")
endif()
