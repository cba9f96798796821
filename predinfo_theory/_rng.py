"""The one place random streams are made: ``rng`` normalisation, per-chain, per-robot and
per-task streams (Scientific Python SPEC 7).

Every random number in the package comes from a stream built here:

- :func:`as_rng` normalises the public ``rng`` keyword (None, int seed, SeedSequence or
  Generator) to a :class:`numpy.random.Generator`;
- :func:`chain_seeds` gives the per-chain seeds of the simulators and of the learning rule
  on the map and the loop: one child SeedSequence for the call, then one grandchild per
  chain, so chain ``i`` is the same whatever the number of chains;
- :func:`robot_streams` gives robot ``i`` of :func:`predinfo_theory.arena.run` and of
  :func:`predinfo_theory.learn_arena` the same child generator (first its heading, then its
  sensor noise), so robot ``i`` is the same whatever the number of robots;
  :func:`start_stream` gives a robot's start position its own stream, a child of the
  robot's seed that neither the robot's draws nor its spawned children touch;
- :func:`root_seed` and :func:`task_seed` give task ``k`` of a sweep the ``k``-th child of the
  sweep's root seed, whatever the executor.

Only public numpy API is used (``Generator.spawn``, ``BitGenerator.seed_seq``,
``SeedSequence.spawn``).  May import: numpy.
"""

from __future__ import annotations

import numpy as np

__all__ = ["RngLike", "as_rng", "chain_seeds", "chain_streams", "generator",
           "robot_streams", "root_seed", "start_stream", "task_seed"]


#: What an ``rng`` keyword accepts (:func:`as_rng`): None, an int seed, a SeedSequence or a
#: Generator.
RngLike = int | np.random.SeedSequence | np.random.Generator | None


def as_rng(rng: RngLike) -> np.random.Generator:
    """Normalise an ``rng`` keyword (None, int seed, SeedSequence or Generator), SPEC 7.

    A Generator is returned as it is (so successive calls with it give fresh numbers); an
    int or a SeedSequence gives ``np.random.default_rng(rng)``.

    Raises
    ------
    ValueError
        ``rng`` is a bool or anything numpy cannot seed from.
    """
    if isinstance(rng, bool):
        raise ValueError(f"rng must be None, an int, a SeedSequence or a Generator, got {rng!r}")
    try:
        return np.random.default_rng(rng)
    except (TypeError, ValueError):
        raise ValueError(
            f"rng must be None, an int, a SeedSequence or a Generator, got {rng!r}"
        ) from None


def generator(seed: np.random.SeedSequence) -> np.random.Generator:
    """The package's bit generator (PCG64) on ``seed``."""
    return np.random.Generator(np.random.PCG64(seed))


def _spawnable_seed(rng) -> np.random.SeedSequence:
    seq = as_rng(rng).bit_generator.seed_seq
    if not isinstance(seq, np.random.SeedSequence):
        raise ValueError(f"rng must carry a SeedSequence (spawnable), got {rng!r}")
    return seq


def chain_seeds(rng, n_chains: int) -> list[np.random.SeedSequence]:
    """One seed per chain: the grandchildren ``call.spawn(n_chains)`` of one child ``call``
    of ``rng``'s seed sequence (a Generator passed twice gives fresh chains)."""
    call = _spawnable_seed(rng).spawn(1)[0]
    return call.spawn(n_chains)


def chain_streams(rng, n_chains: int) -> tuple[list[np.random.Generator],
                                                list[np.random.Generator]]:
    """(noise, state) generators of the simulators and of the learning rules on the map
    and the loop: chain seed ``s_i`` spawns two children, the noise stream and the state
    stream (initial and restart states), so chain ``i`` of
    :func:`~predinfo_theory.learn_map` and :func:`~predinfo_theory.simulate_map` given the
    same ``rng`` start at the same random ``x0`` and see the same noise."""
    noise, state = [], []
    for child in chain_seeds(rng, n_chains):
        a, b = child.spawn(2)
        noise.append(generator(a))
        state.append(generator(b))
    return noise, state


#: the last word of a start stream's spawn key: ``SeedSequence.spawn`` counts up from 0, so
#: it never hands this child out
START_KEY = 2**32 - 1


def start_stream(gen: np.random.Generator) -> np.random.Generator:
    """The stream of a robot's random start position (Sec. 4.2: "at a random position").

    A child of ``gen``'s seed with the spawn key ``(*key, START_KEY)``: drawing from it
    changes neither ``gen``'s own draws (heading, sensor noise) nor the children that
    ``gen.spawn`` gives, so a random start leaves every other number of the run as it was.
    """
    ss = gen.bit_generator.seed_seq
    child = np.random.SeedSequence(ss.entropy, spawn_key=(*ss.spawn_key, START_KEY),
                                   pool_size=ss.pool_size)
    return np.random.Generator(type(gen.bit_generator)(child))


def robot_streams(rng, n_chains: int) -> list[np.random.Generator]:
    """Robot ``i``'s generator ``as_rng(rng).spawn(n_chains)[i]``: its heading, then its
    sensor noise in consecutive blocks (the same in ``arena.run`` and ``learn_arena``)."""
    return as_rng(rng).spawn(n_chains)


def root_seed(rng) -> np.random.SeedSequence:
    """The root SeedSequence of a sweep.

    A SeedSequence is used as it is; an int or None gives ``SeedSequence(rng)``; a Generator
    or BitGenerator contributes a fresh child of its seed sequence (as ``Generator.spawn(1)``),
    so two sweeps given one generator get independent streams.
    """
    if isinstance(rng, np.random.SeedSequence):
        return rng
    if isinstance(rng, (np.random.Generator, np.random.BitGenerator)):
        bg = rng.bit_generator if isinstance(rng, np.random.Generator) else rng
        seq = bg.seed_seq
        if not isinstance(seq, np.random.SeedSequence):
            raise ValueError(f"rng's bit generator has no SeedSequence, got {rng!r}")
        return seq.spawn(1)[0]
    bad = ValueError(f"rng must be None, an int >= 0, a SeedSequence or a Generator, "
                     f"got {rng!r}")
    if isinstance(rng, (bool, float, str, bytes)):
        raise bad
    try:
        return np.random.SeedSequence(rng)
    except (TypeError, ValueError):
        raise bad from None


def task_seed(root: np.random.SeedSequence, flat: int) -> np.random.SeedSequence:
    """Task ``flat``'s seed: the ``flat``-th child of ``root`` (without spawning them all)."""
    return np.random.SeedSequence(entropy=root.entropy, spawn_key=(*root.spawn_key, flat),
                                  pool_size=root.pool_size)
