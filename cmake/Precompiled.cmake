# Precompiled headers: the std headers, Eigen, GoogleTest and CLI11 are parsed once per target instead of once
# per source file, which is most of a clean build's compile time (CI builds from scratch twice: asan and tsan).
# MODEMORPH_PCH defaults to ON unless a compiler launcher (ccache) is set: ccache cannot cache compiles that use
# a precompiled header without `sloppiness = pch_defines,time_macros`, and with a warm cache it is faster anyway.
# Nothing in the sources relies on these includes: every file still includes what it uses (the header-check
# target compiles each core header on its own, without a precompiled header).
if(CMAKE_CXX_COMPILER_LAUNCHER OR DEFINED ENV{CMAKE_CXX_COMPILER_LAUNCHER})
  set(modemorph_pch_default OFF)
else()
  set(modemorph_pch_default ON)
endif()
option(MODEMORPH_PCH "Precompiled headers for std, Eigen, GoogleTest, CLI11 (faster clean builds)" ${modemorph_pch_default})

set(MODEMORPH_PCH_STD <algorithm> <array> <cmath> <cstdint> <cstdio> <filesystem> <functional> <limits> <map>
    <memory> <optional> <string> <string_view> <utility> <vector>)
set(MODEMORPH_PCH_EIGEN <Eigen/Core> <Eigen/Geometry>)

# modemorph_pch(<target> <kind>): kind is core (std + Eigen), app (+ CLI11), test (+ GoogleTest).
function(modemorph_pch target kind)
  if(NOT MODEMORPH_PCH)
    return()
  endif()
  set(headers ${MODEMORPH_PCH_STD} ${MODEMORPH_PCH_EIGEN})
  if(kind STREQUAL "app")
    list(APPEND headers <CLI/CLI.hpp>)
  elseif(kind STREQUAL "test")
    list(APPEND headers <gtest/gtest.h>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()
