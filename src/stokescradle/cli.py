"""Command line: ``python -m stokescradle simulate ...`` prints an outcome (JSON with --json).

Dimensionless:  simulate --St 8 --h-min 0.05 --e-dry 1 [--hf23 2 --d23 1 --h23-0 ... --Pg ...]
SI units:       simulate --radius 0.0127 --mass 0.0656 --viscosity 5.1 --h12-0 180e-6 --v1-0 0.1
                         --p-gt 21e6 --e-dry 0.99
A preset:       simulate --preset fig17-chrome --St 3   (presets: stokescradle.PRESETS)
Bad input prints one line naming the parameter and exits with status 2.
"""
from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace

from .outcome import run
from .params import PRESETS, Collision, Physical, Settings

_DIMLESS = ("St", "h_min", "Pg", "c_e", "e_dry", "hf23", "d23", "h23_0")
_SI = ("radius", "mass", "density", "viscosity", "h12_0", "v1_0", "E", "nu", "p_gt", "h_b")


def _parser():
    ap = argparse.ArgumentParser(prog="python -m stokescradle", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("simulate", help="simulate one collision")
    for k in _DIMLESS + _SI:
        s.add_argument("--" + k.replace("_", "-"), dest=k, type=float)
    s.add_argument("--si-hf23", dest="si_hf23", type=float, help="combined 2-3 film in m (SI mode)")
    s.add_argument("--si-h23-0", dest="si_h23_0", type=float, help="initial 2-3 gap in m (SI mode)")
    s.add_argument("--si-d23", dest="si_d23", type=float, help="2-3 air gap in m (SI mode)")
    s.add_argument("--doublet", action="store_true", help="2-3 pair starts as a glued doublet (§6.4)")
    s.add_argument("--rebound", choices=("single", "largest"), default=None)
    s.add_argument("--preset", choices=sorted(PRESETS))
    s.add_argument("--rtol", type=float, default=1e-10)
    s.add_argument("--atol", type=float, default=1e-12)
    s.add_argument("--t-max", dest="t_max", type=float, default=float("inf"))
    s.add_argument("--json", action="store_true", help="print JSON")
    s.add_argument("--arrays", action="store_true", help="include t, h12, h23, v12, v23 in the JSON")
    return ap


def _collision(a) -> Collision:
    si = {k: getattr(a, k) for k in _SI if getattr(a, k) is not None}
    si_extra = {k[3:]: getattr(a, k) for k in ("si_hf23", "si_h23_0", "si_d23") if getattr(a, k) is not None}
    if a.preset or si or si_extra:
        phys = PRESETS[a.preset] if a.preset else None
        if phys is None:
            phys = Physical(**si, **si_extra, e_dry=a.e_dry if a.e_dry is not None else 1.0,
                            doublet=a.doublet)
        else:
            changes = dict(si, **si_extra)
            if a.e_dry is not None:
                changes["e_dry"] = a.e_dry
            phys = replace(phys, **changes)
        if a.St is not None:
            phys = phys.at_St(a.St)
        return phys.collision()
    kw = {k: getattr(a, k) for k in _DIMLESS if getattr(a, k) is not None}
    if "St" not in kw:
        raise ValueError("St: give --St (> 0), or SI parameters / --preset")
    return Collision(doublet=a.doublet, rebound=a.rebound or "single", **kw)


def _finite_or_null(obj):
    """JSON has no NaN: a quantity that does not exist (e.g. e12_s, never separated) is null."""
    if isinstance(obj, float):
        return obj if obj == obj and abs(obj) != float("inf") else None
    if isinstance(obj, dict):
        return {k: _finite_or_null(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite_or_null(v) for v in obj]
    return obj


def main(argv=None) -> int:
    a = _parser().parse_args(argv)
    try:
        c = _collision(a)
        r = run(c, Settings(rtol=a.rtol, atol=a.atol, t_max=a.t_max), record=a.arrays)
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    out = dict(r.summary(), St=c.St, h_min=c.h_min, Pg=c.Pg, c_e=c.c_e, e_dry=c.e_dry,
               hf23=c.hf23, d23=c.d23, h23_0=c.h23_0, doublet=c.doublet)
    if a.arrays:
        out.update(t=r.t.tolist(), h12=r.h12.tolist(), h23=r.h23.tolist(), v12=r.v12.tolist(),
                   v23=r.v23.tolist())
    if a.json:
        print(json.dumps(_finite_or_null(out), indent=1, allow_nan=False))
    else:
        print(f"{r.outcome}  e12={r.e12:.10g}  e23={r.e23:.10g}  e12_s={r.e12_s:.10g}  "
              f"contacts={r.n_contacts}")
    return 0
