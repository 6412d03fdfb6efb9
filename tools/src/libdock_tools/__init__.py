"""libdock_tools: read libdock SIL logs, score docking runs, draw the study's tables and figures."""

__version__ = "0.1.0"
