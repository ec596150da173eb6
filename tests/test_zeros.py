"""Final speeds that are zero in exact arithmetic are reported as zero, by a certificate (the
closed-form histories' resolution, or the convergence test), and every ordinary input certifies."""
import numpy as np
import pytest

from stokescradle import pairwise as pw
from stokescradle import simulate, simulate_many


def test_the_scan_of_the_issue_certifies_everywhere():
    """d23 0-20 (81) x St {4, 8, 12, 16} x e_dry {1, 0.9} x hf23 {1, 2} at h_min 0.05: on
    ece98a9, 125 of these 1296 points ended undetermined."""
    d = np.linspace(0, 20, 81)
    S, E, H, D = (a.ravel() for a in np.meshgrid([4.0, 8.0, 12.0, 16.0], [1.0, 0.9], [1.0, 2.0], d))
    df = simulate_many(St=S, h_min=0.05, e_dry=E, hf23=H, d23=D)
    assert (df["reason"] == "certified").all() and len(df) == 1296
    assert not df["outcome"].eq("undetermined").any()


@pytest.mark.parametrize("St", [4.9, 6.0, 8.0, 12.0, 30.0])
def test_pairwise_zero_of_equal_films_and_elastic_contacts(St):
    """e_dry = 1, equal films, sequential pairwise collisions: after the 2-3 collision sphere 2
    moves at exactly sphere 1's speed (5.13), (5.20): v2' = v2_s (1 - e23*)/2 = St_s/(2 St) = v1_s.
    The 1-2 pair then drifts at a constant gap: FS with e12 = 0 exactly (figure 9 at St = 8)."""
    sts = float(pw.St_s(0.05, 1.0))
    v1s, v2s, _ = pw.sphere_velocities(St, 0.05, 1.0)
    e23_star = 1.0 - float(pw.St_s_star(0.05, 1.0, 1.0)) / float(pw.St_star(St, 0.05, 1.0))
    assert float(v2s) * (1 - e23_star) / 2 == pytest.approx(float(v1s), abs=1e-15)
    assert float(v1s) == pytest.approx(sts / (2 * St), rel=1e-14)
    r = simulate(St=St, h_min=0.05, e_dry=1.0, d23=float(pw.t_s(St, 0.05, 1.0)) / 2 + 1.0, record=False)
    assert r.outcome == "FS" and r.e12 == 0.0 and r.reason == "certified"
    assert r.zero in ("", "closed form")          # exact already, or zero within round-off
    assert r.e23 == pytest.approx(float(pw.e23(St, 0.05, 1.0)), rel=1e-12)


def test_the_zero_rule_does_not_swallow_a_real_speed():
    """With a thicker 2-3 film the identity fails: sphere 2 leaves sphere 3 more slowly, and the
    1-2 pair opens at a small but real speed, which the run reports (no zero rule used)."""
    St, hf23 = 12.0, 2.0
    v1s, v2s, _ = pw.sphere_velocities(St, 0.05, 1.0)
    e23_star = 1.0 - float(pw.St_s_star(0.05, 1.0, hf23)) / float(pw.St_star(St, 0.05, 1.0))
    drift = float(v2s) * (1 - e23_star) / 2 - float(v1s)
    r = simulate(St=St, h_min=0.05, e_dry=1.0, hf23=hf23, d23=30.0, record=False)
    assert drift > 1e-3 and r.outcome == "FS" and r.zero == ""
    assert r.e12 == pytest.approx(drift, rel=1e-12)


def test_a_zero_after_an_integrated_phase_is_decided_by_convergence():
    """The dry-cradle limit (St = 1e5, e_dry = 1, simultaneous): the 1-2 pair ends at rest just
    inside its film edge with a speed of round-off size out of the coupled phases; rerun with the
    tolerances 1000 times tighter, it shrinks: zero, NC."""
    r = simulate(St=1e5, h_min=0.05, e_dry=1.0, record=False)
    assert r.outcome == "NC" and r.reason == "certified" and r.zero == "converged" and r.e12 == 0.0
    assert r.e23 == pytest.approx(1.0, abs=1e-3)
