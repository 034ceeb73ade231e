"""The object catalog: YCB-sized classes, stable ids, and a user folder of OBJ meshes."""

import numpy as np
import pytest
import trimesh

from msdm_drake.errors import MsdmError
from msdm_drake.mapping.grid import VoxelGrid
from msdm_drake.mapping.ground_truth import ground_truth
from msdm_drake.scene.catalog import CLASS_NAMES, DEFAULT_CATALOG, Catalog
from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.station import ShelfStation


def test_ids_and_names_are_the_design_contract():
    assert CLASS_NAMES[1] == "master_chef_can" and CLASS_NAMES[14] == "wood_block"
    assert [c.id for c in DEFAULT_CATALOG.classes] == list(range(1, 15))
    with pytest.raises(MsdmError, match="teapot"):
        DEFAULT_CATALOG.by_name("teapot")


def test_everything_fits_the_shelf():
    for c in DEFAULT_CATALOG.classes:
        assert c.height(max(c.scales)) < 0.4
        assert 0.05 < c.mass < 1.5


def test_user_meshes_replace_primitives(tmp_path):
    box = trimesh.creation.box(extents=(0.05, 0.08, 0.12))
    box.apply_translation((0, 0, 0.06))  # origin at the centre of the bottom face
    box.export(tmp_path / "sugar_box.obj")
    catalog = Catalog.with_meshes(tmp_path)
    assert catalog.by_name("sugar_box").mesh is not None
    assert catalog.by_name("cracker_box").mesh is None
    scene = Scene((SceneObject("sugar_box", (0.0, 0.2, 0.0)),))
    gt = ground_truth(scene, VoxelGrid(0.005), catalog)
    assert gt.occupancy.sum() * 0.005**3 == pytest.approx(0.05 * 0.08 * 0.12, rel=0.1)
    station = ShelfStation(scene, catalog=catalog)
    label = station.renderer.observe(14).label
    assert set(np.unique(label)) <= {0, 3}


def test_missing_mesh_folder_is_an_error(tmp_path):
    with pytest.raises(MsdmError, match="does not exist"):
        Catalog.with_meshes(tmp_path / "nope")
