"""User-facing errors.

Every problem caused by the user's input (a scene file, a config, a weights file, an image)
is raised as :class:`MsdmError` with a one-line message that names the input and the
problem. The command line turns it into exit status 2 without a traceback.
"""


class MsdmError(Exception):
    """An error in the user's input, with a message fit to print as one line."""
