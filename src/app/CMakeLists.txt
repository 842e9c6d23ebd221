# The app layer, one library per interface over one shared folder (docs/ARCHITECTURE.md):
#   modemorph_app_shared  manifest TOML, opening models, blend helpers, offscreen blend shots (core, render)
#   modemorph_app_report  `modemorph report`: the tables and figures of docs/results.md (shared)
#   modemorph_app_gui     the GLFW + Dear ImGui panel (shared, render, GLFW, ImGui)
#   modemorph_app_cli     the command line (CLI11): every command, `gui` included (shared, report, gui)
# Each folder includes only its own headers and those of the libraries it links (tests/CMakeLists.txt checks it).
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

function(modemorph_app_library name folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_link_libraries(${name} PUBLIC ${ARGN} PRIVATE modemorph_flags)
  target_compile_definitions(${name} PRIVATE MODEMORPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  modemorph_pch(${name} app)
endfunction()

modemorph_app_library(modemorph_app_shared shared modemorph_core modemorph_render tomlplusplus::tomlplusplus
                      Threads::Threads)
modemorph_app_library(modemorph_app_report report modemorph_app_shared)
# The GUI: GLFW platform back end from libimgui.a, the OpenGL3 renderer back end compiled against GLAD
# (render/CMakeLists.txt: modemorph_imgui_opengl3, linked before libimgui.a so that its object, which loads GL
# through GLAD as the renderer does, wins over the archive's).
modemorph_app_library(modemorph_app_gui gui modemorph_app_shared modemorph_imgui_opengl3 PkgConfig::IMGUI glfw)
modemorph_app_library(modemorph_app_cli cli modemorph_app_shared modemorph_app_report modemorph_app_gui)
if(TARGET CLI11::CLI11)
  target_link_libraries(modemorph_app_cli PUBLIC CLI11::CLI11)
endif()

# Everything the app has, for the tests, benchmarks and fuzz targets that drive it as a whole.
add_library(modemorph_app INTERFACE)
target_link_libraries(modemorph_app INTERFACE modemorph_app_cli)

add_executable(modemorph main.cpp)
target_link_libraries(modemorph PRIVATE modemorph_app_cli modemorph_flags)
