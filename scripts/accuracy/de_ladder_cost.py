#!/usr/bin/env python3
"""Step counts of the stiff end by stiffness ladders against direct starts
(docs/accuracy.md, "DE: stiffness ladder"), per angle and for the 5-angle
study. A direct start at k_n builds its state and spends t_equil + t_sample at
k_n; a ladder pays t_equil once at its first stage and then, per later stage,
the geometric ramp (nramp stages over ramp_tau, at the stage's dt), the
re-equilibration and the measurement. dt = t_c / F with the SPEC's exact
damping for e_n = 0.9 (m_eff = 1/2). Wall time = steps x particles / the
measured particle-steps per second (argument, default 1.0e7 per core: the
narrow chute at 2e5 on one core, docs/accuracy.md).

    /usr/bin/python3 scripts/accuracy/de_ladder_cost.py [particles] [particle_steps_per_s]
"""
import math
import sys


def steps_per_tau(kn, dt_fraction=50, en=0.9):
    gamma_n = 2 * abs(math.log(en)) * math.sqrt(2 * kn) / math.sqrt(math.pi ** 2 + math.log(en) ** 2)
    t_c = math.pi / math.sqrt(2 * kn - gamma_n ** 2 / 4)
    return dt_fraction / t_c


def ladder(kns, dts, t_equil_first, t_sample_first, t_equil, t_sample, ramp_tau=2, nramp=8):
    """Steps of every stage of one ladder."""
    out = [(t_equil_first + t_sample_first) * steps_per_tau(kns[0], dts[0])]
    for k in range(1, len(kns)):
        s = sum(ramp_tau / nramp * steps_per_tau(kns[k - 1] * (kns[k] / kns[k - 1]) ** (i / nramp), dts[k])
                for i in range(1, nramp + 1))
        out.append(s + (t_equil + t_sample) * steps_per_tau(kns[k], dts[k]))
    return out


def main(argv):
    particles = float(argv[1]) if len(argv) > 1 else 2296
    rate = float(argv[2]) if len(argv) > 2 else 1.0e7
    kns = [2e5, 2e6, 2e7, 2e8]
    print(f"particles {particles:g}, {rate:.3g} particle-steps/s")
    print("| plan | stage steps (2e5, 2e6, 2e7, 2e8) | steps per angle | hours per angle | hours, 5 angles |")
    print("|---|---|---|---|---|")
    plans = [
        ("direct starts, 120 + 60 tau, t_c/50", None),
        ("ladder 120+40 / 2+20+40, t_c/50", [50, 50, 50, 50]),
        ("ladder 120+40 / 2+20+40, t_c/50 to 2e6, t_c/20 above", [50, 50, 20, 20]),
        ("ladder 120+40 / 2+20+40, t_c/50 to 2e6, t_c/10 above", [50, 50, 10, 10]),
    ]
    for name, dts in plans:
        if dts is None:
            stages = [180 * steps_per_tau(k) for k in kns]
        else:
            stages = ladder(kns, dts, 120, 40, 20, 40)
        total = sum(stages)
        hours = total * particles / rate / 3600
        print(f"| {name} | {', '.join(f'{s:.3g}' for s in stages)} | {total:.3g} | {hours:.2f} | {5 * hours:.1f} |")


if __name__ == "__main__":
    main(sys.argv)
