"""Exceptions a user can act on."""

from __future__ import annotations


class MhdscramError(Exception):
    """Base class of every error mhdscram raises on purpose."""


class ModelLimitError(MhdscramError, ValueError):
    """The model cannot represent this case (choked duct, detached shock, ...).

    Attributes name the ``component``, the ``position`` in it and the ``reason``.
    """

    def __init__(self, component: str, position: str, reason: str):
        self.component = component
        self.position = position
        self.reason = reason
        super().__init__(f"{component} ({position}): {reason}")


class InputError(MhdscramError, ValueError):
    """A user input is of the wrong type or outside its physical range.

    ``field`` names the input (for example ``load_factor`` or
    ``design_variables.magnetic_field.lower``); ``reason`` says what is wrong.
    """

    def __init__(self, field: str, reason: str):
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}")


class OptionError(InputError):
    """An option of :class:`~mhdscram.config.EngineConfig` is wrong: ``field`` names it,
    the message is a whole sentence that starts with it (``seed must be one of 'K', 'Cs',
    not 'Na'``)."""

    def __init__(self, field: str, message: str):
        super().__init__(field, message)
        self.args = (message,)
