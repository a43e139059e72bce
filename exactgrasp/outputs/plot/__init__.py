"""Figures of the method, drawn from the exact pipeline (the paper's Figs. 7-10, for any polygon).

Every coordinate drawn comes from the exact results of analysis.py -- piece vertices, facets,
hyperplane sections of the box, ball centres and radii, contact points -- converted to float only
to be drawn. Nothing here decides anything: which vertices lie on a facet, where a hyperplane
cuts the box and which pieces are the largest are exact; floats only sort a face's vertices by
angle for drawing.

Figures of one candidate (edges i_1, ..., i_n; coordinates l = (l_i1, ..., l_in), arc length):

- ``object``: the polygon with its edge labels and directions t_i (l_i = 0 at r_0i), the friction
  cones at the recommended contact points and, on each finger's edge, the independent contact
  region: the interval [c_i - w, c_i + w] of the largest piece cube (icr.py), within which that
  finger may land whatever the others do, and inside it the smaller interval that the stable ball
  alone guarantees, [l_i - r/sqrt(n), l_i + r/sqrt(n)] (the ball allows joint moves |Δl| <= r,
  not ±r per finger) (the paper's Fig. 7);
- 2 fingers, ``region``: the rectangle [0, L_1] x [0, L_2] with the boundary lines P_j, the pieces,
  the GFPR (their union, one flat colour), the largest inscribed disc and the largest square;
- 3 fingers, ``hyperplanes``: the box and the planes P_j clipped to it (Fig. 8); ``pieces``: every
  full-dimensional piece and their union (Fig. 9); ``balls``: the inscribed balls of the three
  pieces with the largest radii inside their pieces (Fig. 10); ``cube``: the largest cube of
  finger positions inside its piece, beside the stable ball with the cube it contains.

matplotlib is imported only inside the functions, and only its object-oriented API with the Agg
canvas is used (no pyplot, no global backend switch). Output is deterministic: fixed size and
dpi, no dates in the files.

One module per figure kind, over the helpers they share:

- ``text``: exact values with their decimals, the paper's names as mathtext;
- ``style``: sizes, colours, fonts (``RC``), the canvas;
- ``geometry``: float coordinates of exact results (also the html page's); ``solids``: 3-D
  drawing of the box, pieces, balls and cubes;
- ``object_view`` (object), ``region_view`` (2 fingers: region), ``box_views`` (3 fingers:
  hyperplanes, pieces, balls), ``cube_view`` (cube); ``writing``: all of them and their files.
"""

from exactgrasp.outputs.plot.box_views import balls_figure, hyperplanes_figure, pieces_figure
from exactgrasp.outputs.plot.cube_view import cube_figure
from exactgrasp.outputs.plot.object_view import object_figure
from exactgrasp.outputs.plot.region_view import region_figure
from exactgrasp.outputs.plot.style import (BALL_COLOUR, CUBE_COLOUR, DPI, FIGURE_SIZES, FORMATS,
                                           GFPR_COLOUR, figure_size)
from exactgrasp.outputs.plot.writing import figures, file_stem, write_figures

__all__ = ["figures", "write_figures", "object_figure", "region_figure", "hyperplanes_figure",
           "pieces_figure", "balls_figure", "cube_figure", "file_stem", "figure_size",
           "GFPR_COLOUR", "BALL_COLOUR", "CUBE_COLOUR", "DPI",
           "FORMATS", "FIGURE_SIZES"]
