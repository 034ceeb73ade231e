"""Gymnasium environment over the episode Diagram: ``msdm/ShelfMapping-v0``.

Importing this package registers the environment with Gymnasium (the optional ``gym``
extra: ``pip install -e ".[gym]"``)::

    import gymnasium
    import msdm_drake.gym  # noqa: F401  (registers msdm/ShelfMapping-v0)

    env = gymnasium.make("msdm/ShelfMapping-v0", scenes="experiments/scenes/hard_tune")

or without the import, ``gymnasium.make("msdm_drake.gym:msdm/ShelfMapping-v0")``. The
spaces, reward and determinism: :mod:`msdm_drake.gym.shelf_mapping_env` and docs/gym.md.
"""

from msdm_drake.errors import MsdmError

try:
    import gymnasium
except ImportError as error:  # pragma: no cover - depends on the installed extras
    raise MsdmError("msdm_drake.gym needs Gymnasium: pip install -e \".[gym]\"") from error

ENV_ID = "msdm/ShelfMapping-v0"

if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID,
                       entry_point="msdm_drake.gym.shelf_mapping_env:ShelfMappingEnv",
                       disable_env_checker=False)

__all__ = ["ENV_ID"]
