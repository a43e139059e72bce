"""exactgrasp: exact reference implementation of "An Analytical Grasp Planning on Given Object
with Multifingered Hand" -- graspable edge candidates, the Graspable Finger Position Region
(GFPR) and the Stable GFPR of a 2D polygon held by n frictional point fingers, in exact
arithmetic (rationals and square roots).

Typical use (the paper's object, section 5)::

    >>> from exactgrasp import make_polygon, friction_coefficients, analyze
    >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
    >>> result = analyze(poly, friction_coefficients("1/2", 4), fingers=3)
    >>> result.best.labels                  # the best candidate: edges 2-3-4
    (2, 3, 4)
    >>> c124 = next(c for c in result.candidates if c.labels == (1, 2, 4))
    >>> print(c124.stable.radius)           # the paper's V^2_12 of 1-2-4, exact
    5*sqrt(2)/4
"""

from exactgrasp.core.analysis import Analysis, Candidate, analyze, analyze_candidate
from exactgrasp.errors import DegenerateError, GraspError, InputError, LimitError
from exactgrasp.core.friction import cone_edges, friction_coefficients
from exactgrasp.outputs.inputs import load_problem, parse_problem
from exactgrasp.core.limits import Limits
from exactgrasp.core.numbers import Radical, exact, sqrt
from exactgrasp.core.polygon import Polygon, make_polygon
from exactgrasp.core.regions import in_gfpr
from exactgrasp.outputs.schema import load_analysis

__all__ = ["Analysis", "Candidate", "analyze", "analyze_candidate", "GraspError", "InputError",
           "DegenerateError", "LimitError", "cone_edges", "friction_coefficients",
           "load_problem", "parse_problem", "Radical", "exact", "sqrt", "Polygon",
           "make_polygon", "in_gfpr", "load_analysis", "Limits"]

__version__ = "0.1.0"
