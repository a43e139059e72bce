"""The guided story of the teaching page (``exactgrasp html``): steps a student walks through in
order, each showing only what it introduces, with a short explanation, a "predict, then check"
question and glossary tooltips (<abbr title=...>).

Every trace of the page's figures carries a ``meta`` group (:func:`group_of`, from its name);
a step lists the groups it shows and the ids of the panel's elements it shows; the script
(html_page.js) hides the rest. Step 0 shows everything.
"""

from __future__ import annotations

import html as _html

from exactgrasp.core.analysis import Candidate

__all__ = ["GLOSSARY", "steps", "group_of", "story_html", "GROUPS"]

#: The trace groups, in the order the story introduces them ("always" is never hidden).
GROUPS = ("always", "cones", "forces", "planes", "pieces", "stable", "gfpr", "ball", "icr",
          "joint")

#: subscript characters of the page's notation (digits, i, j, r, k)
_SUBS = "\u2080-\u2089\u2c7c\u1d62\u1d63\u2096"

#: The page's technical terms: what each means (the tooltip) and how the page writes it (a
#: regular expression, valid in Python and in JavaScript, most specific terms first). Every
#: occurrence in the page's visible text carries the tooltip: the story's by ``_abbr``, the
#: rest (headings, labels, verdict, tables) by the script (html_gloss.js), from this dict.
GLOSSARY = {
    "Stable GFPR": dict(
        text="the piece of the GFPR with the largest inscribed ball (ties: the larger "
             "volume); its ball's centre c is the recommended grasp (eqs. 39-53)",
        forms=r"Stable GFPR"),
    "GFPR": dict(
        text="Graspable Finger Position Region: the union of the pieces V^s_qr, where some "
             "internal force in the closed friction cones balances the object (eq. 31)",
        forms=r"\bGFPR\b|Graspable Finger Position Region"),
    "friction cone": dict(
        text="the directions in which a finger can push without slipping: within atan(mu) "
             "of the edge's inward normal (eqs. 1-3)",
        forms=r"friction cones?"),
    "span vector": dict(
        text="h_j, an extreme internal force: finger forces on the friction cones' edges "
             "that sum to zero force (eqs. 4-8)",
        forms=r"span vectors?"),
    "internal force": dict(
        text="finger forces inside the friction cones whose sum is zero; it holds the "
             "object when its moment is zero too (eqs. 4-8)",
        forms=r"internal forces?"),
    "force closure": dict(
        text="the finger forces can resist any disturbing force and torque: the contact "
             "wrenches' positive span is everything (epsilon > 0)",
        forms=r"force[ -]closure"),
    "inscribed ball": dict(
        text="the stable ball: the largest ball of finger positions inside one piece; any "
             "joint move |l - c| <= r of the fingers keeps the grasp (eqs. 39-53)",
        forms=r"(?:inscribed|stable) (?:ball|disc)s?"),
    "ICR": dict(
        text="independent contact regions: an interval on each finger's edge in which every "
             "finger may move at once and on its own (the largest cube of finger positions)",
        forms=r"\bICRs?\b|independent contact regions?"),
    "epsilon": dict(
        text="Ferrari-Canny's epsilon: the radius of the largest ball around 0 in the convex "
             "hull of the contact wrenches; > 0 exactly when the grasp is force closure",
        forms=r"\u03b5|\bepsilon\b|Ferrari-Canny"),
    "P_j^+/-": dict(
        text="the sides of P_j: P_j+ where g_j >= 0, P_j- where g_j <= 0 (eqs. 19-21)",
        forms=rf"(?<![A-Za-z])P(?:[{_SUBS}]+|_j)[\u207a\u207b]"),
    "P_j": dict(
        text="the hyperplane g_j(l) = 0 of finger positions: there h_j alone has zero "
             "moment (eqs. 19-21)",
        forms=rf"(?<![A-Za-z])P(?:[{_SUBS}]+|_j\b)"),
    "h_j": dict(
        text="the j-th span vector: an extreme internal force, the cone edges' weights "
             "(eqs. 4-8)",
        forms=rf"(?<![A-Za-z])h(?:[{_SUBS}]+|_j\b)"),
    "g_j": dict(
        text="the moment of the internal force h_j at finger positions l (eq. 13), affine "
             "in l; in unit form the signed distance from l to P_j",
        forms=rf"(?<![A-Za-z])g(?:[{_SUBS}]+|_j\b)"),
    "piece": dict(
        text="V^1_qr = P_q+ and P_r- in the box, V^2_qr = P_q- and P_r+: there a positive "
             "mix of h_q and h_r has zero moment (eqs. 22-30); pieces overlap",
        forms=rf"(?<![A-Za-z])V(?:[\u00b9\u00b2\u02e2](?:[{_SUBS}]+|_\w+)|\^[12s]_\w+)"
              r"|\bpieces?\b"),
    "alpha weights": dict(
        text="alpha_q, alpha_r >= 0: the weights of the two span vectors in a balancing "
             "internal force, chosen so that alpha_q g_q + alpha_r g_r = 0",
        forms=rf"\u03b1(?:[{_SUBS}]+)?|\balpha\b"),
    "arc length": dict(
        text="l_i: finger i's position, the arc length along its edge from the first "
             "vertex (l_i = 0) in the direction t_i, 0 <= l_i <= L_i (eq. 9)",
        forms=rf"arc lengths?|(?<![A-Za-z|])l(?:[{_SUBS}]+|_i\b)"),
}


def _abbr(term: str, shown: str | None = None) -> str:
    """The term (``shown``: HTML, else the term) with its tooltip."""
    return (f'<abbr data-term="{_html.escape(term)}" '
            f'title="{_html.escape(GLOSSARY[term]["text"])}">'
            f'{shown or _html.escape(term)}</abbr>')


def group_of(name: str) -> str:
    """The story group of a trace, from its name (html.py's figure functions).

    Args:
        name: the trace's name as the figure's legend shows it.

    Returns:
        One of GROUPS; ``always`` for a name no rule knows.

    Example:
        >>> from exactgrasp.outputs.html_story import group_of
        >>> group_of("P1"), group_of("friction cones"), group_of("V^2_12 the Stable GFPR")
        ('planes', 'cones', 'stable')
    """
    rules = (("friction cones", "cones"), ("current", "always"), ("lines through", "always"),
             ("box", "always"), ("object", "always"), ("l\u1d62 = 0", "always"),
             ("lines of action", "forces"), ("finger forces", "forces"),
             ("P", "planes"), ("every piece", "pieces"), ("lower-dimensional", "pieces"),
             ("V", "pieces"), ("GFPR (", "gfpr"), ("recommended", "ball"),
             ("stable centre", "ball"), ("stable ball", "ball"), ("stable disc", "ball"),
             ("ICR", "icr"), ("cube in the stable", "joint"), ("square in the stable", "joint"))
    if name.endswith("the Stable GFPR"):
        return "stable"
    for prefix, group in rules:
        if name.startswith(prefix):
            return group
    return "always"


def steps(c: Candidate) -> list[dict]:
    """The story's steps for candidate ``c``: key, title, the groups and panel elements shown,
    the explanation (HTML), the question and its answer (HTML).

    Step 0 shows everything; steps 1-8 introduce the friction cones, the span vectors
    (eqs. 4-8), the moments g_j and planes P_j (eqs. 13-21), the pieces (eqs. 22-30), the
    GFPR (eq. 31), the stable ball (eqs. 39-53), the ICR and epsilon.

    Args:
        c: the candidate shown, with pieces.

    Returns:
        One dict per step: ``key``, ``title``, ``groups``, ``panel``, ``text``, ``question``
        and ``answer``.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> trapezoid = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(trapezoid, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> from exactgrasp.outputs.html_story import steps
        >>> [s["key"] for s in steps(c)]
        ['all', 'cones', 'span', 'moments', 'pieces', 'gfpr', 'ball', 'joint', 'epsilon']
    """
    st = c.stable
    piece = _piece_html(st.piece.name) if st is not None else None
    free = _free_fingers(c)
    free_text = (f"the balancing force of {piece} uses no cone edge of the finger on edge "
                 f"{', '.join(map(str, free))}: its moment is zero wherever that finger is"
                 if free else "every finger carries force in it")
    out = [
        dict(key="all", title="everything", groups=list(GROUPS),
             panel=["balance", "epsilon", "g-bars", "ball"],
             text="All of it at once. Pick a step to walk through it in order.",
             question="", answer=""),
        dict(key="cones", title="1 friction cones", groups=["always", "cones"], panel=[],
             text=f"Each finger touches its edge and pushes inside its {_abbr('friction cone')}"
                  f". Its position l<sub>i</sub> is the arc length from the vertex marked "
                  f"l<sub>i</sub> = 0, growing along the arrow.",
             question="Type a larger l for one finger: which way does its contact move?",
             answer="Along the arrow at its edge's first vertex: l<sub>i</sub> grows from "
                    "r<sub>0i</sub> along t<sub>i</sub> (eq. 9)."),
        dict(key="span", title="2 span vectors", groups=["always", "cones", "forces"],
             panel=["balance"],
             text=f"Forces on the cone edges that sum to zero are internal forces; the extreme "
                  f"ones are the {_abbr('span vector', 'span vectors')} h<sub>j</sub> "
                  f"(eqs. 4-8). A positive mix of two of them whose moments cancel holds the "
                  f"object: its finger forces are the arrows, their lines of action dotted.",
             question="At the stable centre, which fingers push?",
             answer=f"Look at the arrows: {free_text}."),
        dict(key="moments", title="3 moments g\u2c7c and P\u2c7c",
             groups=["always", "cones", "forces", "planes"], panel=["balance", "g-bars"],
             text=f"The moment of h<sub>j</sub> at l is {_abbr('g_j', 'g<sub>j</sub>(l)')} "
                  f"(eq. 13), affine in l; it is zero on the plane "
                  f"{_abbr('P_j', 'P<sub>j</sub>')} and positive on its + side, "
                  f"{_abbr('P_j^+/-', 'P<sub>j</sub><sup>+</sup>')} (eqs. 13-21). "
                  f"The bars show every g<sub>j</sub>(l).",
             question="When are all the bars on one side of 0, and what does the page say then?",
             answer="Then no mix of the h<sub>j</sub> has zero moment: not held."),
    ]
    return out + _later_steps(piece, free, free_text)



def _later_steps(piece, free, free_text) -> list[dict]:
    """Steps 4 to 8: the pieces, the GFPR, the ball, joint against independent, epsilon."""
    return [
        dict(key="pieces", title="4 pieces V\u02e2_qr",
             groups=["always", "cones", "forces", "planes", "pieces", "stable"],
             panel=["balance", "g-bars"],
             text=f"Where g<sub>q</sub> and g<sub>r</sub> have opposite signs, a mix of "
                  f"h<sub>q</sub> and h<sub>r</sub> balances: the {_abbr('piece', 'pieces')} "
                  f"V<sup>1</sup><sub>qr</sub>, V<sup>2</sup><sub>qr</sub> (eqs. 22-30). They "
                  f"overlap: a point is often in several. Show them in the legend.",
             question=(f"In {piece}, why may one finger go anywhere on its edge?"
                       if free else "Why do the pieces overlap?"),
             answer=(f"Because {free_text}." if free else
                     "Each pair q, r gives its own piece; a point where several pairs have "
                     "opposite signs is in all of them.")),
        dict(key="gfpr", title="5 the GFPR", groups=["always", "cones", "forces", "planes",
                                                     "gfpr"],
             panel=["balance", "g-bars"],
             text=f"The {_abbr('GFPR')} is the union of the pieces (eq. 31): held there, "
                  f"on its boundary with zero margin.",
             question="Snap to an ICR corner that lies on a P<sub>j</sub>: held or not?",
             answer="On the boundary: P<sub>j</sub> bounds the GFPR there, epsilon = 0."),
        dict(key="ball", title="6 the stable ball", groups=["always", "cones", "forces", "gfpr",
                                                           "stable", "ball"],
             panel=["balance", "g-bars", "ball"],
             text=f"The largest ball inside a piece, the {_abbr('inscribed ball', 'stable ball')} (eqs. 39-53): "
                  f"its centre c is the recommended grasp, its piece the Stable GFPR.",
             question="Move one finger by r from c (the axis points): still held?",
             answer="Yes: c \u00b1 r e<sub>i</sub> is on the ball, inside the piece."),
        dict(key="joint", title="7 joint or independent",
             groups=["always", "cones", "forces", "gfpr", "stable", "ball", "icr", "joint"],
             panel=["balance", "g-bars", "ball"],
             text=f"The ball allows <em>joint</em> moves, |l \u2212 c| \u2264 r; the "
                  f"{_abbr('ICR')} cube lets every finger move at once and on its own. "
                  f"Snap to an ICR corner, then to a c \u00b1 r corner.",
             question="Is every c \u00b1 r corner (each finger moved by r at once) held?",
             answer="No: those corners are r\u221an from c, outside the ball; some are not "
                    "held at all."),
        dict(key="epsilon", title="8 epsilon", groups=list(GROUPS),
             panel=["balance", "epsilon", "g-bars", "ball"],
             text=f"{_abbr('epsilon')} measures the margin: the largest disturbance the "
                  f"grasp resists, > 0 exactly when the grasp is in force closure. Exact at the "
                  f"exact points, a float reading elsewhere.",
             question="What is epsilon at a point on the boundary?",
             answer="0: the origin is on the wrench hull's boundary, or outside it."),
    ]


def _piece_html(name: str) -> str:
    """V^2_12 as V<sup>2</sup><sub>12</sub>."""
    if name.startswith("V^") and "_" in name:
        side, qr = name[2:].split("_", 1)
        return f"V<sup>{side}</sup><sub>{qr}</sub>"
    return _html.escape(name)


def _free_fingers(c: Candidate) -> list[int]:
    """The fingers the Stable GFPR's two span vectors both leave without force."""
    if c.stable is None:
        return []
    p = c.stable.piece
    used = set()
    for j in (p.q, p.r):
        ray = c.rays[j - 1]
        used |= {c.columns[k].edge for k, x in enumerate(ray) if x != 0}
    return [e.label for e in c.edges if e.label not in used]


def story_html(c: Candidate, intro: str) -> str:
    """The step buttons and one text box per step (only the chosen one shown); step 0's text
    is ``intro`` (HTML) and the invitation to walk through the steps.

    Args:
        c: the candidate shown, with pieces.
        intro: HTML put in front of step 0's text (not escaped).

    Returns:
        The HTML: a ``<nav>`` of one button per step, then one text box per step, all but
        step 0's hidden.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> trapezoid = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(trapezoid, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> from exactgrasp.outputs.html_story import story_html
        >>> page = story_html(c, "The paper's trapezoid.")
        >>> page.count("<button"), page.count(" hidden>"), page.splitlines()[1]
        (9, 8, '<button type="button" data-step="all" aria-pressed="true">everything</button>')
    """
    all_steps = steps(c)
    all_steps[0]["text"] = intro + " " + all_steps[0]["text"]
    parts = ['<nav id="story" aria-label="the guided story">']
    for k, s in enumerate(all_steps):
        pressed = "true" if k == 0 else "false"
        parts.append(f'<button type="button" data-step="{s["key"]}" aria-pressed="{pressed}">'
                     f'{_html.escape(s["title"])}</button>')
    parts.append("</nav>")
    for k, s in enumerate(all_steps):
        q = ("" if not s["question"] else
             f'<details class="predict"><summary>Predict, then check: {s["question"]}'
             f'</summary>{s["answer"]}</details>')
        parts.append(f'<div class="step" data-step-text="{s["key"]}"'
                     f'{"" if k == 0 else " hidden"}><p>{s["text"]}</p>{q}</div>')
    return "\n".join(parts)
