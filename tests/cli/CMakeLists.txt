# Command-line tests: exit codes and messages checked by regular expressions.
# Data-dependent tests need ../shared/mocap beside the checkout (or $MODEMORPH_DATA); they are left out when it is
# absent, except in CI (ENV CI=true), where a missing data folder must fail.
set(MM_CLI $<TARGET_FILE:modemorph>)
set(MM_BROKEN ${CMAKE_CURRENT_SOURCE_DIR}/../data/broken)
set(MM_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/../data)
if(DEFINED ENV{MODEMORPH_DATA})
  set(MM_DATA $ENV{MODEMORPH_DATA})
else()
  set(MM_DATA ${PROJECT_SOURCE_DIR}/../shared/mocap)
endif()

function(mm_cli_test name)
  cmake_parse_arguments(T "WILL_FAIL" "PASS;FAIL" "ARGS" ${ARGN})
  add_test(NAME cli.${name} COMMAND ${MM_CLI} ${T_ARGS})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 60)
  if(T_PASS)
    set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${T_PASS}")
  endif()
  if(T_FAIL)
    set_tests_properties(cli.${name} PROPERTIES FAIL_REGULAR_EXPRESSION "${T_FAIL}")
  endif()
  if(T_WILL_FAIL)
    set_tests_properties(cli.${name} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

# Without data: the project's own fixtures.
mm_cli_test(info_small ARGS info ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc
            PASS "4 joints \\(root \\+ 3 bones\\), 13 dofs.*frames: 3.*duration: 0.017 s")
mm_cli_test(info_asf_only ARGS info ${MM_FIXTURES}/small.asf --bones PASS "ltibia +parent lfemur +dofs rx")
# A broken file: non-zero exit (WILL_FAIL), and the message names file:line:column.
mm_cli_test(info_broken_exit ARGS info ${MM_FIXTURES}/small.asf ${MM_BROKEN}/nan_value.amc WILL_FAIL)
mm_cli_test(info_broken_message ARGS info ${MM_FIXTURES}/small.asf ${MM_BROKEN}/nan_value.amc
            PASS "nan_value.amc:11:11: 'nan' is not a finite number")
mm_cli_test(info_broken_asf ARGS info ${MM_BROKEN}/cyclic_hierarchy.asf PASS "cyclic_hierarchy.asf:46:1: cyclic hierarchy")
mm_cli_test(info_missing_file_exit ARGS info ${MM_BROKEN}/does_not_exist.asf WILL_FAIL)
mm_cli_test(info_unsupported_exit ARGS info ${MM_FIXTURES}/small.txt WILL_FAIL)
mm_cli_test(info_unsupported_message ARGS info ${MM_FIXTURES}/small.txt PASS "unsupported extension '.txt'")
mm_cli_test(info_no_args_exit ARGS info WILL_FAIL)
mm_cli_test(info_help ARGS info --help PASS "SKELETON.asf \\[MOTION.amc\\]")

if(EXISTS ${MM_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_cli_test(info_hdm05 ARGS info ${MM_DATA}/hdm05/asf/HDM_bd.asf
              ${MM_DATA}/hdm05/amc/squat1Reps/HDM_bd_squat1Reps_001_120.amc
              PASS "31 joints.*62 dofs.*standing height \\(rest pose\\): 1\\.[4-9][0-9]* m.*frames: 140.*frame rate: 120 Hz.*duration: 1\\.158 s")
  mm_cli_test(info_cmu_paired ARGS info ${MM_DATA}/cmu/amc/35_07.amc
              PASS "cmu/asf/35\\.asf.*31 joints.*frames: 360")
  mm_cli_test(info_cmu_fps ARGS info ${MM_DATA}/cmu/amc/35_07.amc --fps 30 PASS "frame rate: 30 Hz.*duration: 11\\.967 s")
  mm_cli_test(info_mismatched_pair ARGS info ${MM_DATA}/cmu/asf/35.asf ${MM_FIXTURES}/small.amc WILL_FAIL)
else()
  message(STATUS "modemorph: mocap data not found at ${MM_DATA}; data-dependent CLI tests left out")
endif()
