#!/usr/bin/env python3
"""Synthetic-truth study of `wheeltwin identify` (docs/identification.md, "Synthetic truth").

For each seed: hidden plant parameters are drawn (occupant mass +-20 %, inertia scale +-30 %,
mu_s and mu_c +-30 %, sigma0 x0.3-x3, motor constant +-10 %); the identification manoeuvres
run in the twin through the chair runtime (SIL, chair sensors) on that plant and write flight
logs; `identify` fits them from the nominal twin; a held-out manoeuvre compares the nominal and
the calibrated twin over 30 s segments. Prints one line per seed and the summary, and writes
study.json.

    synthetic_study.py WHEELTWIN SOURCE_DIR WORK_DIR [--seeds N] [--first S]
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import time

import yaml

FIT = ["speed_steps", "chirp_yaw", "turns_on_the_spot", "braking_floors"]
HELD_OUT = "chirp_forward"
PARAMS = "occupant_mass,inertia_scale,mu_s,mu_c,sigma0,motor_constant"
# acceptance: relative error bounds per parameter
BOUNDS = {"occupant_mass": 0.02, "yaw_inertia": 0.05, "mu_s": 0.03, "mu_c": 0.03,
          "sigma0": 0.20, "motor_constant": 0.02}


def hidden_parameters(rng):
    mu_c = 0.7 * rng.uniform(0.7, 1.3)
    mu_s = max(0.9 * rng.uniform(0.7, 1.3), mu_c + 0.02)
    return {"occupant_kg": 75.0 * rng.uniform(0.8, 1.2),
            "inertia_scale": rng.uniform(0.7, 1.3),
            "mu_s": mu_s, "mu_c": mu_c,
            "sigma0": 300.0 * math.exp(rng.uniform(math.log(0.3), math.log(3.0))),
            "motor_constant_scale": rng.uniform(0.9, 1.1)}


def write_case(src, work, seed, h):
    os.makedirs(work, exist_ok=True)
    tyre = yaml.safe_load(open(os.path.join(src, "models/tyres/wheelchair_pneumatic_indoor.yaml")))
    tyre["name"] = "hidden_%d" % seed
    lugre = tyre["lugre"]
    lat = lugre["sigma0_lat_per_m"] / lugre["sigma0_per_m"]
    lugre.update({"mu_s": h["mu_s"], "mu_c": h["mu_c"], "sigma0_per_m": h["sigma0"],
                  "sigma0_lat_per_m": h["sigma0"] * lat})
    tyre_file = os.path.join(work, "hidden_tyre.yaml")
    yaml.safe_dump(tyre, open(tyre_file, "w"))
    files = {}
    for name in FIT + [HELD_OUT]:
        s = yaml.safe_load(open(os.path.join(src, "scenarios/identification", name + ".yaml")))
        s["plant"] = {"occupant_kg": h["occupant_kg"], "inertia_scale": h["inertia_scale"],
                      "motor_constant_scale": h["motor_constant_scale"]}
        s["road"]["tyre"] = tyre_file
        s["deploy"] = {"mode": "sil", "config": os.path.join(src, "chair/config/chair.yaml")}
        s["seed"] = seed
        f = os.path.join(work, name + ".yaml")
        yaml.safe_dump(s, open(f, "w"))
        files[name] = f
    return files


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("wheeltwin")
    ap.add_argument("source")
    ap.add_argument("work")
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--first", type=int, default=1)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    rows = []
    for seed in range(a.first, a.first + a.seeds):
        rng = random.Random(seed)
        h = hidden_parameters(rng)
        work = os.path.join(a.work, "seed_%d" % seed)
        files = write_case(a.source, work, seed, h)
        t0 = time.time()
        logs = {}
        for name, f in files.items():
            log = os.path.join(work, name + ".wtlog")
            if not os.path.exists(log):
                subprocess.run([a.wheeltwin, "run", f, "--out", os.path.join(work, "run_" + name),
                                "-q", "--log", log], check=True)
            logs[name] = log
        t_logs = time.time() - t0
        t0 = time.time()
        out = os.path.join(work, "fit")
        subprocess.run([a.wheeltwin, "identify"] + [logs[n] for n in FIT] +
                       ["--params", PARAMS, "--out", out, "--threads", str(a.threads),
                        "--holdout", logs[HELD_OUT]], check=True, stdout=subprocess.DEVNULL)
        t_fit = time.time() - t0
        p = json.load(open(os.path.join(out, "params.json")))
        rep = json.load(open(os.path.join(out, "report.json")))
        truth = {"occupant_mass": h["occupant_kg"], "mu_s": h["mu_s"], "mu_c": h["mu_c"],
                 "sigma0": h["sigma0"], "motor_constant": 1.6 * h["motor_constant_scale"],
                 "inertia_scale": h["inertia_scale"]}
        # the yaw inertia: the hidden plant's (its run's summary) against the fit's derived one
        summary = json.load(open(os.path.join(work, "run_" + FIT[0], "summary.json")))
        d = p["derived"].get("yaw_inertia")
        if d and d["value"] is not None:
            i_true = summary["plant_platform"]["I_kgm2"]
            p["params"]["yaw_inertia"] = {"value": d["value"], "interval": d["interval"]}
            truth["yaw_inertia"] = i_true
        row = {"seed": seed, "hidden": h, "t_logs_s": t_logs, "t_fit_s": t_fit,
               "holdout": rep["holdout"], "params": {}}
        for name, pr in p["params"].items():
            v = pr["value"]
            t = truth[name]
            row["params"][name] = {
                "truth": t, "value": v,
                "rel_err": None if v is None else (v - t) / t,
                "covered": None if v is None else pr["interval"][0] <= t <= pr["interval"][1]}
        rows.append(row)
        errs = " ".join("%s %+.2f%%%s" % (n, 100 * r["rel_err"], "" if r["covered"] else "!")
                        if r["value"] is not None else "%s -" % n
                        for n, r in row["params"].items())
        print("seed %d: fit %.0f s, held out %.4g -> %.4g m: %s" %
              (seed, t_fit, rep["holdout"]["pos_rms_nominal_m"] or float("nan"),
               rep["holdout"]["pos_rms_fitted_m"] or float("nan"), errs), flush=True)
    json.dump(rows, open(os.path.join(a.work, "study.json"), "w"), indent=1)
    print("summary over %d seeds:" % len(rows))
    for name in rows[0]["params"]:
        vals = [r["params"][name] for r in rows]
        got = [v for v in vals if v["value"] is not None]
        if not got:
            print("  %-15s unidentifiable in every seed" % name)
            continue
        within = sum(1 for v in got if abs(v["rel_err"]) <= BOUNDS.get(name, 0.05))
        cov = sum(1 for v in got if v["covered"])
        worst = max(abs(v["rel_err"]) for v in got)
        print("  %-15s identified %d/%d, within %.0f%%: %d, worst %.2f%%, 90%% interval covers: %d"
              % (name, len(got), len(vals), 100 * BOUNDS.get(name, 0.05), within, 100 * worst, cov))
    imp = [r["holdout"]["improvement"] for r in rows if r["holdout"]["improvement"]]
    if imp:
        print("  held-out 30 s position RMS improvement: min %.3gx, median %.3gx" %
              (min(imp), sorted(imp)[len(imp) // 2]))
    print("  identify wall time: max %.0f s" % max(r["t_fit_s"] for r in rows))


if __name__ == "__main__":
    sys.exit(main())
