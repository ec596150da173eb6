"""Names as a reader of the paper writes them, for figures and documents alike (no package imports,
so that the documentation's blocks use them without loading the plots)."""
import re

SYMBOL = {"h_min": r"$\hat h_{min}$", "d23": r"$\hat d_{23}^{\,0}$"}


def figure_name(name):
    """A scene id as a reader of the paper writes it: "fig08" -> "figure 8", "d23" -> its symbol."""
    name = re.sub(r"\bfig(\d+)", lambda m: f"figure {int(m[1])}", name)
    return re.sub(r"\bd23\b", lambda m: SYMBOL["d23"], name)
