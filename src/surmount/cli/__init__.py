"""The command-line interface (``surmount``)."""
