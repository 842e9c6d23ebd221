find_package(GTest REQUIRED)
include(GoogleTest)

# Test helpers shared by every layer: the data root, named tolerances.
add_library(modemorph_testsupport INTERFACE)
target_include_directories(modemorph_testsupport INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(modemorph_testsupport INTERFACE
  MODEMORPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MODEMORPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One executable per layer, mirroring src/: tests/core/*.cpp -> core_tests, and so on.
function(modemorph_layer_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${layer}_tests ${sources})
  target_link_libraries(${layer}_tests PRIVATE ${ARGN} modemorph_testsupport modemorph_flags
                        GTest::gtest GTest::gtest_main GTest::gmock)
  modemorph_pch(${layer}_tests test)
  # Unity builds (CMAKE_UNITY_BUILD, on in the asan and tsan presets) join the library sources in batches; test
  # files keep file-local helpers of the same names (kDeg, load, tempDir, run...), so they compile one by one.
  set_target_properties(${layer}_tests PROPERTIES UNITY_BUILD OFF)
  gtest_discover_tests(${layer}_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${layer})
endfunction()

modemorph_layer_tests(core modemorph_core)
if(MODEMORPH_BUILD_GUI AND TARGET modemorph_render)
  modemorph_layer_tests(render modemorph_render)
endif()
if(TARGET modemorph_app)
  modemorph_layer_tests(app modemorph_app)
endif()

# Command-line tests (exit codes and messages checked by regular expressions).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# Every public header compiles on its own (one generated translation unit per header), and the core includes
# nothing from GL, GLFW or ImGui. MODEMORPH_HEADER_CHECK=OFF leaves the first part out (the tsan stage: the asan
# stage of scripts/test.sh has already compiled every header on its own).
option(MODEMORPH_HEADER_CHECK "Compile every core header on its own" ON)
file(GLOB MODEMORPH_CORE_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.h)
set(header_units "")
foreach(h ${MODEMORPH_CORE_HEADERS})
  get_filename_component(stem ${h} NAME_WE)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/header_check/core_${stem}.cpp)
  file(GENERATE OUTPUT ${unit} CONTENT "#include \"core/${stem}.h\"\n#include \"core/${stem}.h\"\n")
  list(APPEND header_units ${unit})
endforeach()
if(MODEMORPH_HEADER_CHECK)
  add_library(modemorph_core_header_check OBJECT ${header_units})
  set_target_properties(modemorph_core_header_check PROPERTIES UNITY_BUILD OFF)  # one header per unit, always
  target_link_libraries(modemorph_core_header_check PRIVATE modemorph_core modemorph_flags)
endif()

add_test(NAME layering.core_includes_no_gl
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/core
                 "-DFORBIDDEN=GL/|GLFW/|imgui|glad/|EGL/|render/|app/|toml|CLI/"
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake)
add_test(NAME layering.render_includes_no_imgui
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/render "-DFORBIDDEN=imgui|app/|CLI/"
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake)

# The app's binary run headless (issue 7): 5 frames on OSMesa write a PNG; without a display the interactive app
# says so, points to xvfb-run and the offscreen mode, and exits with 3.
if(TARGET modemorph AND TARGET modemorph_render)
  set(MM_APP_OUT ${CMAKE_CURRENT_BINARY_DIR}/app_out)
  file(MAKE_DIRECTORY ${MM_APP_OUT})
  add_test(NAME app.headless_binary_screenshot
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:modemorph>
                   "-DARGS=gui;--builtin;--frames;5;--size;640x360;--offscreen;--screenshot;${MM_APP_OUT}/five.png"
                   -DCODE=0 -DOUT=${MM_APP_OUT}/five.png -P ${CMAKE_CURRENT_SOURCE_DIR}/app/run_headless.cmake)
  add_test(NAME app.no_display_message
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:modemorph> "-DARGS=gui;--builtin" -DCODE=3 -DUNSET_DISPLAY=1
                   "-DREGEX=no display.*xvfb-run -a modemorph.*--offscreen" -P ${CMAKE_CURRENT_SOURCE_DIR}/app/run_headless.cmake)
  set_tests_properties(app.headless_binary_screenshot app.no_display_message PROPERTIES LABELS app)
  # --- scripted window input (gui2): a script replayed headless; a bad drop is an error message, exit 0; a bad
  # script is a usage error naming file:line:column.
  add_test(NAME app.headless_input_script
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:modemorph>
                   "-DARGS=gui;--builtin;--frames;10;--size;960x540;--offscreen;--input;${CMAKE_CURRENT_SOURCE_DIR}/data/app-input-orbit.txt;--screenshot;${MM_APP_OUT}/input.png"
                   -DCODE=0 -DOUT=${MM_APP_OUT}/input.png "-DREGEX=modemorph: .*no-such-clip.bvh"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/app/run_headless.cmake)
  add_test(NAME app.headless_input_bad_script
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:modemorph>
                   "-DARGS=gui;--builtin;--frames;2;--offscreen;--input;${CMAKE_CURRENT_SOURCE_DIR}/data/app-input-bad.txt"
                   -DCODE=2 "-DREGEX=app-input-bad.txt:2:3: expected an event" -P ${CMAKE_CURRENT_SOURCE_DIR}/app/run_headless.cmake)
  set_tests_properties(app.headless_input_script app.headless_input_bad_script PROPERTIES LABELS app)
endif()

# --- harden2 / ci3: the ThreadSanitizer stage (preset tsan) builds and runs every test above, like the asan stage:
# the background model build (app/model_job), the DTW inspector's BackgroundJob<T> and the GUI tests that poll them.
# GL runs on llvmpipe with LP_NUM_THREADS=0 (set by the tsan test preset), so Mesa renders on the calling thread.
# --- end harden2 / ci3 ---
