#!/usr/bin/python3
"""Copy the matrix-exponential benchmark cases into the project (tests/data/expm_cases.json).

Needs the benchmark collection's expm.json (its path is the one argument), which is not part of
the project: the JSON it writes is committed,
so the tests never need this script. Needs numpy, scipy and mpmath (Debian: python3-scipy,
python3-mpmath) only where a case lacks a condition number:

  * gh19584_stiff_lower_triangular (no condition number in the benchmark, SciPy returns NaN):
    the relative Frobenius condition number ||K||_2 ||A||_F / ||e^A||_F with the Kronecker
    form K of the Frechet derivative, each column L(A, E_ij) taken from the (1,2) block of
    exp([[A, E_ij], [0, A]]) in mpmath at 60 digits;
  * pascal_nilpotent_n60 (NaN in the benchmark): the same quantity, ||K||_2 by power iteration
    on scipy.linalg.expm_frechet (double precision is plenty for a condition number).

Usage: /usr/bin/python3 scripts/expm_cases_from_benchmarks.py path/to/expm.json
"""
import json
import math
import os
import sys

if len(sys.argv) != 2:
    sys.exit("usage: /usr/bin/python3 scripts/expm_cases_from_benchmarks.py path/to/expm.json")
SRC = sys.argv[1]
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "expm_cases.json")


def dense(M):
    if isinstance(M, list):
        return [[float(v) for v in row] for row in M]
    r, c = M["shape"]
    D = [[0.0] * c for _ in range(r)]
    for i, j, v in M["ijv"]:
        D[i][j] = float(v)
    return D


def cond_mpmath(A):
    import mpmath as mp
    mp.mp.dps = 60
    n = len(A)
    Am = mp.matrix(A)
    X = mp.expm(Am)
    K = mp.matrix(n * n, n * n)
    for j in range(n):
        for i in range(n):
            B = mp.zeros(2 * n, 2 * n)
            for r in range(n):
                for c in range(n):
                    B[r, c] = Am[r, c]
                    B[n + r, n + c] = Am[r, c]
            B[i, n + j] = 1
            L = mp.expm(B)
            col = j * n + i
            for c in range(n):
                for r in range(n):
                    K[c * n + r, col] = L[r, n + c]
    s = max(mp.svd_r(K, compute_uv=False))
    return float(s * mp.mnorm(Am, "f") / mp.mnorm(X, "f"))


def cond_power_iteration(A, iters=60):
    import numpy as np
    from scipy.linalg import expm_frechet, expm
    A = np.array(A)
    E = np.random.default_rng(0).standard_normal(A.shape)
    E /= np.linalg.norm(E)
    sigma = 0.0
    for _ in range(iters):
        L = expm_frechet(A, E, compute_expm=False)
        Z = expm_frechet(A.T, L, compute_expm=False)  # adjoint of L(A, .) is L(A^T, .)
        sigma = math.sqrt(np.linalg.norm(Z))
        E = Z / np.linalg.norm(Z)
    return float(sigma * np.linalg.norm(A) / np.linalg.norm(expm(A)))


def finite(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def main():
    data = json.load(open(SRC))
    cases = []
    for c in data["cases"]:
        A = dense(c["inputs"]["A"])
        ref = c["reference"]
        E = dense(ref.get("E_exact", ref["E"]))
        cond = ref.get("expm_cond_rel_fro")
        cond_source = "benchmark (scipy.linalg.expm_cond)"
        if not finite(cond):
            if len(A) <= 4:
                cond = cond_mpmath(A)
                cond_source = "mpmath 60 digits, Kronecker form of the Frechet derivative"
            else:
                cond = cond_power_iteration(A)
                cond_source = "power iteration on scipy.linalg.expm_frechet"
        sc = c["scipy"]
        scipy_err = sc.get("rel_err_fro")
        cases.append({
            "name": c["name"],
            "notes": c["notes"],
            "exact_known": bool(c["exact_known"]),
            "reference_method": ref["method"],
            "A": A,
            "E": E,
            "cond": cond,
            "cond_source": cond_source,
            "scipy_rel_err": scipy_err if finite(scipy_err) else None,
            "scipy_status": sc["status"],
        })
    out = {
        "description": "Matrix exponential test cases with high-precision references, copied from the "
                       "benchmark collection expm.json by scripts/expm_cases_from_benchmarks.py. "
                       "E is the closed form where exact_known, else an mpmath expm at 90 digits. "
                       "scipy_rel_err is SciPy 1.10.1's ||E_scipy - E||_F / ||E||_F (null: SciPy "
                       "returned a non-finite result); cond is the relative Frobenius condition "
                       "number of expm at A.",
        "sources": data["sources"],
        "cases": cases,
    }
    with open(OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("wrote", len(cases), "cases to", os.path.normpath(OUT))


if __name__ == "__main__":
    main()
