# The plot module loads DejaVu Sans by path through FreeType (cairo-ft), so the library links
# FreeType directly (Cairo's pkg-config libs do not carry it).
pkg_check_modules(NT_PLOT_FREETYPE REQUIRED IMPORTED_TARGET freetype2)
target_link_libraries(nutate_lib PUBLIC PkgConfig::NT_PLOT_FREETYPE)
