"""kuka_kdl.dynamics against the C++ library and the CLI: KDL's RNE equals the Lagrange-Euler model (they
share no code), both equal `kuka-kdl dynamics --json`, a payload and a wrench change the torques as statics
says, bad input is a clear TypeError/ValueError, NaN propagates, the GIL is released, nothing leaks."""
import gc
import os
import sys
import warnings

import numpy as np
import pytest

import kuka_kdl
from kuka_kdl import dynamics

from conftest import traced_growth
from support import THIRD_PARTY_DIR, cli, cli_json, runs_without_gil, source_model

MODELS = ("kr16ks", "kr6")


@pytest.fixture(scope="module", params=MODELS)
def chain(request):
    return kuka_kdl.load_model(request.param).chain("base_link", "flange")


@pytest.fixture(scope="module")
def kr16():
    return kuka_kdl.load_model("kr16ks").chain("base_link", "flange")


def random_states(chain, n, seed):
    rng = np.random.default_rng(seed)
    lo = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    q = rng.uniform(lo, hi, size=(n, chain.dof))
    qd = rng.uniform(-1, 1, size=(n, chain.dof)) * np.minimum(chain.velocity, 5)
    qdd = rng.uniform(-5, 5, size=(n, chain.dof))
    return q, qd, qdd


TORCH = dynamics.Payload(4.0, com=(0.02, -0.01, 0.12), inertia=(0.03, 0.04, 0.02, 0.001, -0.002, 0.003))


def rel_err(a, b):
    return np.max(np.abs(a - b)) / max(1e-12, np.max(np.abs(b)))


@pytest.mark.parametrize("payload", [None, TORCH])
def test_rne_equals_lagrange_euler(chain, payload):
    q, qd, qdd = random_states(chain, 200, 20261215)
    tau = dynamics.rne(chain, q, qd, qdd, payload=payload)
    le = dynamics.lagrange_euler(chain, q, qd, qdd, payload=payload)
    assert tau.shape == (200, chain.dof) and tau.dtype == np.float64
    for k in range(len(q)):
        assert rel_err(le.tau[k], tau[k]) < 1e-9
    # tau = D qdd + h + c
    rebuilt = np.einsum("nij,nj->ni", le.mass_matrix, qdd) + le.coriolis + le.gravity
    assert np.max(np.abs(rebuilt - le.tau)) < 1e-9 * np.max(np.abs(le.tau))


def test_batch_rows_equal_single_calls(kr16):
    q, qd, qdd = random_states(kr16, 7, 1)
    tau = dynamics.rne(kr16, q, qd, qdd, payload=TORCH)
    le = dynamics.lagrange_euler(kr16, q, qd, qdd, payload=TORCH, coriolis_tensor=True)
    for k in range(7):
        assert np.array_equal(dynamics.rne(kr16, q[k], qd[k], qdd[k], payload=TORCH), tau[k])
        one = dynamics.lagrange_euler(kr16, q[k], qd[k], qdd[k], payload=TORCH, coriolis_tensor=True)
        assert one.mass_matrix.shape == (6, 6) and one.coriolis_tensor.shape == (6, 6, 6)
        assert isinstance(one.potential_energy, float)
        assert np.array_equal(one.mass_matrix, le.mass_matrix[k])
        assert np.array_equal(one.tau, le.tau[k])
        assert one.potential_energy == le.potential_energy[k]
        # h_i = qd^T H_i qd
        assert np.allclose(np.einsum("ikm,k,m->i", one.coriolis_tensor, qd[k], qd[k]), one.coriolis,
                           rtol=1e-9, atol=1e-9)


def test_lagrange_euler_matches_kdl_dynparam(chain):
    q, qd, _ = random_states(chain, 20, 2)
    le = dynamics.lagrange_euler(chain, q, qd, payload=TORCH)
    kdl = dynamics.kdl_dynparam(chain, q, qd, payload=TORCH)
    assert rel_err(le.mass_matrix, kdl["mass_matrix"]) < 1e-9
    assert rel_err(le.gravity, kdl["gravity"]) < 1e-9
    assert rel_err(le.coriolis, kdl["coriolis"]) < 1e-9
    # symmetric, positive definite
    assert np.allclose(le.mass_matrix, np.swapaxes(le.mass_matrix, 1, 2), rtol=0, atol=1e-12)
    assert np.all(np.linalg.eigvalsh(le.mass_matrix) > 0)
    assert np.array_equal(dynamics.mass_matrix(chain, q, payload=TORCH), le.mass_matrix)
    assert np.array_equal(dynamics.gravity_torques(chain, q, payload=TORCH), le.gravity)


@pytest.mark.parametrize("model", MODELS)
def test_equals_cli(model):
    chain = kuka_kdl.load_model(model).chain("base_link", "flange")
    q, qd, qdd = random_states(chain, 3, 3)
    for k, payload in enumerate([None, dynamics.Payload(6.5, com=(0.01, 0.02, 0.15)), dynamics.Payload(0)]):
        args = [source_model(model), "--json", "--joints=" + ",".join(map(repr, q[k].tolist())),
                "--qd=" + ",".join(map(repr, qd[k].tolist())), "--qdd=" + ",".join(map(repr, qdd[k].tolist()))]
        if payload is not None:
            args += [f"--payload={payload.mass!r}", "--payload-cog=" + ",".join(map(repr, payload.com.tolist()))]
        _, j, _ = cli_json("dynamics", *args, check=0)
        assert j["joint_names"] == chain.joint_names
        tau = dynamics.rne(chain, q[k], qd[k], qdd[k], payload=payload)
        le = dynamics.lagrange_euler(chain, q[k], qd[k], qdd[k], payload=payload)
        kdl = dynamics.kdl_dynparam(chain, q[k], qd[k], payload=payload)
        # the same C++ on the same doubles: equal to the last bit
        assert tau.tolist() == j["tau_rne"]
        assert le.tau.tolist() == j["tau_lagrange"]
        assert le.mass_matrix.tolist() == j["mass_matrix"]
        assert le.coriolis.tolist() == j["coriolis"]
        assert le.gravity.tolist() == j["gravity"]
        assert kdl["coriolis"].tolist() == j["kdl"]["coriolis"]
        assert kdl["gravity"].tolist() == j["kdl"]["gravity"]
        assert rel_err(le.tau, tau) <= max(j["max_rel_diff"] * 1.0001, 1e-15)


def com_jacobian(chain, q, com):
    """The linear Jacobian of a point fixed in the tip frame (base coordinates), from FK and the tip's
    geometric Jacobian."""
    f = chain.fk(q)
    j = chain.jacobian(q)
    r = f[:3, :3] @ np.asarray(com)
    return j[:3] + np.cross(j[3:].T, r).T  # v_c = v + w x r


def test_static_payload_torques_are_statics(chain):
    """A point mass m at c (tip frame) held still: the extra torques are J_c^T (0, 0, m g)."""
    q, _, _ = random_states(chain, 10, 4)
    zero = np.zeros(chain.dof)
    m, c = 7.25, (0.05, -0.03, 0.2)
    p = dynamics.Payload(m, com=c)
    for qk in q:
        extra = dynamics.rne(chain, qk, zero, zero, payload=p) - dynamics.rne(chain, qk, zero, zero)
        expected = com_jacobian(chain, qk, c).T @ np.array([0, 0, m * 9.81])
        assert np.allclose(extra, expected, rtol=1e-9, atol=1e-9 * m * 9.81)
        # A1 is vertical: gravity never loads it
        assert abs(extra[0]) < 1e-9 * m * 9.81
        le_extra = dynamics.gravity_torques(chain, qk, payload=p) - dynamics.gravity_torques(chain, qk)
        assert np.allclose(le_extra, expected, rtol=1e-9, atol=1e-9 * m * 9.81)


def test_payload_inertia_matters_only_in_motion(kr16):
    q, qd, qdd = random_states(kr16, 5, 5)
    point = dynamics.Payload(4.0, com=TORCH.com)
    zero = np.zeros_like(q)
    assert np.allclose(dynamics.rne(kr16, q, zero, zero, payload=point),
                       dynamics.rne(kr16, q, zero, zero, payload=TORCH), rtol=1e-12, atol=1e-12)
    assert not np.allclose(dynamics.rne(kr16, q, qd, qdd, payload=point),
                           dynamics.rne(kr16, q, qd, qdd, payload=TORCH), rtol=1e-6, atol=1e-6)
    # a mass given as a number is a point mass at the tip origin
    assert np.array_equal(dynamics.rne(kr16, q, qd, qdd, payload=3.0),
                          dynamics.rne(kr16, q, qd, qdd, payload=dynamics.Payload(3.0)))


def test_payload_inertia_is_about_its_com(chain):
    """Only A6 accelerating, no gravity, at rest: the payload adds (a^T (R I R^T + m [|r|^2 E - r r^T]) a) qdd6 to
    A6's torque (a: A6's axis, r = R com: the com's offset from the flange origin, which is on that axis)."""
    q, _, _ = random_states(chain, 4, 13)
    p = TORCH
    zero = np.zeros(chain.dof)
    qdd = np.zeros(chain.dof)
    qdd[-1] = 2.5
    for qk in q:
        j = chain.jacobian(qk)
        assert np.allclose(j[:3, -1], 0, atol=1e-12)  # the flange origin is on A6's axis
        a = j[3:, -1]
        rot = chain.fk(qk)[:3, :3]
        r = rot @ p.com
        inertia = rot @ p.inertia @ rot.T + p.mass * (r @ r * np.eye(3) - np.outer(r, r))
        extra = (dynamics.rne(chain, qk, zero, qdd, payload=p, gravity=(0, 0, 0))
                 - dynamics.rne(chain, qk, zero, qdd, gravity=(0, 0, 0)))
        assert extra[-1] == pytest.approx(a @ inertia @ a * qdd[-1], rel=1e-9)


def test_wrench_is_minus_jacobian_transpose(chain):
    """Without gravity and motion, a wrench F on the tip (tip coordinates, KDL's f_ext) costs -J^T F."""
    q, qd, qdd = random_states(chain, 5, 6)
    zero = np.zeros(chain.dof)
    w = np.array([10.0, -20.0, 30.0, 1.0, 2.0, -3.0])
    for qk in q:
        tau = dynamics.rne(chain, qk, zero, zero, gravity=(0, 0, 0), wrench=w)
        r = chain.fk(qk)[:3, :3]
        base = np.concatenate([r @ w[:3], r @ w[3:]])
        assert np.allclose(tau, -chain.jacobian(qk).T @ base, rtol=1e-9, atol=1e-9)
    # RNE and Lagrange-Euler agree with a wrench, per row
    ws = np.random.default_rng(7).normal(size=(5, 6)) * 50
    tau = dynamics.rne(chain, q, qd, qdd, payload=TORCH, wrench=ws)
    le = dynamics.lagrange_euler(chain, q, qd, qdd, payload=TORCH, wrench=ws)
    assert rel_err(le.tau, tau) < 1e-9
    assert np.array_equal(tau[2], dynamics.rne(chain, q[2], qd[2], qdd[2], payload=TORCH, wrench=ws[2]))


def test_gravity_argument(kr16):
    q, _, _ = random_states(kr16, 3, 8)
    zero = np.zeros_like(q)
    assert dynamics.GRAVITY == (0.0, 0.0, -9.81)
    assert np.array_equal(dynamics.rne(kr16, q, zero, zero), dynamics.rne(kr16, q, zero, zero, gravity=(0, 0, -9.81)))
    assert np.all(dynamics.rne(kr16, q, zero, zero, gravity=[0, 0, 0]) == 0)
    assert np.allclose(dynamics.rne(kr16, q, zero, zero, gravity=(0, 0, -19.62)),
                       2 * dynamics.rne(kr16, q, zero, zero), rtol=1e-12, atol=1e-12)


def test_array_layouts_and_dtypes(kr16):
    q, qd, qdd = random_states(kr16, 6, 9)
    ref = dynamics.rne(kr16, q, qd, qdd)
    wide = np.zeros((6, 12))
    wide[:, ::2] = q
    assert not wide[:, ::2].flags.c_contiguous
    assert np.array_equal(dynamics.rne(kr16, wide[:, ::2], qd, qdd), ref)
    assert np.array_equal(dynamics.rne(kr16, np.asfortranarray(q), np.asfortranarray(qd), qdd), ref)
    assert np.array_equal(dynamics.rne(kr16, q[::-1], qd[::-1], qdd[::-1]), ref[::-1])
    assert np.array_equal(dynamics.rne(kr16, q.tolist(), qd.tolist(), qdd.tolist()), ref)
    f32 = dynamics.rne(kr16, q.astype(np.float32), qd, qdd)
    assert f32.dtype == np.float64 and np.allclose(f32, ref, rtol=1e-4, atol=1e-3)
    assert dynamics.rne(kr16, np.zeros(6, dtype=int), [0] * 6, [0] * 6).dtype == np.float64
    empty = dynamics.rne(kr16, np.zeros((0, 6)), np.zeros((0, 6)), np.zeros((0, 6)))
    assert empty.shape == (0, 6)
    # the inputs are not modified and the result is a fresh writable array
    q0 = q.copy()
    out = dynamics.rne(kr16, q, qd, qdd)
    assert np.array_equal(q, q0) and out.flags.writeable and out.flags.c_contiguous


@pytest.mark.parametrize("fn", ["rne", "lagrange_euler"])
def test_wrong_shapes_name_the_argument(kr16, fn):
    f = getattr(dynamics, fn)
    z = np.zeros(6)
    with pytest.raises(ValueError, match=r"q: expected 6 joint values"):
        f(kr16, np.zeros(5), z, z)
    with pytest.raises(ValueError, match=r"q: expected 6"):
        f(kr16, np.zeros((2, 3, 6)), z, z)
    with pytest.raises(ValueError, match=r"qd: expected the shape of q"):
        f(kr16, np.zeros((3, 6)), np.zeros((2, 6)), np.zeros((3, 6)))
    with pytest.raises(ValueError, match=r"qdd: expected the shape of q"):
        f(kr16, np.zeros((3, 6)), np.zeros((3, 6)), z)
    with pytest.raises(ValueError, match=r"qd: expected 6"):
        f(kr16, z, np.zeros(7), z)
    with pytest.raises(ValueError, match=r"wrench: expected"):
        f(kr16, z, z, z, wrench=np.zeros(5))
    with pytest.raises(ValueError, match=r"wrench: expected"):
        f(kr16, np.zeros((3, 6)), np.zeros((3, 6)), np.zeros((3, 6)), wrench=np.zeros((2, 6)))
    with pytest.raises(ValueError, match=r"gravity: expected 3 values"):
        f(kr16, z, z, z, gravity=(0, -9.81))
    with pytest.raises(TypeError, match=r"q: expected an array of numbers"):
        f(kr16, "0,0,0,0,0,0", z, z)
    with pytest.raises(TypeError, match=r"qd: expected an array of numbers"):
        f(kr16, z, ["a"] * 6, z)
    with pytest.raises(TypeError):
        f("not a chain", z, z, z)
    with pytest.raises(TypeError, match="payload"):
        f(kr16, z, z, z, payload="4 kg")


def test_payload_validation():
    with pytest.raises(ValueError, match="mass"):
        dynamics.Payload(-1)
    with pytest.raises(ValueError, match="mass"):
        dynamics.Payload(float("nan"))
    with pytest.raises(TypeError, match="mass"):
        dynamics.Payload("4")
    with pytest.raises(ValueError, match="com"):
        dynamics.Payload(1, com=(0, 0))
    with pytest.raises(TypeError, match="com"):
        dynamics.Payload(1, com=None)
    with pytest.raises(ValueError, match="inertia"):
        dynamics.Payload(1, inertia=np.zeros((2, 2)))
    with pytest.raises(ValueError, match="symmetric"):
        dynamics.Payload(1, inertia=[[1, 2, 0], [0, 1, 0], [0, 0, 1]])
    p = dynamics.Payload(2, com=[0, 0, 0.1], inertia=(2, 2, 3, 0.1, 0.2, 0.3))
    assert p.inertia.tolist() == [[2, 0.1, 0.2], [0.1, 2, 0.3], [0.2, 0.3, 3]]
    assert p == dynamics.Payload(2.0, (0, 0, 0.1), p.inertia)
    assert "mass=2.0" in repr(p) and "0.1" in repr(p)
    with pytest.raises(ValueError):
        p.com[0] = 1  # read-only


def test_payload_inertia_must_be_physical(kr16):
    """A negative-definite or indefinite inertia, or principal moments that break I1 + I2 >= I3, is no rigid
    body: Payload refuses it (dynamics::checkPayload), and so does every function given the arrays."""
    z = np.zeros(6)
    for inertia, message in ((-np.eye(3), "positive semi-definite"),
                             ((0.1, 0.1, 0.1, 0.2, 0.0, 0.0), "positive semi-definite"),
                             (np.diag([1.0, 1.0, 3.0]), "triangle inequality")):
        with pytest.raises(ValueError, match="Payload: the .*" + message):
            dynamics.Payload(1.0, inertia=inertia)
    with pytest.raises(ValueError, match=r"rne: payload: the rotational inertia .* \(principal moments -1, -1, -1"):
        dynamics._c.rne(kr16, z, z, z, 1.0, np.zeros(3), -np.eye(3), dynamics.GRAVITY, None)
    with pytest.raises(ValueError, match="lagrange_euler: payload: the principal moments"):
        dynamics._c.lagrange_euler(kr16, z, z, z, 1.0, np.zeros(3), np.diag([1.0, 1, 3]), dynamics.GRAVITY, None,
                                   False)
    # A point mass and a flat disc (I1 + I2 = I3) are physical.
    assert dynamics.Payload(3.0, com=(0.1, 0.2, 0.3)).mass == 3.0
    assert dynamics.rne(kr16, z, payload=dynamics.Payload(1.0, inertia=np.diag([0.5, 0.5, 1.0]))).shape == (6,)


def test_nan_propagates(kr16):
    z = np.zeros(6)
    q = np.array([0.1, np.nan, 0.2, 0.0, 0.3, 0.0])
    tau = dynamics.rne(kr16, q, z, z)
    assert tau.shape == (6,) and np.isnan(tau).any()
    le = dynamics.lagrange_euler(kr16, q, z, z)
    assert np.isnan(le.tau).any() and np.isnan(le.mass_matrix).any()
    qs = np.zeros((3, 6))
    qs[1, 2] = np.nan
    tau = dynamics.rne(kr16, qs, np.zeros((3, 6)), np.zeros((3, 6)))
    assert np.isfinite(tau[0]).all() and np.isfinite(tau[2]).all() and np.isnan(tau[1]).any()


def test_repr_shows_values(kr16):
    le = dynamics.lagrange_euler(kr16, np.zeros(6))
    r = repr(le)
    assert r.startswith("LagrangeEuler(") and "mass_matrix=" in r and "gravity=" in r
    assert f"{le.gravity[1]:.6f}"[:6] in r


def test_rne_releases_the_gil(kr16):
    n = 50000
    while True:
        q, qd, qdd = random_states(kr16, n, 10)
        inside, seconds, tau = runs_without_gil(lambda: dynamics.rne(kr16, q, qd, qdd, payload=TORCH))
        if seconds >= 0.2 or n >= 3_200_000:
            break
        n *= 2
    assert tau.shape == (n, 6)
    assert seconds >= 0.2, "the batch was too fast to tell"
    assert inside >= 5, f"the other thread did not run during the {seconds:.2f} s call"


def test_lagrange_euler_releases_the_gil(kr16):
    n = 3000
    while True:
        q, qd, qdd = random_states(kr16, n, 11)
        inside, seconds, _ = runs_without_gil(lambda: dynamics.lagrange_euler(kr16, q, qd, qdd))
        if seconds >= 0.2 or n >= 100_000:
            break
        n *= 2
    assert seconds >= 0.2, "the batch was too fast to tell"
    assert inside >= 5, f"the other thread did not run during the {seconds:.2f} s call"


def test_no_leak_over_many_calls(kr16):
    q, qd, qdd = (np.ascontiguousarray(a[0]) for a in random_states(kr16, 1, 12))
    gc.collect()  # the garbage of earlier tests may hold the chain
    counts = [sys.getrefcount(x) for x in (kr16, q, qd, qdd)]

    def calls(k):
        for _ in range(k):
            dynamics.rne(kr16, q, qd, qdd, payload=TORCH)

    calls(2000)
    grown = traced_growth(calls, 100_000)
    assert grown < 100_000, f"{grown} bytes more after 1e5 calls"
    assert [sys.getrefcount(x) for x in (kr16, q, qd, qdd)] == counts


def test_threads_share_a_chain(kr16):
    """Batches on one chain from several threads at once give the sequential results (each call computes on
    its own copy of the KDL chain)."""
    import threading
    states = [random_states(kr16, 20000, 100 + k) for k in range(4)]
    expected = [dynamics.rne(kr16, *s, payload=TORCH) for s in states]
    expected_le = dynamics.lagrange_euler(kr16, *random_states(kr16, 300, 99)).tau
    got = [None] * 4
    got_le = [None] * 2

    def work(k):
        got[k] = dynamics.rne(kr16, *states[k], payload=TORCH)

    def work_le(k):
        got_le[k] = dynamics.lagrange_euler(kr16, *random_states(kr16, 300, 99)).tau

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    threads += [threading.Thread(target=work_le, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for k in range(3):  # the main thread uses the chain meanwhile (FK with the GIL)
        kr16.fk(states[0][0][:100])
    for t in threads:
        t.join()
    for k in range(4):
        assert np.array_equal(got[k], expected[k])
    for k in range(2):
        assert np.array_equal(got_le[k], expected_le)


@pytest.mark.parametrize("fn", ["rne", "lagrange_euler", "kdl_dynparam"])
def test_odd_inputs_raise_cleanly(kr16, fn):
    """Any shape or type of q: a result, a TypeError or a ValueError; never a crash."""
    f = getattr(dynamics, fn)
    odd = [np.zeros(()), np.zeros(0), np.zeros((6, 1)), np.zeros((1, 6, 1)), np.zeros((2, 7)), np.zeros((0, 5)),
           np.array(["a"] * 6), np.array([None] * 6), np.ones(6, dtype=bool), [[0] * 6, [0] * 5], {"q": 1}, 3.0,
           b"\x00" * 48, np.zeros(12)[::2], np.zeros((6, 6)).T[0], np.full(6, np.inf)]
    for q in odd:
        try:
            out = f(kr16, q)
        except (TypeError, ValueError):
            continue
        tau = out if isinstance(out, np.ndarray) else (out.tau if hasattr(out, "tau") else out["gravity"])
        assert tau.shape[-1] == 6


def test_stub_matches_the_module():
    from support import stub_mismatches
    assert stub_mismatches(kuka_kdl.dynamics) == []


# ---------------------------------------------------------------- a massless model (issue 27 part 6)

THIRD_PARTY = os.path.join(THIRD_PARTY_DIR, "kuka_kr6r900_2.urdf")


def test_a_massless_chain_warns_with_the_cli_text_and_its_torques_are_zeros():
    chain = kuka_kdl.load_model(THIRD_PARTY).chain("base_link", "flange")
    q = [0.1, -1.2, 1.4, 0.3, 0.6, -0.2]
    assert issubclass(dynamics.MasslessWarning, RuntimeWarning)
    with pytest.warns(dynamics.MasslessWarning, match="no link that a joint moves has mass") as caught:
        tau = dynamics.rne(chain, q, qd=np.ones(6))
    assert np.all(tau == 0)
    assert len(caught) == 1 and caught[0].filename == __file__  # attributed to the caller, not the package
    _, _, err = cli("dynamics", THIRD_PARTY, "--joints", ",".join(map(str, q)), check=0)
    assert err == f"kuka-kdl dynamics: warning: {caught[0].message}\n"
    for call in (lambda: dynamics.lagrange_euler(chain, q), lambda: dynamics.mass_matrix(chain, q),
                 lambda: dynamics.gravity_torques(chain, q), lambda: dynamics.kdl_dynparam(chain, q)):
        with pytest.warns(dynamics.MasslessWarning) as one:
            call()
        assert len(one) == 1 and one[0].filename == __file__
    # a payload's torques alone, still with the warning
    with pytest.warns(dynamics.MasslessWarning):
        assert np.abs(dynamics.rne(chain, q, payload=5.0)).sum() > 1


def test_the_shipped_models_and_a_partly_massless_one(chain, tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("error", dynamics.MasslessWarning)  # none: it would raise
        dynamics.rne(chain, np.zeros(6))
        dynamics.lagrange_euler(chain, np.zeros(6))
    text = open(source_model("kr6"), encoding="utf-8").read()
    begin = text.index("<inertial>", text.index('<link name="link_2">'))
    partial = tmp_path / "kr6_partial.urdf"
    partial.write_text(text[:begin] + text[text.index("</inertial>", begin) + len("</inertial>"):], encoding="utf-8")
    c = kuka_kdl.load_model(str(partial)).chain("base_link", "flange")
    with warnings.catch_warnings():
        warnings.simplefilter("error", dynamics.MasslessWarning)
        with pytest.raises(dynamics.MasslessWarning, match=r"1 of 6 links .* \(link_2\).*massless_moving_link"):
            dynamics.rne(c, np.zeros(6))
