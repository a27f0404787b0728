"""Video and ARKit capture: raw face tracking, phone alignment, head alignment, ingest."""
