"""Loading typed configs from YAML files with one-line errors.

Configs are dataclasses read with ``pydrake.common.yaml.yaml_load_typed``; any problem (a
missing or unreadable file, bad YAML, an unknown key, a wrong type) becomes an
:class:`~msdm_drake.errors.MsdmError` that names the file.
"""

from pathlib import Path

import yaml
from pydrake.common.yaml import yaml_load_typed

from msdm_drake.errors import MsdmError


def read_yaml_file(path, what: str):
    """``(text, parsed data)`` of a YAML file; :class:`MsdmError` naming the file (a ``what``
    file) and the problem: missing, unreadable, not YAML (with its line), nested too deeply."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MsdmError(f"{path}: no such {what} file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise MsdmError(f"{path}: cannot read {what} file ({e.__class__.__name__})") from None
    try:
        return text, yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        at = f" at line {mark.line + 1}" if mark is not None else ""
        raise MsdmError(f"{path}: not valid YAML{at}") from None
    except RecursionError:
        raise MsdmError(f"{path}: YAML nested too deeply") from None


def load_config(path, schema, defaults=None):
    """Reads ``path`` into a ``schema`` dataclass, starting from ``defaults`` if given."""
    text, data = read_yaml_file(path, "config")
    if not isinstance(data, dict):
        raise MsdmError(f"{path}: expected a mapping of config keys, got "
                        f"{type(data).__name__}")
    try:
        kwargs = {"schema": schema} if defaults is None else {"defaults": defaults}
        return yaml_load_typed(data=text, **kwargs)
    except (RuntimeError, ValueError, TypeError) as e:
        message = str(e).splitlines()[0] if str(e) else e.__class__.__name__
        raise MsdmError(f"{path}: {message}") from None
