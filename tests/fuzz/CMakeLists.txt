# libFuzzer targets: one executable per tests/fuzz/*_fuzz.cpp (clang; preset `fuzz`; run with scripts/fuzz.sh).
# The core library is instrumented for coverage and built with ASan + UBSan too.
set(MODEMORPH_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(modemorph_core PRIVATE -fsanitize=fuzzer-no-link ${MODEMORPH_FUZZ_SANITIZERS})
# The manifest and command-line targets need the app layer (toml++, CLI11): instrumented the same way.
foreach(lib modemorph_app_shared modemorph_app_report modemorph_app_gui modemorph_app_cli)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${MODEMORPH_FUZZ_SANITIZERS})
endforeach()
file(GLOB MODEMORPH_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${MODEMORPH_FUZZERS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE modemorph_core modemorph_flags)
  if(name MATCHES "^(manifest|cli|input_script)_fuzz$")
    target_link_libraries(${name} PRIVATE modemorph_app)
  endif()
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${MODEMORPH_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${MODEMORPH_FUZZ_SANITIZERS})
endforeach()
