"""Reading a JSON file that names its format (``"format": ...``): dataset manifests
(``map_dataset``, ``push_dataset``) and model cards (``weights``)."""

import json
from pathlib import Path

from msdm_drake.errors import MsdmError


def read_format_json(path: Path, file_format: str, noun: str, missing: str,
                     label: str | None = None) -> dict:
    """The JSON object in ``path``, whose ``format`` must be ``file_format``.

    Raises:
        MsdmError: ``missing`` when there is no such file; ``"<label> is not valid JSON
            (...)"``; ``"<label> is not an <file_format> <noun>"`` when it is not an object
            of that format (``label`` names the file in messages; default: ``path``).
    """
    label = str(path) if label is None else label
    if not path.is_file():
        raise MsdmError(missing)
    try:
        data = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise MsdmError(f"{label} is not valid JSON ({e})") from e
    if not isinstance(data, dict) or data.get("format") != file_format:
        raise MsdmError(f"{label} is not an {file_format} {noun}")
    return data
