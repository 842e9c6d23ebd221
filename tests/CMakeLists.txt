find_package(GTest REQUIRED)
include(GoogleTest)

# Test helpers shared by every layer: the data root, named tolerances.
add_library(modemorph_testsupport INTERFACE)
target_include_directories(modemorph_testsupport INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(modemorph_testsupport INTERFACE
  MODEMORPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MODEMORPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Executables per layer, mirroring src/: tests/core/<folder>/*.cpp -> core_tests, and so on. Files that use the real
# clips (MM_REQUIRE_DATA, tests/support/test_data.h) go to <layer>_data_tests, whose tests carry the CTest label
# `data` beside the layer's: `ctest -LE data` runs everywhere, data or not.
function(modemorph_layer_tests layer)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  set(plain "")
  set(data "")
  foreach(f ${sources})
    file(STRINGS ${f} uses REGEX "MM_REQUIRE_DATA\\(")
    if(uses)
      list(APPEND data ${f})
    else()
      list(APPEND plain ${f})
    endif()
  endforeach()
  foreach(kind plain data)
    if(NOT ${kind})
      continue()
    endif()
    if(kind STREQUAL "data")
      set(target ${layer}_data_tests)
    else()
      set(target ${layer}_tests)
    endif()
    add_executable(${target} ${${kind}})
    target_link_libraries(${target} PRIVATE ${ARGN} modemorph_testsupport modemorph_flags
                          GTest::gtest GTest::gtest_main GTest::gmock)
    modemorph_pch(${target} test)
    # Unity builds (CMAKE_UNITY_BUILD, on in the asan and tsan presets) join the library sources in batches; test
    # files keep file-local helpers of the same names (kDeg, load, tempDir, run...), so they compile one by one.
    set_target_properties(${target} PROPERTIES UNITY_BUILD OFF)
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${layer})
    if(kind STREQUAL "data")
      # A second label through PROPERTIES would be read as a property name: the discovered tests get both labels
      # from a script ctest runs after the discovery's (it fills ${target}_TESTS).
      set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
      file(WRITE ${script} "foreach(t \${${target}_TESTS})\n  set_tests_properties(\${t} PROPERTIES LABELS \"${layer};data\")\nendforeach()\n")
      set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
    endif()
  endforeach()
endfunction()

modemorph_layer_tests(core modemorph_core)
modemorph_layer_tests(render modemorph_render)
modemorph_layer_tests(app modemorph_app)

# Command-line tests (exit codes and messages checked by regular expressions).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# Every header of src/ compiles on its own (one generated translation unit per header, included twice), and the
# include rules hold (cmake/CheckLayering.cmake, cmake/CheckIncludes.cmake). MODEMORPH_HEADER_CHECK=OFF leaves the
# first part out (the tsan stage: the asan stage of scripts/test.sh has already compiled every header on its own).
option(MODEMORPH_HEADER_CHECK "Compile every header of src/ on its own" ON)
if(MODEMORPH_HEADER_CHECK)
  foreach(layer core render app)
    file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.h)
    set(units "")
    foreach(h ${headers})
      file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/src ${h})
      string(REGEX REPLACE "[/.]" "_" stem "${rel}")
      set(unit ${CMAKE_CURRENT_BINARY_DIR}/header_check/${stem}.cpp)
      file(GENERATE OUTPUT ${unit} CONTENT "#include \"${rel}\"\n#include \"${rel}\"\n")
      list(APPEND units ${unit})
    endforeach()
    add_library(modemorph_${layer}_header_check OBJECT ${units})
    set_target_properties(modemorph_${layer}_header_check PROPERTIES UNITY_BUILD OFF)  # one header per unit, always
  endforeach()
  target_link_libraries(modemorph_core_header_check PRIVATE modemorph_core modemorph_flags)
  target_link_libraries(modemorph_render_header_check PRIVATE modemorph_render modemorph_flags)
  target_link_libraries(modemorph_app_header_check PRIVATE modemorph_app modemorph_flags)
endif()

add_test(NAME layering.core_includes_no_gl
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/core
                 "-DFORBIDDEN=GL/|GLFW/|imgui|glad/|EGL/|render/|app/|toml|CLI/"
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake)
add_test(NAME layering.render_includes_no_imgui
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/render "-DFORBIDDEN=imgui|app/|CLI/"
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake)
# The core's folders: nothing outside a folder, each folder includes only the folders below it, detail/ private.
add_test(NAME layering.core_folders
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/src/core -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
# The rules catch what they should: a small tree with a flat file, an upward include and a foreign detail/ header.
add_test(NAME layering.rules_catch_violations
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/layering_bad
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
set_tests_properties(layering.rules_catch_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "flat\\.h: a source outside a folder.*includes core/morph/morph_model\\.h: folder 'io'.*a private header of motion/")
# The app's folders: shared uses no interface; report and gui use shared only; cli may use all three.
add_test(NAME layering.app_shared
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/app/shared "-DFORBIDDEN=app/cli/|app/gui/|app/report/|imgui|GLFW/|CLI/"
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake)
add_test(NAME layering.app_report
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/app/report "-DFORBIDDEN=app/cli/|app/gui/|imgui|GLFW/|CLI/"
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake)
add_test(NAME layering.app_gui
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/app/gui "-DFORBIDDEN=app/cli/|app/report/|CLI/"
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake)
# The core's detail/ headers are private to their folder: render and app never include one.
foreach(layer render app)
  add_test(NAME layering.${layer}_no_core_private_headers
           COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/${layer} "-DFORBIDDEN=core/[a-z]+/detail/"
                   -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake)
endforeach()
set_tests_properties(layering.core_includes_no_gl layering.render_includes_no_imgui layering.core_folders
  layering.rules_catch_violations layering.app_shared layering.app_report layering.app_gui
  layering.render_no_core_private_headers layering.app_no_core_private_headers PROPERTIES LABELS layering)

# The app's binary run headless: 5 frames on OSMesa write a PNG; without a display the interactive app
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
  # A scripted window input replayed headless: a bad drop is an error message, exit 0; a bad script is a usage
  # error naming file:line:column.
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

# The ThreadSanitizer stage (preset tsan) builds and runs every test above, like the asan stage: the background
# model build (app/gui/model_job), the DTW inspector's BackgroundJob<T> and the GUI tests that poll them. GL runs on
# llvmpipe with LP_NUM_THREADS=0 (set by the tsan test preset), so Mesa renders on the calling thread.
