"""The contact model every simulation of the shelf uses (settling, the station, pushes).

Every geometry is compliant-hydroelastic and the discrete plant uses the SAP solver: with
point contact, settled boxes were still rocking after a second of simulated time.
"""

from pydrake.geometry import SceneGraphConfig
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig


def add_contact_plant(builder, time_step: float, hydroelastic_modulus: float,
                      resolution_hint: float):
    """Adds a discrete MultibodyPlant + SceneGraph to ``builder``; returns both.

    Args:
        time_step: plant step, seconds.
        hydroelastic_modulus: of every geometry, Pa.
        resolution_hint: hydroelastic mesh resolution of curved shapes, metres.
    """
    scene_graph_config = SceneGraphConfig()
    proximity = scene_graph_config.default_proximity_properties
    proximity.compliance_type = "compliant"
    proximity.hydroelastic_modulus = hydroelastic_modulus
    proximity.resolution_hint = resolution_hint
    plant_config = MultibodyPlantConfig(time_step=time_step, discrete_contact_approximation="sap")
    return AddMultibodyPlant(plant_config, scene_graph_config, builder)
