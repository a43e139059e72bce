"""Machine-checked statements of the paper's propositions and claims.

Run ``python -m proofs`` from the repository root (``make proofs``) for the status table;
``python -m proofs KEY ...`` runs only some claims, ``--quick`` uses smaller bounds.
Modules: :mod:`proofs.prop12` (Props. 1-2, eq. 31), :mod:`proofs.prop3` (Prop. 3 and the
non-parallel assumption), :mod:`proofs.balls_claim` (the biggest-ball claim and section 4.3),
:mod:`proofs.force_closure` (force closure versus the GFPR), :mod:`proofs.icr_claim` (the
largest cube of finger positions lies in one piece), :mod:`proofs.epsilon_claim` (the stable
centre against the Ferrari–Canny epsilon). See proofs/README.md.
"""

MODULES = {
    "prop1": "prop12", "prop2": "prop12", "eq31": "prop12",
    "prop3": "prop3", "parallel": "prop3",
    "ball": "balls_claim", "n+1": "balls_claim",
    "fc": "force_closure",
    "cube": "icr_claim",
    "epsilon": "epsilon_claim",
}

#: Extended checks, run only when named: ``python -m proofs triangles`` (about 2 minutes).
EXTRA = {"triangles": "balls_claim"}

__all__ = ["MODULES", "EXTRA"]
