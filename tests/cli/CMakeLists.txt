# Command-line tests: exit codes and messages of the built `bagnold`.
# bagnold_cli_test(NAME RC REGEX ARGS...) runs `bagnold ARGS...` through
# expect.sh: the exit status must be RC and the output must match REGEX.
function(bagnold_cli_test name rc regex)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh ${rc} ${regex} $<TARGET_FILE:bagnold> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS unit TIMEOUT 60)
endfunction()

# bagnold theory: SPEC reference row (phi = 0.56, Torquato, e_n = e_t = 0.9).
bagnold_cli_test(theory_reference_row 0 "0\\.5600 +10\\.6718 +0\\.6316 +19\\.6332 +19\\.6332 +16\\.9401 +8\\.6886"
                 theory --phi 0.56 --gc torquato)
bagnold_cli_test(theory_json_keys 0 "\"Bxy\": 8\\.68"
                 theory --phi 0.56 --format json)
bagnold_cli_test(theory_csv_range 0 "^0\\.58,"
                 theory --phi 0.52:0.58:0.02 --format csv)
bagnold_cli_test(theory_constant_gc 0 "0\\.5500 +30\\.0000"
                 theory --phi 0.55 --gc 30)
bagnold_cli_test(theory_phi_at_rcp 2 "phi = 0\\.64 is outside the valid range"
                 theory --phi 0.60,0.64)
bagnold_cli_test(theory_en_one 2 "e_n = 1 is outside the valid range 0 < e_n < 1"
                 theory --phi 0.55 --en 1)
bagnold_cli_test(theory_et_range 2 "e_t = 1\\.5 is outside the valid range -1 <= e_t <= 1"
                 theory --phi 0.55 --et 1.5)
bagnold_cli_test(theory_bad_phi_text 2 "--phi = 'abc' is not a finite number"
                 theory --phi abc)
bagnold_cli_test(theory_bad_range 2 "stop must be >= start"
                 theory --phi 0.58:0.52:0.01)
bagnold_cli_test(theory_bad_gc 2 "neither 'torquato', a number, nor a readable table file"
                 theory --phi 0.55 --gc nonsense)
bagnold_cli_test(theory_bad_format 2 "--format = 'xml' is not a known format \\(valid: table\\|csv\\|json\\)"
                 theory --format xml)
bagnold_cli_test(unknown_flag 2 "--frobnicate"
                 theory --frobnicate 3)
bagnold_cli_test(no_subcommand 2 "subcommand"
                 )

# bagnold contact: SPEC table row k_n = 2e8.
bagnold_cli_test(contact_2e8 0 "gamma_n  = 1340\\.74"
                 contact --kn 2e8 --en 0.9 --et 0.9)
bagnold_cli_test(contact_2e8_gamma_t 0 "gamma_t  = 383\\.068"
                 contact --kn 2e8 --en 0.9 --et 0.9)
bagnold_cli_test(contact_json 0 "\"gamma_t\": 12\\.11"
                 contact --kn 2e5 --format json)
bagnold_cli_test(contact_pair_style 0 "pair_style gran/hooke/history 200000 57142\\.85714 42\\.39785"
                 contact --kn 2e5)
bagnold_cli_test(contact_negative_kn 2 "k_n = -5 is outside the valid range"
                 contact --kn -5)
bagnold_cli_test(contact_unreachable_et 2 "e_t = 1 cannot be reached"
                 contact --kn 2e5 --et 1)
bagnold_cli_test(contact_bad_ratio 2 "--kt-ratio = '2/0' divides by zero"
                 contact --kt-ratio 2/0)
bagnold_cli_test(contact_bad_dt_fraction 2 "--dt-fraction 0\\.5: expected 1 <= dt_fraction <= 1e4"
                 contact --dt-fraction 0.5)

# bagnold campaign / validate
add_test(NAME cli.campaign_emit_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_emit_test.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.campaign_emit_slurm PROPERTIES LABELS unit TIMEOUT 60)
# The emitted job set on a real Slurm (scripts/slurm-local.sh): runs, cancel and
# resume, a failed job, the merge against a local run. ~3-6 min; skipped (77)
# where sbatch is missing or Slurm does not start. .ci/run runs it after the
# default suite (label slow keeps it out of that).
if(TARGET bagnold-lmp)
  add_test(NAME cli.campaign_on_slurm
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign_test.sh $<TARGET_FILE:bagnold> ${PROJECT_SOURCE_DIR}/scripts/slurm-local.sh)
  set_tests_properties(cli.campaign_on_slurm PROPERTIES LABELS "slurm;slow" TIMEOUT 720 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
# bagnold chute --np N under BAGNOLD_MPIRUN or the default mpirun (stubs: nothing real runs).
add_test(NAME cli.chute_mpi_launcher COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_launcher_test.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.chute_mpi_launcher PROPERTIES LABELS unit TIMEOUT 60)
bagnold_cli_test(campaign_unknown_preset 2 "--preset = 'nope': no such preset or file \\(presets: "
                 campaign --preset nope --list)
bagnold_cli_test(campaign_bad_emit 2 "--emit takes 'slurm DIR'"
                 campaign --preset quick --emit pbs /tmp/x)
bagnold_cli_test(campaign_unknown_run 2 "--run = 'nope' is not a run of preset quick"
                 campaign --preset quick --run nope --out ${CMAKE_CURRENT_BINARY_DIR}/unknown_run)
bagnold_cli_test(campaign_bad_np 2 "--np = 0 is outside 1..4096"
                 campaign --preset quick --np 0 --list)
bagnold_cli_test(validate_lists_quick 0 "chute_lammps_theta24_kn2e6 +chute +ranks=1"
                 validate --list)
foreach(bad IN ITEMS badkey badrange badtype badsyntax badcontinuation)
  bagnold_cli_test(preset_${bad} 2 "preset_${bad}\\.toml"
                   campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_${bad}.toml --list)
endforeach()
bagnold_cli_test(report_not_a_dir 2 "is not a directory"
                 report /nonexistent/dir)
# Sensitivities: d ln B_xy / d ln(1-e_n) = -1/4 exactly at e_n = e_t (closed form, see test_kinetic.cpp).
bagnold_cli_test(theory_sensitivity 0 "0\\.5600 +1-e_n +-0\\.5000 +-0\\.4490 +-0\\.5204 +-0\\.2500"
                 theory --phi 0.56 --sensitivity)
bagnold_cli_test(theory_nearly_elastic_note 0 "diverge at e_n = 1"
                 theory --phi 0.55 --en 0.999 --et 0.999)
include(${CMAKE_CURRENT_SOURCE_DIR}/ed_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/shear_cli.cmake)
# A killed campaign resumed loses nothing (runs the ED engine: label ed).
add_test(NAME cli.campaign_kill_and_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_resume_test.sh $<TARGET_FILE:bagnold>)
add_test(NAME cli.campaign_signal COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_signal_test.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.campaign_kill_and_resume PROPERTIES LABELS ed TIMEOUT 300)
set_tests_properties(cli.campaign_signal PROPERTIES LABELS ed TIMEOUT 900)
# --list's cost column and the campaign's estimate and progress lines (two ED runs of ~1 s).
add_test(NAME cli.campaign_estimate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_estimate_test.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.campaign_estimate PROPERTIES LABELS "unit;ed" TIMEOUT 120)
# A resumed ED run keeps its checkpoint schedule.
add_test(NAME cli.ed_resume_keeps_schedule COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ed_resume_schedule_test.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.ed_resume_keeps_schedule PROPERTIES LABELS ed TIMEOUT 300)
# Work made with other parameters is never merged into a run.
add_test(NAME cli.campaign_other_parameters COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_other_parameters_test.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.campaign_other_parameters PROPERTIES LABELS ed TIMEOUT 300)
# bagnold chute --kn-start: continuation goes stiffer, LAMMPS only (checked before any run starts).
bagnold_cli_test(chute_kn_start_not_softer 2 "--kn-start = 2e\\+06 must be softer than --kn = 200000"
                 chute --kn 2e5 --kn-start 2e6 --preset quick)
bagnold_cli_test(chute_kn_start_liggghts 2 "--kn-start: stiffness continuation exists only in the LAMMPS deck"
                 chute --engine liggghts --kn 2e6 --kn-start 2e5 --preset quick)
# Ladder stages (bagnold chute --restart-in) and [[chute.ladder]] presets: refused before any run.
bagnold_cli_test(chute_restart_in_missing 2 "--restart-in /nonexistent/x.restart: no such restart file"
                 chute --kn 2e6 --restart-in /nonexistent/x.restart --kn-from 2e5 --preset narrow)
bagnold_cli_test(chute_kn_from_stiffer 2 "--kn-from = 2e\\+07: expected the restart's k_n, 0 < kn_from <= --kn = 2e\\+06"
                 chute --kn 2e6 --restart-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --kn-from 2e7)
bagnold_cli_test(chute_kn_from_alone 2 "--kn-from is the k_n of --restart-in: give both or neither"
                 chute --kn 2e6 --kn-from 2e5)
bagnold_cli_test(chute_restart_in_liggghts 2 "--restart-in: ladder stages exist only for the LAMMPS decks"
                 chute --engine liggghts --kn 2e6 --restart-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --kn-from 2e5)
# bagnold chute --state-in (the engine cross-check): a missing or foreign state is refused before any run.
bagnold_cli_test(chute_state_in_missing 2 "--state-in /nonexistent/x.restart: no such restart file"
                 chute --engine liggghts --state-in /nonexistent/x.restart --preset quick)
bagnold_cli_test(chute_state_in_foreign 2 "--state-in .*CMakeLists.txt: no sidecar .*CMakeLists.txt.json naming the chute it holds"
                 chute --engine liggghts --state-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --preset quick)
bagnold_cli_test(chute_state_in_ed 2 "--state-in: an ED chute starts from a DE state with --restart-in"
                 chute --engine ed --state-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --preset quick)
bagnold_cli_test(chute_state_in_stage 2 "--state-in starts from a state at --kn, not with --restart-in or --kn-start"
                 chute --kn 2e6 --kn-start 2e5 --state-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --preset quick)
bagnold_cli_test(chute_ed_state_in_missing 2 "--ed-state-in /nonexistent/x.ckpt: no such ED chute checkpoint"
                 chute --ed-state-in /nonexistent/x.ckpt --preset quick)
bagnold_cli_test(chute_ed_state_in_foreign 2 "--ed-state-in: .*CMakeLists.txt. is not a bagnold ED chute checkpoint .expected an ED chute checkpoint"
                 chute --ed-state-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --preset quick)
bagnold_cli_test(chute_ed_state_in_on_ed 2 "--ed-state-in starts a DE chute. an ED chute continues its own checkpoint with --resume"
                 chute --engine ed --ed-state-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --preset quick)
bagnold_cli_test(chute_ed_state_in_u_surface 2 "--u-surface: it builds a packing, and --ed-state-in continues one"
                 chute --ed-state-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --u-surface 18 --preset quick)
bagnold_cli_test(chute_state_in_seed 2 "--seed: it builds a packing, and --state-in continues one"
                 chute --state-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --seed 7 --preset quick)
bagnold_cli_test(chute_restart_in_both 2 "--u-surface and --seed: they build a packing, and --restart-in continues one"
                 chute --restart-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --kn-from 2e5 --seed 7 --u-surface 3 --preset quick)
bagnold_cli_test(chute_ed_restart_in_u_surface 2 "--u-surface: it builds a packing, and --restart-in continues one"
                 chute --engine ed --restart-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --kn-from 2e8 --u-surface 5 --preset quick)
bagnold_cli_test(chute_ed_state_in_and_state_in 2 "--ed-state-in and --state-in: a chute starts from one state"
                 chute --ed-state-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --state-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --preset quick)
bagnold_cli_test(chute_bad_preset_names_narrow 2 "--preset wide: expected quick, narrow or paper"
                 chute --preset wide)
bagnold_cli_test(preset_ladder_descending 2 "chute.ladder\\[0\\].kn\\[2\\] must be stiffer than the one before"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_ladder_descending.toml --list)
bagnold_cli_test(preset_ladder_dt_count 2 "chute.ladder\\[0\\].dt_fraction has 2 values for 3 stiffnesses"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_ladder_dt_count.toml --list)
bagnold_cli_test(preset_ladder_one_rung 2 "chute.ladder\\[0\\].kn needs at least two stiffnesses"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_ladder_one_rung.toml --list)
bagnold_cli_test(preset_ladder_conflict 2 "stage 'chute_lammps_theta24_kn2e5' is also a run of another table with other settings"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_ladder_conflict.toml --list)
# The blocking check of a chute's bulk errors, recorded beside them (a short
# accelerating ED chute: too few blocks for a plateau, nothing understated).
bagnold_cli_test(chute_ed_blocking_check 0 "\"stress_ratio_err_understated\": false"
                 chute --engine ed --theta 24 --preset quick --t-equil 2 --t-sample 12 --format json)
# bagnold chute --engine ed: its own options, refused before any packing is built.
bagnold_cli_test(chute_ed_tc_range 2 "--tc 5: expected 0 <= t_c <= 1 tau"
                 chute --engine ed --tc 5 --preset quick)
bagnold_cli_test(chute_ed_kn_range 2 "--kn 1e\\+15: expected 1e2 <= k_n <= 1e14"
                 chute --engine ed --kn 1e15 --preset quick)
bagnold_cli_test(chute_ed_kn_start 2 "--kn-start: an ED chute has no stiffness to ramp"
                 chute --engine ed --kn 2e8 --kn-start 2e5 --preset quick)
bagnold_cli_test(chute_ed_restart_needs_kn_from 2 "--restart-in needs --kn-from"
                 chute --engine ed --restart-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --preset quick)
bagnold_cli_test(chute_ed_checkpoint_every_alone 2 "--checkpoint-every: give the file with --checkpoint"
                 chute --engine ed --checkpoint-every 5 --preset quick)
bagnold_cli_test(chute_ed_resume_missing 2 "--resume /nonexistent/c.ckpt: no such checkpoint file"
                 chute --engine ed --resume /nonexistent/c.ckpt --preset quick)
bagnold_cli_test(chute_ed_resume_foreign 2 "is not a bagnold ED chute checkpoint"
                 chute --engine ed --resume ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --preset quick)
bagnold_cli_test(chute_ed_t_sample_short 2 "--t-sample 5: expected 12 <= t_sample"
                 chute --engine ed --t-sample 5 --preset quick)
# A --restart-in that bagnold-lmp cannot read: the run fails (exit 1) naming the file and the log.
if(TARGET bagnold-lmp)
  bagnold_cli_test(chute_ed_restart_unreadable 1 "reading --restart-in .*CMakeLists.txt with .*bagnold-lmp failed \\(exit status 1\\). see .*screen.txt"
                   chute --engine ed --restart-in ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --kn-from 2e8 --preset quick)
endif()
bagnold_cli_test(chute_tc_not_ed 2 "--tc, --checkpoint, --checkpoint-every and --resume are options of --engine ed, not of --engine lammps"
                 chute --tc 0.1 --preset quick)
bagnold_cli_test(chute_plugin_needs_lmp 2 "--plugin needs --lmp: bagnold-lmp has the styles built in"
                 chute --plugin ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --preset quick)
bagnold_cli_test(chute_plugin_missing 2 "--plugin /nonexistent/bagnold_plugin.so: no such file"
                 chute --lmp /bin/true --plugin /nonexistent/bagnold_plugin.so --preset quick)
bagnold_cli_test(chute_plugin_ed 2 "--plugin is an option of --engine lammps"
                 chute --engine ed --plugin /nonexistent/bagnold_plugin.so --preset quick)
bagnold_cli_test(chute_plugin_liggghts 2 "--plugin: LIGGGHTS has no plugin loader"
                 chute --engine liggghts --lmp /bin/true --plugin /nonexistent/bagnold_plugin.so --preset quick)
bagnold_cli_test(chute_ed_np 2 "--np 2: the ED chute is serial \\(valid: 1\\)"
                 chute --engine ed --np 2 --preset quick)
bagnold_cli_test(chute_ed_restart_out 2 "--restart-out: an ED chute keeps its state with --checkpoint"
                 chute --engine ed --restart-out /tmp/x.restart --preset quick)
bagnold_cli_test(preset_edchute_no_de 2 "edchute\\[0\\].from_kn = 2e\\+08: the preset has no LAMMPS chute at theta = 24 and k_n = 2e\\+08"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_edchute_no_de.toml --list)
bagnold_cli_test(preset_edchute_us_count 2 "edchute\\[0\\].u_surface has 1 values for 2 angles"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_edchute_us_count.toml --list)
bagnold_cli_test(preset_edchute_badkey 2 "edchute\\[0\\].*lengths"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_edchute_badkey.toml --list)
# Outputs are checked before any work starts (a run is never lost at its end).
bagnold_cli_test(ed_out_unwritable 2 "--out /proc/x.h5: cannot create a file in /proc"
                 ed --out /proc/x.h5 --equilibrate 10 --average 10)
bagnold_cli_test(ed_out_directory 2 "--out /tmp is a directory, not a file"
                 ed --out /tmp --equilibrate 10 --average 10)
bagnold_cli_test(ed_checkpoint_unwritable 2 "--checkpoint /proc/c.ckpt: cannot create a file in /proc"
                 ed --checkpoint /proc/c.ckpt --checkpoint-every 5 --equilibrate 10 --average 10)
bagnold_cli_test(chute_out_missing_folder 2 "--out /nonexistent/x.h5: folder /nonexistent does not exist"
                 chute --out /nonexistent/x.h5 --preset quick)
bagnold_cli_test(chute_restart_out_directory 2 "--restart-out /tmp is a directory, not a file"
                 chute --restart-out /tmp --preset quick)
bagnold_cli_test(chute_workdir_uncreatable 2 "--workdir /proc/w: cannot create the folder"
                 chute --workdir /proc/w --preset quick)
bagnold_cli_test(campaign_out_uncreatable 2 "--out /proc/results: cannot create the folder"
                 campaign --preset quick --out /proc/results)
bagnold_cli_test(campaign_emit_uncreatable 2 "--emit slurm /proc/jobs: cannot create the folder"
                 campaign --preset quick --emit slurm /proc/jobs)
bagnold_cli_test(campaign_emit_with_run 2 "--run and --emit: the emitted job set runs every run"
                 campaign --preset quick --emit slurm /tmp/bagnold-never --run ed_phi0.520_n500)
bagnold_cli_test(validate_jobs_zero 2 "--jobs = 0 is outside 1..1024"
                 validate --jobs 0)
# Every chute number is checked against its range before LAMMPS starts.
bagnold_cli_test(chute_t_equil_negative 2 "--t-equil -1: expected 0 <= t_equil <= 1e5 tau"
                 chute --preset quick --t-equil -1)
bagnold_cli_test(chute_t_sample_zero 2 "--t-sample 0: expected 12 <= t_sample <= 1e5 tau"
                 chute --preset quick --t-sample 0)
bagnold_cli_test(chute_u_surface_negative 2 "--u-surface -5: expected -1 .the deck's estimate. or 0 <= u_surface <= 100"
                 chute --preset quick --u-surface -5)
bagnold_cli_test(chute_seed_negative 2 "--seed -1: expected 1 <= seed <= 2147483644"
                 chute --preset quick --seed -1)
bagnold_cli_test(chute_lmp_missing 2 "--lmp /nonexistent/lmp: no such executable file"
                 chute --preset quick --lmp /nonexistent/lmp)
bagnold_cli_test(chute_lmp_not_on_path 2 "--lmp no-such-lmp-here: not found on PATH"
                 chute --preset quick --lmp no-such-lmp-here)
bagnold_cli_test(chute_kn_huge 2 "--kn 1e\\+308: expected 1e2 <= k_n <= 1e10"
                 chute --preset quick --kn 1e308)
bagnold_cli_test(chute_dt_fraction_small 2 "--dt-fraction 0.5: expected 1 <= dt_fraction <= 1e4"
                 chute --preset quick --dt-fraction 0.5)
bagnold_cli_test(chute_np_zero 2 "--np 0: expected 1 <= np <= 4096"
                 chute --preset quick --np 0)
# Inputs whose result would not be a finite number, unknown subcommands, ignored flags.
bagnold_cli_test(theory_phi_tiny 2 "--phi 1e-200 is outside the valid range 1e-6 <= phi < 0.64"
                 theory --phi 1e-200)
bagnold_cli_test(theory_gc_huge 2 "g_c = 1e\\+308 at phi = 0.5 .--gc 1e308. is outside the valid range 0 < g_c <= 1e12"
                 theory --phi 0.5 --gc 1e308)
bagnold_cli_test(theory_sensitivity_csv 2 "--sensitivity has no csv form"
                 theory --sensitivity --format csv)
bagnold_cli_test(contact_kn_huge 2 "--kn: k_n = 1e\\+308 is outside the valid range 0 < k_n <= 1e15"
                 contact --kn 1e308)
bagnold_cli_test(unknown_subcommand 2 "unknown subcommand 'frobnicate' .valid: theory, contact, chute, ed, shear, report, campaign, validate."
                 frobnicate)
# Unreadable inputs are named, never raw C++ errors (exit 2).
bagnold_cli_test(ed_resume_directory 2 "checkpoint '/tmp' is not a file"
                 ed --resume /tmp)
bagnold_cli_test(report_empty_folder 2 "holds no result files"
                 report ${CMAKE_CURRENT_SOURCE_DIR}/presets)
bagnold_cli_test(report_with_not_a_dir 2 "--with '/nonexistent/dir' is not a directory of result files"
                 report ${CMAKE_CURRENT_SOURCE_DIR}/presets --with /nonexistent/dir)
bagnold_cli_test(report_with_itself 2 "--with '${CMAKE_CURRENT_SOURCE_DIR}/presets' is DIR itself"
                 report ${CMAKE_CURRENT_SOURCE_DIR}/presets --with ${CMAKE_CURRENT_SOURCE_DIR}/presets)
bagnold_cli_test(report_with_no_results 2 "--with '${CMAKE_CURRENT_SOURCE_DIR}/presets' holds no result files"
                 report ${CMAKE_CURRENT_BINARY_DIR} --with ${CMAKE_CURRENT_SOURCE_DIR}/presets)
bagnold_cli_test(report_with_twice 2 "--with '${CMAKE_CURRENT_SOURCE_DIR}/presets/' names the folder of --with '${CMAKE_CURRENT_SOURCE_DIR}/presets' again"
                 report ${CMAKE_CURRENT_BINARY_DIR} --with ${CMAKE_CURRENT_SOURCE_DIR}/presets --with ${CMAKE_CURRENT_SOURCE_DIR}/presets/)
# A preset and the command line accept the same values: every run of a preset
# is checked by the command that will read it (one range per parameter).
bagnold_cli_test(preset_range_phi063 2 "run 'ed_phi0.630_n500': phi = 0.63 is outside the valid range 0 < phi <= 0.62"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_range_phi063.toml --list)
bagnold_cli_test(preset_range_nfrac 2 "run 'ed_phi0.550_n256.5': --n = 256.5 is outside the valid range: an integer"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_range_nfrac.toml --list)
bagnold_cli_test(preset_range_shear0 2 "--shear = 0 is outside 0 < gammadot <= 1e6 for a campaign run"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_range_shear0.toml --list)
bagnold_cli_test(preset_range_ladder_tsample 2 "run 'chute_lammps_theta24_kn2e6_from2e5': --t-sample 5: expected 12 <= t_sample"
                 campaign --preset ${CMAKE_CURRENT_SOURCE_DIR}/presets/preset_range_ladder_tsample.toml --list)
# A campaign re-runs a chute result written with another version of its deck
# and skips one written with the current deck (a short real chute: label lammps).
if(TARGET bagnold-lmp)
  add_test(NAME cli.campaign_stale_chute COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_stale_chute_test.sh $<TARGET_FILE:bagnold>)
  set_tests_properties(cli.campaign_stale_chute PROPERTIES LABELS lammps TIMEOUT 300)
  # A stiffness ladder: stages start after the stage below, re-run when it changes.
  add_test(NAME cli.campaign_ladder COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_ladder_test.sh $<TARGET_FILE:bagnold>)
  set_tests_properties(cli.campaign_ladder PROPERTIES LABELS lammps TIMEOUT 400)
endif()
# The engine cross-check in a campaign: the LIGGGHTS run and its LAMMPS twin
# start only from their source's kept state, both from the same one (~2 min).
if(TARGET bagnold-lmp AND TARGET bagnold-liggghts)
  add_test(NAME cli.campaign_engines_from_state COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_engines_state_test.sh $<TARGET_FILE:bagnold>)
  set_tests_properties(cli.campaign_engines_from_state PROPERTIES LABELS "lammps;liggghts;slow" TIMEOUT 900)
endif()
# bagnold chute --dump: refused before any run (a value out of range, no --out, an engine or option it cannot serve).
foreach(bad 0 -1 nan inf 100001)
  bagnold_cli_test(chute_dump_range_${bad} 2 "--dump ${bad}: expected 0 < EVERY <= 1e5 \\(tau of flow between frames\\)"
                   chute --preset quick --dump ${bad} --out /tmp/x.h5)
endforeach()
bagnold_cli_test(chute_dump_needs_out 2 "--dump: give --out as well" chute --preset quick --dump 5)
bagnold_cli_test(chute_dump_ed_needs_out 2 "--dump: give --out as well" chute --engine ed --preset quick --dump 5)
bagnold_cli_test(chute_dump_liggghts 2 "--dump: written by --engine lammps and ed only, not by liggghts"
                 chute --engine liggghts --preset quick --dump 5 --out /tmp/x.h5)
bagnold_cli_test(chute_dump_state_in 2 "--dump and --state-in: the decks that start from a state write no dump"
                 chute --preset quick --state-in /tmp/x.restart --dump 5 --out /tmp/x.h5)
bagnold_cli_test(chute_dump_kn_start 2 "--dump and --kn-start: the ramp changes the time step"
                 chute --preset quick --kn 2e6 --kn-start 2e5 --dump 5 --out /tmp/x.h5)
# A short ED chute's dump parses as LAMMPS's dump custom (frames, spheres, header, velocities; ~20 s).
add_test(NAME cli.chute_dump_ed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chute_dump_test.sh $<TARGET_FILE:bagnold> ed)
set_tests_properties(cli.chute_dump_ed PROPERTIES LABELS ed TIMEOUT 300)
if(TARGET bagnold-lmp)
  # The same for a short LAMMPS chute (~30 s).
  add_test(NAME cli.chute_dump_lammps COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chute_dump_test.sh $<TARGET_FILE:bagnold> lammps)
  set_tests_properties(cli.chute_dump_lammps PROPERTIES LABELS lammps TIMEOUT 300)
endif()
# The bad-input corpus: every subcommand, presets, result files (docs/errors.md).
include(${CMAKE_CURRENT_SOURCE_DIR}/corpus.cmake)
# A chute killed mid-run (kill -9 of bagnold and its LAMMPS child), alone and
# as a campaign run, is run again, never reported from a partial file (~50 s).
if(TARGET bagnold-lmp)
  add_test(NAME cli.chute_kill_and_rerun COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chute_kill_test.sh $<TARGET_FILE:bagnold>)
  set_tests_properties(cli.chute_kill_and_rerun PROPERTIES LABELS lammps TIMEOUT 300)
endif()
# Faults of the machine while bagnold writes (docs/errors.md, "Faults of the
# machine"): a file-size limit, a full disk (a small tmpfs in a mount
# namespace of the test's own: skipped, 77, without CAP_SYS_ADMIN) and a
# campaign folder made read-only mid-run (as the user nobody: skipped without
# root). Each write fails naming the file and the cause, old files intact.
add_test(NAME cli.write_fault_file_size COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/write_fault_test.sh file-size $<TARGET_FILE:bagnold>)
set_tests_properties(cli.write_fault_file_size PROPERTIES LABELS ed TIMEOUT 300)
set(fault_lammps "")
set(fault_labels ed)
if(TARGET bagnold-lmp)  # the disk-full case of a chute's --restart-out
  set(fault_lammps lammps)
  set(fault_labels "ed;lammps")
endif()
add_test(NAME cli.write_fault_disk_full
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/write_fault_test.sh disk-full $<TARGET_FILE:bagnold> ${fault_lammps})
set_tests_properties(cli.write_fault_disk_full PROPERTIES LABELS "${fault_labels}" TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME cli.write_fault_read_only COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/write_fault_test.sh read-only $<TARGET_FILE:bagnold>)
set_tests_properties(cli.write_fault_read_only PROPERTIES LABELS ed TIMEOUT 300 SKIP_RETURN_CODE 77)
# A small campaign (three ED runs, a two-stage LAMMPS ladder, the report)
# SIGKILLed at 20 seeded random moments (BAGNOLD_KILL_SEED, BAGNOLD_KILLS) and
# resumed after each: the same summary.csv as an uninterrupted run, no run
# done twice, no stale lock or temporary (a few minutes: slow).
if(TARGET bagnold-lmp)
  add_test(NAME cli.campaign_random_kills COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_random_kill_test.sh $<TARGET_FILE:bagnold>)
  set_tests_properties(cli.campaign_random_kills PROPERTIES LABELS "lammps;slow" TIMEOUT 1200 RUN_SERIAL TRUE)
endif()
# docs/examples/read_results.py, the example of docs/python.md, on two short ED
# runs and their summary: it prints what bagnold printed (~3 s; runs the ED engine).
add_test(NAME cli.python_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_example_test.sh $<TARGET_FILE:bagnold> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.python_example PROPERTIES LABELS ed TIMEOUT 120)

bagnold_sanitize_tests()
# --until-steady: windows land with their state, a re-run skips them, a kill
# between windows resumes bitwise, another run's folder is refused (ED, ~20
# s); with bagnold-lmp also a DE chute's windows continuing its restart (a
# test of its own, label lammps: the sanitized suite runs no LAMMPS).
add_test(NAME cli.chute_until_steady COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chute_until_steady_test.sh $<TARGET_FILE:bagnold> ed)
set_tests_properties(cli.chute_until_steady PROPERTIES LABELS ed TIMEOUT 600)
if(TARGET bagnold-lmp)
  add_test(NAME cli.chute_until_steady_lammps
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chute_until_steady_test.sh $<TARGET_FILE:bagnold> lammps)
  set_tests_properties(cli.chute_until_steady_lammps PROPERTIES LABELS lammps TIMEOUT 600)
  # A DE chute from an ED chute's checkpoint (--ed-state-in), end to end, and its second window (~30 s).
  add_test(NAME cli.chute_ed_state COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chute_ed_state_test.sh $<TARGET_FILE:bagnold>)
  set_tests_properties(cli.chute_ed_state PROPERTIES LABELS lammps TIMEOUT 600)
endif()
bagnold_cli_test(chute_until_steady_needs_out 2 "--until-steady needs --out"
                 chute --engine ed --theta 24 --preset quick --until-steady 200)
bagnold_cli_test(chute_until_steady_range 2 "--until-steady -3: expected 0 \\(one run\\) or a flow-time budget 0 < tau <= 1e6"
                 chute --engine ed --theta 24 --preset quick --until-steady -3)
bagnold_cli_test(chute_until_steady_short 2 "--until-steady 50: expected a budget of at least the first window's flow, 140 tau"
                 chute --engine ed --theta 24 --preset quick --until-steady 50 --out ${CMAKE_CURRENT_BINARY_DIR}/never.h5)
bagnold_cli_test(chute_until_steady_resume 2 "--until-steady keeps an ED chute's state at the end of every window"
                 chute --engine ed --theta 24 --preset quick --until-steady 500 --out ${CMAKE_CURRENT_BINARY_DIR}/never.h5
                 --checkpoint ${CMAKE_CURRENT_BINARY_DIR}/never.ckpt)
# bagnold chute --engine ed with its defaults only (the TC of 2e12, a start
# from above) is steady by SPEC's test at 24 deg in the narrow geometry
# (shared/SPEC.md "Steady chutes"; docs/accuracy.md "ED chute: the
# reference"; ~50 s on one core).
add_test(NAME cli.chute_ed_defaults_steady
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh 0 "\"status\": \"steady\""
                 $<TARGET_FILE:bagnold> chute --engine ed --theta 24 --preset narrow --format json)
set_tests_properties(cli.chute_ed_defaults_steady PROPERTIES LABELS ed TIMEOUT 900)
