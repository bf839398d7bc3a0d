#!/usr/bin/env python3
"""Tunes the head-neck joint restraints of scenarios/nbdl-15g-frontal.yaml (docs/validation.md).

Objective: the mean ISO/TS 18571 overall rating (as computed by `occusim compare`) of the two head
channels of the NBDL data, head pitch (Head_YrotDisp_avg) and head x acceleration
(Head_XAccel_avg), against the model's head.lab.flexion and head.cg.lab.acc.x. Nothing else of
the data is used. Method: coordinate search with multiplicative steps (halved when no step
improves) over k (elastic stiffness at the neutral angle, per joint), c (damping, per joint), the
flexion limits (per joint) and the stop stiffness (per joint; stop_cubic = 30 x stop_stiffness).

Usage: scripts/tune_nbdl.py BUILD/occusim [--write]
  --write puts the best values into the scenario, and the same flexion law, damping, flexion limit
  and stops into the built-in occupant's lower_neck and head_neck restraints (data/occupants/
  ucin-50th-male.yaml, flexion axis; its extension limits are kept; rebuild occusim after it).
"""
import json, math, os, re, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(ROOT, "scenarios", "nbdl-15g-frontal.yaml")
OCCUPANT = os.path.join(ROOT, "data", "occupants", "ucin-50th-male.yaml")
DATA = os.path.join(ROOT, "validation", "data", "nbdl-15g", "nbdl15g_t1_and_head.csv")
BEGIN, END = "# >>> tuned restraints (scripts/tune_nbdl.py)\n", "# <<< tuned restraints\n"
G_MOMENT = 4.2139 * 9.80665 * 0.015  # N m: gravity on the head about the pivots, upright start

def table(k):
    x0 = 0.5  # rad: E(x) = k x (1 + (x / x0)^2)
    return [[d, round(k * math.radians(d) * (1 + (math.radians(d) / x0) ** 2), 3)] for d in (0, 10, 20, 30, 40, 60)]

def restraint(joint, k, c, limit_deg, stop):
    pts = table(k)
    neutral = round(math.degrees(G_MOMENT / k), 3)  # k n = m g e: the spring holds the head up at 0
    return (f"  - joint: {joint}\n    angles: coordinates\n    angle: {{table_deg: {json.dumps(pts)}, "
            f"neutral_deg: {neutral}, limits_deg: [{-round(limit_deg, 2)}, 30], stop_stiffness: {round(stop, 1)}, "
            f"stop_cubic: {round(30 * stop, 1)}, damping: {round(c, 4)}}}\n")

def block(p):
    return (BEGIN + restraint("lower_neck", p["k1"], p["c1"], p["lim1"], p["s1"]) +
            restraint("head_neck", p["k2"], p["c2"], p["lim2"], p["s2"]) + END)

def with_block(text, p):
    a, b = text.index(BEGIN), text.index(END) + len(END)
    return text[:a] + block(p) + text[b:]

def occupant_flexion(joint, k, c, limit_deg, stop, text):
    """The occupant file's text with the flexion axis of `joint` set to the tuned law (the line after
    `  - joint: <joint>` that starts with `    flexion:`; its upper (extension) limit is kept)."""
    pat = re.compile(r"(  - joint: " + joint + r"\n(?:    .*\n)*?    flexion: \{)(.*?)(\}.*\n)")
    m = pat.search(text)
    upper = re.search(r"limits_deg: \[[^,]+, ([^\]]+)\]", m.group(2)).group(1)
    law = (f"table_deg: {json.dumps(table(k))}, damping: {round(c, 4)}, limits_deg: [{-round(limit_deg, 2)}, {upper}], "
           f"stop_stiffness: {round(stop, 1)}, stop_cubic: {round(30 * stop, 1)}")
    return text[:m.start(2)] + law + text[m.end(2):]

def write_occupant(p):
    text = open(OCCUPANT).read()
    text = occupant_flexion("lower_neck", p["k1"], p["c1"], p["lim1"], p["s1"], text)
    text = occupant_flexion("head_neck", p["k2"], p["c2"], p["lim2"], p["s2"], text)
    with open(OCCUPANT, "w") as f:
        f.write(text)

def rate(occusim, p, text, work):
    scen = os.path.join(ROOT, "scenarios", ".tune_nbdl.yaml")  # same directory: the CSV path resolves
    with open(scen, "w") as f:
        f.write(with_block(text, p))
    out = os.path.join(work, "run")
    r = subprocess.run([occusim, "run", "-q", scen, "-o", out], capture_output=True, text=True)
    os.remove(scen)
    if r.returncode != 0:
        return 0.0, {}
    res = {}
    for name, sim, test, unit in (("pitch", "head.lab.flexion", "Head_YrotDisp_avg", "deg"),
                                  ("accel", "head.cg.lab.acc.x", "Head_XAccel_avg", "g")):
        js = os.path.join(work, name + ".json")
        subprocess.run([occusim, "compare", f"{out}/channels.csv:{sim}", f"{DATA}:{test}", "--test-time", "t_ms",
                        "--test-time-unit", "ms", "--test-unit", unit, "--json", js], capture_output=True, check=True)
        with open(js) as f:
            res[name] = json.load(f)["overall"]
    return 0.5 * (res["pitch"] + res["accel"]), res

def main():
    occusim, write = sys.argv[1], "--write" in sys.argv
    text = open(SCENARIO).read()
    p = {"k1": 25.0, "k2": 25.0, "c1": 2.0, "c2": 1.0, "lim1": 25.0, "lim2": 20.0, "s1": 358.0, "s2": 79.4}
    with tempfile.TemporaryDirectory() as work:
        best, parts = rate(occusim, p, text, work)
        print("start", round(best, 4), parts, flush=True)
        step = 1.6
        while step > 1.05:
            improved = False
            for key in p:
                for f in (step, 1 / step):
                    q = dict(p, **{key: p[key] * f})
                    score, qparts = rate(occusim, q, text, work)
                    if score > best + 1e-4:
                        p, best, parts, improved = q, score, qparts, True
                        print(f"{key} x{f:.3f}: {best:.4f} {qparts}", flush=True)
                        break
            if not improved:
                step = math.sqrt(step)
        print("best", round(best, 4), parts, {k: round(v, 4) for k, v in p.items()})
    if write:
        with open(SCENARIO, "w") as f:
            f.write(with_block(text, p))
        write_occupant(p)

if __name__ == "__main__":
    main()
