# The render module: cairo-ft needs FreeType itself (cairo's pkg-config gives its include path
# but not the library).
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
target_link_libraries(nutate_lib PUBLIC PkgConfig::FREETYPE)
