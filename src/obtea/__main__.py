"""``python -m obtea``: the same command as the ``obtea`` console script."""

import sys

try:
    from .cli.main import main
except KeyboardInterrupt:  # Ctrl-C while the command's modules are still being imported
    sys.stderr.write("interrupted\n")
    sys.exit(130)

sys.exit(main())
