"""Command line: ``python -m stokescradle simulate ...`` prints an outcome (JSON with --json).

Dimensionless:  simulate --St 8 --h-min 0.05 --e-dry 1 [--hf23 2 --d23 1 --h23-0 ... --Pg ... --Ca 4]
SI units:       simulate --radius 0.0127 --mass 0.0656 --viscosity 5.1 --h12-0 180e-6 --v1-0 0.1
                         --p-gt 21e6 --e-dry 0.99
A preset:       simulate --preset fig17-chrome --St 3   (presets: stokescradle.PRESETS)
For DEM codes:  table --h-min 0.05 --e-dry 0.9 [--Ca 4] --out wet_restitution.csv
LAMMPS plugin:  lammps build [--force]   (prints the path of pair_style wet/davis's library)
LAMMPS input:   lammps deck --St 8 --N 3 --h-min 0.05 --e-dry 0.9 [--radii 1,0.5,1 --law stock] --out in.wet
SI output:      simulate --preset fig17-chrome --St 3 --si   (times in s, velocities in m/s, the regime)
Bad input prints one line naming the parameter and exits with status 2.  With SI input each
assumption of the paper that fails (stokescradle.regime) is one "warning:" line on stderr.  When
the reader of stdout closes it (``... --json | head``) the command ends quietly with status 141,
as a shell reports a tool ended by SIGPIPE.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
from dataclasses import asdict, replace

from .outcome import simulate
from .params import PRESETS, Physical
from .validate import positive

#: option: help (dimensionless groups of §4; lengths on h12_0, speeds on v1_0)
_DIMLESS = {
    "St": "Stokes number m v1_0 / (6 pi mu a^2), m and a the reduced mass and radius (> 0); with "
          "--preset or SI parameters it sets the impact speed v1_0 instead",
    "h_min": "contact gap (roughness) / h12_0, in (0, 1)",
    "Pg": "glass-transition group p_gt h12_0^2 / (3 mu a v1_0), (6.7) (> 0)",
    "c_e": "elastohydrodynamic coefficient: contact at h <= c_e v^(2/5), (6.3) (> 0)",
    "e_dry": "dry restitution coefficient, in (0, 1] (default 1)",
    "hf23": "combined 2-3 film / h12_0 (> 0, default 1)",
    "d23": "2-3 air gap / h12_0 (>= 0, default 0: the 2-3 films touch)",
    "h23_0": "initial 2-3 gap / h12_0 (default d23 + hf23)",
    "Ca": "modified capillary number 3 mu a v1_0 / (sigma h12_0) (§2, §6.1): each pair's bridge pulls with 1/Ca "
          "while its films overlap (> 0, default inf: no bridge, the paper)",
}
_SI = {
    "radius": "sphere radius, m", "mass": "sphere mass, kg", "density": "sphere density, kg/m^3",
    "viscosity": "liquid viscosity, Pa s", "h12_0": "combined 1-2 film (initial 1-2 gap), m",
    "v1_0": "impact speed of sphere 1, m/s", "E": "Young's modulus, Pa", "nu": "Poisson ratio",
    "p_gt": "glass-transition pressure, Pa", "h_b": "roughness height, m",
    "sigma": "surface tension, N/m (optional: then Ca is checked, §6.1)",
    "theta": "contact angle, degrees, in [0, 90) (default 0; the bridge pulls with 2 pi a* sigma cos theta)",
}
_SI_GAPS = {"si_hf23": "combined 2-3 film, m", "si_h23_0": "initial 2-3 gap, m", "si_d23": "2-3 air gap, m"}


def _opt(k):
    return "--" + k.replace("_", "-")


def _parser():
    ap = argparse.ArgumentParser(prog="python -m stokescradle", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("simulate", help="simulate one collision",
                       description="One three-sphere collision: dimensionless (--St ...), in SI units, or "
                                   "from a preset. Bad input: one line naming the parameter, exit status 2.")
    dim = s.add_argument_group("dimensionless collision (§4)")
    for k, h in _DIMLESS.items():
        dim.add_argument(_opt(k), dest=k, type=float, metavar="X", help=h)
    si = s.add_argument_group("spheres and liquid in SI units (or overrides of a --preset)")
    for k, h in _SI.items():
        si.add_argument(_opt(k), dest=k, type=float, metavar="X", help=h)
    for k, h in _SI_GAPS.items():
        si.add_argument(_opt(k), dest=k, type=float, metavar="M", help=h)
    s.add_argument("--preset", choices=sorted(PRESETS), help="an experiment of §6.4 (SI data of Donahue et al. 2010b)")
    s.add_argument("--doublet", action="store_true", help="the 2-3 pair starts as a glued doublet (§6.4)")
    s.add_argument("--bridges", action="store_true", help="SI input: include the capillary bridges at the "
                   "set's Ca (needs --sigma; dimensionless input takes --Ca)")
    s.add_argument("--rebound", choices=("single", "largest"), default=None,
                   help="with several criteria: 'largest' contact gap applies (default: the one given)")
    num = s.add_argument_group("numerics")
    num.add_argument("--method", choices=("DOP54", "RK45", "DOP853", "Radau", "LSODA"), default="DOP54",
                     help="integrator of the coupled phases (default DOP54, compiled; the others are scipy's)")
    num.add_argument("--rtol", type=float, default=1e-10, help="relative tolerance, in [2.2e-14, 0.01] (default 1e-10)")
    num.add_argument("--atol", type=float, default=1e-12, help="absolute tolerance, in (0, 0.01] (default 1e-12)")
    num.add_argument("--t-max", dest="t_max", type=float, default=float("inf"),
                     help="stop at this dimensionless time (> 0, default inf: run to a certified end)")
    out = s.add_argument_group("output")
    out.add_argument("--json", action="store_true", help="print JSON")
    out.add_argument("--arrays", action="store_true", help="include t, h12, h23, v12, v23 in the JSON "
                     "(--model exact only: the others record no trajectory)")
    out.add_argument("--si", action="store_true", help="SI input only: also print the contact and separation "
                     "times (s), final velocities (m/s) and the regime report (St, Ca, h/a, t_h/t_s, "
                     "rebound lengths)")
    num.add_argument("--model", choices=("exact", "sequential", "soft"), default="exact",
                     help="the exact model (default), or an approximation to compare: sequential binary "
                          "collisions, or the soft-sphere DEM model")
    t = sub.add_parser("table", help="a wet-restitution table (CSV) for DEM codes",
                       description="e_wet of a pair (5.11) and the simultaneous three-sphere outcome, e12, e23 "
                                   "against St; the header states the St definition and its conversions, and "
                                   "the parameters of LIGGGHTS' and Yade's wet restitution laws fitted to (5.11).")
    t.add_argument("--h-min", dest="h_min", type=float, required=True, help="contact gap / h12_0, in (0, 1)")
    t.add_argument("--e-dry", dest="e_dry", type=float, required=True, help="dry restitution, in (0, 1]")
    t.add_argument("--hf23", type=float, default=1.0, help="2-3 film / h12_0 (> 0, default 1)")
    t.add_argument("--St-min", dest="St_min", type=float, default=0.5, help="smallest St (> 0, default 0.5)")
    t.add_argument("--St-max", dest="St_max", type=float, default=50.0, help="largest St (default 50)")
    t.add_argument("--n", type=int, default=100, help="number of St, geometrically spaced (default 100)")
    t.add_argument("--Ca", type=float, default=math.inf, help="capillary number of the bridges (§6.1, > 0; default "
                   "inf: none, the paper): e_wet and St_s then by the exact model with the bridge")
    t.add_argument("--out", required=True, help="the CSV file to write")
    lm = sub.add_parser("lammps", help="the LAMMPS plugin (pair_style wet/davis)",
                        description="Build the plugin against the installed LAMMPS wheel (needs a C++ "
                                    "compiler) and print its path, for 'plugin load' in a LAMMPS input.")
    lm_sub = lm.add_subparsers(dest="lammps_command", required=True)
    b = lm_sub.add_parser("build", help="compile the plugin (once; again after an edit or a new LAMMPS)")
    b.add_argument("--force", action="store_true", help="compile even if the library is there")
    _deck_parser(lm_sub)
    return ap


def _floats(text):
    """A comma-separated list of numbers (one number for all)."""
    try:
        xs = tuple(float(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of numbers") from None
    return xs[0] if len(xs) == 1 else xs


def _inner(text):
    """The stock law's inner gap: a number, or 'calibrated'."""
    if text == "calibrated":
        return text
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number or 'calibrated'") from None


#: option: help, of a chain in a LAMMPS deck (the keywords of simulate_chain)
_CHAIN = {
    "radii": "per sphere, relative to sphere 1 (default 1)", "masses": "per sphere (default radii^3)",
    "velocities": "per sphere, in units of V (default 1,0,0,...)",
    "films": "per pair, combined film / the 1-2 film (default 1)",
    "gaps": "per pair, initial gap / the 1-2 film (default the films: touching)",
    "h_min": "per pair, contact gap (roughness) / the 1-2 film", "e_dry": "per pair, dry restitution (default 1)",
    "Ca": "per pair, capillary number 3 mu a_12 V / (sigma h12_0) of its bridge (default inf: none; law paper)",
}


def _deck_parser(lm_sub):
    d = lm_sub.add_parser("deck", help="write the LAMMPS input of a chain (lj units, SI conversion in its header)",
                          description="A commented LAMMPS input for a head-on wet collision of N spheres; "
                                      "'lmp -in <file>' runs it and prints e of each pair.")
    d.add_argument("--St", type=float, required=True, help="Stokes number of the 1-2 pair (> 0)")
    d.add_argument("--N", type=int, default=None, help="number of spheres (>= 2; or from the lists' lengths)")
    for k, h in _CHAIN.items():
        d.add_argument(_opt(k), dest=k, type=_floats, metavar="X[,X...]", help=h, required=k == "h_min")
    d.add_argument("--law", choices=("paper", "stock"), default="paper",
                   help="paper: pair_style wet/davis (the plugin); stock: granular + lubricate")
    d.add_argument("--inner", type=_inner, default=None, help="stock law: lubricate's inner gap / the film, "
                   "or 'calibrated' to match (5.11) (default h_min)")
    d.add_argument("--steps-per-contact", dest="steps_per_contact", type=int, default=50,
                   help="time steps per dry contact, in [10, 10000] (default 50)")
    d.add_argument("--overlap", type=float, default=0.02, help="largest overlap / h_min, in (0, 0.5] (default 0.02)")
    d.add_argument("--out", required=True, help="the LAMMPS input file to write")


def _table(a) -> int:
    from .dem_table import fit_lines, fits, table, to_csv
    from .io import output_path, write_text

    output_path(a.out, "--out")                                 # before the work
    fitted = fits(a.h_min, a.e_dry, a.St_min, a.St_max, a.n, a.Ca)     # first: its checks are quick
    df = table(a.h_min, a.e_dry, a.hf23, a.St_min, a.St_max, a.n, a.Ca)
    write_text(to_csv(df, a.h_min, a.e_dry, a.hf23, fitted, a.Ca), a.out)
    print("\n".join([f"{a.out}: {len(df)} rows, St {a.St_min:g} to {a.St_max:g}"] + fit_lines(fitted, a.Ca)))
    return 0


def _lammps(a) -> int:
    from .lammps import build

    try:
        if a.lammps_command == "build":
            print(build.plugin(force=a.force))
            return 0
        return _deck(a)
    except build.Unavailable as err:        # no LAMMPS, no compiler, or a failed build: one line
        print(f"error: {err}", file=sys.stderr)
        return 2


def _deck(a) -> int:
    from .io import output_path, write_text
    from .lammps import build, deck
    from .params import Chain

    output_path(a.out, "--out")
    chain = Chain(St=a.St, N=a.N, **{k: getattr(a, k) for k in _CHAIN if getattr(a, k) is not None})
    numerics = deck.Numerics(steps_per_contact=a.steps_per_contact, overlap=a.overlap)
    deck.supported(chain, a.law, a.inner)                   # refused before anything is built
    built = dict(plugin=str(build.plugin())) if a.law == "paper" else {}
    write_text(deck.write(chain, a.law, numerics, a.inner, **built), a.out)
    print(f"{a.out}: {chain.N} spheres, law {a.law}; run it with: lmp -in {a.out}")
    return 0


def _physical(a):
    """The SI set of the options (a preset and its overrides, or SI parameters), None for
    dimensionless input; every missing or conflicting option named."""
    si = {k: getattr(a, k) for k in _SI if getattr(a, k) is not None}
    si.update({k[3:]: getattr(a, k) for k in _SI_GAPS if getattr(a, k) is not None})
    if not (a.preset or si):
        return None
    dimless = [_opt(k) for k in _DIMLESS if k not in ("St", "e_dry") and getattr(a, k) is not None]
    if dimless:
        raise ValueError(f"{', '.join(dimless)}: dimensionless options cannot be combined with --preset or SI "
                         "parameters (give the SI ones: --h-b, --p-gt, --E/--nu, --si-hf23, --si-d23, --si-h23-0)")
    missing = [] if a.preset else [_opt(k) for k in ("radius", "viscosity", "h12_0") if getattr(a, k) is None]
    if missing:
        raise ValueError(f"{', '.join(missing)}: missing: SI input needs --radius (m), --viscosity (Pa s) and "
                         "--h12-0 (m), with --mass (kg) or --density (kg/m^3) and a rebound criterion")
    if (a.St is None) == (a.v1_0 is None):
        raise ValueError("St/v1_0: give one of --St (the impact speed that makes it) or --v1-0 (m/s) with SI "
                         "input or a preset (a preset's own v1_0 is a placeholder)")
    if a.e_dry is not None:
        si["e_dry"] = a.e_dry
    if a.doublet:
        si["doublet"] = True
    phys = replace(PRESETS[a.preset], **si) if a.preset else Physical(**si)
    return phys.at_St(positive("St", a.St)) if a.St is not None else phys


def _keywords(a, phys) -> dict:
    """The collision's keywords of :func:`stokescradle.simulate`."""
    if a.bridges and phys is None:
        raise ValueError("--bridges: for SI input (with --sigma); dimensionless input takes --Ca")
    if phys is not None:
        kw = asdict(phys.collision(capillary=a.bridges))
        return dict(kw, rebound=a.rebound) if a.rebound else kw
    kw = {k: getattr(a, k) for k in _DIMLESS if getattr(a, k) is not None}
    if "St" not in kw:
        raise ValueError("St: give --St (> 0), or SI parameters / --preset")
    return dict(kw, doublet=a.doublet, rebound=a.rebound or "single")


def _simulate(a) -> int:
    """One collision through :func:`stokescradle.simulate` (its validation, for every option and
    model), printed; the regime's warnings (SI input) on stderr."""
    phys = _physical(a)
    if a.si and phys is None:
        raise ValueError("--si: SI output needs SI input (SI parameters or --preset)")
    if a.arrays and a.model != "exact":
        raise ValueError(f"--arrays: model {a.model!r} records no trajectory (--arrays is for --model exact)")
    r = simulate(**_keywords(a, phys), rtol=a.rtol, atol=a.atol, t_max=a.t_max, method=a.method, model=a.model,
                 record=a.arrays)
    regime = None if phys is None else phys.regime(warn=False)
    for text in () if regime is None else regime.failures:
        print(f"warning: {text}", file=sys.stderr)
    c = r.params
    out = dict(r.summary(), St=c.St, h_min=c.h_min, Pg=c.Pg, c_e=c.c_e, e_dry=c.e_dry,
               hf23=c.hf23, d23=c.d23, h23_0=c.h23_0, doublet=c.doublet, Ca=c.Ca)
    if a.arrays:
        out.update(t=r.t.tolist(), h12=r.h12.tolist(), h23=r.h23.tolist(), v12=r.v12.tolist(),
                   v23=r.v23.tolist())
    si = phys.si(r) if a.si else None
    if si is not None:
        out.update(si=si.summary(), regime=regime.summary())
    if a.json:
        print(json.dumps(_finite_or_null(out), indent=1, allow_nan=False))
    else:
        print("\n".join(_text(r, si, regime)))
    return 0


def _text(r, si, regime) -> list:
    """The text output: the outcome in words, the groups given, e and contacts; with ``si`` the SI
    times and speeds and the regime report."""
    c = r.params
    given = ", ".join(f"{k} = {getattr(c, k):.6g}" for k in ("St", "h_min", "Pg", "c_e", "e_dry", "Ca")
                      if getattr(c, k) is not None and not (k == "Ca" and math.isinf(c.Ca)))
    lines = [r.words(), f"{given}; e12 = {r.e12:.10g}, e23 = {r.e23:.10g}, e12_s = {r.e12_s:.10g}, "
                        f"contacts = {r.n_contacts}"]
    if si is not None:
        s = si.summary()
        for key, name in (("first_contact_s", "first contact"), ("first_separation_s", "first separation")):
            lines.append(f"{name}: " + ", ".join(f"{p} " + ("never" if math.isnan(t) else f"at {t:.6g} s")
                                                 for p, t in s[key].items()))
        lines.append("final velocities: " + ", ".join(f"{u:.6g}" for u in s["velocities_m_s"]) + " m/s; "
                     f"end at {s['t_end_s']:.6g} s (time scale h12_0/v1_0 = {s['time_scale_s']:.6g} s)")
        lines += ["regime: " + line for line in regime.lines()]
    return lines


def _finite_or_null(obj):
    """JSON has no NaN: a quantity that does not exist (e.g. e12_s, never separated) is null."""
    if isinstance(obj, float):
        return obj if obj == obj and abs(obj) != float("inf") else None
    if isinstance(obj, dict):
        return {k: _finite_or_null(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite_or_null(v) for v in obj]
    return obj


def _closed_pipe() -> int:
    """The reader of stdout went away (``... | head``): end quietly with the shell's status for
    SIGPIPE, 128 + 13, as the tools of a pipe do; stdout goes to devnull so that Python's exit
    flush finds nothing to complain about."""
    os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 141


def main(argv=None) -> int:
    a = _parser().parse_args(argv)
    try:
        code = _table(a) if a.command == "table" else _lammps(a) if a.command == "lammps" else _simulate(a)
        sys.stdout.flush()
        return code
    except BrokenPipeError:
        return _closed_pipe()
    except (ValueError, TypeError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
