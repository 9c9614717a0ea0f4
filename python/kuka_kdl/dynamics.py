"""Rigid-body dynamics of a chain: KDL's recursive Newton-Euler (``rne``), the project's Lagrange-Euler
trace model (``lagrange_euler``: mass matrix, Coriolis/centrifugal and gravity terms) and KDL's
ChainDynParam (``kdl_dynparam``), with an optional payload on the tip.

The two models share no code: RNE equals Lagrange-Euler to rounding (the project's cross-check).

Units: SI (m, kg, kg m^2, rad, rad/s, rad/s^2, N, N m). Joint arrays are float64 numpy arrays of shape
(dof,) for one state or (N, dof) for N states (computed with the GIL released). NaN inputs are not
rejected: they propagate (NaN torques), as in numpy.

A chain whose links have no mass (most third-party URDFs have no <inertial>) gets zero torques from gravity
and inertia: every function here then warns with MasslessWarning (a RuntimeWarning), the text of
``kuka-kdl dynamics``'s warning (dynamics::masslessWarning), and still returns the torques.
"""
import math as _math
import os as _os
import sys as _sys
import warnings as _warnings

import numbers as _numbers_abc

import numpy as _np

from ._kuka_kdl import Chain as _Chain
from ._kuka_kdl import _dynamics as _c

__all__ = ["GRAVITY", "Payload", "LagrangeEuler", "MasslessWarning", "rne", "lagrange_euler", "mass_matrix",
           "gravity_torques", "kdl_dynparam"]

#: The gravity of an upright robot in its base frame (m/s^2): (0, 0, -9.81), core::uprightGravity().
GRAVITY = tuple(_c.UPRIGHT_GRAVITY)


class MasslessWarning(RuntimeWarning):
    """The chain's dynamics leave out links without mass (dynamics::masslessWarning): a kinematics-only model
    (no moving link has mass: the torques are zeros, or only a payload's; `kuka-kdl validate` reports
    inertia.kinematics_only) or some massless links among massive ones (inertia.massless_moving_link).
    Filter it with warnings.simplefilter("ignore", MasslessWarning), or "error" to make it an exception."""


_PACKAGE_DIR = _os.path.dirname(_os.path.abspath(__file__)) + _os.sep


def _warn_massless(chain):
    """Warns with MasslessWarning when a link of chain that a joint moves has no mass, attributed to the first
    caller outside the package. Leaves a chain of the wrong type to the call's own check."""
    if not isinstance(chain, _Chain):
        return
    _warn_massless_text(_c.massless_warning(chain))


def _warn_massless_text(text):
    """Warns with MasslessWarning and text (dynamics::masslessWarning's; nothing when empty), attributed to the
    first caller outside the package."""
    if not text:
        return
    level, frame = 1, _sys._getframe(0)
    while frame is not None and _os.path.abspath(frame.f_code.co_filename).startswith(_PACKAGE_DIR):
        level += 1
        frame = frame.f_back
    _warnings.warn(text, MasslessWarning, stacklevel=level)


def _numbers(value, what):
    if value is None or isinstance(value, (str, bytes)):
        raise TypeError(f"{what}: expected numbers, got {type(value).__name__}")
    try:
        return _np.array(value, dtype=float)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{what}: expected numbers, got {type(value).__name__}") from e


class Payload:
    """A rigid body fixed to the chain's tip frame (a tool, a torch, a workpiece).

    mass: kg, finite and >= 0 (0: no payload). com: its centre of mass in the tip frame (m), 3 values.
    inertia: its rotational inertia about the centre of mass, in tip-frame axes (kg m^2): None (a point
    mass), a symmetric 3x3 matrix, or the 6 values (ixx, iyy, izz, ixy, ixz, iyz) of
    KDL::RotationalInertia, positive semi-definite with principal moments satisfying I1 + I2 >= I3 (a
    physical body; else ValueError). The attributes are read-only numpy arrays (com (3,), inertia (3, 3)).
    """

    __slots__ = ("_mass", "_com", "_inertia")

    def __init__(self, mass, com=(0.0, 0.0, 0.0), inertia=None):
        if isinstance(mass, bool) or not isinstance(mass, (int, float, _np.floating, _np.integer)):
            raise TypeError(f"Payload: mass: expected a number (kg), got {type(mass).__name__}")
        mass = float(mass)
        if not _math.isfinite(mass) or mass < 0:
            raise ValueError(f"Payload: mass must be finite and >= 0 (kg), got {mass!r}")
        c = _numbers(com, "Payload: com")
        if c.shape != (3,) or not _np.all(_np.isfinite(c)):
            raise ValueError(f"Payload: com: expected 3 finite values (m), got {c.tolist()!r}")
        if inertia is None:
            i = _np.zeros((3, 3))
        else:
            i = _numbers(inertia, "Payload: inertia")
            if i.shape == (6,):
                xx, yy, zz, xy, xz, yz = i
                i = _np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
            if i.shape != (3, 3):
                raise ValueError(f"Payload: inertia: expected a 3x3 matrix or (ixx, iyy, izz, ixy, ixz, iyz), "
                                 f"got shape {i.shape}")
            if not _np.all(_np.isfinite(i)) or not _np.allclose(i, i.T, rtol=0, atol=1e-12 * max(1, abs(i).max())):
                raise ValueError("Payload: inertia: must be a finite symmetric matrix")
            _c.check_payload(mass, c, i)  # a physical body (dynamics::checkPayload): ValueError otherwise
        c.flags.writeable = False
        i.flags.writeable = False
        self._mass, self._com, self._inertia = mass, c, i

    mass = property(lambda self: self._mass, doc="kg")
    com = property(lambda self: self._com, doc="centre of mass in the tip frame (m), (3,)")
    inertia = property(lambda self: self._inertia, doc="rotational inertia about the com, tip axes (kg m^2), (3, 3)")

    def __eq__(self, other):
        if not isinstance(other, Payload):
            return NotImplemented
        return (self._mass == other._mass and _np.array_equal(self._com, other._com)
                and _np.array_equal(self._inertia, other._inertia))

    __hash__ = None

    def __repr__(self):
        return (f"Payload(mass={self._mass!r}, com={self._com.tolist()!r}, "
                f"inertia={self._inertia.tolist()!r})")


def _payload_args(payload):
    if payload is None:
        return 0.0, _np.zeros(3), _np.zeros((3, 3))
    if not isinstance(payload, Payload):
        if isinstance(payload, _numbers_abc.Real) and not isinstance(payload, (bool, _np.bool_)):
            payload = Payload(payload)
        else:
            raise TypeError(f"payload: expected a kuka_kdl.dynamics.Payload, a mass (kg) or None, "
                            f"got {type(payload).__name__}")
    return payload.mass, payload.com, payload.inertia


def _zeros_like_q(q, value):
    return _np.zeros(_np.shape(q)) if value is None else value


def rne(chain, q, qd=None, qdd=None, payload=None, gravity=GRAVITY, wrench=None):
    """Joint torques by KDL's recursive Newton-Euler (KDL::ChainIdSolver_RNE).

    chain: a kuka_kdl.Chain. q, qd, qdd: (dof,) or (N, dof), all of one shape (qd, qdd None: zeros).
    payload: a Payload (or a mass in kg at the tip origin) fixed to the tip, as one more fixed segment
    (dynamics::withPayload). gravity: in the base frame (m/s^2). wrench: (fx, fy, fz, mx, my, mz), the
    force (N) and moment about the tip origin (N m) the environment exerts on the tip (or payload)
    body, in tip-frame coordinates (KDL's f_ext), (6,) or one per row (N, 6).
    Returns tau, float64 of the shape of q. Rows are computed with the GIL released.
    Raises TypeError for non-numeric input and ValueError (naming the argument) for wrong shapes.
    """
    m, c, i = _payload_args(payload)
    _warn_massless(chain)
    return _c.rne(chain, q, _zeros_like_q(q, qd), _zeros_like_q(q, qdd), m, c, i, gravity, wrench)


class LagrangeEuler:
    """The Lagrange-Euler terms of one state (or of N states: a leading axis N on every array).

    mass_matrix D(q) (dof, dof); coriolis h(q, qd) (dof,); gravity c(q) (dof,); tau = D qdd + h + c
    (- J^T F with a wrench); potential_energy (J, a float); coriolis_tensor H (dof, dof, dof) with
    h_i = qd^T H[i] qd, or None when not asked for.
    """

    __slots__ = ("mass_matrix", "coriolis", "gravity", "tau", "potential_energy", "coriolis_tensor")

    def __init__(self, terms):
        self.mass_matrix = terms["mass_matrix"]
        self.coriolis = terms["coriolis"]
        self.gravity = terms["gravity"]
        self.tau = terms["tau"]
        e = terms["potential_energy"]
        self.potential_energy = float(e) if e.ndim == 0 else e
        self.coriolis_tensor = terms.get("coriolis_tensor")

    def __repr__(self):
        def a(x):
            return _np.array2string(x, precision=6, separator=", ", prefix="  ", max_line_width=120)
        s = (f"LagrangeEuler(\n  mass_matrix={a(self.mass_matrix)},\n  coriolis={a(self.coriolis)},\n"
             f"  gravity={a(self.gravity)},\n  tau={a(self.tau)},\n  potential_energy={self.potential_energy!r}")
        if self.coriolis_tensor is not None:
            s += f",\n  coriolis_tensor=<array of shape {self.coriolis_tensor.shape}>"
        return s + ")"


def lagrange_euler(chain, q, qd=None, qdd=None, payload=None, gravity=GRAVITY, wrench=None,
                   coriolis_tensor=False):
    """The Lagrange-Euler trace model (Fu, Gonzalez & Lee; dynamics::LagrangeEuler) at q, qd, qdd.

    Arguments as for rne (qd, qdd None: zeros, so tau is then the gravity torques c).
    coriolis_tensor: also compute the H tensor (O(dof^4)). Returns a LagrangeEuler.
    """
    m, c, i = _payload_args(payload)
    _warn_massless(chain)
    return LagrangeEuler(_c.lagrange_euler(chain, q, _zeros_like_q(q, qd), _zeros_like_q(q, qdd), m, c, i, gravity,
                                           wrench, bool(coriolis_tensor)))


def mass_matrix(chain, q, payload=None):
    """D(q) of the Lagrange-Euler model: (dof, dof), or (N, dof, dof) for q of shape (N, dof)."""
    return lagrange_euler(chain, q, payload=payload).mass_matrix


def gravity_torques(chain, q, payload=None, gravity=GRAVITY):
    """c(q): the torques that hold the chain still at q (Lagrange-Euler); the shape of q."""
    return lagrange_euler(chain, q, payload=payload, gravity=gravity).gravity


def kdl_dynparam(chain, q, qd=None, payload=None, gravity=GRAVITY):
    """KDL::ChainDynParam's terms: a dict of mass_matrix, coriolis (the torques, not a matrix) and gravity."""
    m, c, i = _payload_args(payload)
    _warn_massless(chain)
    return _c.kdl_dynparam(chain, q, _zeros_like_q(q, qd), m, c, i, gravity)
