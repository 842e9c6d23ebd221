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

# Tests defined in the blocks that need the mocap data carry the CTest label `data` (added at the end of this file,
# after every LABELS property is set), so that `ctest -LE data` runs anywhere.
set(MM_DATA_TEST_NAMES "")
macro(mm_data_block_begin)
  get_property(mm_tests_before DIRECTORY PROPERTY TESTS)
endmacro()
macro(mm_data_block_end)
  get_property(mm_tests_after DIRECTORY PROPERTY TESTS)
  foreach(t ${mm_tests_after})
    if(NOT t IN_LIST mm_tests_before)
      list(APPEND MM_DATA_TEST_NAMES ${t})
    endif()
  endforeach()
endmacro()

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

# preprocess: Lee-Shin filter, normalisation, resampling; outputs in the build folder, inputs never replaced.
set(MM_OUT ${CMAKE_CURRENT_BINARY_DIR})
mm_cli_test(preprocess_small ARGS preprocess ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc -o ${MM_OUT}/pre_small.amc
            PASS "wrote .*pre_small\\.amc: 1 frames at 30 Hz \\(from 3 at 120 Hz; filter binomial 5, normalise on\\)")
mm_cli_test(preprocess_keep_rate ARGS preprocess ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc
            -o ${MM_OUT}/pre_small_120.amc --no-resample --no-filter --no-normalize PASS "3 frames at 120 Hz.*filter off, normalise off")
mm_cli_test(preprocess_refuses_input_exit ARGS preprocess ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc
            -o ${MM_FIXTURES}/small.amc WILL_FAIL)
mm_cli_test(preprocess_refuses_input_message ARGS preprocess ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc
            -o ${MM_FIXTURES}/small.amc PASS "refusing to overwrite an input file")
mm_cli_test(preprocess_even_width ARGS preprocess ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc
            -o ${MM_OUT}/pre_bad.amc --filter-width 4 PASS "filter width must be an odd number")
mm_cli_test(preprocess_no_output_exit ARGS preprocess ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc WILL_FAIL)
mm_cli_test(preprocess_broken_message ARGS preprocess ${MM_FIXTURES}/small.asf ${MM_BROKEN}/nan_value.amc
            -o ${MM_OUT}/pre_bad.amc PASS "nan_value.amc:11:11: 'nan' is not a finite number")

if(EXISTS ${MM_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_data_block_begin()
  mm_cli_test(info_hdm05 ARGS info ${MM_DATA}/hdm05/asf/HDM_bd.asf
              ${MM_DATA}/hdm05/amc/squat1Reps/HDM_bd_squat1Reps_001_120.amc
              PASS "31 joints.*62 dofs.*standing height \\(rest pose\\): 1\\.[4-9][0-9]* m.*frames: 140.*frame rate: 120 Hz.*duration: 1\\.158 s")
  mm_cli_test(info_cmu_paired ARGS info ${MM_DATA}/cmu/amc/35_07.amc
              PASS "cmu/asf/35\\.asf.*31 joints.*frames: 360")
  mm_cli_test(info_cmu_fps ARGS info ${MM_DATA}/cmu/amc/35_07.amc --fps 30 PASS "frame rate: 30 Hz.*duration: 11\\.967 s")
  mm_cli_test(info_mismatched_pair ARGS info ${MM_DATA}/cmu/asf/35.asf ${MM_FIXTURES}/small.amc WILL_FAIL)
  mm_cli_test(preprocess_hdm05_kick ARGS preprocess ${MM_DATA}/hdm05/asf/HDM_bd.asf
              ${MM_DATA}/hdm05/amc/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc -o ${MM_OUT}/pre_kick.amc
              PASS "41 frames at 30 Hz \\(from 161 at 120 Hz; filter binomial 5, normalise on\\)")
  mm_cli_test(preprocess_hdm05_50hz ARGS preprocess ${MM_DATA}/hdm05/asf/HDM_bd.asf
              ${MM_DATA}/hdm05/amc/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc -o ${MM_OUT}/pre_kick50.amc
              --fps 50 --filter-sigma 1.5 PASS "67 frames at 50 Hz.*filter gaussian sigma 1\\.5")
  mm_data_block_end()
else()
  message(STATUS "modemorph: mocap data not found at ${MM_DATA}; data-dependent CLI tests left out")
endif()

# Exit codes (0 ok, 1 bad input, 2 usage, 4 write failed) and messages, for manifest, build, synth and table.
# mm_cli_exit(name CODE n [PASS regex] [FSIZE blocks] ARGS ...): the output must match "regex.*exit=n".
set(MM_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${MM_WORK})
set(MM_CLI_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/../data/cli)
function(mm_cli_exit name)
  cmake_parse_arguments(T "" "CODE;PASS;FSIZE" "ARGS;FIXTURES;SETUP;DEPENDS" ${ARGN})
  set(limit "")
  if(T_FSIZE)
    set(limit --fsize ${T_FSIZE})
  endif()
  add_test(NAME cli.${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_code.sh ${limit} ${MM_CLI} ${T_ARGS})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120 PASS_REGULAR_EXPRESSION "${T_PASS}.*exit=${T_CODE}\n")
  if(T_FIXTURES)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "${T_FIXTURES}")
  endif()
  if(T_SETUP)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP "${T_SETUP}")
  endif()
  if(T_DEPENDS)
    set_tests_properties(cli.${name} PROPERTIES DEPENDS "${T_DEPENDS}")
  endif()
endfunction()

# A missing input file is bad input (1) naming the file; a missing required option is a usage error (2).
mm_cli_exit(build_missing_manifest CODE 1 ARGS build ${MM_WORK}/no_such.toml -o ${MM_WORK}/x.mmm
            PASS "no_such.toml: cannot open: file does not exist")
mm_cli_exit(synth_missing_model CODE 1 ARGS synth ${MM_WORK}/no_such.mmm -o ${MM_WORK}/x.amc
            PASS "no_such.mmm: cannot open: file does not exist")
mm_cli_exit(table_missing_manifest CODE 1 ARGS table ${MM_WORK}/no_such.toml PASS "no_such.toml: cannot open: file does not exist")
mm_cli_exit(build_no_output CODE 2 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml PASS "--output is required")
# Bad input (1): a bad manifest line names file:line:column; a cell outside the modes names the cell.
mm_cli_exit(build_bad_manifest_line CODE 1 ARGS build ${MM_CLI_FIXTURES}/bad_fps.toml -o ${MM_WORK}/x.mmm
            PASS "bad_fps.toml:5:[0-9]+: [^\n]*fps")
mm_cli_exit(table_bad_manifest_line CODE 1 ARGS table ${MM_CLI_FIXTURES}/bad_fps.toml PASS "bad_fps.toml:5:[0-9]+: [^\n]*fps")
mm_cli_exit(synth_bad_manifest_line CODE 1 ARGS synth ${MM_CLI_FIXTURES}/bad_fps.toml -o ${MM_WORK}/x.amc
            PASS "bad_fps.toml:5:[0-9]+: [^\n]*fps")
mm_cli_exit(build_bad_cell CODE 1 ARGS build ${MM_CLI_FIXTURES}/bad_cell.toml -o ${MM_WORK}/x.mmm
            PASS "bad_cell.toml:42:[0-9]+: [^\n]*walk")
mm_cli_exit(manifest_no_index CODE 1 ARGS manifest --data ${MM_WORK}/no_such_root --styles walk PASS "INDEX.tsv")
mm_cli_exit(manifest_no_styles CODE 2 ARGS manifest --data ${MM_WORK}/no_such_root PASS "--styles is required")

if(EXISTS ${MM_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_data_block_begin()
  # A small model, built twice: both files must be identical (determinism across runs).
  mm_cli_exit(build_model CODE 0 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA} -o ${MM_WORK}/model.mmm
              PASS "wrote" SETUP cli_model)
  mm_cli_exit(build_model_again CODE 0 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA}
              -o ${MM_WORK}/model_again.mmm PASS "wrote" SETUP cli_model_again)
  add_test(NAME cli.build_is_deterministic COMMAND ${CMAKE_COMMAND} -E compare_files ${MM_WORK}/model.mmm
           ${MM_WORK}/model_again.mmm)
  set_tests_properties(cli.build_is_deterministic PROPERTIES LABELS cli FIXTURES_REQUIRED "cli_model;cli_model_again")

  # Bad weights and ranks.
  mm_cli_exit(synth_unknown_style CODE 1 ARGS synth ${MM_WORK}/model.mmm --style walk -o ${MM_WORK}/x.amc
              PASS "--style: 'walk' is not a label of mode style \\(labels: rotateArms\\)" FIXTURES cli_model)
  mm_cli_exit(synth_unknown_mode CODE 1 ARGS synth ${MM_WORK}/model.mmm --weights mood=happy -o ${MM_WORK}/x.amc
              PASS "no mode 'mood'" FIXTURES cli_model)
  mm_cli_exit(synth_ranks_not_numbers CODE 2 ARGS synth ${MM_WORK}/model.mmm --ranks a,b -o ${MM_WORK}/x.amc
              PASS "--ranks 'a,b'" FIXTURES cli_model)
  mm_cli_exit(synth_ranks_wrong_count CODE 1 ARGS synth ${MM_WORK}/model.mmm --ranks 2,2 -o ${MM_WORK}/x.amc
              PASS "expected 5 ranks, one per mode, got 2" FIXTURES cli_model)

  # Writes that fail (4) say what failed; an input is never overwritten without --force; an earlier file survives.
  mm_cli_exit(synth_write_under_a_file CODE 4 ARGS synth ${MM_WORK}/model.mmm -o /etc/passwd/x.amc
              PASS "/etc/passwd/x.amc" FIXTURES cli_model)
  mm_cli_exit(synth_write_no_folder CODE 4 ARGS synth ${MM_WORK}/model.mmm -o ${MM_WORK}/no_such_dir/x.amc
              PASS "no_such_dir/x.amc" FIXTURES cli_model)
  # synth can only write clips, so `synth model.mmm -o model.mmm` is refused before anything is written.
  mm_cli_exit(synth_refuses_to_overwrite_input CODE 4 ARGS synth ${MM_WORK}/model.mmm -o ${MM_WORK}/model.mmm
              PASS "model.mmm: unknown output type '.mmm'" FIXTURES cli_model)
  mm_cli_exit(build_write_under_a_file CODE 4 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA}
              -o /etc/passwd/x.mmm PASS "/etc/passwd/x.mmm")
  mm_cli_exit(build_refuses_to_overwrite_manifest CODE 4 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA}
              -o ${MM_CLI_FIXTURES}/rotate_arms.toml PASS "refusing to overwrite an input file")
  mm_cli_exit(manifest_write_under_a_file CODE 4 ARGS manifest --data ${MM_DATA} --styles rotateArmsBothBackward1Reps
              -o /etc/passwd/x.toml PASS "/etc/passwd/x.toml")
  mm_cli_exit(table_write_under_a_file CODE 4 ARGS table ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA}
              --md /etc/passwd/x.md PASS "/etc/passwd/x.md")
  # Disk full while replacing an earlier output (file size limit, works as root): the earlier file stays intact.
  mm_cli_exit(synth_earlier CODE 0 ARGS synth ${MM_WORK}/model.mmm -o ${MM_WORK}/earlier.amc PASS "wrote"
              FIXTURES cli_model SETUP cli_earlier)
  add_test(NAME cli.synth_earlier_copy COMMAND ${CMAKE_COMMAND} -E copy ${MM_WORK}/earlier.amc ${MM_WORK}/earlier.copy)
  set_tests_properties(cli.synth_earlier_copy PROPERTIES LABELS cli FIXTURES_REQUIRED cli_earlier
                       FIXTURES_SETUP cli_earlier_copy)
  mm_cli_exit(synth_disk_full_keeps_earlier CODE 4 FSIZE 1 ARGS synth ${MM_WORK}/model.mmm --actor bk
              -o ${MM_WORK}/earlier.amc PASS "earlier.amc" FIXTURES "cli_model;cli_earlier_copy" SETUP cli_disk_full)
  add_test(NAME cli.synth_earlier_intact COMMAND ${CMAKE_COMMAND} -E compare_files ${MM_WORK}/earlier.amc
           ${MM_WORK}/earlier.copy)
  set_tests_properties(cli.synth_earlier_intact PROPERTIES LABELS cli FIXTURES_REQUIRED "cli_earlier_copy;cli_disk_full")
  mm_data_block_end()
endif()
# A truncated model file is bad input naming the file.
mm_cli_exit(synth_truncated_model CODE 1 ARGS synth ${MM_CLI_FIXTURES}/truncated.mmm -o ${MM_WORK}/x.amc
            PASS "truncated.mmm[^\n]*32-byte header")

# --- convert (BVH helper): exit code and message checked together by run_expect.cmake ---
set(MM_CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${MM_CLI_OUT})
if(DEFINED ENV{MODEMORPH_DATA})
  set(MM_CLI_DATA $ENV{MODEMORPH_DATA})
else()
  set(MM_CLI_DATA ${PROJECT_SOURCE_DIR}/../shared/mocap)
endif()


# mm_cli_expect(NAME CODE REGEX ARGS...): runs `modemorph ARGS...`, expects exit CODE (or "nonzero") and REGEX.
function(mm_cli_expect name code regex)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:modemorph>;${ARGN}" -DEXPECT_CODE=${code}
                   "-DREGEX=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# convert: usage and bad input.
mm_cli_expect(convert_help 0 "AMC and BVH" convert --help)
mm_cli_expect(convert_bad_bvh nonzero "bvh_nan.bvh:20:8: expected a finite number"
            convert ${MM_BROKEN}/bvh_nan.bvh -o ${MM_CLI_OUT}/never.bvh)
mm_cli_expect(convert_truncated_bvh nonzero "bvh_truncated.bvh:21:[0-9]+: frame 3 has 4 values, expected 9"
            convert ${MM_BROKEN}/bvh_truncated.bvh -o ${MM_CLI_OUT}/never.amc)
mm_cli_expect(convert_bad_extension nonzero "unsupported output extension '.txt'"
            convert ${MM_BROKEN}/bvh_nan.bvh -o ${MM_CLI_OUT}/x.txt)

# convert on real clips: AMC -> BVH -> AMC (+ ASF), and the input is never overwritten.
if(EXISTS ${MM_CLI_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_data_block_begin()
  mm_cli_expect(convert_amc_to_bvh 0 "wrote .*16_15.bvh: 31 joints, 471 frames at 120 Hz"
              convert ${MM_CLI_DATA}/cmu/amc/16_15.amc -o ${MM_CLI_OUT}/16_15.bvh --force)
  set_tests_properties(cli.convert_amc_to_bvh PROPERTIES FIXTURES_SETUP cli_bvh)
  mm_cli_expect(convert_bvh_to_amc 0 "wrote .*16_15_back.amc: 471 frames"
              convert ${MM_CLI_OUT}/16_15.bvh -o ${MM_CLI_OUT}/16_15_back.amc --force)
  set_tests_properties(cli.convert_bvh_to_amc PROPERTIES FIXTURES_REQUIRED cli_bvh)
  mm_cli_expect(convert_refuses_input nonzero "is an input"
              convert ${MM_CLI_OUT}/16_15.bvh -o ${MM_CLI_OUT}/16_15.bvh)
  set_tests_properties(cli.convert_refuses_input PROPERTIES FIXTURES_REQUIRED cli_bvh)
  mm_cli_expect(convert_refuses_input_even_forced nonzero "is an input"
              convert ${MM_CLI_OUT}/16_15.bvh -o ${MM_CLI_OUT}/16_15.bvh --force)
  set_tests_properties(cli.convert_refuses_input_even_forced PROPERTIES FIXTURES_REQUIRED cli_bvh)
  mm_cli_expect(convert_real_bvh 0 "wrote .*imusim_16_15.amc: 471 frames"
              convert ${MM_CLI_DATA}/cmu/bvh/16_15.bvh -o ${MM_CLI_OUT}/imusim_16_15.amc --force)
  mm_data_block_end()
endif()

# dtw: a real pair (IMDTW, picture and path written), an unknown feature, a one-frame clip.
mm_cli_expect(dtw_help 0 "--algorithm" dtw --help)
mm_cli_expect(dtw_unknown_feature 1 "unknown feature 'nose_acc'; expected one of: com_acc"
              dtw ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc --features nose_acc)
if(EXISTS ${MM_CLI_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_data_block_begin()
  mm_cli_expect(dtw_walks 0 "358 x 406 frames.*imdtw.*cost [0-9.]+.*cells evaluated [0-9]+.*wrote .*dtw_walks.png"
                dtw ${MM_CLI_DATA}/cmu/amc/35_01.amc ${MM_CLI_DATA}/cmu/amc/35_02.amc --features com_acc,feet_acc:2
                --png ${MM_CLI_OUT}/dtw_walks.png --path ${MM_CLI_OUT}/dtw_walks.csv --force)
  mm_cli_expect(dtw_exact 0 "exact.*cells evaluated 145348"
                dtw ${MM_CLI_DATA}/cmu/amc/35_01.amc ${MM_CLI_DATA}/cmu/amc/35_02.amc --features com_acc,feet_acc:2
                --algorithm exact)
  mm_data_block_end()
endif()

# report: `report --quick` into a temporary folder (files, Markdown, links), a failed section, a read-only folder.
if(EXISTS ${MM_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_data_block_begin()
  add_test(NAME cli.report_quick
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:modemorph> -DDATA=${MM_DATA} -DWORK=${MM_WORK}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/report_check.cmake)
  set_tests_properties(cli.report_quick PROPERTIES LABELS cli TIMEOUT 300)
  mm_data_block_end()
endif()

# --- decomp: build/table --method, and compare (exit codes, messages, outputs) ---
mm_cli_exit(compare_missing_manifest CODE 1 ARGS compare ${MM_WORK}/no_such.toml PASS "no_such.toml")
mm_cli_exit(build_unknown_method CODE 2 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml -o ${MM_WORK}/x.mmm --method tucker
            --ranks 2,2,1,1,1 PASS "--method: unknown decomposition method 'tucker'; expected one of: st-hosvd, hosvd, hooi")
mm_cli_exit(build_hooi_needs_ranks CODE 2 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml -o ${MM_WORK}/x.mmm --method hooi
            PASS "--method hooi refines a truncated model: give --ranks")
mm_cli_exit(build_hooi_options_need_hooi CODE 2 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml -o ${MM_WORK}/x.mmm
            --ranks 2,2,1,1,1 --hooi-iterations 3 PASS "need --method hooi")
mm_cli_exit(build_bad_rank_list CODE 2 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml -o ${MM_WORK}/x.mmm --ranks 2,,1
            PASS "--ranks '2,,1': expected positive integers")
mm_cli_exit(build_bad_threads CODE 2 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml -o ${MM_WORK}/x.mmm --threads -1
            PASS "--threads: Value -1 not in range 0 to 256")
mm_cli_exit(table_unknown_method CODE 2 ARGS table ${MM_CLI_FIXTURES}/rotate_arms.toml --method svd
            PASS "unknown decomposition method 'svd'")
mm_cli_exit(compare_bad_sizes CODE 2 ARGS compare ${MM_CLI_FIXTURES}/rotate_arms.toml --sizes 0.1,1.5 PASS "--sizes '0.1,1.5'")
if(EXISTS ${MM_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_data_block_begin()
  mm_cli_exit(build_hooi CODE 0 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA} -o ${MM_WORK}/hooi.mmm
              --method hooi --ranks 5,8,2,1,2 --hooi-iterations 20
              PASS "truncated by hooi to 5 8 2 1 2: [0-9]+ stored numbers, E = [0-9.e+-]+ degrees.*HOOI: [0-9]+ sweeps.*wrote"
              SETUP cli_hooi)
  mm_cli_exit(synth_from_hooi CODE 0 ARGS synth ${MM_WORK}/hooi.mmm --actor bd:0.5,bk:0.5 -o ${MM_WORK}/hooi_blend.bvh
              PASS "wrote .*hooi_blend.bvh: [0-9]+ frames" FIXTURES cli_hooi)
  mm_cli_exit(build_rank_out_of_range CODE 1 ARGS build ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA}
              -o ${MM_WORK}/x.mmm --method st-hosvd --ranks 5,8,2,3,2 PASS "rank 3 for mode 'style' is outside 1..1")
  mm_cli_exit(table_hooi CODE 0 ARGS table ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA} --method hooi
              --hooi-iterations 5 PASS "computed by hooi at its ranks")
  mm_cli_exit(compare_small CODE 0 ARGS compare ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA} -q --sizes 0.1
              --targets 2 --md ${MM_WORK}/compare.md --csv ${MM_WORK}/compare.csv --skating-md ${MM_WORK}/skating.md
              --skating-csv ${MM_WORK}/skating.csv --force
              PASS "wrote .*compare.md.*wrote .*compare.csv.*wrote .*skating.md.*wrote .*skating.csv")
  mm_cli_exit(compare_alignment CODE 0 ARGS compare ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA} -q --sizes 0.1
              --targets 2 --md ${MM_WORK}/compare_a.md --alignment-md ${MM_WORK}/compare_alignment.md --force
              PASS "wrote .*compare_a.md.*wrote .*compare_alignment.md")
  mm_cli_exit(compare_stdout CODE 0 ARGS compare ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA} -q --sizes 0.1
              --targets 2 PASS "Equal stored size.*\\| 10 % = [0-9]+ \\|.*Equal error")
  mm_cli_exit(compare_write_under_a_file CODE 4 ARGS compare ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA} -q
              --sizes 0.1 --targets 2 --md /etc/passwd/x.md PASS "/etc/passwd/x.md")
  mm_cli_exit(compare_refuses_input CODE 4 ARGS compare ${MM_CLI_FIXTURES}/rotate_arms.toml --data ${MM_DATA} -q
              --sizes 0.1 --targets 2 --md ${MM_CLI_FIXTURES}/rotate_arms.toml PASS "refusing to overwrite an input file")
  mm_data_block_end()
endif()

# --- sparse data sets: manifests with empty cells, `modemorph holdout` ---
mm_cli_expect(holdout_help 0 "--fraction" holdout --help)
mm_cli_expect(holdout_missing_manifest 1 "no_such.toml" holdout ${MM_CLI_OUT}/no_such.toml)
mm_cli_expect(holdout_bad_ranks 2 "--ranks 'a,b'" holdout ${MM_CLI_FIXTURES}/sparse_rotate_arms.toml --ranks a,b)
mm_cli_expect(holdout_hide_and_fraction 2 "excludes" holdout ${MM_CLI_FIXTURES}/sparse_rotate_arms.toml --hide 2
              --fraction 0.2)
mm_cli_expect(sparse_label_without_clip 1 "sparse_no_dg.toml[^\n]*label 'dg' of mode 'actor' has no observed cell"
              build ${MM_CLI_FIXTURES}/sparse_no_dg.toml -o ${MM_CLI_OUT}/never.mmm)
if(EXISTS ${MM_CLI_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_data_block_begin()
  mm_cli_expect(sparse_build 0 "2 missing cells estimated by low-rank completion \\(ranks [0-9]+ 62 3 1 1\\): [0-9]+ iterations.*full-rank reconstruction \\(observed cells\\): E = [0-9.e-]+ degrees.*wrote"
                build ${MM_CLI_FIXTURES}/sparse_rotate_arms.toml --data ${MM_CLI_DATA} -o ${MM_CLI_OUT}/sparse.mmm --force)
  mm_cli_expect(sparse_manifest_allow_missing 0 "12 cells \\(2 actors x 1 styles x 6 repetitions\\), 2 of them empty"
                manifest --data ${MM_CLI_DATA} --styles grabHighR --actors bd,bk --repetitions 6 --allow-missing
                -o ${MM_CLI_OUT}/sparse_grab.toml --force)
  # --alignment auto (the default) measures the candidates and says what it chose; dtw writes the paper's as is.
  mm_cli_expect(manifest_chooses_alignment 0
                "^wrote [^\n]*8 cells.*alignment: [^\n]*\\(mean event spread [0-9.]+; linear [0-9.]+, the paper's [0-9.]+\\)"
                manifest --data ${MM_CLI_DATA} --styles rotateArmsBothBackward1Reps --actors bd,bk
                -o ${MM_CLI_OUT}/auto_alignment.toml --force)
  mm_cli_expect(manifest_papers_alignment 0 "^wrote [^\n]*8 cells[^\n]*\n$"
                manifest --data ${MM_CLI_DATA} --styles rotateArmsBothBackward1Reps --actors bd,bk --alignment dtw
                -o ${MM_CLI_OUT}/paper_alignment.toml --force)
  mm_cli_expect(sparse_manifest_without_flag 1 "subject bd has only 4 takes of grabHighR, fewer than the 7"
                manifest --data ${MM_CLI_DATA} --styles grabHighR --actors bd,bk --repetitions 7)
  mm_cli_expect(holdout_each_cell 0 "holdout sparse-rotate-arms: 5 hidden cells; E completion [0-9.]+, baseline [0-9.]+ degrees"
                holdout ${MM_CLI_FIXTURES}/sparse_rotate_arms.toml --data ${MM_CLI_DATA} --md ${MM_CLI_OUT}/holdout.md
                --csv ${MM_CLI_OUT}/holdout.csv --force)
  mm_cli_expect(holdout_too_many 1 "cannot hide 9 cells"
                holdout ${MM_CLI_FIXTURES}/sparse_rotate_arms.toml --data ${MM_CLI_DATA} --hide 9)
  mm_cli_expect(holdout_write_under_a_file 4 "/etc/passwd/x.md"
                holdout ${MM_CLI_FIXTURES}/sparse_rotate_arms.toml --data ${MM_CLI_DATA} --cells 1 --md /etc/passwd/x.md)
  mm_data_block_end()
endif()
# Every command's errors: exit code and message (missing inputs are bad input, 1, naming the file;
# usage errors 2; no display 3; failed writes 4).
set(MM_NOFILE ${MM_WORK}/no_such_file)
set(MM_MISSING "no_such_file[^\n]*: cannot open: file does not exist")
mm_cli_expect(info_missing_file 1 "${MM_MISSING}" info ${MM_NOFILE}.asf)
mm_cli_expect(info_missing_motion 1 "${MM_MISSING}" info ${MM_FIXTURES}/small.asf ${MM_NOFILE}.amc)
mm_cli_expect(info_no_args 2 "files is required" info)
mm_cli_expect(render_missing_file 1 "modemorph render: [^\n]*${MM_MISSING}" render ${MM_FIXTURES}/small.asf ${MM_NOFILE}.amc
              -o ${MM_CLI_OUT}/never.png)
mm_cli_expect(render_bad_size 2 "--size must be WIDTHxHEIGHT between 16 and 8192, got '12x'" render ${MM_FIXTURES}/small.asf
              ${MM_FIXTURES}/small.amc --size 12x -o ${MM_CLI_OUT}/never.png)
mm_cli_expect(render_frames_outside 1 "frames 5\\.\\.9 are outside the clip" render ${MM_FIXTURES}/small.asf
              ${MM_FIXTURES}/small.amc --frames 5:9 -o ${MM_CLI_OUT}/never_%04d.png)
mm_cli_expect(render_unknown_trail 1 "--trail: no joint named 'nose'" render ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc
              --trail nose -o ${MM_CLI_OUT}/never.png)
mm_cli_expect(render_broken_motion 1 "nan_value.amc:11:11: 'nan' is not a finite number" render ${MM_FIXTURES}/small.asf
              ${MM_BROKEN}/nan_value.amc -o ${MM_CLI_OUT}/never.png)
mm_cli_expect(convert_missing_input 1 "modemorph convert: [^\n]*${MM_MISSING}" convert ${MM_NOFILE}.bvh -o ${MM_CLI_OUT}/never.amc)
mm_cli_expect(convert_missing_asf 1 "${MM_MISSING}" convert ${MM_FIXTURES}/small.amc --asf ${MM_NOFILE}.asf
              -o ${MM_CLI_OUT}/never.bvh)
mm_cli_expect(convert_no_output 2 "--output is required" convert ${MM_FIXTURES}/small.amc)
mm_cli_expect(preprocess_missing_skeleton 1 "modemorph preprocess: [^\n]*${MM_MISSING}" preprocess ${MM_NOFILE}.asf
              ${MM_FIXTURES}/small.amc -o ${MM_CLI_OUT}/never.amc)
mm_cli_expect(preprocess_missing_motion 1 "${MM_MISSING}" preprocess ${MM_FIXTURES}/small.asf ${MM_NOFILE}.amc
              -o ${MM_CLI_OUT}/never.amc)
mm_cli_expect(preprocess_no_output 2 "--output is required" preprocess ${MM_FIXTURES}/small.asf ${MM_FIXTURES}/small.amc)
mm_cli_expect(features_missing_file 1 "${MM_MISSING}" features ${MM_FIXTURES}/small.asf ${MM_NOFILE}.amc
              -o ${MM_CLI_OUT}/never.csv)
mm_cli_expect(features_bad_sex 2 "--sex: robot not in \\{male,female\\}" features ${MM_FIXTURES}/small.asf
              ${MM_FIXTURES}/small.amc --sex robot -o ${MM_CLI_OUT}/never.csv)
mm_cli_expect(features_broken_motion 1 "nan_value.amc:11:11: 'nan' is not a finite number" features ${MM_FIXTURES}/small.asf
              ${MM_BROKEN}/nan_value.amc -o ${MM_CLI_OUT}/never.csv)
mm_cli_expect(dtw_missing_file 1 "modemorph dtw: [^\n]*${MM_MISSING}" dtw ${MM_NOFILE}.amc ${MM_FIXTURES}/small.amc
              --asf ${MM_FIXTURES}/small.asf)
mm_cli_expect(dtw_bad_algorithm 2 "--algorithm: fast not in \\{exact,imdtw\\}" dtw ${MM_FIXTURES}/small.amc
              ${MM_FIXTURES}/small.amc --asf ${MM_FIXTURES}/small.asf --algorithm fast)
mm_cli_expect(table_no_args 2 "manifest is required" table)
mm_cli_expect(unknown_command 2 "The following argument was not expected: frobnicate" frobnicate)
if(TARGET modemorph_render)
  # The interactive app without a display: exit 3, pointing to xvfb-run and the offscreen mode.
  add_test(NAME cli.gui_no_display
           COMMAND ${CMAKE_COMMAND} "-DCMD=${CMAKE_COMMAND};-E;env;--unset=DISPLAY;--unset=WAYLAND_DISPLAY;$<TARGET_FILE:modemorph>;gui;--builtin"
                   -DEXPECT_CODE=3 "-DREGEX=no display.*xvfb-run -a modemorph" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
  set_tests_properties(cli.gui_no_display PROPERTIES LABELS cli)
  mm_cli_expect(gui_bad_size 2 "--size expects WxH between 64 and 8192, got '10x10'" gui --builtin --size 10x10)
  mm_cli_expect(gui_missing_manifest 1 "${MM_MISSING}" gui ${MM_NOFILE}.toml)
endif()
if(EXISTS ${MM_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_data_block_begin()
  # --ranks outside 1..full rank of a mode is an error naming the mode and its full rank (the GUI's sliders clamp).
  mm_cli_exit(synth_rank_above_full CODE 1 ARGS synth ${MM_WORK}/model.mmm --ranks 1,1,1,1,9 -o ${MM_WORK}/x.amc
              PASS "--ranks: rank 9 for mode 'repetition' is outside 1\\.\\.2 \\(its full rank is 2\\)" FIXTURES cli_model)
  mm_cli_exit(synth_rank_zero CODE 1 ARGS synth ${MM_WORK}/model.mmm --ranks 0,1,1,1,1 -o ${MM_WORK}/x.amc
              PASS "--ranks: rank 0 for mode '[a-z]+' is outside 1\\.\\.[0-9]+" FIXTURES cli_model)
  mm_data_block_end()
endif()

# render: the centre of mass as a trail (de Leva body model) beside a joint trail, with flight marks.
if(EXISTS ${MM_DATA}/INDEX.tsv OR "$ENV{CI}" STREQUAL "true")
  mm_data_block_begin()
  mm_cli_expect(render_com_trail 0 "flight: 1 phase\\(s\\).*wrote .*hop_com.png \\(frame 50, 320x180\\)"
                render ${MM_DATA}/hdm05/asf/HDM_bd.asf ${MM_DATA}/hdm05/amc/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_004_120.amc
                --frame 50 --trail com,lfoot --mark flight --size 320x180 -o ${MM_CLI_OUT}/hop_com.png --force)
  mm_data_block_end()
endif()

# Under ThreadSanitizer (preset tsan) the disk-full test cannot run: clang 14's TSan runtime itself dies
# with SIGBUS at start-up when the file size limit is small (even `modemorph --help` under `ulimit -f 1000`; fine
# at 100000 blocks). The asan stage runs it; here it and the check that depends on it are disabled, not failed.
if(MODEMORPH_TSAN AND TEST cli.synth_disk_full_keeps_earlier)
  set_tests_properties(cli.synth_disk_full_keeps_earlier cli.synth_earlier_intact PROPERTIES DISABLED TRUE)
endif()

foreach(t ${MM_DATA_TEST_NAMES})
  set_property(TEST ${t} APPEND PROPERTY LABELS data)
endforeach()
