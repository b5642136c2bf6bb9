"""The few exceptions the library raises; the CLI turns each into one clean line and an exit code."""

from __future__ import annotations


class PipetoolError(Exception):
    """Base class. `exit_code` is what the CLI exits with."""

    exit_code = 1


class InputError(PipetoolError):
    """A file the user gave is malformed or inconsistent.

    `problems` holds one `field: message` line per problem, so every problem in the file is shown at once.
    """

    def __init__(self, path: str, problems: list[str] | str):
        self.path = str(path)
        self.problems = [problems] if isinstance(problems, str) else list(problems)
        # One line per problem: a newline in a name or path must not start a line of its own (a forged one).
        one = lambda t: t.replace("\r", "\\r").replace("\n", "\\n")  # noqa: E731
        super().__init__("\n".join(f"{one(self.path)}: {one(p)}" for p in self.problems))

    def __reduce__(self):  # pickled back from a Ray worker: rebuilt from its own arguments
        return type(self), (self.path, self.problems)


class OutputError(PipetoolError):
    """An output could not be written (nothing was left half-written)."""


class ResourceError(PipetoolError):
    """The machine has too little of something (memory) for the task; said before anything is allocated."""


class UsageError(PipetoolError):
    """Options that do not fit together."""

    exit_code = 2
