"""Check modules; every module here is imported by the runner and registers its checks.

Naming: ``<route>_<items>.py`` (for example ``symbolic_gaussian.py``), each module
registering checks under paper ids with :func:`paper_checks.check`.
"""
