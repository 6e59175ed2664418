# The bad-input corpus (docs/errors.md "The bad-input corpus"): nonsense for
# every subcommand, bad presets and damaged or foreign result files. Each case
# asserts the exit status (2: refused before any work) and that the message
# names the bad value. Included from tests/cli/CMakeLists.txt.

# Result files: built from one tiny good ED result by make_bad_results.
add_executable(make_bad_results make_bad_results.cpp)
target_include_directories(make_bad_results PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(make_bad_results PRIVATE ${HDF5_C_LIBRARIES})
set(BAD ${CMAKE_CURRENT_BINARY_DIR}/bad_results)
add_test(NAME cli.bad_results_setup
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_results_setup.sh $<TARGET_FILE:bagnold> $<TARGET_FILE:make_bad_results> ${BAD})
set_tests_properties(cli.bad_results_setup PROPERTIES LABELS unit TIMEOUT 60 FIXTURES_SETUP cli_bad_results)
# bagnold_cli_result_test(NAME RC REGEX ARGS...): a bagnold_cli_test on the files made above.
function(bagnold_cli_result_test name rc regex)
  bagnold_cli_test(${name} ${rc} ${regex} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED cli_bad_results)
endfunction()

# ----- report DIR: damaged, foreign and odd result files (the file named) -----
foreach(case IN ITEMS text empty truncated header_only)
  bagnold_cli_result_test(corpus_report_${case} 2 "${case}/run\\.h5: (not an HDF5 file|cannot open as HDF5)"
                          report --no-figures ${BAD}/${case})
endforeach()
bagnold_cli_result_test(corpus_report_hdf5_empty 2 "hdf5_empty/run\\.h5: not a bagnold result file \\(no string attribute 'format'\\)"
                        report --no-figures ${BAD}/hdf5_empty)
# A format attribute as h5py writes it (variable-length UTF-8) is read, not an HDF5 error.
bagnold_cli_result_test(corpus_report_vlen_foreign 2 "vlen_foreign/run\\.h5: not a bagnold result file \\(format 'netcdf4'\\)"
                        report --no-figures ${BAD}/vlen_foreign)
bagnold_cli_result_test(corpus_report_vlen_format_foreign 2 "run\\.h5: not a bagnold result file \\(format 'something-else'\\)"
                        report --no-figures ${BAD}/vlen_format_foreign)
bagnold_cli_result_test(corpus_report_vlen_format_ok 0 "report: 1 ED runs, 0 chute runs"
                        report --no-figures ${BAD}/vlen_format_ok)
bagnold_cli_result_test(corpus_report_format_number 2 "format_number/run\\.h5: not a bagnold result file \\(no string attribute 'format'\\)"
                        report --no-figures ${BAD}/format_number)
bagnold_cli_result_test(corpus_report_format_missing 2 "format_missing/run\\.h5: not a bagnold result file"
                        report --no-figures ${BAD}/format_missing)
bagnold_cli_result_test(corpus_report_format_array 2 "format_array/run\\.h5: attribute 'format' is not a scalar"
                        report --no-figures ${BAD}/format_array)
bagnold_cli_result_test(corpus_report_version_future 2 "version_future/run\\.h5: result format version 7, this bagnold reads version 1"
                        report --no-figures ${BAD}/version_future)
bagnold_cli_result_test(corpus_report_version_string 2 "version_string/run\\.h5: no integer 'format_version'"
                        report --no-figures ${BAD}/version_string)
bagnold_cli_result_test(corpus_report_kind_unknown 2 "kind_unknown/run\\.h5: a result file of kind 'frobnicate', not a run"
                        report --no-figures ${BAD}/kind_unknown)
bagnold_cli_result_test(corpus_report_kind_equilibrium 2 "kind_equilibrium/run\\.h5: an unsheared ED result \\(kind 'ed-equilibrium'"
                        report --no-figures ${BAD}/kind_equilibrium)
bagnold_cli_result_test(corpus_report_status_unknown 2 "status_unknown/run\\.h5: unknown run status 'half-done'"
                        report --no-figures ${BAD}/status_unknown)
bagnold_cli_result_test(corpus_report_status_running 2 "status_running/run\\.h5: run status 'running': the run had not finished"
                        report --no-figures ${BAD}/status_running)
bagnold_cli_result_test(corpus_report_summary_inf 2 "summary_inf/run\\.h5: summary 'Byy' is infinite"
                        report --no-figures ${BAD}/summary_inf)
bagnold_cli_result_test(corpus_report_summary_minus_inf 2 "summary_minus_inf/run\\.h5: summary 'Bxy' is infinite"
                        report --no-figures ${BAD}/summary_minus_inf)
bagnold_cli_result_test(corpus_report_summary_string 2 "summary_string/run\\.h5: /summary value 'Bxy' is a string, expected a number"
                        report --no-figures ${BAD}/summary_string)
bagnold_cli_result_test(corpus_report_summary_compound 2 "summary_compound/run\\.h5: attribute 'Bxy' has an unsupported type"
                        report --no-figures ${BAD}/summary_compound)
bagnold_cli_result_test(corpus_report_parameter_inf 2 "parameter_inf/run\\.h5: parameter 'phi' = inf is not a finite number"
                        report --no-figures ${BAD}/parameter_inf)
bagnold_cli_result_test(corpus_report_parameter_nan 2 "parameter_nan/run\\.h5: parameter 'en' = nan is not a finite number"
                        report --no-figures ${BAD}/parameter_nan)
bagnold_cli_result_test(corpus_report_parameter_array 2 "parameter_array/run\\.h5: attribute 'phi' is not a scalar"
                        report --no-figures ${BAD}/parameter_array)
bagnold_cli_result_test(corpus_report_no_summary 2 "no_summary/run\\.h5: missing group /summary"
                        report --no-figures ${BAD}/no_summary)
bagnold_cli_result_test(corpus_report_no_series 2 "no_series/run\\.h5: missing group /series"
                        report --no-figures ${BAD}/no_series)
bagnold_cli_result_test(corpus_report_duplicate 2 "duplicate/b\\.h5: the same run \\(kind and parameters\\) as a\\.h5"
                        report --no-figures ${BAD}/duplicate)
bagnold_cli_result_test(corpus_report_folder_named_h5 2 "folder_named_h5/run\\.h5: not a regular file"
                        report --no-figures ${BAD}/folder_named_h5)
bagnold_cli_result_test(corpus_report_dangling_link 2 "dangling_link/run\\.h5: not a regular file"
                        report --no-figures ${BAD}/dangling_link)
bagnold_cli_result_test(corpus_report_a_file 2 "DIR = '.*good/run\\.h5' is not a directory"
                        report --no-figures ${BAD}/good/run.h5)

# ----- ed --resume: damaged and foreign checkpoints (the file named) -----
foreach(case IN ITEMS empty header_only text)
  bagnold_cli_result_test(corpus_ed_resume_${case} 2 "'.*ckpt/${case}\\.ckpt' is not a bagnold ED checkpoint"
                          ed --resume ${BAD}/ckpt/${case}.ckpt)
endforeach()
bagnold_cli_result_test(corpus_ed_resume_truncated 2 "checkpoint '.*truncated\\.ckpt' is truncated \\(payload [0-9]+ of [0-9]+ bytes\\)"
                        ed --resume ${BAD}/ckpt/truncated.ckpt)
bagnold_cli_result_test(corpus_ed_resume_flipped 2 "checkpoint '.*flipped\\.ckpt' is corrupt \\(checksum mismatch\\)"
                        ed --resume ${BAD}/ckpt/flipped.ckpt)
bagnold_cli_result_test(corpus_ed_resume_result_file 2 "'.*ckpt/result\\.h5' is not a bagnold ED checkpoint"
                        ed --resume ${BAD}/ckpt/result.h5)
bagnold_cli_result_test(corpus_ed_resume_truncated_h5 2 "'.*truncated/run\\.h5' is not a bagnold ED checkpoint"
                        ed --resume ${BAD}/truncated/run.h5)
bagnold_cli_result_test(corpus_ed_resume_bad_sidecar 2 "--resume: its schedule file .*bad_sidecar\\.ckpt\\.json is not valid JSON"
                        ed --resume ${BAD}/ckpt/bad_sidecar.ckpt)
bagnold_cli_result_test(corpus_ed_resume_with_seed 2 "--seed cannot be combined with --resume"
                        ed --resume ${BAD}/ckpt/good.ckpt --seed 3)

# ----- bagnold theory -----
set(GC ${CMAKE_CURRENT_SOURCE_DIR}/gc_tables)
bagnold_cli_test(corpus_theory_phi_nan 2 "--phi = 'nan' is not a finite number" theory --phi nan)
bagnold_cli_test(corpus_theory_phi_inf 2 "--phi = 'inf' is not a finite number" theory --phi inf)
bagnold_cli_test(corpus_theory_phi_negative 2 "phi = -0\\.1 is outside the valid range 0 <= phi < 0\\.64" theory --phi -0.1)
bagnold_cli_test(corpus_theory_phi_rcp 2 "phi = 0\\.64 is outside the valid range" theory --phi 0.64)
bagnold_cli_test(corpus_theory_phi_step_zero 2 "--phi = '0\\.5:0\\.6:0': the step must be > 0" theory --phi 0.5:0.6:0)
bagnold_cli_test(corpus_theory_phi_too_many 2 "--phi = '0:0\\.6:1e-9' has more than 1e6 points" theory --phi 0:0.6:1e-9)
bagnold_cli_test(corpus_theory_phi_list_word 2 "--phi = 'abc' is not a finite number" theory --phi 0.5,abc)
bagnold_cli_test(corpus_theory_phi_two_colons 2 "--phi = '0\\.5:0\\.6': a range is start:stop:step" theory --phi 0.5:0.6)
bagnold_cli_test(corpus_theory_en_nan 2 "e_n = nan is outside the valid range 0 < e_n < 1" theory --phi 0.5 --en nan)
bagnold_cli_test(corpus_theory_en_zero 2 "e_n = 0 is outside the valid range 0 < e_n < 1" theory --phi 0.5 --en 0)
bagnold_cli_test(corpus_theory_en_word 2 "Could not convert: --en = abc" theory --phi 0.5 --en abc)
bagnold_cli_test(corpus_theory_et_low 2 "e_t = -1\\.5 is outside the valid range -1 <= e_t <= 1" theory --phi 0.5 --et -1.5)
bagnold_cli_test(corpus_theory_gc_negative 2 "g_c = -1 is outside the valid range 0 < g_c" theory --phi 0.5 --gc -1)
bagnold_cli_test(corpus_theory_gc_zero 2 "g_c = 0 is outside the valid range 0 < g_c" theory --phi 0.5 --gc 0)
bagnold_cli_test(corpus_theory_gc_inf 2 "g_c = inf is outside the valid range 0 < g_c" theory --phi 0.5 --gc inf)
bagnold_cli_test(corpus_theory_gc_nan 2 "g_c = nan is outside the valid range 0 < g_c" theory --phi 0.5 --gc nan)
# g_c tables: the file and its line named.
bagnold_cli_test(corpus_theory_table_nan 2 "gc_nan\\.txt:3: g_c = nan at phi = 0\\.55 is outside the valid range 0 < g_c"
                 theory --phi 0.52 --gc ${GC}/gc_nan.txt)
bagnold_cli_test(corpus_theory_table_zero 2 "gc_zero\\.txt:2: g_c = 0 at phi = 0\\.55 is outside the valid range 0 < g_c"
                 theory --phi 0.52 --gc ${GC}/gc_zero.txt)
bagnold_cli_test(corpus_theory_table_negative 2 "gc_negative\\.txt:3: g_c = -3 at phi = 0\\.55 is outside the valid range"
                 theory --phi 0.52 --gc ${GC}/gc_negative.txt)
bagnold_cli_test(corpus_theory_table_inf 2 "gc_inf\\.txt:2: g_c = inf at phi = 0\\.55"
                 theory --phi 0.52 --gc ${GC}/gc_inf.txt)
bagnold_cli_test(corpus_theory_table_overflow 2 "gc_overflow\\.txt:1: not a number in '0\\.50 1e999'"
                 theory --phi 0.52 --gc ${GC}/gc_overflow.txt)
bagnold_cli_test(corpus_theory_table_phi_above_one 2 "gc_phi_above_one\\.txt:2: phi = 1\\.5 is outside the valid range 0 < phi < 1"
                 theory --phi 0.52 --gc ${GC}/gc_phi_above_one.txt)
bagnold_cli_test(corpus_theory_table_unsorted 2 "gc_unsorted\\.txt: phi must increase strictly down the table \\(row 3\\)"
                 theory --phi 0.52 --gc ${GC}/gc_unsorted.txt)
bagnold_cli_test(corpus_theory_table_one_row 2 "gc_one_row\\.txt: a g_c table needs at least 2 rows, has 1"
                 theory --phi 0.5 --gc ${GC}/gc_one_row.txt)
bagnold_cli_test(corpus_theory_table_three_columns 2 "gc_three_columns\\.txt:1: expected two columns 'phi g_c', got '0\\.50 10 3'"
                 theory --phi 0.52 --gc ${GC}/gc_three_columns.txt)
bagnold_cli_test(corpus_theory_table_words 2 "gc_words_in_data\\.txt:2: not a number in 'phi gc'"
                 theory --phi 0.52 --gc ${GC}/gc_words_in_data.txt)
bagnold_cli_test(corpus_theory_table_outside 2 "phi = 0\\.7 is outside the g_c table .*gc_ok\\.txt \\(covers 0\\.5 <= phi <= 0\\.55"
                 theory --phi 0.7 --gc ${GC}/gc_ok.txt)
bagnold_cli_test(corpus_theory_table_ok 0 "0\\.5200 +14\\.0000" theory --phi 0.52 --gc ${GC}/gc_ok.txt)
bagnold_cli_test(corpus_theory_extra_word 2 "The following argument was not expected: extra" theory --phi 0.5 extra)

# ----- bagnold contact -----
bagnold_cli_test(corpus_contact_kn_nan 2 "--kn: k_n = nan is outside the valid range 0 < k_n <= 1e15" contact --kn nan)
bagnold_cli_test(corpus_contact_kn_zero 2 "--kn: k_n = 0 is outside the valid range" contact --kn 0)
bagnold_cli_test(corpus_contact_kn_word 2 "Could not convert: --kn = abc" contact --kn abc)
bagnold_cli_test(corpus_contact_en_zero 2 "e_n = 0 is outside the valid range 0 < e_n <= 1" contact --en 0)
bagnold_cli_test(corpus_contact_en_high 2 "e_n = 1\\.5 is outside the valid range 0 < e_n <= 1" contact --en 1.5)
bagnold_cli_test(corpus_contact_en_nan 2 "e_n = nan is outside the valid range" contact --en nan)
bagnold_cli_test(corpus_contact_et_low 2 "e_t = -2 is outside the valid range -1 <= e_t <= 1" contact --et -2)
bagnold_cli_test(corpus_contact_kt_zero 2 "k_t/k_n = 0 is outside the valid range k_t/k_n > 0" contact --kt-ratio 0)
bagnold_cli_test(corpus_contact_kt_negative 2 "k_t/k_n = -1 is outside the valid range" contact --kt-ratio -1)
bagnold_cli_test(corpus_contact_kt_nan 2 "--kt-ratio = 'nan' is not a finite number" contact --kt-ratio nan)
bagnold_cli_test(corpus_contact_kt_word 2 "--kt-ratio = 'abc' is not a finite number" contact --kt-ratio abc)
bagnold_cli_test(corpus_contact_dt_nan 2 "--dt-fraction nan: expected 1 <= dt_fraction <= 1e4" contact --dt-fraction nan)
# One range with bagnold chute: 1e308 steps per contact gave a denormal dt.
bagnold_cli_test(corpus_contact_dt_huge 2 "--dt-fraction 1e\\+308: expected 1 <= dt_fraction <= 1e4" contact --dt-fraction 1e308)
bagnold_cli_test(corpus_contact_format_csv 2 "--format = 'csv' is not a known format \\(valid: table\\|json\\)" contact --format csv)

# ----- bagnold ed -----
bagnold_cli_test(corpus_ed_phi_nan 2 "phi = nan is outside the valid range 0 < phi <= 0\\.62" ed --phi nan)
bagnold_cli_test(corpus_ed_phi_zero 2 "phi = 0 is outside the valid range 0 < phi <= 0\\.62" ed --phi 0)
bagnold_cli_test(corpus_ed_phi_negative 2 "phi = -0\\.1 is outside the valid range" ed --phi -0.1)
bagnold_cli_test(corpus_ed_n_zero 2 "--n = 0 is outside the valid range: an integer 2 <= --n <= 2147483648" ed --n 0)
bagnold_cli_test(corpus_ed_n_negative 2 "--n = -5 is outside the valid range" ed --n -5)
bagnold_cli_test(corpus_ed_n_huge 2 "--n = 1e\\+300 is outside the valid range" ed --n 1e300)
bagnold_cli_test(corpus_ed_en_zero 2 "e_n = 0 is outside the valid range 0 < e_n <= 1" ed --en 0)
bagnold_cli_test(corpus_ed_en_nan 2 "e_n = nan is outside the valid range 0 < e_n <= 1" ed --en nan)
bagnold_cli_test(corpus_ed_et_nan 2 "e_t = nan is outside the valid range -1 <= e_t <= 1" ed --et nan)
bagnold_cli_test(corpus_ed_equilibrate_negative 2 "equilibration = -1 collisions per particle is outside the valid range" ed --equilibrate -1)
bagnold_cli_test(corpus_ed_equilibrate_inf 2 "equilibration = inf collisions per particle is outside the valid range" ed --equilibrate inf)
bagnold_cli_test(corpus_ed_equilibrate_huge 2 "equilibration = 1e\\+300 collisions per particle is outside" ed --equilibrate 1e300)
bagnold_cli_test(corpus_ed_average_zero 2 "averaging = 0 collisions per particle is outside the valid range" ed --average 0)
bagnold_cli_test(corpus_ed_seed_negative 2 "--seed = -1 is outside the valid range: an integer 0 <= --seed <= 9007199254740992" ed --seed -1)
bagnold_cli_test(corpus_ed_seed_fraction 2 "--seed = 1\\.5 is outside the valid range: an integer" ed --seed 1.5)
bagnold_cli_test(corpus_ed_tc_negative 2 "t_c = -0\\.1 is outside the valid range 0 <= t_c < 1" ed --tc -0.1)
bagnold_cli_test(corpus_ed_tc_one 2 "t_c = 1 is outside the valid range 0 <= t_c < 1" ed --tc 1)
bagnold_cli_test(corpus_ed_blocks_one 2 "--blocks = 1 is outside the valid range: an integer 2 <= --blocks <= 1000" ed --blocks 1)
bagnold_cli_test(corpus_ed_blocks_word 2 "--blocks = 'x' is not a finite number" ed --blocks x)
bagnold_cli_test(corpus_ed_queue_unknown 2 "event queue 'heap' is not known \\(valid: tree\\|linear\\)" ed --queue heap)
bagnold_cli_test(corpus_ed_aspect_zero 2 "box aspect ratios L_y/L_x = 0, L_z/L_x = 1: each must lie in 0\\.1 < ratio < 10" ed --aspect 0,1)
bagnold_cli_test(corpus_ed_aspect_large 2 "box aspect ratios L_y/L_x = 20, L_z/L_x = 1" ed --aspect 20,1)
bagnold_cli_test(corpus_ed_aspect_one_value 2 "--aspect = '1' must be two ratios" ed --aspect 1)
bagnold_cli_test(corpus_ed_aspect_nan 2 "box aspect ratios L_y/L_x = 1, L_z/L_x = nan: each must lie in" ed --aspect 1,nan)
bagnold_cli_test(corpus_ed_cooling_aspect 2 "box aspect ratios L_y/L_x = 1, L_z/L_x = 0\\.05" ed --shear 0 --en 0.9 --aspect 1,0.05)
bagnold_cli_test(corpus_ed_checkpoint_every_negative 2 "--checkpoint-every = -1 is outside the valid range 0 <= K <= 1e9" ed --checkpoint-every -1)
bagnold_cli_test(corpus_ed_checkpoint_every_huge 2 "--checkpoint-every = 1e\\+308 is outside the valid range 0 <= K <= 1e9" ed --checkpoint-every 1e308)
bagnold_cli_test(corpus_ed_shear_inf 2 "--shear = inf is outside 0 <= gammadot <= 1e6" ed --shear inf)
bagnold_cli_test(corpus_ed_out_missing_folder 2 "--out /nonexistent/dir/x\\.h5: folder /nonexistent/dir does not exist" ed --out /nonexistent/dir/x.h5)
# CLI11 hands the next word to an empty --out=: a path that is a flag is refused.
bagnold_cli_test(corpus_ed_out_is_a_flag 2 "--out --no-rdf: looks like a flag, not a path" ed --out= --no-rdf)
bagnold_cli_test(corpus_ed_cooling_blocks 2 "--blocks = 2 is outside the valid range: an integer 4 <= --blocks" ed --shear 0 --en 0.9 --blocks 2)
bagnold_cli_test(corpus_ed_missing_value 2 "--phi: 1 required FLOAT.* missing" ed --phi)

# ----- bagnold chute (all refused before LAMMPS starts) -----
bagnold_cli_test(corpus_chute_theta_nan 2 "--theta nan: expected 0 < theta < 90" chute --preset quick --theta nan)
bagnold_cli_test(corpus_chute_theta_zero 2 "--theta 0: expected 0 < theta < 90" chute --preset quick --theta 0)
bagnold_cli_test(corpus_chute_theta_ninety 2 "--theta 90: expected 0 < theta < 90" chute --preset quick --theta 90)
bagnold_cli_test(corpus_chute_kn_nan 2 "--kn nan: expected 1e2 <= k_n <= 1e10" chute --preset quick --kn nan)
bagnold_cli_test(corpus_chute_kn_zero 2 "--kn 0: expected 1e2 <= k_n <= 1e10" chute --preset quick --kn 0)
bagnold_cli_test(corpus_chute_en_zero 2 "--en 0: expected 0 < e_n <= 1" chute --preset quick --en 0)
bagnold_cli_test(corpus_chute_en_two 2 "--en 2: expected 0 < e_n <= 1" chute --preset quick --en 2)
bagnold_cli_test(corpus_chute_et_low 2 "--et -3: expected -1 <= e_t <= 1" chute --preset quick --et -3)
bagnold_cli_test(corpus_chute_np_negative 2 "--np -1: expected 1 <= np <= 4096" chute --preset quick --np -1)
bagnold_cli_test(corpus_chute_np_word 2 "Could not convert: --np = abc" chute --preset quick --np abc)
bagnold_cli_test(corpus_chute_engine_unknown 2 "--engine foo: expected lammps, liggghts or ed" chute --preset quick --engine foo)
bagnold_cli_test(corpus_chute_format_csv 2 "--format = 'csv' is not a known format" chute --preset quick --format csv)
bagnold_cli_test(corpus_chute_dt_inf 2 "--dt-fraction inf: expected 1 <= dt_fraction <= 1e4" chute --preset quick --dt-fraction inf)
bagnold_cli_test(corpus_chute_t_sample_inf 2 "--t-sample inf: expected 12 <= t_sample" chute --preset quick --t-sample inf)
bagnold_cli_test(corpus_chute_t_equil_nan 2 "--t-equil nan: expected 0 <= t_equil <= 1e5" chute --preset quick --t-equil nan)
bagnold_cli_test(corpus_chute_u_surface_huge 2 "--u-surface 1e\\+09: expected -1" chute --preset quick --u-surface 1e9)
bagnold_cli_test(corpus_chute_seed_zero 2 "--seed 0: expected 1 <= seed <= 2147483644" chute --preset quick --seed 0)
bagnold_cli_test(corpus_chute_seed_too_big 2 "--seed 2147483645: expected 1 <= seed <= 2147483644" chute --preset quick --seed 2147483645)
bagnold_cli_test(corpus_chute_deck_missing 2 "--deck /nonexistent/deck\\.lmp: no such file" chute --preset quick --deck /nonexistent/deck.lmp)
bagnold_cli_test(corpus_chute_kn_start_nan 2 "--kn-start nan: expected 1e2 <= k_n <= 1e10" chute --preset quick --kn-start nan)
bagnold_cli_test(corpus_chute_kn_start_negative 2 "--kn-start -5: expected 1e2 <= k_n <= 1e10" chute --preset quick --kn 2e6 --kn-start -5)
bagnold_cli_test(corpus_chute_kn_from_nan 2 "--kn-from nan: expected 1e2 <= k_n <= 1e10" chute --preset quick --kn-from nan)
bagnold_cli_test(corpus_chute_restart_out_proc 2 "--restart-out /proc/x\\.restart: cannot create a file in /proc" chute --preset quick --restart-out /proc/x.restart --lmp /bin/true)
bagnold_cli_test(corpus_chute_out_is_a_flag 2 "--out --keep: looks like a flag, not a path" chute --preset quick --lmp /bin/true --out= --keep)
bagnold_cli_test(corpus_chute_workdir_file 2 "--workdir .*CMakeLists\\.txt is a file, not a folder" chute --preset quick --lmp /bin/true --workdir ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
# The engine is found before a run folder is made (not "exited with 127" after the set-up).
add_test(NAME cli.corpus_chute_engine_missing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh 2 "BAGNOLD_LMP = /nonexistent/bagnold-lmp: no such executable file"
                 env BAGNOLD_LMP=/nonexistent/bagnold-lmp $<TARGET_FILE:bagnold> chute --preset quick)
set_tests_properties(cli.corpus_chute_engine_missing PROPERTIES LABELS unit TIMEOUT 60)

# ----- bagnold campaign / validate / report / the top level -----
bagnold_cli_test(corpus_campaign_jobs_negative 2 "--jobs = -1 is outside 1\\.\\.1024" campaign --preset quick --jobs -1 --list)
bagnold_cli_test(corpus_campaign_jobs_huge 2 "Could not convert: --jobs = 1e9" campaign --preset quick --jobs 1e9 --list)
bagnold_cli_test(corpus_campaign_np_negative 2 "--np = -1 is outside 1\\.\\.4096" campaign --preset quick --np -1 --list)
bagnold_cli_test(corpus_campaign_emit_one_word 2 "--emit: At least 2 required but received 1" campaign --preset quick --emit slurm)
bagnold_cli_test(corpus_campaign_out_is_a_flag 2 "--out --list: looks like a flag, not a path" campaign --preset quick --out= --list)
bagnold_cli_test(corpus_campaign_out_file 2 "--out .*CMakeLists\\.txt is a file, not a folder" campaign --preset quick --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
bagnold_cli_test(corpus_validate_unknown_preset 2 "--preset = 'nope': no such preset or file" validate --preset nope --list)
bagnold_cli_test(corpus_validate_np_huge 2 "--np = 5000 is outside 1\\.\\.4096" validate --np 5000 --list)
bagnold_cli_test(corpus_validate_jobs_huge 2 "--jobs = 2000 is outside 1\\.\\.1024" validate --jobs 2000)
bagnold_cli_test(corpus_report_no_dir 2 "DIR is required" report)
bagnold_cli_test(corpus_report_two_dirs 2 "The following argument was not expected: /tmp" report /tmp /tmp)
bagnold_cli_test(corpus_unknown_flag_of_theory 2 "The following argument was not expected: --help-me" theory --help-me)
bagnold_cli_test(corpus_unknown_subcommand_number 2 "unknown subcommand '42'" 42)

# ----- presets: wrong types, values out of range, unknown keys -----
# bagnold_preset_case(NAME REGEX TOML): writes TOML to NAME.toml; `campaign
# --preset NAME.toml --list` must exit 2 with "NAME.toml: <REGEX>".
function(bagnold_preset_case name regex toml)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/corpus_presets/${name}.toml)
  file(WRITE ${file} "${toml}")
  bagnold_cli_test(corpus_preset_${name} 2 "${name}\\.toml:.*${regex}" campaign --preset ${file} --list)
endfunction()
bagnold_preset_case(ed_phi_bool "ed\\.phi is not a number" [=[
name = "t"
[ed]
phi = true
n = [500]
]=])
bagnold_preset_case(ed_n_string "ed\\.n is not a number" [=[
name = "t"
[ed]
phi = [0.5]
n = "500"
]=])
bagnold_preset_case(ed_en_list "ed\\.en must be a single number, not a list" [=[
name = "t"
[ed]
phi = [0.5]
n = [500]
en = [0.9, 0.8]
]=])
bagnold_preset_case(ed_en_high "run 'ed_phi0\\.500_n500': e_n = 1\\.5 is outside the valid range 0 < e_n <= 1" [=[
name = "t"
[ed]
phi = [0.5]
n = [500]
en = 1.5
]=])
bagnold_preset_case(ed_et_low "e_t = -2 is outside the valid range -1 <= e_t <= 1" [=[
name = "t"
[ed]
phi = [0.5]
n = [500]
et = -2
]=])
bagnold_preset_case(ed_seed_negative "--seed = -1 is outside the valid range: an integer" [=[
name = "t"
[ed]
phi = [0.5]
n = [500]
seed = -1
]=])
bagnold_preset_case(ed_equilibrate_negative "equilibration = -1 collisions per particle is outside" [=[
name = "t"
[ed]
phi = [0.5]
n = [500]
equilibrate = -1
]=])
bagnold_preset_case(ed_average_zero "averaging = 0 collisions per particle is outside" [=[
name = "t"
[ed]
phi = [0.5]
n = [500]
average = 0
]=])
bagnold_preset_case(ed_tc_two "t_c = 2 is outside the valid range 0 <= t_c < 1" [=[
name = "t"
[ed]
phi = [0.5]
n = [500]
tc = 2
]=])
bagnold_preset_case(ed_phi_nan "ed\\.phi\\[0\\] = nan" [=[
name = "t"
[ed]
phi = [nan]
n = [500]
]=])
bagnold_preset_case(ed_phi_nan_named "ed\\.phi\\[0\\] = nan is not a finite number" [=[
name = "t"
[ed]
phi = [nan]
n = [500]
]=])
bagnold_preset_case(chute_kn_zero "run 'chute_lammps_theta24_kn0'.*--kn 0: expected 1e2 <= k_n <= 1e10" [=[
name = "t"
[chute]
theta = [24]
kn = [0]
]=])
bagnold_preset_case(chute_kn_negative "run 'chute_lammps_theta24_kn-1'.*--kn -1: expected" [=[
name = "t"
[chute]
theta = [24]
kn = [-1]
]=])
bagnold_preset_case(chute_kn_inf "chute\\.kn\\[0\\] = inf is not a finite number" [=[
name = "t"
[chute]
theta = [24]
kn = [inf]
]=])
bagnold_preset_case(ed_not_a_table "ed must be a table \\(\\[ed\\] and its keys below it\\)" [=[
name = "t"
ed = 3
]=])
bagnold_preset_case(chute_not_a_table "chute must be a table" [=[
name = "t"
chute = "quick"
]=])
bagnold_preset_case(name_not_a_string "name must be a string, in quotes" [=[
name = 3
[ed]
phi = [0.5]
n = [500]
]=])
bagnold_preset_case(description_not_a_string "description must be a string, in quotes" [=[
name = "t"
description = [1, 2]
[ed]
phi = [0.5]
n = [500]
]=])
bagnold_preset_case(ed_phi_empty "ed\\.phi is an empty list" [=[
name = "t"
[ed]
phi = []
n = [500]
]=])
bagnold_preset_case(ed_n_missing "ed\\.n is missing" [=[
name = "t"
[ed]
phi = [0.5]
]=])
bagnold_preset_case(ed_shear_inf "ed\\.shear = inf is not a finite number" [=[
name = "t"
[ed]
phi = [0.5]
n = [500]
shear = inf
]=])
bagnold_preset_case(ed_n_huge "--n = 1e\\+300 is outside the valid range" [=[
name = "t"
[ed]
phi = [0.5]
n = [1e300]
]=])
bagnold_preset_case(ed_phi_repeat "runs repeat: 'ed_phi0\\.500_n500' appears twice" [=[
name = "t"
[ed]
phi = [0.5, 0.5]
n = [500]
]=])
bagnold_preset_case(chute_geometry "chute\\.geometry must be one of narrow\\|paper\\|quick" [=[
name = "t"
[chute]
geometry = "huge"
theta = [24]
kn = [2e5]
]=])
bagnold_preset_case(chute_theta_string "chute\\.theta\\[0\\] is not a number" [=[
name = "t"
[chute]
theta = ["steep"]
kn = [2e5]
]=])
bagnold_preset_case(chute_theta_nan "chute\\.theta\\[0\\] = nan" [=[
name = "t"
[chute]
theta = [nan]
kn = [2e5]
]=])
bagnold_preset_case(chute_kn_missing "chute\\.kn is missing" [=[
name = "t"
[chute]
theta = [24]
]=])
bagnold_preset_case(chute_en_high "--en 1\\.5: expected 0 < e_n <= 1" [=[
name = "t"
[chute]
theta = [24]
kn = [2e5]
en = 1.5
]=])
bagnold_preset_case(chute_kn_soft "--kn 1: expected 1e2 <= k_n <= 1e10" [=[
name = "t"
[chute]
theta = [24]
kn = [1]
]=])
bagnold_preset_case(chute_unknown_key "chute\\.angle is not a known key" [=[
name = "t"
[chute]
theta = [24]
kn = [2e5]
angle = 3
]=])
bagnold_preset_case(chute_point_no_kn "chute\\.point\\[0\\]\\.kn is missing" [=[
name = "t"
[chute]
theta = [24]
kn = [2e5]
[[chute.point]]
theta = 23
]=])
bagnold_preset_case(chute_point_number "chute\\.point must be an array of tables" [=[
name = "t"
[chute]
theta = [24]
kn = [2e5]
point = 3
]=])
bagnold_preset_case(chute_point_dt "--dt-fraction 0\\.5: expected 1 <= dt_fraction <= 1e4" [=[
name = "t"
[chute]
theta = [24]
kn = [2e5]
[[chute.point]]
theta = 23
kn = 2e6
dt_fraction = 0.5
]=])
bagnold_preset_case(liggghts_continuation "liggghts\\.continuation exists only for LAMMPS" [=[
name = "t"
[liggghts]
theta = [24]
kn = [2e6]
[[liggghts.continuation]]
theta = 24
kn = 2e6
from_kn = 2e5
]=])
bagnold_preset_case(ladder_number "chute\\.ladder must be an array of tables" [=[
name = "t"
[chute]
ladder = 3
]=])
bagnold_preset_case(ladder_t_equil_negative "--t-equil -1: expected 0 <= t_equil <= 1e5 tau" [=[
name = "t"
[chute]
[[chute.ladder]]
theta = [24]
kn = [2e5, 2e6]
t_equil = -1
]=])
bagnold_preset_case(ladder_unknown_key "chute\\.ladder\\[0\\]\\.steps is not a known key" [=[
name = "t"
[chute]
[[chute.ladder]]
theta = [24]
kn = [2e5, 2e6]
steps = 3
]=])
bagnold_preset_case(top_unknown_key "runs is not a known key \\(valid: chute, description, ed, edchute, liggghts, name, shear\\)" [=[
name = "t"
runs = 3
[ed]
phi = [0.5]
n = [500]
]=])
bagnold_preset_case(name_bad "name = 'bad name!' may hold only letters, digits" [=[
name = "bad name!"
[ed]
phi = [0.5]
n = [500]
]=])
bagnold_preset_case(empty "preset defines no runs" "")
bagnold_preset_case(duplicate_key "4:7: .*cannot redefine existing" [=[
name = "t"
[ed]
phi = [0.5]
phi = [0.6]
n = [500]
]=])

# ----- empty values ('' on the command line) -----
# CMake drops "" from a command line, so these go through sh -c: ARGS is the
# rest of the bagnold command line, '' included.
function(bagnold_cli_empty_test name regex args)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh 2 ${regex} sh -c "\"$0\" ${args}" $<TARGET_FILE:bagnold>)
  set_tests_properties(cli.${name} PROPERTIES LABELS unit TIMEOUT 60)
endfunction()
bagnold_cli_empty_test(corpus_empty_theory_et "--et: is empty \\(expected a value\\)" "theory --phi 0.55 --et ''")
bagnold_cli_empty_test(corpus_empty_theory_phi "--phi: is empty" "theory --phi ''")
bagnold_cli_empty_test(corpus_empty_contact_kn "--kn: is empty" "contact --kn ''")
bagnold_cli_empty_test(corpus_empty_chute_et "--et: is empty" "chute --preset quick --et ''")
bagnold_cli_empty_test(corpus_empty_chute_out "--out: is empty" "chute --preset quick --out ''")
bagnold_cli_empty_test(corpus_empty_chute_workdir "--workdir: is empty" "chute --preset quick --workdir ''")
bagnold_cli_empty_test(corpus_empty_chute_deck "--deck: is empty" "chute --preset quick --deck ''")
bagnold_cli_empty_test(corpus_empty_ed_phi "--phi: .. is not a number" "ed --phi ''")
bagnold_cli_empty_test(corpus_empty_ed_out "--out is empty \\(expected a file path\\)" "ed --out ''")
bagnold_cli_empty_test(corpus_empty_ed_checkpoint_every "--checkpoint-every: is empty \\(expected a value\\)"
                       "ed --phi 0.5 --n 256 --equilibrate 2 --average 4 --checkpoint-every ''")
bagnold_cli_empty_test(corpus_empty_campaign_out "--out: is empty \\(expected a value\\)" "campaign --preset quick --out '' --list")
bagnold_cli_empty_test(corpus_empty_validate_out "--out: is empty \\(expected a value\\)" "validate --out ''")
bagnold_cli_empty_test(corpus_empty_campaign_run "--run: is empty" "campaign --preset quick --run ''")
bagnold_cli_empty_test(corpus_top_level_unknown_option "unknown option '--frobnicate'" "--frobnicate")
bagnold_cli_empty_test(corpus_empty_report_dir "DIR = '' is not a directory" "report ''")

# The hostile probe (scripts/probe/hostile.sh: 630 nonsense and edge
# invocations, ~35 s on 2 busy cores); label slow keeps it out of the default suite.
add_test(NAME cli.hostile_probe
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/probe/hostile.sh $<TARGET_FILE:bagnold> ${CMAKE_CURRENT_BINARY_DIR}/hostile_probe)
set_tests_properties(cli.hostile_probe PROPERTIES LABELS slow TIMEOUT 900)

# A refused --run creates no --out folder (the ids are checked first).
add_test(NAME cli.corpus_campaign_run_unknown_creates_nothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh 2 "--run = 'nope' is not a run of preset quick"
                 sh -c "d=\$(mktemp -d); \"\$0\" campaign --preset quick --run nope --out \"\$d/new\"; rc=\$?; if [ -e \"\$d/new\" ]; then echo \"created \$d/new\"; rc=99; fi; rm -rf \"\$d\"; exit \$rc"
                 $<TARGET_FILE:bagnold>)
set_tests_properties(cli.corpus_campaign_run_unknown_creates_nothing PROPERTIES LABELS unit TIMEOUT 60)
