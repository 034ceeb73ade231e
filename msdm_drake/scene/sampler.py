"""Random and structured shelf scenes (paper sec. III-A), as poses in the shelf frame S.

Every sampled object stands on the board (or, in random scenes, lies on its side) at its exact
resting height, and no two objects' 2D footprints (convex hulls of their outlines projected on
the board, in S) come closer than :attr:`SamplerConfig.margin`. Objects do not touch the walls
and do not overhang the board's front edge. A sampled scene is therefore geometrically valid
as it is; :mod:`msdm_drake.scene.settle` lets physics put it to rest.

``random`` scenes: a number of objects drawn uniformly in ``[min_objects, max_objects]``, each
of a class drawn by :attr:`SamplerConfig.class_weights`, with a scale variant, a uniform yaw
and, with :attr:`SamplerConfig.lying_probability`, lying on its side (single-part boxes on
their broadest face; single-part cylinders taller than wide on their mantle). Positions are
uniform on the board; an object whose footprint collides with earlier ones is redrawn up to
:attr:`SamplerConfig.placement_tries` times and then dropped.

``structured`` scenes look like a grocery shelf. The objects are shared out among 2 to
``max_groups`` *blocks* (one block for a single object). The board is filled from left to
right with *sections*; a section holds one block or, with
:attr:`SamplerConfig.two_block_probability`, two blocks one behind the other. A block is a
grid of items of one class and one scale variant: 1..``max_facings`` columns side by side
along x ("facings") and 1..``max_depth`` items one behind another along y, all facing front
(broad side toward -y of S), spaced :attr:`SamplerConfig.item_gap` apart. Class dependencies:

1. **Families go together**: the class of each new block is drawn by ``class_weights``
   multiplied by :attr:`SamplerConfig.same_family_weight` when it is of the same family
   (:data:`CLASS_FAMILIES`: cans, boxes, bottles, other) as the previous block, so cans tend to
   stand next to cans and bottles next to bottles.
2. **One group per class**: a class already used by a block is not drawn again while unused
   classes of non-zero weight remain.
3. **Tall behind short**: in a two-block section the taller class stands behind the shorter
   one with :attr:`SamplerConfig.tall_behind_probability` (otherwise in front of it, hiding it).
4. **Stocked from the back or faced forward**: a section's blocks are pushed against the back
   wall, or with :attr:`SamplerConfig.faced_probability` pulled forward to the front edge.
5. **Gaps and jitter**: every item but the first of its block is left out with
   :attr:`SamplerConfig.gap_probability`; items get a uniform jitter of up to
   ``jitter_xy`` metres and ``jitter_yaw_deg`` degrees, kept on the board (an item whose
   jittered footprint would collide with a neighbour is dropped).

Sections follow each other along x, :attr:`SamplerConfig.section_gap` apart, from a random
offset; a section that no longer fits in the remaining width is narrowed to fewer facings, or
ends the scene. The scene holds at most the requested number of objects and at least one.
Both kinds hide objects behind others as seen from the front (the robot's side, -y of S).

``dense`` scenes follow the authors' density rule (``shelf_gym``'s ``object_utils.py``): a
share of the board is drawn uniformly from :attr:`SamplerConfig.dense_cover` (their
[0.35, 0.40]) and upright objects (classes by ``class_weights``, scale variants, uniform yaw)
are placed at uniform positions until their footprints (outline areas) cover that share,
at most :attr:`SamplerConfig.dense_max_objects` (their 25); a draw that finds no free place
in ``placement_tries`` positions counts as a miss, and ``placement_tries`` misses in a row
end the scene. ``hard`` scenes are dense scenes whose tall objects (at least
:attr:`SamplerConfig.hard_tall_height`) stand in the front half of the board and the
others in the back half: "large classes in front, small ones behind". The object count
(``n_objects``) does not apply to either.
"""

import dataclasses
import functools
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed
from pydrake.math import RollPitchYaw
from scipy.spatial import ConvexHull

from msdm_drake.errors import MsdmError
from msdm_drake.scene.catalog import DEFAULT_CATALOG, Catalog, ObjectClass
from msdm_drake.scene.sampled_kinds import DENSE_KINDS, SCENE_KINDS
from msdm_drake.scene.scene_file import SCALE_RANGE, Scene, SceneObject
from msdm_drake.scene.scene_geometry import hull_points_O
from msdm_drake.scene.shelf import TALL_CLEAR_HEIGHT, WORKSPACE_MAX, WORKSPACE_MIN

#: Most objects a caller may ask for (a shelf holds a few dozen at most; more only slows the
#: placement loop down).
MAX_REQUESTED_OBJECTS = 100

#: Product family of each class, for the structured sampler's co-occurrence rule.
CLASS_FAMILIES = {
    "master_chef_can": "can", "tomato_soup_can": "can", "tuna_fish_can": "can",
    "potted_meat_can": "can", "chips_can": "can",
    "cracker_box": "box", "sugar_box": "box", "pudding_box": "box", "gelatin_box": "box",
    "mustard_bottle": "bottle", "bleach_cleanser": "bottle", "windex_bottle": "bottle",
    "mug": "other", "wood_block": "other",
}


#: Outline points of a class at a scale (cached: a mesh class loads its OBJ once).
_hull_points_O = functools.lru_cache(maxsize=256)(hull_points_O)


@dataclasses.dataclass
class SamplerConfig:
    """How scenes are sampled (load from YAML with :func:`load_sampler_config`).

    Attributes:
        kind: ``"random"`` or ``"structured"``, used when :func:`sample_scene` gets no kind.
        max_objects: most objects in a scene.
        min_objects: fewest objects a scene is asked for (placement may still drop some,
            never the first).
        class_weights: relative weight of a class name; classes not listed weigh 1.0,
            weight 0 excludes a class.
        scale_variants: draw each object's (block's) scale from its class's ``scales``;
            otherwise every scale is 1.0.
        margin: least gap between two objects' footprints, metres.
        wall_margin: least gap between a footprint and the side walls, back wall and the
            board's front edge, metres.
        placement_tries: positions tried per random object before it is dropped.
        lying_probability: chance that a random object that can lie (single-part box, or
            single-part cylinder taller than wide) lies on its side.
        max_facings: most columns (along x) of a structured block.
        max_groups: most blocks (class groups) in a structured scene; scenes of two or
            more objects have at least two.
        max_depth: most items one behind another (along y) in a structured block.
        item_gap: nominal gap between neighbouring items of a block, metres.
        section_gap: gap between neighbouring sections, metres.
        two_block_probability: chance that a section holds two blocks, one behind the other.
        same_family_weight: weight factor for a block's class of the previous block's family.
        tall_behind_probability: chance that the taller block of a section stands behind.
        faced_probability: chance that a section is pulled forward to the front edge
            instead of pushed to the back wall.
        gap_probability: chance that an item (not the first of its block) is left out.
        jitter_xy: largest position jitter of a structured item along x and y, metres.
        jitter_yaw_deg: largest yaw jitter of a structured item, degrees.
        dense_cover: ``[low, high]``: a dense or hard scene's footprints cover a share of the
            board drawn uniformly from this range.
        dense_max_objects: most objects in a dense or hard scene.
        hard_tall_height: in a hard scene, objects at least this tall (m, upright) stand in
            the front half of the board, the others in the back half.
    """

    kind: str = "random"
    max_objects: int = 15
    min_objects: int = 1
    class_weights: dict[str, float] = dataclasses.field(default_factory=dict)
    scale_variants: bool = True
    margin: float = 0.004
    wall_margin: float = 0.005
    placement_tries: int = 50
    lying_probability: float = 0.1
    max_facings: int = 3
    max_groups: int = 5
    max_depth: int = 4
    item_gap: float = 0.012
    section_gap: float = 0.025
    two_block_probability: float = 0.4
    same_family_weight: float = 4.0
    tall_behind_probability: float = 0.8
    faced_probability: float = 0.5
    gap_probability: float = 0.1
    jitter_xy: float = 0.003
    jitter_yaw_deg: float = 2.0
    dense_cover: list[float] = dataclasses.field(default_factory=lambda: [0.35, 0.40])
    dense_max_objects: int = 25
    hard_tall_height: float = 0.15

    def validate(self, catalog: Catalog = DEFAULT_CATALOG) -> None:
        """Raises :class:`MsdmError` naming the first bad setting."""
        if self.kind not in SCENE_KINDS:
            raise MsdmError(f"sampler config: kind must be one of {SCENE_KINDS}, got {self.kind!r}")
        if not 1 <= self.min_objects <= self.max_objects:
            raise MsdmError(f"sampler config: need 1 <= min_objects <= max_objects, got "
                            f"{self.min_objects} and {self.max_objects}")
        names = {c.name for c in catalog.classes}
        for name, w in self.class_weights.items():
            if name not in names:
                raise MsdmError(f"sampler config: class_weights: unknown class {name!r}")
            if not np.isfinite(w) or w < 0:
                raise MsdmError(f"sampler config: class_weights[{name!r}] must be a finite "
                                f"number >= 0, got {w}")
        if not any(self.class_weights.get(n, 1.0) > 0 for n in names):
            raise MsdmError("sampler config: class_weights exclude every class")
        for name in ("lying_probability", "two_block_probability", "tall_behind_probability",
                     "faced_probability", "gap_probability"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise MsdmError(f"sampler config: {name} must be in [0, 1], "
                                f"got {getattr(self, name)}")
        for name in ("margin", "wall_margin", "item_gap", "section_gap", "jitter_xy",
                     "jitter_yaw_deg", "same_family_weight"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0):
                raise MsdmError(f"sampler config: {name} must be a finite number >= 0, "
                                f"got {value}")
        if not (len(self.dense_cover) == 2
                and 0.0 < self.dense_cover[0] <= self.dense_cover[1] < 1.0):
            raise MsdmError(f"sampler config: dense_cover must be [low, high] with "
                            f"0 < low <= high < 1, got {self.dense_cover}")
        if not np.isfinite(self.hard_tall_height) or self.hard_tall_height <= 0:
            raise MsdmError(f"sampler config: hard_tall_height must be a finite number > 0, "
                            f"got {self.hard_tall_height}")
        for name in ("placement_tries", "max_facings", "max_groups", "max_depth",
                     "dense_max_objects"):
            if getattr(self, name) < 1:
                raise MsdmError(f"sampler config: {name} must be >= 1, got {getattr(self, name)}")


def load_sampler_config(path: str | Path) -> SamplerConfig:
    """Reads a :class:`SamplerConfig` from YAML; any problem is a :class:`MsdmError`."""
    path = Path(path)
    try:
        config = yaml_load_typed(schema=SamplerConfig, filename=str(path))
    except (RuntimeError, ValueError, TypeError) as e:
        raise MsdmError(f"{path}: bad sampler config ({str(e).splitlines()[0]})") from None
    try:
        config.validate()
    except MsdmError as e:
        raise MsdmError(f"{path}: {e}") from None
    return config


@dataclasses.dataclass(frozen=True)
class _Footprint:
    """An object's outline on the board: convex polygon (k, 2) in S, metres."""

    polygon: np.ndarray

    @property
    def centre(self) -> np.ndarray:
        return self.polygon.mean(axis=0)

    @property
    def area(self) -> float:
        """Area of the outline, m² (shoelace formula)."""
        x, y = self.polygon[:, 0], self.polygon[:, 1]
        return float(0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))

    @property
    def radius(self) -> float:
        return float(np.max(np.linalg.norm(self.polygon - self.centre, axis=1)))

    def shifted(self, xy) -> "_Footprint":
        return _Footprint(self.polygon + np.asarray(xy))

    def clear_of(self, other: "_Footprint", gap: float) -> bool:
        """True when the two outlines are at least ``gap`` apart (separating-axis test)."""
        if np.linalg.norm(self.centre - other.centre) > self.radius + other.radius + gap:
            return True
        for poly in (self.polygon, other.polygon):
            edges = np.roll(poly, -1, axis=0) - poly
            normals = np.stack([edges[:, 1], -edges[:, 0]], axis=1)
            normals /= np.linalg.norm(normals, axis=1, keepdims=True)
            a, b = self.polygon @ normals.T, other.polygon @ normals.T
            separation = np.maximum(b.min(axis=0) - a.max(axis=0), a.min(axis=0) - b.max(axis=0))
            if np.any(separation >= gap):
                return True
        return False


@dataclasses.dataclass(frozen=True)
class _Posed:
    """A class at a scale and orientation, with its resting height and outline at x = y = 0."""

    cls: ObjectClass
    scale: float
    rpy_deg: tuple[float, float, float]
    z: float
    footprint: _Footprint

    @staticmethod
    def make(cls: ObjectClass, scale: float, rpy_deg) -> "_Posed":
        R = RollPitchYaw(np.deg2rad(rpy_deg)).ToRotationMatrix().matrix()
        p = _hull_points_O(cls, scale) @ R.T
        xy = p[:, :2]
        return _Posed(cls, scale, tuple(float(v) for v in rpy_deg), float(0.0 - p[:, 2].min()),
                      _Footprint(xy[ConvexHull(xy).vertices]))

    @property
    def extent(self) -> np.ndarray:
        """Size of the outline along x and y of S, metres."""
        return np.ptp(self.footprint.polygon, axis=0)

    def at(self, xy) -> tuple[SceneObject, _Footprint]:
        obj = SceneObject(self.cls.name, (float(xy[0]), float(xy[1]), self.z), self.rpy_deg,
                          self.scale)
        return obj, self.footprint.shifted(xy)

    def xy_range(self, wall_margin: float) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper bounds of x, y that keep the outline on the board, metres."""
        lo = WORKSPACE_MIN[:2] + wall_margin - self.footprint.polygon.min(axis=0)
        hi = WORKSPACE_MAX[:2] - wall_margin - self.footprint.polygon.max(axis=0)
        return lo, hi


class _Layout:
    """Objects placed so far and their outlines."""

    def __init__(self, gap: float):
        self.gap = gap
        self.objects: list[SceneObject] = []
        self.footprints: list[_Footprint] = []

    def try_add(self, obj: SceneObject, footprint: _Footprint) -> bool:
        if not all(footprint.clear_of(f, self.gap) for f in self.footprints):
            return False
        self.objects.append(obj)
        self.footprints.append(footprint)
        return True


def _draw_scale(rng: np.random.Generator, cls: ObjectClass, config: SamplerConfig) -> float:
    if not config.scale_variants:
        return 1.0
    scales = [s for s in cls.scales if SCALE_RANGE[0] <= s <= SCALE_RANGE[1]] or [1.0]
    return float(rng.choice(scales))


def _lying_rpy(cls: ObjectClass, scale: float) -> tuple[float, float] | None:
    """Roll and pitch (degrees) that lay a single-part class on its side, or None."""
    if len(cls.parts) != 1 or cls.mesh is not None:
        return None
    dx, dy, dz = cls.scaled_parts(scale)[0].size
    if cls.parts[0].kind == "cylinder":
        return (90.0, 0.0) if dz > dx else None
    return (0.0, 90.0) if dx <= dy else (90.0, 0.0)


#: Headroom an object keeps below the top board, metres.
HEADROOM = 0.01


def fits_upright(cls: ObjectClass, clear_height: float) -> bool:
    """Whether every scale variant of ``cls`` stands upright in a compartment of
    ``clear_height`` with :data:`HEADROOM` to spare."""
    return max(cls.height(s) for s in cls.scales) + HEADROOM <= clear_height + 1e-9


def lowest_clear_height(catalog: Catalog = DEFAULT_CATALOG, step: float = 0.01) -> float:
    """The lowest clear height, a whole number of ``step``, that every class of ``catalog``
    fits upright in with :data:`HEADROOM` to spare, metres."""
    tallest = max(max(c.height(s) for s in c.scales) for c in catalog.classes)
    return float(np.ceil((tallest + HEADROOM) / step - 1e-9) * step)


def _class_weights(catalog: Catalog, config: SamplerConfig,
                   clear_height: float = TALL_CLEAR_HEIGHT) -> np.ndarray:
    """Each class's weight; 0 for a class too tall for the compartment."""
    weights = np.array([config.class_weights.get(c.name, 1.0) if fits_upright(c, clear_height)
                        else 0.0 for c in catalog.classes])
    if not weights.sum() > 0:
        raise MsdmError(f"no class of the catalog fits a compartment {clear_height:g} m tall")
    return weights


def _sample_random(rng, n: int, config: SamplerConfig, catalog: Catalog,
                   clear_height: float) -> list[SceneObject]:
    weights = _class_weights(catalog, config, clear_height)
    layout = _Layout(config.margin)
    for _ in range(n):
        cls = catalog.classes[rng.choice(len(weights), p=weights / weights.sum())]
        scale = _draw_scale(rng, cls, config)
        lying = _lying_rpy(cls, scale) if rng.random() < config.lying_probability else None
        roll, pitch = lying or (0.0, 0.0)
        for _ in range(config.placement_tries):
            posed = _Posed.make(cls, scale, (roll, pitch, rng.uniform(-180.0, 180.0)))
            lo, hi = posed.xy_range(config.wall_margin)
            if np.any(lo > hi):
                continue
            if layout.try_add(*posed.at(rng.uniform(lo, hi))):
                break
    return layout.objects


def board_area() -> float:
    """Area of the board inside the walls, m²."""
    return float(np.prod(WORKSPACE_MAX[:2] - WORKSPACE_MIN[:2]))


def footprint_cover(scene: Scene, catalog: Catalog = DEFAULT_CATALOG) -> float:
    """Share of the board that the objects' footprints (outline areas, overlaps counted
    twice) cover."""
    area = sum(_Posed.make(catalog.by_name(o.class_name), o.scale, o.rpy_deg).footprint.area
               for o in scene.objects)
    return area / board_area()


def _sample_dense(rng, config: SamplerConfig, catalog: Catalog, hard: bool,
                  clear_height: float) -> list[SceneObject]:
    weights = _class_weights(catalog, config, clear_height)
    layout = _Layout(config.margin)
    target = rng.uniform(*config.dense_cover) * board_area()
    middle = (WORKSPACE_MIN[1] + WORKSPACE_MAX[1]) / 2
    covered, misses = 0.0, 0
    while (covered < target and len(layout.objects) < config.dense_max_objects
           and misses < config.placement_tries):
        cls = catalog.classes[rng.choice(len(weights), p=weights / weights.sum())]
        scale = _draw_scale(rng, cls, config)
        posed = _Posed.make(cls, scale, (0.0, 0.0, rng.uniform(-180.0, 180.0)))
        lo, hi = posed.xy_range(config.wall_margin)
        if hard:  # Tall in the front half, the rest behind: footprints within their half.
            tall = cls.height(scale) >= config.hard_tall_height
            poly = posed.footprint.polygon
            if tall:
                hi[1] = min(hi[1], middle - poly[:, 1].max())
            else:
                lo[1] = max(lo[1], middle - poly[:, 1].min())
        placed = False
        if np.all(lo <= hi):
            for _ in range(config.placement_tries):
                obj, footprint = posed.at(rng.uniform(lo, hi))
                if layout.try_add(obj, footprint):
                    covered += footprint.area
                    placed = True
                    break
        misses = 0 if placed else misses + 1
    return layout.objects


@dataclasses.dataclass(frozen=True)
class _Block:
    """A grid of items of one class facing front, filled column by column from the back.

    ``count`` (<= facings * depth) items are placed; ``w`` and ``d`` are an item's extent
    along x and y, metres.
    """

    item: _Posed
    facings: int
    depth: int
    count: int

    @property
    def w(self) -> float:
        return float(self.item.extent[0])

    @property
    def d(self) -> float:
        return float(self.item.extent[1])

    def width(self, gap: float) -> float:
        return self.facings * self.w + (self.facings - 1) * gap

    def length(self, gap: float) -> float:
        return self.depth * self.d + (self.depth - 1) * gap


def _facing_item(rng, cls: ObjectClass, config: SamplerConfig) -> _Posed:
    """The class upright with its broad side toward the front (-y of S)."""
    scale = _draw_scale(rng, cls, config)
    upright = _Posed.make(cls, scale, (0.0, 0.0, 0.0))
    wide = upright.extent[0] >= upright.extent[1]
    return upright if wide else _Posed.make(cls, scale, (0.0, 0.0, 90.0))


class _ClassChooser:
    """Draws block classes under rules 1 and 2 of the module docstring."""

    def __init__(self, rng, catalog: Catalog, config: SamplerConfig, clear_height: float):
        self.rng, self.catalog, self.config = rng, catalog, config
        self.base = _class_weights(catalog, config, clear_height)
        self.used: set[str] = set()

    def draw(self, family: str | None) -> ObjectClass:
        w = self.base.copy()
        fresh = np.array([c.name not in self.used for c in self.catalog.classes])
        if np.any(w[fresh] > 0):
            w[~fresh] = 0.0
        if family is not None:
            same = np.array([CLASS_FAMILIES.get(c.name, c.name) == family
                             for c in self.catalog.classes])
            w[same] *= self.config.same_family_weight
        if w.sum() <= 0:
            w = self.base.copy()
        cls = self.catalog.classes[self.rng.choice(len(w), p=w / w.sum())]
        self.used.add(cls.name)
        return cls


def _sample_structured(rng, n: int, config: SamplerConfig, catalog: Catalog,
                       clear_height: float) -> list[SceneObject]:
    gap = config.item_gap
    usable = WORKSPACE_MAX[:2] - WORKSPACE_MIN[:2] - 2 * config.wall_margin
    chooser = _ClassChooser(rng, catalog, config, clear_height)
    groups = int(rng.integers(min(2, n, config.max_groups), min(config.max_groups, n) + 1))
    sections: list[list[_Block]] = []
    width, remaining, family = 0.0, n, None
    while remaining > 0 and groups > 0:
        classes = [chooser.draw(family)]
        if groups >= 2 and rng.random() < config.two_block_probability:
            classes.append(chooser.draw(CLASS_FAMILIES.get(classes[0].name)))
        family = CLASS_FAMILIES.get(classes[-1].name)
        items = [_facing_item(rng, cls, config) for cls in classes]
        if len(items) == 2:
            taller_back = rng.random() < config.tall_behind_probability
            items.sort(key=lambda it: it.cls.height(it.scale), reverse=taller_back)
        section = _fill_section(rng, items, remaining, groups, usable - [width, 0.0], config)
        if not section:
            break
        sections.append(section)
        remaining -= sum(b.count for b in section)
        groups -= len(items)
        width += max(b.width(gap) for b in section) + config.section_gap
    layout = _Layout(config.margin)
    x = WORKSPACE_MIN[0] + config.wall_margin + rng.uniform(0.0, max(usable[0] - width, 0.0))
    for section in sections:
        _place_section(rng, section, x, layout, config)
        x += max(b.width(gap) for b in section) + config.section_gap
    return layout.objects


def _fill_section(rng, items: list[_Posed], remaining: int, groups: int, free: np.ndarray,
                  config: SamplerConfig) -> list[_Block]:
    """The blocks (back block first) of a section within a free width and depth, metres.

    ``remaining`` items are still to place in ``groups`` blocks; each block takes about its
    share. Items that do not fit are left out; an empty list means nothing fits any more.
    """
    gap = config.item_gap
    blocks, free_depth = [], free[1]
    for k, item in enumerate(items):
        share = -(-remaining // groups)
        w, d = item.extent
        reserve = 0.0 if k + 1 == len(items) else items[k + 1].extent[1] + gap
        fit_x = int((free[0] + gap) // (w + gap))
        fit_y = int((free_depth - reserve + gap) // (d + gap))
        if fit_x < 1 or fit_y < 1 or remaining < 1:
            break
        depth = int(rng.integers(1, min(fit_y, config.max_depth, share) + 1))
        facings = int(rng.integers(1, min(fit_x, config.max_facings, -(-share // depth)) + 1))
        block = _Block(item, facings, depth, min(facings * depth, share))
        blocks.append(block)
        remaining -= block.count
        groups -= 1
        free_depth -= block.length(gap) + gap
    return blocks


def _place_section(rng, blocks: list[_Block], x0: float, layout: _Layout,
                   config: SamplerConfig) -> None:
    """Puts a section's blocks (back block first) with its left edge at ``x0``, metres in S."""
    gap = config.item_gap
    length = sum(b.length(gap) for b in blocks) + gap * (len(blocks) - 1)
    y_back = WORKSPACE_MAX[1] - config.wall_margin
    if rng.random() < config.faced_probability:
        y_back = WORKSPACE_MIN[1] + config.wall_margin + length
    section_width = max(b.width(gap) for b in blocks)
    for block in blocks:
        lo = block.item.footprint.polygon.min(axis=0)
        hi = block.item.footprint.polygon.max(axis=0)
        x_left = x0 + (section_width - block.width(gap)) / 2
        cells = [(ix, iy) for ix in range(block.facings) for iy in range(block.depth)]
        placed = False
        for ix, iy in cells[:block.count]:
            if placed and rng.random() < config.gap_probability:
                continue
            nominal = np.array([x_left + ix * (block.w + gap) - lo[0],
                                y_back - iy * (block.d + gap) - hi[1]])
            jitter = rng.uniform(-config.jitter_xy, config.jitter_xy, size=2)
            yaw = block.item.rpy_deg[2] + rng.uniform(-config.jitter_yaw_deg,
                                                      config.jitter_yaw_deg)
            posed = _Posed.make(block.item.cls, block.item.scale, (0.0, 0.0, yaw))
            xy_lo, xy_hi = posed.xy_range(config.wall_margin)
            if np.any(xy_lo > xy_hi):
                continue
            xy = np.clip(nominal + jitter, xy_lo, xy_hi)
            placed = layout.try_add(*posed.at(xy)) or placed
        y_back -= block.length(gap) + gap


def sample_scene(kind: str | None, seed: int, n_objects: int | None = None,
                 config: SamplerConfig | None = None,
                 catalog: Catalog = DEFAULT_CATALOG,
                 clear_height: float = TALL_CLEAR_HEIGHT) -> Scene:
    """Samples a scene of ``kind`` (one of :data:`SCENE_KINDS`; None: ``config.kind``).

    Args:
        seed: the scene's seed; the same seed, kind, count and config give the same scene.
        clear_height: the compartment's clear height, m: a class that does not stand in it
            upright with :data:`HEADROOM` to spare is not drawn.
        config: sampling settings (default: ``SamplerConfig()``).
        n_objects: objects to place (default: uniform in ``[config.min_objects,
            config.max_objects]``); the scene may hold fewer (dropped placements, gaps) but
            always at least one. Dense and hard scenes take their count from the cover rule
            and ignore it.
    Returns:
        The scene, poses in S, named ``"<kind>_<seed>"``; objects rest on the board at their
        exact resting height, in no particular order.
    """
    config = SamplerConfig() if config is None else config
    config.validate(catalog)
    kind = config.kind if kind is None else kind
    if kind not in SCENE_KINDS:
        raise MsdmError(f"unknown scene kind {kind!r} (known: {', '.join(SCENE_KINDS)})")
    rng = np.random.default_rng(seed)
    if kind in DENSE_KINDS:
        objects = _sample_dense(rng, config, catalog, kind == "hard", clear_height)
        return Scene(tuple(objects), f"{kind}_{seed}")
    if n_objects is None:
        n_objects = int(rng.integers(config.min_objects, config.max_objects + 1))
    if not 1 <= n_objects <= MAX_REQUESTED_OBJECTS:
        raise MsdmError(f"n_objects must be in 1..{MAX_REQUESTED_OBJECTS}, got {n_objects}")
    sample = _sample_random if kind == "random" else _sample_structured
    return Scene(tuple(sample(rng, n_objects, config, catalog, clear_height)), f"{kind}_{seed}")
