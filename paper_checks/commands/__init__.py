"""Further ``predinfo`` sub-commands: each module has ``register(subparsers)``."""
