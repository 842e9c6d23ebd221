# modemorph_render: OpenGL 3.3 core drawing of skeletons; a window (GLFW) or offscreen (OSMesa) back end;
# PNG files (stb). No ImGui here. GL is loaded by GLAD2 only; libGL/libOpenGL are never linked: with glvnd in the
# process every gl* call would bind to it and draw nothing under OSMesa.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
include(${PROJECT_SOURCE_DIR}/cmake/Glad.cmake)
include(${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake)

file(GLOB MODEMORPH_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(modemorph_render STATIC ${MODEMORPH_RENDER_SOURCES})
modemorph_embed_shaders(modemorph_render ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(modemorph_render
  PUBLIC modemorph_core modemorph_glad glm::glm
  PRIVATE PkgConfig::STB PkgConfig::OSMESA glfw modemorph_flags)
modemorph_pch(modemorph_render core)

# For the app: the ImGui OpenGL3 back end compiled against the same GLAD loader (the prebuilt one in libimgui.a
# loads GL through libGL and fails on OSMesa). This object
# library replaces the copy inside libimgui.a; link it before PkgConfig::IMGUI.
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
set(MODEMORPH_IMGUI_GL3_SOURCE /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
if(IMGUI_FOUND AND EXISTS ${MODEMORPH_IMGUI_GL3_SOURCE})
  add_library(modemorph_imgui_opengl3 OBJECT ${MODEMORPH_IMGUI_GL3_SOURCE})
  target_compile_definitions(modemorph_imgui_opengl3 PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
  target_compile_options(modemorph_imgui_opengl3 PRIVATE -include glad/gl.h)
  target_include_directories(modemorph_imgui_opengl3 PUBLIC /usr/include/imgui/backends)
  target_link_libraries(modemorph_imgui_opengl3 PUBLIC modemorph_glad PkgConfig::IMGUI)
endif()
