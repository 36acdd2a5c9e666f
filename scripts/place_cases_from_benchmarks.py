#!/usr/bin/python3
"""Copy the pole-placement benchmark cases into the project (tests/data/place_cases.json).

Needs the benchmark collection's place.json (its path is the one argument), which is not part of
the project: the JSON it writes is committed,
so the tests never need this script. Standard library only.

Kept per case: the inputs (A, B, poles), the exact single-input gain where known (Ackermann in
100-digit arithmetic) with the pole error of that exact gain rounded to double (the floor no
double-precision gain can beat), and SciPy 1.10.1's place_poles results (YT and KNV0: status,
pole error evaluated by a multiprecision eigensolver, eigenvector condition, K error vs exact, and
the gain K itself, on which the tests check their own high-precision pole error against SciPy's).

Usage: /usr/bin/python3 scripts/place_cases_from_benchmarks.py path/to/place.json
"""
import json
import os
import sys

if len(sys.argv) != 2:
    sys.exit("usage: /usr/bin/python3 scripts/place_cases_from_benchmarks.py path/to/place.json")
SRC = sys.argv[1]
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "place_cases.json")


def scipy_block(run):
    if run is None:
        return None
    out = {"status": run["status"]}
    for key in ("poles_maxrel_err_mp_eig", "closed_loop_eigvec_cond", "K_rel_err_vs_exact", "K"):
        if key in run:
            out[key] = run[key]
    return out


def main():
    with open(SRC) as f:
        data = json.load(f)
    cases = []
    for c in data["cases"]:
        ref = c["reference"]
        case = {
            "name": c["name"],
            "notes": c["notes"],
            "A": c["inputs"]["A"],
            "B": c["inputs"]["B"],
            "poles": c["inputs"]["poles"],
            "exact_known": c["exact_known"],
            "ctrb_cond_2": ref.get("ctrb_cond_2"),
            "scipy_yt": scipy_block(c["scipy"].get("place_poles_YT")),
            "scipy_knv0": scipy_block(c["scipy"].get("place_poles_KNV0")),
        }
        if "K_exact" in ref:
            case["K_exact"] = ref["K_exact"]
            case["rounded_exact_K_pole_error"] = ref["poles_of_rounded_K_maxrel_err"]
            case["exact_eigvec_cond"] = ref["closed_loop_eigvec_cond"]
        cases.append(case)
    doc = {
        "source": "the benchmark collection's place.json (copied by scripts/place_cases_from_benchmarks.py)",
        "conventions": data["conventions"],
        "sources": data["sources"],
        "cases": cases,
    }
    with open(OUT, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    print(f"wrote {len(cases)} cases to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
