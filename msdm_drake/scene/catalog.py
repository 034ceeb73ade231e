"""The object catalog: the 14 YCB classes of docs/design.md built from primitives.

Each class is a rigid compound of boxes and cylinders whose outer dimensions, mass and
friction follow the real YCB objects (Calli et al. 2015). Geometry is expressed in the object
frame O: origin at the centre of the object's bottom face, z up, x along the object's width,
y along its depth. A scene object's ``scale`` multiplies every length (mass scales with
volume).

A user may instead point the catalog at a folder holding one ``<class_name>.obj`` per class;
those meshes (metres, origin at the centre of the bottom face) replace the primitives for
rendering and contact, and ground truth then uses a point-in-mesh test.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.files import write_text_atomic


@dataclass(frozen=True)
class Part:
    """One primitive of an object, in the object frame O.

    Attributes:
        kind: ``"box"`` or ``"cylinder"`` (cylinder axis along z of the part).
        size: box (dx, dy, dz) or cylinder (diameter, diameter, height), metres.
        xyz: centre of the part in O, metres.
    """

    kind: str
    size: tuple[float, float, float]
    xyz: tuple[float, float, float]

    def volume(self) -> float:
        """Analytic volume, cubic metres."""
        dx, dy, dz = self.size
        if self.kind == "box":
            return dx * dy * dz
        return np.pi * (dx / 2) ** 2 * dz

    def contains(self, p_O: np.ndarray) -> np.ndarray:
        """Boolean mask of points ``p_O`` (..., 3) inside the part (closed set)."""
        d = np.asarray(p_O) - np.asarray(self.xyz)
        dx, dy, dz = self.size
        if self.kind == "box":
            return (np.abs(d[..., 0]) <= dx / 2) & (np.abs(d[..., 1]) <= dy / 2) & (
                np.abs(d[..., 2]) <= dz / 2
            )
        return (d[..., 0] ** 2 + d[..., 1] ** 2 <= (dx / 2) ** 2) & (np.abs(d[..., 2]) <= dz / 2)

    def scaled(self, s: float) -> "Part":
        return Part(self.kind, tuple(s * v for v in self.size), tuple(s * v for v in self.xyz))


@dataclass(frozen=True)
class ObjectClass:
    """A catalog entry.

    Attributes:
        id: stable class id (1..14), also the RenderLabel of its geometry.
        name: class name as used in scene files.
        parts: primitives in the object frame O at scale 1.
        mass: kg at scale 1.
        friction: Coulomb friction coefficient (static = dynamic) against cardboard/wood.
        color: RGBA for illustration.
        scales: scale variants the samplers draw from.
        mesh: optional user OBJ replacing the primitives.
    """

    id: int
    name: str
    parts: tuple[Part, ...]
    mass: float
    friction: float
    color: tuple[float, float, float, float]
    scales: tuple[float, ...] = (0.9, 1.0, 1.1)
    mesh: Path | None = None

    def scaled_parts(self, scale: float = 1.0) -> tuple[Part, ...]:
        return tuple(p.scaled(scale) for p in self.parts)

    def height(self, scale: float = 1.0) -> float:
        """Height of the object above its bottom face, metres."""
        return max(p.xyz[2] + p.size[2] / 2 for p in self.scaled_parts(scale))

    def footprint_radius(self, scale: float = 1.0) -> float:
        """Radius of a vertical cylinder about O's z axis that encloses the object, metres."""
        r = 0.0
        for p in self.scaled_parts(scale):
            if p.kind == "box":
                corners = np.array([[sx * p.size[0] / 2, sy * p.size[1] / 2]
                                    for sx in (-1, 1) for sy in (-1, 1)]) + np.array(p.xyz[:2])
                r = max(r, float(np.max(np.linalg.norm(corners, axis=1))))
            else:
                r = max(r, float(np.linalg.norm(p.xyz[:2])) + p.size[0] / 2)
        return r

    def volume(self, scale: float = 1.0) -> float:
        """Analytic volume of the (non-overlapping) parts, cubic metres."""
        return sum(p.volume() for p in self.scaled_parts(scale))

    def contains(self, p_O: np.ndarray, scale: float = 1.0) -> np.ndarray:
        """Boolean mask of points ``p_O`` (..., 3), object frame, inside the object."""
        inside = np.zeros(np.shape(p_O)[:-1], dtype=bool)
        for part in self.scaled_parts(scale):
            inside |= part.contains(p_O)
        return inside


def _box(dx, dy, dz, z0=0.0, x=0.0, y=0.0) -> Part:
    return Part("box", (dx, dy, dz), (x, y, z0 + dz / 2))


def _cyl(d, h, z0=0.0, x=0.0, y=0.0) -> Part:
    return Part("cylinder", (d, d, h), (x, y, z0 + h / 2))


# Dimensions (m) and masses (kg) from the YCB object set's published table.
_CLASSES = (
    ObjectClass(1, "master_chef_can", (_cyl(0.102, 0.139),), 0.414, 0.5, (0.2, 0.3, 0.8, 1)),
    ObjectClass(2, "cracker_box", (_box(0.060, 0.158, 0.210),), 0.411, 0.6, (0.9, 0.2, 0.1, 1)),
    ObjectClass(3, "sugar_box", (_box(0.038, 0.089, 0.175),), 0.514, 0.6, (0.95, 0.9, 0.3, 1)),
    ObjectClass(4, "tomato_soup_can", (_cyl(0.066, 0.101),), 0.349, 0.5, (0.8, 0.1, 0.1, 1)),
    ObjectClass(5, "mustard_bottle",
                (_box(0.058, 0.095, 0.160), _cyl(0.030, 0.030, z0=0.160, y=0.015)),
                0.603, 0.5, (1.0, 0.85, 0.0, 1)),
    ObjectClass(6, "tuna_fish_can", (_cyl(0.085, 0.033),), 0.171, 0.5, (0.3, 0.5, 0.9, 1)),
    ObjectClass(7, "pudding_box", (_box(0.035, 0.110, 0.089),), 0.187, 0.6, (0.55, 0.35, 0.2, 1)),
    ObjectClass(8, "gelatin_box", (_box(0.028, 0.085, 0.073),), 0.097, 0.6, (0.9, 0.4, 0.6, 1)),
    ObjectClass(9, "potted_meat_can", (_box(0.050, 0.097, 0.082),), 0.370, 0.5,
                (0.2, 0.4, 0.7, 1)),
    ObjectClass(10, "bleach_cleanser",
                (_box(0.065, 0.098, 0.220), _cyl(0.035, 0.030, z0=0.220)),
                1.131, 0.5, (0.95, 0.95, 0.95, 1)),
    ObjectClass(11, "chips_can", (_cyl(0.075, 0.250),), 0.205, 0.5, (0.9, 0.5, 0.1, 1)),
    ObjectClass(12, "mug",
                (_cyl(0.080, 0.082), _box(0.018, 0.012, 0.055, z0=0.014, x=0.049)),
                0.118, 0.6, (0.7, 0.1, 0.1, 1)),
    ObjectClass(13, "windex_bottle",
                (_box(0.080, 0.105, 0.215), _box(0.030, 0.060, 0.055, z0=0.215, y=-0.010)),
                1.022, 0.5, (0.2, 0.6, 0.95, 1)),
    ObjectClass(14, "wood_block", (_box(0.085, 0.085, 0.200),), 0.729, 0.7, (0.8, 0.65, 0.4, 1)),
)

#: Number of object classes; semantic maps add background (id 0) for 15 labels in all.
NUM_OBJECT_CLASSES = len(_CLASSES)
CLASS_NAMES = ("background",) + tuple(c.name for c in _CLASSES)


@dataclass(frozen=True)
class Catalog:
    """The classes available to scenes, by name and by id."""

    classes: tuple[ObjectClass, ...] = field(default=_CLASSES)

    def by_name(self, name: str) -> ObjectClass:
        for c in self.classes:
            if c.name == name:
                return c
        known = ", ".join(c.name for c in self.classes)
        raise MsdmError(f"unknown class {name!r} (known: {known})")

    def by_id(self, class_id: int) -> ObjectClass:
        for c in self.classes:
            if c.id == class_id:
                return c
        raise MsdmError(f"unknown class id {class_id}")

    @staticmethod
    def with_meshes(folder: str | Path, cache: str | Path | None = None) -> "Catalog":
        """The built-in catalog, with each class whose ``<name>.obj`` is in ``folder`` using it.

        A mesh's geometry replaces the primitives for rendering, contact and ground truth.
        Drake's VTK renderer needs vertex normals: a mesh without them is re-exported with
        normals once into ``cache`` (default: ``<MSDM_CACHE_DIR>/user_meshes``).
        """
        folder = Path(folder)
        if not folder.is_dir():
            raise MsdmError(f"{folder}: mesh folder does not exist")
        classes = []
        for c in _CLASSES:
            mesh = folder / f"{c.name}.obj"
            if mesh.exists():
                classes.append(ObjectClass(**{**c.__dict__, "mesh": _with_normals(mesh, cache)}))
            else:
                classes.append(c)
        return Catalog(tuple(classes))


def _with_normals(mesh: Path, cache: str | Path | None) -> Path:
    """``mesh`` itself if it has vertex normals, else a cached copy with normals."""
    import hashlib

    import trimesh

    from msdm_drake.scene.cache import cache_root

    text = mesh.read_bytes()
    if b"\nvn " in text:
        return mesh
    digest = hashlib.sha256(text).hexdigest()[:16]
    out = Path(cache or cache_root()) / "user_meshes" / f"{mesh.stem}-{digest}.obj"
    if not out.exists():
        try:
            loaded = trimesh.load(mesh, force="mesh")
        except Exception as e:  # trimesh raises many types for a malformed file
            raise MsdmError(f"{mesh}: not a readable OBJ mesh ({e.__class__.__name__})") from None
        write_text_atomic(out, trimesh.exchange.obj.export_obj(loaded, include_normals=True))
    return out


DEFAULT_CATALOG = Catalog()
