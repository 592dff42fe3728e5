#!/usr/bin/env python3
"""The TOPP-RA time-optimal bound of a path exported by `deltaplc plan --export-coef FILE`.

The dynamics come from the compiled ST, never from Python: the file holds, on a grid of s, q(s),
q'(s), q''(s) and the coefficients of eq. 3-52..3-55 (Ms, Cs, Ns with the Coulomb part Fc*sgn(q'),
and Ds = Kv*q' for the viscous part), so that along the path
    tau = Ms*sdd + Cs*sd^2 + Ds*sd + Ns,   qd = q'*sd,   qdd = q'*sdd + q''*sd^2.
TOPP-RA (reachability analysis) gives the fastest rest-to-rest motion on that path (bang-bang in the
binding constraint): no profile can be faster, so every plan's T >= T_bound.

The viscous term Ds*sd is not of TOPP-RA's form (linear in sdd and sd^2). It is relaxed soundly: with
0 <= sd <= sd_up(s) the term lies between min(0, Ds*sd_up) and max(0, Ds*sd_up), and the torque band
is widened by that range, so the relaxed feasible set contains the true one and its optimum stays a
lower bound. sd_up starts from the joint-speed limit and is tightened by the relaxed solution itself.

usage: toppra_bound.py COEF.csv     prints {"T_bound": seconds} (exit 1 and a message on failure)
Used by `deltaplc plan --profile spline` and tests/planning/test_toppra.py.
"""
import json
import sys

import numpy as np
import toppra
import toppra.algorithm
import toppra.constraint

toppra.setup_logging("WARNING")


class Precomputed(toppra.constraint.LinearConstraint):
    """A canonical linear constraint a*u + b*x + c = v, F*v <= g, with coefficients given on the grid."""

    def __init__(self, a, b, c, F, g, xbound=None):
        super().__init__()
        self.a, self.b, self.c, self.F, self.g, self.xbound = a, b, c, F, g, xbound
        self.identical = True
        self.dof = a.shape[1] if a is not None else 0

    def compute_constraint_params(self, path, gridpoints, *args, **kwargs):
        assert len(gridpoints) == (len(self.a) if self.a is not None else len(self.xbound))
        return self.a, self.b, self.c, self.F, self.g, None, self.xbound


class SpeedBound(toppra.constraint.LinearConstraint):
    def __init__(self, xbound):
        super().__init__()
        self.xbound = xbound

    def compute_constraint_params(self, path, gridpoints, *args, **kwargs):
        return None, None, None, None, None, None, self.xbound


def load_coef(fname):
    """s, q, q', q'', Ms, Cs, Ns, Ds (arrays, joints in columns) and the limits of the file's header."""
    with open(fname) as f:
        head = f.readline().lstrip("# ").split()
        limits = {k: float(v) for k, v in (item.split("=") for item in head)}
        names = f.readline().strip().split(",")
        data = np.loadtxt(f, delimiter=",")
    cols = {n: data[:, i] for i, n in enumerate(names)}
    pick = lambda base: np.stack([cols[f"{base}{i}"] for i in (1, 2, 3)], axis=1)
    return cols["s"], pick("q"), pick("dq"), pick("ddq"), pick("Ms"), pick("Cs"), pick("Ns"), pick("Ds"), limits


def toppra_bound(s, q, dq, ddq, ms, cs, ns, ds, lim):
    tau, qd_max, qdd_max = lim["tau_max_Nm"], lim["qd_max_rad_s"], lim["qdd_max_rad_s2"]
    path = toppra.SplineInterpolator(s, q)
    eye = np.vstack([np.eye(3), -np.eye(3)])
    with np.errstate(divide="ignore"):
        x_up = np.min(np.where(np.abs(dq) > 1e-12, (qd_max / np.abs(dq)) ** 2, np.inf), axis=1)
    x_up = np.minimum(x_up, 1e8)
    acc = Precomputed(dq, ddq, np.zeros_like(dq), eye, np.full(6, qdd_max))
    sd_up = np.sqrt(x_up)
    t_bound = None
    for _ in range(6):  # tighten the viscous relaxation with the relaxed optimum's own speeds
        lo = np.minimum(0.0, ds * sd_up[:, None])
        hi = np.maximum(0.0, ds * sd_up[:, None])
        F = np.repeat(eye[None, :, :], len(s), axis=0)
        g = np.hstack([tau - lo, tau + hi])
        trq = Precomputed(ms, cs, ns, F, g)
        trq.identical = False
        spd = SpeedBound(np.stack([np.zeros_like(x_up), x_up], axis=1))
        inst = toppra.algorithm.TOPPRA([spd, acc, trq], path, gridpoints=s, solver_wrapper="seidel")
        inst.compute_parameterization(0.0, 0.0)
        sd = inst.problem_data.sd_vec
        if sd is None:
            raise RuntimeError("TOPP-RA found no parameterisation: %s" % inst.problem_data.return_code)
        sd = np.maximum(sd, 0.0)
        t_new = float(np.sum(2.0 * np.diff(s) / (sd[:-1] + sd[1:])))
        if not np.any(ds):
            return t_new
        if t_bound is not None and abs(t_new - t_bound) < 1e-9 * t_new:
            break
        t_bound = t_new
        sd_up = np.minimum(sd_up, sd * (1.0 + 1e-9) + 1e-9)
    return t_bound


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        bound = toppra_bound(*load_coef(sys.argv[1]))
    except (OSError, ValueError, KeyError, RuntimeError) as e:
        print(f"toppra_bound: {e}", file=sys.stderr)
        return 1
    print(json.dumps({"T_bound": bound}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
