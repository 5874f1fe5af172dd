"""A fast environment step for the Pick&Place scene: robosuite's OSC control law without its Python.

robosuite stays the model builder and the reference. :class:`FastOSCStep` steps the environment
robosuite built (its MJCF model, controller gains, gripper and observables) and does, step for
step, what ``env.step`` does with an ``OSC_POSITION`` or ``OSC_POSE`` arm controller
(``robosuite/controllers/parts/arm/osc.py``, ``lite_physics``):

- at the policy step (the first of the ``control_timestep / model_timestep`` substeps): the action is
  clipped and scaled (``scale_action``) and the goal set in "achieved" mode: the current site
  position plus the delta (in the robot base frame) and the current site orientation, rotated by
  the orientation delta for ``OSC_POSE``; the gripper action goes through the gripper model's
  ``format_action`` (Robotiq: a rate-limited open/close state) and the gripper controller, which
  give one actuator command for the whole control step;
- at every substep, between ``mj_step1`` and ``mj_step2``: the operational-space torque
  ``J^T (Λ_pos F, Λ_ori T) + bias + N^T M (kp_null (q0 - q) - kv_null qd)``, clipped to the
  actuator ranges: ``F, T`` the PD wrench (kp, kd = 2 sqrt(kp) damping) on the position and
  orientation errors, ``Λ = (J M^-1 J^T)^-1`` on the arm block of ``mj_fullM`` and ``mj_jacSite``,
  the nullspace term pulling the joints towards the reset configuration;
- the observables at the substep at which robosuite's would be sampled (their timers are mirrored
  with the same float arithmetic), through robosuite's own sensors; then the environment's
  ``_post_action`` (reward, done, the scene's mechanics).

Everything that is constant over a control step (goal, gripper command, gains, ids, views into
MuJoCo's arrays) is computed once. Two kernels compute the per-substep torque:

- ``"robosuite"`` (default): robosuite's own numba kernels (``opspace_matrices``,
  ``orientation_error``, ``nullspace_torques``) on inputs laid out as robosuite's, so the torques,
  and with them the whole trajectory, are bit-for-bit robosuite's;
- ``"cholesky"``: one Cholesky solve of the 7x7 arm mass matrix and one 12x12 SPD solve in place of
  robosuite's inverse and three SVD pseudo-inverses, the orientation error as one 3x9 product, and
  ``N^T M u = M u - J^T Λ J u`` in place of the nullspace matrix. The same law up to rounding
  (1e-14 N m), which contacts amplify: see ``benchmarks/bench_fast_step.py``.

What neither does is robosuite's bookkeeping that no observable reads (``robot.recent_qpos``,
``recent_ee_*``, ``controller.goal_pos``, ...).
"""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np
import robosuite.utils.transform_utils as T
from robosuite.utils.control_utils import nullspace_torques, opspace_matrices, orientation_error
from scipy.linalg import lapack

from surmount.errors import UnknownNameError, ValidationError

KERNELS = ("robosuite", "cholesky")
NULLSPACE_KP = 10.0
"""robosuite's ``nullspace_torques`` gain (``joint_kp=10``, critically damped)."""

_dposv = lapack.dposv
_clip = np.core.umath.clip  # type: ignore[attr-defined]  # np.clip's Python wrapper costs more than clipping 7 numbers


class FastOSCStep:
    """Steps a robosuite single-arm manipulation env with its OSC controller, in vectorised numpy.

    ``step(action)`` does what ``env.step(action)`` does and returns the same observation dict.
    At the first step after a reset (``env.timestep == 0``) the stepper binds again to the model,
    the controllers and the observables, so it follows ``env.reset()`` and ``rebuild()`` without
    being told.
    """

    def __init__(self, env, kernel: str = "robosuite"):
        if kernel not in KERNELS:
            raise UnknownNameError("fast-step kernel", kernel, KERNELS)
        robots = getattr(env, "robots", ())
        if len(robots) != 1:
            raise ValidationError(f"the fast step drives one robot, this env has {len(robots)}")
        if not env.lite_physics:
            raise ValidationError("the fast step reproduces lite_physics=True (robosuite's default)")
        self.env = env
        self.kernel = kernel
        self.turn_rad = 0.0
        """A turn of the goal orientation about the world's z axis (rad) at each policy step, on
        top of what the action asks: the scripted pick's yaw under ``OSC_POSITION``, which holds
        no orientation of its own (0: robosuite's law, bit for bit)."""
        self._torques = self._torques_robosuite if kernel == "robosuite" else self._torques_cholesky
        self._data: Any = None
        self._stale: Any = None
        self._bind()
        self._sync_episode()

    # ------------------------------------------------------------------------------ public

    def step(self, action: np.ndarray) -> dict:
        """One environment step; returns the observation dict ``env.step`` would return."""
        env = self.env
        if env.done:
            raise ValueError("executing action in terminated episode")
        if env.timestep == 0 or env.sim.data._data is not self._data:
            # A reset makes new controllers (robosuite's Robot.reset reloads them), may recompile
            # the model (hard reset, rebuild) and restarts the observables' clock.
            self._bind()
            self._sync_episode()
        action = np.asarray(action, dtype=np.float64)
        if action.shape != (self._action_dim,):
            raise ValidationError(f"action must have shape ({self._action_dim},), got {action.shape}")
        env.timestep += 1
        self._run_substeps(action)
        env.cur_time += env.control_timestep
        env._post_action(action)
        return env._get_observations()

    # ------------------------------------------------------------------------------ loop

    def _run_substeps(self, action: np.ndarray) -> None:
        m, d = self._model, self._data
        jp, jr, site, mfull = self._jp, self._jr, self._site, self._mfull
        step1, step2, jac_site, full_m = mujoco.mj_step1, mujoco.mj_step2, mujoco.mj_jacSite, mujoco.mj_fullM
        read, torques, ctrl = self._read_state, self._torques, self._ctrl_arm
        sample_at = self._advance_clock()
        for k in range(self._substeps):
            step1(m, d)
            jac_site(m, d, jp, jr, site)
            full_m(m, mfull, d.qM)
            state = read()
            if k == 0:
                if self._stale is not None:
                    # robosuite's controller skips its update at the first step after a reset
                    # (its new_update flag is still down) and uses what it read at the reset.
                    state, self._stale = self._stale, None
                self._set_goal(action, state[4], state[5])
            ctrl[:] = torques(*state)
            step2(m, d)
            if k in sample_at:
                self._sample_observables()

    def _read_state(self) -> tuple:
        """The controller's inputs after ``mj_step1``: J_pos, J_ori, J, M, p, R, v, ω, q, qd."""
        jp7, jo7, jf, mc = self._jp7, self._jo7, self._jf, self._mc
        np.copyto(jp7, self._jp_arm)
        np.copyto(jo7, self._jr_arm)
        np.copyto(jf[:3], jp7)
        np.copyto(jf[3:], jo7)
        np.copyto(mc, self._m_arm)
        qvel = self._qvel
        return (jp7, jo7, jf, mc, self._xpos, self._xmat, self._jp @ qvel, self._jr @ qvel, self._q, self._qd)

    # ------------------------------------------------------------------------------ setup

    def _bind(self) -> None:
        """Ids, gains and views into MuJoCo's arrays (the controllers are new at every reset)."""
        env = self.env
        robot = env.robots[0]
        cc = robot.composite_controller
        if len(robot.arms) != 1:
            raise ValidationError(f"the fast step drives one arm, this robot has {robot.arms}")
        arm = robot.arms[0]
        self._osc = osc = cc.part_controllers[arm]
        _check_osc(osc)
        self._model, self._data = env.sim.model._model, env.sim.data._data
        self._split = dict(cc._action_split_indexes)
        self._action_dim = int(robot.action_dim)
        self._substeps = int(round(env.control_timestep / env.model_timestep))
        self._bind_views(osc, robot._ref_actuators_indexes_dict[arm])
        self._bind_gripper(cc, robot, arm)
        self._bind_gains(osc)
        self._observables = [o for o in env._observables.values() if o.is_enabled()]
        self._opspace_matrices = _Direct(opspace_matrices)
        self._orientation_error = _Direct(orientation_error)

    def _bind_views(self, osc, actuators) -> None:
        m, d, sim = self._model, self._data, self.env.sim
        self._site = sim.model.site_name2id(osc.ref_name)
        self._center = sim.model.site_name2id(f"{osc.naming_prefix}{osc.part_name}_center")
        if m.body_weldid[m.site_bodyid[self._center]] != 0:
            body = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, m.site_bodyid[self._center])
            raise ValidationError(
                "the fast step assumes a fixed base frame of the arm's controller, and its site "
                f"{osc.naming_prefix}{osc.part_name}_center is on {body}, which moves"
            )
        v = _contiguous(osc.qvel_index, "the arm's dofs")
        q = _contiguous(osc.qpos_index, "the arm's qpos")
        a = _contiguous(actuators, "the arm's actuators")
        self._jp, self._jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        self._jp_arm, self._jr_arm = self._jp[:, v], self._jr[:, v]
        self._mfull = np.zeros((m.nv, m.nv))
        self._m_arm = self._mfull[v, v]
        # Buffers in robosuite's memory layouts: the Jacobians are written into C-order arrays, the
        # mass matrix comes from fancy indexing (Fortran order). numba and BLAS pick their code
        # path by layout, and another path rounds differently.
        idx = list(osc.qvel_index)
        self._jp7, self._jo7, self._jf = (
            np.zeros((3, len(idx))),
            np.zeros((3, len(idx))),
            np.zeros((6, len(idx))),
        )
        self._mc = np.empty_like(np.zeros((m.nv, m.nv))[idx, :][:, idx])
        # views, valid as long as the MjData lives: no look-ups in the substep loop
        self._q, self._qd, self._qvel, self._bias = d.qpos[q], d.qvel[v], d.qvel, d.qfrc_bias[v]
        self._xpos, self._xmat = d.site_xpos[self._site], d.site_xmat[self._site].reshape(3, 3)
        self._ctrl_arm = d.ctrl[a]
        self._torque_lo, self._torque_hi = (
            np.array(m.actuator_ctrlrange[a, 0]),
            np.array(m.actuator_ctrlrange[a, 1]),
        )

    def _bind_gripper(self, cc, robot, arm: str) -> None:
        name = f"{arm}_gripper"
        self._gripper_part = name if name in cc.part_controllers else None
        if self._gripper_part is None:
            return
        m = self._model
        self._grip_ctrl, self._gripper = cc.part_controllers[name], robot.gripper[arm]
        self._grip_act = np.asarray(robot._ref_actuators_indexes_dict[name])
        self._grip_lo = np.array(m.actuator_ctrlrange[self._grip_act, 0])
        self._grip_hi = np.array(m.actuator_ctrlrange[self._grip_act, 1])

    def _bind_gains(self, osc) -> None:
        self._kp, self._kd = np.array(osc.kp, dtype=np.float64), np.array(osc.kd, dtype=np.float64)
        self._kv_null = np.sqrt(NULLSPACE_KP) * 2
        block = np.zeros((6, 6))
        block[:3, :3] = block[3:, 3:] = 1.0
        self._block_mask = block
        # cholesky kernel: one 12x12 SPD system [[Λ^-1, 0], [0, blockdiag Λ^-1]] -> (Λ J u, Λ_pos F, Λ_ori T)
        self._lhs, self._rhs = np.zeros((12, 12)), np.zeros(12)

    def _sync_episode(self) -> None:
        """State set by ``env.reset()``: the nullspace target, the stale first update, the clock."""
        osc = self._osc
        self._q0 = np.array(osc.initial_joint, dtype=np.float64)
        self._null_offset = NULLSPACE_KP * self._q0
        self._stale = None
        if not osc.new_update:
            self._stale = tuple(
                np.array(x)
                for x in (osc.J_pos, osc.J_ori, osc.J_full, osc.mass_matrix, osc.ref_pos, osc.ref_ori_mat)
            ) + (
                np.array(osc.ref_pos_vel),
                np.array(osc.ref_ori_vel),
                np.array(osc.joint_pos),
                np.array(osc.joint_vel),
            )
        clocks = {(o._sampling_timestep, o._time_since_last_sample, o._sampled) for o in self._observables}
        delays = {o._current_delay for o in self._observables}
        if len(clocks) != 1 or delays != {0.0}:
            raise ValidationError(
                "the fast step needs all enabled observables sampled together without delay; "
                f"got clocks {clocks} and delays {delays}"
            )
        ((self._sampling_s, self._since_s, self._sampled),) = clocks
        self._model_ts = float(self.env.model_timestep)

    # ------------------------------------------------------------------------------ control

    def _set_goal(self, action: np.ndarray, ref_pos: np.ndarray, ref_ori: np.ndarray) -> None:
        """robosuite's ``set_goal`` at the policy step ("achieved" mode, base frame), once per step."""
        osc, d = self._osc, self._data
        origin_pos = np.array(d.site_xpos[self._center])
        origin_ori = np.array(d.site_xmat[self._center].reshape([3, 3]))
        lo, hi = self._split[osc.part_name]
        scaled = osc.scale_action(action[lo:hi])
        # the same operations as OperationalSpaceController.world_to_origin_frame / compute_goal_*
        origin_inv = T.pose_inv(T.make_pose(origin_pos, origin_ori))
        world_frame = np.eye(4)
        world_frame[:3, 3] = ref_pos
        goal_pos = T.pose_in_A_to_pose_in_B(world_frame, origin_inv)[:3, 3] + scaled[0:3]
        current_ori = T.pose_in_A_to_pose_in_B(T.make_pose(ref_pos, ref_ori), origin_inv)[:3, :3]
        rotation = T.quat2mat(T.axisangle2quat(scaled[3:6] if osc.use_ori else np.zeros(3)))
        self._goal_pos = origin_pos + np.dot(origin_ori, goal_pos)
        self._goal_ori = np.dot(origin_ori, np.dot(rotation, current_ori))
        if self.turn_rad:
            self._goal_ori = _z_rotation(self.turn_rad) @ self._goal_ori
        self._kp_goal = self._kp[:3] * self._goal_pos
        self._kp_ori_err = self._kp[3:, None] * _orientation_error_matrix(self._goal_ori)
        if self._gripper_part:
            glo, ghi = self._split[self._gripper_part]
            self._grip_ctrl.set_goal(self._gripper.format_action(action[glo:ghi]))
            d.ctrl[self._grip_act] = np.clip(self._grip_ctrl.run_controller(), self._grip_lo, self._grip_hi)

    def _torques_robosuite(self, jp, jo, jf, mc, xpos, xmat, vp, vr, q, qd) -> np.ndarray:
        """``OperationalSpaceController.run_controller`` with robosuite's own kernels, op for op."""
        kp, kd = self._kp, self._kd
        # the base site is welded to the world: its velocity is exactly 0
        force = np.multiply(self._goal_pos - xpos, kp[0:3]) + np.multiply(-vp, kd[0:3])
        torque = np.multiply(self._orientation_error(self._goal_ori, xmat), kp[3:6]) + np.multiply(
            -vr, kd[3:6]
        )
        _, lambda_pos, lambda_ori, nullspace = self._opspace_matrices(mc, jf, jp, jo)
        wrench = np.concatenate([np.dot(lambda_pos, force), np.dot(lambda_ori, torque)])
        tau = np.dot(jf.T, wrench) + self._bias
        tau += nullspace_torques(mc, nullspace, self._q0, q, qd)
        return _clip(tau, self._torque_lo, self._torque_hi)

    def _torques_cholesky(self, jp, jo, J, M, xpos, xmat, vp, vr, q, qd) -> np.ndarray:
        """The same law with two Cholesky solves (see the module docstring)."""
        lhs, rhs = self._lhs, self._rhs
        inv_lam = lhs[:6, :6]
        np.matmul(J, _dposv(M, J.T)[1], out=inv_lam)  # Λ^-1 = J M^-1 J^T
        np.multiply(inv_lam, self._block_mask, out=lhs[6:, 6:])  # uncoupled: Λ_pos, Λ_ori
        u = self._null_offset - NULLSPACE_KP * q - self._kv_null * qd
        np.matmul(J, u, out=rhs[:6])
        w = rhs[6:]  # the PD wrench (F, T): kp * error - kd * velocity
        np.subtract(self._kp_goal, self._kp[:3] * xpos, out=w[:3])
        np.matmul(self._kp_ori_err, xmat.ravel(), out=w[3:])
        w[:3] -= self._kd[:3] * vp
        w[3:] -= self._kd[3:] * vr
        x = _dposv(lhs, rhs)[1]
        # J^T (Λ_pos F, Λ_ori T) + N^T M u + bias, with N^T M u = M u - J^T Λ J u
        tau = J.T @ (x[6:] - x[:6]) + M @ u + self._bias
        return _clip(tau, self._torque_lo, self._torque_hi)

    # ------------------------------------------------------------------------------ observables

    def _advance_clock(self) -> tuple[int, ...]:
        """The substeps after which robosuite's observables sample, mirroring ``Observable.update``.

        The same float arithmetic in the same order, so the sampling substep (which drifts with
        rounding) is the one robosuite's would pick.
        """
        since, sampled, period, dt = self._since_s, self._sampled, self._sampling_s, self._model_ts
        at = []
        for k in range(self._substeps):
            since += dt
            if not sampled and period >= since:
                at.append(k)
                sampled = True
            if since >= period:
                if not sampled:
                    at.append(k)
                since %= period
                sampled = False
        self._since_s, self._sampled = since, sampled
        return tuple(at)

    def _sample_observables(self) -> None:
        cache = self.env._obs_cache
        for o in self._observables:
            o.update(timestep=0.0, obs_cache=cache, force=True)


class _Direct:
    """A numba kernel called once through its dispatcher, then as the machine code compiled for
    those argument types, without the dispatcher's per-call typing (16 of the 66 µs of an
    ``opspace_matrices`` call). The same code, so the same bits; made afresh at every bind, whose
    buffers keep their types until the next."""

    def __init__(self, dispatcher):
        self.dispatcher, self.fn = dispatcher, None

    def __call__(self, *args):
        if self.fn is not None:
            return self.fn(*args)
        import numba  # lazy: numba

        out = self.dispatcher(*args)
        compiled = self.dispatcher.overloads.get(tuple(numba.typeof(a) for a in args))
        self.fn = self.dispatcher if compiled is None else compiled.entry_point
        return out


def _check_osc(osc) -> None:
    if type(osc).__name__ != "OperationalSpaceController":
        raise ValidationError(f"the fast step reproduces OSC controllers, got {type(osc).__name__}")
    expected = {
        "impedance_mode": (osc.impedance_mode, "fixed"),
        "input_type": (osc.input_type, "delta"),
        "input_ref_frame": (osc.input_ref_frame, "base"),
        "goal update mode": (osc._goal_update_mode, "achieved"),
        "uncouple_pos_ori": (osc.uncoupling, True),
        "interpolator": (osc.interpolator_pos or osc.interpolator_ori, None),
        "position_limits": (osc.position_limits, None),
    }
    for what, (got, want) in expected.items():
        if got is not want and got != want:
            raise ValidationError(f"the fast step reproduces OSC with {what}={want!r}, got {got!r}")
    if np.array(osc.orientation_limits).any():
        raise ValidationError("the fast step reproduces OSC without orientation limits")


def _contiguous(index, what: str) -> slice:
    idx = np.asarray(index)
    if not np.array_equal(idx, np.arange(idx[0], idx[0] + len(idx))):
        raise ValidationError(f"the fast step assumes {what} are contiguous, got {idx.tolist()}")
    return slice(int(idx[0]), int(idx[0]) + len(idx))


def _orientation_error_matrix(desired: np.ndarray) -> np.ndarray:
    """G (3 x 9) with ``G @ current.ravel() == orientation_error(desired, current)``.

    robosuite's error is ``1/2 sum_k current[:, k] x desired[:, k]``, linear in ``current``; with
    ``(i, j, n)`` cyclic, ``error_i = 1/2 sum_k (C[j, k] D[n, k] - C[n, k] D[j, k])``.
    """
    g = np.zeros((3, 3, 3))
    for i, j, n in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        g[i, j] = 0.5 * desired[n]
        g[i, n] = -0.5 * desired[j]
    return g.reshape(3, 9)


def _z_rotation(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
