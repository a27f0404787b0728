"""Write the app's OpenAPI document: ``python -m service.openapi > openapi/openapi.json``.

tests/api/test_openapi.py fails when the committed file differs from the app's schema.
"""

from __future__ import annotations

import json
import sys
import tempfile


def schema() -> dict:
    from service.app import create_app
    from service.settings import Settings

    with tempfile.TemporaryDirectory() as d:
        return create_app(Settings(data_dir=d)).openapi()


def dumps(doc: dict) -> str:
    return json.dumps(doc, indent=2, sort_keys=True) + "\n"


if __name__ == "__main__":
    sys.stdout.write(dumps(schema()))
