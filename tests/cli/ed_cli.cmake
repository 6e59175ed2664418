# bagnold ed: usage errors (exit 2, message naming the value and range) and a
# tiny complete run. Included from tests/cli/CMakeLists.txt.
bagnold_cli_test(ed_phi_range 2 "phi = 0\\.7 is outside the valid range 0 < phi <= 0\\.62"
                 ed --phi 0.7)
bagnold_cli_test(ed_en_range 2 "e_n = 1\\.2 is outside the valid range 0 < e_n <= 1"
                 ed --en 1.2)
bagnold_cli_test(ed_et_range 2 "e_t = -2 is outside the valid range -1 <= e_t <= 1"
                 ed --et -2)
bagnold_cli_test(ed_n_too_small 2 "too small for the cell lists"
                 ed --n 50)
bagnold_cli_test(ed_n_not_integer 2 "--n = 500\\.5 is outside the valid range"
                 ed --n 500.5)
# --shear has one range, 0 <= gammadot <= 1e6 (0: an unsheared box), named at both ends.
bagnold_cli_test(ed_shear_negative 2 "--shear = -1 is outside 0 <= gammadot <= 1e6"
                 ed --shear -1)
bagnold_cli_test(ed_shear_too_large 2 "--shear = 2e\\+06 is outside 0 <= gammadot <= 1e6"
                 ed --shear 2e6)
bagnold_cli_test(ed_unsheared_tc 2 "--tc = 0\\.1: the TC duration is in units of 1/gammadot, and --shear 0 has none"
                 ed --shear 0 --en 1 --et -1 --tc 0.1)
bagnold_cli_test(ed_cooling_no_checkpoint 2 "--checkpoint-every = 5: a cooling run .* is not checkpointed"
                 ed --shear 0 --en 0.9 --checkpoint-every 5)
# A checkpoint (~8 ms) against ~1 us a collision: refused where checkpoints
# would cost over 100 times the run between them (K < 80/N collisions per
# particle), warned of where they cost more than it (K < 8000/N).
bagnold_cli_test(ed_checkpoint_every_too_often 2
                 "--checkpoint-every = 0\\.001 collisions per particle: at N = 256 .* every 0\\.256 collision \\(so every one\\) would cost ~8000 times the run .*valid: 0 \\(never\\) or K >= 0\\.3125"
                 ed --n 256 --checkpoint-every 0.001 --checkpoint ${CMAKE_CURRENT_BINARY_DIR}/ed_too_often.ckpt)
bagnold_cli_test(ed_checkpoint_every_costly 0
                 "warning: --checkpoint-every = 2: at N = 256 checkpoints \\(~8 ms each\\) cost ~16 times the run between them. K >= 31\\.25"
                 ed --n 256 --equilibrate 4 --average 8 --blocks 4 --checkpoint-every 2
                 --checkpoint ${CMAKE_CURRENT_BINARY_DIR}/ed_costly.ckpt)
# The blocking check beside the block errors: 128 blocks of 40 collisions per
# particle reach a plateau of Z's error (1.22 +- 0.22 against the reported
# 1.20); the reported errors are left as they were.
bagnold_cli_test(ed_blocking_check 0 "\"Z_err_plateau\": 1\\.2[0-9]*,"
                 ed --n 256 --equilibrate 500 --average 20000 --blocks 128 --format json)
bagnold_cli_test(ed_cooling_too_long 2 "--average = 1000 is outside 0 < cooling <= 200 collisions per particle"
                 ed --shear 0 --en 0.9 --average 1000)
bagnold_cli_test(ed_cooling_json 0 "\"mode\": \"cooling\""
                 ed --shear 0 --en 0.9 --phi 0.3 --format json)
# Elastic equilibrium (g_c, Z, collision rate vs Carnahan-Starling/Enskog),
# Haff cooling vs Enskog, their HDF5 files and the report's refusal (~10 s).
add_test(NAME cli.ed_unsheared COMMAND ${CMAKE_CURRENT_LIST_DIR}/ed_unsheared_test.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.ed_unsheared PROPERTIES LABELS ed TIMEOUT 120)
bagnold_cli_test(ed_bad_number 2 "--average: 'lots' is not a number"
                 ed --average lots)
bagnold_cli_test(ed_bad_format 2 "--format = 'csv' is not a known format"
                 ed --format csv)
bagnold_cli_test(ed_foreign_checkpoint 2 "is not a bagnold ED checkpoint"
                 ed --resume ${CMAKE_CURRENT_LIST_FILE})
bagnold_cli_test(ed_missing_checkpoint 2 "cannot be opened"
                 ed --resume /nonexistent/ed.ckpt)
bagnold_cli_test(ed_resume_with_phi 2 "--phi cannot be combined with --resume"
                 ed --resume x.ckpt --phi 0.5)
bagnold_cli_test(ed_tiny_run_json 0 "\"status\": \"complete\""
                 ed --phi 0.5 --n 500 --equilibrate 10 --average 20 --blocks 4 --format json)
# Inelastic collapse beyond phi = 0.57 (as in the study) ends as status
# "collapsed" with a reason, exit 0, no estimates - never a hang.
bagnold_cli_test(ed_collapse_reported 0 "\"status\": \"collapsed\""
                 ed --phi 0.60 --n 500 --format json)
# phi = 0.62 is inside "0 < phi <= 0.62" and runs (at N = 256 the box gave it back as 0.6200000000000001).
bagnold_cli_test(ed_phi_at_the_limit 0 "\"phi\": 0\\.62"
                 ed --phi 0.62 --n 256 --equilibrate 1 --average 2 --blocks 4 --format json)
# What the JSON has as null the table prints as a dash, never as 0.000.
bagnold_cli_test(ed_no_rdf_table_dash 0 "g_c from g\\(r\\)   — \\(--no-rdf: g\\(r\\) not sampled\\)"
                 ed --phi 0.5 --n 500 --equilibrate 10 --average 20 --blocks 4 --no-rdf)
bagnold_cli_test(ed_collapse_table_dash 0 "B_yy            —"
                 ed --phi 0.60 --n 500)
