"""kuka_kdl.IkSolver against the CLI (kuka-kdl ik --all --json), FK round trips, and the batch path."""
import gc
import sys
import threading
import time
import warnings

import numpy as np
import pytest

import kuka_kdl
from conftest import child_ok, interrupt_delay, random_q, rss_bytes, rss_grew_less_than, run_child

ANALYTIC = ("opw", "paul", "quadratic")


def frame_text(t):
    return ",".join(repr(float(v)) for v in t.reshape(-1))


def test_solver_names_and_codes():
    assert kuka_kdl.ik_solver_names() == ["opw", "paul", "quadratic", "kdl-nr-jl", "kdl-lma"]
    S = kuka_kdl.IkSolver
    assert (S.E_NOERROR, S.E_OUT_OF_REACH, S.E_NO_SOLUTION_IN_LIMITS, S.E_NON_FINITE_INPUT) == (0, -101, -102, -104)
    assert S.W_WRIST_SINGULAR == 101 and S.E_INVALID_TARGET == -105


@pytest.mark.parametrize("method", ANALYTIC)
def test_solve_all_equals_cli(robot, cli, rng, method):
    name, path, chain = robot
    solver = kuka_kdl.IkSolver(chain, method)
    for q in random_q(chain, rng, 3):
        t = chain.fk(q)
        r = solver.solve_all(t)
        out = cli("ik", path, "--solver", method, "--frame", frame_text(t), "--all", "--json")
        assert r.code == out["error_code"] and solver.str_error(r.code) == out["message"]
        listed = {s["branch"]: s for s in out["solutions"]}
        assert set(listed) == set(np.flatnonzero(r.valid))
        for b, s in listed.items():
            np.testing.assert_allclose(r.q[b], s["q"], rtol=0, atol=1e-12)
            assert (r.status[b], r.turn[b], bool(r.in_limits[b])) == (s["status"], s["turn"], s["in_limits"])


@pytest.mark.parametrize("method", ANALYTIC + ("kdl-nr-jl",))
def test_solve_round_trip(robot, rng, method):
    _, _, chain = robot
    solver = kuka_kdl.IkSolver(chain, method)
    for q in random_q(chain, rng, 20):
        t = chain.fk(q)
        seed = q + 0.02 if method.startswith("kdl") else q
        qs, code = solver.solve(t, seed)
        assert code >= 0, solver.str_error(code)
        # (KDL's NR_JL stops at its own convergence test, within ~1e-6 of the target)
        np.testing.assert_allclose(chain.fk(qs), t, atol=1e-6 if method.startswith("kdl") else 1e-9)
        if not method.startswith("kdl"):
            np.testing.assert_allclose(qs, q, atol=1e-9)  # the seed's own branch


def test_unpacking_status_turn_and_the_controller_pick(kr16ks, rng):
    solver = kuka_kdl.IkSolver(kr16ks)
    for q in random_q(kr16ks, rng, 20):
        qq, valid, status, turn, in_limits, code = solver.solve_all(kr16ks.fk(q))
        assert qq.shape == (8, 6) and valid.dtype == np.bool_ and status.dtype == np.uint8
        assert np.isnan(qq[~valid]).all()
        for b in np.flatnonzero(valid):
            assert solver.status_turn(qq[b]) == (status[b], turn[b])
            assert kuka_kdl.kuka_turn(qq[b]) == turn[b]
        s, t = solver.status_turn(q)
        qp, c = solver.solve_status_turn(kr16ks.fk(q), s, t)
        assert c >= 0 and solver.status_turn(qp) == (s, t)
        np.testing.assert_allclose(kr16ks.fk(qp), kr16ks.fk(q), atol=1e-9)


def test_errors_and_bad_input(kr16ks):
    solver = kuka_kdl.IkSolver(kr16ks)
    far = np.eye(4)
    far[0, 3] = 10.0
    q, code = solver.solve(far)
    assert code == kuka_kdl.IkSolver.E_OUT_OF_REACH and np.isnan(q).all()
    assert solver.solve(np.full((4, 4), np.nan))[1] == kuka_kdl.IkSolver.E_NON_FINITE_INPUT
    assert solver.solve_all(np.full((4, 4), np.nan)).code == kuka_kdl.IkSolver.E_NON_FINITE_INPUT
    mirror = np.diag([1.0, 1.0, -1.0, 1.0])
    assert solver.solve(mirror)[1] == kuka_kdl.IkSolver.E_INVALID_TARGET
    with pytest.raises(ValueError, match=r"expected a 4x4 homogeneous matrix .* got shape \(3, 3\)"):
        solver.solve(np.eye(3))
    with pytest.raises(ValueError, match=r"solve: seed: expected 6 joint values"):
        solver.solve(np.eye(4), np.zeros(7))
    with pytest.raises(TypeError, match="expected an array of numbers"):
        solver.solve_all("target")
    with pytest.raises(ValueError, match="unknown method 'ikfast'"):
        kuka_kdl.IkSolver(kr16ks, "ikfast")
    with pytest.raises(ValueError, match="metric 'l1'"):
        kuka_kdl.IkSolver(kr16ks, "opw", metric="l1")
    with pytest.raises(TypeError, match="numeric solvers"):
        kuka_kdl.IkSolver(kr16ks, "kdl-lma").solve_all(np.eye(4))
    with pytest.raises(ValueError, match=r"solve_status_turn: status: must be in 0\.\.7, got 9"):
        solver.solve_status_turn(np.eye(4), 9, 0)
    with pytest.raises(kuka_kdl.IkSolverError) as e:
        kuka_kdl.IkSolver(kuka_kdl.load_model("kr16ks").chain("base_link", "link_3"))
    assert e.value.code == kuka_kdl.IkSolver.E_NOT_OPW_CHAIN and e.value.property == "six_revolute_joints"


@pytest.mark.parametrize("method", ANALYTIC)
def test_stacks_equal_one_target_calls(kr16ks, rng, method):
    solver = kuka_kdl.IkSolver(kr16ks, method)
    q = random_q(kr16ks, rng, 300, shrink=1.05)  # some outside the limits
    t = kr16ks.fk(q)
    t[::37, 0, 3] += 5.0  # some out of reach
    r = solver.solve_all(t, threads=2)
    assert r.q.shape == (300, 8, 6) and r.code.shape == (300,) and r.valid.shape == (300, 8)
    qn, codes = solver.solve(t, q, threads=2)
    for i in range(300):
        one = solver.solve_all(t[i])
        assert one.code == r.code[i]
        np.testing.assert_array_equal(one.valid, r.valid[i])
        np.testing.assert_array_equal(one.status, r.status[i])
        np.testing.assert_allclose(one.q, r.q[i], atol=1e-12, equal_nan=True)
        q1, c1 = solver.solve(t[i], q[i])
        assert c1 == codes[i]
        np.testing.assert_allclose(q1, qn[i], atol=1e-12, equal_nan=True)
    assert (r.code == kuka_kdl.IkSolver.E_OUT_OF_REACH).sum() >= 8
    # NaN exactly for the targets with an error code (set after the batch), on 1 and 2 threads.
    for threads in (1, 2):
        qt, ct = solver.solve(t, q, threads=threads)
        assert np.isnan(qt[ct < 0]).all() and not np.isnan(qt[ct >= 0]).any()
        np.testing.assert_array_equal(qt, qn)


def test_stack_options_simd_threads_seeds_out(kr16ks, rng):
    solver = kuka_kdl.IkSolver(kr16ks)
    q = random_q(kr16ks, rng, 1000)
    t = kr16ks.fk(q)
    ref = solver.solve_all(t, simd="scalar")
    assert ref.simd == "scalar" and ref.threads == 1
    for simd in ("sse2", "avx2", "avx512", "automatic"):
        r = solver.solve_all(t, simd=simd, threads=0)
        np.testing.assert_allclose(r.q, ref.q, atol=1e-12, equal_nan=True)
        np.testing.assert_array_equal(r.code, ref.code)
    one_seed, _ = solver.solve(t, q[0])
    per_target, _ = solver.solve(t, q)
    np.testing.assert_allclose(per_target, q, atol=1e-9)
    assert not np.allclose(one_seed, q)
    with pytest.raises(ValueError, match="3 seeds for 1000 targets"):
        solver.solve(t, q[:3])
    with pytest.raises(ValueError, match="simd 'avx1024'"):
        solver.solve_all(t, simd="avx1024")
    reused = solver.solve_all(t, out=ref)
    assert reused.q is ref.q
    with pytest.raises(ValueError, match=r"solve_all: out.q: expected shape \(10, 8, 6\) float64 C-contiguous"):
        solver.solve_all(t[:10], out=ref)
    # non-contiguous stacks are converted
    wide = np.zeros((1000, 4, 8))
    wide[:, :, ::2] = t
    np.testing.assert_allclose(solver.solve_all(wide[:, :, ::2]).q, ref.q, atol=0, equal_nan=True)


def test_progress_and_cancel(kr16ks, rng):
    solver = kuka_kdl.IkSolver(kr16ks)
    t = kr16ks.fk(random_q(kr16ks, rng, 140_000))
    seen = []
    solver.solve_all(t, progress=lambda done, total: seen.append((done, total)))
    assert seen == [(65536, 140000), (131072, 140000), (140000, 140000)]

    def stop(done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        solver.solve(t, progress=stop)
    with pytest.raises(TypeError, match="progress"):
        solver.solve(t, progress=5)


@pytest.mark.parametrize("call", ["solve", "solve_all"])
def test_batch_releases_the_gil(kr16ks, rng, call):
    solver = kuka_kdl.IkSolver(kr16ks)
    t = kr16ks.fk(random_q(kr16ks, rng, 400_000))
    ticks = []
    running = threading.Event()

    def counter():
        running.set()
        while len(ticks) < 100_000 and not done.is_set():
            ticks.append(time.perf_counter())

    done = threading.Event()
    th = threading.Thread(target=counter)
    th.start()
    running.wait()
    start = time.perf_counter()
    getattr(solver, call)(t, threads=1)
    end = time.perf_counter()
    done.set()
    th.join()
    during = [x for x in ticks if start < x < end]
    # With the GIL held for the whole call the other thread could only run at the chunk boundaries.
    assert len(during) > 1000, f"{len(during)} ticks of the other thread during {end - start:.3f} s"


def test_numeric_solver_stack_and_threads(kr16ks, rng):
    solver = kuka_kdl.IkSolver(kr16ks, "kdl-nr-jl")
    q = random_q(kr16ks, rng, 40)
    qs, codes = solver.solve(kr16ks.fk(q), q + 0.01)
    assert (codes >= 0).all()
    np.testing.assert_allclose(kr16ks.fk(qs), kr16ks.fk(q), atol=1e-6)
    results = [None] * 4  # one solver from several Python threads: serialised, never racing

    def work(k):
        results[k] = solver.solve(kr16ks.fk(q), q + 0.01)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    [th.start() for th in threads]
    [th.join() for th in threads]
    for qk, ck in results:
        np.testing.assert_array_equal(ck, codes)
        np.testing.assert_allclose(qk, qs, atol=1e-12)


def test_no_leak_over_many_calls(kr16ks):
    solver = kuka_kdl.IkSolver(kr16ks)
    t = kr16ks.fk(np.array([0.1, -1.2, 1.3, 0.2, 0.4, 0.5]))
    for _ in range(1000):
        tuple(solver.solve_all(t))
    gc.collect()
    refs, rss = sys.getrefcount(t), rss_bytes()
    for _ in range(100_000):
        tuple(solver.solve_all(t))
        solver.solve(t)
    gc.collect()
    assert sys.getrefcount(t) == refs
    assert rss_grew_less_than(rss, 8 << 20), "resident memory grew by more than 8 MiB over 1e5 calls"


def test_options_are_checked_for_one_target_too(kr16ks):
    solver = kuka_kdl.IkSolver(kr16ks)
    with pytest.raises(ValueError, match=r"^solve: threads: must be in 0\.\.256, got 1000$"):
        solver.solve(np.eye(4), threads=1000)
    with pytest.raises(TypeError, match="progress"):
        solver.solve_all(np.eye(4), progress=5)
    with pytest.raises(ValueError, match="only for a stack"):
        solver.solve_all(np.eye(4), out=solver.solve_all(np.tile(np.eye(4), (2, 1, 1))))


def test_int_arguments_name_themselves_and_their_range(kr16ks):
    """Every int argument goes through one check: beyond the C++ type (2**40, 2**70) it says the argument and
    its range instead of pybind11's "incompatible function arguments" or a wrong "must be >= 0"."""
    solver = kuka_kdl.IkSolver(kr16ks)
    t = np.tile(np.eye(4), (2, 1, 1))
    for call, message in ((lambda: solver.solve(t, threads=2 ** 70), r"solve: threads: must be in 0\.\.256, got 2**70"),
                          (lambda: solver.solve_all(t, threads=-1), r"solve_all: threads: must be in 0\.\.256, got -1"),
                          (lambda: solver.solve_status_turn(t, 2, 2 ** 64), r"solve_status_turn: turn: must be in 0\.\.63"),
                          (lambda: solver.str_error(2 ** 40), r"str_error: code: must be in -2147483648\.\.2147483647"),
                          (lambda: kr16ks.fk(np.zeros(6), segment=2 ** 63), r"fk: segment: must be in")):
        with pytest.raises(ValueError, match=message.replace("2**70", str(2 ** 70))):
            call()
    with pytest.raises(TypeError, match="solve: threads: expected an int, got float"):
        solver.solve(t, threads=1.0)
    with pytest.raises(TypeError, match="solve_status_turn: status: expected an int, got bool"):
        solver.solve_status_turn(t, True, 0)
    assert solver.solve(t, threads=np.int64(2))[1].tolist() == solver.solve(t)[1].tolist()


def test_out_is_the_same_object_updated(kr16ks, rng):
    solver = kuka_kdl.IkSolver(kr16ks)
    t = kr16ks.fk(random_q(kr16ks, rng, 100))
    ref = solver.solve_all(t, simd="scalar")
    assert ref.simd == "scalar"
    again = solver.solve_all(t, simd="sse2", out=ref)
    assert again is ref and ref.simd == "sse2"
    with pytest.raises(TypeError, match="out"):
        solver.solve_all(t, out=5)


def test_misaligned_and_odd_dtypes(kr16ks, rng):
    solver = kuka_kdl.IkSolver(kr16ks)
    t = kr16ks.fk(random_q(kr16ks, rng, 50))
    raw = bytearray(t.nbytes + 1)
    odd = np.frombuffer(raw, dtype=np.float64, count=t.size, offset=1).reshape(t.shape)
    odd[...] = t
    assert not odd.flags.aligned and odd.flags.c_contiguous
    np.testing.assert_array_equal(solver.solve_all(odd).q, solver.solve_all(t).q)
    np.testing.assert_array_equal(kr16ks.fk(np.frombuffer(bytearray(49), np.float64, 6, 1)), kr16ks.fk(np.zeros(6)))
    # numpy keeps the ALIGNED flag set when .data is given a buffer at an odd address: read through a copy
    # all the same (UBSan: a misaligned load otherwise)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        stale = t.copy()
        stale.data = memoryview(bytearray(t.nbytes + 1))[1:]
        stale[...] = t
    np.testing.assert_array_equal(solver.solve_all(stale).q, solver.solve_all(t).q)
    for bad in (np.array(["0"] * 6), np.zeros(6, dtype=complex), np.array([object()] * 6)):
        with pytest.raises(TypeError, match="expected an array of numbers"):
            kr16ks.fk(bad)
    with pytest.raises(TypeError, match="expected an array of numbers"):
        kr16ks.fk(["0", "0", "0", "0", "0", "0"])
    np.testing.assert_array_equal(kr16ks.fk(np.zeros(6, dtype=np.float32)), kr16ks.fk(np.zeros(6)))


def test_ctrl_c_stops_a_stack_soon(kr16ks, rng):
    import _thread

    for method, n in (("opw", 3_000_000), ("kdl-nr-jl", 20_000)):
        solver = kuka_kdl.IkSolver(kr16ks, method)
        t = np.tile(kr16ks.fk(random_q(kr16ks, rng)), (n, 1, 1))
        timer = threading.Timer(0.3, _thread.interrupt_main)
        start = time.perf_counter()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            solver.solve(t)
        elapsed = time.perf_counter() - start
        timer.join()
        assert elapsed < 5, f"{method}: Ctrl-C took {elapsed:.1f} s to stop the stack"


def test_one_target_waiting_for_a_numeric_stack_does_not_hold_the_gil(kr16ks, rng):
    solver = kuka_kdl.IkSolver(kr16ks, "kdl-nr-jl")
    q = random_q(kr16ks, rng, 2000)
    t = kr16ks.fk(q)
    worker = threading.Thread(target=solver.solve, args=(t, q + 0.01))
    worker.start()
    time.sleep(0.05)
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    start = time.perf_counter()
    solver.solve(t[0], q[0])  # waits for the stack's lock
    waited = time.perf_counter() - start
    stop.set()
    ticker.join()
    worker.join()
    gaps = np.diff([start] + [x for x in ticks if x >= start])
    assert waited < 0.05 or gaps.max() < max(0.5, waited / 3), f"waited {waited:.2f} s, longest gap {gaps.max():.2f} s"


# The repro: an out= array whose buffer shrank after the result was made (resize without the
# reference check), then overwritten by solve_all: the library wrote past it (glibc aborted). Each array is
# checked at every call, and again before every block is written (a progress callback, or another thread,
# may resize it in between). Run in a child: a crash fails this test instead of killing pytest.
OUT_REPRO = """
import numpy as np, kuka_kdl
chain = kuka_kdl.load_model("kr16ks").chain()
s = kuka_kdl.IkSolver(chain)
T = chain.fk(np.random.default_rng(1).uniform(-1, 1, (3, 6)))
o = s.solve_all(T)
o.q.resize((1, 8, 6), refcheck=False)
try:
    s.solve_all(T, out=o)
    raise SystemExit("no error")
except ValueError as e:
    print(e)
# Resized by the progress callback between two chunks of a large stack: the next write refuses it.
T = np.repeat(T, 70000, axis=0)[:140000]
o = s.solve_all(T)
def shrink(done, total):
    o.status.resize((2, 8), refcheck=False)
try:
    s.solve_all(T, out=o, progress=shrink)
    raise SystemExit("no error")
except ValueError as e:
    print(e)
"""


def test_out_resized_buffer_is_refused_not_overwritten():
    lines = child_ok(run_child(OUT_REPRO)).splitlines()
    assert lines == ["solve_all: out.q: expected shape (3, 8, 6) float64 C-contiguous writable, got (1, 8, 6) float64",
                     "solve_all: out.status: expected shape (140000, 8) uint8 C-contiguous writable, got (2, 8) "
                     "uint8"]


# The workers write into the out= arrays and read the targets without the GIL: another thread that resizes
# one of them meanwhile (refcheck=False) is refused by numpy while a chunk is solved (the batch holds a weak
# reference to each), and between chunks the next check refuses the resized array. Never a crash.
OUT_RACE = """
import threading, numpy as np, kuka_kdl
chain = kuka_kdl.load_model("kr16ks").chain()
s = kuka_kdl.IkSolver(chain)
T = chain.fk(np.random.default_rng(2).uniform(-1, 1, (300000, 6)))
o = s.solve_all(T[:1000].repeat(300, axis=0))
outcome = []
started = threading.Event()  # the first chunk is solved: the next one is under way
def solve():
    try:
        s.solve_all(T, out=o, threads=2, progress=lambda done, total: started.set())
        outcome.append("done")
    except ValueError as e:
        outcome.append("refused")
worker = threading.Thread(target=solve)
worker.start()
started.wait()
refused = resized = 0
while worker.is_alive():
    try:
        o.q.resize((300001, 8, 6), refcheck=False)
        resized += 1
        break
    except ValueError:
        refused += 1
worker.join()
print(outcome[0], refused, resized)
"""


def test_out_resized_by_another_thread_during_a_solve():
    outcome, refused, resized = child_ok(run_child(OUT_RACE, timeout=600)).split()
    # Refused while a chunk is solved (a resize between chunks, in a progress call, is refused by the next
    # chunk's check; after the last one it is the caller's business): no crash, whatever the timing.
    assert outcome in ("done", "refused") and int(refused) > 0, (outcome, refused, resized)


# The fuzz step's Python half: seeded random out= objects (random shapes by resize, reshaped in place, other
# dtypes, zero or negative strides, read-only flags, buffers replaced by another field's or a read-only
# one's or an unaligned one, results of another size) given to solve_all. Each call must either succeed with
# the results of a fresh call (then every array is as it must be) or raise TypeError / ValueError: never
# crash. (numpy's own unsafe mutations, a.data = a.data or resizing an array another one points into, are
# not made: they leave a dangling pointer inside numpy that no callee can see.)
OUT_FUZZ = """
import sys, warnings
import numpy as np, kuka_kdl
rng = np.random.default_rng(int(sys.argv[1]) if len(sys.argv) > 1 else 20261224)
chain = kuka_kdl.load_model("kr16ks").chain()
s = kuka_kdl.IkSolver(chain)
FIELDS = ("q", "valid", "in_limits", "status", "turn", "singular", "code")
DTYPES = (np.float64, np.float32, np.int32, np.int64, np.uint8, np.int8, np.bool_, np.float16)
targets = {n: chain.fk(rng.uniform(-2, 2, (n, 6))) for n in range(1, 6)}
ref = {n: s.solve_all(t) for n, t in targets.items()}

def mutate(o):
    a = getattr(o, FIELDS[rng.integers(len(FIELDS))])
    k = rng.integers(8)
    if k == 0:
        a.resize(tuple(int(v) for v in rng.integers(0, 7, rng.integers(1, 4))), refcheck=False)
    elif k == 1:
        a.shape = (a.size,) if rng.integers(2) else a.shape[::-1]
    elif k == 2:
        a.dtype = DTYPES[rng.integers(len(DTYPES))]
    elif k == 3:
        a.strides = tuple(0 if rng.integers(2) else st for st in a.strides)
    elif k == 4:
        a.flags.writeable = False
    elif k == 5:  # (the last mutation: resizing the other array later would leave this one dangling)
        other = getattr(o, FIELDS[rng.integers(len(FIELDS))])
        if other is not a and other.nbytes >= a.nbytes:  # (a.data = a.data would free a's own buffer)
            a.data = other.data
            return True
    elif k == 6:
        a.data = bytes(a.nbytes)  # a read-only buffer
    else:
        a.data = memoryview(bytearray(a.nbytes + 1))[1:]  # writable, at an odd address

counts = {"ok": 0, "TypeError": 0, "ValueError": 0}
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    for i in range(int(sys.argv[2]) if len(sys.argv) > 2 else 3000):
        n = int(rng.integers(1, 6))
        o = s.solve_all(targets[int(rng.integers(1, 6))] if rng.integers(4) == 0 else targets[n])
        for _ in range(int(rng.integers(0, 3))):
            try:
                if mutate(o):
                    break
            except (ValueError, AttributeError, TypeError, BufferError):
                pass  # numpy refused that mutation
        try:
            r = s.solve_all(targets[n], out=o)
        except (TypeError, ValueError) as e:
            counts[type(e).__name__] += 1
            assert str(e).startswith("solve_all: out"), e
            continue
        assert r is o
        want = ref[n]
        for f in FIELDS:
            np.testing.assert_array_equal(getattr(r, f), getattr(want, f))
            assert getattr(r, f).dtype == getattr(want, f).dtype and getattr(r, f).shape == getattr(want, f).shape
        counts["ok"] += 1
print(counts["ok"], counts["TypeError"], counts["ValueError"])
"""


def test_out_fuzz_random_arrays_never_crash():
    ok, type_errors, value_errors = map(int, child_ok(run_child(OUT_FUZZ, timeout=600)).split())
    assert ok > 100 and type_errors > 50 and value_errors > 100, (ok, type_errors, value_errors)


@pytest.mark.parametrize("method", ("kdl-nr-jl", "kdl-lma"))
def test_numeric_solvers_give_the_non_finite_code_for_nan_targets(kr16ks, method):
    """KDL's numeric solvers returned -5 (KDL's E_MAX_ITERATIONS_EXCEEDED) for a NaN target where the
    analytic ones give the documented E_NON_FINITE_INPUT (-104); one target and a stack alike. (The fix is
    in src/ik/factory.cpp, branch i23-numeric.)"""
    solver = kuka_kdl.IkSolver(kr16ks, method)
    bad = np.eye(4)
    bad[0, 3] = np.nan
    q, code = solver.solve(bad)
    assert code == kuka_kdl.IkSolver.E_NON_FINITE_INPUT and np.isnan(q).all()
    stack = np.stack([kr16ks.fk(np.full(6, 0.2)), bad, np.full((4, 4), np.inf)])
    q, codes = solver.solve(stack, np.full(6, 0.2))
    assert codes.tolist()[1:] == [kuka_kdl.IkSolver.E_NON_FINITE_INPUT] * 2 and codes[0] >= 0


def test_ctrl_c_stops_a_long_stack():
    """SIGINT 1 s into a stack of 2e5 targets for KDL's LMA (~1e-4 s each: many seconds) reaches Python
    within 0.5 s (the analytic solvers' chunks are shorter still)."""
    setup = ("import numpy as np\nc = kuka_kdl.load_model('kr16ks').chain()\n"
             "s = kuka_kdl.IkSolver(c, 'kdl-lma')\n"
             "T = np.ascontiguousarray(np.broadcast_to(c.fk(np.full(6, 0.3)), (200000, 4, 4)))")
    delay = interrupt_delay("s.solve(T, np.full(6, 0.29))", setup=setup)
    assert delay < 0.5, f"KeyboardInterrupt {delay:.2f} s after the signal"
