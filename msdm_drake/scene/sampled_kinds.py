"""The kinds of scene :func:`~msdm_drake.scene.sampler.sample_scene` draws (names only, so that
the command line lists them without importing Drake)."""

#: Every kind the sampler draws (see :mod:`msdm_drake.scene.sampler`).
SCENE_KINDS = ("random", "structured", "dense", "hard")
#: The kinds placed by the authors' density rule: their object count follows from the cover.
DENSE_KINDS = ("dense", "hard")
