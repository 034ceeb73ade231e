"""Loading typed configs from YAML files with one-line errors.

Configs are dataclasses read with ``pydrake.common.yaml.yaml_load_typed``; any problem (a
missing or unreadable file, bad YAML, an unknown key, a wrong type) becomes an
:class:`~msdm_drake.errors.MsdmError` that names the file.
"""

from pathlib import Path

import yaml
from pydrake.common.yaml import yaml_load_typed

from msdm_drake.errors import MsdmError


def load_config(path, schema, defaults=None):
    """Reads ``path`` into a ``schema`` dataclass, starting from ``defaults`` if given."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MsdmError(f"{path}: no such config file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise MsdmError(f"{path}: cannot read config file ({e.__class__.__name__})") from None
    try:
        data = yaml.safe_load(text)
    except (yaml.YAMLError, RecursionError):
        raise MsdmError(f"{path}: not valid YAML") from None
    if not isinstance(data, dict):
        raise MsdmError(f"{path}: expected a mapping of config keys, got "
                        f"{type(data).__name__}")
    try:
        kwargs = {"schema": schema} if defaults is None else {"defaults": defaults}
        return yaml_load_typed(data=text, **kwargs)
    except (RuntimeError, ValueError, TypeError) as e:
        message = str(e).splitlines()[0] if str(e) else e.__class__.__name__
        raise MsdmError(f"{path}: {message}") from None
