"""msdm_drake: manipulation-enhanced metric-semantic mapping of a shelf, as a Drake systems
diagram."""

__version__ = "0.1.0"
