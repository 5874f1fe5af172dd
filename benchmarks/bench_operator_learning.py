"""The operator learner against ground truth outside robotics (AMLGym's IPC traces), and Q14's planner choice.

Part 1 (issue 10, "What it must show"): for every AMLGym 1.0.13 domain that ships learning
trajectories, the traces are turned into our JSON-lines format and learned with
``surmount.learning.strips_learner`` (the learner behind ``surmount learn-operators``), once with
positive preconditions only and once with SAM's negative preconditions. We report AMLGym's
syntactic precision / recall per component (positive and negative preconditions, add and delete
effects) with one scorer, ``surmount.learning.evaluation.syntactic_scores`` (cross-checked against
``amlgym.metrics`` on the same files), for ours and for the domain files AMLGym's own learners (SAM,
OffLAM) learn from the same traces; then we plan with the learned domain (Fast Downward lama-first)
on AMLGym's solving problems and validate each plan by simulation in the true domain (ours), and
report AMLGym's own ``problem_solving`` for its SAM model on the same problems.

Part 2 (Q14): numeric grid planning, a small numeric A* against pyperplan and Fast Downward on the
STRIPS compilation, on a Pick&Place-shaped grid task at 20 and 200 cells.

Usage: python benchmarks/bench_operator_learning.py [--problems 5] [--timeout-s 20] [--domains a,b]
Writes benchmarks/results/operator_learning.json and docs/results/operator-learning.md.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import re
import statistics
import sys
import tempfile
import time
import warnings
from pathlib import Path

from surmount.learning.evaluation import syntactic_scores, validate_in_true_domain
from surmount.learning.strips_learner import learn_strips_operators
from surmount.learning.traces import read_observations
from surmount.planning import make_planner
from surmount.symbolic import domain_to_pddl, parse_domain, parse_problem, read_domain

ROOT = Path(__file__).resolve().parents[1]


def cpu_s() -> float:
    """CPU seconds of this process and of the planner subprocesses it waited for."""
    import resource

    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def amlgym_dir() -> Path:
    try:
        import amlgym
    except ImportError:
        sys.exit(
            "amlgym is not installed: pip install amlgym==1.0.13 (see docs/results/operator-learning.md)"
        )
    return Path(amlgym.__file__).parent / "benchmarks"


# ------------------------------------------------------------------------------------- AMLGym I/O


def parse_trajectory(text: str) -> tuple[list[list[str]], list[list[str]]]:
    """AMLGym's ``(:trajectory (:state ..) (:action (a x y)) (:state ..) ..)`` -> states, actions."""
    states, actions = [], []
    for m in re.finditer(r"\(:(state|action)\s*((?:\([^()]*\)\s*)*)\)", text):
        lits = [lit.lower() for lit in re.findall(r"\([^()]*\)", m.group(2))]
        if m.group(1) == "state":
            states.append(lits)
        else:
            actions.append(lits[0].strip("()").split())
    if len(states) != len(actions) + 1:
        raise ValueError(f"trajectory with {len(states)} states and {len(actions)} actions")
    return states, actions


def trajectories_to_jsonl(traj_paths: list[Path], out: Path) -> int:
    n = 0
    with out.open("w") as f:
        for path in traj_paths:
            states, actions = parse_trajectory(path.read_text())
            for k, (name, *args) in enumerate(actions):
                rec = {
                    "state_before": states[k],
                    "action": name,
                    "arguments": args,
                    "state_after": states[k + 1],
                }
                f.write(json.dumps(rec) + "\n")
                n += 1
    return n


def read_problem(domain, path: Path):
    text = path.read_text()
    # A few AMLGym problems spell the domain name with '_' where the domain has '-' (visitall).
    text = re.sub(r"\(:domain\s+[^)\s]+\)", f"(:domain {domain.name})", text, count=1, flags=re.I)
    return parse_problem(text, domain, source=str(path))


def by_index(paths) -> list[Path]:
    return sorted(paths, key=lambda p: int(p.name.split("_")[0]))


# ----------------------------------------------------------------------------------- part 1


def evaluate_domain(d: str, bench: Path, args, tmp: Path) -> dict:
    ref_path = bench / "domains" / f"{d}.pddl"
    ref = read_domain(ref_path)
    trajs = by_index((bench / "trajectories" / "learning" / d).iterdir())
    jsonl = tmp / f"{d}.jsonl"
    n = trajectories_to_jsonl(trajs, jsonl)
    row: dict = {"domain": d, "operators": len(ref.operators), "trajectories": len(trajs), "transitions": n}
    row["ref_negative_preconditions"] = sum(len(op.precondition.negative) for op in ref.operators)
    t = time.perf_counter()
    obs = read_observations(jsonl, domain=ref)
    ours = ref.replace_operators(learn_strips_operators(obs, ref))
    row["ours_learn_s"] = round(time.perf_counter() - t, 3)
    ours_neg = ref.replace_operators(learn_strips_operators(obs, ref, negative_preconditions=True))
    row["ours_operators_learned"] = len(ours.operators)
    for key, dom in (("ours", ours), ("ours_neg", ours_neg)):
        s = syntactic_scores(dom, ref)
        row[key] = {"precision": s.precision, "recall": s.recall}
        (tmp / f"{d}_{key}.pddl").write_text(domain_to_pddl(dom))
    row["amlgym_metric_on_ours"] = amlgym_syntactic(tmp / f"{d}_ours.pddl", ref_path)
    problems = by_index((bench / "problems" / "solving" / d).iterdir())[: args.problems]
    t = time.perf_counter()
    row["ours_plans"] = plan_and_validate(ours, ref, problems, args.timeout_s)
    row["ours_plans"]["time_s"] = round(time.perf_counter() - t, 2)
    row["ours_neg_plans"] = plan_and_validate(ours_neg, ref, problems, args.timeout_s)
    row["ours_never_observed"] = sorted(
        {op.name for op in ref.operators} - {op.name for op in ours.operators}
    )
    for learner in args.learners:
        row[learner] = amlgym_learner(learner, ref_path, trajs, problems, args, tmp, d)
    return row


def plan_and_validate(learned, ref, problems: list[Path], timeout_s: float) -> dict:
    planner = make_planner("fast-downward", cached=False, timeout_s=timeout_s)
    out = {"problems": len(problems), "solved": 0, "valid": 0, "statuses": {}}
    for p in problems:
        true_task = read_problem(ref, p)
        r = planner.solve(true_task.with_domain(learned))
        out["statuses"][r.status.value] = out["statuses"].get(r.status.value, 0) + 1
        if r.solved:
            out["solved"] += 1
            out["valid"] += int(validate_in_true_domain(r.plan, true_task)[0])
    return out


@contextlib.contextmanager
def quiet(cwd: Path):
    old = os.getcwd()
    os.chdir(cwd)  # AMLGym's adapters write ./tmp
    try:
        with (
            warnings.catch_warnings(),
            contextlib.redirect_stdout(io.StringIO()),
            contextlib.redirect_stderr(io.StringIO()),
        ):
            warnings.simplefilter("ignore")
            yield
    finally:
        os.chdir(old)


def amlgym_syntactic(learned: Path, ref: Path) -> dict:
    from amlgym.metrics import syntactic_precision, syntactic_recall

    with quiet(learned.parent):
        p, r = syntactic_precision(str(learned), str(ref)), syntactic_recall(str(learned), str(ref))
    return {"precision": float(p["mean"]), "recall": float(r["mean"])}


# SAM writes "parameters distinct" constraints, (not (= ?x ?y)); they are not predicate atoms, the
# reference domains have none and our reader is equality-free, so they are left out of the score.
EQUALITY = re.compile(r"\(\s*not\s*\(\s*=[^()]*\)\s*\)|\(\s*=[^()]*\)")
COMPONENTS = ("precs_pos", "precs_neg", "eff_pos", "eff_neg")
LEARNERS = (("ours_neg", "ours+neg"), ("SAM", "SAM"), ("ours", "ours"), ("OffLAM", "OffLAM"))


def score_learned_pddl(text: str, ref_path: Path) -> dict:
    """A learned domain file scored per component by the scorer we use for ours (``syntactic_scores``)."""
    try:
        learned = parse_domain(EQUALITY.sub("", text), source="learned")
    except Exception as e:  # a file our reader rejects is reported, not guessed at
        return {"score_error": f"{type(e).__name__}: {e}"[:200]}
    s = syntactic_scores(learned, read_domain(ref_path))
    return {
        "precision": s.precision,
        "recall": s.recall,
        "equality_literals_dropped": len(EQUALITY.findall(text)),
    }


def amlgym_learner(
    name: str, ref: Path, trajs: list[Path], problems: list[Path], args, tmp: Path, d: str
) -> dict:
    from amlgym.algorithms import get_algorithm

    out: dict = {}
    t = time.perf_counter()
    try:
        with quiet(tmp):
            model = get_algorithm(name).learn(str(ref), [str(p) for p in trajs])
    except Exception as e:  # an AMLGym learner that fails on a domain is a result, not a crash
        return {"error": f"{type(e).__name__}: {e}"[:200]}
    out["learn_s"] = round(time.perf_counter() - t, 3)
    path = tmp / f"{d}_{name}.pddl"
    path.write_text(model)
    out.update(score_learned_pddl(model, ref))
    out["amlgym_metric"] = amlgym_syntactic(path, ref)
    if name in args.solve_with:
        from amlgym.metrics import problem_solving

        t = time.perf_counter()
        with quiet(tmp):
            s = problem_solving(
                str(path),
                str(ref),
                [str(p) for p in problems],
                timeout=int(args.timeout_s),
                show_progress=False,
            )
        out["solving"] = {k: float(v) for k, v in s.items()}
        out["solving_s"] = round(time.perf_counter() - t, 2)
    return out


# ----------------------------------------------------------------------------------- part 2


def pickplace_grid_task(max_cells: int, gripper_cells: int, can_cells: int):
    """Reach the can, grasp it, carry it to within one cell of the drop area (grid units, §3.5)."""
    from surmount.learning.grid import (
        DECREASE,
        GridDomain,
        GridOperator,
        GridState,
        GridTask,
        NumericCondition,
        NumericEffect,
    )
    from surmount.symbolic.atoms import OBJECT, Conjunction, Object, Predicate, Type, Variable

    obj, loc, grip = Type("obj", OBJECT), Type("location", OBJECT), Type("gripper", OBJECT)
    can, pick, drop, g = Object("can", obj), Object("pick", loc), Object("drop", loc), Object("gripper", grip)
    at_g, at, grasped = (
        Predicate("at_gripper", (grip, loc)),
        Predicate("at", (obj, loc)),
        Predicate("grasped", (obj,)),
    )
    vg, vl, vo = Variable("?g", grip), Variable("?l", loc), Variable("?o", obj)
    ops = (
        GridOperator(
            "reach",
            (vg, vl),
            numeric_effects=frozenset({NumericEffect(at_g.lifted(vg, vl), DECREASE)}),
            cost=10,
        ),
        GridOperator(
            "grasp",
            (vg, vo),
            Conjunction(frozenset(), frozenset({grasped.lifted(vo)})),
            frozenset({NumericCondition.eq(at_g.lifted(vg, pick), 0)}),
            frozenset({grasped.lifted(vo)}),
            cost=20,
        ),
        GridOperator(
            "carry",
            (vg, vo),
            Conjunction(frozenset({grasped.lifted(vo)})),
            numeric_effects=frozenset({NumericEffect(at.lifted(vo, drop), DECREASE)}),
            cost=10,
        ),
    )
    domain = GridDomain("pickplace", (obj, loc, grip), (grasped,), (at_g, at), (pick, drop), ops)
    init = GridState.of(
        (), {grasped(can)}, {at_g(g, pick): gripper_cells, at_g(g, drop): max_cells, at(can, drop): can_cells}
    )
    goal = Conjunction(frozenset({grasped(can)}))
    return GridTask(
        domain, (can, g), init, goal, frozenset({NumericCondition.eq(at(can, drop), 1)}), max_cells
    )


def grid_planning(reps: int) -> list[dict]:
    from surmount.learning.grid_compile import compile_task
    from surmount.learning.grid_search import grid_astar, validate_grid_plan
    from surmount.planning import validate_plan

    rows = []
    for max_cells, gc, cc in ((20, 8, 12), (200, 40, 60)):
        task = pickplace_grid_task(max_cells, gc, cc)
        row: dict = {"max_cells": max_cells, "start": {"at_gripper(pick)": gc, "at(can,drop)": cc}}
        times = []
        for _ in range(reps):
            t = time.perf_counter()
            r = grid_astar(task)
            times.append(time.perf_counter() - t)
        row["numeric_astar"] = {
            "ms": round(1000 * statistics.median(times), 2),
            "cost": r.cost,
            "length": len(r.plan),
            "valid": validate_grid_plan(task, r.plan)[0],
        }
        t = time.perf_counter()
        compiled = compile_task(task)
        row["compile_ms"] = round(1000 * (time.perf_counter() - t), 2)
        for label, name, kw in (
            ("pyperplan_gbf_hff", "pyperplan", {}),
            ("fd_lama_first", "fast-downward", {}),
            ("fd_astar_lmcut", "fast-downward", {"config": "astar-lmcut"}),
        ):
            times = []
            for _ in range(reps):
                planner = make_planner(name, cached=False, timeout_s=120, **kw)
                t = time.perf_counter()
                res = planner.solve(compiled.task)
                times.append(time.perf_counter() - t)
            plan = compiled.decode_plan(res.plan)
            row[label] = {
                "ms": round(1000 * statistics.median(times), 1),
                "status": res.status.value,
                "cost": res.cost,
                "length": len(res.plan),
                "valid_numeric": validate_grid_plan(task, plan)[0],
                "valid_compiled": validate_plan(compiled.task, res.plan)[0],
            }
        rows.append(row)
    return rows


# ----------------------------------------------------------------------------------- report


def markdown(res: dict) -> str:
    lines = [
        "# Operator learning against ground truth (AMLGym 1.0.13 IPC traces)",
        "",
        f"Command: `{res['meta']['command'].strip()}` ({res['meta']['date']}; {res['meta']['cpu_s']:.0f} s of CPU,"
        f" {res['meta']['total_s']:.0f} s wall on a shared 2-core machine).",
        "Traces: AMLGym's `trajectories/learning` (10 per domain); metrics: AMLGym's syntactic precision / recall",
        "(mean over the true operators of TP/(TP+FP) and TP/(TP+FN), per component and over all four together),",
        "computed by one scorer (`surmount.learning.evaluation.syntactic_scores`) for every learner.",
        "*ours* = `surmount.learning.strips_learner` (positive preconditions; *+neg* adds SAM's negative",
        "preconditions); SAM and OffLAM = AMLGym's own adapters on the same traces, their learned PDDL files",
        "scored by the same scorer (AMLGym's own metric on each file is in the JSON).",
        f"Plans: Fast Downward lama-first with the learned domain on the first {res['meta']['problems']} AMLGym",
        "`solving` problems, each plan validated by simulation in the true domain (ours);",
        "SAM solved = AMLGym's `problem_solving` ratio for its SAM model on the same problems.",
        "",
        *component_table(res),
        "",
        "## Per domain (overall precision / recall)",
        "",
        "| domain | ops | transitions | ours P | ours R | ours+neg P | ours+neg R | SAM P | SAM R | OffLAM P | OffLAM R | ours plans valid/solved/N | ours+neg valid/solved | SAM solved |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]

    def pr(x: dict | None, k: str) -> str:
        if not x or "error" in x:
            return "err" if x else "-"
        if k not in x:
            return "err"
        return f"{x[k]['mean']:.2f}"

    for row in res["domains"]:
        o, on = row["ours"], row["ours_neg"]
        sam, off = row.get("SAM"), row.get("OffLAM")
        pl, pn = row["ours_plans"], row["ours_neg_plans"]
        sam_solved = (
            f"{sam['solving']['solving_ratio']:.2f}"
            if sam and "solving" in sam and "solving_ratio" in sam["solving"]
            else "-"
        )
        lines.append(
            f"| {row['domain']} | {row['operators']} | {row['transitions']} | {o['precision']['mean']:.2f} | {o['recall']['mean']:.2f} "
            f"| {on['precision']['mean']:.2f} | {on['recall']['mean']:.2f} | {pr(sam, 'precision')} | {pr(sam, 'recall')} "
            f"| {pr(off, 'precision')} | {pr(off, 'recall')} | {pl['valid']}/{pl['solved']}/{pl['problems']} | {pn['valid']}/{pn['solved']} | {sam_solved} |"
        )
    m = res["summary"]
    lines += [
        f"| **mean** | | | **{m['ours_p']:.2f}** | **{m['ours_r']:.2f}** | {m['ours_neg_p']:.2f} | {m['ours_neg_r']:.2f} "
        f"| {m.get('SAM_p', float('nan')):.2f} | {m.get('SAM_r', float('nan')):.2f} | {m.get('OffLAM_p', float('nan')):.2f} "
        f"| {m.get('OffLAM_r', float('nan')):.2f} | {m['valid']}/{m['solved']}/{m['problems']} | {m['neg_valid']}/{m['neg_solved']} | |",
        "",
        f"AMLGym's own metric on our learned files agrees with our scorer on {m['metric_agree']} of {len(res['domains'])} domains (to 0.01)"
        + "".join(
            f"; on {name}'s files on {a['agree']} of {a['n']}"
            for name, a in m.get("metric_agree_learners", {}).items()
        )
        + ".",
        "",
        "## Numeric grid planning (Q14)",
        "",
        "Pick&Place-shaped grid task (reach the can, grasp, carry to 1 cell from drop; costs 10/20/10), median of",
        f"{res['meta']['reps']} calls; plans valid in both semantics: {grid_valid(res['grid_planning'])}.",
        "",
        "| cells | numeric A* ms (cost) | compile ms | pyperplan GBF h_FF ms (cost) | FD lama-first ms (cost) | FD A* LM-cut ms (cost) |",
        "|---|---|---|---|---|---|",
    ]
    for g in res["grid_planning"]:
        lines.append(
            f"| {g['max_cells']} | {g['numeric_astar']['ms']} ({g['numeric_astar']['cost']}) | {g['compile_ms']} "
            f"| {g['pyperplan_gbf_hff']['ms']} ({g['pyperplan_gbf_hff']['cost']}) | {g['fd_lama_first']['ms']} ({g['fd_lama_first']['cost']}) "
            f"| {g['fd_astar_lmcut']['ms']} ({g['fd_astar_lmcut']['cost']}) |"
        )
    return "\n".join(lines + NOTES) + "\n"


NOTES = """
## Reading the table

* **Negative preconditions are the gap in the old headline.** The reference domains have none, so
  pre− precision is 1 for a learner that learns none (*ours*, OffLAM) and near 0 for one that learns
  SAM's (*ours+neg*, SAM). That one component takes *ours* from 0.90 to 0.63 overall, so "ours 0.90
  against SAM 0.58" (AMLGym's metric, before this table) compared two model classes. Like for like,
  *ours+neg* against SAM is 0.63 against 0.60 precision and 0.99 against 0.98 recall. Without negative
  preconditions, *ours* against OffLAM is 0.90 against 0.90 precision and 0.99 against 1.00 recall.
* **Where ours+neg and SAM differ** (rows 1, 2 and the difference row). pre−: some operators are
  applied in the traces with one object in two parameters (grippers' `move r a a`, depots'
  `drive`). Ours keeps those observations and so rules out the negated atom. SAM, which assumes
  that each parameter is bound to a distinct object, keeps it. pre+: SAM is lower on tpp (0.43 against 0.92),
  matchingbw and rovers. Effects: in tpp every `load` / `unload` binds two `level` parameters to one
  object (also elevators' `board` / `leave`, nomystery's `drive`). Ours keeps every delete effect
  consistent with such a step (del precision 0.50 on tpp, 0.84 on elevators, 0.89 on nomystery).
  SAM gives tpp's `load` and `unload` no effects at all and every candidate atom, positive and
  negated, as precondition (tpp add and del recall 0.50).
* **Recall** below 1 is an effect or precondition that the traces cannot show. An operator never
  observed (matchingbw's `putdown_pos_neg`) scores as empty for ours and SAM. OffLAM writes it with
  every candidate atom as precondition and effect, which gives recall 1.00 and precision 0.53 on that
  operator. Rovers' `communicate_*` delete and re-add `(available ?r)` and `(channel_free ?l)` in one
  step, which no state change reveals; OffLAM has del recall 1 there.
* OffLAM (partial-observability learner, run here on full traces) is the strongest baseline. `err`
  is OffLAM failing on childsnack's constant `kitchen` (KeyError inside OffLAM), so its n is 20. The
  sentence under the component table gives every learner on those 20 domains.
* **Unsolved**: a safe model is also incomplete. In rovers the learned preconditions keep atoms that
  held in every trace but not in the test problems (`(visible ?y ?x)` next to `(visible ?x ?y)`,
  `(equipped_for_imaging ?r)` on `communicate_image_data`), so 2 of 3 problems have no plan in the
  learned domain. No plan found with a learned domain failed in the true one.
* **Plans**: our learned preconditions are a superset of what was observed (SAM's safety), so a plan
  that the learned domain finds is executable in the true one when every operator it uses was
  observed. `valid/solved/N` counts the first N AMLGym `solving` problems.
* **AMLGym's own metric** (`amlgym.metrics`, kept in the JSON as `amlgym_metric` and
  `amlgym_metric_on_ours`) reads PDDL with regular expressions. It agrees with our scorer on all
  of OffLAM's files and on ours except childsnack: there its reader takes `make_sandwich` (and
  `serve_sandwich`) for the `..._no_gluten` operator whose name it prefixes, in the reference as in
  the learned file. On SAM's files it also counts the inequalities as negative preconditions, which
  gives SAM 0.58 by AMLGym's metric against 0.60 by ours; the three SAM files without inequalities
  (depots, grippers, satellite) agree. Our files score 1.00 / 1.00 on childsnack by the definition.

## Q14: which planner on the numeric grid

Both are in `surmount.learning`: `grid_search.grid_astar` (numeric A*, cost-optimal, integers in the
state) and `grid_compile.compile_task` (exact STRIPS compilation: cell constants, `cell-next`
successor facts, one `f(x.., cell)` atom per fluent) for pyperplan, Fast Downward or any outside
planner; `grid_search.solve_grid_task(task, planner)` picks either. On the Pick&Place-shaped task the
numeric A* is the fastest at both grid sizes and returns the optimal cost; the compiled domain is
planned correctly by all three STRIPS configurations (same cost, plans valid in both semantics) but
pays for grounding the cell parameters (N ground actions per binding for each fluent an operator
moves, N^k for k fluents; pyperplan grounds in Python) or for a subprocess and the translator
(Fast Downward, a floor of several hundred ms). So the default for
imagination planning (§6.4, a plan per reset on the logarithmic schedule) is the numeric A*; the
compilation is the interchange format: learned domains are written as plain PDDL that our parser
and Fast Downward read.

## Installing AMLGym

`amlgym==1.0.13` does not install cleanly next to our pins: its dependency `olam==1.0.3` pins
`up-fast-downward==0.5.2` (we pin 1.0.0), and an unconstrained install upgrades numpy to 2.x. It was
installed as: its other dependencies under a constraints file of the current `pip freeze`
(without its `-e` line for this project, which pip refuses as a constraint;
`pip install -c constraints.txt tarski pddl-plus-parser==3.14.7 alive-progress clingo anytree
scikit-learn seaborn n-sam==1.3.1 python-sat`), then `pip install --no-deps amlgym==1.0.13 olam==1.0.3
offlam nolam information-gain-aml`. It is therefore not an extra in pyproject.toml; the benchmark
exits with this hint when it is missing.
""".splitlines()


def component_table(res: dict) -> list[str]:
    """Mean per-component precision / recall over the domains each learner was scored on."""
    comp = res["summary"]["components"]
    heads = ("pre+", "pre−", "add", "del", "all")
    lines = [
        "## Per component (mean over domains; same scorer for every learner)",
        "",
        "pre+ / pre− = positive / negative preconditions, add / del = add / delete effects, all = the four together",
        "(the overall score of the per-domain table). The like-for-like comparison is *ours+neg* against SAM: both",
        "learn SAM's negative preconditions; *ours* learns none, and an empty set scores precision 1.",
        "",
        "| learner | n | " + " | ".join(f"{h} P | {h} R" for h in heads) + " |",
        "|---|---|" + "---|---|" * len(heads),
    ]

    def cells(c: dict, fmt: str = "{:.2f}") -> str:
        def f(x: float) -> str:
            return fmt.format(round(x, 2) + 0.0)  # + 0.0: no "-0.00"

        return " | ".join(f"{f(c['precision'][k])} | {f(c['recall'][k])}" for k in (*COMPONENTS, "mean"))

    for key, label in LEARNERS:
        if key in comp:
            c = comp[key]
            bold = key in ("ours_neg", "SAM")
            lines.append(f"| {'**' + label + '**' if bold else label} | {c['n']} | {cells(c)} |")
    diff = res["summary"].get("ours_neg_minus_SAM")
    if diff:
        lines.append(f"| ours+neg − SAM | {diff['n']} | {cells(diff, '{:+.2f}')} |")
    common = res["summary"].get("components_common")
    if common:
        lines += [
            "",
            f"On the {common['n']} domains where every learner gave a scored file, overall P / R: "
            + "; ".join(
                f"{label} {common[key]['precision']['mean']:.2f} / {common[key]['recall']['mean']:.2f}"
                for key, label in LEARNERS
                if key in common
            )
            + ".",
        ]
    m = res["summary"]
    lines += [
        "",
        f"The {len(res['domains'])} reference domains have {m['ref_negative_preconditions']} negative preconditions in all:"
        " a learner's pre− precision is 0 on every operator where it learns any and 1 where it learns none, and pre−"
        " recall is 1 by definition. SAM's files also carry"
        f" {m.get('SAM_equality_literals_dropped', 0)} inequality preconditions `(not (= ?x ?y))`, which the scorer"
        " leaves out (not predicate atoms; the reference has none; AMLGym's own reader counts them as negative"
        " preconditions).",
    ]
    return lines


def grid_valid(rows: list[dict]) -> str:
    checks = [r["numeric_astar"]["valid"] for r in rows]
    for r in rows:
        for k in ("pyperplan_gbf_hff", "fd_lama_first", "fd_astar_lmcut"):
            checks += [r[k]["valid_numeric"], r[k]["valid_compiled"]]
    return f"{sum(checks)} of {len(checks)} checks"


def summary(rows: list[dict]) -> dict:
    def mean(xs):
        xs = [x for x in xs if x is not None]
        return sum(xs) / len(xs) if xs else float("nan")

    out = {
        "ours_p": mean([r["ours"]["precision"]["mean"] for r in rows]),
        "ours_r": mean([r["ours"]["recall"]["mean"] for r in rows]),
        "ours_neg_p": mean([r["ours_neg"]["precision"]["mean"] for r in rows]),
        "ours_neg_r": mean([r["ours_neg"]["recall"]["mean"] for r in rows]),
        "valid": sum(r["ours_plans"]["valid"] for r in rows),
        "neg_valid": sum(r["ours_neg_plans"]["valid"] for r in rows),
        "neg_solved": sum(r["ours_neg_plans"]["solved"] for r in rows),
        "solved": sum(r["ours_plans"]["solved"] for r in rows),
        "problems": sum(r["ours_plans"]["problems"] for r in rows),
        "metric_agree": sum(
            abs(r["amlgym_metric_on_ours"]["precision"] - r["ours"]["precision"]["mean"]) <= 0.01
            and abs(r["amlgym_metric_on_ours"]["recall"] - r["ours"]["recall"]["mean"]) <= 0.01
            for r in rows
        ),
    }
    out["ref_negative_preconditions"] = sum(r.get("ref_negative_preconditions", 0) for r in rows)

    def scored(r: dict, key: str) -> dict | None:
        v = r.get(key)
        return v if v and isinstance(v.get("precision"), dict) else None

    def components(rs: list[dict], key: str) -> dict:
        vals = [scored(r, key) for r in rs if scored(r, key)]
        return {
            "n": len(vals),
            **{
                m: {k: mean([v[m][k] for v in vals]) for k in (*COMPONENTS, "mean")}
                for m in ("precision", "recall")
            },
        }

    keys = [key for key, _ in LEARNERS if any(scored(r, key) for r in rows)]
    out["components"] = {key: components(rows, key) for key in keys}
    common = [r for r in rows if all(scored(r, key) for key in keys)]
    out["components_common"] = {"n": len(common), **{key: components(common, key) for key in keys}}
    both = [r for r in rows if scored(r, "ours_neg") and scored(r, "SAM")]
    if both:
        a, b = components(both, "ours_neg"), components(both, "SAM")
        out["ours_neg_minus_SAM"] = {
            "n": len(both),
            **{m: {k: a[m][k] - b[m][k] for k in a[m]} for m in ("precision", "recall")},
        }
    out["metric_agree_learners"] = {}
    for learner in ("SAM", "OffLAM"):
        vals = [r[learner] for r in rows if scored(r, learner)]
        if vals:
            out[f"{learner}_p"] = mean([v["precision"]["mean"] for v in vals])
            out[f"{learner}_r"] = mean([v["recall"]["mean"] for v in vals])
            out[f"{learner}_amlgym_p"] = mean([v["amlgym_metric"]["precision"] for v in vals])
            out[f"{learner}_amlgym_r"] = mean([v["amlgym_metric"]["recall"] for v in vals])
            out[f"{learner}_domains"] = len(vals)
            out[f"{learner}_equality_literals_dropped"] = sum(v["equality_literals_dropped"] for v in vals)
            out["metric_agree_learners"][learner] = {
                "n": len(vals),
                "agree": sum(
                    abs(v["amlgym_metric"]["precision"] - v["precision"]["mean"]) <= 0.01
                    and abs(v["amlgym_metric"]["recall"] - v["recall"]["mean"]) <= 0.01
                    for v in vals
                ),
            }
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problems", type=int, default=3, help="solving problems per domain (default 3)")
    ap.add_argument("--timeout-s", type=float, default=20.0, help="planner time limit per problem")
    ap.add_argument("--domains", default="", help="comma-separated subset (default: all with trajectories)")
    ap.add_argument("--learners", default="SAM,OffLAM", help="AMLGym learners to run on the same traces")
    ap.add_argument(
        "--solve-with", default="SAM", help="AMLGym learners whose models also get problem_solving"
    )
    ap.add_argument("--reps", type=int, default=3, help="repetitions of each grid planning call")
    ap.add_argument("--out", default=str(ROOT / "benchmarks/results/operator_learning.json"))
    ap.add_argument("--md", default=str(ROOT / "docs/results/operator-learning.md"))
    ap.add_argument("--from-json", help="only re-render the Markdown from an existing results file")
    args = ap.parse_args()
    if args.from_json:
        Path(args.md).write_text(markdown(json.loads(Path(args.from_json).read_text())))
        return
    args.learners = [x for x in args.learners.split(",") if x]
    args.solve_with = [x for x in args.solve_with.split(",") if x]
    bench = amlgym_dir()
    domains = [d for d in args.domains.split(",") if d] or sorted(
        p.name for p in (bench / "trajectories" / "learning").iterdir()
    )
    start = time.perf_counter()
    rows = []
    with tempfile.TemporaryDirectory(prefix="surmount-oplearn-") as tmp:
        for d in domains:
            t = time.perf_counter()
            row = evaluate_domain(d, bench, args, Path(tmp))
            row["total_s"] = round(time.perf_counter() - t, 1)
            print(
                f"{d}: ours P={row['ours']['precision']['mean']:.2f} R={row['ours']['recall']['mean']:.2f} "
                f"plans {row['ours_plans']['valid']}/{row['ours_plans']['solved']}/{row['ours_plans']['problems']} ({row['total_s']} s)",
                file=sys.stderr,
                flush=True,
            )
            rows.append(row)
    grid = grid_planning(args.reps)
    from importlib.metadata import version

    import amlgym  # noqa: F401 -- for the version

    res = {
        "meta": {
            "command": "python benchmarks/bench_operator_learning.py " + " ".join(sys.argv[1:]),
            "date": time.strftime("%Y-%m-%d"),
            "amlgym": version("amlgym"),
            "problems": args.problems,
            "timeout_s": args.timeout_s,
            "reps": args.reps,
            "total_s": round(time.perf_counter() - start, 1),
            "cpu_s": round(cpu_s(), 1),
        },
        "domains": rows,
        "summary": summary(rows),
        "grid_planning": grid,
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(res, indent=1) + "\n")
    Path(args.md).parent.mkdir(parents=True, exist_ok=True)
    Path(args.md).write_text(markdown(res))
    print(markdown(res))


if __name__ == "__main__":
    main()
