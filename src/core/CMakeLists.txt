# modemorph_core: motion data, kinematics, processing, alignment and the multi-mode model.
# Links Eigen only: no GL, no GLFW, no ImGui (checked by the layering.* tests, tests/CMakeLists.txt).
# Every folder holds one concern (docs/ARCHITECTURE.md); detail/ folders hold the code private to it.
file(GLOB_RECURSE MODEMORPH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(modemorph_core STATIC ${MODEMORPH_CORE_SOURCES})
target_include_directories(modemorph_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(modemorph_core PUBLIC Eigen3::Eigen PRIVATE modemorph_flags)
target_compile_features(modemorph_core PUBLIC cxx_std_20)
modemorph_pch(modemorph_core core)
target_compile_definitions(modemorph_core PRIVATE MODEMORPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The scalar build (MODEMORPH_SIMD=OFF, preset scalar): every hand-vectorised path out (simd/config.h). Public, so
# that the tests and benchmarks see the same switch.
if(NOT MODEMORPH_SIMD)
  target_compile_definitions(modemorph_core PUBLIC MODEMORPH_SCALAR_ONLY=1)
endif()

# The per-ISA files (*_avx2.cpp, *_avx512.cpp in the detail/ folders) define the instruction set of the lane kernels
# before including them: out of unity builds and the precompiled header, which would include the headers first.
file(GLOB_RECURSE MODEMORPH_CORE_ISA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_avx2.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*_avx512.cpp)
set_source_files_properties(${MODEMORPH_CORE_ISA_SOURCES} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON)
