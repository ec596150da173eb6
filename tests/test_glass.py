"""The glass-transition criterion acts only where there is film: contact at the first moment at
which the pair is inside its film and v/h**2 >= Pg, the instant the films touch included."""
import numpy as np
import pytest

from stokescradle import simulate


def test_the_air_gap_case_collides_where_the_films_touch():
    """On ece98a9 this collided the 2-3 pair in the air gap at h23 = 0.674 > hf23 = 0.517, with
    e12 = 0.0110742; the model's e12 is 0.0110578."""
    kw = dict(St=42.926856388, e_dry=0.49773279, hf23=0.51677811, Pg=1.64931945, d23=0.20617082)
    r = simulate(**kw)
    assert r.outcome == "FS" and r.e12 == pytest.approx(0.0110578, abs=1e-6)
    t23 = r.first("23", "contact")
    assert t23 == r.first("23", "touch")            # the criterion already holds at the touch
    i = np.nonzero(r.t == t23)[0][0]
    assert r.h23[i] == pytest.approx(kw["hf23"], rel=1e-14)
    assert r.v23[i] / r.h23[i] ** 2 >= kw["Pg"]


@pytest.mark.parametrize("Pg", [0.3, 1.0])
def test_Pg_at_most_one_means_contact_at_once(Pg):
    """v/h**2 = 1 >= Pg where the 1-2 films touch at t = 0: a dry collision at once."""
    r = simulate(St=8.0, Pg=Pg)
    assert r.events[:3] == ((0.0, "12", "touch"), (0.0, "23", "touch"), (0.0, "12", "contact"))
    assert r.reason == "certified" and r.outcome != "undetermined"


@pytest.mark.parametrize("St,Pg,hf23,d23", [(5.0, 20.0, 1.0, 0.5), (20.0, 3.0, 0.6, 0.3), (3.0, 69.4 / 3, 3.7, 0.0),
                                           (12.0, 8.0, 2.0, 1.0), (40.0, 1.5, 0.5, 0.2)])
def test_every_glass_contact_is_inside_the_film(St, Pg, hf23, d23):
    r = simulate(St=St, Pg=Pg, e_dry=0.9, hf23=hf23, d23=d23)
    assert r.reason == "certified"
    for t, p, k in r.events:
        if k == "contact":
            i = np.nonzero(r.t == t)[0][0]
            h, v, hf = (r.h12[i], r.v12[i], 1.0) if p == "12" else (r.h23[i], r.v23[i], hf23)
            assert h <= hf * (1 + 1e-14)
            assert v / h ** 2 >= Pg * (1 - 1e-9)
