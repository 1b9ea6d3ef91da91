"""Errors and exit codes shared by the SplatSPH render scripts."""

EXIT_INPUT = 2    # bad arguments or input files
EXIT_PLUGIN = 5   # the SplatSPH plugin was asked for but cannot be loaded
EXIT_RENDER = 6   # ParaView failed while rendering (missing preset, writer error, ...)


class RenderError(Exception):
    """A problem reported as 'splat-render: error: ...' with a specific exit code."""

    def __init__(self, message, code=EXIT_INPUT):
        Exception.__init__(self, message)
        self.code = code
