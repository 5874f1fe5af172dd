"""The agent owns its model: an operator learned at run time is planned with, and the domain it
writes out is plain PDDL that our parser and Fast Downward read back to the same operators."""

import pytest

from surmount.agent import PlanningAgent
from surmount.envs import family
from surmount.novelties import apply_novelties
from surmount.planning import make_planner
from surmount.symbolic.atoms import Conjunction, LiftedAtom, Variable
from surmount.symbolic.pddl_io import domain_to_pddl, parse_domain, parse_problem, task_to_pddl
from surmount.symbolic.structs import Domain, LiftedOperator
from tests.families.pointrooms import register

register()


def _learned_domain(task):
    """What an operator learner finds under Gate: moving to the button unlocks the doorway, and a
    move to the goal needs the doorway unlocked."""
    d = task.domain
    loc, robot = d.type("location"), d.type("robot")
    at, locked = d.predicate("at"), d.predicate("locked")
    f, r = Variable("?from", loc), Variable("?r", robot)
    button = task.object("button")
    unlock = LiftedOperator(
        "move_to_button",
        (f, r),
        Conjunction(frozenset({LiftedAtom(at, (r, f))})),
        frozenset({LiftedAtom(at, (r, button))}),
        frozenset({LiftedAtom(at, (r, f)), LiftedAtom(locked, ())}),
    )
    move = d.operator("move")
    guarded = LiftedOperator(
        "move",
        move.parameters,
        Conjunction(move.precondition.positive, move.precondition.negative | {LiftedAtom(locked, ())}),
        move.add_effects,
        move.delete_effects,
    )
    ops = [o for o in d.operators if o.name != "move"] + [guarded, unlock]
    # the learned operator names the button: it becomes a domain constant
    return Domain(d.name, d.types, d.predicates, tuple(ops), (*d.constants, button))


def test_a_learned_operator_is_planned_with_and_executed():
    fam = family("PointRooms")
    world = fam.world()
    apply_novelties(world, "Gate", seed=0)
    library = fam.make_library()
    from surmount.executors import Executor
    from tests.families.pointrooms import MovePolicy

    library.add(Executor("move_to_button/scripted", "move_to_button", _ToButton(MovePolicy())))
    agent = PlanningAgent(world, library, make_planner())
    agent.replace_domain(_learned_domain(world.task))
    result = agent.run_episode(0, seed=0)
    assert result.success, result.reason
    ops = [r.operator for r in result.executed]
    assert ops == ["(pick t home r)", "(move_to_button home r)", "(move button goal r)", "(drop t goal r)"]


class _ToButton:
    """The scripted move, aimed at the button: the executor of the learned operator."""

    def __init__(self, move):
        self.move = move

    def reset(self, world, operator):
        start = operator.objects[0].name
        self.move.reset(world, world.task.ground_operator("move", start, "button", "r"))

    def act(self, world):
        return self.move.act(world)


def test_the_learned_domain_reads_back_in_our_parser_and_fast_downward(tmp_path):
    fam = family("PointRooms")
    task = fam.world().task
    domain = _learned_domain(task)
    text = domain_to_pddl(domain)
    back = parse_domain(text)
    assert back.operators == domain.operators
    problem = task_to_pddl(task.with_domain(domain).with_init(task.init.union({task.atom("locked")})))
    planned = parse_problem(problem, back)
    try:
        fd = make_planner("fast-downward")
    except Exception as e:  # pragma: no cover - the extra is installed by scripts/setup.sh
        pytest.skip(f"Fast Downward unavailable: {e}")
    py, fdr = make_planner().solve(planned), fd.solve(planned)
    assert py.solved and fdr.solved
    assert (
        [str(o) for o in fdr.plan]
        == [str(o) for o in py.plan]
        == [
            "(pick t home r)",
            "(move_to_button home r)",
            "(move button goal r)",
            "(drop t goal r)",
        ]
    )
