#!/usr/bin/env python3
"""Step counts of a chute run started directly at k_n against one continued
from 2e5 (docs/accuracy.md, "DE: stiffness continuation vs a direct start").

dt = t_c / 50 with the SPEC's exact damping for e_n = 0.9 (m_eff = 1/2);
continuation = t_equil at 2e5, a geometric ramp of `nramp` stages over
`ramp_tau`, `t_after_ramp` at the target, then t_sample (inputs/lammps/chute.lmp
defaults: 8 stages, 4 tau, 10 tau).

    /usr/bin/python3 scripts/accuracy/de_continuation_cost.py
"""
import math


def steps_per_tau(kn, en=0.9, dt_fraction=50):
    gamma_n = 2 * abs(math.log(en)) * math.sqrt(2 * kn) / math.sqrt(math.pi ** 2 + math.log(en) ** 2)
    t_c = math.pi / math.sqrt(2 * kn - gamma_n ** 2 / 4)
    return round(dt_fraction / t_c)


def direct(kn, t_equil, t_sample):
    return (t_equil + t_sample) * steps_per_tau(kn)


def continued(kn, t_equil, t_sample, kn_start=2e5, ramp_tau=4, nramp=8, t_after_ramp=10):
    steps = t_equil * steps_per_tau(kn_start)
    for i in range(1, nramp + 1):
        steps += ramp_tau / nramp * steps_per_tau(kn_start * (kn / kn_start) ** (i / nramp))
    return steps + (t_after_ramp + t_sample) * steps_per_tau(kn)


if __name__ == "__main__":
    print("| target k_n | lengths (tau) | direct (steps) | continued (steps) | continued/direct |")
    print("|---|---|---|---|---|")
    for t_equil, t_sample in [(40, 30), (80, 60)]:
        for kn in [2e6, 2e7, 2e8]:
            d, c = direct(kn, t_equil, t_sample), continued(kn, t_equil, t_sample)
            print(f"| {kn:.0e} | {t_equil} + {t_sample} | {d:.3g} | {c:.3g} | {c / d:.2f} |")
