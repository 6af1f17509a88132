"""Windowing and event backends. Each module imports its own library (pysdl2 or pygame)."""
