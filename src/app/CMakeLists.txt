# modemorph_app: the command line (CLI11) and, when MODEMORPH_BUILD_GUI, the GLFW + ImGui panel.
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)
file(GLOB MODEMORPH_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM MODEMORPH_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(NOT TARGET modemorph_render)
  # Without GL the interactive app is left out (the command line keeps working).
  list(FILTER MODEMORPH_APP_SOURCES EXCLUDE REGEX "/(gui_|panel_|scene_view|model_view|cmd_gui|imgui_)[^/]*\\.cpp$")
endif()
add_library(modemorph_app STATIC ${MODEMORPH_APP_SOURCES})
target_link_libraries(modemorph_app PUBLIC modemorph_core tomlplusplus::tomlplusplus Threads::Threads
                      PRIVATE modemorph_flags)
modemorph_pch(modemorph_app app)
if(TARGET CLI11::CLI11)
  target_link_libraries(modemorph_app PUBLIC CLI11::CLI11)
endif()
if(TARGET modemorph_render)
  # The GUI: GLFW platform back end from libimgui.a, the OpenGL3 renderer back end compiled against GLAD
  # (render/CMakeLists.txt: modemorph_imgui_opengl3, linked before libimgui.a so its object wins; STACK.md trap 2).
  find_package(glfw3 3.3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  target_link_libraries(modemorph_app PUBLIC modemorph_render modemorph_imgui_opengl3 PkgConfig::IMGUI glfw)
  target_compile_definitions(modemorph_app PUBLIC MODEMORPH_HAS_GUI=1
                             PRIVATE MODEMORPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

add_executable(modemorph main.cpp)
target_link_libraries(modemorph PRIVATE modemorph_app modemorph_flags)
