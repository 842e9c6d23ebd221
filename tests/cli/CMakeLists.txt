# Command-line tests: exit codes and messages, checked by regular expressions (run_expect.cmake).
set(MM_CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${MM_CLI_OUT})
if(DEFINED ENV{MODEMORPH_DATA})
  set(MM_CLI_DATA $ENV{MODEMORPH_DATA})
else()
  set(MM_CLI_DATA ${PROJECT_SOURCE_DIR}/../shared/mocap)
endif()
set(MM_BROKEN ${PROJECT_SOURCE_DIR}/tests/data/broken)

# mm_cli_test(NAME CODE REGEX ARGS...): runs `modemorph ARGS...`, expects exit CODE (or "nonzero") and REGEX.
function(mm_cli_test name code regex)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:modemorph>;${ARGN}" -DEXPECT_CODE=${code}
                   "-DREGEX=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# convert: usage and bad input.
mm_cli_test(convert_help 0 "AMC and BVH" convert --help)
mm_cli_test(convert_bad_bvh nonzero "bvh_nan.bvh:20:8: expected a finite number"
            convert ${MM_BROKEN}/bvh_nan.bvh -o ${MM_CLI_OUT}/never.bvh)
mm_cli_test(convert_truncated_bvh nonzero "bvh_truncated.bvh:21:[0-9]+: frame 3 has 4 values, expected 9"
            convert ${MM_BROKEN}/bvh_truncated.bvh -o ${MM_CLI_OUT}/never.amc)
mm_cli_test(convert_bad_extension nonzero "unsupported output extension '.txt'"
            convert ${MM_BROKEN}/bvh_nan.bvh -o ${MM_CLI_OUT}/x.txt)

# convert on real clips: AMC -> BVH -> AMC (+ ASF), and the input is never overwritten.
if(EXISTS ${MM_CLI_DATA}/INDEX.tsv)
  mm_cli_test(convert_amc_to_bvh 0 "wrote .*16_15.bvh: 31 joints, 471 frames at 120 Hz"
              convert ${MM_CLI_DATA}/cmu/amc/16_15.amc -o ${MM_CLI_OUT}/16_15.bvh --force)
  set_tests_properties(cli.convert_amc_to_bvh PROPERTIES FIXTURES_SETUP cli_bvh)
  mm_cli_test(convert_bvh_to_amc 0 "wrote .*16_15_back.amc: 471 frames"
              convert ${MM_CLI_OUT}/16_15.bvh -o ${MM_CLI_OUT}/16_15_back.amc --force)
  set_tests_properties(cli.convert_bvh_to_amc PROPERTIES FIXTURES_REQUIRED cli_bvh)
  mm_cli_test(convert_refuses_input nonzero "is an input"
              convert ${MM_CLI_OUT}/16_15.bvh -o ${MM_CLI_OUT}/16_15.bvh)
  set_tests_properties(cli.convert_refuses_input PROPERTIES FIXTURES_REQUIRED cli_bvh)
  mm_cli_test(convert_refuses_input_even_forced nonzero "is an input"
              convert ${MM_CLI_OUT}/16_15.bvh -o ${MM_CLI_OUT}/16_15.bvh --force)
  set_tests_properties(cli.convert_refuses_input_even_forced PROPERTIES FIXTURES_REQUIRED cli_bvh)
  mm_cli_test(convert_real_bvh 0 "wrote .*imusim_16_15.amc: 471 frames"
              convert ${MM_CLI_DATA}/cmu/bvh/16_15.bvh -o ${MM_CLI_OUT}/imusim_16_15.amc --force)
endif()
