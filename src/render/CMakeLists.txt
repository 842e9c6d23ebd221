# modemorph_render: OpenGL 3.3 core drawing of skeletons; a window (GLFW) or offscreen (OSMesa) back end;
# PNG files (stb). No ImGui here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
file(GLOB MODEMORPH_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(modemorph_render STATIC ${MODEMORPH_RENDER_SOURCES})
target_link_libraries(modemorph_render PUBLIC modemorph_core PRIVATE PkgConfig::STB modemorph_flags)
