"""The animeme HTTP service (FastAPI): routes, schemas, auth, limits, metrics.

Only this package knows HTTP; ``service.errors`` maps the animeme error hierarchy to status
codes. Build the app with ``service.app.create_app(settings)``.
"""
