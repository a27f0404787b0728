"""animeme: data-faithful 3D lip-sync (Kim & Ko 2007), reproduced and extended.

This package is the method, numpy and scipy only: phones, corpora, params and the model,
the basis, animemes and context levels, the targets and the banded solve, evaluation,
tuning and the one build. Storage, formats, the queue and HTTP are the packages above it.
"""

__version__ = "0.1.0"
