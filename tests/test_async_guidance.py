"""Asynchronous guidance: planning starts at once, the region arrives from a second thread.

The arriving sampler (:mod:`rpnn.planning.arrival`) and the neural planner's two modes
(:attr:`rpnn.guided.Guidance.mode`). A run is deterministic given the sample count at which
the region arrived, so these tests force it (``arrival_samples``) or replay a free run's.
"""

from __future__ import annotations

import threading
import time
from concurrent.futures import Future

import numpy as np
import pytest

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from test_planners import DEFAULT_TERM, case
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.test_planners import DEFAULT_TERM, case
from rpnn.errors import ConfigError, InvalidProblemError
from rpnn.evaluation.bench.harness import RunSettings, run_task
from rpnn.guided import Guidance
from rpnn.oracle import default_region_radius, region_mask, shortest_path
from rpnn.planners import make_planner
from rpnn.planning import RegionSampler, Termination, UniformSampler
from rpnn.planning.arrival import ArrivalLog, ArrivingSampler

LONG = Termination(epsilon=None, max_samples=1500)  # no target: every run draws it all


class _LabelPredictor:
    """Duck-typed predictor whose probabilities are the exact region, after ``delay_s``."""

    load_time_s = 0.5
    backend, precision, threads = "stub", "f32", 1

    def __init__(self, delay_s: float = 0.0, fail: bool = False):
        self.delay_s, self.fail = delay_s, fail
        self.calls = 0
        self.thread = None

    def prepare(self, map_shape, batch=1):
        pass

    def probabilities(self, problems):
        self.calls += 1
        self.thread = threading.current_thread().name
        time.sleep(self.delay_s)
        if self.fail:
            raise InvalidProblemError("the stub network failed")
        out = []
        for p in problems:
            path = shortest_path(p).path_xy
            occ = p.map.occupancy
            out.append(region_mask(occ, path, default_region_radius(occ.shape)).astype(np.float32))
        return np.stack(out)


def _solve(guidance, name="wall-gap", seed=3, term=LONG, planner="rpnn-rrt-star"):
    c = case(name)
    built = make_planner(planner, guidance=guidance)
    c_star = c.c_star if term.epsilon is not None else None
    return built.solve(c.problem, np.random.default_rng(seed), c_star=c_star, termination=term)


def _same_run(a, b):
    np.testing.assert_array_equal(a.path_xy, b.path_xy)
    np.testing.assert_array_equal(a.trace_cost, b.trace_cost)
    assert (a.samples, a.vertices, a.cost) == (b.samples, b.vertices, b.cost)


# ================================================================ the arriving sampler


def _problem_and_region():
    c = case("wall-gap")
    region = np.zeros(c.problem.map.shape, dtype=bool)
    region[:4] = True
    return c.problem, region & ~c.problem.map.occupancy


def test_arriving_sampler_switches_at_the_first_batch_boundary_at_or_after_the_count():
    problem, region = _problem_and_region()
    ready = Future()
    ready.set_result(RegionSampler(region, 1.0).bind(problem))
    log = ArrivalLog()
    draw = ArrivingSampler(UniformSampler(), ready, log, at_samples=10).bind(problem).draw
    rng = np.random.default_rng(0)
    firsts = [draw(rng, 8, np.inf) for _ in range(2)]  # 0-7, 8-15: both before the switch
    assert log.samples is None
    assert not all(np.all(p[:, 1] < 4) for p in firsts)
    after = draw(rng, 8, np.inf)
    assert log.samples == 16 and log.seconds >= 0
    assert np.all(after[:, 1] < 4)


def test_arriving_sampler_draws_no_random_numbers_of_its_own():
    """Arrival at sample 0 is the arrived sampler alone, bit for bit."""
    problem, region = _problem_and_region()
    bound = RegionSampler(region, 0.7)
    ready = Future()
    ready.set_result(bound.bind(problem))
    arriving = ArrivingSampler(UniformSampler(), ready, ArrivalLog(), at_samples=0).bind(problem)
    alone = bound.bind(problem)
    r1, r2 = np.random.default_rng(5), np.random.default_rng(5)
    for _ in range(4):
        np.testing.assert_array_equal(arriving.draw(r1, 16, np.inf), alone.draw(r2, 16, np.inf))


def test_arriving_sampler_waits_only_when_forced():
    problem, region = _problem_and_region()
    pending = Future()
    free = ArrivingSampler(UniformSampler(), pending, ArrivalLog()).bind(problem)
    free.draw(np.random.default_rng(0), 8, np.inf)  # not ready: keeps sampling, no wait
    assert free.after is None
    pending.set_result(RegionSampler(region, 1.0).bind(problem))
    free.draw(np.random.default_rng(0), 8, np.inf)
    assert free.log.samples == 8


@pytest.mark.parametrize("bad", [-1, 2.5, True])
def test_arriving_sampler_refuses_a_bad_count(bad):
    with pytest.raises(ConfigError, match="whole number"):
        ArrivingSampler(UniformSampler(), Future(), ArrivalLog(), at_samples=bad)


# ================================================================ the neural planner


def test_async_with_arrival_at_zero_is_the_synchronous_run():
    pred = _LabelPredictor()
    sync = _solve(Guidance(predictor=pred, mode="sync"))
    at0 = _solve(Guidance(predictor=pred, mode="async", arrival_samples=0))
    _same_run(sync, at0)
    assert (sync.guidance, at0.guidance) == ("sync", "async")
    assert at0.region_arrival_samples == 0


def test_forced_arrival_is_deterministic_and_lands_on_a_batch_boundary():
    pred = _LabelPredictor()
    runs = [_solve(Guidance(predictor=pred, mode="async", arrival_samples=100)) for _ in "ab"]
    _same_run(*runs)
    assert runs[0].region_arrival_samples == 128  # batches of 64: the first boundary >= 100
    other = _solve(Guidance(predictor=pred, mode="async", arrival_samples=600))
    assert other.region_arrival_samples == 640
    assert other.cost != runs[0].cost or other.vertices != runs[0].vertices


def test_a_free_run_replays_from_its_logged_arrival():
    free = _solve(Guidance(predictor=_LabelPredictor(), mode="async"))
    assert free.guidance == "async"
    k = free.region_arrival_samples  # None: the run ended first (a slow machine)
    assert free.extras["region_used"] == (k is not None)
    assert k is None or k % 64 == 0
    again = Guidance(predictor=_LabelPredictor(), mode="async",
                     arrival_samples=LONG.max_samples if k is None else k)  # fmt: skip
    _same_run(free, _solve(again))


def test_async_times_are_not_counted_twice():
    pred = _LabelPredictor(delay_s=0.01)
    res = _solve(Guidance(predictor=pred, mode="async"))
    assert res.inference_time_s >= 0.01 and res.load_time_s == 0.5
    assert res.start_offset_s == 0.0
    assert res.total_time_s == res.time_s
    if res.region_arrival_s is not None:  # None: the run ended first (a slow machine)
        assert 0 <= res.region_arrival_s <= res.time_s
    d = res.to_dict()
    assert d["guidance"] == "async" and d["total_time_s"] == d["time_s"]
    assert pred.thread.startswith("rpnn-guidance")  # the network ran in the guidance thread


def test_a_run_that_ends_before_the_region_arrives_says_so():
    never = Guidance(predictor=_LabelPredictor(), mode="async", arrival_samples=10**6)
    res = _solve(never, term=DEFAULT_TERM)  # solved long before sample 10^6
    assert res.success
    assert res.region_arrival_samples is None and res.region_arrival_s is None
    assert not res.extras["region_used"]
    assert res.region is not None  # the predicted region, for plots


def test_the_network_failing_in_its_thread_raises_in_the_caller():
    with pytest.raises(InvalidProblemError, match="stub network failed"):
        _solve(Guidance(predictor=_LabelPredictor(fail=True), mode="async"))


def test_auto_is_each_planners_own_mode(monkeypatch):
    import dataclasses

    from rpnn.guided import NEURAL_PLANNERS

    pred = _LabelPredictor()
    assert _solve(Guidance(predictor=pred)).guidance == "async"  # the robust planner's
    row = NEURAL_PLANNERS["rpnn-rrt-star"]
    monkeypatch.setitem(NEURAL_PLANNERS, "rpnn-rrt-star", dataclasses.replace(row, mode="sync"))
    assert _solve(Guidance(predictor=pred)).guidance == "sync"
    paper = _solve(Guidance(predictor=pred), planner="rpnn-rrt-star-paper")
    assert paper.guidance == "sync" and paper.region_arrival_samples == 0


def test_one_core_runs_synchronously(monkeypatch):
    import rpnn.inference.cpu

    monkeypatch.setattr(rpnn.inference.cpu, "physical_cores", lambda: 1)
    res = _solve(Guidance(predictor=_LabelPredictor(), mode="async"))
    assert res.guidance == "sync" and res.region_arrival_samples == 0


def test_an_empty_region_arriving_late_keeps_the_planner_complete():
    class Empty(_LabelPredictor):
        def probabilities(self, problems):
            time.sleep(0.005)
            return np.zeros((len(problems), *problems[0].map.shape), dtype=np.float32)

    res = _solve(Guidance(predictor=Empty(), mode="async"), name="maze", term=DEFAULT_TERM)
    assert res.solved  # the repair joins start and goal; the informed floor stays


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"mode": "later"}, "unknown guidance mode 'later'; valid: auto, sync, async"),
        ({"mode": "sync", "arrival_samples": 10}, "set mode='async'"),
    ],
)
def test_bad_guidance_settings_say_how_to_fix_them(kwargs, match):
    with pytest.raises(ConfigError, match=match):
        Guidance(**kwargs)


# ================================================================ records


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_harness_records_the_mode_and_a_total_that_counts_inference_once(mode):
    c = case("wall-gap")
    oracle = {"c_star": c.c_star, "path": shortest_path(c.problem).path_xy}
    head = {"planner": "rpnn-rrt-star", "seed": 1}
    settings = RunSettings(termination=LONG, anytime=True, guidance=mode)
    rec = run_task(c.problem, oracle, head, settings, {"predictor": _LabelPredictor()})
    assert rec["guidance"] == mode
    offset = rec["inference_time_s"] if mode == "sync" else 0.0
    assert rec["total_time_s"] == pytest.approx(offset + rec["plan_time_s"], abs=1e-12)
    if rec["trace"]["time_s"]:
        assert rec["trace"]["time_s"][0] >= offset


def test_experiments_run_synchronously_by_default():
    assert RunSettings(termination=LONG).guidance == "sync"


# ================================================================ the worker process


@pytest.fixture(scope="module")
def real_predictor():
    from rpnn.inference import RegionPredictor
    from rpnn.weights import bundled_checkpoint

    return RegionPredictor.load(bundled_checkpoint("rpnn"), threads=1)


def test_a_predictor_without_a_file_gets_no_worker():
    from rpnn.guided.worker import worker_for

    assert worker_for(_LabelPredictor()) is None


def test_the_worker_predicts_and_repairs_as_this_process_does(real_predictor):
    from rpnn.guided import NEURAL_PLANNERS
    from rpnn.guided.worker import worker_for

    worker = worker_for(real_predictor, 1)
    assert worker is worker_for(real_predictor, 1)  # one per configuration
    assert worker.runtime == real_predictor.runtime()
    repair = NEURAL_PLANNERS["rpnn-rrt-star"].repair
    for name in ("wall-gap", "maze", "spiral"):
        problem = case(name).problem
        want = real_predictor.probabilities([problem])[0]
        prob, figures = worker.probabilities(problem)
        np.testing.assert_array_equal(prob, want)
        assert figures["inference_time_s"] > 0
        fixed, figures = worker.probabilities(problem, repair)
        ref = repair.apply(want, problem)
        np.testing.assert_array_equal(fixed, ref.prob)
        assert figures["region_connected"] == ref.connected_before
        assert figures["repair_cells"] == ref.added_cells


def test_an_async_run_through_the_worker_replays_and_matches_sync(real_predictor):
    sync = _solve(Guidance(predictor=real_predictor, mode="sync"), "forest")
    at0 = _solve(Guidance(predictor=real_predictor, mode="async", arrival_samples=0), "forest")
    _same_run(sync, at0)
    assert at0.load_time_s > 0.1  # the worker's start and load
    assert at0.extras["backend"] == real_predictor.backend
    free = _solve(Guidance(predictor=real_predictor, mode="async"), "forest")
    k = free.region_arrival_samples
    replay = Guidance(predictor=real_predictor, mode="async", arrival_samples=k or LONG.max_samples)
    _same_run(free, _solve(replay, "forest"))


def test_a_worker_that_cannot_load_says_why(tmp_path):
    from rpnn.errors import CheckpointError
    from rpnn.guided.worker import PredictorWorker

    bad = tmp_path / "broken.safetensors"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="broken.safetensors"):
        PredictorWorker(bad, "auto", "auto", 1)


def test_closing_the_workers_stops_their_processes(real_predictor):
    from rpnn.guided import worker as w

    worker = w.worker_for(real_predictor, 1)
    proc = worker._proc
    w.close_workers()
    assert proc.poll() is not None and not w._WORKERS
