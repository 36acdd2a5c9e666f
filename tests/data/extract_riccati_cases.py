#!/usr/bin/env python3
"""Copies the CAREX / DAREX benchmark cases used by tests/lib/test_riccati.cpp out of the shared
benchmark collection (care.json, dare.json: Abels and Benner 1999, with high-precision reference
solutions and SciPy 1.10.1's results) into tests/data/care_cases.json and dare_cases.json.

Run once by hand where the collection exists:
    python3 tests/data/extract_riccati_cases.py /path/to/benchmarks
Skipped: carex_4.4 (n = 421, sparse, no stored reference X) and the complex DAREX cases (the
library's interface is real).
"""
import json
import sys
from pathlib import Path

# Cases that have no stabilizing solution in double precision (see the notes in care.json):
#   carex_2.5 (eps = 0): the Hamiltonian has eigenvalues exactly at ±i (a double pair);
#   carex_2.5_eps1e-12: after rounding, the stored data's Hamiltonian is on the axis too;
#   carex_2.8_eps1e-09 / 1e-12: closed-loop abscissa -5e-19 / -5e-25, far below the
#   resolution eps·‖H‖ ≈ 1e-15 of the data (condition estimate 5e16 / 2e16).
# For the first two a double-precision solver finds the "almost stabilizing" solution to ~1e-8
# or reports failure; both are accepted ("either"). The last two must raise StructureError.
EXPECT = {
    "carex_2.5": "either",
    "carex_2.5_eps1e-12": "either",
    "carex_2.8_eps1e-09": "no_solution",
    "carex_2.8_eps1e-12": "no_solution",
}
SKIP = {"carex_4.4"}


def dense(m):
    if isinstance(m, dict):
        r, c = m["shape"]
        out = [[0.0] * c for _ in range(r)]
        for i, j, v in m["ijv"]:
            out[i][j] = v
        return out
    return m


def main(src: Path, dst: Path) -> None:
    care = json.loads((src / "care.json").read_text())
    cases = []
    for c in care["cases"]:
        if c["name"] in SKIP:
            continue
        i, ref, sp = c["inputs"], c["reference"], c["scipy"]
        cases.append({
            "name": c["name"],
            "A": dense(i["A"]), "B": dense(i["B"]), "Q": dense(i["Q"]), "R": dense(i["R"]),
            "X_ref": ref["X"],
            "cond_est": ref["cond_est"],
            "scipy_status": sp["status"],
            "scipy_error": sp.get("fwd_rel_err_vs_reference"),
            "scipy_residual": sp.get("rel_residual_double_eval"),
            "expect": EXPECT.get(c["name"], "solve"),
        })
    (dst / "care_cases.json").write_text(json.dumps({
        "source": "CAREX (Abels and Benner 1999) via the project's benchmark collection; X_ref from "
                  "40-100 digit arithmetic on the stored double data; scipy_* = SciPy 1.10.1",
        "error_metric": "||X - X_ref||_F / ||X_ref||_F",
        "residual_metric": care["conventions"]["rel_residual"],
        "cases": cases}, separators=(",", ":")))
    dare = json.loads((src / "dare.json").read_text())
    dcases = []
    for c in dare["cases"]:
        i, ref, sp = c["inputs"], c["reference"], c["scipy"]
        if i.get("complex"):
            continue
        dcases.append({
            "name": c["name"],
            "A": dense(i["A"]), "B": dense(i["B"]), "Q": dense(i["Q"]), "R": dense(i["R"]),
            "X_ref": dense(ref["X"]),
            "scipy_status": sp["status"],
            "scipy_error": sp.get("fwd_rel_err_vs_reference"),
            "scipy_residual": sp.get("rel_residual_double_eval"),
            "expect": "solve",
        })
    (dst / "dare_cases.json").write_text(json.dumps({
        "source": "DAREX and SciPy's DARE tests via the project's benchmark collection; X_ref high precision",
        "error_metric": "||X - X_ref||_F / ||X_ref||_F",
        "residual_metric": dare["conventions"]["rel_residual"],
        "cases": dcases}, separators=(",", ":")))


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(__file__).resolve().parent)
