#!/usr/bin/python3
"""Figures of a bagnold study, drawn from summary.h5 alone (never from a
program's memory). Usage: figures.py SUMMARY_H5 OUTDIR

Writes the analogues of the study's figures and prints 'wrote PATH' per file:
  fig_bagnold_vs_phi.png    B_xx(=B_yy), B_zz, B_xy vs phi: ED, DE, theory
  fig_gc_vs_phi.png         g_c from collisions and from g(r), Torquato curve
  fig_coordination_vs_kn.png  Z vs k_n per angle (the study's Fig. 2; chutes that are not
                            steady hollow), with the binary-collision estimate Z ~ nu_c t_c
                            and the crossover t_c nu_c = 1; the event-driven chutes' nu_c t_c at
                            the stiffness of their TC duration (stars)
  fig_bagnold_vs_kn.png     B_yy and B_xy vs k_n per angle (steady chutes only)
  fig_de_over_ed_vs_kn.png  DE/ED at matched phi (slab by slab) vs k_n per angle
  fig_force_ratio_vs_theta.png  force ratio vs angle per k_n
  fig_profiles_de_ed.png    velocity and phi profiles per angle: DE at the stiffest k_n beside the
                            event-driven (hard-sphere) chutes of the same angle and geometry
  fig_mu_phi_of_I.png       mu(I) and phi(I): DE per k_n and angle, ED, theory at ED's g_c, with
                            the fitted mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I) and phi(I) = phi_c - b I
                            drawn over each route's fitted range (I = sqrt(rho_p/B_yy), rho_p = 6/pi)
  fig_shear_de_over_ed.png  homogeneous shear: DE/ED of B_yy, B_xy, mu, T vs t_c gammadot per phi, with
                            the fits to the k_n -> inf limit (analysis/plots/fig_shear.py)
  fig_profile_<id>.png      per steady chute with a profile (<id>: its result file's name, + _<row> where two
                            names flatten to one): phi(y); u_x(y) with
                            the Bagnold fit u_0 + A [H^3/2 - (H - h)^3/2] over the bulk; T(y); Z(y)
                            of the dump's last frame (DE: overlapping pairs); sigma_yy(y) against
                            the weight above, rho_p g cos(theta) times phi integrated from y to
                            the top; sigma_xy/sigma_yy against tan(theta); the bulk shaded
  fig_snapshot_<id>.png     per steady chute with a dump (<id>.dump beside its result, bagnold
                            chute --dump): the last frame seen from the side (x-y), spheres as
                            circles of their radius coloured by u_x, the base grey
A figure whose data are absent is still drawn, saying 'not measured'.
Every simulation point has its error bar (none where the summary has no error
for it); every axis is labelled with its unit and shows at least three values;
an angle has one symbol and colour in every figure (tests/analysis/figures_test.py).
"""
import os
import sys
import types

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fig_common  # noqa: E402
import fig_shear  # noqa: E402
from fig_chute import chute_ids, fig_per_chute, fig_profiles_de_ed  # noqa: E402
from fig_common import *  # noqa: E402,F401,F403
from fig_rheology import fig_mu_phi_of_I  # noqa: E402
from fig_routes import fig_bagnold, fig_gc  # noqa: E402
from fig_stiff_end import fig_bagnold_vs_kn, fig_coordination, fig_de_over_ed, fig_force_ratio  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    summary, outdir = argv[1], argv[2]
    try:
        f = h5py.File(summary, "r")
    except OSError as e:
        print(f"figures.py: cannot read {summary}: {e}", file=sys.stderr)
        return 1
    with f:
        if f.attrs.get("format") not in ("bagnold-result", b"bagnold-result") or f.attrs.get("kind") not in ("summary", b"summary"):
            print(f"figures.py: {summary} is not a bagnold summary file", file=sys.stderr)
            return 1
        ed, chute, th, stiff = table(f, "ed"), table(f, "chute"), table(f, "theory"), table(f, "stiffness")
        rheo, fits, local = table(f, "rheology"), table(f, "rheology_fits"), table(f, "local_rheology")
        profiles = table(f, "profiles")
        shear, shear_limits = table(f, "shear"), table(f, "shear_limits")
        ids, source_dir = chute_ids(f, len(chute["theta"]) if chute else 0)
    fig_bagnold(ed, chute, th, outdir, shear)
    fig_gc(ed, outdir)
    fig_coordination(stiff, outdir, chute)
    fig_bagnold_vs_kn(stiff, outdir)
    fig_de_over_ed(stiff, outdir)
    fig_force_ratio(chute, outdir)
    fig_mu_phi_of_I(rheo, fits, outdir, shear, local)
    fig_profiles_de_ed(chute, profiles, outdir)
    fig_per_chute(chute, profiles, ids, source_dir, outdir)
    helpers = types.SimpleNamespace(plt=plt, save=fig_common.save, not_measured=not_measured, log_axis=log_axis)
    fig_shear.fig_shear_de_over_ed(shear, shear_limits, outdir, helpers)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
