"""The SHAIL paper's evaluation metrics, as pure functions over per-step episode records.

Nothing here runs a simulator: the functions take :class:`EpisodeRecord` objects that the
evaluation loop builds from the Gymnasium env's ``info`` dicts (:meth:`EpisodeRecord.from_steps`)
and return plain Python numbers. The reference implementation's definitions are kept where they
are sound and changed where they are biased (reference spec §6 and B6/B16); every change is
named below.

Input format
------------
One :class:`EpisodeRecord` per episode (one ego vehicle driven once), with numpy ``float64``
arrays of equal length ``n_steps + 1`` over the *samples* of the episode:

``t``
    Simulation time (s). Sample 0 is the initial state of the episode (the ``info`` returned by
    ``env.reset``, ``t[0] == start_t``); sample ``k >= 1`` is the state after step ``k`` (the
    ``info`` returned by the ``k``-th ``env.step``). Strictly increasing.
``x``, ``y``
    Ego centre position (m, the scenario's metric frame).
``speed``
    Ego speed along its path (m/s).
``accel``
    The acceleration executed on the step that *led to* the sample (m/s², after the simulator's
    clipping, the env's ``info["accel"]``). ``accel[0]`` belongs to no step (the reset ``info``
    reports 0) and is ignored: the per-step acceleration metrics use ``accel[1:]``
    (:attr:`EpisodeRecord.step_accel`), one value per executed step, as the reference logs one
    ``action_taken`` per step.

and scalars ``ego`` (track id), ``recording`` (recording index), ``collided`` (the ego was in a
collision on some step: ``info["ego_collision"]``), ``ego_at_fault`` (it was at fault in one:
``info["ego_at_fault"]``), ``scene_collision`` (any two vehicles of the scene overlapped on some
step, the reference's any-pair flag, B6: ``info["collision"]``), ``success_end`` (the ego reached
the end of its path), ``start_t`` (s, the episode's start time), ``recording_end_t`` (s, the
time at which the recording runs out), ``induced_collision`` (two non-ego vehicles overlapped on
some step at a frame where the recording has the same two apart: ``info["induced_collision"]``)
and ``handovers`` (vehicles handed over from replay in the episode: the last
``info["handovers_total"]``).

The *expert* record of an ego is the expert replay of the same vehicle (the same env driven by
the expert accelerations), in the same format. Policy and expert episodes are paired by
``(recording, ego)`` (:func:`match_expert`); they must start at the same time.

Metrics (and where they differ from the reference, spec §6)
-----------------------------------------------------------
``success_rate``
    Fraction of episodes in which the ego was never in a collision (``collided`` False). The
    reference counts *any* collision in the scene (B6); that rate is reported separately as
    ``scene_collision_rate`` (so the reference's success rate is ``1 - scene_collision_rate``),
    and ``ego_at_fault_collision_rate`` is the fraction of episodes with an at-fault ego collision.
``induced_collision_rate``
    Fraction of episodes with an *induced* collision: two non-ego vehicles overlap at a frame at
    which the recording has the same two apart (or one of them absent), by the same
    separating-axis test as every other collision. Contacts that the dataset itself has never
    count, so pure replay has 0 by construction; what remains is the simulated traffic's doing.
    ``handover_episode_rate`` and ``mean_handovers`` say how often replayed vehicles were handed over.
``travel_distance``
    Mean over all episodes (collided and short ones included) of the distance travelled,
    computed as the **trapezoidal** integral of ``speed`` over ``t`` (``Σ Δt·(v_k + v_{k+1})/2``).
    This is exactly the arc length the simulator's double integrator moves the ego
    (``shail_sumo.sim.path.step_dynamics`` updates the position with the trapezoid rule). The
    reference uses the left sum ``dt·Σ v`` of the pre-step speeds; ``method="left"`` gives that.
``rmse_10s``
    Position RMSE against the expert replay of the same ego, ``horizon_s = 10`` s after the
    episode start, over every episode whose recording lasts at least 10 s after its start
    (``recording_end_t - start_t >= 10``). Positions at a time are linearly interpolated between
    samples (on the 0.1 s grid this picks the sample itself). An episode that ended earlier
    (collision, or end of path) counts with **the state of its last step held** (the ego stays
    where it stopped). This removes the reference's survivor bias (B16), which drops every
    episode that collides before 10 s. If the *expert* replay ends before 10 s (its path ends),
    there is no expert position at 10 s: the comparison time becomes
    ``min(10 s, expert duration)``, and the policy's own duration enters only through the hold
    rule (a policy episode that ended before that time is compared with its last state). This is
    how ``min(10 s, both episode durations)`` is read here: taking the earlier of the two ends
    outright would compare a crashed ego *at its crash time* again, i.e. bring the survivor bias
    back for that subset, and would jump discontinuously as the expert's duration crosses 10 s.
``rmse_10s_survivors``
    The reference's definition: only episodes where both the policy and the expert trajectory
    still run at 10 s (reference: both have >= 100 logged steps), compared at exactly 10 s. The
    reference evaluates its row index 99 of pre-step states, i.e. 9.9 s after the start; the
    paper says 10 s, which is used here.
``delta_v_avg``
    Mean over episodes of ``|v̄_expert - v̄_policy|``, each mean speed over its own trajectory's
    duration, ``v̄ = travel distance / duration`` with the same trapezoid rule (the speed of a
    single-sample record is its only speed).
``accel_jsd``
    Jensen–Shannon divergence (natural log, so in ``[0, ln 2]``) between the pooled per-step
    accelerations of the policy episodes and of their matched expert episodes. Both samples are
    histogrammed on the same **fixed** bin edges (:data:`DEFAULT_ACCEL_BINS`: −10 to 10 m/s² in
    0.25 m/s² steps, 80 bins; values outside are clipped into the first/last bin), normalised to
    probability vectors ``p``, ``q``, and the divergence of these two discrete distributions is
    computed exactly: ``JSD = ½ Σ p ln(2p/(p+q)) + ½ Σ q ln(2q/(p+q))`` (terms with zero mass
    dropped). It is 0 for identical histograms and ln 2 for disjoint ones, and is clamped into
    ``[0, ln 2]`` against rounding, so it is never negative. The reference instead fits separate
    ``bins='auto'`` density histograms and estimates each KL as a sample mean, which is biased
    and can go negative (B16).
``mean_abs_jerk``
    Per episode, the mean of ``|a_{k+1} - a_k| / (t_{k+1} - t_k)`` over consecutive executed
    accelerations (m/s³); then the mean over episodes with at least two steps.
``hard_brake_rate``
    Fraction of all executed steps (pooled over episodes) with ``a < -3`` m/s².

:func:`summarize` returns all of these as one JSON-serialisable dict (a metric without any
eligible episode is ``nan``, which :func:`json.dumps` writes as ``NaN``); :func:`aggregate_seeds`
averages such dicts over training seeds as the reference does (mean and two *population*
standard deviations, ``numpy.std(ddof=0)``, spec §6 / ``II/src/evaluation/utils.py:58-59``).
:func:`write_episodes_csv` / :func:`read_episodes_csv` store records one row per sample and
round-trip them bit-exactly; they and :class:`EpisodeRecord` live in :mod:`shail_sumo.evaluation.episodes`
and are re-exported here.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from shail_sumo.errors import InputError
from shail_sumo.evaluation.episodes import (  # noqa: F401  (re-exported)
    ARRAY_FIELDS,
    CSV_COLUMNS,
    TIME_TOL,
    EpisodeRecord,
    episodes_to_rows,
    read_episodes_csv,
    rows_to_episodes,
    write_episodes_csv,
)

__all__ = [
    "ARRAY_FIELDS",
    "CSV_COLUMNS",
    "DEFAULT_ACCEL_BINS",
    "HARD_BRAKE_THRESHOLD",
    "RMSE_HORIZON_S",
    "SUMMARY_KEYS",
    "TIME_TOL",
    "EpisodeRecord",
    "RmseResult",
    "accel_histogram",
    "accel_jsd",
    "aggregate_seeds",
    "delta_v_avg",
    "ego_at_fault_collision_rate",
    "episode_distance",
    "episode_duration",
    "episode_mean_abs_jerk",
    "episodes_to_rows",
    "hard_brake_rate",
    "js_divergence",
    "match_expert",
    "mean_abs_jerk",
    "mean_speed",
    "position_at",
    "read_episodes_csv",
    "rmse_10s",
    "rmse_10s_survivors",
    "rmse_at_horizon",
    "rows_to_episodes",
    "handover_episode_rate",
    "induced_collision_rate",
    "mean_handovers",
    "scene_collision_rate",
    "success_rate",
    "summarize",
    "travel_distance",
    "write_episodes_csv",
]

#: Fixed acceleration histogram edges for :func:`accel_jsd` (m/s²): −10 to 10 in 0.25 steps
#: (81 edges, 80 bins). The env's action range is ±10 m/s², so only out-of-range expert values
#: (if any) are clipped into the end bins.
DEFAULT_ACCEL_BINS: np.ndarray = np.linspace(-10.0, 10.0, 81)
DEFAULT_ACCEL_BINS.setflags(write=False)

#: Seconds after the episode start at which positions are compared (the paper's RMSE_10s).
RMSE_HORIZON_S: float = 10.0
#: A step with an executed acceleration strictly below this (m/s²) is a hard brake.
HARD_BRAKE_THRESHOLD: float = -3.0

#: The keys of :func:`summarize`'s dict, in order.
SUMMARY_KEYS: tuple[str, ...] = (
    "success_rate", "travel_distance", "rmse_10s", "rmse_10s_survivors", "delta_v_avg", "accel_jsd",
    "ego_at_fault_collision_rate", "scene_collision_rate", "induced_collision_rate", "handover_episode_rate",
    "mean_handovers", "mean_abs_jerk", "hard_brake_rate", "n_episodes", "n_rmse_episodes",
)

DistanceMethod = Literal["trapezoid", "left"]


# ------------------------------------------------------------------------------------- helpers
def _require(episodes: Sequence[EpisodeRecord], what: str) -> None:
    if len(episodes) == 0:
        raise InputError(f"{what}: no episodes given")
    for k, e in enumerate(episodes):
        if not isinstance(e, EpisodeRecord):
            raise InputError(f"{what}: item {k} is a {type(e).__name__}, not an EpisodeRecord")


def match_expert(
    policy_episodes: Sequence[EpisodeRecord], expert_episodes: Sequence[EpisodeRecord]
) -> list[tuple[EpisodeRecord, EpisodeRecord]]:
    """Pair each policy episode with the expert replay of the same ``(recording, ego)``.

    Raises :class:`InputError` for a duplicate expert key, a policy episode without an expert,
    or a pair whose start times differ by more than :data:`TIME_TOL`. Expert episodes of egos
    the policy did not drive are ignored.
    """
    _require(policy_episodes, "match_expert (policy)")
    _require(expert_episodes, "match_expert (expert)")
    by_key: dict[tuple[int, int], EpisodeRecord] = {}
    for e in expert_episodes:
        if e.key in by_key:
            raise InputError(f"expert episodes hold recording {e.recording}, ego {e.ego} twice; give one each")
        by_key[e.key] = e
    pairs = []
    for p in policy_episodes:
        e = by_key.get(p.key)
        if e is None:
            raise InputError(f"no expert episode for recording {p.recording}, ego {p.ego}; "
                             "replay the expert for every evaluated ego")
        if abs(e.start_t - p.start_t) > TIME_TOL:
            raise InputError(f"recording {p.recording}, ego {p.ego}: policy starts at {p.start_t!r} s, "
                             f"expert at {e.start_t!r} s; both must start at the same frame")
        pairs.append((p, e))
    return pairs


def episode_duration(episode: EpisodeRecord) -> float:
    """``t[-1] - start_t`` (s)."""
    return episode.duration


def episode_distance(episode: EpisodeRecord, method: DistanceMethod = "trapezoid") -> float:
    """Distance travelled (m): trapezoidal ``Σ Δt (v_k + v_{k+1})/2`` or the reference's left sum
    ``Σ Δt v_k`` (``method="left"``). 0 for a single-sample record."""
    dt = np.diff(episode.t)
    v = episode.speed
    if method == "trapezoid":
        return float(np.sum(dt * (v[:-1] + v[1:]) * 0.5))
    if method == "left":
        return float(np.sum(dt * v[:-1]))
    raise InputError(f"distance method {method!r} is unknown; use 'trapezoid' or 'left'")


def mean_speed(episode: EpisodeRecord, method: DistanceMethod = "trapezoid") -> float:
    """Time-averaged speed over the record's own duration (m/s): distance / duration, or the only
    speed of a single-sample record."""
    if episode.n_steps == 0:
        return float(episode.speed[0])
    return episode_distance(episode, method) / float(episode.t[-1] - episode.t[0])


def position_at(episode: EpisodeRecord, t: float) -> tuple[float, float]:
    """``(x, y)`` at time ``t`` (s), linearly interpolated between samples; before the first or
    after the last sample the end state is held (the hold rule of :func:`rmse_at_horizon`)."""
    return (float(np.interp(t, episode.t, episode.x)), float(np.interp(t, episode.t, episode.y)))


# ---------------------------------------------------------------------------------- collisions
def success_rate(episodes: Sequence[EpisodeRecord]) -> float:
    """Fraction of episodes in which the ego never collided (ego-involved collisions only)."""
    _require(episodes, "success_rate")
    return float(sum(not e.collided for e in episodes) / len(episodes))


def ego_at_fault_collision_rate(episodes: Sequence[EpisodeRecord]) -> float:
    """Fraction of episodes with a collision in which the ego was at fault."""
    _require(episodes, "ego_at_fault_collision_rate")
    return float(sum(e.ego_at_fault for e in episodes) / len(episodes))


def induced_collision_rate(episodes: Sequence[EpisodeRecord]) -> float:
    """Fraction of episodes in which two non-ego vehicles overlapped at a frame where the
    recording has the same two apart, by the same geometric test (the dataset's own box contacts
    never count): the collisions the simulated traffic made around the ego."""
    _require(episodes, "induced_collision_rate")
    return float(sum(e.induced_collision for e in episodes) / len(episodes))


def handover_episode_rate(episodes: Sequence[EpisodeRecord]) -> float:
    """Fraction of episodes in which at least one vehicle was handed over from replay."""
    _require(episodes, "handover_episode_rate")
    return float(sum(e.handovers > 0 for e in episodes) / len(episodes))


def mean_handovers(episodes: Sequence[EpisodeRecord]) -> float:
    """Vehicles handed over from replay per episode, on average."""
    _require(episodes, "mean_handovers")
    return float(np.mean([e.handovers for e in episodes]))


def scene_collision_rate(episodes: Sequence[EpisodeRecord]) -> float:
    """Fraction of episodes with a collision of any two vehicles of the scene (reference B6);
    the reference's success rate is one minus this."""
    _require(episodes, "scene_collision_rate")
    return float(sum(e.scene_collision for e in episodes) / len(episodes))


# ------------------------------------------------------------------------------------ distance
def travel_distance(episodes: Sequence[EpisodeRecord], method: DistanceMethod = "trapezoid") -> float:
    """Mean distance travelled per episode (m), all episodes included; see :func:`episode_distance`."""
    _require(episodes, "travel_distance")
    return float(np.mean([episode_distance(e, method) for e in episodes]))


# ---------------------------------------------------------------------------------------- RMSE
@dataclass(frozen=True)
class RmseResult:
    """An RMSE (m, ``nan`` when no episode is eligible) and the number of episodes it averages."""

    rmse: float
    n: int


def rmse_at_horizon(
    policy_episodes: Sequence[EpisodeRecord],
    expert_episodes: Sequence[EpisodeRecord],
    horizon_s: float = RMSE_HORIZON_S,
    *,
    survivors_only: bool = False,
) -> RmseResult:
    """Position RMSE against the expert ``horizon_s`` after each episode's start.

    Eligible: episodes with ``recording_end_t - start_t >= horizon_s``. Default (hold rule): every
    eligible episode, compared at ``start_t + min(horizon_s, expert duration)``, with a policy
    episode that ended before that time held at its last state. ``survivors_only=True`` (the
    reference's definition): only eligible episodes where both the policy and the expert run for
    at least ``horizon_s``, compared at ``start_t + horizon_s``. Times are compared with
    :data:`TIME_TOL`.
    """
    if not horizon_s > 0:
        raise InputError(f"horizon_s = {horizon_s!r} must be > 0 seconds")
    sq: list[float] = []
    for p, e in match_expert(policy_episodes, expert_episodes):
        if p.recording_end_t - p.start_t < horizon_s - TIME_TOL:
            continue
        t_expert = float(e.t[-1] - p.start_t)
        if survivors_only:
            if p.duration < horizon_s - TIME_TOL or t_expert < horizon_s - TIME_TOL:
                continue
            h = horizon_s
        else:
            h = min(horizon_s, t_expert)
        px, py = position_at(p, p.start_t + h)
        ex, ey = position_at(e, p.start_t + h)
        sq.append((px - ex) ** 2 + (py - ey) ** 2)
    if not sq:
        return RmseResult(float("nan"), 0)
    return RmseResult(float(math.sqrt(float(np.mean(sq)))), len(sq))


def rmse_10s(policy_episodes: Sequence[EpisodeRecord], expert_episodes: Sequence[EpisodeRecord]) -> float:
    """RMSE_10s with the hold rule (no survivor bias); see :func:`rmse_at_horizon`."""
    return rmse_at_horizon(policy_episodes, expert_episodes, RMSE_HORIZON_S).rmse


def rmse_10s_survivors(policy_episodes: Sequence[EpisodeRecord],
                       expert_episodes: Sequence[EpisodeRecord]) -> float:
    """RMSE_10s over the episodes still running at 10 s only (the reference's definition)."""
    return rmse_at_horizon(policy_episodes, expert_episodes, RMSE_HORIZON_S, survivors_only=True).rmse


# --------------------------------------------------------------------------------------- speed
def delta_v_avg(policy_episodes: Sequence[EpisodeRecord], expert_episodes: Sequence[EpisodeRecord]) -> float:
    """Mean over policy episodes of ``|mean_speed(expert) - mean_speed(policy)|`` (m/s)."""
    return float(np.mean([abs(mean_speed(e) - mean_speed(p))
                          for p, e in match_expert(policy_episodes, expert_episodes)]))


# ------------------------------------------------------------------------------- accelerations
def _check_bins(bins: Sequence[float] | np.ndarray) -> np.ndarray:
    edges = np.asarray(bins, dtype=np.float64)
    if edges.ndim != 1 or edges.size < 2 or not np.all(np.isfinite(edges)) or not np.all(np.diff(edges) > 0):
        raise InputError(f"bins must be >= 2 finite, strictly increasing edges; got {edges!r}")
    return edges


def accel_histogram(values: Sequence[float] | np.ndarray,
                    bins: Sequence[float] | np.ndarray = DEFAULT_ACCEL_BINS) -> np.ndarray:
    """Normalised histogram (probabilities summing to 1) of ``values`` on the fixed edges ``bins``.

    Values outside ``[bins[0], bins[-1]]`` are clipped into the first / last bin. Each bin is
    half-open ``[lo, hi)`` except the last, which is closed (``numpy.histogram``).
    """
    edges = _check_bins(bins)
    v = np.asarray(values, dtype=np.float64).ravel()
    if v.size == 0:
        raise InputError("accel_histogram: no values; the distribution of an empty sample is undefined")
    if not np.all(np.isfinite(v)):
        raise InputError("accel_histogram: values contain NaN or inf")
    counts, _ = np.histogram(np.clip(v, edges[0], edges[-1]), bins=edges)
    return counts.astype(np.float64) / float(v.size)


def js_divergence(p: Sequence[float] | np.ndarray, q: Sequence[float] | np.ndarray) -> float:
    """Exact Jensen–Shannon divergence (natural log) of two discrete distributions on the same bins.

    ``p`` and ``q`` are non-negative and are normalised here. Returns a value in ``[0, ln 2]``:
    ``½ Σ p ln(2p/(p+q)) + ½ Σ q ln(2q/(p+q))`` over the bins with mass, clamped against rounding.
    """
    pa, qa = np.asarray(p, dtype=np.float64), np.asarray(q, dtype=np.float64)
    if pa.shape != qa.shape or pa.ndim != 1:
        raise InputError(f"js_divergence: p {pa.shape} and q {qa.shape} must be 1-D of one length")
    if np.any(pa < 0) or np.any(qa < 0) or not (np.all(np.isfinite(pa)) and np.all(np.isfinite(qa))):
        raise InputError("js_divergence: p and q must be finite and non-negative")
    sp, sq = float(pa.sum()), float(qa.sum())
    if sp <= 0 or sq <= 0:
        raise InputError("js_divergence: p or q has no mass")
    pa, qa = pa / sp, qa / sq
    s = pa + qa
    mp, mq = pa > 0, qa > 0
    kl_pm = float(np.sum(pa[mp] * np.log(2.0 * pa[mp] / s[mp])))
    kl_qm = float(np.sum(qa[mq] * np.log(2.0 * qa[mq] / s[mq])))
    return float(min(max(0.5 * (kl_pm + kl_qm), 0.0), math.log(2.0)))


def _pooled_step_accel(episodes: Iterable[EpisodeRecord]) -> np.ndarray:
    parts = [e.step_accel for e in episodes]
    return np.concatenate(parts) if parts else np.empty(0)


def accel_jsd(policy_episodes: Sequence[EpisodeRecord], expert_episodes: Sequence[EpisodeRecord],
              bins: Sequence[float] | np.ndarray = DEFAULT_ACCEL_BINS) -> float:
    """JSD between the pooled per-step accelerations of the policy episodes and of their matched
    expert replays, on the fixed edges ``bins`` (:func:`accel_histogram`, :func:`js_divergence`)."""
    pairs = match_expert(policy_episodes, expert_episodes)
    a_pol = _pooled_step_accel(p for p, _ in pairs)
    a_exp = _pooled_step_accel(e for _, e in pairs)
    if a_pol.size == 0 or a_exp.size == 0:
        raise InputError("accel_jsd: the policy or the expert episodes have no executed step")
    return js_divergence(accel_histogram(a_pol, bins), accel_histogram(a_exp, bins))


def episode_mean_abs_jerk(episode: EpisodeRecord) -> float:
    """Mean of ``|a_{k+1} - a_k| / Δt`` over consecutive executed steps (m/s³); ``nan`` with < 2 steps."""
    a = episode.step_accel
    if a.size < 2:
        return float("nan")
    return float(np.mean(np.abs(np.diff(a)) / np.diff(episode.t[1:])))


def mean_abs_jerk(episodes: Sequence[EpisodeRecord]) -> float:
    """Mean over episodes (with >= 2 steps) of :func:`episode_mean_abs_jerk`; ``nan`` if none."""
    _require(episodes, "mean_abs_jerk")
    vals = [j for j in (episode_mean_abs_jerk(e) for e in episodes) if not math.isnan(j)]
    return float(np.mean(vals)) if vals else float("nan")


def hard_brake_rate(episodes: Sequence[EpisodeRecord], threshold: float = HARD_BRAKE_THRESHOLD) -> float:
    """Fraction of all executed steps (pooled) with acceleration ``< threshold`` (m/s²); ``nan``
    if no episode has a step."""
    _require(episodes, "hard_brake_rate")
    a = _pooled_step_accel(episodes)
    return float(np.mean(a < threshold)) if a.size else float("nan")


# ------------------------------------------------------------------------------------ summary
def summarize(
    policy_episodes: Sequence[EpisodeRecord],
    expert_episodes: Sequence[EpisodeRecord],
    bins: Sequence[float] | np.ndarray = DEFAULT_ACCEL_BINS,
) -> dict[str, float | int]:
    """All metrics of one evaluation run (one policy seed) as a plain, JSON-serialisable dict.

    Keys (:data:`SUMMARY_KEYS`): ``success_rate``, ``travel_distance``, ``rmse_10s``,
    ``rmse_10s_survivors``, ``delta_v_avg``, ``accel_jsd``, ``ego_at_fault_collision_rate``,
    ``scene_collision_rate``, ``induced_collision_rate``, ``handover_episode_rate``,
    ``mean_handovers``, ``mean_abs_jerk``, ``hard_brake_rate`` (floats; ``nan`` where no
    episode is eligible), ``n_episodes`` and ``n_rmse_episodes`` (ints). For the expert's own row
    pass the expert episodes as both arguments.
    """
    _require(policy_episodes, "summarize (policy)")
    match_expert(policy_episodes, expert_episodes)  # fail early on a missing expert
    hold = rmse_at_horizon(policy_episodes, expert_episodes, RMSE_HORIZON_S)
    out: dict[str, float | int] = {
        "success_rate": success_rate(policy_episodes),
        "travel_distance": travel_distance(policy_episodes),
        "rmse_10s": hold.rmse,
        "rmse_10s_survivors": rmse_10s_survivors(policy_episodes, expert_episodes),
        "delta_v_avg": delta_v_avg(policy_episodes, expert_episodes),
        "accel_jsd": accel_jsd(policy_episodes, expert_episodes, bins),
        "ego_at_fault_collision_rate": ego_at_fault_collision_rate(policy_episodes),
        "scene_collision_rate": scene_collision_rate(policy_episodes),
        "induced_collision_rate": induced_collision_rate(policy_episodes),
        "handover_episode_rate": handover_episode_rate(policy_episodes),
        "mean_handovers": mean_handovers(policy_episodes),
        "mean_abs_jerk": mean_abs_jerk(policy_episodes),
        "hard_brake_rate": hard_brake_rate(policy_episodes),
        "n_episodes": int(len(policy_episodes)),
        "n_rmse_episodes": int(hold.n),
    }
    return {k: (int(v) if k.startswith("n_") else float(v)) for k, v in out.items()}


def aggregate_seeds(summaries: Sequence[Mapping[str, float | int]]) -> dict[str, dict[str, float | int]]:
    """Mean and two standard deviations of each metric over per-seed :func:`summarize` dicts.

    Returns ``metric -> {"mean": float, "two_sigma": float, "n_seeds": int}`` with
    ``two_sigma = 2 * numpy.std(values, ddof=0)`` (population std, as the reference's
    ``II/src/evaluation/utils.py:58-59``). Every summary must have the same keys; a ``nan``
    value propagates into that metric's mean and spread.
    """
    if len(summaries) == 0:
        raise InputError("aggregate_seeds: no summaries given")
    keys = list(summaries[0].keys())
    for k, s in enumerate(summaries):
        if set(s.keys()) != set(keys):
            diff = sorted(set(s.keys()) ^ set(keys))
            raise InputError(f"aggregate_seeds: summary {k} has different keys ({', '.join(diff)})")
    out: dict[str, dict[str, float | int]] = {}
    for key in keys:
        vals = np.array([float(s[key]) for s in summaries], dtype=np.float64)
        out[key] = {"mean": float(np.mean(vals)), "two_sigma": float(2.0 * np.std(vals, ddof=0)),
                    "n_seeds": int(vals.size)}
    return out
