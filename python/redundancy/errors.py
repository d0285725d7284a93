"""The package's exceptions. Bad input also raises the built-in ``TypeError`` (a wrong dtype or
type), ``ValueError`` (a wrong shape, a non-finite value) and ``FileNotFoundError``."""


class RedundancyError(Exception):
    """Base of the package's own errors."""


class ModelError(RedundancyError, ValueError):
    """A model that cannot be built (malformed URDF, named with file and line) or a name it does
    not have (an unknown frame, with the ones it has)."""


class ConfigError(RedundancyError, ValueError):
    """A configuration that does not parse or is invalid: the field, the value and what is wrong,
    as the command line says it."""


class TrialFailed(RedundancyError, RuntimeError):
    """A trial that started but did not finish (the simulation diverged). ``result`` holds what
    was recorded until then."""

    def __init__(self, message, result=None):
        super().__init__(message)
        self.result = result
