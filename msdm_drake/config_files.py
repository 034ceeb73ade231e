"""Loading typed configs from YAML files with one-line errors.

Configs are dataclasses read with ``pydrake.common.yaml.yaml_load_typed``; any problem (a
missing or unreadable file, bad YAML, an unknown key, a wrong type, a number that is not
finite or does not fit 64 bits) becomes an :class:`~msdm_drake.errors.MsdmError` that names
the file and, where there is one, the key (``scene_sets[0].random.count``).
"""

import dataclasses
import math
import types
import typing
from pathlib import Path

import yaml

from msdm_drake.errors import MsdmError

#: Integers in a config must fit a signed 64-bit integer (Drake's C++ side reads them so).
_INT_LIMIT = 2**63
#: Largest seed a config or a command-line argument may give (seeds are 32-bit unsigned).
MAX_SEED = 2**32 - 1


class _DrakeYamlLoader(yaml.SafeLoader):
    """PyYAML's safe loader that also reads the tags of Drake's variant types
    (``focal: !FovDegrees {x: 58}``) as the plain value they tag; ``yaml_load_typed`` reads
    the tags itself."""


def _tagged_value(loader, _suffix, node):
    if isinstance(node, yaml.MappingNode):
        return loader.construct_mapping(node, deep=True)
    if isinstance(node, yaml.SequenceNode):
        return loader.construct_sequence(node, deep=True)
    return loader.construct_scalar(node)


_DrakeYamlLoader.add_multi_constructor("!", _tagged_value)


class _TagKeepingYamlLoader(yaml.SafeLoader):
    """PyYAML's safe loader that keeps the tag of a Drake variant mapping as its ``_tag`` key
    (``focal: !FovDegrees {y: 58}`` -> ``{"_tag": "!FovDegrees", "y": 58}``), a form
    ``yaml_load_typed`` reads back as the same variant."""


def _tag_kept(loader, suffix, node):
    if isinstance(node, yaml.MappingNode):
        return {"_tag": f"!{suffix}", **loader.construct_mapping(node, deep=True)}
    return _tagged_value(loader, suffix, node)


_TagKeepingYamlLoader.add_multi_constructor("!", _tag_kept)


def plain_yaml_of(text: str):
    """Plain YAML/JSON values of Drake-written YAML ``text`` (``yaml_dump_typed``), the
    variants' tags kept as ``_tag`` keys."""
    return yaml.load(text, Loader=_TagKeepingYamlLoader)  # noqa: S506 - a safe loader


def read_yaml_file(path, what: str):
    """``(text, parsed data)`` of a YAML file; :class:`MsdmError` naming the file (a ``what``
    file) and the problem: missing, unreadable, not YAML (with its line), a scalar PyYAML cannot
    build (a bad date, an integer of thousands of digits), nested too deeply."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MsdmError(f"{path}: no such {what} file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise MsdmError(f"{path}: cannot read {what} file ({e.__class__.__name__})") from None
    try:
        return text, yaml.load(text, Loader=_DrakeYamlLoader)  # noqa: S506 - a safe loader
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        at = f" at line {mark.line + 1}" if mark is not None else ""
        raise MsdmError(f"{path}: not valid YAML{at}") from None
    except RecursionError:
        raise MsdmError(f"{path}: YAML nested too deeply") from None
    except (ValueError, OverflowError) as e:  # a scalar PyYAML cannot build: a date, a huge int
        reason = str(e).splitlines()[0][:80] if str(e) else e.__class__.__name__
        raise MsdmError(f"{path}: not valid YAML (a value cannot be read: {reason})") from None


def load_config(path, schema, defaults=None, child_name: str | None = None):
    """Reads ``path`` into a ``schema`` dataclass, starting from ``defaults`` if given.

    With ``child_name`` the file is a mapping of named configs (e.g. the named scenarios of a
    scenario file, which may merge each other with YAML's ``<<:``) and the one of that name
    is read.

    The parsed YAML is checked against the dataclass's field types first (unknown keys,
    mappings, lists, scalar types, finite floats, 64-bit integers), so every refusal names
    the key; ``yaml_load_typed`` then builds the object.
    """
    text, data = read_yaml_file(path, "config")
    if not isinstance(data, dict):
        raise MsdmError(f"{path}: expected a mapping of config keys, got "
                        f"{type(data).__name__}")
    where = ""
    if child_name is not None:
        names = [k for k in data if isinstance(k, str) and not k.startswith(".")]
        if child_name not in data:
            raise MsdmError(f"{path}: no scenario named {child_name!r} (it has "
                            f"{', '.join(names) or 'none'})")
        data, where = data[child_name], child_name
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise MsdmError(f"{path}: {child_name}: expected a mapping of config keys, got "
                            f"{type(data).__name__}")
    problem = _mismatch(data, schema, where)
    if problem:
        raise MsdmError(f"{path}: {problem}")
    # Imported here, not at the top: keeps `msdm --help` fast.
    from pydrake.common.yaml import yaml_load_typed

    try:
        kwargs = {"schema": schema} if defaults is None else {"defaults": defaults}
        if child_name is not None:
            kwargs["child_name"] = child_name
        return yaml_load_typed(data=text, **kwargs)
    except Exception as e:  # noqa: BLE001 - whatever Drake's reader raises is a file problem
        message = str(e).splitlines()[0] if str(e) else e.__class__.__name__
        raise MsdmError(f"{path}: {message}") from None


def _mismatch(value, annotation, where: str) -> str:
    """Why ``value`` (parsed YAML) does not fit the type ``annotation``; "" when it fits."""
    name = where or "the file"
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        options = [a for a in typing.get_args(annotation) if a is not type(None)]
        if value is None:
            return ""
        return _mismatch(value, options[0], where) if len(options) == 1 else ""
    if dataclasses.is_dataclass(annotation):
        if not isinstance(value, dict):
            return f"{name} must be a mapping of keys, got {_show(value)}"
        hints = typing.get_type_hints(annotation)
        fields = {f.name for f in dataclasses.fields(annotation)}
        for key, item in value.items():
            if not isinstance(key, str):
                return f"{where + ': ' if where else ''}key {_show(key)} must be a string"
            if key not in fields:
                return f"{_join(where, key)}: unknown key (known: {', '.join(sorted(fields))})"
            problem = _mismatch(item, hints[key], _join(where, key))
            if problem:
                return problem
        return ""
    if origin is list:
        if not isinstance(value, list):
            return f"{name} must be a list, got {_show(value)}"
        (item_type,) = typing.get_args(annotation) or (object,)
        for i, item in enumerate(value):
            problem = _mismatch(item, item_type, f"{name}[{i}]")
            if problem:
                return problem
        return ""
    return _scalar_mismatch(value, annotation, name)


def _scalar_mismatch(value, annotation, name: str) -> str:
    if annotation is bool:
        if isinstance(value, bool):
            return ""
        return f"{name} must be true or false, got {_show(value)}"
    if annotation is int:
        if isinstance(value, bool) or not isinstance(value, int):
            return f"{name} must be an integer, got {_show(value)}"
        if not -_INT_LIMIT <= value < _INT_LIMIT:
            return f"{name} does not fit a 64-bit integer"
        return ""
    if annotation is float:
        if isinstance(value, str):  # PyYAML reads 1e-3 as a string; yaml_load_typed converts it
            try:
                value = float(value)
            except ValueError:
                return f"{name} must be a number, got {_show(value)}"
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return f"{name} must be a number, got {_show(value)}"
        if isinstance(value, int) and not -_INT_LIMIT <= value < _INT_LIMIT:
            return f"{name} is too large"
        if not math.isfinite(value):
            return f"{name} must be a finite number, got {value}"
        return ""
    if annotation is str:
        return "" if isinstance(value, str) else f"{name} must be a string, got {_show(value)}"
    return ""


def _join(where: str, key: str) -> str:
    """The key path ``where.key``; a key that is no identifier is quoted (no raw newlines)."""
    key = key if key.isidentifier() else repr(key)
    return f"{where}.{key}" if where else key


def _show(value) -> str:
    """A short description of a parsed YAML value for a one-line message."""
    try:
        text = repr(value)
    except ValueError:  # an integer with more digits than Python converts
        text = "(too many digits)"
    return f"{type(value).__name__} {text if len(text) <= 40 else text[:37] + '...'}"


class PicklesDrakeConfigs:
    """Mixin for a config dataclass with fields of Drake's own config types
    (``MultibodyPlantConfig``, ``SimulatorConfig``, ...), which do not pickle: those fields
    travel as their YAML (``yaml_dump_typed``), so that the config reaches worker processes."""

    def _drake_fields(self) -> dict:
        hints = typing.get_type_hints(type(self))
        return {f.name: hints[f.name] for f in dataclasses.fields(self)
                if hasattr(hints[f.name], "__fields__")
                and not dataclasses.is_dataclass(hints[f.name])}

    def __getstate__(self) -> dict:
        from pydrake.common.yaml import yaml_dump_typed

        state = dict(self.__dict__)
        for name in self._drake_fields():
            state[name] = yaml_dump_typed(state[name])
        return state

    def __setstate__(self, state: dict) -> None:
        from pydrake.common.yaml import yaml_load_typed

        state = dict(state)
        self.__dict__.update(state)
        for name, schema in self._drake_fields().items():
            self.__dict__[name] = yaml_load_typed(schema=schema, data=state[name])
