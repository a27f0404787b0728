"""animeme: data-faithful 3D lip-sync (Kim & Ko 2007), reproduced and extended."""

__version__ = "0.1.0"
