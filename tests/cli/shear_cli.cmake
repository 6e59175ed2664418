# bagnold shear: every bad value refused before anything runs, naming the value
# and its valid range (exit status 2); --engine ed is bagnold ed.
bagnold_cli_test(shear_phi_zero 2 "--phi 0: expected 0 < phi < 0\\.64"
                 shear --engine lammps --phi 0)
bagnold_cli_test(shear_phi_rcp 2 "--phi 0\\.64: expected 0 < phi < 0\\.64"
                 shear --engine lammps --phi 0.64)
bagnold_cli_test(shear_phi_negative 2 "--phi -0\\.1: expected 0 < phi < 0\\.64"
                 shear --engine lammps --phi -0.1)
bagnold_cli_test(shear_n_small_for_box 2 "--n 100: the box side at phi = 0\\.55 is [0-9.]+ d, expected >= 6 d \\(N >= 227"
                 shear --engine lammps --phi 0.55 --n 100)
bagnold_cli_test(shear_kn_zero 2 "--kn 0: expected 1e3 <= k_n <= 1e13"
                 shear --engine lammps --kn 0)
bagnold_cli_test(shear_kn_negative 2 "--kn -5: expected 1e3 <= k_n <= 1e13"
                 shear --engine lammps --kn -5)
bagnold_cli_test(shear_tc_gd_range 2 "--tc-gd 0\\.5: expected 0 < t_c gammadot <= 0\\.1"
                 shear --engine lammps --tc-gd 0.5)
bagnold_cli_test(shear_kn_and_tc 2 "--kn and --tc-gd both give the stiffness"
                 shear --engine lammps --kn 2e5 --tc-gd 1e-3)
bagnold_cli_test(shear_gammadot_zero 2 "--gammadot 0: expected 0 < gammadot <= 1e3"
                 shear --engine lammps --gammadot 0)
bagnold_cli_test(shear_gammadot_negative 2 "--gammadot -1: expected 0 < gammadot <= 1e3"
                 shear --engine lammps --gammadot -1)
bagnold_cli_test(shear_strain_short 2 "--strain 4: expected 8 <= strain"
                 shear --engine lammps --strain 4)
bagnold_cli_test(shear_too_many_steps 2 "particle-steps .* more than 1e13"
                 shear --engine lammps --kn 1e13 --strain 1e5 --n 100000 --phi 0.5)
bagnold_cli_test(shear_bad_engine 2 "--engine liggghts: expected lammps or ed"
                 shear --engine liggghts)
bagnold_cli_test(shear_bad_format 2 "--format"
                 shear --engine lammps --format xml)
# --engine ed takes bagnold ed's options and refuses as it does.
bagnold_cli_test(shear_ed_refuses_as_ed 2 "phi"
                 shear --engine ed --phi 0.9)
bagnold_cli_test(shear_ed_runs_ed 0 "\"status\": \"complete\""
                 shear --engine ed --phi 0.3 --n 128 --equilibrate 50 --average 100 --format json)
