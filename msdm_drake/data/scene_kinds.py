"""The kinds of scene a dataset can mix, and which kind scene ``i`` of a dataset is."""

#: Scene kinds a map dataset can mix: the sampler's (random, structured, and the authors'
#: dense and hard); the handcrafted templates (an occluder row hiding an object,
#: :func:`~msdm_drake.scene.handcrafted.sample_handcrafted`); and ``pushed``, a random or
#: structured scene as one executed push left it (:mod:`~msdm_drake.data.pushed_scenes`).
KINDS = ("random", "structured", "dense", "hard", "handcrafted", "pushed")
#: The kinds of a dataset that names none (and of every push dataset).
DEFAULT_KINDS = ("random", "structured")


def scene_kind(i: int, kinds: tuple[str, ...] = DEFAULT_KINDS) -> str:
    """Scene ``i``'s kind: ``kinds`` cycled (by default even indices random, odd
    structured)."""
    return kinds[i % len(kinds)]
