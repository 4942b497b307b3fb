"""fabplan: can a robot build this, and in what order?

Plans the robot assembly of a stud-grid model (DUPLO or LEGO System; LDraw,
APEX-MR or BrickGPT), checks plans and simulates them in a robot cell, as the
``fabplan`` program does. Results are plain Python data: ``plan()`` gives the
plan file's document (docs/plan-format.md) as dicts and lists.

    >>> import fabplan
    >>> result = fabplan.plan("@house.ldr")
    >>> result["buildable"], result["steps"]
    (True, 18)

Bad input raises :class:`InputError` (a ``ValueError``) with ``file``,
``line`` and ``reason``, the same as the program's exit-20 messages. The GIL
is released while C++ plans, so threads plan in parallel.
"""

import json as _json
import os as _os

from . import _fabplan
from ._fabplan import InputError

__version__ = _fabplan.__version__
__all__ = ["plan", "validate", "simulate", "InputError", "__version__"]


def _input_error(file, line, reason):
    """An InputError as the C++ side raises it: the first problem's file, line and reason."""
    error = InputError(f"{file}:{line}: {reason}" if line else f"{file}: {reason}")
    error.file, error.line, error.reason = file, line, reason
    error.problems, error.total = [(file, line, reason)], 1
    return error


def _brick_line(brick, index, name):
    """One brick as BrickGPT text, 'HxW (x,y,z)': from a dict or an object with
    h, w, x, y, z (BrickGPT's Brick), or a sequence (h, w, x, y, z)."""
    keys = ("h", "w", "x", "y", "z")
    try:
        if isinstance(brick, dict):
            values = [brick[k] for k in keys]
        elif all(hasattr(brick, k) for k in keys):
            values = [getattr(brick, k) for k in keys]
        else:
            values = list(brick)
        if len(values) != 5 or not all(isinstance(v, int) and not isinstance(v, bool) for v in values):
            raise TypeError
    except (KeyError, TypeError):
        raise _input_error(name, index + 1, f"bricks[{index}]: expected h, w, x, y, z as whole numbers "
                           f"(a dict, a BrickGPT Brick or a 5-tuple), got {brick!r}") from None
    h, w, x, y, z = values
    return f"{h}x{w} ({x},{y},{z})"


def _goal_arguments(arguments, model, ldraw, bricks, name):
    given = [v is not None for v in (model, ldraw, bricks)]
    if sum(given) != 1:
        raise TypeError("plan() takes one model: a path (or @house.ldr), ldraw= text, or bricks= a list")
    if model is not None:
        arguments.goal = _os.fspath(model)
        return
    if ldraw is not None:
        arguments.goal = name or "ldraw"
        arguments.goal_text = ldraw
        return
    bricks = list(bricks)
    arguments.goal = name or "bricks"
    arguments.goal_text = "".join(_brick_line(b, i, arguments.goal) + "\n" for i, b in enumerate(bricks))


def plan(model=None, *, ldraw=None, bricks=None, name=None, scene=None, scatter=None, feeders=None,
         config="fast", robots=1, cell=None, grasp="single", deadlock_prediction=True, bottom_up=True,
         max_states=None, time_limit=None,
         skip_parts=(), at=None, parts=None):
    """Plans the assembly of one model, as ``fabplan plan`` does.

    The model is one of: ``model``, a path (str or os.PathLike) to an LDraw,
    APEX-MR or BrickGPT file, or a built-in ``@house.ldr``; ``ldraw``, the
    text of such a file; ``bricks``, a list of BrickGPT bricks (dicts or
    objects with h, w, x, y, z, or 5-tuples: h studs along x, w along y,
    z the layer from 0), placed on the smallest base plate that holds them.
    ``name`` names text and bricks in messages (line N of bricks is
    bricks[N-1]).

    Where the parts start: ``scene`` (a file), ``scatter`` (the paper's
    random set-up of this seed) or ``feeders="auto"`` (every part from a
    feeder onto an empty plate); a built-in model or NAME.ldr beside
    NAME-scene.ldr has its own scene.

    Returns a dict: status ("solved", "no_plan", "limit_reached"),
    buildable (bool), reason (why not), steps, picks, statistics (expanded,
    generated, pruned, duplicates, reopened, peak_memory_bytes, search_ms,
    planning_ms, parse_ms) and plan (the plan file's document).
    """
    arguments = _fabplan.PlanArguments()
    _goal_arguments(arguments, model, ldraw, bricks, name)
    if scene is not None:
        arguments.scene = _os.fspath(scene)
    if scatter is not None:
        arguments.scatter = int(scatter)
    arguments.feeders = feeders or ""
    arguments.config = config
    arguments.robots = int(robots)
    arguments.cell = _os.fspath(cell) if cell is not None else ""
    arguments.grasp = grasp
    arguments.deadlock_prediction = bool(deadlock_prediction)
    arguments.bottom_up = bool(bottom_up)
    arguments.max_states = int(max_states or 0)
    arguments.time_limit_s = float(time_limit or 0)
    arguments.skip_parts = list(skip_parts)
    if at is not None:
        arguments.at = (int(at[0]), int(at[1]))
    if parts is not None:
        arguments.parts = _os.fspath(parts)
    return _fabplan.plan(arguments)


def _plan_text(plan_or_path):
    """A plan as JSON text and the name messages give it."""
    if isinstance(plan_or_path, dict):
        # A plan document, or what plan() returns (its "plan").
        document = plan_or_path if "schema" in plan_or_path else plan_or_path.get("plan")
        if not isinstance(document, dict):
            raise _input_error("plan", 0, "neither a plan document (no schema) nor what plan() returns (no plan)")
        return _json.dumps(document), "plan"
    path = _os.fspath(plan_or_path)
    try:
        with open(path, encoding="utf-8") as f:
            return f.read(), path
    except OSError as e:
        raise _input_error(path, 0, e.strerror or str(e)) from None


def validate(plan, *, goal=None, scene=None, single_grasp=False):
    """Replays a plan on the world model, as ``fabplan validate`` does.

    ``plan`` is a plan document (a dict, or what plan() returns) or a plan
    file's path. The goal and scene default to the plan's own (its goal_file;
    its scene_ldraw, else its scene_file). Returns a dict: valid (bool), step
    (the step that broke a rule, 0 if none or not a step's), message.
    """
    text, name = _plan_text(plan)
    return _fabplan.validate(text, name, _os.fspath(goal) if goal is not None else "",
                             _os.fspath(scene) if scene is not None else None, bool(single_grasp))


def simulate(plan, *, cell=None, robots=0):
    """Executes a solved plan in the robot cell, as ``fabplan simulate`` does.

    ``cell`` is a cell file (default: the plan's own, else the built-in cell
    with ``robots`` robots, default as many as the plan's cell has). Returns a
    dict: cycle_time_s, sequential_time_s, issues (a list of {step, what}) and
    timeline (the fabplan.timeline/1 document).
    """
    text, name = _plan_text(plan)
    return _fabplan.simulate(text, name, _os.fspath(cell) if cell is not None else "", int(robots))
