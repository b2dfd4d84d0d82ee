"""lgmodels: landing-gear models behind an executable reproduction of five papers."""

__all__ = ["__version__"]

__version__ = "0.1.0"
