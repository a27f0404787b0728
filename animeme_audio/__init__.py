"""Speech audio: decoding (PyAV) and pocketsphinx alignment and recognition.

A floor between the method (``animeme``) and the two floor-2 packages that need audio:
``model_store.capture`` aligns a captured clip's audio to its transcript, and
``animeme_formats.audio`` turns a user's voice line into timed phones. Both import this
package; it imports only the method, numpy and the optional ``av``/``pocketsphinx``
(the ``audio`` extra), each inside the function that needs it.
"""
