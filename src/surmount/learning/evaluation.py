"""Score a learned domain against the true one: syntactic precision and recall, plan validity.

The syntactic metrics follow AMLGym's definitions (``amlgym.metrics.syntactic_precision`` /
``syntactic_recall``) so our numbers sit next to the ones it reports for its learners: operators
are matched by name, parameters by position; per operator, TP/FP/FN are counted over positive and
negative preconditions and add and delete effects; a category with nothing on either side scores 1,
and an empty prediction has precision 1 (scikit-learn's ``zero_division=1``). The domain's score is
the mean over the *reference* operators (an operator never learned counts as empty).
"""

from __future__ import annotations

from dataclasses import dataclass

from surmount.planning.base import validate_plan
from surmount.symbolic.atoms import LiftedAtom, Variable
from surmount.symbolic.structs import Domain, LiftedOperator, Task

CATEGORIES = ("precs_pos", "precs_neg", "eff_pos", "eff_neg")


def _positional(op: LiftedOperator) -> dict[str, set[str]]:
    index = {p: f"?p{i}" for i, p in enumerate(op.parameters)}

    def text(a: LiftedAtom) -> str:
        terms = (index[t] if isinstance(t, Variable) else t.name for t in a.terms)
        return "(" + " ".join([a.predicate.name, *terms]) + ")"

    return {
        "precs_pos": {text(a) for a in op.precondition.positive},
        "precs_neg": {text(a) for a in op.precondition.negative},
        "eff_pos": {text(a) for a in op.add_effects},
        "eff_neg": {text(a) for a in op.delete_effects},
    }


@dataclass(frozen=True)
class SyntacticScores:
    """Mean precision and recall over the reference operators, per category and overall."""

    precision: dict[str, float]
    recall: dict[str, float]
    per_operator: dict[str, dict[str, float]]


def _norm(name: str) -> str:
    return name.replace("_", "-")


def syntactic_scores(learned: Domain, reference: Domain) -> SyntacticScores:
    """AMLGym's syntactic precision and recall of ``learned`` against ``reference``."""
    mine = {_norm(op.name): op for op in learned.operators}
    prec: dict[str, list[float]] = {k: [] for k in (*CATEGORIES, "mean")}
    rec: dict[str, list[float]] = {k: [] for k in (*CATEGORIES, "mean")}
    per_op = {}
    for ref in reference.operators:
        gt = _positional(ref)
        op = mine.get(_norm(ref.name))
        pred = _positional(op) if op is not None else {k: set() for k in CATEGORIES}
        tp = fp = fn = 0
        for k in CATEGORIES:
            t, p = len(gt[k] & pred[k]), len(pred[k] - gt[k])
            n = len(gt[k] - pred[k])
            prec[k].append(t / (t + p) if t + p else 1.0)
            rec[k].append(t / (t + n) if t + n else 1.0)
            tp, fp, fn = tp + t, fp + p, fn + n
        prec["mean"].append(tp / (tp + fp) if tp + fp else 1.0)
        rec["mean"].append(tp / (tp + fn) if tp + fn else 1.0)
        per_op[ref.name] = {"precision": prec["mean"][-1], "recall": rec["mean"][-1]}
    return SyntacticScores(
        {k: round(sum(v) / len(v), 4) if v else 1.0 for k, v in prec.items()},
        {k: round(sum(v) / len(v), 4) if v else 1.0 for k, v in rec.items()},
        per_op,
    )


def validate_in_true_domain(plan, true_task: Task) -> tuple[bool, str]:
    """Simulate a plan made in a learned domain step by step in the true domain (our own validator)."""
    steps = []
    for op in plan:
        try:
            steps.append(true_task.ground_operator(op.name, *(o.name for o in op.objects)))
        except Exception as e:  # an operator or object the true domain lacks is an invalid plan
            return False, f"{op}: {e}"
    return validate_plan(true_task, steps)
