"""Helpers shared by test files, imported as ``from helpers.<module> import ...``
(tests/conftest.py puts tests/ on sys.path)."""
