"""Where a set of spheres and liquid (:class:`stokescradle.params.Physical`) stands against the
paper's assumptions: the dimensionless groups of §2 and §6, and a :class:`RegimeWarning` for each
assumption that fails.

Every group is taken at the impact (v_r = v1_0, sphere 1's speed when the films touch); ``a`` is
the reduced radius of a pair (§4), ``h`` the gap between the solid surfaces.

* St = m v1_0 / (6 pi mu a**2) (§4).
* Ca = 3 mu a v_r / (sigma h) (§2, §6.1), viscous over capillary force, at h = h12_0 and v_r =
  v1_0, when the films first touch (later h is smaller, but so is v_r, most near St_c and St_s).  It fails below CA_MIN = 10: the capillary force
  is then more than a tenth of the viscous one, which the model leaves out (§6.1's water example,
  Ca about 4, is "perhaps not dominant").  Near St_s the rebound is slow and Ca smaller still
  (§6.1); that is not checked.  Without a surface tension (``sigma`` None) there is no check.
* h/a for each film, h12_0 and hf23 if given (§2: films thin against the spheres, the lubrication limit
  of (2.2)); it fails above THIN_MAX = 0.1.
* t_h / t_s (§6.4): the Hertzian contact time t_h = (rho_s**2 theta**2 / v_r)**(1/5) a
  (theta = 2 (1 - nu**2) / (pi E), rho_s the solid density) against the soft-sphere time
  t_s = h12_0 / v_r.  §6.4 prints t_s = O(v_r / h_0), which is not a time; h_0 / v_r is, and gives
  its 1e-3 s for the Donahue et al. experiments.  The contact is instantaneous in the model (§3);
  this fails above TH_TS_MAX = 0.1 (§6.4 accepts glass, "only one order of magnitude").  Needs E
  and nu.
* The rebound lengths h_b (roughness, 6.2), h_e (elastohydrodynamic, 6.3) and h_g (glass
  transition, 6.4) at v_r, those that are given; the largest applies (§6.3), and the report says
  by what factor it exceeds the next.
* p_d (6.1): the largest suction on the rebound, 3 mu a v_r / h**2 at h = the largest rebound
  length with v_r = e_dry v1_0 (§6.2, h << h12_0).  Above the ambient pressure (P_AMBIENT, one
  atmosphere) the absolute pressure in the gap would fall below the liquid's vapour pressure, and
  cavitation may occur (§6.2; its example, water at 1 m/s, gives about 3 atm).  The model keeps the
  full viscous resistance on the rebound, which §6.2 argues for (Donahue et al. 2010a; Marston et
  al. 2011), but it is an assumption that may fail there: warned about.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

CA_MIN = 10.0
THIN_MAX = 0.1
TH_TS_MAX = 0.1
P_AMBIENT = 101325.0


class RegimeWarning(UserWarning):
    """An assumption of the paper that a :class:`stokescradle.params.Physical` set breaks."""


@dataclass(frozen=True)
class Regime:
    """The groups of the module docstring (SI lengths in m, times in s, pressure in Pa; None where
    an input is missing) and ``failures``: one message per assumption that fails."""

    St: float
    Ca: float | None
    h_over_a: dict
    t_h: float | None
    t_s: float
    rebound: dict
    p_d: float
    failures: tuple

    @property
    def t_h_over_t_s(self) -> float | None:
        return None if self.t_h is None else self.t_h / self.t_s

    @property
    def largest(self) -> tuple:
        """(name, factor): the rebound length that applies and its ratio to the next (inf if alone)."""
        ranked = sorted(self.rebound.items(), key=lambda kv: -kv[1])
        return ranked[0][0], (ranked[0][1] / ranked[1][1] if len(ranked) > 1 else math.inf)

    def warn(self, stacklevel=2):
        for text in self.failures:
            warnings.warn(text, RegimeWarning, stacklevel=stacklevel + 1)

    def summary(self) -> dict:
        """The groups as a dict (JSON): those of the fields, t_h/t_s and the largest rebound length."""
        name, factor = self.largest
        return dict(St=self.St, Ca=self.Ca, h_over_a=dict(self.h_over_a), t_h=self.t_h, t_s=self.t_s,
                    t_h_over_t_s=self.t_h_over_t_s, rebound=dict(self.rebound), largest=name,
                    largest_over_next=factor, p_d=self.p_d, failures=list(self.failures))

    def lines(self) -> list:
        """The report as text, one group a line."""
        name, factor = self.largest
        lengths = ", ".join(f"{k} = {v * 1e6:.4g} µm" for k, v in self.rebound.items())
        ratio = "" if math.isinf(factor) else f", {factor:.3g} times the next"
        return [f"St = {self.St:.6g}",
                "Ca = " + ("not checked (no sigma)" if self.Ca is None else f"{self.Ca:.4g}"),
                ", ".join(f"{k}/a = {v:.4g}" for k, v in self.h_over_a.items()),
                "t_h/t_s = " + ("not checked (no E, nu)" if self.t_h is None else
                                f"{self.t_h_over_t_s:.3g} (t_h = {self.t_h:.3g} s, t_s = {self.t_s:.3g} s)"),
                f"rebound lengths at v_r = v1_0: {lengths}; {name} applies{ratio}",
                f"p_d = {self.p_d:.3g} Pa (largest suction on the rebound, 6.1)"]


def report(ph) -> Regime:
    """The :class:`Regime` of a validated Physical ``ph`` (warns nothing: :meth:`Regime.warn` does)."""
    v, a = ph.v1_0, ph.a
    Ca = ph.Ca
    films = {"h12_0": ph.h12_0} if ph.hf23 is None else {"h12_0": ph.h12_0, "hf23": ph.hf23}
    h_over_a = {k: h / a for k, h in films.items()}
    t_h = None
    if ph.E is not None:
        theta = 2.0 * (1.0 - ph.nu ** 2) / (math.pi * ph.E)
        t_h = (ph.rho_s ** 2 * theta ** 2 / v) ** 0.2 * a
    t_s = ph.h12_0 / v
    rebound = {k: x for k, x in (("h_b", ph.h_b), ("h_e", None if ph.E is None else ph.h_e(v)),
                                 ("h_g", None if ph.p_gt is None else ph.h_g(v))) if x is not None}
    p_d = 3.0 * ph.viscosity * a * ph.e_dry * v / max(rebound.values()) ** 2
    failures = []
    if Ca is not None and Ca < CA_MIN:
        failures.append(f"Ca = {Ca:.3g} < {CA_MIN:g}: capillary forces are not negligible against the viscous "
                        "ones, which the paper's model assumes (§6.1; the bridges: Physical.collision(capillary=True), "
                        "--bridges)")
    for k, x in h_over_a.items():
        if x > THIN_MAX:
            failures.append(f"{k}/a = {x:.3g} > {THIN_MAX:g}: the film is not thin against the reduced radius "
                            "a, as the lubrication force (2.2) assumes (§2)")
    if t_h is not None and t_h / t_s > TH_TS_MAX:
        failures.append(f"t_h/t_s = {t_h / t_s:.3g} > {TH_TS_MAX:g}: the solid contact is not short against the "
                        "film's squeeze time, as the instantaneous rebound assumes (§3, §6.4)")
    if p_d > P_AMBIENT:
        failures.append(f"p_d = {p_d:.3g} Pa > {P_AMBIENT:g} Pa (1 atm): the rebound's suction may cavitate the "
                        "film, whose full viscous resistance the model keeps (§6.2)")
    return Regime(St=ph.St, Ca=Ca, h_over_a=h_over_a, t_h=t_h, t_s=t_s, rebound=rebound, p_d=p_d,
                  failures=tuple(failures))
