#!/usr/bin/python3
"""Markdown table of a campaign folder's chute runs, from the JSON summaries
`bagnold campaign` keeps in DIR/logs/<id>.json (what `bagnold chute --format
json` printed): status, phi, B_yy, B_xy, Z, force ratio, nu_c t_c, the
tan-theta check and the wall time of every run, and their sum.

    scripts/studies/chute_table.py studies/fig2
"""
import json
import math
import pathlib
import sys



def contact_time(kn, en=0.9):
    """Silbert's t_c for m = 1 spheres (reduced mass 1/2): pi / sqrt(2 k_n / m_eff - gamma_n^2 / 4)."""
    m_eff = 0.5
    log_e = math.log(en)
    gamma_n = 2 * math.sqrt(kn * m_eff) * -log_e / math.sqrt(math.pi ** 2 + log_e ** 2) / m_eff
    return math.pi / math.sqrt(kn / m_eff - gamma_n ** 2 / 4)


def pm(d, k, digits=3):
    v, e = d.get(k), d.get(k + "_err")
    if v is None:
        return "—"
    if e is None:
        return f"{v:.{digits}g}"
    return f"{v:.{digits}g} ± {e:.2g}"


def main(folder):
    rows = []
    for f in sorted(pathlib.Path(folder, "logs").glob("chute_*.json")):
        text = f.read_text()
        if not text.strip():
            continue
        d = json.loads(text)
        rows.append((d["theta"], d["kn"], "start" if "_from" not in f.stem else "ladder", f.stem, d))
    rows.sort(key=lambda r: (r[0], r[1], r[2] != "ladder"))
    print("| run | status | phi | gammadot | B_yy | B_xy | Z | force ratio | nu_c t_c | (B_xy/B_yy)/tan theta | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    total = 0.0
    for theta, kn, how, stem, d in rows:
        rate = d.get("collision_rate")
        nutc = f"{rate * contact_time(kn, d.get('en', 0.9)):.3g}" if rate else "—"
        wall = d.get("wall_seconds", 0.0)
        total += wall
        label = f"{theta:g} deg, {kn:.0e}".replace("e+0", "e") + ("" if how == "ladder" or kn == 2e5 else " (direct)")
        print(f"| {label} | {d['status']} | {d['phi']:.4f} | {d['gammadot']:.3g} | {pm(d, 'Byy')} | {pm(d, 'Bxy')} | "
              f"{pm(d, 'Z')} | {pm(d, 'force_ratio')} | {nutc} | {pm(d, 'tan_theta_check', 4)} | {wall:.0f} |")
    print(f"\n{len(rows)} chute runs, wall time {total:.0f} s = {total / 3600:.2f} h summed over runs at 1 MPI rank each")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "studies/fig2")
