"""The contact model every simulation of the shelf uses (settling, the station, pushes).

Every geometry is compliant-hydroelastic and the discrete plant uses the SAP solver: with
point contact, settled boxes were still rocking after a second of simulated time. The
settings are Drake's own config types, ``MultibodyPlantConfig`` and ``SceneGraphConfig``.
"""

from pydrake.geometry import SceneGraphConfig
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig


def sap_plant_config(time_step: float) -> MultibodyPlantConfig:
    """A discrete plant of step ``time_step`` (seconds) with the SAP contact solver."""
    return MultibodyPlantConfig(time_step=time_step, discrete_contact_approximation="sap")


def compliant_scene_graph_config(hydroelastic_modulus: float = 1e7,
                                 resolution_hint: float = 0.01) -> SceneGraphConfig:
    """Every geometry compliant-hydroelastic of ``hydroelastic_modulus`` (Pa), curved shapes
    meshed at ``resolution_hint`` (m)."""
    config = SceneGraphConfig()
    proximity = config.default_proximity_properties
    proximity.compliance_type = "compliant"
    proximity.hydroelastic_modulus = hydroelastic_modulus
    proximity.resolution_hint = resolution_hint
    return config


def add_contact_plant(builder, plant_config: MultibodyPlantConfig,
                      scene_graph_config: SceneGraphConfig):
    """Adds the MultibodyPlant and SceneGraph of the configs to ``builder``; returns both."""
    return AddMultibodyPlant(plant_config, scene_graph_config, builder)
