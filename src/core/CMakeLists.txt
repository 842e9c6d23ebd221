# modemorph_core: motion data, kinematics, processing, alignment and the multi-mode model.
# Links Eigen only: no GL, no GLFW, no ImGui (checked by tests/core/layering test).
file(GLOB MODEMORPH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(modemorph_core STATIC ${MODEMORPH_CORE_SOURCES})
target_include_directories(modemorph_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(modemorph_core PUBLIC Eigen3::Eigen PRIVATE modemorph_flags)
target_compile_features(modemorph_core PUBLIC cxx_std_20)
modemorph_pch(modemorph_core core)
target_compile_definitions(modemorph_core PRIVATE MODEMORPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# rotation_batch_avx2.cpp and _avx512.cpp define the instruction set of the lane kernels before including them:
# out of unity builds and the precompiled header, which would include the headers first.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/rotation_batch_avx2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rotation_batch_avx512.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON)
