"""gfprcheck: an independent checker of certified exactgrasp golden files.

It re-establishes every claim of an analysis document (schema exactgrasp.analysis/2 with the
certificates of format exactgrasp.certificates/1) by checking, with Python's standard library
only: the polygon, edges, friction cones, span vectors and hyperplanes directly
(:mod:`gfprcheck.geometry`), each piece's class, vertices, facets, boundary and volume
(:mod:`gfprcheck.pieces`), its ball and cube stage by stage (:mod:`gfprcheck.centres`), the
Stable GFPR and the rankings (:mod:`gfprcheck.ranking`) and epsilon (:mod:`gfprcheck.epsilon`).
Numbers are exact sums of rational multiples of square roots (:mod:`gfprcheck.numbers`).
Run it as ``python -m gfprcheck GOLDEN...``; :func:`gfprcheck.check.check_file` is the API.
"""
__all__ = ["check", "numbers"]
