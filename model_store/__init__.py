"""Corpus -> model building and the HDF5 model format."""
