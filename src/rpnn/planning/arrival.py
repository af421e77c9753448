"""A sampler that arrives while the planner runs: plan first, switch when it is ready.

A neural planner's region comes from a network that takes milliseconds. Waiting for it
delays the first sample by that much; :class:`ArrivingSampler` instead draws from a
``before`` sampler (uniform or informed: the planner's own unguided sampler) until the
guided sampler, prepared in another thread, is ready, and from it after that. The tree
built so far is kept: only where the next samples come from changes.

The switch happens between sample batches (:class:`~rpnn.planning.RRTStar` draws its
samples in batches of ``batch``): at the first batch boundary after the sampler is ready.
:class:`ArrivalLog` records when that was (seconds since the run started, and the samples
drawn before). A run is deterministic given that sample count: ``at_samples`` forces the
switch to the first batch boundary at or after it, waiting for the sampler there if it is
not ready yet, so a test (or a replay of a logged run) gets the same tree bit for bit.
With ``at_samples=0`` the run is the synchronous one: the arrived sampler draws every
sample. The switch draws no random numbers of its own.

Why the guarantees hold whatever arrives and whenever: the ``before`` sampler is the
planner's base sampler, so every sample comes from a sampler that keeps RRT*'s
completeness and asymptotic optimality (docs/theory.md, "the floor").
"""

from __future__ import annotations

import time
from concurrent.futures import Future
from dataclasses import dataclass, field

import numpy as np

from rpnn.errors import ConfigError
from rpnn.maps.grid import PlanningProblem
from rpnn.planning.samplers import BoundSampler, Sampler

__all__ = ["ArrivalLog", "ArrivingSampler"]


@dataclass
class ArrivalLog:
    """When the arriving sampler took over (filled in by the bound sampler).

    Attributes
    ----------
    samples : int or None
        Samples drawn before the switch; ``None`` while (or if) it has not happened.
    seconds : float or None
        Seconds after ``started`` at which it happened.
    started : float
        ``time.perf_counter()`` at the start of the run (set by the caller).
    """

    started: float = field(default_factory=time.perf_counter)
    samples: int | None = None
    seconds: float | None = None

    def mark(self, drawn: int) -> None:
        self.samples = drawn
        self.seconds = time.perf_counter() - self.started


@dataclass
class _BoundArriving:
    before: BoundSampler
    future: Future
    at_samples: int | None
    log: ArrivalLog
    drawn: int = 0
    after: BoundSampler | None = None

    def _ready(self) -> bool:
        if self.at_samples is not None:
            # forced: wait for it at the chosen sample count, never switch earlier
            return self.drawn >= self.at_samples
        return self.future.done()

    def draw(self, rng: np.random.Generator, n: int, c_best: float) -> np.ndarray:
        if self.after is None and self._ready():
            self.after = self.future.result()  # re-raises what the preparation raised
            self.log.mark(self.drawn)
        source = self.before if self.after is None else self.after
        self.drawn += n
        return source.draw(rng, n, c_best)


@dataclass(frozen=True, eq=False)
class ArrivingSampler:
    """Samples from ``before`` until ``future`` holds a bound sampler, then from that.

    Parameters
    ----------
    before : Sampler
        The unguided sampler (e.g. :class:`~rpnn.planning.InformedSampler`).
    future : concurrent.futures.Future
        Resolves to the :class:`~rpnn.planning.samplers.BoundSampler` to switch to, bound
        to the same problem (it is prepared elsewhere, so it arrives bound).
    log : ArrivalLog
        Where the switch is recorded.
    at_samples : int, optional
        Switch at the first batch boundary at or after this many samples, waiting for the
        future there: a deterministic replay. ``None``: as soon as it is ready.

    Examples
    --------
    >>> from concurrent.futures import Future
    >>> import numpy as np
    >>> from rpnn.maps import GridMap, PlanningProblem
    >>> from rpnn.planning import RegionSampler, UniformSampler
    >>> problem = PlanningProblem(GridMap(np.zeros((16, 16), bool)), (1.5, 1.5), (14.5, 14.5))
    >>> region = np.zeros((16, 16), bool); region[:2] = True
    >>> ready = Future(); ready.set_result(RegionSampler(region, 1.0).bind(problem))
    >>> log = ArrivalLog()
    >>> draw = ArrivingSampler(UniformSampler(), ready, log, at_samples=8).bind(problem).draw
    >>> rng = np.random.default_rng(0)
    >>> _ = draw(rng, 8, np.inf); log.samples is None
    True
    >>> bool(np.all(draw(rng, 8, np.inf)[:, 1] < 2)), log.samples
    (True, 8)
    """

    before: Sampler
    future: Future
    log: ArrivalLog
    at_samples: int | None = None
    name: str = field(default="arriving", init=False)

    def __post_init__(self) -> None:
        if self.at_samples is not None and (
            isinstance(self.at_samples, bool) or int(self.at_samples) != self.at_samples
            or self.at_samples < 0
        ):  # fmt: skip
            raise ConfigError(
                f"arrival sample count must be a whole number >= 0, got {self.at_samples!r}"
            )

    def bind(self, problem: PlanningProblem) -> _BoundArriving:
        return _BoundArriving(self.before.bind(problem), self.future, self.at_samples, self.log)
