"""Caches: the signed-file store (store.py) under the reference frames (frames.py) and the
validated assignments and catalogue (validated.py)."""
