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
